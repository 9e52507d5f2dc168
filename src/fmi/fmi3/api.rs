//! The exported FMI 3.0 C API: every function of `fmi3Functions.h` (3.0.2), 75 in all.
//!
//! Co-simulation is implemented; model exchange and scheduled execution instantiate nothing
//! (NULL, logged), and the functions of modes the FMU does not have (event, configuration and
//! continuous-time mode, clocks) answer fmi3Error with "not supported by this FMU: ...".
//! Each instance-bound export is a few lines around `call`, the one boundary (instance
//! non-NULL, the call allowed in the state — `state.rs` —, the version-neutral panic guard),
//! which logs a failure with the function name in FMI 3 words. Pointers become slices and
//! references only through [`crate::fmi::boundary`].
//!
//! fmi3DoStep with a host `intermediateUpdate` callback advances in pieces of at most
//! maxStep and calls the host after each: the host may set inputs for the next piece
//! (`intermediateVariableSetRequested`) and read outputs, and ask for an early return when
//! the instance was made with `earlyReturnAllowed`. Without the callback the step is one
//! advance, exactly as fmi2DoStep's. No Rust reference to the instance is alive while the
//! host's callback runs (it calls back into this instance).
//!
//! # Safety (all exports)
//! The FMI 3.0 calling contract: `instance` is NULL or an instance returned by
//! [`fmi3InstantiateCoSimulation`] and not yet freed, used by one thread at a time; every
//! non-NULL array argument has the announced number of elements; every non-NULL string is
//! NUL-terminated; FMU states are NULL or were made by this FMU and not yet freed.

#![allow(non_snake_case)] // the names and parameters are those of fmi3Functions.h

use super::ffi::*;
use super::layout::Layout;
use super::logger::Logger;
use super::state::Func;
use crate::fmi::binding::{SceneInterface, Value};
use crate::fmi::boundary::{guard, out, slice, slice_mut, string, Guarded};
use crate::fmi::failure::{Failure, Words};
use crate::fmi::instance::{Core, InstanceError};
use crate::fmi::logging::{c_string, Environment};
use crate::fmi::states::States;
use crate::fmi::{serialize, MODEL_IDENTIFIER};
use crate::runtime::BuildCache;
use crate::scene::interface::{Causality, Kind};
use std::ffi::CString;
use std::panic::catch_unwind;
use std::path::PathBuf;
use std::ptr::null_mut;

/// The FMI 3 type name of a variable kind.
pub fn type_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Real => "Float64",
        Kind::Integer => "Int32",
        Kind::Boolean => "Boolean",
        Kind::String => "String",
    }
}

/// FMI 3 names in messages.
pub const WORDS: Words = Words {
    reset: "fmi3Reset",
    set_state: "fmi3SetFMUState",
    state_size: "fmi3SerializedFMUStateSize",
    failed_step: "(lastSuccessfulTime) and sets terminateSimulation",
    after_panic: "fmi3Reset, fmi3SetFMUState, fmi3Get* and fmi3FreeInstance",
    type_name,
};

/// Why the FMU has no event mode, for messages.
const NO_EVENT_MODE: &str = "event mode (hasEventMode = \"false\"): instantiate with eventModeUsed = false; after fmi3ExitInitializationMode the FMU is in step mode";

/// Inside fmi3DoStep's call of the host's intermediate update callback.
#[derive(Clone, Copy, Debug)]
struct Intermediate {
    /// The host may set inputs (intermediateVariableSetRequested).
    set_allowed: bool,
}

/// One FMU instance (the `fmi3Instance` behind the opaque pointer).
pub struct Instance {
    logger: Logger,
    si: std::sync::Arc<SceneInterface>,
    /// The FMI 3 variables of the scene (the shape as arrays).
    layout: std::sync::Arc<Layout>,
    core: Core,
    /// Strings handed out by fmi3GetString, kept alive until the next fmi3GetString.
    strings: Vec<CString>,
    resources: Option<PathBuf>,
    /// The simulation last built for an FMU state (reused for states of the same parameters).
    builds: BuildCache<Vec<Value>>,
    states: States,
    /// The host's intermediate update callback and the environment it is called with.
    intermediate_update: fmi3IntermediateUpdateCallback,
    environment: Environment,
    early_return_allowed: bool,
    /// Some while the host's intermediate update callback runs.
    intermediate: Option<Intermediate>,
}

const _: fn() = || {
    fn assert_send<T: Send>() {}
    assert_send::<Instance>();
};

type Outcome<T> = Result<T, Failure>;

fn status(f: &Failure) -> fmi3Status {
    if f.is_discard() {
        fmi3Status::fmi3Discard
    } else {
        fmi3Status::fmi3Error
    }
}

