//! The FMI front ends: the only module with `unsafe`.
//!
//! Layers, each using only the ones below (and [`crate::runtime`], the scene runtime that
//! knows nothing of FMI):
//! - [`fmi2`], [`fmi3`]: everything that says FMI 2.0 or FMI 3.0 — the exported C functions
//!   (34 and 75) around one boundary each (pointer, state and panic checks), the C types, the
//!   host logger's callback, the state-machine table and the `modelDescription.xml` writer.
//! - shared by both front ends: [`boundary`] (checked pointers, the panic guard, resource
//!   paths), [`failure`] (why a call fails, worded with each version's [`failure::Words`]),
//!   [`logging`] (log categories, message text), [`states`] (the FMU states an instance
//!   handed out).
//! - [`instance`]: the version-neutral instance [`instance::Core`] (values, phase, times,
//!   the running scene), one method per operation returning a value or an
//!   [`instance::InstanceError`] with its [`instance::Severity`] (each front end words it);
//!   [`serialize`] its byte format.
//! - [`binding`]: the scene an instance runs — its interface (computed at instantiation from
//!   the FMU's `resources/scene.xml` by the scene compiler), the variable look-up and the
//!   binding of every variable to a parameter, load, drive or probe; [`phase`]: the phases
//!   of an instance.
//! - [`pack`]: a scene text → checked start values, model description and the FMU's files,
//!   zipped with the binary (the one packer of `cargo xtask fmu` and the Python toolkit);
//!   [`pack_abi`] its C exports for the Python packer.

pub mod binding;
pub mod boundary;
pub mod failure;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod logging;
pub mod pack;
pub mod pack_abi;
pub mod phase;
pub mod serialize;
pub mod states;
pub mod xml;

pub use fmi2::api::*;

/// `modelIdentifier` of every scene FMU: one binary serves them all.
pub const MODEL_IDENTIFIER: &str = "quatbeam";

/// The log categories of every front end: name and description.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Warnings: the call succeeded with a caveat."),
    ("logStatusDiscard", "A communication step that could not be completed (Newton failure after halving)."),
    ("logStatusError", "Refused calls: illegal call sequence, bad value reference, invalid value, bad pointer."),
    ("logStatusFatal", "Internal failures (a caught panic)."),
    ("logCalls", "Every FMI call with its arguments."),
    ("logSolver", "Per communication step: internal steps, Newton iterations, halvings."),
    ("logAll", "All of the above."),
];
