//! A time step allocates nothing (issue 13): a counting global allocator (test code only)
//! counts the allocations of `Simulation::advance` over one step after warm-up, for the
//! default scene (S3, 8 elements of order 2, h = 1 ms, midpoint scheme), for the
//! beta-gamma scheme, and for S3 with dead and follower line loads whose values change in
//! time, and the test fails on any.
//!
//! The same through the FMU: a host's whole communication step — set every Real input (FMI 2
//! also their slopes, fmi2SetRealInputDerivatives), fmi2DoStep / fmi3DoStep, get every output
//! (Real, Integer, Boolean) — counted over steps after warm-up, for the built-in default scene
//! as shipped and in the issue-13 set-up (8 el. P2, one internal step of 1 ms), and (FMI 2)
//! for every scene of `scenes/` loaded from a resources folder (line loads, drives, sections
//! along the span, and the static scenes, whose doStep is an equilibrium solve in load
//! increments).

#![allow(non_snake_case)]

use quatbeam::fmi::binding::SceneInterface;
use quatbeam::fmi::fmi2::ffi::*;
use quatbeam::fmi::fmi3::api::*;
use quatbeam::fmi::fmi3::ffi::*;
use quatbeam::fmi::*;
use quatbeam::loads::Wrench;
use quatbeam::math::Vec3;
use quatbeam::model::BeamModel;
use quatbeam::scene::interface::{Causality, Interface, Kind, Variable};
use quatbeam::scene::ParamValue;
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};

/// Counts the allocations (alloc, alloc_zeroed, realloc) of the thread that armed it.
struct Counting;

thread_local! {
    static ARMED: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<u64> = const { Cell::new(0) };
}

