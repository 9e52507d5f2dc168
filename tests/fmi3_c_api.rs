//! The exported FMI 3.0 C API called directly through the rlib, as a C host would call it
//! (the host: `tests/fmi3_common`): the twin of every case of the FMI 2 battery
//! (`tests/fmi_c_api.rs`, `tests/fmi_states.rs`) — each refused call answers fmi3Error with
//! a logged message, nothing crashes —, what FMI 3 adds (the types without variables,
//! nValues, the functions of modes the FMU does not have, fmi3DoStep's output arguments,
//! intermediate update and early return), and FMI 2 and FMI 3 stepping the same scene to the
//! same numbers.
//!
//! The memory tests count the bytes each thread has live (`tests/memory`).
#![allow(non_snake_case)]

use quatbeam::fmi::binding::SceneInterface;
use quatbeam::fmi::fmi3::api::*;
use quatbeam::fmi::fmi3::ffi::*;
use quatbeam::scene::interface::{Kind, Role};
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};

mod fmi3_common;
use fmi3_common::Host;

// ------------------------------------------------------------------ memory (tests/memory)

mod memory;
use memory::{live, rss, serial};

// ------------------------------------------------------------------ helpers

fn default_scene() -> std::sync::Arc<SceneInterface> {
    SceneInterface::default_scene().expect("the built-in scene")
}

/// The instantiation token the built-in scene answers to (its GUID).
fn token() -> String {
    default_scene().guid().to_owned()
}

fn vr(name: &str) -> fmi3ValueReference {
    let si = default_scene();
    si.variables()[si.iface.index_of(name).unwrap()].vr
}

const OK: fmi3Status = fmi3Status::fmi3OK;
const ERROR: fmi3Status = fmi3Status::fmi3Error;
const DISCARD: fmi3Status = fmi3Status::fmi3Discard;

fn start(c: fmi3Instance, fz: f64) {
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 1.0), OK);
        assert_eq!(fmi3SetFloat64(c, &vr("tip.force.z"), 1, &fz, 1), OK);
        assert_eq!(fmi3ExitInitializationMode(c), OK);
    }
}

/// fmi3DoStep of 1 ms from `t`: status, terminateSimulation, earlyReturn, lastSuccessfulTime.
fn step_h(c: fmi3Instance, t: f64, h: f64) -> (fmi3Status, bool, bool, f64) {
    let (mut event, mut terminate, mut early, mut last) = (9, 9, 9, f64::NAN);
    let status = unsafe { fmi3DoStep(c, t, h, fmi3True, &mut event, &mut terminate, &mut early, &mut last) };
    if status != ERROR {
        assert_eq!(event, fmi3False, "no events");
    }
    (status, terminate != 0, early != 0, last)
}

fn step(c: fmi3Instance, t: f64) -> fmi3Status {
    step_h(c, t, 1e-3).0
}

fn tip(c: fmi3Instance) -> [f64; 3] {
    let refs = [vr("tip.position.x"), vr("tip.position.y"), vr("tip.position.z")];
    let mut out = [0.0; 3];
    assert_eq!(unsafe { fmi3GetFloat64(c, refs.as_ptr(), 3, out.as_mut_ptr(), 3) }, OK);
    out
}

/// Every Float64 output of scene `si`, read in one call.
fn outputs(si: &SceneInterface, c: fmi3Instance) -> (fmi3Status, Vec<f64>) {
    let refs: Vec<_> =
        si.variables().iter().filter(|v| matches!(v.role, Role::Output(_)) && v.kind == Kind::Real).map(|v| v.vr).collect();
    let mut out = vec![0.0; refs.len()];
    let status = unsafe { fmi3GetFloat64(c, refs.as_ptr(), refs.len(), out.as_mut_ptr(), out.len()) };
    (status, out)
}

fn get_state(c: fmi3Instance) -> fmi3FMUState {
    let mut s: fmi3FMUState = null_mut();
    assert_eq!(unsafe { fmi3GetFMUState(c, &mut s) }, OK);
    s
}

fn serialize(c: fmi3Instance, s: fmi3FMUState) -> Vec<u8> {
    let mut size = 0usize;
    assert_eq!(unsafe { fmi3SerializedFMUStateSize(c, s, &mut size) }, OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(unsafe { fmi3SerializeFMUState(c, s, bytes.as_mut_ptr(), size) }, OK);
    bytes
}

fn deserialize(c: fmi3Instance, bytes: &[u8]) -> (fmi3Status, fmi3FMUState) {
    let mut s: fmi3FMUState = null_mut();
    let status = unsafe { fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut s) };
    (status, s)
}

fn free_state(c: fmi3Instance, mut s: fmi3FMUState) -> fmi3Status {
    unsafe { fmi3FreeFMUState(c, &mut s) }
}

/// A scene file of another scene in a fresh resources folder; its GUID.
fn other_scene(tag: &str) -> (std::path::PathBuf, String) {
    use quatbeam::scene::interface::Interface;
    let dir = std::env::temp_dir().join(format!("quatbeam-fmi3-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/right-angle.xml")).unwrap();
    std::fs::write(dir.join("scene.xml"), &text).unwrap();
    (dir, Interface::from_scene_text(&text).unwrap().guid)
}

/// The last message was an fmi3Error logged under logStatusError, starting with `prefix` and
/// containing `words`.
fn refused(host: &Host, prefix: &str, words: &str) {
    let (status, category, message) = host.last_entry();
    assert_eq!((status, category.as_str()), (ERROR, "logStatusError"), "{message}");
    assert!(message.starts_with(prefix) && message.contains(words), "{message}");
}

// ------------------------------------------------------------------ tests/fmi_c_api.rs twins

#[test]
fn version() {
    let _serial = serial();
    assert_eq!(unsafe { CStr::from_ptr(fmi3GetVersion()) }.to_str().unwrap(), "3.0");
}