/// The boundary every instance-bound export goes through (the Rust reference to the instance
/// lives for this call only).
fn call<T>(instance: fmi3Instance, func: Func, body: impl FnOnce(&mut Instance) -> Outcome<T>) -> Result<T, fmi3Status> {
    if instance.is_null() {
        return Err(fmi3Status::fmi3Error);
    }
    // SAFETY: a non-NULL instance comes from fmi3InstantiateCoSimulation (Box::into_raw) and
    // is valid until fmi3FreeInstance; the host calls one instance from one thread at a time,
    // and no other reference to it is alive (fmi3DoStep holds none while the host's callback
    // runs).
    let inst = unsafe { &mut *instance.cast::<Instance>() };
    let intermediate = inst.intermediate.is_some();
    match guard(inst, |i| &mut i.core.phase, |p| func.allowed_in(p, intermediate), body) {
        Guarded::Done(value) => Ok(value),
        Guarded::Refused(failure) => {
            let status = status(&failure);
            inst.logger.status(status, &format!("{}: {}", func.name(), failure.message(&inst.si, &WORDS)));
            Err(status)
        }
        Guarded::Panicked(message) => {
            inst.intermediate = None;
            inst.logger.status(
                fmi3Status::fmi3Error,
                &format!(
                    "{}: internal error (panic: {message}); the instance accepts only {} now",
                    func.name(),
                    WORDS.after_panic
                ),
            );
            Err(fmi3Status::fmi3Error)
        }
    }
}

/// [`call`] for a body without a value: its status.
fn run(instance: fmi3Instance, func: Func, body: impl FnOnce(&mut Instance) -> Outcome<()>) -> fmi3Status {
    match call(instance, func, body) {
        Ok(()) => fmi3Status::fmi3OK,
        Err(status) => status,
    }
}

/// Logs a call under `logCalls` (the message is built only if that category is on).
fn trace(inst: &Instance, f: impl FnOnce() -> String) {
    if inst.logger.enabled("logCalls") {
        inst.logger.log(fmi3Status::fmi3OK, "logCalls", &f());
    }
}

// ------------------------------------------------------------------ no instance

/// `fmi3GetVersion`: "3.0".
#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const fmi3Char {
    c"3.0".as_ptr()
}

/// `fmi3InstantiateModelExchange`: not offered (co-simulation only); NULL, logged.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_interface_type(instanceEnvironment, logMessage, "fmi3InstantiateModelExchange", "model exchange")
}

/// `fmi3InstantiateScheduledExecution`: not offered (co-simulation only); NULL, logged.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_interface_type(instanceEnvironment, logMessage, "fmi3InstantiateScheduledExecution", "scheduled execution")
}

fn refuse_interface_type(
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    function: &str,
    what: &str,
) -> fmi3Instance {
    let _ = catch_unwind(|| {
        Logger::new(log, environment, false).status(
            fmi3Status::fmi3Error,
            &format!("{function}: {what} is not supported: {MODEL_IDENTIFIER} implements co-simulation only (fmi3InstantiateCoSimulation)"),
        )
    });
    null_mut()
}

/// `fmi3InstantiateCoSimulation`: reads the scene (`resources/scene.xml` under
/// `resourcePath`, or the built-in default scene), checks `instantiationToken` against the
/// scene's interface (the GUID of FMI 2), refuses `eventModeUsed` (no event mode) and
/// required intermediate variables that cannot be accessed in intermediate update mode;
/// NULL on refusal (logged).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let result = catch_unwind(|| {
        let logger = Logger::new(logMessage, instanceEnvironment, loggingOn != 0);
        let refuse = |msg: String| {
            logger.status(fmi3Status::fmi3Error, &format!("fmi3InstantiateCoSimulation: {msg}"));
            null_mut()
        };
        // SAFETY (the strings and the array): NULL or valid per the contract.
        if let Err(e) = unsafe { string(instanceName, "instanceName") } {
            return refuse(e.to_string());
        }
        if eventModeUsed != 0 {
            return refuse(format!("eventModeUsed = true is not supported: {NO_EVENT_MODE}"));
        }
        let token = match unsafe { string(instantiationToken, "instantiationToken") } {
            Ok(g) => g,
            Err(e) => return refuse(e.to_string()),
        };
        let required = match unsafe {
            slice(requiredIntermediateVariables, nRequiredIntermediateVariables, "requiredIntermediateVariables")
        } {
            Ok(r) => r.to_vec(),
            Err(e) => return refuse(e.to_string()),
        };
        // FMI 3 gives a file-system path (with a trailing separator), not a URI
        let resources = unsafe { string(resourcePath, "resourcePath") }.ok().filter(|s| !s.is_empty()).map(PathBuf::from);
        let si = match SceneInterface::load(resources.as_deref(), &token) {
            Ok(si) => si,
            Err(e) => return refuse(e.to_string().replace("fmuGUID", "instantiationToken")),
        };
        for vr in required {
            let ok = si.lookup(Kind::Real, vr).is_some_and(|i| intermediate_access(&si, i));
            if !ok {
                return refuse(format!(
                    "requiredIntermediateVariables: value reference {vr} is not a Float64 input or output (only those have intermediateUpdate = \"true\")"
                ));
            }
        }
        let inst = Box::new(Instance {
            logger,
            layout: std::sync::Arc::new(Layout::new(&si.iface)),
            core: Core::new(si.clone()),
            si,
            strings: Vec::new(),
            resources,
            builds: BuildCache::default(),
            states: States::default(),
            intermediate_update: intermediateUpdate,
            environment: Environment(instanceEnvironment),
            early_return_allowed: earlyReturnAllowed != 0,
            intermediate: None,
        });
        trace(&inst, || {
            format!(
                "fmi3InstantiateCoSimulation: scene {:?}, resources at {:?}, intermediate update {}, early return {}",
                inst.si.iface.scene.name,
                inst.resources,
                if inst.intermediate_update.is_some() { "on" } else { "off (held inputs)" },
                if inst.early_return_allowed { "allowed" } else { "not allowed" }
            )
        });
        Box::into_raw(inst).cast()
    });
    result.unwrap_or(null_mut())
}

