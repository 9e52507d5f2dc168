//! The FMI 2.0 co-simulation front end: the only module with `unsafe`.
//!
//! Layers, each using only the one below:
//! - [`api`]: the 34 exported C functions, one boundary ([`api`]'s `call`) for pointer, state
//!   and panic checks; [`ffi`] holds the C types and checked pointer helpers.
//! - [`instance`]: the FMI-version-neutral instance (values, phase, time, the simulation),
//!   operations returning values or failures with messages; [`serialize`] its byte format.
//! - [`scene`]: the scene an instance runs: its interface, computed at fmi2Instantiate from
//!   the FMU's `resources/scene.xml` by [`crate::scene`] (the code that also wrote the FMU's
//!   modelDescription.xml), the binding of every variable to a parameter, load, drive or
//!   probe, and the running simulation.
//! - [`variables`]: the default scene's table compiled in by `build.rs` (the GUID the
//!   built-in scene answers to); [`state`]: the allowed-state masks.

pub mod api;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod scene;
pub mod serialize;
pub mod state;
pub mod variables;

pub use api::*;
