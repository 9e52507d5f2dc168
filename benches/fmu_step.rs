//! The FMI layer's own cost per communication step: the default scene (`scenes/cantilever.xml`,
//! S3: 8 elements of order 2, midpoint, maxStep = 1 ms) under the S3 tip force step
//! F = `S3_FORCE`, stepped through the exported C functions and through the library
//! `Simulation` built from the same scene with the same settings.
//!
//! Run with `cargo bench --bench fmu_step` (plain `std::time::Instant`, no criterion);
//! `-- --json PATH` also writes the numbers as JSON (read by `report/fmi_overhead.py`),
//! `--rounds N`, `--steps N` change the sizes. Every number is a median over interleaved
//! rounds (+1 warm-up round), with the spread (max - min) / median over the rounds.
//!
//! Discretisation: by default the issue-13 set-up, 8 elements of order 2 with one internal step
//! of 1 ms per communication step, whatever the scene's start values are (the parameters
//! `elements`, `order`, `maxStep` are set before initialisation, in the FMU by fmi2SetInteger /
//! fmi2SetReal and in the library through the same parameter values; `accuracy` and
//! `stepTolerance`, where the scene has them, are set to 0: fixed steps). `--as-shipped` keeps
//! every start value instead: the default FMU as a user gets it (one communication step may then
//! hold several internal steps). `--discretisation` prints the start values' discretisation as
//! one JSON line (elements, order, maxStep, stepTolerance: what `report/run.py` sweeps as the
//! default FMU's cell) and exits.
//!
//! Per round, from the state after fmi2ExitInitializationMode (a fresh instance; a clone of the
//! initialised `Simulation`), `STEPS` communication steps of h = 1 ms:
//! * **FMU tight loop**: fmi2SetReal of the 6 inputs + fmi2DoStep + fmi2GetReal of the 24 Real
//!   outputs + fmi2GetInteger of `solver.iterations`, the whole run timed once.
//! * **library tight loop**: what the FMU does for the same work: `set_load` + `set_load_rate`
//!   (as `SceneInterface::apply_inputs`), `advance(t + h - time, maxStep)` (the FMU lands on the
//!   host's `t + h`), and the same 25 outputs read through
//!   the library accessors (node state, support reaction, kinetic and strain energy).
//! * **lockstep**: both advance side by side, one communication step each in turn (the order
//!   alternating), every call timed: the per-step differences FMU - library are paired at the
//!   same physical state, so the state-dependent cost of Newton cancels, and so does most of
//!   the machine noise. This gives the split SetReal / DoStep - advance / GetReal - reads.
//! * **micro**: at the state after the run, batches of repeated calls of fmi2SetReal,
//!   fmi2GetReal (+ GetInteger), the library reads, and the FMU state functions
//!   (fmi2GetFMUstate into a new and into an existing state, fmi2SetFMUstate,
//!   fmi2SerializedFMUstateSize, fmi2SerializeFMUstate, fmi2DeSerializeFMUstate, and the three
//!   calls a checkpointing master makes per step: GetFMUstate + SerializedFMUstateSize +
//!   SerializeFMUstate), next to the library's `Simulation::clone`; and fmi2DoStep with a
//!   negligible step (h = 1e-13 s, which the library skips), against the library's same call:
//!   the FMI layer's per-doStep work without the physics.
//!
//! Checked, not timed: the FMU and the library take the same Newton iterations in every step
//! (the FMU's `solver.iterations` against `StepStats::iterations`) and give bitwise equal
//! outputs; the host logger is never called during the runs.
#![allow(non_snake_case)]

use std::ffi::{c_char, CString};
mod common;
use common::{median, spread};
use std::hint::black_box;
use std::ptr::null_mut;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use quatbeam::fmi::binding::SceneInterface;
use quatbeam::fmi::fmi2::ffi::*;
use quatbeam::fmi::*;
use quatbeam::loads::Wrench;
use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, NodeRef};
use quatbeam::scene::interface::Interface;
use quatbeam::scene::interface::{Causality, Kind, Variable};
use quatbeam::scene::ParamValue;
use quatbeam::scenes::{self, S3_FORCE};
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::Simulation;

const H: f64 = 1e-3;

/// Calls of the host logger (must stay 0 during the timed runs: logging is off).
static LOG_CALLS: AtomicUsize = AtomicUsize::new(0);

unsafe extern "C" fn count_log(
    _env: fmi2ComponentEnvironment,
    _name: fmi2String,
    _status: fmi2Status,
    _category: fmi2String,
    _format: fmi2String,
    _message: fmi2String,
) {
    LOG_CALLS.fetch_add(1, Ordering::Relaxed);
}

fn callbacks() -> fmi2CallbackFunctions {
    type Six = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, fmi2String);
    type Variadic = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    // SAFETY: the FMU calls the logger with the format "%s" and one string; on x86-64 SysV the
    // caller passes these in registers exactly as for the non-variadic 6-argument function
    // (the same cast as tests/fmi_c_api.rs).
    let logger: fmi2CallbackLogger = Some(unsafe { std::mem::transmute::<Six, Variadic>(count_log as Six) });
    fmi2CallbackFunctions { logger, allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: null_mut() }
}

