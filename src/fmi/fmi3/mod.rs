//! The FMI 3.0 co-simulation front end over the version-neutral instance
//! ([`super::instance`]): everything that says `fmi3`.
//! - [`api`]: the 75 exported C functions of `fmi3Functions.h`, one boundary (`call`) for
//!   instance, state and panic checks, fmi3DoStep with intermediate update and early return;
//!   [`ffi`]: the C types; [`layout`]: the FMI 3 variables of an interface (the shape as
//!   arrays);
//! - [`logger`]: the host's `logMessage` callback; [`state`]: which function is allowed in
//!   which state (the FMI 3 co-simulation state machine without event mode, as data);
//! - [`model_description`]: the FMI 3.0 `modelDescription.xml` of a scene (serde), from the
//!   same interface as FMI 2's: the same variables, names and value references.

pub mod api;
pub mod ffi;
pub mod layout;
pub mod logger;
pub mod model_description;
pub mod state;