/// Whether variable `i` can be accessed in intermediate update mode (it has
/// `intermediateUpdate="true"` in the model description): Float64 inputs and outputs.
pub fn intermediate_access(si: &SceneInterface, i: usize) -> bool {
    let v = &si.variables()[i];
    v.kind == Kind::Real && matches!(v.causality, Causality::Input | Causality::Output)
}

/// `fmi3FreeInstance`: frees the instance and every FMU state it still holds.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    if instance.is_null() {
        return;
    }
    let _ = catch_unwind(|| {
        // SAFETY: made by Box::into_raw in fmi3InstantiateCoSimulation; freed once.
        drop(unsafe { Box::from_raw(instance.cast::<Instance>()) });
    });
}

// ------------------------------------------------------------------ set-up and modes

/// `fmi3SetDebugLogging`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    run(instance, Func::SetDebugLogging, |inst| {
        let cats = unsafe { slice(categories, nCategories, "categories") }?;
        let names = cats.iter().map(|&p| unsafe { string(p, "categories[i]") }).collect::<Result<Vec<_>, _>>()?;
        inst.logger.set_categories(loggingOn != 0, &names).map_err(Failure::Category)
    })
}

/// `fmi3EnterInitializationMode`: the experiment's start and stop time and the host's tolerance,
/// at which the internal steps are error controlled (docs/accuracy.md).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    run(instance, Func::EnterInitializationMode, |inst| {
        let stop = (stopTimeDefined != 0).then_some(stopTime);
        inst.core.setup_experiment(startTime, stop)?;
        inst.core.set_host_tolerance((toleranceDefined != 0).then_some(tolerance));
        inst.core.enter_initialization();
        trace(inst, || {
            let stop = stop.map_or("undefined".to_owned(), |s| s.to_string());
            match toleranceDefined != 0 {
                true => format!(
                    "fmi3EnterInitializationMode: startTime = {startTime}, stopTime = {stop}; the host's relative tolerance {tolerance} sets the step error tolerance if the parameter stepTolerance switches error control on (stepTolerance > 0), else the steps stay fixed at maxStep"
                ),
                false => format!("fmi3EnterInitializationMode: startTime = {startTime}, stopTime = {stop}"),
            }
        });
        Ok(())
    })
}

/// `fmi3ExitInitializationMode`: validates the parameters, builds the model, computes the
/// initial state; the FMU is in step mode afterwards. On a refused parameter the instance
/// stays in initialisation mode.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    run(instance, Func::ExitInitializationMode, |inst| {
        inst.core.exit_initialization()?;
        trace(inst, || format!("fmi3ExitInitializationMode: model built, t = {}, step mode", inst.core.time));
        Ok(())
    })
}

/// `fmi3EnterEventMode`: no event mode.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    run(instance, Func::Unsupported("fmi3EnterEventMode"), |_| Err(Failure::NotSupported(NO_EVENT_MODE)))
}

/// `fmi3EnterStepMode`: only needed after event mode, which the FMU does not have.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    run(instance, Func::Unsupported("fmi3EnterStepMode"), |_| Err(Failure::NotSupported(NO_EVENT_MODE)))
}

/// `fmi3Terminate`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    run(instance, Func::Terminate, |inst| {
        inst.core.terminate();
        Ok(())
    })
}

/// `fmi3Reset`: back to the instantiated state with every start value.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    run(instance, Func::Reset, |inst| {
        inst.core = Core::new(inst.si.clone());
        inst.strings.clear();
        Ok(())
    })
}

// ------------------------------------------------------------------ getters and setters

/// The interface variable a setter of type `kind` sets for `vr` (arrays are outputs: their
/// first element, refused as an output).
fn settable_target(layout: &Layout, si: &SceneInterface, kind: Kind, vr: fmi3ValueReference) -> Outcome<usize> {
    layout.values(&si.iface, kind, vr).and_then(|v| v.first().copied()).ok_or(Failure::UnknownReference { vr, kind })
}