fn ok(s: fmi2Status, what: &str) {
    assert_eq!(s, fmi2Status::fmi2OK, "{what}");
}

/// The interface of the default scene as a host sees it (value references from the table).
struct Refs {
    inputs: Vec<fmi2ValueReference>,
    outputs: Vec<fmi2ValueReference>,
    iterations: fmi2ValueReference,
    input_values: Vec<f64>,
    /// Parameters set before initialisation (empty: the scene's start values).
    params: Vec<(String, fmi2ValueReference, ParamValue)>,
}

/// The parameter values of the issue-13 set-up (8 el. P2, 1 ms, fixed steps): the required ones
/// and those set only where the scene declares them.
fn todays_discretisation(vars: &[Variable]) -> Vec<(String, fmi2ValueReference, ParamValue)> {
    let required = [("elements", ParamValue::Integer(8)), ("order", ParamValue::Integer(2)), ("maxStep", ParamValue::Real(H))];
    let mut out = Vec::new();
    for (name, value) in required {
        let v = vars.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("the default scene has no parameter {name}"));
        out.push((name.to_owned(), v.vr, value));
    }
    for name in ["accuracy", "stepTolerance"] {
        if let Some(v) = vars.iter().find(|v| v.name == name && v.causality == Causality::Parameter) {
            let zero = match v.kind {
                Kind::Integer => ParamValue::Integer(0),
                Kind::Real => ParamValue::Real(0.0),
                k => panic!("parameter {name} of kind {k:?}"),
            };
            out.push((name.to_owned(), v.vr, zero));
        }
    }
    out
}

/// The variables of the built-in default scene.
fn variables() -> Vec<Variable> {
    SceneInterface::default_scene().expect("the built-in scene").variables().to_vec()
}

/// The GUID the built-in default scene answers to.
fn guid() -> String {
    SceneInterface::default_scene().expect("the built-in scene").guid().to_owned()
}

fn refs(as_shipped: bool) -> Refs {
    let vars = variables();
    let params = if as_shipped { Vec::new() } else { todays_discretisation(&vars) };
    let vr = |name: &str| vars.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}")).vr;
    let inputs: Vec<_> = ["tip.force.x", "tip.force.y", "tip.force.z", "tip.moment.x", "tip.moment.y", "tip.moment.z"]
        .iter()
        .map(|n| vr(n))
        .collect();
    let input_values = vec![S3_FORCE[0], S3_FORCE[1], S3_FORCE[2], 0.0, 0.0, 0.0];
    let outputs: Vec<_> =
        vars.iter().filter(|v| v.causality == Causality::Output && v.kind == Kind::Real).map(|v| v.vr).collect();
    let ints: Vec<_> = vars.iter().filter(|v| v.causality == Causality::Output && v.kind == Kind::Integer).collect();
    assert_eq!(ints.len(), 1, "the default scene has one Integer output");
    assert_eq!(ints[0].name, "solver.iterations");
    Refs { inputs, outputs, iterations: ints[0].vr, input_values, params }
}

