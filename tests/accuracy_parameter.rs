//! The parameter `accuracy` of a scene with an accuracy table (issue 12, docs/tuning.md),
//! through the FMI 2 C API of the built-in default scene (`scenes/cantilever.xml`), as a host
//! calls it: a requested error selects the cheapest row meeting it, bit for bit the run with
//! that row's elements, order and maxStep set by hand; an error no row meets is refused with a
//! message naming the levels.
#![allow(non_snake_case)]

use quatbeam::fmi::binding::SceneInterface;
use quatbeam::fmi::fmi2::ffi::*;
use quatbeam::fmi::*;

mod common;
use common::Host;

fn scene() -> std::sync::Arc<SceneInterface> {
    SceneInterface::default_scene().expect("the built-in scene")
}

fn vr(name: &str) -> fmi2ValueReference {
    let si = scene();
    si.variables()[si.iface.index_of(name).unwrap_or_else(|| panic!("no variable {name}"))].vr
}

/// Instantiates, sets the Real and Integer parameters, the S3 tip force, and initialises;
/// the status of fmi2ExitInitializationMode and the component.
fn start(host: &Host, reals: &[(&str, f64)], ints: &[(&str, i32)]) -> (fmi2Status, fmi2Component) {
    let c = host.instantiate(scene().guid(), None);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status::fmi2OK);
        for (name, v) in ints {
            assert_eq!(fmi2SetInteger(c, &vr(name), 1, v), fmi2Status::fmi2OK);
        }
        for (name, v) in reals {
            assert_eq!(fmi2SetReal(c, &vr(name), 1, v), fmi2Status::fmi2OK);
        }
        assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
        for (name, v) in [("tip.force.y", 30.0), ("tip.force.z", -80.0)] {
            assert_eq!(fmi2SetReal(c, &vr(name), 1, &v), fmi2Status::fmi2OK);
        }
        (fmi2ExitInitializationMode(c), c)
    }
}

/// The tip position after `n` communication steps of 1 ms.
fn tip_after(c: fmi2Component, n: usize) -> [f64; 3] {
    for k in 0..n {
        assert_eq!(unsafe { fmi2DoStep(c, k as f64 * 1e-3, 1e-3, fmi2True) }, fmi2Status::fmi2OK);
    }
    let refs = [vr("tip.position.x"), vr("tip.position.y"), vr("tip.position.z")];
    let mut out = [0.0; 3];
    assert_eq!(unsafe { fmi2GetReal(c, refs.as_ptr(), 3, out.as_mut_ptr()) }, fmi2Status::fmi2OK);
    unsafe { fmi2FreeInstance(c) };
    out
}

#[test]
fn accuracy_selects_the_cheapest_row_meeting_it() {
    let si = scene();
    let table = si.iface.scene.accuracy.clone().expect("the default scene has an accuracy table");
    assert!(table.levels.len() >= 2);
    let host = Host::new();
    for level in &table.levels {
        // a request at the level, and one a little looser, select this row unless a cheaper row meets it
        for requested in [level.error, level.error * 1.5] {
            let row = table.select(requested).unwrap();
            let by_accuracy = {
                let (status, c) = start(&host, &[("accuracy", requested)], &[]);
                assert_eq!(status, fmi2Status::fmi2OK, "{}", host.last());
                tip_after(c, 20)
            };
            assert_eq!(row.step_tolerance, 0.0, "the default scene's rows are fixed steps (it has no stepTolerance to set)");
            let by_hand = {
                let (status, c) =
                    start(&host, &[("maxStep", row.max_step)], &[("elements", row.elements[0]), ("order", row.order)]);
                assert_eq!(status, fmi2Status::fmi2OK, "{}", host.last());
                tip_after(c, 20)
            };
            assert_eq!(by_accuracy, by_hand, "accuracy = {requested}: the row {row:?}");
        }
    }
    // the tightest row differs from the file's own discretisation (so the selection is seen)
    let tightest = table.levels.iter().map(|l| l.error).fold(1.0, f64::min);
    let (_, c) = start(&host, &[("accuracy", tightest)], &[]);
    let tight = tip_after(c, 20);
    let (_, c) = start(&host, &[], &[]);
    assert_ne!(tight, tip_after(c, 20), "accuracy = {tightest} changes the discretisation of the start values");
}

#[test]
fn an_accuracy_no_row_meets_is_refused_with_the_levels() {
    let si = scene();
    let table = si.iface.scene.accuracy.clone().unwrap();
    let tightest = table.levels.iter().map(|l| l.error).fold(1.0, f64::min);
    let host = Host::new();
    let (status, c) = start(&host, &[("accuracy", tightest / 10.0)], &[]);
    assert_eq!(status, fmi2Status::fmi2Error);
    let msg = host.last();
    assert!(msg.contains("parameter accuracy = ") && msg.contains("is not offered"), "{msg}");
    assert!(msg.contains(&table.levels_text()) && msg.contains("accuracy = 0"), "{msg}");
    unsafe { fmi2FreeInstance(c) };
    // out of its range: the rule of every parameter
    let (status, c) = start(&host, &[("accuracy", -1.0)], &[]);
    assert_eq!(status, fmi2Status::fmi2Error);
    assert!(host.last().contains("parameter accuracy = -1 is not allowed: it must be from 0 to 1"), "{}", host.last());
    unsafe { fmi2FreeInstance(c) };
}