/// `nValues` must be the number of values of the variables asked for.
fn check_count(n_values: usize, expected: usize) -> Outcome<()> {
    if n_values == expected {
        Ok(())
    } else {
        Err(Failure::ValueCount { n_values, expected })
    }
}

/// In intermediate update mode only Float64 inputs (when the host was asked to set them) and
/// outputs are accessible.
fn intermediate_check(inst: &Instance, i: usize, set: bool) -> Outcome<()> {
    let Some(mode) = inst.intermediate else { return Ok(()) };
    let v = &inst.si.variables()[i];
    let ok = intermediate_access(&inst.si, i) && (!set || (mode.set_allowed && v.causality == Causality::Input));
    if ok {
        Ok(())
    } else {
        Err(Failure::NotSupported(
            "in intermediate update mode only Float64 outputs can be read and Float64 inputs set (when the FMU asks for them)",
        ))
    }
}

fn get_values<T>(
    inst: &mut Instance,
    kind: Kind,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T,
    n_values: usize,
    mut convert: impl FnMut(&mut Instance, Value) -> T,
) -> Outcome<()> {
    // SAFETY: arrays of nvr and nValues elements per the contract, checked for NULL.
    let vrs = unsafe { slice(vr, nvr, "valueReferences") }?;
    let layout = std::sync::Arc::clone(&inst.layout);
    let mut total = 0;
    for &r in vrs {
        total += layout.values(&inst.si.iface, kind, r).ok_or(Failure::UnknownReference { vr: r, kind })?.len();
    }
    // (the second pass below finds every value reference again: a look-up in a table)
    check_count(n_values, total)?;
    let out = unsafe { slice_mut(value, n_values, "values") }?;
    let mut k = 0;
    for &r in vrs {
        for &i in layout.values(&inst.si.iface, kind, r).unwrap_or_default() {
            intermediate_check(inst, i, false)?;
            let v = inst.core.get(i)?;
            out[k] = convert(inst, v);
            k += 1;
        }
    }
    Ok(())
}

fn set_values<T: Copy>(
    inst: &mut Instance,
    kind: Kind,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T,
    n_values: usize,
    convert: impl Fn(T) -> Outcome<Value>,
) -> Outcome<()> {
    check_count(n_values, nvr)?;
    // SAFETY: arrays of nvr elements per the contract, checked for NULL.
    let vrs = unsafe { slice(vr, nvr, "valueReferences") }?;
    let vals = unsafe { slice(value, nvr, "values") }?;
    // the settable variables are scalars (arrays are outputs: refused as such)
    for &r in vrs {
        intermediate_check(inst, settable_target(&inst.layout, &inst.si, kind, r)?, true)?;
    }
    // walked by Core::set (checked, then made): no buffer of the assignments
    let (layout, si) = (std::sync::Arc::clone(&inst.layout), std::sync::Arc::clone(&inst.si));
    let assignments =
        vrs.iter().zip(vals).map(|(&r, &x)| -> Outcome<_> { Ok((settable_target(&layout, &si, kind, r)?, convert(x)?)) });
    trace(inst, || {
        let list: Vec<String> =
            assignments.clone().filter_map(Result::ok).map(|(i, v)| format!("{} = {v:?}", si.variables()[i].name)).collect();
        format!("fmi3Set{}: {}", type_name(kind), list.join(", "))
    });
    inst.core.set(assignments)?;
    Ok(())
}

/// A getter or setter of a type no variable has: nothing to do for no value references,
/// else the first one is unknown.
fn no_such_type(vr: *const fmi3ValueReference, nvr: usize, type_name: &'static str) -> Outcome<()> {
    // SAFETY: an array of nvr elements per the contract, checked for NULL.
    let vrs = unsafe { slice(vr, nvr, "valueReferences") }?;
    match vrs.first() {
        None => Ok(()),
        Some(&vr) => Err(Failure::NoVariablesOfType { vr, type_name }),
    }
}

/// `fmi3GetFloat64`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    run(instance, Func::Get("fmi3GetFloat64"), |inst| {
        get_values(inst, Kind::Real, valueReferences, nValueReferences, values, nValues, |_, v| match v {
            Value::Real(x) => x,
            _ => f64::NAN,
        })
    })
}

/// `fmi3SetFloat64`: NaN and infinity are refused; all values are checked before any is set.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    run(instance, Func::Set("fmi3SetFloat64"), |inst| {
        set_values(inst, Kind::Real, valueReferences, nValueReferences, values, nValues, |x| Ok(Value::Real(x)))
    })
}

/// `fmi3GetInt32`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    run(instance, Func::Get("fmi3GetInt32"), |inst| {
        get_values(inst, Kind::Integer, valueReferences, nValueReferences, values, nValues, |_, v| match v {
            Value::Integer(x) => x,
            _ => 0,
        })
    })
}

