//! A time step allocates nothing (issue 13): a counting global allocator (test code only)
//! counts the allocations of `Simulation::advance` over one step after warm-up, for the
//! default scene (S3, 8 elements of order 2, h = 1 ms, midpoint scheme), for the
//! beta-gamma scheme, and for S3 with dead and follower line loads whose values change in
//! time, and the test fails on any.

use quatbeam::loads::Wrench;
use quatbeam::math::Vec3;
use quatbeam::model::BeamModel;
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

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
