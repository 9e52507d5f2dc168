//! FMU states through the C API: bound to their scene, small (physical state only), owned by
//! their instance, validated when deserialised; and the logger's echo of hostile input.
//!
//! The memory tests count the bytes each thread has live (`tests/memory`).
#![allow(non_snake_case)]

use quatbeam::fmi::binding::SceneInterface;
use quatbeam::fmi::fmi2::ffi::*;
use quatbeam::fmi::*;
use std::ffi::{c_char, CString};
use std::ptr::null_mut;

// ------------------------------------------------------------------ memory (tests/memory)

mod memory;
use memory::{live, rss, serial};

// ------------------------------------------------------------------ host (tests/common)

mod common;
use common::Host;

fn default_scene() -> std::sync::Arc<SceneInterface> {
    SceneInterface::default_scene().expect("the built-in scene")
}

fn guid() -> String {
    default_scene().guid().to_owned()
}

fn vr(si: &SceneInterface, name: &str) -> fmi2ValueReference {
    si.variables()[si.iface.index_of(name).unwrap()].vr
}

fn start(c: fmi2Component, fz: f64) {
    let si = default_scene();
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetReal(c, &vr(&si, "tip.force.z"), 1, &fz), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
    }
}

fn step(c: fmi2Component, t: f64) -> fmi2Status {
    unsafe { fmi2DoStep(c, t, 1e-3, fmi2True) }
}

/// Every Real output of scene `si`, read in one call.
fn outputs(si: &SceneInterface, c: fmi2Component) -> (fmi2Status, Vec<f64>) {
    use quatbeam::scene::interface::{Kind, Role};
    let refs: Vec<_> =
        si.variables().iter().filter(|v| matches!(v.role, Role::Output(_)) && v.kind == Kind::Real).map(|v| v.vr).collect();
    let mut out = vec![0.0; refs.len()];
    let status = unsafe { fmi2GetReal(c, refs.as_ptr(), refs.len(), out.as_mut_ptr()) };
    (status, out)
}

fn get_state(c: fmi2Component) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(c, &mut s) }, fmi2Status::fmi2OK);
    s
}

fn serialize(c: fmi2Component, s: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0usize;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(c, s, &mut size) }, fmi2Status::fmi2OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(unsafe { fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr().cast::<c_char>(), size) }, fmi2Status::fmi2OK);
    bytes
}

fn deserialize(c: fmi2Component, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = null_mut();
    let status = unsafe { fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast::<c_char>(), bytes.len(), &mut s) };
    (status, s)
}

fn free_state(c: fmi2Component, mut s: fmi2FMUstate) -> fmi2Status {
    unsafe { fmi2FreeFMUstate(c, &mut s) }
}

/// A scene file of another scene in a fresh resources folder; its GUID.
fn other_scene(tag: &str) -> (std::path::PathBuf, String) {
    use quatbeam::scene::interface::Interface;
    let dir = std::env::temp_dir().join(format!("quatbeam-states-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/right-angle.xml")).unwrap();
    std::fs::write(dir.join("scene.xml"), &text).unwrap();
    (dir, Interface::from_scene_text(&text).unwrap().guid)
}

// ------------------------------------------------------------------ finding 1

