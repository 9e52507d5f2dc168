//! The exported FMI 2.0 co-simulation C API: all 34 functions of `fmi2Functions.h`.
//!
//! Each export is a few lines around `call`, the one boundary that checks the component
//! pointer, the call state (the mask table of `state.rs`), runs the body inside
//! `catch_unwind`, and turns a [`Failure`] (an instance error or an fmi2 call error) into its
//! status and a log message prefixed with the function name. Pointers become slices and
//! references only through `ffi.rs`.
//!
//! # Safety (all exports)
//! The FMI 2.0 calling contract: `c` is NULL or a component returned by [`fmi2Instantiate`]
//! and not yet freed, used by one thread at a time; every non-NULL array argument has the
//! announced number of elements; every non-NULL string is NUL-terminated; FMU states are
//! NULL or were made by this FMU and not yet freed.

#![allow(non_snake_case)] // the names and parameters are those of fmi2Functions.h

use super::failure::{status, WORDS};
use super::ffi::*;
use super::logger::Logger;
use super::state::Func;
use crate::fmi::binding::{SceneInterface, Value};
use crate::fmi::boundary::{guard, Guarded};
use crate::fmi::failure::{Failure, StatusGetter};
use crate::fmi::instance::Core;
use crate::fmi::logging::c_string;
use crate::fmi::states::States;
use crate::fmi::{serialize, MODEL_IDENTIFIER};
use crate::runtime::BuildCache;
use crate::scene::interface::Kind;
use std::ffi::CString;
use std::panic::catch_unwind;
use std::path::PathBuf;
use std::ptr::null_mut;

pub use crate::fmi::boundary::resource_path;

/// One FMU instance (the `fmi2Component` behind the opaque pointer).
pub struct Instance {
    logger: Logger,
    /// The scene (interface and binding), read from `resources/scene.xml` at instantiation.
    si: std::sync::Arc<SceneInterface>,
    core: Core,
    /// Strings handed out by fmi2GetString, kept alive until the next fmi2GetString.
    strings: Vec<CString>,
    /// `resources/` of the unzipped FMU, if the host said where it is.
    resources: Option<PathBuf>,
    /// The simulation last built for an FMU state (fmi2SetFMUstate, fmi2DeSerializeFMUstate),
    /// reused for states of the same parameters.
    builds: BuildCache<Vec<Value>>,
    /// The FMU states this instance handed out and the host has not freed (a pointer not
    /// in here is refused without being read; fmi2FreeInstance frees what is left).
    states: States,
}

// The instance may move between threads between calls (containers step members from worker
// threads); nothing in it is tied to a thread.
const _: fn() = || {
    fn assert_send<T: Send>() {}
    assert_send::<Instance>();
};

/// What a call body returns: its status, or why it failed.
type Outcome<T> = Result<T, Failure>;

/// The boundary every instance-bound export goes through: component non-NULL, the call
/// allowed in the phase (`state.rs`), the panic guard; a failure is logged with the function
/// name and answered by its status.
fn call(c: fmi2Component, func: Func, body: impl FnOnce(&mut Instance) -> Outcome<fmi2Status>) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: a non-NULL component comes from fmi2Instantiate (Box::into_raw) and is valid
    // until fmi2FreeInstance; the host calls one instance from one thread at a time.
    let inst = unsafe { &mut *c.cast::<Instance>() };
    match guard(inst, |i| &mut i.core.phase, |p| func.allowed_in(p), body) {
        Guarded::Done(status) => status,
        Guarded::Refused(failure) => {
            let status = status(&failure);
            inst.logger.status(status, &format!("{}: {}", func.name(), failure.message(&inst.si, &WORDS)));
            status
        }
        Guarded::Panicked(message) => {
            inst.logger.status(
                fmi2Status::fmi2Error,
                &format!(
                    "{}: internal error (panic: {message}); the instance accepts only {} now",
                    func.name(),
                    WORDS.after_panic
                ),
            );
            fmi2Status::fmi2Error
        }
    }
}

/// Logs a call under `logCalls` (the message is built only if that category is on).
fn trace(inst: &Instance, f: impl FnOnce() -> String) {
    if inst.logger.enabled("logCalls") {
        inst.logger.log(fmi2Status::fmi2OK, "logCalls", &f());
    }
}

fn index(si: &SceneInterface, kind: Kind, vr: fmi2ValueReference) -> Outcome<usize> {
    si.lookup(kind, vr).ok_or(Failure::UnknownReference { vr, kind })
}

// ------------------------------------------------------------------ no instance