/// `fmi3SetInt32`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    run(instance, Func::Set("fmi3SetInt32"), |inst| {
        set_values(inst, Kind::Integer, valueReferences, nValueReferences, values, nValues, |x| Ok(Value::Integer(x)))
    })
}

/// `fmi3GetBoolean`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    run(instance, Func::Get("fmi3GetBoolean"), |inst| {
        get_values(inst, Kind::Boolean, valueReferences, nValueReferences, values, nValues, |_, v| match v {
            Value::Boolean(true) => fmi3True,
            _ => fmi3False,
        })
    })
}

/// `fmi3SetBoolean`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    run(instance, Func::Set("fmi3SetBoolean"), |inst| {
        set_values(inst, Kind::Boolean, valueReferences, nValueReferences, values, nValues, |x| Ok(Value::Boolean(x != 0)))
    })
}

/// `fmi3GetString`: the pointers stay valid until the next fmi3GetString on this instance.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    run(instance, Func::Get("fmi3GetString"), |inst| {
        inst.strings.clear();
        get_values(inst, Kind::String, valueReferences, nValueReferences, values, nValues, |inst, v| {
            let s = if let Value::String(s) = v { c_string(&s) } else { CString::default() };
            // The CString's heap buffer does not move when the Vec grows.
            let p = s.as_ptr();
            inst.strings.push(s);
            p
        })
    })
}

/// `fmi3SetString`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    run(instance, Func::Set("fmi3SetString"), |inst| {
        set_values(inst, Kind::String, valueReferences, nValueReferences, values, nValues, |p| {
            // SAFETY: NULL or NUL-terminated per the contract.
            Ok(Value::String(unsafe { string(p, "values[i]") }?))
        })
    })
}

/// The getters and setters of the types no variable of this FMU has: no value references is
/// a successful no-op, any value reference is unknown (fmi3Error, logged).
macro_rules! no_variables_of_type {
    ($($get:ident $set:ident $t:ty, $name:literal;)*) => {$(
        #[doc = concat!("`", stringify!($get), "`: this FMU has no ", $name, " variables.")]
        ///
        /// # Safety
        /// See the module documentation.
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut $t,
            _nValues: usize,
        ) -> fmi3Status {
            run(instance, Func::Get(stringify!($get)), |_| no_such_type(valueReferences, nValueReferences, $name))
        }

        #[doc = concat!("`", stringify!($set), "`: this FMU has no ", $name, " variables.")]
        ///
        /// # Safety
        /// See the module documentation.
        #[no_mangle]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *const $t,
            _nValues: usize,
        ) -> fmi3Status {
            run(instance, Func::Set(stringify!($set)), |_| no_such_type(valueReferences, nValueReferences, $name))
        }
    )*};
}

no_variables_of_type! {
    fmi3GetFloat32 fmi3SetFloat32 fmi3Float32, "Float32";
    fmi3GetInt8 fmi3SetInt8 fmi3Int8, "Int8";
    fmi3GetUInt8 fmi3SetUInt8 fmi3UInt8, "UInt8";
    fmi3GetInt16 fmi3SetInt16 fmi3Int16, "Int16";
    fmi3GetUInt16 fmi3SetUInt16 fmi3UInt16, "UInt16";
    fmi3GetUInt32 fmi3SetUInt32 fmi3UInt32, "UInt32";
    fmi3GetInt64 fmi3SetInt64 fmi3Int64, "Int64";
}

/// Why `shape.points` cannot be set.
const POINTS_FIXED: &str =
    "configuration mode: shape.points is fixed by the scene file (<shape points=...>); change it there and pack the FMU again";

/// `fmi3GetUInt64`: the structural parameter `shape.points` of a scene with a `<shape>`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    run(instance, Func::Get("fmi3GetUInt64"), |inst| {
        check_count(nValues, nValueReferences)?;
        let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
        let out = unsafe { slice_mut(values, nValues, "values") }?;
        for (k, &r) in vrs.iter().enumerate() {
            match inst.layout.get(r) {
                Some(super::layout::Var::Points { n, .. }) => out[k] = *n as u64,
                _ => return Err(Failure::NoVariablesOfType { vr: r, type_name: "UInt64" }),
            }
        }
        Ok(())
    })
}

/// `fmi3SetUInt64`: `shape.points` is fixed by the scene file; there are no other UInt64
/// variables.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3UInt64,
    _nValues: usize,
) -> fmi3Status {
    run(instance, Func::Set("fmi3SetUInt64"), |inst| {
        let vrs = unsafe { slice(valueReferences, nValueReferences, "valueReferences") }?;
        match vrs.first() {
            None => Ok(()),
            Some(&r) if inst.layout.points_vr == Some(r) => Err(Failure::NotSupported(POINTS_FIXED)),
            Some(&vr) => Err(Failure::NoVariablesOfType { vr, type_name: "UInt64" }),
        }
    })
}

