//! Whole-beam and solver outputs, the scene's `<outputs>`: energies, momenta and the
//! solver's counters and drifts.

use crate::error::{Entity, SceneError, Violation, R};
use crate::port::{At, Port};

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
    SpatialErrorEstimate,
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
        ("solver.spatialErrorEstimate", Global::SpatialErrorEstimate),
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

/// `solver.spatialErrorEstimate` integrates equilibrium from a free end of the beam: refused
/// when both ends are supported.
pub(crate) fn check_free_end(globals: &[Global], ports: &[Port]) -> R<()> {
    let supported = |at: At| ports.iter().any(|p| p.at == at && p.support.is_some());
    if globals.contains(&Global::SpatialErrorEstimate) && supported(At::Start) && supported(At::End) {
        return Err(SceneError::rule(Entity::Outputs, Violation::SpatialEstimateNeedsFreeEnd));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::parse;

    #[test]
    fn spatial_estimate_needs_a_free_end() {
        let base = include_str!("../../../scenes/cantilever.xml")
            .replace("energy.kinetic", "energy.kinetic solver.spatialErrorEstimate");
        if let Err(e) = parse(&base) {
            panic!("{e}");
        }
        let both = base
            .replace("<load force=\"0 0 0\" moment=\"0 0 0\" follower=\"false\"/>", "")
            .replace("at=\"end\">", "at=\"end\" support=\"clamped\">");
        let err = parse(&both).expect_err("both ends clamped");
        assert!(err.to_string().contains("solver.spatialErrorEstimate needs a free beam end"), "{err}");
    }
}
