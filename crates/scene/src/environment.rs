//! The beam's surroundings, `<environment>`: gravity and stiffness-proportional damping.

use crate::error::{Entity, SceneError, ValueProblem, Violation, R};
use crate::params::{field, Builder, Rule, P, V3};
use serde::Deserialize;

/// `<environment>`: gravity and damping.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawEnvironment {
    #[serde(rename = "@gravity")]
    pub gravity: Option<String>,
    #[serde(rename = "@damping")]
    pub damping: Option<String>,
    /// Six damping coefficients, one per strain component (quatbeam's order).
    #[serde(rename = "@mu")]
    pub mu: Option<String>,
}

/// Gravity, the single damping time constant, the six per-component coefficients.
pub(crate) type Surroundings = (Option<V3>, Option<P>, Option<[P; 6]>);

/// The strain components in quatbeam's order, for the descriptions of mu1..mu6.
const COMPONENTS: [&str; 6] =
    ["extension", "shear along axis 2", "shear along axis 3", "torsion", "bending about axis 2", "bending about axis 3"];

/// `<environment>`: gravity and damping (one time constant, or six per strain component).
pub(crate) fn environment(b: &mut Builder, env: Option<&RawEnvironment>) -> R<Surroundings> {
    let Some(env) = env else { return Ok((None, None, None)) };
    if env.damping.is_some() && env.mu.is_some() {
        return Err(SceneError::rule(Entity::Environment, Violation::DampingAndMu));
    }
    let gravity = match &env.gravity {
        Some(t) => Some(b.vector::<3>("gravity".into(), t, &field(Some("m/s2"), None, Rule::Finite), |i, c| {
            if i == 0 {
                format!("Gravitational acceleration, global {c} (loads the beam with rhoA g)")
            } else {
                format!("Gravitational acceleration, global {c}")
            }
        })?),
        None => None,
    };
    let damping = match &env.damping {
        Some(t) => Some(b.real(
            "damping".into(),
            t,
            &field(Some("s"), Some("ms"), Rule::NonNegative),
            "Stiffness-proportional (Kelvin-Voigt) damping time constant; 0 for none (>= 0)".into(),
        )?),
        None => None,
    };
    let mu = match &env.mu {
        Some(t) => {
            let v = vector6("mu", t)?;
            let mut out = [0; 6];
            for i in 0..6 {
                out[i] = b.real(
                    format!("mu{}", i + 1),
                    &v[i],
                    &field(Some("s"), Some("ms"), Rule::NonNegative),
                    format!(
                        "Stiffness-proportional damping coefficient of strain component {} ({}): damping stress mu{} times row {} of the stiffness times the strain rate (>= 0)",
                        i + 1,
                        COMPONENTS[i],
                        i + 1,
                        i + 1
                    ),
                )?;
            }
            Some(out)
        }
        None => None,
    };
    Ok((gravity, damping, mu))
}

/// Six number texts of `mu`.
fn vector6(what: &str, text: &str) -> R<Vec<String>> {
    let parts: Vec<String> =
        text.split(|c: char| c.is_whitespace() || c == ',').filter(|s| !s.is_empty()).map(str::to_owned).collect();
    if parts.len() != 6 {
        return Err(SceneError::Value { name: what.to_owned(), text: text.to_owned(), problem: ValueProblem::Count(6) });
    }
    Ok(parts)
}