/// `fmi3GetBinary`: this FMU has no Binary variables.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    run(instance, Func::Get("fmi3GetBinary"), |_| no_such_type(valueReferences, nValueReferences, "Binary"))
}

/// `fmi3SetBinary`: this FMU has no Binary variables.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    run(instance, Func::Set("fmi3SetBinary"), |_| no_such_type(valueReferences, nValueReferences, "Binary"))
}

/// `fmi3GetClock`: this FMU has no clocks.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    run(instance, Func::Get("fmi3GetClock"), |_| no_such_type(valueReferences, nValueReferences, "Clock"))
}

/// `fmi3SetClock`: this FMU has no clocks.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    run(instance, Func::Set("fmi3SetClock"), |_| no_such_type(valueReferences, nValueReferences, "Clock"))
}

// ------------------------------------------------------------------ FMU state

/// `fmi3GetFMUState`: the instance's values, phase and times and the physical state of its
/// model (not the solver workspace).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    run(instance, Func::GetFMUState, |inst| {
        let slot = unsafe { out(FMUState, "FMUState") }?;
        let saved = inst.core.save();
        inst.states.store(slot, saved)
    })
}

/// `fmi3SetFMUState`: the instance becomes the stored state (including its call state); a
/// state of another scene is refused.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    run(instance, Func::SetFMUState, |inst| {
        let state = inst.states.get(FMUState)?;
        inst.core.restore(&state.saved, &mut inst.builds)?;
        Ok(())
    })
}

/// `fmi3FreeFMUState`: frees `*FMUState` and sets it to NULL (NULL is a no-op); a state of
/// another instance or one freed already is refused.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    run(instance, Func::FreeFMUState, |inst| {
        let slot = unsafe { out(FMUState, "FMUState") }?;
        inst.states.free(slot)
    })
}

/// `fmi3SerializedFMUStateSize`.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    run(instance, Func::SerializedFMUStateSize, |inst| {
        let state = inst.states.get_mut(FMUState)?;
        let size = unsafe { out(size, "size") }?;
        *size = state.encoded()?.len();
        Ok(())
    })
}

/// `fmi3SerializeFMUState`: the same bytes as fmi2SerializeFMUstate (one encoding).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    run(instance, Func::SerializeFMUState, |inst| {
        let state = inst.states.get_mut(FMUState)?;
        let bytes = state.encoded()?;
        if size < bytes.len() {
            return Err(Failure::BufferTooSmall { size, needed: bytes.len() });
        }
        let buf = unsafe { slice_mut(serializedState, size, "serializedState") }?;
        buf[..bytes.len()].copy_from_slice(bytes);
        Ok(())
    })
}

/// `fmi3DeserializeFMUState`: corrupted or truncated input is refused, nothing changes.
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    run(instance, Func::DeserializeFMUState, |inst| {
        let bytes = unsafe { slice(serializedState, size, "serializedState") }?;
        let slot = unsafe { out(FMUState, "FMUState") }?;
        let saved = serialize::decode(bytes, &inst.si, &mut inst.builds).map_err(|error| Failure::Decode { size, error })?;
        inst.states.store(slot, saved)
    })
}

// ------------------------------------------------------------------ derivatives

/// `fmi3GetDirectionalDerivative`: not provided (providesDirectionalDerivatives = false).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    run(instance, Func::GetDirectionalDerivative, |_| Err(Failure::NoDirectionalDerivatives))
}

/// `fmi3GetAdjointDerivative`: not provided (providesAdjointDerivatives = false).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    run(instance, Func::GetAdjointDerivative, |_| {
        Err(Failure::NotSupported("adjoint derivatives (providesAdjointDerivatives = \"false\")"))
    })
}

/// `fmi3GetOutputDerivatives`: not provided (maxOutputDerivativeOrder = 0).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> fmi3Status {
    run(instance, Func::GetOutputDerivatives, |_| Err(Failure::NoOutputDerivatives))
}

/// `fmi3GetNumberOfVariableDependencies`: not provided (the model description's
/// ModelStructure lists the dependencies).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    _valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
) -> fmi3Status {
    run(instance, Func::Unsupported("fmi3GetNumberOfVariableDependencies"), |_| Err(Failure::NotSupported(NO_DEPENDENCIES)))
}

/// `fmi3GetVariableDependencies`: not provided (see the model description's ModelStructure).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    _dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    _nDependencies: usize,
) -> fmi3Status {
    run(instance, Func::Unsupported("fmi3GetVariableDependencies"), |_| Err(Failure::NotSupported(NO_DEPENDENCIES)))
}

const NO_DEPENDENCIES: &str =
    "variable dependencies at run time (providesPerElementDependencies = \"false\"): the ModelStructure of modelDescription.xml lists them";

// ------------------------------------------------------------------ stepping