#[test]
fn wrong_token_and_null_arguments_give_null() {
    let _serial = serial();
    let host = Host::new();
    assert!(host.try_instantiate("{not-the-guid}", None).is_null());
    refused(&host, "fmi3InstantiateCoSimulation: ", "instantiationToken {not-the-guid} does not match");
    let name = CString::new("x").unwrap();
    let tok = CString::new(token()).unwrap();
    // no logger, a NULL instance name: refused silently
    let c = unsafe { fmi3InstantiateCoSimulation(null(), tok.as_ptr(), null(), 0, 0, 0, 0, null(), 0, null_mut(), None, None) };
    assert!(c.is_null());
    // a NULL resource path is fine (the built-in scene)
    let c = unsafe {
        fmi3InstantiateCoSimulation(name.as_ptr(), tok.as_ptr(), null(), 0, 0, 0, 0, null(), 0, null_mut(), None, None)
    };
    assert!(!c.is_null());
    unsafe { fmi3FreeInstance(c) };
    unsafe { fmi3FreeInstance(null_mut()) };
    // with the host's logger: a NULL instance name, a NULL array of required intermediate
    // variables, event mode, and required variables that are not Float64 inputs or outputs are
    // refused with a message
    let e = &*host.env as *const fmi3_common::Env as *mut std::ffi::c_void;
    let log = Some(log_into_host as unsafe extern "C" fn(_, _, _, _));
    let c = unsafe { fmi3InstantiateCoSimulation(null(), tok.as_ptr(), null(), 0, 0, 0, 0, null(), 0, e, log, None) };
    assert!(c.is_null());
    refused(&host, "fmi3InstantiateCoSimulation: ", "argument instanceName is NULL");
    let c = unsafe { fmi3InstantiateCoSimulation(name.as_ptr(), tok.as_ptr(), null(), 0, 0, 0, 0, null(), 2, e, log, None) };
    assert!(c.is_null());
    refused(&host, "fmi3InstantiateCoSimulation: ", "argument requiredIntermediateVariables is NULL");
    assert!(host.try_instantiate_with(&token(), None, true, false, &[]).is_null());
    refused(&host, "fmi3InstantiateCoSimulation: ", "eventModeUsed = true is not supported");
    assert!(host.try_instantiate_with(&token(), None, false, false, &[vr("EA")]).is_null());
    refused(&host, "fmi3InstantiateCoSimulation: ", "is not a Float64 input or output");
    let ok = host.try_instantiate_with(&token(), None, false, true, &[vr("tip.force.z"), vr("tip.position.z")]);
    assert!(!ok.is_null(), "{}", host.last());
    unsafe { fmi3FreeInstance(ok) };
    // model exchange and scheduled execution: NULL, logged
    let n = host.log_len();
    let (a, b) = unsafe {
        (
            fmi3InstantiateModelExchange(name.as_ptr(), tok.as_ptr(), null(), 0, 0, e, log),
            fmi3InstantiateScheduledExecution(name.as_ptr(), tok.as_ptr(), null(), 0, 0, e, log, None, None, None),
        )
    };
    assert!(a.is_null() && b.is_null());
    assert_eq!(host.log_len(), n + 2);
    refused(&host, "fmi3InstantiateScheduledExecution: ", "scheduled execution is not supported");
}

/// The host's logger as a plain function (the one `tests/fmi3_common` passes).
unsafe extern "C" fn log_into_host(env: fmi3InstanceEnvironment, status: fmi3Status, category: fmi3String, message: fmi3String) {
    let env = unsafe { &*(env as *const fmi3_common::Env) };
    let cat = unsafe { CStr::from_ptr(category) }.to_string_lossy().into_owned();
    let msg = unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned();
    env.log.lock().unwrap().push((status, cat, msg));
}

