//! The quatbeam scene compiler: a scene file (`scenes/<name>.xml`, format in
//! `scenes/README.md`) → [`parse`] → a checked [`Scene`] whose every numeric datum is a named
//! [`Param`] → its version-neutral co-simulation [`interface::Interface`] (variables, roles,
//! causalities, units, value-reference blocks, probes, GUID).
//!
//! Pure: std, serde and quick-xml only; nothing of FMI's XML (the FMI front ends of the
//! `quatbeam` library write their model descriptions from the interface). The library, its
//! tests and `cargo xtask` use this one crate, so packaging and the FMU at run time cannot
//! disagree about a scene's interface.
//!
//! One module per entity of the file, each with the element as written (its [`raw`] type,
//! every datum text), its checked type and the function checking one into the other:
//! `scene` (`<scene>` and [`parse`]), `geometry` (`<geometry>`, `<segment>`), `section`,
//! `environment`, `initial`, `discretisation`, `solver`, `port` (`<port>`, `<load>`,
//! `<drive>`, its `<outputs>`), `schedule` (a port's `<schedule>` time tables), `outputs` (the scene's `<outputs>`), `experiment`,
//! `accuracy` (the tuner's table, `<accuracy>`, and the parameter `accuracy`); under
//! them `params` (the [`Param`]s and their builder), `error`, `units`; over them `interface`.
//!
//! Where to add: a new datum of an entity (an attribute of its element) goes into that
//! entity's module only (raw field, checked field, its parameter). A new entity (element) is
//! one new module, its `mod` and re-export lines here, and in `scene.rs` its raw and checked
//! fields and its parser's call (in value-reference order). A new rule's message is a
//! [`Violation`] (a new entity's name an [`Entity`]); new inputs or outputs (a load kind, an
//! output station) also get their variables in [`interface`].
//!
//! ```
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/right-angle.xml")).unwrap();
//! let iface = quatbeam_scene::interface::Interface::from_scene_text(&text).unwrap();
//! assert_eq!(iface.scene.segments.len(), 2);
//! assert!(iface.guid.starts_with('{') && iface.guid.len() == 38);
//! ```
//!
//! Parameter names: a datum `field` of an unnamed entity is the parameter `field`, of an entity
//! named `leg1` it is `leg1.field`; vectors add `.x|.y|.z` (quaternions `.w|.x|.y|.z`).
//! A datum the file leaves out is a built-in default and no parameter.

mod accuracy;
mod discretisation;
mod environment;
mod error;
mod experiment;
mod geometry;
mod initial;
pub mod interface;
mod lineload;
mod outputs;
mod params;
mod port;
mod scene;
mod schedule;
mod section;
mod shape;
mod solver;
mod station;
mod table;
mod units;

pub use accuracy::{table_xml, write_table, Accuracy, AccuracyProblem, Level};
pub use discretisation::Placement;
pub use error::{Entity, RowProblem, SceneError, ValueProblem, Violation};
pub use experiment::Experiment;
pub use geometry::{Frame, Segment, Shape, MAX_ELEMENTS};
pub use lineload::LineLoad;
pub use outputs::Global;
pub use params::{Group, Param, ParamValue, Rule, P, V3};
pub use port::{At, Load, Port, Quantity, Support};
pub use scene::{parse, parse_with_files, Scene};
pub use schedule::{Schedule, Scheduled, TimeTable};
pub use section::{CrossShape, Section, SectionForm, Shear};
pub use shape::{Centreline, POINTS_RANGE};
pub use solver::{Solver, MAX_ITERATIONS, MAX_LOAD_STEPS, MAX_ROTATION_RANGE, MIN_MAX_STEP, TOLERANCE_RANGE};
pub use station::{Along, Station, StationQuantity};
pub use table::{convert, from_beamdyn, Convention, Mat6, Row, Table, BEAMDYN_INDEX};
pub use units::{UnitDef, UNITS};