/// Where one piece of an fmi3DoStep ended.
enum Piece {
    /// The FMU's time after the piece.
    Reached(f64),
    /// A step failed: the time of the state the FMU holds.
    Failed(f64),
}

/// `fmi3DoStep`: internal steps of at most `maxStep` landing exactly on
/// currentCommunicationPoint + communicationStepSize; fmi3Discard with `terminateSimulation`
/// and `lastSuccessfulTime` (the state of the last completed internal step) if the solver
/// fails. With a host intermediate update callback the step goes in pieces of at most
/// maxStep, and the host is called after each (see the module documentation).
///
/// # Safety
/// See the module documentation.
#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let (t, h) = (currentCommunicationPoint, communicationStepSize);
    // the plan: the output arguments checked, the piece boundaries, the callback
    let plan = call(instance, Func::DoStep, |inst| {
        // SAFETY: single output arguments per the contract, checked for NULL.
        unsafe {
            out(eventHandlingNeeded, "eventHandlingNeeded")?;
            out(terminateSimulation, "terminateSimulation")?;
            out(earlyReturn, "earlyReturn")?;
            out(lastSuccessfulTime, "lastSuccessfulTime")?;
        }
        let pieces = match inst.intermediate_update {
            None => 1,
            Some(_) => pieces(inst, h),
        };
        Ok((pieces, inst.intermediate_update, inst.environment.0, inst.early_return_allowed))
    });
    let (n, callback, environment, can_return_early) = match plan {
        Ok(p) => p,
        Err(status) => return status,
    };
    let target = t + h;
    let mut from = t;
    let mut early = false;
    let mut result = fmi3Status::fmi3OK;
    let mut reached = t;
    for k in 0..n {
        let to = if k + 1 == n { target } else { t + h * (k + 1) as f64 / n as f64 };
        let piece = call(instance, Func::DoStep, |inst| match inst.core.do_step(from, to - from) {
            Ok(summary) => {
                if inst.logger.enabled("logSolver") {
                    inst.logger.log(fmi3Status::fmi3OK, "logSolver", &format!("fmi3DoStep: {summary}"));
                }
                Ok(Piece::Reached(inst.core.time))
            }
            Err(e @ InstanceError::StepFailed { .. }) => {
                let at = inst.core.last_successful_time;
                // logged as a discard, the step's outcome is written below
                let failure = Failure::Instance(e);
                inst.logger.status(fmi3Status::fmi3Discard, &format!("fmi3DoStep: {}", failure.message(&inst.si, &WORDS)));
                Ok(Piece::Failed(at))
            }
            Err(e) => Err(Failure::Instance(e)),
        });
        match piece {
            Ok(Piece::Reached(time)) => reached = time,
            Ok(Piece::Failed(time)) => {
                reached = time;
                result = fmi3Status::fmi3Discard;
                break;
            }
            // refused before any work (the first piece) or a panic: nothing is written
            Err(status) => return status,
        }
        let Some(callback) = callback else { break };
        let last = k + 1 == n;
        if let Err(status) = call(instance, Func::DoStep, |inst| {
            inst.intermediate = Some(Intermediate { set_allowed: !last });
            Ok(())
        }) {
            return status;
        }
        let (mut requested, mut when) = (fmi3False, reached);
        // SAFETY: the host's callback for this instance; no Rust reference to the instance is
        // alive (each `call` above ended); the two out-pointers are our locals.
        unsafe {
            callback(
                environment,
                reached,
                if last { fmi3False } else { fmi3True },
                fmi3True,
                fmi3True,
                if can_return_early && !last { fmi3True } else { fmi3False },
                &mut requested,
                &mut when,
            )
        };
        // back in step mode (the state check of `call` sees intermediate mode: clear it first)
        // SAFETY: as in `call`: a live instance, no other reference alive.
        unsafe { (*instance.cast::<Instance>()).intermediate = None };
        if can_return_early && !last && requested != 0 {
            early = true;
            break;
        }
        from = reached;
    }
    // SAFETY: checked non-NULL and aligned in the plan; host memory for this call.
    unsafe {
        *eventHandlingNeeded = fmi3False;
        *terminateSimulation = if result == fmi3Status::fmi3Discard { fmi3True } else { fmi3False };
        *earlyReturn = if early { fmi3True } else { fmi3False };
        *lastSuccessfulTime = reached;
    }
    result
}

/// Pieces of a step of `h` with intermediate updates: of at most maxStep (one in static mode
/// or without maxStep).
fn pieces(inst: &Instance, h: f64) -> usize {
    let max_step = inst.core.running.as_ref().and_then(|r| r.internal_step());
    match max_step {
        // as the core's count: a step that exceeds a multiple of maxStep by round-off only
        // takes that many pieces
        Some(m) if h.is_finite() && h > 0.0 => ((h / m) * (1.0 - 1e-9)).ceil().clamp(1.0, 100_000.0) as usize,
        _ => 1,
    }
}

// ------------------------------------------------------------------ what the FMU does not offer