fn note() {
    // try_with: the thread-locals may be gone while a thread exits
    let _ = ARMED.try_with(|a| {
        if a.get() {
            let _ = COUNT.try_with(|c| c.set(c.get() + 1));
        }
    });
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f` on this thread.
fn allocations(f: impl FnOnce()) -> u64 {
    COUNT.with(|c| c.set(0));
    ARMED.with(|a| a.set(true));
    f();
    ARMED.with(|a| a.set(false));
    COUNT.with(|c| c.get())
}

fn s3(scheme: Scheme) -> Simulation {
    let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).expect("S3 model");
    let tip = model.last_node();
    let mut sim = Simulation::new(model, SolverSettings { scheme, ..SolverSettings::default() }).expect("simulation");
    let id = sim.add_point_load(tip, false);
    sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    sim
}

fn assert_steps_do_not_allocate(scheme: Scheme, line_loads: bool) {
    let mut sim = s3(scheme);
    if line_loads {
        // a dead line load over the beam and a follower one with three stations, both with
        // rates (their values at the step's ends are evaluated every step)
        let w = |f: [f64; 3], m: [f64; 3]| Wrench::new(Vec3::from(f), Vec3::from(m));
        let dead = sim.add_line_load(None, &[0.0, 1.0], false).expect("dead line load");
        sim.set_line_load(dead, &[w([0.0, 20.0, -10.0], [0.0, 0.0, 1.0]), w([5.0, 0.0, 0.0], [0.0, 2.0, 0.0])]);
        sim.set_line_load_rate(dead, &[w([0.0, 100.0, 0.0], [0.0, 0.0, 5.0]); 2]);
        let follower = sim.add_line_load(None, &[0.0, 0.4, 1.0], true).expect("follower line load");
        sim.set_line_load(follower, &[w([0.0, 0.0, 10.0], [1.0, 0.0, 0.0]); 3]);
        sim.set_line_load_rate(follower, &[w([0.0, 50.0, 0.0], [0.0, 0.0, 0.0]); 3]);
    }
    let h = 1e-3;
    for _ in 0..5 {
        sim.advance(h, h).expect("warm-up step");
    }
    // the counter itself sees allocations: a Vec made while armed is counted
    assert_eq!(allocations(|| drop(std::hint::black_box(vec![0u8; 8]))), 1);
    for k in 0..5 {
        let mut stats = None;
        let n = allocations(|| stats = Some(sim.advance(h, h)));
        let stats = stats.expect("ran").expect("S3 step");
        assert!(stats.iterations > 0 && stats.steps == 1, "{stats:?}");
        assert_eq!(n, 0, "{scheme:?} (line loads: {line_loads}): step {k} after warm-up made {n} allocations");
    }
}

#[test]
fn a_midpoint_step_does_not_allocate() {
    assert_steps_do_not_allocate(Scheme::Midpoint, false);
}

#[test]
fn a_beta_gamma_step_does_not_allocate() {
    assert_steps_do_not_allocate(Scheme::BetaGamma { beta: 0.5, gamma: 0.5 }, false);
}

#[test]
fn a_step_with_line_loads_does_not_allocate() {
    assert_steps_do_not_allocate(Scheme::Midpoint, true);
    assert_steps_do_not_allocate(Scheme::BetaGamma { beta: 0.5, gamma: 0.5 }, true);
}

/// What a host reads and writes each communication step: the value references of the Real
/// inputs (with a value per step) and of the outputs by type.
struct Io {
    inputs: Vec<u32>,
    input_start: Vec<f64>,
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
}

impl Io {
    fn new(vars: &[Variable]) -> Io {
        let pick = |c: Causality, k: Kind| -> Vec<u32> {
            vars.iter().filter(|v| v.causality == c && v.kind == k).map(|v| v.vr).collect()
        };
        let input_start = vars
            .iter()
            .filter(|v| v.causality == Causality::Input && v.kind == Kind::Real)
            .map(|v| match v.start {
                Some(ParamValue::Real(x)) => x,
                _ => 0.0,
            })
            .collect();
        Io {
            inputs: pick(Causality::Input, Kind::Real),
            input_start,
            reals: pick(Causality::Output, Kind::Real),
            integers: pick(Causality::Output, Kind::Integer),
            booleans: pick(Causality::Output, Kind::Boolean),
        }
    }

    /// The inputs of step k: the start values plus a small ramp (so that every step sets new
    /// values and slopes), or the S3 tip force for the default scene.
    fn values(&self, s3: bool, k: usize, out: &mut [f64]) {
        for (j, x) in out.iter_mut().enumerate() {
            *x = if s3 && j < 3 { scenes::S3_FORCE[j] } else { self.input_start[j] + 1e-3 * (1 + j) as f64 * k as f64 };
        }
    }
}

/// A scene for the FMU tests: None = the built-in default scene; else a resources folder
/// holding `scene.xml` (and the files it refers to).
struct Scene {
    name: String,
    dir: Option<PathBuf>,
    iface_vars: Vec<Variable>,
    guid: String,
    /// Parameters set before initialisation (the issue-13 set-up of the default scene).
    params: Vec<(u32, ParamValue)>,
    s3: bool,
}

fn default_scene(issue13: bool) -> Scene {
    let si = SceneInterface::default_scene().expect("the built-in scene");
    let vars = si.variables().to_vec();
    let vr = |name: &str| vars.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}")).vr;
    let params = if issue13 {
        vec![
            (vr("elements"), ParamValue::Integer(8)),
            (vr("order"), ParamValue::Integer(2)),
            (vr("maxStep"), ParamValue::Real(1e-3)),
        ]
    } else {
        Vec::new()
    };
    let name = if issue13 { "default scene, 8 el. P2" } else { "default scene as shipped" };
    Scene { name: name.into(), dir: None, guid: si.guid().to_owned(), iface_vars: vars, params, s3: true }
}

/// Every scene file of `scenes/`, each in its own resources folder with the files next to it
/// (at least two of them static).
fn scene_files(tag: &str) -> Vec<Scene> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let mut names: Vec<_> = std::fs::read_dir(&src)
        .expect("scenes/")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "xml"))
        .collect();
    names.sort();
    assert!(names.len() >= 5, "{names:?}");
    let (mut out, mut statics) = (Vec::new(), 0);
    for path in names {
        let stem = path.file_stem().expect("name").to_string_lossy().into_owned();
        let dir = std::env::temp_dir().join(format!("quatbeam-no-alloc-{tag}-{}-{stem}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp folder");
        for e in std::fs::read_dir(&src).expect("scenes/") {
            let p = e.expect("entry").path();
            if p.extension().is_some_and(|x| x != "xml" && x != "md") {
                std::fs::copy(&p, dir.join(p.file_name().expect("name"))).expect("copy");
            }
        }
        std::fs::copy(&path, dir.join("scene.xml")).expect("copy");
        let iface = Interface::from_scene_file(&dir.join("scene.xml")).unwrap_or_else(|e| panic!("{stem}: {e:?}"));
        let solver = &iface.scene.solver;
        statics += usize::from(solver.static_mode.is_some_and(|p| iface.scene.params[p].start == ParamValue::Boolean(true)));
        out.push(Scene {
            name: stem,
            dir: Some(dir),
            iface_vars: iface.variables,
            guid: iface.guid,
            params: Vec::new(),
            s3: false,
        });
    }
    assert!(out.len() >= 7 && statics >= 2, "{} scenes, {statics} of them static", out.len());
    out
}

fn resource_uri(dir: &Option<PathBuf>) -> CString {
    CString::new(match dir {
        Some(d) => format!("file://{}", d.display()),
        None => "file:///nonexistent/resources".to_owned(),
    })
    .expect("no NUL")
}

const WARM_UP: usize = 5;
const COUNTED: usize = 5;

/// FMI 2: instantiates, initialises and runs the scene; the allocations of each host step
/// after warm-up.
fn fmi2_host_steps(scene: &Scene, h: f64) -> Vec<u64> {
    let io = Io::new(&scene.iface_vars);
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    };
    let (name, guid, res) =
        (CString::new("no-alloc").unwrap(), CString::new(scene.guid.clone()).unwrap(), resource_uri(&scene.dir));
    let c = unsafe { fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), res.as_ptr(), &callbacks, 0, 0) };
    assert!(!c.is_null(), "{}: fmi2Instantiate", scene.name);
    let ok = |s: fmi2Status, what: &str| assert_eq!(s, fmi2Status::fmi2OK, "{}: {what}", scene.name);
    let n = io.inputs.len();
    let (mut u, mut next, orders, mut du) = (vec![0.0; n], vec![0.0; n], vec![1; n], vec![0.0; n]);
    let (mut reals, mut ints, mut bools) = (vec![0.0; io.reals.len()], vec![0; io.integers.len()], vec![0; io.booleans.len()]);
    unsafe {
        for (vr, value) in &scene.params {
            match *value {
                ParamValue::Integer(i) => ok(fmi2SetInteger(c, vr, 1, &i), "parameter"),
                ParamValue::Real(x) => ok(fmi2SetReal(c, vr, 1, &x), "parameter"),
                ParamValue::Boolean(b) => ok(fmi2SetBoolean(c, vr, 1, &i32::from(b)), "parameter"),
            }
        }
        ok(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
        ok(fmi2EnterInitializationMode(c), "fmi2EnterInitializationMode");
        io.values(scene.s3, 0, &mut u);
        ok(fmi2SetReal(c, io.inputs.as_ptr(), n, u.as_ptr()), "fmi2SetReal");
        ok(fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode");
    }
    let mut step = |k: usize| unsafe {
        io.values(scene.s3, k, &mut u);
        io.values(scene.s3, k + 1, &mut next);
        for j in 0..n {
            du[j] = (next[j] - u[j]) / h;
        }
        let t = k as f64 * h;
        ok(fmi2SetReal(c, io.inputs.as_ptr(), n, u.as_ptr()), "fmi2SetReal");
        ok(fmi2SetRealInputDerivatives(c, io.inputs.as_ptr(), n, orders.as_ptr(), du.as_ptr()), "fmi2SetRealInputDerivatives");
        ok(fmi2DoStep(c, t, h, fmi2True), "fmi2DoStep");
        ok(fmi2GetReal(c, io.reals.as_ptr(), io.reals.len(), reals.as_mut_ptr()), "fmi2GetReal");
        ok(fmi2GetInteger(c, io.integers.as_ptr(), io.integers.len(), ints.as_mut_ptr()), "fmi2GetInteger");
        ok(fmi2GetBoolean(c, io.booleans.as_ptr(), io.booleans.len(), bools.as_mut_ptr()), "fmi2GetBoolean");
    };
    for k in 0..WARM_UP {
        step(k);
    }
    let counts: Vec<u64> = (WARM_UP..WARM_UP + COUNTED).map(|k| allocations(|| step(k))).collect();
    unsafe { fmi2FreeInstance(c) };
    assert!(reals.iter().all(|x| x.is_finite()), "{}: outputs {reals:?}", scene.name);
    counts
}

/// FMI 3: the same host step (fmi3SetFloat64, fmi3DoStep, fmi3GetFloat64 / GetInt32 /
/// GetBoolean of every scalar output).
fn fmi3_host_steps(scene: &Scene, h: f64) {
    let io = Io::new(&scene.iface_vars);
    let (name, token, res) =
        (CString::new("no-alloc").unwrap(), CString::new(scene.guid.clone()).unwrap(), resource_uri(&scene.dir));
    let c = unsafe {
        fmi3InstantiateCoSimulation(name.as_ptr(), token.as_ptr(), res.as_ptr(), 0, 0, 0, 0, null(), 0, null_mut(), None, None)
    };
    assert!(!c.is_null(), "{}: fmi3InstantiateCoSimulation", scene.name);
    let ok = |s: fmi3Status, what: &str| assert_eq!(s, fmi3Status::fmi3OK, "{}: {what}", scene.name);
    let n = io.inputs.len();
    let mut u = vec![0.0; n];
    let (mut reals, mut ints, mut bools) = (vec![0.0; io.reals.len()], vec![0; io.integers.len()], vec![0u8; io.booleans.len()]);
    unsafe {
        for (vr, value) in &scene.params {
            match *value {
                ParamValue::Integer(i) => ok(fmi3SetInt32(c, vr, 1, &i, 1), "parameter"),
                ParamValue::Real(x) => ok(fmi3SetFloat64(c, vr, 1, &x, 1), "parameter"),
                ParamValue::Boolean(b) => ok(fmi3SetBoolean(c, vr, 1, &u8::from(b), 1), "parameter"),
            }
        }
        ok(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), "fmi3EnterInitializationMode");
        io.values(scene.s3, 0, &mut u);
        ok(fmi3SetFloat64(c, io.inputs.as_ptr(), n, u.as_ptr(), n), "fmi3SetFloat64");
        ok(fmi3ExitInitializationMode(c), "fmi3ExitInitializationMode");
    }
    let (mut event, mut terminate, mut early, mut last) = (fmi3False, fmi3False, fmi3False, 0.0);
    let mut step = |k: usize| unsafe {
        io.values(scene.s3, k, &mut u);
        let t = k as f64 * h;
        ok(fmi3SetFloat64(c, io.inputs.as_ptr(), n, u.as_ptr(), n), "fmi3SetFloat64");
        ok(fmi3DoStep(c, t, h, fmi3True, &mut event, &mut terminate, &mut early, &mut last), "fmi3DoStep");
        ok(fmi3GetFloat64(c, io.reals.as_ptr(), io.reals.len(), reals.as_mut_ptr(), reals.len()), "fmi3GetFloat64");
        ok(fmi3GetInt32(c, io.integers.as_ptr(), io.integers.len(), ints.as_mut_ptr(), ints.len()), "fmi3GetInt32");
        ok(fmi3GetBoolean(c, io.booleans.as_ptr(), io.booleans.len(), bools.as_mut_ptr(), bools.len()), "fmi3GetBoolean");
    };
    for k in 0..WARM_UP {
        step(k);
    }
    let counts: Vec<u64> = (WARM_UP..WARM_UP + COUNTED).map(|k| allocations(|| step(k))).collect();
    unsafe { fmi3FreeInstance(c) };
    assert!(reals.iter().all(|x| x.is_finite()), "{}: outputs {reals:?}", scene.name);
    assert_eq!(counts, vec![0; COUNTED], "{}: allocations of each FMI 3 host step after warm-up", scene.name);
}

#[test]
fn an_fmi2_host_step_of_the_default_scene_does_not_allocate() {
    for scene in [default_scene(false), default_scene(true)] {
        assert_eq!(
            fmi2_host_steps(&scene, 1e-3),
            vec![0; COUNTED],
            "{}: allocations of each FMI 2 host step after warm-up",
            scene.name
        );
    }
}

#[test]
fn an_fmi3_host_step_of_the_default_scene_does_not_allocate() {
    fmi3_host_steps(&default_scene(false), 1e-3);
    fmi3_host_steps(&default_scene(true), 1e-3);
}

#[test]
fn an_fmi2_host_step_of_every_shipped_scene_does_not_allocate() {
    let mut allocating = Vec::new();
    for scene in scene_files("fmi2") {
        let counts = fmi2_host_steps(&scene, 1e-3);
        if let Some(dir) = &scene.dir {
            std::fs::remove_dir_all(dir).expect("remove the temp folder");
        }
        if counts.iter().any(|&n| n > 0) {
            allocating.push(format!("{}: {counts:?}", scene.name));
        }
    }
    assert!(allocating.is_empty(), "allocations of each FMI 2 host step after warm-up: {allocating:?}");
}