/// A scene file under resourcePath is run only under the instantiation token of its
/// interface.
#[test]
fn the_scene_file_must_have_the_hosts_token() {
    let _serial = serial();
    let host = Host::new();
    let (dir, scene_token) = other_scene("token");
    let c = host.try_instantiate(&scene_token, Some(&dir));
    assert!(!c.is_null(), "{}", host.last());
    unsafe { fmi3FreeInstance(c) };
    assert!(host.try_instantiate(&token(), Some(&dir)).is_null(), "the built-in scene's token does not fit the scene file");
    refused(&host, "fmi3InstantiateCoSimulation: ", "does not match the interface of the scene file");
    let text = std::fs::read_to_string(dir.join("scene.xml")).unwrap();
    std::fs::write(dir.join("scene.xml"), text.replace("EA=\"1e6\"", "EA=\"2e6\"")).unwrap();
    assert!(host.try_instantiate(&scene_token, Some(&dir)).is_null(), "an edited scene file has another interface");
    refused(&host, "fmi3InstantiateCoSimulation: ", &format!("instantiationToken {scene_token} does not match"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn state_machine_and_pointers() {
    let _serial = serial();
    let host = Host::new();
    let c = host.instantiate(&token(), None);
    assert_eq!(step(c, 0.0), ERROR);
    assert_eq!(host.last(), "fmi3DoStep: Illegal call sequence.");
    // a parameter can be read after instantiation, an output only once the model is built
    let mut ea = 0.0;
    assert_eq!(unsafe { fmi3GetFloat64(c, &vr("EA"), 1, &mut ea, 1) }, OK);
    let start_ea = default_scene().variables()[default_scene().iface.index_of("EA").unwrap()].start;
    assert_eq!(start_ea, Some(quatbeam::scene::ParamValue::Real(ea)));
    let mut z = 0.0;
    assert_eq!(unsafe { fmi3GetFloat64(c, &vr("tip.position.z"), 1, &mut z, 1) }, ERROR);
    refused(&host, "fmi3GetFloat64: ", "no model has been built");
    assert_eq!(unsafe { fmi3Terminate(c) }, ERROR);
    start(c, -80.0);
    assert_eq!(unsafe { fmi3GetFloat64(c, null(), 0, null_mut(), 0) }, OK);
    assert_eq!(unsafe { fmi3SetFloat64(c, null(), 1, null(), 1) }, ERROR);
    assert_eq!(host.last(), "fmi3SetFloat64: argument valueReferences is NULL");
    let (x, mut y) = ([1.0, 2.0], [0.0; 2]);
    assert_eq!(unsafe { fmi3SetFloat64(c, &vr("tip.force.x"), 1, x.as_ptr(), 2) }, ERROR);
    refused(&host, "fmi3SetFloat64: ", "nValues = 2 but the variables asked for have 1 values");
    assert_eq!(unsafe { fmi3GetFloat64(c, &vr("tip.position.x"), 1, y.as_mut_ptr(), 2) }, ERROR);
    let nan = f64::NAN;
    assert_eq!(unsafe { fmi3SetFloat64(c, &vr("tip.force.x"), 1, &nan, 1) }, ERROR);
    assert!(host.last().contains("tip.force.x (vr 200) = NaN refused"), "{}", host.last());
    assert_eq!(unsafe { fmi3SetFloat64(c, &vr("EA"), 1, &2e6, 1) }, ERROR);
    refused(&host, "fmi3SetFloat64: ", "use fmi3Reset to change it");
    assert_eq!(unsafe { fmi3GetInt32(c, &vr("EA"), 1, &mut 0, 1) }, ERROR);
    refused(&host, "fmi3GetInt32: ", &format!("unknown value reference {}: no Int32 variable has it", vr("EA")));
    let mut elements = 0;
    assert_eq!(unsafe { fmi3GetInt32(c, &vr("elements"), 1, &mut elements, 1) }, OK);
    assert_eq!(elements, 4);
    let mut follower = 7u8;
    assert_eq!(unsafe { fmi3GetBoolean(c, &vr("followerLoad"), 1, &mut follower, 1) }, OK);
    assert_eq!(follower, fmi3False);
    assert_eq!(unsafe { fmi3SetString(c, &vr("EA"), 1, &c"x".as_ptr(), 1) }, ERROR);
    refused(&host, "fmi3SetString: ", "no String variable has it");
    assert_eq!(step(c, 0.0), OK);
    assert!(tip(c)[2] < 0.0);
    // the step that does not start at the FMU's time; a step past stopTime = 1
    assert_eq!(step(c, 0.5), ERROR);
    refused(&host, "fmi3DoStep: ", "to go back in time use fmi3SetFMUState");
    assert_eq!(step_h(c, 1e-3, 2.0).0, ERROR);
    refused(&host, "fmi3DoStep: ", "is past stopTime");
    assert_eq!(step_h(c, 1e-3, -1.0).0, ERROR);
    refused(&host, "fmi3DoStep: ", "communicationStepSize = -1 must be finite and > 0");
    // NULL output arguments of fmi3DoStep
    let (mut a, mut b, mut t) = (0, 0, 0.0);
    assert_eq!(unsafe { fmi3DoStep(c, 1e-3, 1e-3, 0, null_mut(), &mut a, &mut b, &mut t) }, ERROR);
    assert_eq!(host.last(), "fmi3DoStep: argument eventHandlingNeeded is NULL");
    assert_eq!(unsafe { fmi3DoStep(c, 1e-3, 1e-3, 0, &mut a, &mut b, &mut a, null_mut()) }, ERROR);
    assert_eq!(host.last(), "fmi3DoStep: argument lastSuccessfulTime is NULL");
    let (status, terminate, early, last) = step_h(c, 1e-3, 1e-3);
    assert_eq!((status, terminate, early, last), (OK, false, false, 2e-3));
    assert_eq!(unsafe { fmi3Terminate(c) }, OK);
    assert_eq!(step(c, 2e-3), ERROR);
    assert_eq!(unsafe { fmi3SetFloat64(c, &vr("tip.force.x"), 1, &1.0, 1) }, ERROR, "no inputs after fmi3Terminate");
    assert_eq!(unsafe { fmi3Reset(c) }, OK);
    start(c, -80.0);
    assert_eq!(step(c, 0.0), OK);
    unsafe { fmi3FreeInstance(c) };
    assert_eq!(unsafe { fmi3Reset(null_mut()) }, ERROR);
}

/// Every function of what the FMU does not offer, and the getters and setters of the types it
/// has no variables of, answer fmi3Error with a logged reason; nothing changes.
#[test]
fn what_the_fmu_does_not_offer_is_refused_with_a_reason() {
    let _serial = serial();
    let host = Host::new();
    let c = host.instantiate(&token(), None);
    start(c, -80.0);
    let r = [vr("EA")];
    let (p, n) = (r.as_ptr(), 1);
    let (mut f64s, mut u64s, mut q, mut b, mut sz) = ([0.0; 4], [0u64; 4], [0i32; 4], [0u8; 6], [0usize; 4]);
    let (mut f32s, mut i8s, mut i16s, mut i64s) = ([0f32; 4], [0i8; 4], [0i16; 4], [0i64; 4]);
    let (mut u16s, mut u32s, mut bins) = ([0u16; 4], [0u32; 4], [null::<u8>(); 4]);
    let mut vrs = [0u32; 4];
    let unsupported: Vec<(&str, fmi3Status)> = unsafe {
        vec![
            ("fmi3EnterEventMode", fmi3EnterEventMode(c)),
            ("fmi3EnterStepMode", fmi3EnterStepMode(c)),
            ("fmi3EnterConfigurationMode", fmi3EnterConfigurationMode(c)),
            ("fmi3ExitConfigurationMode", fmi3ExitConfigurationMode(c)),
            ("fmi3GetIntervalDecimal", fmi3GetIntervalDecimal(c, p, n, f64s.as_mut_ptr(), q.as_mut_ptr())),
            ("fmi3GetIntervalFraction", fmi3GetIntervalFraction(c, p, n, u64s.as_mut_ptr(), u64s.as_mut_ptr(), q.as_mut_ptr())),
            ("fmi3GetShiftDecimal", fmi3GetShiftDecimal(c, p, n, f64s.as_mut_ptr())),
            ("fmi3GetShiftFraction", fmi3GetShiftFraction(c, p, n, u64s.as_mut_ptr(), u64s.as_mut_ptr())),
            ("fmi3SetIntervalDecimal", fmi3SetIntervalDecimal(c, p, n, f64s.as_ptr())),
            ("fmi3SetIntervalFraction", fmi3SetIntervalFraction(c, p, n, u64s.as_ptr(), u64s.as_ptr())),
            ("fmi3SetShiftDecimal", fmi3SetShiftDecimal(c, p, n, f64s.as_ptr())),
            ("fmi3SetShiftFraction", fmi3SetShiftFraction(c, p, n, u64s.as_ptr(), u64s.as_ptr())),
            ("fmi3EvaluateDiscreteStates", fmi3EvaluateDiscreteStates(c)),
            (
                "fmi3UpdateDiscreteStates",
                fmi3UpdateDiscreteStates(c, &mut b[0], &mut b[1], &mut b[2], &mut b[3], &mut b[4], &mut f64s[0]),
            ),
            ("fmi3EnterContinuousTimeMode", fmi3EnterContinuousTimeMode(c)),
            ("fmi3CompletedIntegratorStep", fmi3CompletedIntegratorStep(c, 0, &mut b[0], &mut b[1])),
            ("fmi3SetTime", fmi3SetTime(c, 0.0)),
            ("fmi3SetContinuousStates", fmi3SetContinuousStates(c, f64s.as_ptr(), 1)),
            ("fmi3GetContinuousStateDerivatives", fmi3GetContinuousStateDerivatives(c, f64s.as_mut_ptr(), 1)),
            ("fmi3GetEventIndicators", fmi3GetEventIndicators(c, f64s.as_mut_ptr(), 1)),
            ("fmi3GetContinuousStates", fmi3GetContinuousStates(c, f64s.as_mut_ptr(), 1)),
            ("fmi3GetNominalsOfContinuousStates", fmi3GetNominalsOfContinuousStates(c, f64s.as_mut_ptr(), 1)),
            ("fmi3GetNumberOfEventIndicators", fmi3GetNumberOfEventIndicators(c, &mut sz[0])),
            ("fmi3GetNumberOfContinuousStates", fmi3GetNumberOfContinuousStates(c, &mut sz[0])),
            ("fmi3ActivateModelPartition", fmi3ActivateModelPartition(c, 0, 0.0)),
            ("fmi3GetNumberOfVariableDependencies", fmi3GetNumberOfVariableDependencies(c, r[0], &mut sz[0])),
            (
                "fmi3GetVariableDependencies",
                fmi3GetVariableDependencies(c, r[0], sz.as_mut_ptr(), vrs.as_mut_ptr(), sz.as_mut_ptr(), q.as_mut_ptr(), 1),
            ),
            ("fmi3GetAdjointDerivative", fmi3GetAdjointDerivative(c, p, 1, p, 1, f64s.as_ptr(), 1, f64s.as_mut_ptr(), 1)),
        ]
    };
    let log = host.env.log.lock().unwrap().clone();
    for (name, status) in unsupported {
        assert_eq!(status, ERROR, "{name}");
        let prefix = format!("{name}: not supported by this FMU: ");
        assert!(log.iter().any(|(s, cat, m)| *s == ERROR && cat == "logStatusError" && m.starts_with(&prefix)), "{name}");
    }
    let derivatives = unsafe {
        [
            (
                "fmi3GetDirectionalDerivative",
                fmi3GetDirectionalDerivative(c, p, 1, p, 1, f64s.as_ptr(), 1, f64s.as_mut_ptr(), 1),
                "providesDirectionalDerivative",
            ),
            (
                "fmi3GetOutputDerivatives",
                fmi3GetOutputDerivatives(c, p, 1, q.as_ptr(), f64s.as_mut_ptr(), 1),
                "maxOutputDerivativeOrder",
            ),
        ]
    };
    for (name, status, words) in derivatives {
        assert_eq!(status, ERROR, "{name}");
        assert!(host.env.log.lock().unwrap().iter().any(|(_, _, m)| m.starts_with(name) && m.contains(words)), "{name}");
    }
    // the types without variables: a no-op for no value references, refused for any
    let types: Vec<(&str, fmi3Status, fmi3Status)> = unsafe {
        vec![
            ("Float32", fmi3GetFloat32(c, p, n, f32s.as_mut_ptr(), 1), fmi3SetFloat32(c, p, n, f32s.as_ptr(), 1)),
            ("Int8", fmi3GetInt8(c, p, n, i8s.as_mut_ptr(), 1), fmi3SetInt8(c, p, n, i8s.as_ptr(), 1)),
            ("UInt8", fmi3GetUInt8(c, p, n, b.as_mut_ptr(), 1), fmi3SetUInt8(c, p, n, b.as_ptr(), 1)),
            ("Int16", fmi3GetInt16(c, p, n, i16s.as_mut_ptr(), 1), fmi3SetInt16(c, p, n, i16s.as_ptr(), 1)),
            ("UInt16", fmi3GetUInt16(c, p, n, u16s.as_mut_ptr(), 1), fmi3SetUInt16(c, p, n, u16s.as_ptr(), 1)),
            ("UInt32", fmi3GetUInt32(c, p, n, u32s.as_mut_ptr(), 1), fmi3SetUInt32(c, p, n, u32s.as_ptr(), 1)),
            ("Int64", fmi3GetInt64(c, p, n, i64s.as_mut_ptr(), 1), fmi3SetInt64(c, p, n, i64s.as_ptr(), 1)),
            ("UInt64", fmi3GetUInt64(c, p, n, u64s.as_mut_ptr(), 1), fmi3SetUInt64(c, p, n, u64s.as_ptr(), 1)),
            (
                "Binary",
                fmi3GetBinary(c, p, n, sz.as_mut_ptr(), bins.as_mut_ptr(), 1),
                fmi3SetBinary(c, p, n, sz.as_ptr(), bins.as_ptr(), 1),
            ),
            ("Clock", fmi3GetClock(c, p, n, b.as_mut_ptr()), fmi3SetClock(c, p, n, b.as_ptr())),
        ]
    };
    let log = host.env.log.lock().unwrap().clone();
    for (name, get, set) in types {
        assert_eq!((get, set), (ERROR, ERROR), "{name}");
        for f in ["Get", "Set"] {
            let expected = format!("fmi3{f}{name}: unknown value reference {}: this FMU has no {name} variables", vr("EA"));
            assert!(log.iter().any(|(s, cat, m)| *s == ERROR && cat == "logStatusError" && *m == expected), "{expected}");
        }
    }
    assert_eq!(unsafe { fmi3GetInt8(c, null(), 0, null_mut(), 0) }, OK);
    assert_eq!(step(c, 0.0), OK, "nothing changed: the instance steps on");
    unsafe { fmi3FreeInstance(c) };
}

#[test]
fn fmu_state_round_trip_through_bytes() {
    let _serial = serial();
    let host = Host::new();
    let a = host.instantiate(&token(), None);
    start(a, -80.0);
    for k in 0..5 {
        assert_eq!(step(a, k as f64 * 1e-3), OK);
    }
    let s = get_state(a);
    let bytes = serialize(a, s);
    let mut small = vec![0u8; bytes.len() - 1];
    assert_eq!(unsafe { fmi3SerializeFMUState(a, s, small.as_mut_ptr(), small.len()) }, ERROR);
    refused(&host, "fmi3SerializeFMUState: ", "(fmi3SerializedFMUStateSize)");
    assert_eq!(step(a, 5e-3), OK);
    let expected = tip(a);

    let b = host.instantiate(&token(), None);
    // truncated: refused, nothing allocated
    let (status, t) = deserialize(b, &bytes[..bytes.len() - 1]);
    assert_eq!(status, ERROR);
    assert!(t.is_null());
    let (status, t) = deserialize(b, &bytes);
    assert_eq!(status, OK);
    assert_eq!(unsafe { fmi3SetFMUState(b, t) }, OK);
    assert_eq!(step(b, 5e-3), OK);
    assert_eq!(tip(b), expected);
    assert_eq!(free_state(a, s), OK);
    assert_eq!(free_state(b, t), OK);
    let mut null_state: fmi3FMUState = null_mut();
    assert_eq!(unsafe { fmi3FreeFMUState(b, &mut null_state) }, OK, "NULL: a no-op");
    unsafe {
        fmi3FreeInstance(a);
        fmi3FreeInstance(b);
    }
}

/// One encoding of FMU states: the bytes an FMI 2 instance serialised are restored by an FMI 3
/// instance of the same scene, which steps on to the same numbers.
#[test]
fn an_fmi2_state_restores_into_fmi3() {
    let _serial = serial();
    use quatbeam::fmi::fmi2::ffi::{fmi2CallbackFunctions, fmi2FMUstate, fmi2Status};
    use quatbeam::fmi::*;
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let (name, guid) = (CString::new("two").unwrap(), CString::new(token()).unwrap());
    let two = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &callbacks, 0, 0) };
    assert!(!two.is_null());
    let fz = -80.0;
    unsafe {
        assert_eq!(fmi2SetupExperiment(two, 0, 0.0, 0.0, 1, 1.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(two), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetReal(two, &vr("tip.force.z"), 1, &fz), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(two), fmi2Status::fmi2OK);
        for k in 0..3 {
            assert_eq!(fmi2DoStep(two, k as f64 * 1e-3, 1e-3, 1), fmi2Status::fmi2OK);
        }
    }
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0;
    let bytes = unsafe {
        assert_eq!(fmi2GetFMUstate(two, &mut s), fmi2Status::fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(two, s, &mut size), fmi2Status::fmi2OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(fmi2SerializeFMUstate(two, s, bytes.as_mut_ptr().cast(), size), fmi2Status::fmi2OK);
        assert_eq!(fmi2DoStep(two, 3e-3, 1e-3, 1), fmi2Status::fmi2OK);
        bytes
    };
    let refs = [vr("tip.position.x"), vr("tip.position.y"), vr("tip.position.z")];
    let mut expected = [0.0; 3];
    assert_eq!(unsafe { fmi2GetReal(two, refs.as_ptr(), 3, expected.as_mut_ptr()) }, fmi2Status::fmi2OK);
    let host = Host::new();
    let three = host.instantiate(&token(), None);
    let (status, t) = deserialize(three, &bytes);
    assert_eq!(status, OK, "{}", host.last());
    assert_eq!(unsafe { fmi3SetFMUState(three, t) }, OK);
    assert_eq!(step(three, 3e-3), OK);
    assert_eq!(tip(three), expected);
    unsafe {
        fmi2FreeInstance(two);
        fmi3FreeInstance(three);
    }
}

#[test]
fn instances_move_between_threads() {
    let _serial = serial();
    let handles: Vec<_> = [-40.0, -80.0]
        .into_iter()
        .map(|fz| {
            std::thread::spawn(move || {
                let host = Host::new();
                let c = host.instantiate(&token(), None);
                start(c, fz);
                for k in 0..10 {
                    assert_eq!(step(c, k as f64 * 1e-3), OK);
                }
                let z = tip(c)[2];
                unsafe { fmi3FreeInstance(c) };
                z
            })
        })
        .collect();
    let z: Vec<f64> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    assert!(z[1] < z[0] && z[0] < 0.0);
}

// ------------------------------------------------------------------ tests/fmi_states.rs twins

/// A state of another scene is refused by fmi3SetFMUState with a message; nothing changes.
#[test]
fn set_fmu_state_refuses_a_state_of_another_scene() {
    let _serial = serial();
    let host = Host::new();
    let a = host.instantiate(&token(), None);
    start(a, -80.0);
    assert_eq!(step(a, 0.0), OK);
    let (dir, other) = other_scene("foreign");
    let b = host.instantiate(&other, Some(&dir));
    let bsi = SceneInterface::load(Some(&dir), &other).unwrap();
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(b, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi3ExitInitializationMode(b), OK);
    }
    let before = outputs(&bsi, b);
    let s = get_state(a);
    assert_eq!(unsafe { fmi3SetFMUState(b, s) }, ERROR, "a state of another scene is refused");
    refused(&host, "fmi3SetFMUState: ", "another");
    // the same state as bytes: refused by the scene check
    let bytes = serialize(a, s);
    assert_eq!(deserialize(b, &bytes).0, ERROR);
    refused(&host, "fmi3DeserializeFMUState: ", "refused");
    let after = outputs(&bsi, b);
    assert_eq!(after.0, OK);
    assert!(after.1.iter().all(|x| x.is_finite()));
    assert_eq!(before.1, after.1, "nothing changed");
    assert_eq!(free_state(a, s), OK);
    unsafe {
        fmi3FreeInstance(a);
        fmi3FreeInstance(b);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// An in-memory state holds the physical state only; 100,000 states taken, set and freed
/// stay within a memory limit.
#[test]
fn an_in_memory_state_is_small() {
    let _serial = serial();
    let host = Host::new();
    let c = host.instantiate(&token(), None);
    start(c, -80.0);
    for k in 0..3 {
        assert_eq!(step(c, k as f64 * 1e-3), OK);
    }
    let serialized = {
        let s = get_state(c);
        let n = serialize(c, s).len();
        assert_eq!(free_state(c, s), OK);
        n
    };
    let s = get_state(c);
    assert_eq!(free_state(c, s), OK);
    let before = live();
    let s = get_state(c);
    let size = live() - before;
    assert!(size < 3 * serialized as isize, "an in-memory state of {size} bytes (serialized: {serialized})");
    assert_eq!(free_state(c, s), OK);
    assert!((live() - before).abs() < 1024, "a freed state leaves {} bytes behind", live() - before);
    let (rss0, live0) = (rss(), live());
    for _ in 0..100_000 {
        let s = get_state(c);
        assert_eq!(unsafe { fmi3SetFMUState(c, s) }, OK);
        assert_eq!(free_state(c, s), OK);
    }
    let growth = rss().saturating_sub(rss0);
    assert!(growth < 16 << 20, "RSS grew by {growth} bytes");
    assert!(live() - live0 < 4096, "live bytes grew by {}", live() - live0);
    unsafe { fmi3FreeInstance(c) };
}

/// States the host does not free are freed by fmi3FreeInstance.
#[test]
fn fmi3_free_instance_frees_the_states_left_by_the_host() {
    let _serial = serial();
    let host = Host::new();
    let cycle = || {
        let c = host.instantiate(&token(), None);
        start(c, -80.0);
        assert_eq!(step(c, 0.0), OK);
        for _ in 0..20 {
            let s = get_state(c);
            let bytes = serialize(c, s);
            assert_eq!(deserialize(c, &bytes).0, OK);
        }
        unsafe { fmi3FreeInstance(c) };
    };
    cycle();
    host.env.log.lock().unwrap().clear();
    let (live0, rss0) = (live(), rss());
    for _ in 0..200 {
        cycle();
    }
    let (dlive, drss) = (live() - live0, rss().saturating_sub(rss0));
    assert!(dlive < 4096, "{dlive} bytes left after fmi3FreeInstance");
    assert!(drss < 16 << 20, "RSS grew by {drss} bytes");
}

/// fmi3FreeFMUState of a state of another instance, or of one freed already, is refused
/// (never a double free); fmi3SetFMUState of a freed state too.
#[test]
fn foreign_and_stale_state_pointers_are_refused() {
    let _serial = serial();
    let host = Host::new();
    let a = host.instantiate(&token(), None);
    let b = host.instantiate(&token(), None);
    start(a, -80.0);
    start(b, -40.0);
    let s = get_state(a);
    assert_eq!(free_state(b, s), ERROR, "a state of another instance");
    refused(&host, "fmi3FreeFMUState: ", "not an FMU state of this instance");
    assert_eq!(unsafe { fmi3SetFMUState(b, s) }, ERROR);
    assert_eq!(free_state(a, s), OK);
    assert_eq!(free_state(a, s), ERROR, "freed already");
    assert_eq!(unsafe { fmi3SetFMUState(a, s) }, ERROR, "freed already");
    assert_eq!(unsafe { fmi3SetFMUState(a, null_mut()) }, ERROR);
    refused(&host, "fmi3SetFMUState: ", "argument FMUstate is NULL");
    let mut size = 0;
    assert_eq!(unsafe { fmi3SerializedFMUStateSize(a, s, &mut size) }, ERROR);
    assert_eq!(unsafe { fmi3GetFMUState(a, null_mut()) }, ERROR);
    assert_eq!(step(a, 0.0), OK, "the instance is usable");
    unsafe {
        fmi3FreeInstance(a);
        fmi3FreeInstance(b);
    }
}

fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325_u64, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x100000001b3))
}

/// Replaces every occurrence of the 8 bytes of `from` by those of `to` and recomputes the
/// checksum; the number of replacements.
fn forge(bytes: &mut [u8], from: f64, to: f64) -> usize {
    let (f, t) = (from.to_le_bytes(), to.to_le_bytes());
    let end = bytes.len() - 8;
    let mut n = 0;
    let mut i = 20;
    while i + 8 <= end {
        if bytes[i..i + 8] == f {
            bytes[i..i + 8].copy_from_slice(&t);
            n += 1;
            i += 8;
        } else {
            i += 1;
        }
    }
    let sum = fnv1a_64(&bytes[..end]);
    bytes[end..].copy_from_slice(&sum.to_le_bytes());
    n
}

/// Forged states (values the setters refuse, with the checksum recomputed) are refused.
/// (FMI 3 has no input derivatives, so the slope case of the FMI 2 battery has no twin here.)
#[test]
fn forged_states_are_refused() {
    let _serial = serial();
    let host = Host::new();
    let c = host.instantiate(&token(), None);
    start(c, -80.0);
    for k in 0..3 {
        assert_eq!(step(c, k as f64 * 1e-3), OK);
    }
    let mut z = [0.0; 2];
    let refs = [vr("tip.position.z"), vr("tip.orientation.w")];
    assert_eq!(unsafe { fmi3GetFloat64(c, refs.as_ptr(), 2, z.as_mut_ptr(), 2) }, OK);
    let s = get_state(c);
    let good = serialize(c, s);
    assert_eq!(deserialize(c, &good).0, OK);
    let t = 3e-3_f64;
    let cases = [
        ("node position NaN", z[0], f64::NAN),
        ("quaternion of norm 0", z[1], 0.0),
        ("quaternion of norm 2", z[1], 2.0 * z[1]),
        ("input NaN", -80.0, f64::NAN),
        ("input infinite", -80.0, f64::INFINITY),
        ("clock NaN", t, f64::NAN),
        ("clock past stop", t, 1e300),
        ("clock before start", t, -1.0),
        ("stop time NaN", 1.0, f64::NAN),
    ];
    for (what, from, to) in cases {
        let mut bad = good.clone();
        assert!(forge(&mut bad, from, to) > 0, "{what}: {from} not found in the state");
        let (status, state) = deserialize(c, &bad);
        assert_eq!(status, ERROR, "{what}: accepted");
        assert!(state.is_null());
        refused(&host, "fmi3DeserializeFMUState: ", "refused");
    }
    unsafe { fmi3FreeInstance(c) };
}

/// A state made in initialisation mode after a refused parameter round-trips.
#[test]
fn a_state_after_a_refused_parameter_round_trips() {
    let _serial = serial();
    let si = default_scene();
    let host = Host::new();
    let c = host.instantiate(&token(), None);
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi3ExitInitializationMode(c), OK);
        assert_eq!(fmi3Reset(c), OK);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
    }
    assert_eq!(outputs(&si, c).0, OK);
    assert_eq!(unsafe { fmi3SetFloat64(c, &vr("EA"), 1, &-1.0, 1) }, OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, ERROR);
    refused(&host, "fmi3ExitInitializationMode: ", "EA");
    let s = get_state(c);
    let bytes = serialize(c, s);
    let (status, t) = deserialize(c, &bytes);
    assert_eq!(status, OK, "{}", host.last());
    assert_eq!(serialize(c, t), bytes, "the same bytes again");
    assert_eq!(unsafe { fmi3SetFMUState(c, t) }, OK);
    assert_eq!(unsafe { fmi3SetFloat64(c, &vr("EA"), 1, &1e6, 1) }, OK);
    assert_eq!(unsafe { fmi3ExitInitializationMode(c) }, OK);
    assert_eq!(step(c, 0.0), OK);
    unsafe { fmi3FreeInstance(c) };
}

