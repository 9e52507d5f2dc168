//! The FMI 2 words of a failed call ([`crate::fmi::failure::Failure`]) and its status.

use super::ffi::fmi2Status;
use crate::fmi::failure::{Failure, Words};
use crate::scene::interface::Kind;

/// FMI 2 names in messages.
pub const WORDS: Words = Words {
    reset: "fmi2Reset",
    set_state: "fmi2SetFMUstate",
    state_size: "fmi2SerializedFMUstateSize",
    failed_step: "(fmi2LastSuccessfulTime) and reports fmi2Terminated",
    after_panic: "fmi2Reset, fmi2SetFMUstate, fmi2Get* and fmi2FreeInstance",
    type_name: Kind::name,
};

/// The status a failed call returns.
pub fn status(f: &Failure) -> fmi2Status {
    if f.is_discard() {
        fmi2Status::fmi2Discard
    } else {
        fmi2Status::fmi2Error
    }
}
