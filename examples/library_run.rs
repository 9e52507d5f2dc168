//! The S3 cantilever run through the library API alone (no FMI): the reference the FMU tests
//! compare against.
//!
//! ```text
//! cargo run --release --example library_run -- SCHEDULE.csv OUT.csv [--elements 4] [--order 2]
//!     [--scheme 0|1] [--beta 0.5] [--gamma 0.5] [--max-step 1e-3] [--tolerance 1e-8]
//!     [--max-iterations 25] [--static] [--follower]
//! ```
//! SCHEDULE.csv has a header and one row per communication step:
//! `t,h,fx,fy,fz,mx,my,mz,dfx,dfy,dfz,dmx,dmy,dmz` — the tip load set at t, its slopes over
//! the step, and the step size; the tests write the values an FMI host (fmpy) sets, so both
//! runs see bit-identical inputs. OUT.csv gets the outputs at t0 and after every step, in the
//! FMU's output names, printed with 17 significant digits.

use quatbeam::loads::Wrench;
use quatbeam::math::Vec3;
use quatbeam::model::BeamModel;
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings};
use std::fmt::Write as _;
use std::process::ExitCode;

struct Options {
    schedule: String,
    out: String,
    elements: usize,
    order: usize,
    scheme: Scheme,
    max_step: f64,
    settings: SolverSettings,
    static_mode: bool,
    follower: bool,
}

fn parse() -> Result<Options, String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut positional = Vec::new();
    let mut o = Options {
        schedule: String::new(),
        out: String::new(),
        elements: 4,
        order: 2,
        scheme: Scheme::Midpoint,
        max_step: 1e-3,
        settings: SolverSettings::default(),
        static_mode: false,
        follower: false,
    };
    let (mut beta, mut gamma, mut scheme) = (0.5, 0.5, 0);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{a} needs a value"));
        let num = |s: &String| s.parse::<f64>().map_err(|e| format!("{a}: {e}"));
        match a.as_str() {
            "--elements" => o.elements = value()?.parse().map_err(|e| format!("{a}: {e}"))?,
            "--order" => o.order = value()?.parse().map_err(|e| format!("{a}: {e}"))?,
            "--scheme" => scheme = value()?.parse().map_err(|e| format!("{a}: {e}"))?,
            "--beta" => beta = num(value()?)?,
            "--gamma" => gamma = num(value()?)?,
            "--max-step" => o.max_step = num(value()?)?,
            "--tolerance" => o.settings.tolerance = num(value()?)?,
            "--max-iterations" => o.settings.max_iterations = value()?.parse().map_err(|e| format!("{a}: {e}"))?,
            "--static" => o.static_mode = true,
            "--follower" => o.follower = true,
            s if s.starts_with("--") => return Err(format!("unknown option {s}")),
            _ => positional.push(a.clone()),
        }
    }
    o.scheme = if scheme == 1 { Scheme::BetaGamma { beta, gamma } } else { Scheme::Midpoint };
    o.settings.scheme = o.scheme;
    match positional.as_slice() {
        [s, out] => {
            o.schedule = s.clone();
            o.out = out.clone();
            Ok(o)
        }
        _ => Err("usage: library_run SCHEDULE.csv OUT.csv [options]".into()),
    }
}

const COLUMNS: &str = "time,tip.position.x,tip.position.y,tip.position.z,tip.velocity.x,tip.velocity.y,tip.velocity.z,\
tip.acceleration.x,tip.acceleration.y,tip.acceleration.z,tip.orientation.w,tip.orientation.x,tip.orientation.y,\
tip.orientation.z,tip.angularVelocity.x,tip.angularVelocity.y,tip.angularVelocity.z,root.force.x,root.force.y,\
root.force.z,root.moment.x,root.moment.y,root.moment.z,energy.kinetic,energy.strain,solver.iterations";

fn row(out: &mut String, sim: &Simulation, t: f64, tip: usize) -> Result<(), String> {
    let Wrench { force: rf, moment: rm } = sim.support_reaction(0).ok_or("the root is not supported")?;
    let q = sim.node_orientation(tip);
    let mut vals = vec![t];
    for v in [sim.node_position(tip), sim.node_velocity(tip), sim.node_acceleration(tip)] {
        vals.extend(v.iter());
    }
    vals.extend([q.w, q.i, q.j, q.k]);
    for v in [sim.node_angular_velocity(tip), rf, rm] {
        vals.extend(v.iter());
    }
    vals.extend([sim.kinetic_energy(), sim.strain_energy(), sim.last_iterations() as f64]);
    let cells: Vec<String> = vals.iter().map(|x| format!("{x:.17e}")).collect();
    let _ = writeln!(out, "{}", cells.join(","));
    Ok(())
}

fn run() -> Result<(), String> {
    let o = parse()?;
    let text = std::fs::read_to_string(&o.schedule).map_err(|e| format!("{}: {e}", o.schedule))?;
    let mut schedule = Vec::new();
    for (n, line) in text.lines().enumerate().skip(1) {
        let v = line
            .split(',')
            .map(|c| c.trim().parse::<f64>())
            .collect::<Result<Vec<f64>, _>>()
            .map_err(|e| format!("{}:{}: {e}", o.schedule, n + 1))?;
        if v.len() != 14 {
            return Err(format!("{}:{}: 14 columns expected, found {}", o.schedule, n + 1, v.len()));
        }
        schedule.push(v);
    }
    let first = schedule.first().ok_or("empty schedule")?;
    let spec = scenes::s3(o.elements, o.order, NodePlacement::Equispaced);
    let model = BeamModel::build(&spec).map_err(|e| e.to_string())?;
    let tip = model.last_node();
    let mut sim = Simulation::new(model, o.settings).map_err(|e| e.to_string())?;
    sim.set_time(first[0]);
    let load = sim.add_point_load(tip, o.follower);
    let set = |sim: &mut Simulation, r: &[f64]| {
        sim.set_load(load, Vec3::new(r[2], r[3], r[4]), Vec3::new(r[5], r[6], r[7]));
        sim.set_load_rate(load, Vec3::new(r[8], r[9], r[10]), Vec3::new(r[11], r[12], r[13]));
    };
    // Initial state from the inputs at t0 (what fmi2ExitInitializationMode computes).
    set(&mut sim, first);
    if o.static_mode {
        sim.solve_static(0.0, 1).map_err(|e| e.to_string())?;
    } else {
        sim.initialize().map_err(|e| e.to_string())?;
    }
    let mut out = String::new();
    let _ = writeln!(out, "{COLUMNS}");
    row(&mut out, &sim, first[0], tip)?;
    for r in &schedule {
        set(&mut sim, r);
        let target = r[0] + r[1];
        let duration = target - sim.time();
        let result = if o.static_mode { sim.solve_static(duration, 1) } else { sim.advance(duration, o.max_step) };
        result.map_err(|e| format!("library run failed: {e}"))?;
        row(&mut out, &sim, target, tip)?;
    }
    std::fs::write(&o.out, out).map_err(|e| format!("{}: {e}", o.out))?;
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("library_run: {e}");
            ExitCode::FAILURE
        }
    }
}