/// A 20 MB refused input is not echoed whole into the log; an unknown category is refused.
#[test]
fn echoed_input_is_truncated() {
    let _serial = serial();
    let host = Host::new();
    let c = host.instantiate(&token(), None);
    let huge = CString::new("x".repeat(20 << 20)).unwrap();
    let cats = [huge.as_ptr()];
    assert_eq!(unsafe { fmi3SetDebugLogging(c, fmi3True, 1, cats.as_ptr()) }, ERROR);
    let msg = host.last();
    assert!(msg.len() < 1000, "a message of {} characters", msg.len());
    assert!(msg.contains("20971520 characters"), "{msg}");
    let cats = [c"logSolver".as_ptr()];
    assert_eq!(unsafe { fmi3SetDebugLogging(c, fmi3True, 1, cats.as_ptr()) }, OK);
    start(c, -80.0);
    assert_eq!(step(c, 0.0), OK);
    let (status, category, message) = host.last_entry();
    assert_eq!((status, category.as_str()), (OK, "logSolver"));
    assert!(message.starts_with("fmi3DoStep: t = 0 -> 0.001: 1 internal steps"), "{message}");
    unsafe { fmi3FreeInstance(c) };
}

// ------------------------------------------------------------------ FMI 3 stepping

/// A step the solver cannot complete: fmi3Discard, terminateSimulation, lastSuccessfulTime
/// (the state of the last completed internal step), logged under logStatusDiscard; a rollback
/// with fmi3SetFMUState steps on.
#[test]
fn a_failed_step_is_a_discard_with_terminate_simulation() {
    let _serial = serial();
    let host = Host::new();
    let c = host.instantiate(&token(), None);
    start(c, -80.0);
    assert_eq!(step(c, 0.0), OK);
    let s = get_state(c);
    assert_eq!(unsafe { fmi3SetFloat64(c, &vr("tip.force.z"), 1, &-1e14, 1) }, OK);
    let (status, terminate, early, last) = step_h(c, 1e-3, 1e-3);
    assert_eq!((status, terminate, early), (DISCARD, true, false));
    assert_eq!(last, 1e-3, "no internal step completed");
    let (st, category, message) = host.last_entry();
    assert_eq!((st, category.as_str()), (DISCARD, "logStatusDiscard"));
    assert!(message.contains("(lastSuccessfulTime) and sets terminateSimulation; roll back with fmi3SetFMUState"), "{message}");
    assert_eq!(step(c, 1e-3), ERROR, "no fmi3DoStep after a discarded step");
    assert_eq!(unsafe { fmi3SetFMUState(c, s) }, OK);
    assert_eq!(unsafe { fmi3SetFloat64(c, &vr("tip.force.z"), 1, &-80.0, 1) }, OK);
    assert_eq!(step(c, 1e-3), OK);
    assert_eq!(unsafe { fmi3Terminate(c) }, OK);
    unsafe { fmi3FreeInstance(c) };
}

