//! A plain run of steps for instruction counting (`valgrind --tool=callgrind`), where wall
//! timings on the shared machine are too noisy to decide on a change.
//!
//!     cargo bench --bench steps --no-run
//!     valgrind --tool=callgrind target/release/deps/steps-<hash> <elements> <order> <scheme> <steps> <h> [reuse] [s1|s2|s3]
//!
//! `scheme` is `mid` (midpoint, default settings) or `bg` (beta = gamma = 1/2); the tangent
//! update (`SolverSettings::tangent`) is `exact` (every iteration), `step` (modified Newton,
//! once per step), `reuse` (kept across steps) or any other word for the default. The scene is
//! S3 (tip force step, the default), S1 (right-angle cantilever, `elements` per leg, elbow force
//! ramp of `scenes::s1_force`) or S2 (flying spaghetti, the load history `scenes::s2_p`).
//! Instructions per step = (Ir of `steps` = N) - (Ir of `steps` = 0), divided by N. Prints the
//! Newton iterations and factorisations.

use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, NodeRef};
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings, TangentUpdate};

/// The loads of a scene over the step [t, t + h], set before the step.
enum Load {
    S1(usize),
    S2(usize),
    S3,
}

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
    let tangent = match arg(5, "").as_str() {
        "exact" => TangentUpdate::EveryIteration,
        "step" => TangentUpdate::PerStep,
        "reuse" => TangentUpdate::AcrossSteps,
        _ => TangentUpdate::default(),
    };
    let scene = arg(6, "s3");
    let spec = match scene.as_str() {
        "s1" => scenes::s1(elements, order, NodePlacement::Equispaced),
        "s2" => scenes::s2(elements, order, NodePlacement::Equispaced, false),
        _ => scenes::s3(elements, order, NodePlacement::Equispaced),
    };
    let model = BeamModel::build(&spec).expect("model");
    let tip = model.last_node();
    let elbow = model.node(NodeRef::SegmentEnd(0));
    let settings = SolverSettings { scheme, tangent, ..SolverSettings::default() };
    let mut sim = Simulation::new(model, settings).expect("simulation");
    let load = match scene.as_str() {
        "s1" => Load::S1(sim.add_point_load(elbow.expect("S1 elbow"), false)),
        "s2" => Load::S2(sim.add_point_load(0, false)),
        _ => {
            let id = sim.add_point_load(tip, false);
            sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
            Load::S3
        }
    };
    sim.initialize().expect("initial acceleration");
    let (mut its, mut n, mut fac) = (0, 0, 0);
    for k in 0..steps {
        let t = k as f64 * h;
        match load {
            Load::S1(id) => {
                let (f0, f1) = (scenes::s1_force(t).0, scenes::s1_force(t + h).0);
                sim.set_load(id, Vec3::new(0.0, 0.0, f0), Vec3::zeros());
                sim.set_load_rate(id, Vec3::new(0.0, 0.0, (f1 - f0) / h), Vec3::zeros());
            }
            Load::S2(id) => {
                let (p0, p1) = (scenes::s2_p(t).0, scenes::s2_p(t + h).0);
                let r = (p1 - p0) / h;
                sim.set_load(id, Vec3::new(p0 / 10.0, 0.0, 0.0), Vec3::new(0.0, p0, p0 / 2.0));
                sim.set_load_rate(id, Vec3::new(r / 10.0, 0.0, 0.0), Vec3::new(0.0, r, r / 2.0));
            }
            Load::S3 => {}
        }
        let s = sim.advance(h, h).expect("step");
        its += s.iterations;
        n += s.steps;
        fac += s.factorisations;
    }
    let tipz = sim.node_position(tip);
    println!(
        "{scene} {elements} el. P{order} {scheme:?} h = {h}: {n} steps, {its} iterations, {fac} factorisations, tip = {tipz:?}"
    );
}
