//! Whole-beam and solver outputs, the scene's `<outputs>`: energies, momenta and the
//! solver's counters and drifts.

use crate::error::{Entity, SceneError, Violation, R};

/// An output about the whole beam or the solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Global {
    KineticEnergy,
    StrainEnergy,
    TotalEnergy,
    LinearMomentum,
    AngularMomentum,
    Iterations,
    Steps,
    Halvings,
    QuaternionNormError,
    CompatibilityDrift,
    ErrorEstimate,
    AccumulatedErrorEstimate,
    StepSize,
}

impl Global {
    pub const ALL: &'static [(&'static str, Global)] = &[
        ("energy.kinetic", Global::KineticEnergy),
        ("energy.strain", Global::StrainEnergy),
        ("energy.total", Global::TotalEnergy),
        ("momentum.linear", Global::LinearMomentum),
        ("momentum.angular", Global::AngularMomentum),
        ("solver.iterations", Global::Iterations),
        ("solver.steps", Global::Steps),
        ("solver.halvings", Global::Halvings),
        ("solver.quaternionNormError", Global::QuaternionNormError),
        ("solver.compatibilityDrift", Global::CompatibilityDrift),
        ("solver.errorEstimate", Global::ErrorEstimate),
        ("solver.accumulatedErrorEstimate", Global::AccumulatedErrorEstimate),
        ("solver.stepSize", Global::StepSize),
    ];
    pub fn name(self) -> &'static str {
        Global::ALL.iter().find(|(_, g)| *g == self).map(|(n, _)| *n).unwrap_or("?")
    }
    /// Vector outputs get `.x|.y|.z`.
    pub fn is_vector(self) -> bool {
        matches!(self, Global::LinearMomentum | Global::AngularMomentum)
    }
    /// Integer outputs (counts).
    pub fn is_integer(self) -> bool {
        matches!(self, Global::Iterations | Global::Steps | Global::Halvings)
    }
}

/// The scene's whole-beam `<outputs>`, each at most once.
pub(crate) fn globals(text: &str) -> R<Vec<Global>> {
    let mut globals = Vec::new();
    for tok in text.split_whitespace() {
        let g = Global::ALL.iter().find(|(n, _)| *n == tok).map(|(_, g)| *g).ok_or_else(|| {
            let known = Global::ALL.iter().map(|(n, _)| *n).collect();
            SceneError::rule(Entity::Outputs, Violation::UnknownOutput { token: tok.to_owned(), known })
        })?;
        if globals.contains(&g) {
            return Err(SceneError::rule(Entity::Outputs, Violation::OutputTwice(tok.to_owned())));
        }
        globals.push(g);
    }
    Ok(globals)
}
