//! Why a call of any front end fails, and its words: each front end gives its [`Words`] (the
//! names of its functions, status arguments and types), so a message names what the host
//! can call (FMI 2: fmi2Reset, fmi2LastSuccessfulTime; FMI 3: fmi3Reset, lastSuccessfulTime).

use super::binding::SceneInterface;
use super::boundary::PointerError;
use super::instance::{InstanceError, NotSettable, Severity, TIME_EPS};
use super::logging::UnknownCategory;
use super::serialize::DecodeError;
use crate::scene::interface::Kind;

/// The vocabulary of one FMI version, for messages.
pub struct Words {
    /// The reset function (`fmi2Reset`).
    pub reset: &'static str,
    /// The function that restores an FMU state (`fmi2SetFMUstate`).
    pub set_state: &'static str,
    /// The function that tells the size of a serialised state.
    pub state_size: &'static str,
    /// How the FMU reports where a failed step left it.
    pub failed_step: &'static str,
    /// What is left to call after a caught panic.
    pub after_panic: &'static str,
    /// The type name of a variable kind in this version (`Real` / `Float64`).
    pub type_name: fn(Kind) -> &'static str,
}

/// Which status getter of FMI 2 was asked for a kind it does not answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StatusGetter {
    /// fmi2GetStatus
    Status,
    Real,
    Integer,
    Boolean,
    String,
}

/// A failed call.
#[derive(Debug)]
pub enum Failure {
    /// The function is not allowed in the instance's phase.
    IllegalCall,
    Pointer(PointerError),
    Category(UnknownCategory),
    /// No variable of this type has this value reference.
    UnknownReference {
        vr: u32,
        kind: Kind,
    },
    /// A getter or setter of a type no variable of this FMU has (FMI 3: Float32, Int8, ...).
    NoVariablesOfType {
        vr: u32,
        type_name: &'static str,
    },
    /// FMI 3: `nValues` does not match the variables (each of them a scalar).
    ValueCount {
        n_values: usize,
        expected: usize,
    },
    StateNull,
    /// An FMU state pointer that is not a live state of this instance.
    NotOurState,
    /// Memory for an FMU state could not be allocated.
    OutOfMemory,
    /// The serialisation buffer is too small.
    BufferTooSmall {
        size: usize,
        needed: usize,
    },
    /// Deserialising `size` bytes refused.
    Decode {
        size: usize,
        error: DecodeError,
    },
    NoDirectionalDerivatives,
    NoOutputDerivatives,
    NoAsynchronousStep,
    /// FMI 2 status getters.
    StatusKind {
        kind: i32,
        getter: StatusGetter,
    },
    /// A function of an interface type or mode this FMU does not offer (model exchange,
    /// scheduled execution, event mode, clocks, configuration mode): why, in words.
    NotSupported(&'static str),
    /// The instance refused or failed the operation.
    Instance(InstanceError),
}

impl From<InstanceError> for Failure {
    fn from(e: InstanceError) -> Failure {
        Failure::Instance(e)
    }
}

impl From<PointerError> for Failure {
    fn from(e: PointerError) -> Failure {
        Failure::Pointer(e)
    }
}

impl Failure {
    /// A discarded step (else the call is refused: an error).
    pub fn is_discard(&self) -> bool {
        matches!(self, Failure::Instance(e) if e.severity() == Severity::Discard)
    }