/// An initialised FMU instance (the default scene, inputs = the S3 step load from t = 0).
struct Fmu {
    c: fmi2Component,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Fmu {
    fn new(r: &Refs) -> Fmu {
        let callbacks = Box::new(callbacks());
        let name = CString::new("bench").unwrap();
        let guid = CString::new(guid()).unwrap();
        // no resources: the built-in default scene (the one the packaged quatbeam.fmu holds)
        let c = unsafe { fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &*callbacks, 0, 0) };
        assert!(!c.is_null());
        unsafe {
            for (name, vr, value) in &r.params {
                match *value {
                    ParamValue::Integer(i) => ok(fmi2SetInteger(c, vr, 1, &i), name),
                    ParamValue::Real(x) => ok(fmi2SetReal(c, vr, 1, &x), name),
                    ParamValue::Boolean(_) => unreachable!("no Boolean parameter is set"),
                }
            }
            ok(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "setup");
            ok(fmi2EnterInitializationMode(c), "enter");
            ok(fmi2SetReal(c, r.inputs.as_ptr(), r.inputs.len(), r.input_values.as_ptr()), "inputs");
            ok(fmi2ExitInitializationMode(c), "exit");
        }
        Fmu { c, _callbacks: callbacks }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// One FMU communication step as a host makes it; returns the Newton iterations output.
#[inline(always)]
fn fmu_step(f: &Fmu, r: &Refs, t: f64, out: &mut [f64]) -> i32 {
    let mut it = 0;
    unsafe {
        ok(fmi2SetReal(f.c, r.inputs.as_ptr(), r.inputs.len(), r.input_values.as_ptr()), "SetReal");
        ok(fmi2DoStep(f.c, t, H, fmi2True), "DoStep");
        ok(fmi2GetReal(f.c, r.outputs.as_ptr(), r.outputs.len(), out.as_mut_ptr()), "GetReal");
        ok(fmi2GetInteger(f.c, &r.iterations, 1, &mut it), "GetInteger");
    }
    it
}

/// The library side: the simulation built from the same scene and the nodes of its ports.
#[derive(Clone)]
struct Lib {
    sim: Simulation,
    tip: usize,
    root: usize,
    load: usize,
    max_step: f64,
    /// The discretisation, in words (for the printed table and the JSON record).
    spec: String,
    /// The same as a JSON object (`--discretisation`).
    json: String,
}

fn library(r: &Refs) -> Lib {
    let iface = Interface::from_scene_text(include_str!("../scenes/cantilever.xml")).expect("scene");
    assert_eq!(iface.guid, guid(), "scenes/cantilever.xml is the built-in default scene");
    let scene = &iface.scene;
    let value = |p: usize| {
        let name = &scene.params[p].name;
        r.params.iter().find(|(n, _, _)| n == name).map_or(scene.params[p].start, |(_, _, v)| *v)
    };
    let setup = quatbeam::runtime::setup(scene, &value).expect("setup");
    if !r.params.is_empty() {
        // the issue-13 set-up: S3 with 8 elements of order 2, one internal step per
        // communication step, fixed steps and the library's default Newton settings
        assert_eq!(setup.spec, scenes::s3(8, 2, NodePlacement::Equispaced), "the default scene is S3, 8 el. P2");
        assert_eq!(setup.settings.tolerance, 1e-8);
        assert_eq!(setup.settings.max_iterations, 25);
        assert!(setup.settings.error_control.is_none(), "fixed steps");
        assert_eq!(setup.max_step, Some(H), "one internal step per communication step");
    }
    // None: one internal step per communication step
    let max_step = setup.max_step.unwrap_or(H);
    assert!(!setup.static_mode);
    let d = &setup.spec.discretisation;
    let elements: usize = setup.spec.geometry.segments.iter().map(|s| s.elements).sum();
    let mut spec = format!("{elements} el. P{}, maxStep = {max_step} s", d.order);
    if let Some(ec) = setup.settings.error_control {
        spec += &format!(", stepTolerance = {}", ec.tolerance);
    }
    let json = format!(
        "{{\"elements\": {elements}, \"order\": {}, \"max_step\": {max_step:e}, \"step_tolerance\": {:e}}}",
        d.order,
        setup.settings.error_control.map_or(0.0, |ec| ec.tolerance)
    );
    let model = BeamModel::build(&setup.spec).expect("model");
    let tip = model.node(NodeRef::End).expect("tip");
    let root = model.node(NodeRef::Start).expect("root");
    let mut sim = Simulation::new(model, setup.settings).expect("simulation");
    sim.set_time(0.0);
    let load = sim.add_point_load(tip, false);
    sim.set_load(load, Vec3::from(S3_FORCE), Vec3::zeros());
    sim.initialize().expect("initial acceleration");
    Lib { sim, tip, root, load, max_step, spec, json }
}

/// The 24 Real outputs in the FMU's order, through the library's accessors.
#[inline(always)]
fn lib_reads(l: &Lib, out: &mut [f64]) {
    let s = &l.sim;
    let (p, v, a, q, w) = (
        s.node_position(l.tip),
        s.node_velocity(l.tip),
        s.node_acceleration(l.tip),
        s.node_orientation(l.tip),
        s.node_angular_velocity(l.tip),
    );
    let Wrench { force: f, moment: m } = s.support_reaction(l.root).expect("clamped root");
    let vals = [
        p.x,
        p.y,
        p.z,
        v.x,
        v.y,
        v.z,
        a.x,
        a.y,
        a.z,
        q.w,
        q.i,
        q.j,
        q.k,
        w.x,
        w.y,
        w.z,
        f.x,
        f.y,
        f.z,
        m.x,
        m.y,
        m.z,
        s.kinetic_energy(),
        s.strain_energy(),
    ];
    out.copy_from_slice(&vals);
}

#[inline(always)]
fn lib_inputs(l: &mut Lib) {
    l.sim.set_load(l.load, Vec3::from(S3_FORCE), Vec3::zeros());
    l.sim.set_load_rate(l.load, Vec3::zeros(), Vec3::zeros());
}

/// The duration the FMU advances by in the step from `t = k h` (it lands on the host's
/// `t + h`, so the internal step carries the host's round-off, as in `Core::do_step`).
#[inline(always)]
fn duration(l: &Lib, k: usize) -> f64 {
    (k as f64 * H + H - l.sim.time()).max(0.0)
}

#[inline(always)]
fn lib_step(l: &mut Lib, k: usize, out: &mut [f64]) -> usize {
    lib_inputs(l);
    let st = l.sim.advance(duration(l, k), l.max_step).expect("S3 step");
    lib_reads(l, out);
    st.iterations
}

/// The mean seconds per call of `f` over a batch sized (from a warm-up and a calibration
/// call) to last about `seconds`; `samples` such batches.
fn batches(samples: usize, seconds: f64, mut f: impl FnMut()) -> Vec<f64> {
    f();
    let t = Instant::now();
    f();
    let n = ((seconds / t.elapsed().as_secs_f64().max(1e-9)) as usize).clamp(1, 1_000_000);
    (0..samples)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..n {
                f();
            }
            t.elapsed().as_secs_f64() / n as f64
        })
        .collect()
}