/// Exports of modes and interface types this FMU does not have: each answers fmi3Error with
/// a logged "not supported by this FMU: ..." (the model description declares none of them).
macro_rules! not_supported {
    ($($name:ident ( $($arg:ident : $t:ty),* ) => $why:expr;)*) => {$(
        #[doc = concat!("`", stringify!($name), "`: not supported by this FMU (fmi3Error, logged with why).")]
        ///
        /// # Safety
        /// See the module documentation.
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            $(let _ = $arg;)*
            run(instance, Func::Unsupported(stringify!($name)), |_| Err(Failure::NotSupported($why)))
        }
    )*};
}

const CONFIGURATION: &str =
    "configuration mode: no structural parameter can be changed (shape.points, of a scene with a <shape>, is fixed by the scene file)";
const CLOCKS: &str = "clocks: the FMU has none";
const MODEL_EXCHANGE: &str = "model exchange: the FMU implements co-simulation only";
const SCHEDULED: &str = "scheduled execution: the FMU implements co-simulation only";

not_supported! {
    fmi3EnterConfigurationMode() => CONFIGURATION;
    fmi3ExitConfigurationMode() => CONFIGURATION;
    fmi3GetIntervalDecimal(valueReferences: *const fmi3ValueReference, nValueReferences: usize, intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) => CLOCKS;
    fmi3GetIntervalFraction(valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier) => CLOCKS;
    fmi3GetShiftDecimal(valueReferences: *const fmi3ValueReference, nValueReferences: usize, shifts: *mut fmi3Float64) => CLOCKS;
    fmi3GetShiftFraction(valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64) => CLOCKS;
    fmi3SetIntervalDecimal(valueReferences: *const fmi3ValueReference, nValueReferences: usize, intervals: *const fmi3Float64) => CLOCKS;
    fmi3SetIntervalFraction(valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) => CLOCKS;
    fmi3SetShiftDecimal(valueReferences: *const fmi3ValueReference, nValueReferences: usize, shifts: *const fmi3Float64) => CLOCKS;
    fmi3SetShiftFraction(valueReferences: *const fmi3ValueReference, nValueReferences: usize, counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) => CLOCKS;
    fmi3EvaluateDiscreteStates() => NO_EVENT_MODE;
    fmi3UpdateDiscreteStates(discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, nominalsOfContinuousStatesChanged: *mut fmi3Boolean, valuesOfContinuousStatesChanged: *mut fmi3Boolean, nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64) => NO_EVENT_MODE;
    fmi3EnterContinuousTimeMode() => MODEL_EXCHANGE;
    fmi3CompletedIntegratorStep(noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean) => MODEL_EXCHANGE;
    fmi3SetTime(time: fmi3Float64) => MODEL_EXCHANGE;
    fmi3SetContinuousStates(continuousStates: *const fmi3Float64, nContinuousStates: usize) => MODEL_EXCHANGE;
    fmi3GetContinuousStateDerivatives(derivatives: *mut fmi3Float64, nContinuousStates: usize) => MODEL_EXCHANGE;
    fmi3GetEventIndicators(eventIndicators: *mut fmi3Float64, nEventIndicators: usize) => MODEL_EXCHANGE;
    fmi3GetContinuousStates(continuousStates: *mut fmi3Float64, nContinuousStates: usize) => MODEL_EXCHANGE;
    fmi3GetNominalsOfContinuousStates(nominals: *mut fmi3Float64, nContinuousStates: usize) => MODEL_EXCHANGE;
    fmi3GetNumberOfEventIndicators(nEventIndicators: *mut usize) => MODEL_EXCHANGE;
    fmi3GetNumberOfContinuousStates(nContinuousStates: *mut usize) => MODEL_EXCHANGE;
    fmi3ActivateModelPartition(clockReference: fmi3ValueReference, activationTime: fmi3Float64) => SCHEDULED;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::phase::Phase;

    #[test]
    fn the_boundary_catches_panics() {
        let si = SceneInterface::default_scene().expect("default scene");
        let mut inst = Instance {
            logger: Logger::new(None, null_mut(), false),
            layout: std::sync::Arc::new(Layout::new(&si.iface)),
            core: Core::new(si.clone()),
            si,
            strings: Vec::new(),
            resources: None,
            builds: BuildCache::default(),
            states: States::default(),
            intermediate_update: None,
            environment: Environment(null_mut()),
            early_return_allowed: false,
            intermediate: None,
        };
        let c: fmi3Instance = (&mut inst as *mut Instance).cast();
        let status = run(c, Func::Reset, |_| panic!("boom"));
        assert_eq!(status, fmi3Status::fmi3Error);
        assert_eq!(inst.core.phase, Phase::Error);
        assert_eq!(unsafe { fmi3Reset(c) }, fmi3Status::fmi3OK);
        assert_eq!(inst.core.phase, Phase::Instantiated);
    }
}