/// `fmi2GetTypesPlatform`: "default".
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: "2.0".
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: checks the type, reads the scene (`resources/scene.xml`, or the
/// built-in default scene), checks the GUID against the scene's interface, copies the name;
/// NULL on refusal (logged).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(|| {
        if functions.is_null() || !functions.is_aligned() {
            return null_mut();
        }
        // SAFETY: checked non-NULL and aligned; the host owns the struct for the call.
        let f = unsafe { *functions };
        // SAFETY (the three strings): NULL or NUL-terminated, per the contract.
        let name = unsafe { string(instanceName, "instanceName") };
        let logger = Logger::new(f.logger, f.componentEnvironment, name.as_deref().unwrap_or("?"), loggingOn != 0);
        let refuse = |msg: String| {
            logger.status(fmi2Status::fmi2Error, &format!("fmi2Instantiate: {msg}"));
            null_mut()
        };
        if let Err(e) = name {
            return refuse(e.to_string());
        }
        if fmuType != fmi2CoSimulation {
            return refuse(format!(
                "fmuType = {fmuType} is not supported: {MODEL_IDENTIFIER} implements co-simulation only (fmi2CoSimulation = 1)"
            ));
        }
        let guid = match unsafe { string(fmuGUID, "fmuGUID") } {
            Ok(g) => g,
            Err(e) => return refuse(e.to_string()),
        };
        let resources = unsafe { string(fmuResourceLocation, "fmuResourceLocation") }.ok().and_then(|s| resource_path(&s));
        let si = match SceneInterface::load(resources.as_deref(), &guid) {
            Ok(si) => si,
            Err(e) => return refuse(e.to_string()),
        };
        let inst = Box::new(Instance {
            logger,
            core: Core::new(si.clone()),
            si,
            strings: Vec::new(),
            resources,
            builds: BuildCache::default(),
            states: States::default(),
        });
        trace(&inst, || {
            let at = match &inst.resources {
                Some(p) => format!("resources at {}", p.display()),
                None => "no resources location (the built-in scene)".to_owned(),
            };
            format!("fmi2Instantiate: scene {}, {at}", inst.si.iface.scene.name)
        });
        Box::into_raw(inst).cast()
    });
    result.unwrap_or(null_mut())
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: made by Box::into_raw in fmi2Instantiate; the host frees it once.
        drop(unsafe { Box::from_raw(c.cast::<Instance>()) });
    });
}