/// A state of another scene living in the same library is refused by fmi2SetFMUstate with a
/// message; the instance is unchanged and its outputs stay finite.
#[test]
fn set_fmu_state_refuses_a_state_of_another_scene() {
    let _serial = serial();
    let host = Host::new();
    let a = host.instantiate(&guid(), None);
    start(a, -80.0);
    assert_eq!(step(a, 0.0), fmi2Status::fmi2OK);
    let (dir, other_guid) = other_scene("foreign");
    let b = host.instantiate(&other_guid, Some(&dir));
    let bsi = SceneInterface::load(Some(&dir), &other_guid).unwrap();
    unsafe {
        assert_eq!(fmi2SetupExperiment(b, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(b), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(b), fmi2Status::fmi2OK);
    }
    let before = outputs(&bsi, b);
    let s = get_state(a);
    assert_eq!(unsafe { fmi2SetFMUstate(b, s) }, fmi2Status::fmi2Error, "a state of another scene is refused");
    // refused by the registry of B's states (A made it) and, behind it, by the scene check
    // (instance.rs: a state of another GUID)
    assert!(host.last().contains("another"), "{}", host.last());
    let after = outputs(&bsi, b);
    assert_eq!(after.0, fmi2Status::fmi2OK);
    assert!(after.1.iter().all(|x| x.is_finite()));
    assert_eq!(before.1, after.1, "nothing changed");
    assert_eq!(free_state(a, s), fmi2Status::fmi2OK);
    unsafe {
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

// ------------------------------------------------------------------ finding 2

/// An in-memory state holds the physical state only: a few KB, not the solver workspace.
/// 100,000 states taken and freed stay within a memory limit.
#[test]
fn an_in_memory_state_is_small() {
    let _serial = serial();
    let host = Host::new();
    let c = host.instantiate(&guid(), None);
    start(c, -80.0);
    for k in 0..3 {
        assert_eq!(step(c, k as f64 * 1e-3), fmi2Status::fmi2OK);
    }
    // (the first state also sizes the instance's registry of states)
    let serialized = {
        let s = get_state(c);
        let n = serialize(c, s).len();
        assert_eq!(free_state(c, s), fmi2Status::fmi2OK);
        n
    };
    let s = get_state(c);
    assert_eq!(free_state(c, s), fmi2Status::fmi2OK);
    let before = live();
    let s = get_state(c);
    let size = live() - before;
    println!("in-memory FMU state: {size} bytes live (counting allocator), serialized {serialized} bytes");
    assert!(size < 3 * serialized as isize, "an in-memory state of {size} bytes (serialized: {serialized})");
    assert_eq!(free_state(c, s), fmi2Status::fmi2OK);
    // (the instance's table of live states may keep a slot it grew by)
    assert!((live() - before).abs() < 1024, "a freed state leaves {} bytes behind", live() - before);

    let rss0 = rss();
    let live0 = live();
    for _ in 0..100_000 {
        let s = get_state(c);
        assert_eq!(unsafe { fmi2SetFMUstate(c, s) }, fmi2Status::fmi2OK);
        assert_eq!(free_state(c, s), fmi2Status::fmi2OK);
    }
    let growth = rss().saturating_sub(rss0);
    println!("100,000 states taken, set and freed: RSS growth {growth} bytes, live growth {} bytes", live() - live0);
    assert!(growth < 16 << 20, "RSS grew by {growth} bytes");
    assert!(live() - live0 < 4096, "live bytes grew by {}", live() - live0);
    unsafe { fmi2FreeInstance(c) };
}

// ------------------------------------------------------------------ finding 3

/// States the host does not free are freed by fmi2FreeInstance.
#[test]
fn fmi2_free_instance_frees_the_states_left_by_the_host() {
    let _serial = serial();
    let host = Host::new();
    // a first cycle warms up what is allocated once (the built-in scene's interface, ...)
    let cycle = || {
        let c = host.instantiate(&guid(), None);
        start(c, -80.0);
        assert_eq!(step(c, 0.0), fmi2Status::fmi2OK);
        for _ in 0..20 {
            let s = get_state(c);
            let bytes = serialize(c, s);
            let (status, _t) = deserialize(c, &bytes);
            assert_eq!(status, fmi2Status::fmi2OK);
        }
        unsafe { fmi2FreeInstance(c) };
    };
    cycle();
    let live0 = live();
    let rss0 = rss();
    for _ in 0..200 {
        cycle();
    }
    let (dlive, drss) = (live() - live0, rss().saturating_sub(rss0));
    println!("200 instances with 40 states each left to fmi2FreeInstance: live growth {dlive} bytes, RSS growth {drss} bytes");
    assert!(dlive < 4096, "{dlive} bytes left after fmi2FreeInstance");
    assert!(drss < 16 << 20, "RSS grew by {drss} bytes");
}

/// fmi2FreeFMUstate of a state of another instance, or of one freed already, is refused
/// (never a double free); fmi2SetFMUstate of a freed state too.
#[test]
fn foreign_and_stale_state_pointers_are_refused() {
    let _serial = serial();
    let host = Host::new();
    let a = host.instantiate(&guid(), None);
    let b = host.instantiate(&guid(), None);
    start(a, -80.0);
    start(b, -40.0);
    let s = get_state(a);
    assert_eq!(free_state(b, s), fmi2Status::fmi2Error, "a state of another instance");
    assert!(host.last().contains("not an FMU state of this instance"), "{}", host.last());
    assert_eq!(unsafe { fmi2SetFMUstate(b, s) }, fmi2Status::fmi2Error);
    assert_eq!(free_state(a, s), fmi2Status::fmi2OK);
    assert_eq!(free_state(a, s), fmi2Status::fmi2Error, "freed already");
    assert_eq!(unsafe { fmi2SetFMUstate(a, s) }, fmi2Status::fmi2Error, "freed already");
    let mut size = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(a, s, &mut size) }, fmi2Status::fmi2Error);
    assert_eq!(step(a, 0.0), fmi2Status::fmi2OK, "the instance is usable");
    unsafe {
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

// ------------------------------------------------------------------ finding 4

fn fnv1a_64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325_u64, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x100000001b3))
}

