//! The FMI 3 layer's cost per communication step next to the FMI 2 layer's: the default scene
//! (`scenes/cantilever.xml`, 8 elements of order 2, maxStep = 1 ms) stepped through the
//! exported C functions of either version with the same calls per step: Set of the 6 tip
//! inputs, one DoStep, Get of every Float64 / Real output.
//!
//! `cargo run --release --example fmi3_step -- <fmi2|fmi3|both> <steps> [h]`:
//! * `both` times the two versions in interleaved rounds in one run (medians; the ratio
//!   FMI 3 / FMI 2 is what to read: the machine is shared and noisy);
//! * `fmi2` / `fmi3` run one version only, for callgrind:
//!   `valgrind --tool=callgrind target/release/examples/fmi3_step fmi3 100` minus the same with
//!   0 steps, divided by 100 = instructions per step. `h = 1e-13` (a negligible step the core
//!   skips) gives the layer's own work without the physics.
//!
//! Checked, not timed: both versions give bitwise equal outputs.
#![allow(non_snake_case)]

use quatbeam::fmi::binding::SceneInterface;
use quatbeam::fmi::fmi2::ffi::{fmi2CallbackFunctions, fmi2Component, fmi2Status};
use quatbeam::fmi::fmi3::api::*;
use quatbeam::fmi::fmi3::ffi::*;
use quatbeam::fmi::*;
use quatbeam::scene::interface::{Kind, Role};
use std::ffi::CString;
use std::hint::black_box;
use std::ptr::{null, null_mut};
use std::time::Instant;

struct Run {
    inputs: Vec<u32>,
    outputs: Vec<u32>,
    values: Vec<f64>,
}

fn run_setup() -> Run {
    let si = SceneInterface::default_scene().expect("the built-in scene");
    let pick = |f: &dyn Fn(&Role) -> bool| -> Vec<u32> {
        si.variables().iter().filter(|v| v.kind == Kind::Real && f(&v.role)).map(|v| v.vr).collect()
    };
    let inputs = pick(&|r| matches!(r, Role::Load { .. }));
    let outputs = pick(&|r| matches!(r, Role::Output(_)));
    Run { values: vec![0.0; outputs.len()], inputs, outputs }
}

fn load(t: f64) -> [f64; 6] {
    [5.0 * (30.0 * t).sin(), 30.0, -80.0 - 100.0 * t, 0.0, 2.0 * (20.0 * t).cos(), 0.0]
}

fn fmi2(steps: usize, h: f64, run: &mut Run) -> f64 {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let si = SceneInterface::default_scene().expect("the built-in scene");
    let (name, guid) = (CString::new("fmi2").unwrap(), CString::new(si.guid()).unwrap());
    let c: fmi2Component = unsafe { fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), null(), &callbacks, 0, 0) };
    let ok = fmi2Status::fmi2OK;
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), ok);
        assert_eq!(fmi2EnterInitializationMode(c), ok);
        assert_eq!(fmi2SetReal(c, run.inputs.as_ptr(), run.inputs.len(), load(0.0).as_ptr()), ok);
        assert_eq!(fmi2ExitInitializationMode(c), ok);
    }
    let start = Instant::now();
    let mut t = 0.0;
    for _ in 0..steps {
        unsafe {
            assert_eq!(fmi2SetReal(c, run.inputs.as_ptr(), run.inputs.len(), load(t).as_ptr()), ok);
            assert_eq!(fmi2DoStep(c, t, h, 1), ok);
            assert_eq!(fmi2GetReal(c, run.outputs.as_ptr(), run.outputs.len(), run.values.as_mut_ptr()), ok);
        }
        black_box(&run.values);
        t += h;
    }
    let seconds = start.elapsed().as_secs_f64();
    unsafe { fmi2FreeInstance(c) };
    seconds
}

fn fmi3(steps: usize, h: f64, run: &mut Run) -> f64 {
    let si = SceneInterface::default_scene().expect("the built-in scene");
    let (name, token) = (CString::new("fmi3").unwrap(), CString::new(si.guid()).unwrap());
    let c = unsafe {
        fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), null(), 0, 0, 0, 0, null(), 0, null_mut(), None, None)
    };
    let ok = fmi3Status::fmi3OK;
    let (ni, no) = (run.inputs.len(), run.outputs.len());
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), ok);
        assert_eq!(fmi3SetFloat64(c, run.inputs.as_ptr(), ni, load(0.0).as_ptr(), ni), ok);
        assert_eq!(fmi3ExitInitializationMode(c), ok);
    }
    let start = Instant::now();
    let mut t = 0.0;
    let (mut event, mut terminate, mut early, mut last) = (0, 0, 0, 0.0);
    for _ in 0..steps {
        unsafe {
            assert_eq!(fmi3SetFloat64(c, run.inputs.as_ptr(), ni, load(t).as_ptr(), ni), ok);
            assert_eq!(fmi3DoStep(c, t, h, 1, &mut event, &mut terminate, &mut early, &mut last), ok);
            assert_eq!(fmi3GetFloat64(c, run.outputs.as_ptr(), no, run.values.as_mut_ptr(), no), ok);
        }
        black_box(&run.values);
        t += h;
    }
    let seconds = start.elapsed().as_secs_f64();
    unsafe { fmi3FreeInstance(c) };
    seconds
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let which = args.first().map_or("both", String::as_str);
    let steps: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(200);
    let h: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1e-3);
    let mut run = run_setup();
    match which {
        "fmi2" => {
            fmi2(steps, h, &mut run);
        }
        "fmi3" => {
            fmi3(steps, h, &mut run);
        }
        _ => {
            // equal outputs first
            let mut other = run_setup();
            fmi2(steps, h, &mut run);
            fmi3(steps, h, &mut other);
            assert!(run.values.iter().zip(&other.values).all(|(a, b)| a.to_bits() == b.to_bits()), "FMI 2 and FMI 3 differ");
            let rounds = 11;
            let (mut two, mut three) = (Vec::new(), Vec::new());
            for r in 0..rounds {
                if r % 2 == 0 {
                    two.push(fmi2(steps, h, &mut run));
                    three.push(fmi3(steps, h, &mut run));
                } else {
                    three.push(fmi3(steps, h, &mut run));
                    two.push(fmi2(steps, h, &mut run));
                }
            }
            let (a, b) = (median(two), median(three));
            println!(
                "{steps} steps of h = {h} s, median of {rounds} interleaved rounds: FMI 2 {:.3} us/step, FMI 3 {:.3} us/step, ratio FMI 3 / FMI 2 = {:.4}",
                a / steps as f64 * 1e6,
                b / steps as f64 * 1e6,
                b / a
            );
        }
    }
}
