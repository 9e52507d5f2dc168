//! The default scene's variable table, compiled in: `build.rs` generates it from
//! `scenes/cantilever.xml` with the library's own scene code, so it equals what an instance of
//! that scene computes at run time (a test checks). Instances use their own
//! [`super::scene::SceneInterface`]; this table serves C hosts and tests that want the default
//! interface without an FMU at hand, and it fixes the `GUID` the built-in scene answers to.

pub use crate::scene::interface::{Causality, Kind, Variability};

/// Start value (its variant is the variable's type).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// `min` or `max` attribute.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    Real(f64),
    Integer(i32),
}

/// One `<ScalarVariable>`.
#[derive(Clone, Copy, Debug)]
pub struct VariableSpec {
    pub name: &'static str,
    pub vr: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Start,
    pub min: Option<Bound>,
    pub max: Option<Bound>,
    pub unit: Option<&'static str>,
    pub description: &'static str,
}

impl VariableSpec {
    pub fn kind(&self) -> Kind {
        match self.start {
            Start::Real(_) => Kind::Real,
            Start::Integer(_) => Kind::Integer,
            Start::Boolean(_) => Kind::Boolean,
            Start::String(_) => Kind::String,
        }
    }
}

include!(concat!(env!("OUT_DIR"), "/fmi_interface.rs"));

/// Index into [`VARIABLES`] of the variable of type `kind` with value reference `vr`.
/// (FMI 2 value references are per type; the interfaces keep them unique overall.)
pub fn lookup(kind: Kind, vr: u32) -> Option<usize> {
    VARIABLES.iter().position(|v| v.vr == vr && v.kind() == kind)
}

/// Index into [`VARIABLES`] of the variable called `name`.
pub fn index_of(name: &str) -> Option<usize> {
    VARIABLES.iter().position(|v| v.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_consistent() {
        for (i, v) in VARIABLES.iter().enumerate() {
            assert_eq!(lookup(v.kind(), v.vr), Some(i), "{}", v.name);
            assert_eq!(index_of(v.name), Some(i));
        }
        assert!(GUID.starts_with('{') && GUID.ends_with('}') && GUID.len() == 38);
        assert!(LOG_CATEGORIES.contains(&"logStatusError"));
    }
}