/// Replaces every occurrence of the 8 bytes of `from` by those of `to` and recomputes the
/// checksum (what anyone holding the bytes can do); the number of replacements.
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
#[test]
fn forged_states_are_refused() {
    let _serial = serial();
    let si = default_scene();
    let host = Host::new();
    let c = host.instantiate(&guid(), None);
    start(c, -80.0);
    let slope = 1.625;
    let order = 1;
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(c, &vr(&si, "tip.force.z"), 1, &order, &slope) }, fmi2Status::fmi2OK);
    for k in 0..3 {
        assert_eq!(step(c, k as f64 * 1e-3), fmi2Status::fmi2OK);
    }
    assert_eq!(unsafe { fmi2SetRealInputDerivatives(c, &vr(&si, "tip.force.z"), 1, &order, &slope) }, fmi2Status::fmi2OK);
    let mut z = [0.0; 2];
    let refs = [vr(&si, "tip.position.z"), vr(&si, "tip.orientation.w")];
    assert_eq!(unsafe { fmi2GetReal(c, refs.as_ptr(), 2, z.as_mut_ptr()) }, fmi2Status::fmi2OK);
    let s = get_state(c);
    let good = serialize(c, s);
    assert_eq!(deserialize(c, &good).0, fmi2Status::fmi2OK);
    let t = 3e-3_f64;
    let cases = [
        ("node position NaN", z[0], f64::NAN),
        ("quaternion of norm 0", z[1], 0.0),
        ("quaternion of norm 2", z[1], 2.0 * z[1]),
        ("input NaN", -80.0, f64::NAN),
        ("input infinite", -80.0, f64::INFINITY),
        ("slope infinite", slope, f64::INFINITY),
        ("clock NaN", t, f64::NAN),
        ("clock past stop", t, 1e300),
        ("clock before start", t, -1.0),
        ("stop time NaN", 1.0, f64::NAN),
    ];
    for (what, from, to) in cases {
        let mut bad = good.clone();
        assert!(forge(&mut bad, from, to) > 0, "{what}: {from} not found in the state");
        let (status, state) = deserialize(c, &bad);
        assert_eq!(status, fmi2Status::fmi2Error, "{what}: accepted");
        assert!(state.is_null());
        assert!(host.last().contains("refused"), "{what}: {}", host.last());
    }
    unsafe { fmi2FreeInstance(c) };
}

/// A state the FMU made in initialisation mode after a refused parameter round-trips: it is
/// accepted and gives the same bytes again.
#[test]
fn a_state_after_a_refused_parameter_round_trips() {
    let _serial = serial();
    let si = default_scene();
    let host = Host::new();
    let c = host.instantiate(&guid(), None);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2Reset(c), fmi2Status::fmi2OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
    }
    // a model built in initialisation mode (an output read), then a parameter it refuses
    assert_eq!(outputs(&si, c).0, fmi2Status::fmi2OK);
    let ea = -1.0;
    assert_eq!(unsafe { fmi2SetReal(c, &vr(&si, "EA"), 1, &ea) }, fmi2Status::fmi2OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(c) }, fmi2Status::fmi2Error);
    let s = get_state(c);
    let bytes = serialize(c, s);
    let (status, t) = deserialize(c, &bytes);
    assert_eq!(status, fmi2Status::fmi2OK, "{}", host.last());
    assert_eq!(serialize(c, t), bytes, "the same bytes again");
    // the host corrects the parameter and goes on from the restored state
    assert_eq!(unsafe { fmi2SetFMUstate(c, t) }, fmi2Status::fmi2OK);
    let ea = 1e6;
    assert_eq!(unsafe { fmi2SetReal(c, &vr(&si, "EA"), 1, &ea) }, fmi2Status::fmi2OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(c) }, fmi2Status::fmi2OK);
    assert_eq!(step(c, 0.0), fmi2Status::fmi2OK);
    unsafe { fmi2FreeInstance(c) };
}

// ------------------------------------------------------------------ finding 6

/// A 20 MB refused input is not echoed whole into the log.
#[test]
fn echoed_input_is_truncated() {
    let _serial = serial();
    let host = Host::new();
    let c = host.instantiate(&guid(), None);
    let huge = CString::new("x".repeat(20 << 20)).unwrap();
    let cats = [huge.as_ptr()];
    assert_eq!(unsafe { fmi2SetDebugLogging(c, fmi2True, 1, cats.as_ptr()) }, fmi2Status::fmi2Error);
    let msg = host.last();
    assert!(msg.len() < 1000, "a message of {} characters", msg.len());
    assert!(msg.contains("20971520 characters"), "{msg}");
    unsafe { fmi2FreeInstance(c) };
}

/// A state of the earlier format 3 (before the snapshot carried the kept Newton tangent) is
/// refused by its format number, with a message that says what to do.
#[test]
fn a_state_of_an_earlier_format_is_refused_with_a_message() {
    let _serial = serial();
    let host = Host::new();
    let c = host.instantiate(&guid(), None);
    start(c, -80.0);
    assert_eq!(step(c, 0.0), fmi2Status::fmi2OK);
    let s = get_state(c);
    let mut old = serialize(c, s);
    old[8..12].copy_from_slice(&3u32.to_le_bytes());
    let (status, state) = deserialize(c, &old);
    assert_eq!(status, fmi2Status::fmi2Error);
    assert!(state.is_null());
    let msg = host.last();
    println!("{msg}");
    for words in ["earlier version", "format 3", "save", "with this version"] {
        assert!(msg.contains(words), "{words:?} not in {msg:?}");
    }
    assert_eq!(free_state(c, s), fmi2Status::fmi2OK);
    unsafe { fmi2FreeInstance(c) };
}