// ------------------------------------------------------------------ set-up and phases

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    call(c, Func::SetDebugLogging, |inst| {
        let cats = unsafe { slice(categories, nCategories, "categories") }?;
        let names = cats.iter().map(|&p| unsafe { string(p, "categories[i]") }).collect::<Result<Vec<_>, _>>()?;
        inst.logger.set_categories(loggingOn != 0, &names).map_err(Failure::Category)?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    call(c, Func::SetupExperiment, |inst| {
        let stop = (stopTimeDefined != 0).then_some(stopTime);
        inst.core.setup_experiment(startTime, stop)?;
        inst.core.set_host_tolerance((toleranceDefined != 0).then_some(tolerance));
        trace(inst, || {
            let stop = stop.map_or("undefined".to_owned(), |s| s.to_string());
            match toleranceDefined != 0 {
                true => format!(
                    "fmi2SetupExperiment: startTime = {startTime}, stopTime = {stop}; the host's relative tolerance {tolerance} sets the step error tolerance if the parameter stepTolerance switches error control on (stepTolerance > 0), else the steps stay fixed at maxStep"
                ),
                false => format!("fmi2SetupExperiment: startTime = {startTime}, stopTime = {stop}"),
            }
        });
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, Func::EnterInitializationMode, |inst| {
        inst.core.enter_initialization();
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2ExitInitializationMode`: validates the parameters, builds the model, computes the
/// initial state. On a refused parameter the instance stays in initialisation mode.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, Func::ExitInitializationMode, |inst| {
        inst.core.exit_initialization()?;
        trace(inst, || format!("fmi2ExitInitializationMode: model built, t = {}", inst.core.time));
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2Terminate`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    call(c, Func::Terminate, |inst| {
        inst.core.terminate();
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2Reset`: back to the instantiated state with every start value.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    call(c, Func::Reset, |inst| {
        inst.core = Core::new(inst.si.clone());
        inst.strings.clear();
        Ok(fmi2Status::fmi2OK)
    })
}

// ------------------------------------------------------------------ getters and setters

fn get_values<T>(
    inst: &mut Instance,
    kind: Kind,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    mut convert: impl FnMut(&mut Instance, Value) -> T,
) -> Outcome<fmi2Status> {
    // SAFETY: arrays of nvr elements per the contract, checked for NULL.
    let vrs = unsafe { slice(vr, nvr, "vr") }?;
    let out = unsafe { slice_mut(value, nvr, "value") }?;
    for (k, &r) in vrs.iter().enumerate() {
        let i = index(&inst.si, kind, r)?;
        let v = inst.core.get(i)?;
        out[k] = convert(inst, v);
    }
    Ok(fmi2Status::fmi2OK)
}

fn set_values<T: Copy>(
    inst: &mut Instance,
    kind: Kind,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> Outcome<Value>,
) -> Outcome<fmi2Status> {
    // SAFETY: arrays of nvr elements per the contract, checked for NULL.
    let vrs = unsafe { slice(vr, nvr, "vr") }?;
    let vals = unsafe { slice(value, nvr, "value") }?;
    // walked by Core::set (checked, then made): no buffer of the assignments
    let si = std::sync::Arc::clone(&inst.si);
    let assignments = vrs.iter().zip(vals).map(|(&r, &x)| -> Outcome<_> { Ok((index(&si, kind, r)?, convert(x)?)) });
    trace(inst, || {
        let list: Vec<String> =
            assignments.clone().filter_map(Result::ok).map(|(i, v)| format!("{} = {v}", si.variables()[i].name)).collect();
        format!("fmi2Set{}: {}", kind.name(), list.join(", "))
    });
    inst.core.set(assignments)?;
    Ok(fmi2Status::fmi2OK)
}

/// `fmi2GetReal`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    call(c, Func::GetReal, |inst| {
        get_values(inst, Kind::Real, vr, nvr, value, |_, v| if let Value::Real(x) = v { x } else { f64::NAN })
    })
}

/// `fmi2GetInteger`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    call(c, Func::GetInteger, |inst| {
        get_values(inst, Kind::Integer, vr, nvr, value, |_, v| if let Value::Integer(x) = v { x } else { 0 })
    })
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call(c, Func::GetBoolean, |inst| {
        get_values(inst, Kind::Boolean, vr, nvr, value, |_, v| match v {
            Value::Boolean(true) => fmi2True,
            _ => fmi2False,
        })
    })
}

/// `fmi2GetString`: the pointers stay valid until the next fmi2GetString on this instance.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    call(c, Func::GetString, |inst| {
        inst.strings.clear();
        get_values(inst, Kind::String, vr, nvr, value, |inst, v| {
            let s = if let Value::String(s) = v { c_string(&s) } else { CString::default() };
            // The CString's heap buffer does not move when the Vec grows.
            let p = s.as_ptr();
            inst.strings.push(s);
            p
        })
    })
}

/// `fmi2SetReal`: NaN and infinity are refused; all values are checked before any is set.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    call(c, Func::SetReal, |inst| set_values(inst, Kind::Real, vr, nvr, value, |x| Ok(Value::Real(x))))
}

/// `fmi2SetInteger`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    call(c, Func::SetInteger, |inst| set_values(inst, Kind::Integer, vr, nvr, value, |x| Ok(Value::Integer(x))))
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    call(c, Func::SetBoolean, |inst| set_values(inst, Kind::Boolean, vr, nvr, value, |x| Ok(Value::Boolean(x != 0))))
}

/// `fmi2SetString`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    call(c, Func::SetString, |inst| {
        set_values(inst, Kind::String, vr, nvr, value, |p| {
            // SAFETY: NULL or NUL-terminated per the contract.
            Ok(Value::String(unsafe { string(p, "value[i]") }?))
        })
    })
}

// ------------------------------------------------------------------ FMU state

/// `fmi2GetFMUstate`: the instance's values, phase and times and the physical state of its
/// model (not the solver workspace).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    call(c, Func::GetFMUstate, |inst| {
        let slot = unsafe { out(FMUstate, "FMUstate") }?;
        let saved = inst.core.save();
        inst.states.store(slot, saved)?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2SetFMUstate`: the instance becomes the stored state (including its call state); a
/// state of another scene is refused.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    call(c, Func::SetFMUstate, |inst| {
        let state = inst.states.get(FMUstate)?;
        inst.core.restore(&state.saved, &mut inst.builds)?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2FreeFMUstate`: frees `*FMUstate` and sets it to NULL (NULL is a no-op); a state of
/// another instance or one freed already is refused.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    call(c, Func::FreeFMUstate, |inst| {
        let slot = unsafe { out(FMUstate, "FMUstate") }?;
        inst.states.free(slot)?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    call(c, Func::SerializedFMUstateSize, |inst| {
        let state = inst.states.get_mut(FMUstate)?;
        let size = unsafe { out(size, "size") }?;
        *size = state.encoded()?.len();
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    call(c, Func::SerializeFMUstate, |inst| {
        let state = inst.states.get_mut(FMUstate)?;
        let bytes = state.encoded()?;
        if size < bytes.len() {
            return Err(Failure::BufferTooSmall { size, needed: bytes.len() });
        }
        let buf = unsafe { slice_mut(serializedState.cast::<u8>(), size, "serializedState") }?;
        buf[..bytes.len()].copy_from_slice(bytes);
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2DeSerializeFMUstate`: corrupted or truncated input is refused, nothing changes.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    call(c, Func::DeSerializeFMUstate, |inst| {
        let bytes = unsafe { slice(serializedState.cast::<u8>(), size, "serializedState") }?;
        let slot = unsafe { out(FMUstate, "FMUstate") }?;
        let saved = serialize::decode(bytes, &inst.si, &mut inst.builds).map_err(|error| Failure::Decode { size, error })?;
        inst.states.store(slot, saved)?;
        Ok(fmi2Status::fmi2OK)
    })
}

// ------------------------------------------------------------------ derivatives

/// `fmi2GetDirectionalDerivative`: not provided (providesDirectionalDerivative = false).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    call(c, Func::GetDirectionalDerivative, |_| Err(Failure::NoDirectionalDerivatives))
}

/// `fmi2SetRealInputDerivatives`: first derivatives of Real inputs for the next step.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    call(c, Func::SetRealInputDerivatives, |inst| {
        let vrs = unsafe { slice(vr, nvr, "vr") }?;
        let orders = unsafe { slice(order, nvr, "order") }?;
        let values = unsafe { slice(value, nvr, "value") }?;
        let si = std::sync::Arc::clone(&inst.si);
        inst.core.set_slopes(
            vrs.iter().zip(orders).zip(values).map(|((&r, &o), &d)| -> Outcome<_> { Ok((index(&si, Kind::Real, r)?, o, d)) }),
        )?;
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2GetRealOutputDerivatives`: not provided (maxOutputDerivativeOrder = 0).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    call(c, Func::GetRealOutputDerivatives, |_| Err(Failure::NoOutputDerivatives))
}

// ------------------------------------------------------------------ stepping

/// `fmi2DoStep`: internal steps of at most `maxStep` landing exactly on t + h; fmi2Discard
/// (state at the last completed internal step, fmi2Terminated = true) if the solver fails.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    call(c, Func::DoStep, |inst| {
        let summary = inst.core.do_step(currentCommunicationPoint, communicationStepSize)?;
        if inst.logger.enabled("logSolver") {
            inst.logger.log(fmi2Status::fmi2OK, "logSolver", &format!("fmi2DoStep: {summary}"));
        }
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2CancelStep`: fmi2DoStep never returns fmi2Pending, so there is nothing to cancel.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    call(c, Func::CancelStep, |_| Err(Failure::NoAsynchronousStep))
}

/// `fmi2GetStatus`: nothing to report (no asynchronous steps).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    call(c, Func::GetStatus, |_| {
        let _ = unsafe { out(value, "value") }?;
        Err(Failure::StatusKind { kind: s, getter: StatusGetter::Status })
    })
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    call(c, Func::GetRealStatus, |inst| {
        let value = unsafe { out(value, "value") }?;
        if s != fmi2LastSuccessfulTime {
            return Err(Failure::StatusKind { kind: s, getter: StatusGetter::Real });
        }
        *value = inst.core.last_successful_time;
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2GetIntegerStatus`: no Integer status kinds exist.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status {
    call(c, Func::GetIntegerStatus, |_| {
        let _ = unsafe { out(value, "value") }?;
        Err(Failure::StatusKind { kind: s, getter: StatusGetter::Integer })
    })
}

/// `fmi2GetBooleanStatus`: fmi2Terminated (true after a discarded step).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    call(c, Func::GetBooleanStatus, |inst| {
        let value = unsafe { out(value, "value") }?;
        if s != fmi2Terminated {
            return Err(Failure::StatusKind { kind: s, getter: StatusGetter::Boolean });
        }
        *value = if inst.core.terminated { fmi2True } else { fmi2False };
        Ok(fmi2Status::fmi2OK)
    })
}

/// `fmi2GetStringStatus`: no asynchronous step, so no pending status.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
    call(c, Func::GetStringStatus, |_| {
        let _ = unsafe { out(value, "value") }?;
        Err(Failure::StatusKind { kind: s, getter: StatusGetter::String })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::phase::Phase;

    #[test]
    fn the_boundary_catches_panics() {
        let si = SceneInterface::default_scene().expect("default scene");
        let mut inst = Instance {
            logger: Logger::new(None, null_mut(), "t", false),
            core: Core::new(si.clone()),
            si,
            strings: Vec::new(),
            resources: None,
            builds: BuildCache::default(),
            states: States::default(),
        };
        let c: fmi2Component = (&mut inst as *mut Instance).cast();
        let status = call(c, Func::Reset, |_| panic!("boom"));
        assert_eq!(status, fmi2Status::fmi2Error);
        assert_eq!(inst.core.phase, Phase::Error);
        // Reset is allowed from the error state and recovers.
        assert_eq!(unsafe { fmi2Reset(c) }, fmi2Status::fmi2OK);
        assert_eq!(inst.core.phase, Phase::Instantiated);
    }
}
