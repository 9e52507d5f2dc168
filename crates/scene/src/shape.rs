//! The deformed shape, `<shape points="N" resultants="false"/>`: the centreline at N points
//! equally spaced in arc length from the start of the beam (point 0) to its end (point N - 1),
//! each with its position and orientation and, with `resultants="true"`, the internal force
//! and moment resultants there (global). N is structural (it sizes the interface): FMI 2.0 gets a fixed
//! block of scalar outputs `shape[i].position.x|y|z`, `shape[i].orientation.w|x|y|z`; FMI 3.0
//! the arrays `shape.position` (N x 3) and `shape.orientation` (N x 4), sized by the structural
//! parameter `shape.points`. The runtime locates the points once (the core's output stations,
//! `src/station.rs`) and evaluates them only when read.

use crate::error::{Entity, SceneError, Violation, R};
use serde::Deserialize;

/// The fewest and the most points of a shape.
pub const POINTS_RANGE: (usize, usize) = (2, 1000);

/// `<shape>`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawShape {
    #[serde(rename = "@points")]
    pub points: String,
    #[serde(rename = "@resultants")]
    pub resultants: Option<String>,
}

/// The checked `<shape>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Centreline {
    /// N, the points from start to end.
    pub points: usize,
    /// The internal force and moment resultants at the points too.
    pub resultants: bool,
}

impl Centreline {
    /// The fraction of the beam's arc length at point `i` (0 at the start, 1 at the end).
    pub fn fraction(&self, i: usize) -> f64 {
        i as f64 / (self.points - 1) as f64
    }
}

/// The scene's `<shape>`, if it has one.
pub(crate) fn shape(raw: Option<&RawShape>) -> R<Option<Centreline>> {
    let Some(raw) = raw else { return Ok(None) };
    let text = raw.points.trim();
    let points = text.parse::<usize>().ok().filter(|n| (POINTS_RANGE.0..=POINTS_RANGE.1).contains(n));
    let Some(points) = points else {
        return Err(SceneError::rule(Entity::Outputs, Violation::ShapePoints(text.to_owned())));
    };
    let resultants = match raw.resultants.as_deref().map(str::trim) {
        None | Some("false") => false,
        Some("true") => true,
        Some(other) => return Err(SceneError::rule(Entity::Outputs, Violation::ShapeResultants(other.to_owned()))),
    };
    Ok(Some(Centreline { points, resultants }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_from_two_to_a_thousand() {
        let raw = |p: &str| RawShape { points: p.into(), resultants: None };
        assert_eq!(shape(None).unwrap(), None);
        assert_eq!(shape(Some(&raw("11"))).unwrap(), Some(Centreline { points: 11, resultants: false }));
        let with = RawShape { points: "3".into(), resultants: Some("true".into()) };
        assert_eq!(shape(Some(&with)).unwrap(), Some(Centreline { points: 3, resultants: true }));
        let bad = RawShape { points: "3".into(), resultants: Some("yes".into()) };
        assert!(shape(Some(&bad)).unwrap_err().to_string().contains("resultants"));
        assert_eq!(shape(Some(&raw("11"))).unwrap().unwrap().fraction(5), 0.5);
        for bad in ["1", "1001", "-3", "2.5", "x"] {
            let e = shape(Some(&raw(bad))).unwrap_err();
            assert!(e.to_string().contains("points"), "{e}");
        }
    }
}