/// Per-round results (seconds; each entry one round).
#[derive(Default)]
struct Rounds {
    fmu: Vec<f64>,
    lib: Vec<f64>,
    /// the same tight loops, this thread's CPU time
    fmu_cpu: Vec<f64>,
    lib_cpu: Vec<f64>,
    /// lockstep, per round: median over the round's steps
    ls_fmu: Vec<f64>,
    ls_lib: Vec<f64>,
    ls_diff: Vec<f64>,
    ls_set: Vec<f64>,
    ls_lib_set: Vec<f64>,
    ls_dostep: Vec<f64>,
    ls_advance: Vec<f64>,
    ls_dostep_diff: Vec<f64>,
    ls_get: Vec<f64>,
    ls_reads: Vec<f64>,
    ls_get_diff: Vec<f64>,
    /// micro (median of the round's batches)
    m_set: Vec<f64>,
    m_get: Vec<f64>,
    m_reads: Vec<f64>,
    m_get_state_new: Vec<f64>,
    m_get_state_reuse: Vec<f64>,
    m_set_state: Vec<f64>,
    m_size: Vec<f64>,
    m_serialize: Vec<f64>,
    m_deserialize: Vec<f64>,
    m_checkpoint: Vec<f64>,
    m_sim_clone: Vec<f64>,
    m_dostep_eps: Vec<f64>,
    m_lib_eps: Vec<f64>,
    m_loop_eps: Vec<f64>,
    m_lib_loop_eps: Vec<f64>,
    state_bytes: usize,
    iterations: usize,
}

/// CPU seconds of this thread (`CLOCK_THREAD_CPUTIME_ID`): a tight loop's time without the
/// preemptions of the shared machine.
fn thread_cpu_seconds() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes into the timespec we own.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// A tight loop's mean seconds per step: (wall, this thread's CPU), and the iterations.
fn tight_fmu(r: &Refs, steps: usize) -> ((f64, f64), usize) {
    let f = Fmu::new(r);
    let mut out = vec![0.0; r.outputs.len()];
    let mut its = 0usize;
    let c0 = thread_cpu_seconds();
    let t0 = Instant::now();
    for k in 0..steps {
        its += fmu_step(&f, r, k as f64 * H, &mut out) as usize;
    }
    let dt = t0.elapsed().as_secs_f64();
    let dc = thread_cpu_seconds() - c0;
    black_box(&out);
    ((dt / steps as f64, dc / steps as f64), its)
}

fn tight_lib(base: &Lib, steps: usize) -> ((f64, f64), usize) {
    let mut l = base.clone();
    let mut out = vec![0.0; 24];
    let mut its = 0usize;
    let c0 = thread_cpu_seconds();
    let t0 = Instant::now();
    for k in 0..steps {
        its += lib_step(&mut l, k, &mut out);
    }
    let dt = t0.elapsed().as_secs_f64();
    let dc = thread_cpu_seconds() - c0;
    black_box(&out);
    ((dt / steps as f64, dc / steps as f64), its)
}

/// Lockstep run: per step [set, dostep, get] for the FMU and [inputs, advance, reads] for the
/// library (seconds); checks iterations and outputs step by step.
fn lockstep(r: &Refs, base: &Lib, steps: usize) -> (Vec<[f64; 3]>, Vec<[f64; 3]>, Fmu, Lib) {
    let f = Fmu::new(r);
    let mut l = base.clone();
    let (mut of, mut ol) = (vec![0.0; r.outputs.len()], vec![0.0; 24]);
    let (mut tf, mut tl) = (Vec::with_capacity(steps), Vec::with_capacity(steps));
    for k in 0..steps {
        let t = k as f64 * H;
        let mut run_fmu = || {
            let mut it = 0;
            let t0 = Instant::now();
            unsafe { ok(fmi2SetReal(f.c, r.inputs.as_ptr(), r.inputs.len(), r.input_values.as_ptr()), "SetReal") };
            let t1 = Instant::now();
            unsafe { ok(fmi2DoStep(f.c, t, H, fmi2True), "DoStep") };
            let t2 = Instant::now();
            unsafe {
                ok(fmi2GetReal(f.c, r.outputs.as_ptr(), r.outputs.len(), of.as_mut_ptr()), "GetReal");
                ok(fmi2GetInteger(f.c, &r.iterations, 1, &mut it), "GetInteger");
            }
            let t3 = Instant::now();
            tf.push([(t1 - t0).as_secs_f64(), (t2 - t1).as_secs_f64(), (t3 - t2).as_secs_f64()]);
            it
        };
        let mut run_lib = || {
            let t0 = Instant::now();
            lib_inputs(&mut l);
            let t1 = Instant::now();
            let st = l.sim.advance(duration(&l, k), l.max_step).expect("S3 step");
            let t2 = Instant::now();
            lib_reads(&l, &mut ol);
            let t3 = Instant::now();
            tl.push([(t1 - t0).as_secs_f64(), (t2 - t1).as_secs_f64(), (t3 - t2).as_secs_f64()]);
            st.iterations
        };
        let (itf, itl) = if k % 2 == 0 {
            let a = run_fmu();
            (a, run_lib())
        } else {
            let b = run_lib();
            (run_fmu(), b)
        };
        assert_eq!(itf as usize, itl, "step {k}: Newton iterations differ (FMU {itf}, library {itl})");
        assert!(of.iter().zip(&ol).all(|(a, b)| a.to_bits() == b.to_bits()), "step {k}: outputs differ\n{of:?}\n{ol:?}");
    }
    (tf, tl, f, l)
}

