//! A plain run of S3 steps for instruction counting (`valgrind --tool=callgrind`), where wall
//! timings on the shared machine are too noisy to decide on a change.
//!
//!     cargo bench --bench steps --no-run
//!     valgrind --tool=callgrind target/release/deps/steps-<hash> <elements> <order> <scheme> <steps> <h>
//!
//! `scheme` is `mid` (midpoint, default settings) or `bg` (beta = gamma = 1/2). Instructions per
//! step = (Ir of `steps` = N) - (Ir of `steps` = 0), divided by N. Prints the iteration count.

use quatbeam::math::Vec3;
use quatbeam::model::BeamModel;
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with("--")).collect();
    let arg = |i: usize, d: &str| args.get(i).cloned().unwrap_or_else(|| d.to_string());
    let elements: usize = arg(0, "8").parse().expect("elements");
    let order: usize = arg(1, "2").parse().expect("order");
    let scheme = match arg(2, "mid").as_str() {
        "bg" => Scheme::BetaGamma { beta: 0.5, gamma: 0.5 },
        _ => Scheme::Midpoint,
    };
    let steps: usize = arg(3, "200").parse().expect("steps");
    let h: f64 = arg(4, "1e-3").parse().expect("h");
    let model = BeamModel::build(&scenes::s3(elements, order, NodePlacement::Equispaced)).expect("S3 model");
    let tip = model.last_node();
    let settings = SolverSettings { scheme, ..SolverSettings::default() };
    let mut sim = Simulation::new(model, settings).expect("simulation");
    let id = sim.add_point_load(tip, false);
    sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    sim.initialize().expect("initial acceleration");
    let (mut its, mut n) = (0, 0);
    for _ in 0..steps {
        let s = sim.advance(h, h).expect("S3 step");
        its += s.iterations;
        n += s.steps;
    }
    let tipz = sim.node_position(tip);
    println!("{elements} el. P{order} {scheme:?} h = {h}: {n} steps, {its} iterations, tip = {tipz:?}");
}