/// FMI 2 and FMI 3 stepping the default scene with the same inputs give the same numbers:
/// every Float64 output, bit for bit, over 200 steps of varying size.
#[test]
fn fmi2_and_fmi3_give_identical_outputs() {
    let _serial = serial();
    use quatbeam::fmi::fmi2::ffi::{fmi2CallbackFunctions, fmi2Status};
    use quatbeam::fmi::*;
    let si = default_scene();
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let (name, guid) = (CString::new("two").unwrap(), CString::new(token()).unwrap());
    let two = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &callbacks, 0, 0) };
    let host = Host::new();
    let three = host.instantiate(&token(), None);
    let refs: Vec<_> =
        si.variables().iter().filter(|v| matches!(v.role, Role::Output(_)) && v.kind == Kind::Real).map(|v| v.vr).collect();
    let inputs = [vr("tip.force.x"), vr("tip.force.z"), vr("tip.moment.y")];
    let load = |t: f64| [5.0 * (40.0 * t).sin(), -80.0 - 40.0 * t, 3.0 * (25.0 * t).cos()];
    unsafe {
        assert_eq!(fmi2SetupExperiment(two, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(two), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetReal(two, inputs.as_ptr(), 3, load(0.0).as_ptr()), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(two), fmi2Status::fmi2OK);
        assert_eq!(fmi3EnterInitializationMode(three, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi3SetFloat64(three, inputs.as_ptr(), 3, load(0.0).as_ptr(), 3), OK);
        assert_eq!(fmi3ExitInitializationMode(three), OK);
    }
    let (mut a, mut b) = (vec![0.0; refs.len()], vec![0.0; refs.len()]);
    let mut t = 0.0;
    for k in 0..200 {
        let h = [1e-3, 2.5e-3, 4e-4][k % 3];
        unsafe {
            assert_eq!(fmi2SetReal(two, inputs.as_ptr(), 3, load(t).as_ptr()), fmi2Status::fmi2OK);
            assert_eq!(fmi3SetFloat64(three, inputs.as_ptr(), 3, load(t).as_ptr(), 3), OK);
            assert_eq!(fmi2DoStep(two, t, h, 1), fmi2Status::fmi2OK);
        }
        assert_eq!(step_h(three, t, h).0, OK);
        t += h;
        unsafe {
            assert_eq!(fmi2GetReal(two, refs.as_ptr(), refs.len(), a.as_mut_ptr()), fmi2Status::fmi2OK);
            assert_eq!(fmi3GetFloat64(three, refs.as_ptr(), refs.len(), b.as_mut_ptr(), b.len()), OK);
        }
        for (i, (x, y)) in a.iter().zip(&b).enumerate() {
            assert!(x.to_bits() == y.to_bits(), "step {k}, vr {}: FMI 2 {x}, FMI 3 {y}", refs[i]);
        }
    }
    assert!(a.iter().all(|x| x.is_finite()) && a.iter().any(|x| *x != 0.0));
    unsafe {
        fmi2FreeInstance(two);
        fmi3FreeInstance(three);
    }
}

fn ramp(t: f64) -> f64 {
    -80.0 - 1e4 * t
}

/// With the host's intermediate update callback, one fmi3DoStep of 4 ms (maxStep 1 ms) stops
/// at each internal step time and takes the input the host sets there: the same numbers as
/// four fmi3DoSteps of 1 ms with the input set before each.
#[test]
fn intermediate_update_takes_inputs_at_internal_step_times() {
    let _serial = serial();
    let fz = vr("tip.force.z");
    let host = Host::with_intermediate_update(Some((fz, ramp)), None);
    let c = host.try_instantiate_with(&token(), None, false, false, &[fz]);
    assert!(!c.is_null(), "{}", host.last());
    start(c, ramp(0.0));
    let (status, terminate, early, last) = step_h(c, 0.0, 4e-3);
    assert_eq!((status, terminate, early, last), (OK, false, false, 4e-3));
    let updates = host.env.updates.lock().unwrap().clone();
    let times: Vec<f64> = updates.iter().map(|u| u.0).collect();
    assert_eq!(times, [1e-3, 2e-3, 3e-3, 4e-3], "an update after each internal step");
    // the callback set the input at the first three (not at the end of the step: the host
    // sets inputs for the next step then, in step mode)
    assert!(updates.iter().all(|u| u.1 == OK), "{updates:?}");
    let got = tip(c);

    let plain = Host::new();
    let d = plain.instantiate(&token(), None);
    start(d, ramp(0.0));
    for k in 0..4 {
        let t = k as f64 * 1e-3;
        assert_eq!(unsafe { fmi3SetFloat64(d, &fz, 1, &ramp(t), 1) }, OK);
        assert_eq!(step_h(d, t, 1e-3).0, OK);
    }
    assert_eq!(got, tip(d));
    // and different from held inputs over the 4 ms
    let held = Host::new();
    let e = held.instantiate(&token(), None);
    start(e, ramp(0.0));
    assert_eq!(step_h(e, 0.0, 4e-3).0, OK);
    assert_ne!(got, tip(e));
    unsafe {
        fmi3FreeInstance(c);
        fmi3FreeInstance(d);
        fmi3FreeInstance(e);
    }
}

/// An early return asked for in the intermediate update callback: fmi3DoStep returns at that
/// internal step time with earlyReturn and lastSuccessfulTime, and the host goes on from there.
/// Without earlyReturnAllowed the FMU never returns early.
#[test]
fn early_return_after_an_intermediate_update() {
    let _serial = serial();
    let host = Host::with_intermediate_update(None, Some(2e-3));
    let c = host.try_instantiate_with(&token(), None, false, true, &[]);
    start(c, -80.0);
    let (status, terminate, early, last) = step_h(c, 0.0, 5e-3);
    assert_eq!((status, terminate, early, last), (OK, false, true, 2e-3));
    assert_eq!(step(c, 1e-3), ERROR, "the FMU is at t = 2e-3");
    let (status, _, early, last) = step_h(c, 2e-3, 1e-3);
    assert_eq!((status, early, last), (OK, false, 3e-3), "asked again at 3 ms, the end of this step: no early return there");
    unsafe { fmi3FreeInstance(c) };
    let host = Host::with_intermediate_update(None, Some(2e-3));
    let c = host.try_instantiate_with(&token(), None, false, false, &[]);
    start(c, -80.0);
    let (status, _, early, last) = step_h(c, 0.0, 5e-3);
    assert_eq!((status, early, last), (OK, false, 5e-3));
    unsafe { fmi3FreeInstance(c) };
}

// ------------------------------------------------------------------ the shape as arrays

/// The default scene as a static scene with a `<shape points="7">` (the points at 1/6 of the
/// length apart: between the nodes of the 8 elements), in a fresh resources folder: the
/// folder and the interface.
fn shape_scene(tag: &str) -> (std::path::PathBuf, quatbeam::scene::interface::Interface) {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/cantilever.xml"))
        .unwrap()
        .replace("<scene name=\"cantilever\"", "<scene name=\"shape-test\"")
        // 8 elements of order 2, as the tests of this scene were written for (the default has 4 since issue 12)
        .replace("<segment length=\"1\" elements=\"4\"/>", "<segment length=\"1\" elements=\"8\"/>")
        .replace("static=\"false\"", "static=\"true\" loadSteps=\"10\"")
        .replace("</scene>", "  <shape points=\"7\" resultants=\"true\"/>\n</scene>");
    let dir = std::env::temp_dir().join(format!("quatbeam-fmi3-shape-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("scene.xml"), &text).unwrap();
    (dir, quatbeam::scene::interface::Interface::from_scene_text(&text).unwrap())
}

/// Pure bending by a tip moment M = EI kappa about y is a circle of curvature kappa (an exact
/// solution of the geometrically exact beam): the FMI 3 arrays `shape.position` and
/// `shape.orientation` at the 7 points, 5 of them inside elements, against
/// r(s) = (sin(ks)/k, 0, -(1 - cos(ks))/k), q(s) = (cos(ks/2), 0, sin(ks/2), 0); the last point is
/// the tip output bit for bit; the FMI 2 scalars `shape[i].position.x` ... are the arrays bit for
/// bit. The resultants: no force, the tip moment at every point (`shape.force`, `shape.moment`).
#[test]
fn shape_arrays_of_pure_bending_are_a_circle_and_equal_the_fmi2_scalars() {
    use quatbeam::fmi::fmi2::ffi::{fmi2CallbackFunctions, fmi2Status};
    use quatbeam::fmi::fmi3::layout::{Layout, Var};
    use quatbeam::fmi::*;
    let _serial = serial();
    let (dir, iface) = shape_scene("circle");
    let layout = Layout::new(&iface);
    let array_vr = |name: &str| {
        layout.vars.iter().find_map(|v| matches!(v, Var::Array { name: n, .. } if *n == name).then(|| v.vr(&iface))).unwrap()
    };
    let (pos, ori, points) = (array_vr("shape.position"), array_vr("shape.orientation"), layout.points_vr.unwrap());
    let scalar = |name: &str| iface.variables[iface.index_of(name).unwrap()].vr;
    let kappa = 1.0;
    let m = 103.0835 * kappa;
    let host = Host::new();
    let c = host.instantiate(&iface.guid, Some(&dir));
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi3SetFloat64(c, &scalar("tip.moment.y"), 1, &m, 1), OK);
        assert_eq!(fmi3ExitInitializationMode(c), OK, "{}", host.last());
    }
    let mut n = 0u64;
    assert_eq!(unsafe { fmi3GetUInt64(c, &points, 1, &mut n, 1) }, OK);
    assert_eq!(n, 7);
    let (mut r, mut q) = (vec![0.0; 21], vec![0.0; 28]);
    let both = [pos, ori];
    let mut rq = vec![0.0; 49];
    assert_eq!(unsafe { fmi3GetFloat64(c, both.as_ptr(), 2, rq.as_mut_ptr(), 49) }, OK, "{}", host.last());
    assert_eq!(unsafe { fmi3GetFloat64(c, &pos, 1, r.as_mut_ptr(), 21) }, OK);
    assert_eq!(unsafe { fmi3GetFloat64(c, &ori, 1, q.as_mut_ptr(), 28) }, OK);
    assert_eq!(rq[..21], r[..]);
    assert_eq!(rq[21..], q[..]);
    let (mut worst_r, mut worst_q) = (0.0_f64, 0.0_f64);
    for i in 0..7 {
        let s = i as f64 / 6.0;
        let exact_r = [(kappa * s).sin() / kappa, 0.0, -(1.0 - (kappa * s).cos()) / kappa];
        let exact_q = [(kappa * s / 2.0).cos(), 0.0, (kappa * s / 2.0).sin(), 0.0];
        for k in 0..3 {
            worst_r = worst_r.max((r[3 * i + k] - exact_r[k]).abs());
        }
        for k in 0..4 {
            worst_q = worst_q.max((q[4 * i + k] - exact_q[k]).abs());
        }
    }
    println!("pure bending, 8 elements of order 2: largest error of the shape points {worst_r:.2e} m, of their quaternions {worst_q:.2e}");
    // positions: the discretisation error of quadratic elements between the nodes (1.2e-5 m);
    // the relative-rotation interpolation of a constant curvature is exact to round-off
    assert!(worst_r < 3e-5 && worst_q < 1e-10, "{worst_r:e} {worst_q:e}");
    let (mut force, mut moment) = (vec![0.0; 21], vec![0.0; 21]);
    assert_eq!(unsafe { fmi3GetFloat64(c, &array_vr("shape.force"), 1, force.as_mut_ptr(), 21) }, OK);
    assert_eq!(unsafe { fmi3GetFloat64(c, &array_vr("shape.moment"), 1, moment.as_mut_ptr(), 21) }, OK);
    for i in 0..7 {
        let (f, mo) = (&force[3 * i..3 * i + 3], &moment[3 * i..3 * i + 3]);
        assert!(f.iter().all(|x| x.abs() < 1e-6 * m), "point {i}: force {f:?}");
        assert!((mo[1] - m).abs() < 1e-6 * m && mo[0].abs() < 1e-6 * m && mo[2].abs() < 1e-6 * m, "point {i}: moment {mo:?}");
    }
    let mut tip = [0.0; 3];
    let tips = [scalar("tip.position.x"), scalar("tip.position.y"), scalar("tip.position.z")];
    assert_eq!(unsafe { fmi3GetFloat64(c, tips.as_ptr(), 3, tip.as_mut_ptr(), 3) }, OK);
    assert_eq!(tip[..], r[18..21]);
    // refused: too few values, an element scalar of FMI 2, setting an array, setting N
    assert_eq!(unsafe { fmi3GetFloat64(c, &pos, 1, r.as_mut_ptr(), 3) }, ERROR);
    refused(&host, "fmi3GetFloat64: ", "nValues = 3 but the variables asked for have 21 values");
    let element = scalar("shape[1].position.x");
    assert_eq!(unsafe { fmi3GetFloat64(c, &element, 1, r.as_mut_ptr(), 1) }, ERROR);
    refused(&host, "fmi3GetFloat64: ", &format!("unknown value reference {element}"));
    assert_eq!(unsafe { fmi3SetFloat64(c, &pos, 1, r.as_ptr(), 1) }, ERROR);
    refused(&host, "fmi3SetFloat64: ", "it is an output");
    assert_eq!(unsafe { fmi3SetUInt64(c, &points, 1, &9, 1) }, ERROR);
    refused(&host, "fmi3SetUInt64: ", "shape.points is fixed by the scene file");
    assert_eq!(unsafe { fmi3GetUInt64(c, &pos, 1, &mut n, 1) }, ERROR);
    refused(&host, "fmi3GetUInt64: ", "this FMU has no UInt64 variables");

    // FMI 2: the same scene's scalars
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let (name, guid) = (CString::new("two").unwrap(), CString::new(iface.guid.clone()).unwrap());
    let res = CString::new(format!("file://{}", dir.display())).unwrap();
    let two = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), res.as_ptr(), &callbacks, 0, 0) };
    assert!(!two.is_null());
    let names: Vec<u32> = (0..7)
        .flat_map(|i| ["x", "y", "z"].map(|c| format!("shape[{i}].position.{c}")))
        .chain((0..7).flat_map(|i| ["w", "x", "y", "z"].map(|c| format!("shape[{i}].orientation.{c}"))))
        .chain((0..7).flat_map(|i| ["x", "y", "z"].map(|c| format!("shape[{i}].force.{c}"))))
        .chain((0..7).flat_map(|i| ["x", "y", "z"].map(|c| format!("shape[{i}].moment.{c}"))))
        .map(|n| scalar(&n))
        .collect();
    let mut scalars = vec![0.0; 91];
    unsafe {
        assert_eq!(fmi2SetupExperiment(two, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(two), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetReal(two, &scalar("tip.moment.y"), 1, &m), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(two), fmi2Status::fmi2OK);
        assert_eq!(fmi2GetReal(two, names.as_ptr(), 91, scalars.as_mut_ptr()), fmi2Status::fmi2OK);
    }
    let arrays: Vec<f64> = rq.iter().chain(&force).chain(&moment).copied().collect();
    assert!(scalars.iter().zip(&arrays).all(|(a, b)| a.to_bits() == b.to_bits()), "FMI 2 scalars = FMI 3 arrays");
    unsafe {
        fmi2FreeInstance(two);
        fmi3FreeInstance(c);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