fn micro(r: &Refs, f: &Fmu, l: &Lib, out: &mut Rounds) {
    const SAMPLES: usize = 5;
    const SECONDS: f64 = 2e-4;
    let c = f.c;
    let mut of = vec![0.0; r.outputs.len()];
    let mut it = 0;
    let med = |v: Vec<f64>| median(&v);
    out.m_set.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2SetReal(c, r.inputs.as_ptr(), r.inputs.len(), r.input_values.as_ptr()), "SetReal");
    })));
    out.m_get.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2GetReal(c, r.outputs.as_ptr(), r.outputs.len(), of.as_mut_ptr()), "GetReal");
        ok(fmi2GetInteger(c, &r.iterations, 1, &mut it), "GetInteger");
    })));
    black_box(&of);
    let mut ol = vec![0.0; 24];
    out.m_reads.push(med(batches(SAMPLES, SECONDS, || {
        lib_reads(black_box(l), &mut ol);
        black_box(&ol);
    })));
    out.m_get_state_new.push(med(batches(SAMPLES, SECONDS, || unsafe {
        let mut s: fmi2FMUstate = null_mut();
        ok(fmi2GetFMUstate(c, &mut s), "GetFMUstate");
        ok(fmi2FreeFMUstate(c, &mut s), "FreeFMUstate");
    })));
    let mut s: fmi2FMUstate = null_mut();
    unsafe { ok(fmi2GetFMUstate(c, &mut s), "GetFMUstate") };
    out.m_get_state_reuse.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2GetFMUstate(c, &mut s), "GetFMUstate (reuse)");
    })));
    out.m_set_state.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2SetFMUstate(c, s), "SetFMUstate");
    })));
    let mut size = 0usize;
    out.m_size.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2SerializedFMUstateSize(c, s, &mut size), "SerializedFMUstateSize");
    })));
    let mut bytes = vec![0 as c_char; size];
    out.m_serialize.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), bytes.len()), "SerializeFMUstate");
    })));
    // a checkpointing master, every step: take the state, ask its size, serialize it
    out.m_checkpoint.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2GetFMUstate(c, &mut s), "GetFMUstate (reuse)");
        ok(fmi2SerializedFMUstateSize(c, s, &mut size), "SerializedFMUstateSize");
        ok(fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), bytes.len()), "SerializeFMUstate");
    })));
    let mut d: fmi2FMUstate = null_mut();
    unsafe { ok(fmi2GetFMUstate(c, &mut d), "GetFMUstate") };
    out.m_deserialize.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2DeSerializeFMUstate(c, bytes.as_ptr(), bytes.len(), &mut d), "DeSerializeFMUstate");
    })));
    out.m_sim_clone.push(med(batches(SAMPLES, SECONDS, || {
        black_box(black_box(&l.sim).clone());
    })));
    out.state_bytes = size;
    unsafe {
        ok(fmi2FreeFMUstate(c, &mut s), "FreeFMUstate");
        ok(fmi2FreeFMUstate(c, &mut d), "FreeFMUstate");
    }
    // fmi2DoStep with a negligible step: everything the FMU does per doStep except the
    // internal steps (the library returns at once: no step below 1e-9 maxStep)
    let mut t = f64::NAN;
    let time = variables().swap_remove(0);
    unsafe { ok(fmi2GetReal(c, &time.vr, 1, &mut t), "time") };
    assert_eq!(time.name, "time");
    out.m_dostep_eps.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2DoStep(c, t, EPS, fmi2True), "DoStep (negligible step)");
        t += EPS;
    })));
    let mut l = l.clone();
    out.m_lib_eps.push(med(batches(SAMPLES, SECONDS, || {
        lib_inputs(&mut l);
        black_box(l.sim.advance(EPS, l.max_step).expect("negligible step"));
    })));
    // the whole host step with a negligible step: the interface cost of one communication
    // step without the physics (report/fmi_overhead.py runs the same loop through Python)
    out.m_loop_eps.push(med(batches(SAMPLES, SECONDS, || unsafe {
        ok(fmi2SetReal(c, r.inputs.as_ptr(), r.inputs.len(), r.input_values.as_ptr()), "SetReal");
        ok(fmi2DoStep(c, t, EPS, fmi2True), "DoStep (negligible step)");
        t += EPS;
        ok(fmi2GetReal(c, r.outputs.as_ptr(), r.outputs.len(), of.as_mut_ptr()), "GetReal");
        ok(fmi2GetInteger(c, &r.iterations, 1, &mut it), "GetInteger");
    })));
    black_box(&of);
    out.m_lib_loop_eps.push(med(batches(SAMPLES, SECONDS, || {
        lib_inputs(&mut l);
        black_box(l.sim.advance(EPS, l.max_step).expect("negligible step"));
        lib_reads(&l, &mut ol);
        black_box(&ol);
    })));
    let _ = c;
}