    /// The message the call logs (without the function name), variables named from `si`.
    pub fn message(&self, si: &SceneInterface, w: &Words) -> String {
        match self {
            Failure::IllegalCall => "Illegal call sequence.".into(),
            Failure::Pointer(e) => e.to_string(),
            Failure::Category(e) => e.to_string(),
            Failure::UnknownReference { vr, kind } => {
                format!("unknown value reference {vr}: no {} variable has it", (w.type_name)(*kind))
            }
            Failure::NoVariablesOfType { vr, type_name } => {
                format!("unknown value reference {vr}: this FMU has no {type_name} variables")
            }
            Failure::ValueCount { n_values, expected } => {
                format!("nValues = {n_values} but the variables asked for have {expected} values (each is a scalar)")
            }
            Failure::StateNull => "argument FMUstate is NULL".into(),
            Failure::NotOurState => {
                "argument FMUstate is not an FMU state of this instance (made by another instance, or freed already)".into()
            }
            Failure::OutOfMemory => "out of memory: the FMU state cannot be allocated; free states that are no longer needed".into(),
            Failure::BufferTooSmall { size, needed } => {
                format!("size = {size} is too small: the state needs {needed} bytes ({})", w.state_size)
            }
            Failure::Decode { size, error } => format!("the serialized state ({size} bytes) is refused: {error}"),
            Failure::NoDirectionalDerivatives => {
                "not provided by this FMU (providesDirectionalDerivative = \"false\")".into()
            }
            Failure::NoOutputDerivatives => "output derivatives are not provided (maxOutputDerivativeOrder = \"0\")".into(),
            Failure::NoAsynchronousStep => "no asynchronous step is running".into(),
            Failure::StatusKind { kind, getter } => match getter {
                StatusGetter::Status => format!(
                    "status kind {kind} is not available: fmi2DoStep never returns fmi2Pending (use fmi2GetRealStatus / fmi2GetBooleanStatus)"
                ),
                StatusGetter::Real => format!("status kind {kind} has no Real value (only fmi2LastSuccessfulTime = 2)"),
                StatusGetter::Integer => format!("status kind {kind} has no Integer value"),
                StatusGetter::Boolean => format!("status kind {kind} has no Boolean value (only fmi2Terminated = 3)"),
                StatusGetter::String => {
                    format!("status kind {kind} is not available: fmi2DoStep never returns fmi2Pending")
                }
            },
            Failure::NotSupported(why) => format!("not supported by this FMU: {why}"),
            Failure::Instance(e) => instance_message(e, si, w),
        }
    }
}

/// An instance error in the words of a version.
fn instance_message(e: &InstanceError, si: &SceneInterface, w: &Words) -> String {
    let var = |i: &usize| si.describe(*i);
    match e {
        InstanceError::Param(e) => e.to_string(),
        InstanceError::Build(e) => e.to_string(),
        InstanceError::Init(e) => e.to_string(),
        InstanceError::StartTime(start) => format!("startTime = {start} must be finite"),
        InstanceError::StopTime { stop, start } => format!("stopTime = {stop} must be finite and >= startTime = {start}"),
        InstanceError::NotAnOutput(i) => format!("{} is not an output", var(i)),
        InstanceError::NoModelFor(i) => format!("{}: no model has been built (a previous error?)", var(i)),
        InstanceError::NoModel => "no model (a previous error?)".into(),
        InstanceError::NotSupported(port) => format!("{} is not a supported node", si.iface.scene.ports[*port].name),
        InstanceError::NotSettable { var: i, why } => {
            let why = match why {
                NotSettable::TunableNow => {
                    "a tunable parameter can be changed only before initialisation or between steps".to_owned()
                }
                NotSettable::FixedAfterInit(phase) => format!(
                    "it is a fixed parameter (it defines the model) and the FMU has left initialisation (state {phase}); use {} to change it",
                    w.reset
                ),
                NotSettable::Output => "it is an output".to_owned(),
                NotSettable::Independent => "it is the independent variable".to_owned(),
                NotSettable::Other => "it cannot be set".to_owned(),
            };
            format!("cannot set {}: {why}", var(i))
        }
        InstanceError::NotFinite { var: i, value } => format!("{} = {value} refused: values must be finite; nothing was set", var(i)),
        InstanceError::NotAnInput(i) => format!("{} is not an input", var(i)),
        InstanceError::DerivativeOrder { var: i, order } => {
            format!("{}: derivative order {order} is not supported (only 1: inputs are interpolated linearly)", var(i))
        }
        InstanceError::DerivativeNotFinite { var: i, value } => format!("{}: derivative {value} refused: must be finite", var(i)),
        InstanceError::StepSize(h) => format!("communicationStepSize = {h} must be finite and > 0"),
        InstanceError::CommunicationPoint { expected, given } => format!(
            "expected currentCommunicationPoint = {expected:.17} but was {given:.17} (relative tolerance {TIME_EPS:e}); to go back in time use {}",
            w.set_state
        ),
        InstanceError::PastStop { target, stop } => {
            format!("currentCommunicationPoint + communicationStepSize = {target:.17} is past stopTime = {stop:.17}")
        }
        InstanceError::StepRefused(e) => e.to_string(),
        InstanceError::ForeignState { found, expected } => format!(
            "the FMU state belongs to another scene or interface (GUID {found}; this instance runs {expected}); nothing was changed"
        ),
        InstanceError::Restore(e) => format!("the FMU state is refused: {e}; nothing was changed"),
        InstanceError::StepFailed { t, target, error, last_successful_time } => format!(
            "the step from t = {t} to t = {target} failed: {error}. The FMU holds the state at t = {last_successful_time} {}; roll back with {}, e.g. to retry with a smaller maxStep",
            w.failed_step, w.set_state
        ),
    }
}