/// The scene file as written: one serde type per element (`deny_unknown_fields`, so a typo is
/// an error naming the attribute). Every datum is kept as text; [`parse`] reads it.
pub mod raw {
    pub use crate::accuracy::{RawAccuracy, RawLevel};
    pub use crate::discretisation::RawDiscretisation;
    pub use crate::environment::RawEnvironment;
    pub use crate::geometry::{RawGeometry, RawSegment};
    pub use crate::initial::RawInitial;
    pub use crate::lineload::RawLineLoad;
    pub use crate::port::{RawDrive, RawLoad, RawOutputs, RawPort};
    pub use crate::scene::RawScene;
    pub use crate::schedule::RawSchedule;
    pub use crate::section::RawSection;
    pub use crate::shape::RawShape;
    pub use crate::solver::RawSolver;
    pub use crate::station::RawStation;
    pub use crate::table::RawRow;
}

/// Version of the scene compiler, written into every interface (its canonical text and the
/// model descriptions' `version`); kept equal to the `quatbeam` version (a test there checks).
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

#[cfg(test)]
mod tests {
    use super::interface::Interface;
    use super::*;
    use std::path::PathBuf;

    fn root() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
    }

    fn scene_files() -> Vec<PathBuf> {
        let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("scenes"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "xml"))
            .collect();
        v.sort();
        v
    }

    #[test]
    fn every_scene_compiles_and_is_named_after_its_file() {
        let files = scene_files();
        assert!(files.len() >= 5, "{files:?}");
        for f in files {
            let iface = Interface::from_scene_file(&f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            assert_eq!(Some(iface.scene.name.as_str()), f.file_stem().and_then(|s| s.to_str()), "scene name = file name");
        }
    }

    #[test]
    fn scene_errors_name_the_culprit() {
        let base = std::fs::read_to_string(root().join("scenes/cantilever.xml")).unwrap();
        for (from, to, expect) in [
            ("length=\"1\"", "length=\"x\"", "length = \"x\": \"x\" is not a number"),
            ("length=\"1\"", "lenght=\"1\"", "unknown attribute lenght on <segment> (line 11, column 14); did you mean length?"),
            ("at=\"end\"", "at=\"middle\"", "port tip: at = \"middle\""),
            ("<outputs>force moment</outputs>", "<outputs>force torque</outputs>", "unknown output \"torque\""),
            ("support=\"clamped\"", "", "the reaction force exists only at a supported port"),
            ("energy.kinetic", "energy.kinetik", "unknown output \"energy.kinetik\""),
            ("name=\"root\"", "name=\"tip\"", "port name \"tip\" is taken"),
        ] {
            let text = base.replacen(from, to, 1);
            let err = parse(&text).expect_err(expect);
            assert!(err.to_string().contains(expect), "{err}");
        }
        // the typed value says which entity and rule
        let err = parse(&base.replacen("at=\"end\"", "at=\"middle\"", 1)).unwrap_err();
        assert_eq!(err.unlocated(), &SceneError::rule(Entity::Port("tip".into()), Violation::At("middle".into())));
        let err = parse(&base.replacen("length=\"1\"", "length=\"x\"", 1)).unwrap_err();
        assert_eq!(
            err.unlocated(),
            &SceneError::Value { name: "length".into(), text: "x".into(), problem: ValueProblem::NotANumber("x".into()) }
        );
    }

    /// Every kind of message points at the line and column of what is wrong, in plain words
    /// (no reader jargon such as "field" or "@"), and names segments by their names.
    #[test]
    fn scene_errors_say_where_in_plain_words() {
        let cantilever = std::fs::read_to_string(root().join("scenes/cantilever.xml")).unwrap();
        let right_angle = std::fs::read_to_string(root().join("scenes/right-angle.xml")).unwrap();
        for (base, from, to, expect) in [
            (&cantilever, "at=\"end\"", "at=\"middle\"", "port tip: at = \"middle\" must be start, end"),
            (&cantilever, "at=\"end\"", "at=\"middle\"", "(line 18, column 20)"),
            (&cantilever, " at=\"end\"", "", "<port> (line 18, column 3) needs the attribute at"),
            (
                &cantilever,
                "<segment ",
                "<segmnt ",
                "unknown element <segmnt> in <geometry> (line 11, column 5); did you mean <segment>?",
            ),
            (&cantilever, "</geometry>", "</geometri>", "not well-formed XML at line 12"),
            (&cantilever, "EI2=\"103.0835\"", "EI2=\"10x\"", "EI2 = \"10x\": \"10x\" is not a number (line 13, column 71)"),
            (&cantilever, "order=\"2\"", "order=\"2.5\"", "order = \"2.5\" is not an integer (line 16, column 19)"),
            (&right_angle, "name=\"leg2\" length=\"10\"", "name=\"leg2\" radius=\"10\"", "segment leg2: give either length"),
            (
                &right_angle,
                "rotation=\"0 0 3.141592653589793\"",
                "rotation=\"0 0 -1.5707963267948966\"",
                "segment leg2: its start frame turns the beam back by 180 degrees onto segment leg1",
            ),
            (&right_angle, "name=\"leg2\" length=\"10\"", "name=\"leg2\" length=\"10\" pretwist=\"q\"", "leg2.pretwist = \"q\""),
        ] {
            let text = base.replacen(from, to, 1);
            assert_ne!(&text, base, "{from}");
            let msg = parse(&text).expect_err(expect).to_string();
            assert!(msg.contains(expect), "{msg}\n  expected: {expect}");
            assert!(!msg.contains('`') && !msg.contains('@') && !msg.contains("field"), "{msg}");
        }
        // a located error keeps its typed value
        let err = parse(&right_angle.replacen("rotation=\"0 0 3.141592653589793\"", "rotation=\"0 0 -1.5707963267948966\"", 1))
            .unwrap_err();
        assert!(err.line_column().is_some_and(|(l, _)| l == 16), "{err}");
        assert_eq!(
            err.unlocated(),
            &SceneError::rule(Entity::Segment("leg2".into()), Violation::FoldBack("segment leg1".into()))
        );
    }

    /// An arc must bend about axis 2 or 3: about the beam's own axis it would be a twist.
    #[test]
    fn a_bend_about_the_beams_axis_is_refused() {
        let bend = std::fs::read_to_string(root().join("scenes/bend-45.xml")).unwrap();
        let err = parse(&bend.replacen("bend=\"0 0 -1\"", "bend=\"1 0 0\"", 1)).unwrap_err();
        assert_eq!(err.unlocated(), &SceneError::rule(Entity::Segment("1".into()), Violation::BendAlongAxis));
        assert!(err.to_string().contains("bend is along the beam's own axis"), "{err}");
        assert!(parse(&bend.replacen("bend=\"0 0 -1\"", "bend=\"0.1 0 -1\"", 1)).is_ok(), "a helix is fine");
        // a kink of 179 degrees is allowed, 180 is not
        let text = std::fs::read_to_string(root().join("scenes/right-angle.xml")).unwrap();
        let almost = std::f64::consts::FRAC_PI_2 - 179.0f64.to_radians();
        assert!(parse(&text.replacen("rotation=\"0 0 3.141592653589793\"", &format!("rotation=\"0 0 {almost}\""), 1)).is_ok());
    }

    /// The GUID follows every datum of the interface and nothing else.
    #[test]
    fn the_guid_hashes_the_canonical_text() {
        let base = std::fs::read_to_string(root().join("scenes/cantilever.xml")).unwrap();
        let a = Interface::from_scene_text(&base).unwrap();
        assert_eq!(a.guid, interface::guid_of(&a.canonical_text()));
        let b = Interface::from_scene_text(&base.replacen("EA=\"", "EA=\"2", 1)).unwrap();
        assert_ne!(a.guid, b.guid, "a start value changes the GUID");
        let c = Interface::from_scene_text(&base.replacen("<scene ", "<!-- a comment --><scene ", 1)).unwrap();
        assert_eq!(a.guid, c.guid, "layout of the scene file does not");
    }
}