/// A step the library skips (below 1e-9 maxStep).
const EPS: f64 = 1e-13;

fn round(r: &Refs, base: &Lib, steps: usize, order: bool, out: &mut Rounds, keep: bool) {
    let ((fmu, itf), (lib, itl)) = if order {
        let a = tight_fmu(r, steps);
        (a, tight_lib(base, steps))
    } else {
        let b = tight_lib(base, steps);
        (tight_fmu(r, steps), b)
    };
    assert_eq!(itf, itl, "Newton iterations differ over the run (FMU {itf}, library {itl})");
    let (tf, tl, f, l) = lockstep(r, base, steps);
    let col = |v: &[[f64; 3]], k: usize| v.iter().map(|x| x[k]).collect::<Vec<_>>();
    let tot = |v: &[[f64; 3]]| v.iter().map(|x| x[0] + x[1] + x[2]).collect::<Vec<_>>();
    let diff = |a: Vec<f64>, b: Vec<f64>| a.iter().zip(&b).map(|(x, y)| x - y).collect::<Vec<_>>();
    if keep {
        out.fmu.push(fmu.0);
        out.lib.push(lib.0);
        out.fmu_cpu.push(fmu.1);
        out.lib_cpu.push(lib.1);
        out.iterations = itf;
        out.ls_fmu.push(median(&tot(&tf)));
        out.ls_lib.push(median(&tot(&tl)));
        out.ls_diff.push(median(&diff(tot(&tf), tot(&tl))));
        out.ls_set.push(median(&col(&tf, 0)));
        out.ls_lib_set.push(median(&col(&tl, 0)));
        out.ls_dostep.push(median(&col(&tf, 1)));
        out.ls_advance.push(median(&col(&tl, 1)));
        out.ls_dostep_diff.push(median(&diff(col(&tf, 1), col(&tl, 1))));
        out.ls_get.push(median(&col(&tf, 2)));
        out.ls_reads.push(median(&col(&tl, 2)));
        out.ls_get_diff.push(median(&diff(col(&tf, 2), col(&tl, 2))));
    }
    let mut m = Rounds::default();
    micro(r, &f, &l, if keep { &mut *out } else { &mut m });
}

fn arg(args: &[String], name: &str) -> Option<String> {
    args.iter().position(|a| a == name).and_then(|i| args.get(i + 1).cloned())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rounds: usize = arg(&args, "--rounds").map_or(25, |s| s.parse().expect("--rounds N"));
    let steps: usize = arg(&args, "--steps").map_or(200, |s| s.parse().expect("--steps N"));
    let json = arg(&args, "--json");
    let as_shipped = args.iter().any(|a| a == "--as-shipped");
    let r = refs(as_shipped || args.iter().any(|a| a == "--discretisation"));
    if args.iter().any(|a| a == "--discretisation") {
        let l = library(&r);
        println!("{}", l.json);
        return;
    }
    assert_eq!(r.outputs.len(), 24);
    let base = library(&r);
    // internal steps and factorisations per communication step, from one untimed library run
    let (internal_steps, factorizations) = {
        let mut l = base.clone();
        let mut o = vec![0.0; 24];
        let (mut n, mut f) = (0usize, 0usize);
        for k in 0..steps {
            lib_inputs(&mut l);
            let st = l.sim.advance(duration(&l, k), l.max_step).expect("S3 step");
            lib_reads(&l, &mut o);
            n += st.steps;
            f += st.factorisations;
        }
        (n as f64 / steps as f64, f as f64 / steps as f64)
    };
    let mut out = Rounds::default();
    for k in 0..=rounds {
        round(&r, &base, steps, k % 2 == 0, &mut out, k > 0);
    }
    assert_eq!(LOG_CALLS.load(Ordering::Relaxed), 0, "the FMU logged during the runs (logging is off)");

    let us = 1e6;
    let m = |v: &[f64]| median(v) * us;
    let row = |name: &str, v: &[f64], note: &str| println!("| {name} | {:.2} | {:.0} % | {note} |", m(v), 100.0 * spread(v));
    let its_per_step = out.iterations as f64 / steps as f64;
    println!(
        "default scene (scenes/cantilever.xml = S3, {}{}, midpoint), tip force step F = {S3_FORCE:?} N, \
         h = 1 ms: {rounds} rounds (+1 warm-up) of {steps} communication steps from t = 0; medians over rounds, times in us; \
         Newton iterations per step {its_per_step:.2} in both (checked step by step), internal steps per step \
         {internal_steps:.2}, factorisations per step {factorizations:.2}; outputs bitwise equal\n",
        base.spec,
        if as_shipped { ", the scene's start values" } else { ", set before initialisation" }
    );
    println!("| per communication step | median [us] | spread | what |");
    println!("|---|---|---|---|");
    row("FMU, tight loop", &out.fmu, "fmi2SetReal (6) + fmi2DoStep + fmi2GetReal (24) + fmi2GetInteger (1)");
    row("library, tight loop", &out.lib, "set_load + set_load_rate + advance + the same 25 outputs read");
    row("FMU, tight loop, thread CPU time", &out.fmu_cpu, "the same loop, CLOCK_THREAD_CPUTIME_ID (no preemption)");
    row("library, tight loop, thread CPU time", &out.lib_cpu, "");
    let tight_diff: Vec<f64> = out.fmu.iter().zip(&out.lib).map(|(a, b)| a - b).collect();
    row("FMU - library, tight loops", &tight_diff, "per round; noisy: the difference of two ~equal numbers");
    row("FMU, lockstep", &out.ls_fmu, "same, every call timed, alternating with the library step by step");
    row("library, lockstep", &out.ls_lib, "");
    row(
        "FMU - library, lockstep",
        &out.ls_diff,
        "median of the per-step differences at equal states; the step's jitter hides < 1 us",
    );
    println!("\nbreakdown (lockstep, medians over steps, then over rounds)\n");
    println!("| part | FMU [us] | library [us] | FMU - library [us] | spread of the difference |");
    println!("|---|---|---|---|---|");
    let brow = |name: &str, a: &[f64], b: &[f64], d: &[f64]| {
        println!("| {name} | {:.2} | {:.2} | {:.2} | {:.0} % |", m(a), m(b), m(d), 100.0 * spread(d))
    };
    let set_diff: Vec<f64> = out.ls_set.iter().zip(&out.ls_lib_set).map(|(a, b)| a - b).collect();
    brow("inputs: fmi2SetReal (6) / set_load + set_load_rate", &out.ls_set, &out.ls_lib_set, &set_diff);
    brow("step: fmi2DoStep / advance", &out.ls_dostep, &out.ls_advance, &out.ls_dostep_diff);
    brow("outputs: fmi2GetReal (24) + fmi2GetInteger / accessors", &out.ls_get, &out.ls_reads, &out.ls_get_diff);
    // the FMI layer per step, in place: the set and get calls as timed in the lockstep run
    // (caches as the physics leaves them), plus the layer's work inside fmi2DoStep, which only
    // the negligible step isolates (DoStep - advance in the lockstep run is within the jitter)
    let in_place: Vec<f64> =
        (0..out.ls_set.len()).map(|i| set_diff[i] + out.ls_get_diff[i] + out.m_dostep_eps[i] - out.m_lib_eps[i]).collect();
    println!(
        "\n**FMI layer per communication step, in place**: (SetReal - inputs) + (GetReal + GetInteger - reads) from the \
         lockstep run + (DoStep - advance) with a negligible step = {:.2} us (spread {:.0} %)",
        m(&in_place),
        100.0 * spread(&in_place)
    );
    println!("\nmicro, at the state after the run (batches of ~200 us, median of 5 per round, then over rounds)\n");
    println!("| call | median [us] | spread |");
    println!("|---|---|---|");
    let mrow = |name: &str, v: &[f64]| println!("| {name} | {:.3} | {:.0} % |", m(v), 100.0 * spread(v));
    mrow("fmi2SetReal (6 inputs)", &out.m_set);
    mrow("fmi2GetReal (24) + fmi2GetInteger (1)", &out.m_get);
    mrow("library reads of the same 25 outputs", &out.m_reads);
    mrow("fmi2GetFMUstate (new) + fmi2FreeFMUstate", &out.m_get_state_new);
    mrow("fmi2GetFMUstate (into an existing state)", &out.m_get_state_reuse);
    mrow("fmi2SetFMUstate", &out.m_set_state);
    mrow("fmi2SerializedFMUstateSize", &out.m_size);
    mrow(&format!("fmi2SerializeFMUstate ({} bytes)", out.state_bytes), &out.m_serialize);
    mrow("fmi2DeSerializeFMUstate (into an existing state)", &out.m_deserialize);
    mrow("checkpoint: fmi2GetFMUstate (existing) + SerializedFMUstateSize + SerializeFMUstate", &out.m_checkpoint);
    mrow("library Simulation::clone", &out.m_sim_clone);
    mrow(&format!("fmi2DoStep, negligible step (h = {EPS:e} s: no internal step)"), &out.m_dostep_eps);
    mrow("library set_load + set_load_rate + advance, the same negligible step", &out.m_lib_eps);
    mrow("host step with a negligible step: SetReal + DoStep + GetReal + GetInteger", &out.m_loop_eps);
    mrow("library: inputs + advance (negligible step) + reads", &out.m_lib_loop_eps);
    let m_layer: Vec<f64> = (0..out.m_set.len())
        .map(|i| out.m_set[i] + out.m_get[i] + out.m_dostep_eps[i] - out.m_reads[i] - out.m_lib_eps[i])
        .collect();
    println!(
        "\n**FMI layer per communication step, micro (warm caches)**: SetReal + (GetReal + GetInteger - library reads) + \
         (DoStep - inputs - advance, negligible step) = {:.2} us (spread {:.0} %)",
        m(&m_layer),
        100.0 * spread(&m_layer)
    );

    if let Some(path) = json {
        // (a median of 0, e.g. the doStep - advance difference of a layer that costs nothing
        // measurable, has no relative spread: null, JSON has no infinity)
        let stat = |v: &[f64]| {
            let s = spread(v);
            format!(
                "{{\"median_us\": {:.4}, \"spread\": {}, \"rounds_us\": [{}]}}",
                m(v),
                if s.is_finite() { format!("{s:.4}") } else { "null".to_string() },
                v.iter().map(|x| format!("{:.4}", x * us)).collect::<Vec<_>>().join(", ")
            )
        };
        let fields = [
            ("fmu_tight", stat(&out.fmu)),
            ("lib_tight", stat(&out.lib)),
            ("fmu_tight_cpu", stat(&out.fmu_cpu)),
            ("lib_tight_cpu", stat(&out.lib_cpu)),
            ("diff_tight", stat(&tight_diff)),
            ("fmu_lockstep", stat(&out.ls_fmu)),
            ("lib_lockstep", stat(&out.ls_lib)),
            ("diff_lockstep", stat(&out.ls_diff)),
            ("set_fmu", stat(&out.ls_set)),
            ("set_lib", stat(&out.ls_lib_set)),
            ("set_diff", stat(&set_diff)),
            ("fmi_layer_in_place", stat(&in_place)),
            ("dostep_fmu", stat(&out.ls_dostep)),
            ("advance_lib", stat(&out.ls_advance)),
            ("dostep_diff", stat(&out.ls_dostep_diff)),
            ("get_fmu", stat(&out.ls_get)),
            ("reads_lib", stat(&out.ls_reads)),
            ("get_diff", stat(&out.ls_get_diff)),
            ("micro_set_real", stat(&out.m_set)),
            ("micro_get_real_int", stat(&out.m_get)),
            ("micro_lib_reads", stat(&out.m_reads)),
            ("micro_get_fmu_state_new_free", stat(&out.m_get_state_new)),
            ("micro_get_fmu_state_reuse", stat(&out.m_get_state_reuse)),
            ("micro_set_fmu_state", stat(&out.m_set_state)),
            ("micro_serialized_size", stat(&out.m_size)),
            ("micro_serialize", stat(&out.m_serialize)),
            ("micro_deserialize", stat(&out.m_deserialize)),
            ("micro_checkpoint", stat(&out.m_checkpoint)),
            ("micro_sim_clone", stat(&out.m_sim_clone)),
            ("micro_dostep_negligible", stat(&out.m_dostep_eps)),
            ("micro_lib_negligible", stat(&out.m_lib_eps)),
            ("micro_fmi_layer", stat(&m_layer)),
            ("micro_loop_negligible", stat(&out.m_loop_eps)),
            ("micro_lib_loop_negligible", stat(&out.m_lib_loop_eps)),
        ];
        let mut s = format!(
            "{{\"rounds\": {rounds}, \"steps\": {steps}, \"h\": {H}, \"iterations_per_step\": {its_per_step}, \"internal_steps_per_step\": {internal_steps}, \"factorizations_per_step\": {factorizations}, \"discretisation\": \"{}\", \"as_shipped\": {as_shipped}, \"state_bytes\": {}, \"outputs_real\": {}, \"inputs\": {}",
            base.spec,
            out.state_bytes,
            r.outputs.len(),
            r.inputs.len()
        );
        for (k, v) in fields {
            s += &format!(", \"{k}\": {v}");
        }
        s += "}\n";
        std::fs::write(&path, s).unwrap_or_else(|e| panic!("cannot write {path}: {e}"));
        println!("\nwrote {path}");
    }
}
