//! `cargo xtask tune <scene> --error E[,E2..] [--horizon T] [--input NAME=VALUE ..] [--point PORT] [--dry-run]`:
//! a convergence study of a scene at its nominal parameters (docs/tuning.md), run in-process
//! through the scene runtime (`quatbeam::runtime`, the code the FMU runs).
//!
//! 1. A reference by refinement: order 4, the mesh doubled at a step of H/8 (H the scene's
//!    communication step) until two meshes differ by at most E_min/20, then the step halved on
//!    the coarser of the two until two steps differ by at most E_min/20; the reference's own
//!    error is estimated as the last mesh difference plus the last step difference (each the
//!    error of the coarser run of its pair, an upper estimate for the finer).
//! 2. The candidates: the same element count m on every segment (1, 2, 4, 8, 16) x order
//!    (1 to 4) x fixed steps H/2^k (k = 0..7), and error-controlled steps (`stepTolerance` 1e-3,
//!    1e-4, 1e-5 with maxStep = H); a branch stops when it meets the tightest level, when
//!    halving the step no longer reduces its error by a fifth (the mesh error dominates), or
//!    when it costs more work than the cheapest run already meeting the tightest level (a run
//!    is stopped once it passes that work; an error-controlled run also once it passes four
//!    times the work of the branch's finest fixed step).
//! 3. Each run's error: max over the communication points of |r(t) - r_ref(t)| / L, r the
//!    position of the observed port (`--point`, default the scene's table's or the port `tip`),
//!    L the beam's length. Its cost: the work measure [`work`] (deterministic); CPU (this
//!    thread's) is recorded for information.
//! 4. Per level E: the least-work run whose error is at most [`MARGIN`] x (E - the reference's
//!    estimated error) and whose next refinement in time, where the study made it, meets E too
//!    (an error that grows as the step is refined is a cancellation, not convergence); the levels are written into the scene file's `<accuracy>` table in
//!    place (every other byte kept), unless `--dry-run`.

use crate::{io, read, scene_path, Error, Result};
use quatbeam::math::Vec3;
use quatbeam::runtime::{setup, ModelSize, Running, Setup};
use quatbeam::scene::interface::{number, Interface, Probe};
use quatbeam::scene::{table_xml, write_table, Level, ParamValue, Quantity, Scene, Support};
use quatbeam::simulation::ErrorControl;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A run meets level E if its error is at most MARGIN x (E - the reference's estimated error).
pub const MARGIN: f64 = 0.9;
/// Element counts per segment, orders, step halvings and step tolerances of the study.
const ELEMENTS: [usize; 5] = [1, 2, 4, 8, 16];
const ORDERS: [usize; 4] = [1, 2, 3, 4];
const HALVINGS: u32 = 7;
const STEP_TOLERANCES: [f64; 3] = [1e-3, 1e-4, 1e-5];
/// Relative weight of one node's share of the factorisation and solve against one
/// integration point's assembly of a (order + 1)^2 block tangent in the work measure,
/// calibrated on CPU per Newton iteration (docs/tuning.md).
pub const NODE_WEIGHT: f64 = 36.0;

/// Cost of a Newton iteration with a kept tangent (residual and solve only) over one with a
/// fresh tangent (assembly and factorisation as well), calibrated on CPU (docs/tuning.md).
pub const KEPT_TANGENT_WEIGHT: f64 = 0.2;

/// The work of a run (docs/tuning.md, (T3)): (factorisations + [`KEPT_TANGENT_WEIGHT`] x the
/// iterations with a kept tangent) x (assembled integration points x (order + 1)^2 +
/// [`NODE_WEIGHT`] x nodes). A fresh tangent is assembled point by point (an element tangent of
/// (order + 1)^2 node blocks per point) and the block system factorised and solved (linear in
/// the nodes at a fixed order).
pub fn work(iterations: u64, factorisations: u64, size: &ModelSize) -> f64 {
    let per_tangent = (size.points * (size.order + 1) * (size.order + 1)) as f64 + NODE_WEIGHT * size.nodes as f64;
    let factorisations = factorisations.min(iterations);
    (factorisations as f64 + KEPT_TANGENT_WEIGHT * (iterations - factorisations) as f64) * per_tangent
}

/// One discretisation of the study.
#[derive(Clone, Debug, PartialEq)]
pub struct Discretisation {
    /// Elements per segment, in file order.
    pub elements: Vec<usize>,
    pub order: usize,
    pub max_step: f64,
    /// 0: fixed steps.
    pub step_tolerance: f64,
}

impl std::fmt::Display for Discretisation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let el: Vec<String> = self.elements.iter().map(|n| n.to_string()).collect();
        write!(f, "{} el x order {}, maxStep {}", el.join("+"), self.order, number(self.max_step))?;
        if self.step_tolerance > 0.0 {
            write!(f, ", stepTolerance {}", number(self.step_tolerance))?;
        }
        Ok(())
    }
}

/// What one run gave.
#[derive(Clone, Debug)]
pub struct Run {
    pub discretisation: Discretisation,
    /// The observed point's position at every communication point from the start.
    pub trace: Vec<[f64; 3]>,
    pub iterations: u64,
    /// Tangents factorised (a failed advance counts its iterations).
    pub factorisations: u64,
    pub steps: u64,
    pub work: f64,
    /// CPU seconds of this thread (None where the system does not say).
    pub cpu: Option<f64>,
    /// Why the run stopped early, if it did.
    pub failure: Option<String>,
}

/// The scene and how it is studied.
pub struct Study {
    pub iface: Interface,
    pub horizon: f64,
    /// The communication step (the scene's stepSize).
    pub step: f64,
    /// The observed port.
    pub point: usize,
    /// Per port: force, moment (loads) or velocity, angular velocity (driven supports).
    port_inputs: Vec<(Vec3, Vec3)>,
    /// The beam's length.
    pub length: f64,
    /// Parameters set away from their start values (`--set`).
    overrides: Vec<(usize, ParamValue)>,
}

/// Why a study cannot be made.
#[derive(Debug)]
pub enum TuneError {
    /// An `--input` that names no load or drive input of the scene.
    UnknownInput(String),
    /// `--point` names no port.
    UnknownPoint(String),
    /// The scene states no communication step or no stop time, and none was given.
    NoStep,
    NoHorizon,
    /// The nominal parameters do not set up (should not happen for a packed scene).
    Setup(String),
    /// The reference could not be made (a run failed, or it did not converge).
    Reference(String),
    /// No candidate meets a level.
    NotMet {
        level: f64,
        best: Option<(f64, String)>,
    },
    /// The reference's estimated error is too large to certify a level.
    Uncertified {
        level: f64,
        estimate: f64,
    },
    /// A malformed argument.
    Argument(String),
}

impl std::fmt::Display for TuneError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            TuneError::UnknownInput(n) => write!(f, "--input {n}: the scene has no such load or drive input (port.force.x, port.moment.z, port.velocity.y, port.angularVelocity.x, ...)"),
            TuneError::UnknownPoint(p) => write!(f, "--point {p}: the scene has no such port"),
            TuneError::NoStep => f.write_str("the scene states no stepSize (the communication step the error is sampled at)"),
            TuneError::NoHorizon => f.write_str("the scene states no stopTime: give --horizon"),
            TuneError::Setup(e) => write!(f, "the scene's nominal parameters are refused: {e}"),
            TuneError::Reference(e) => write!(f, "no reference: {e}"),
            TuneError::NotMet { level, best } => match best {
                Some((e, d)) => write!(f, "no candidate meets {}: the most accurate was {d} with {e:.3e}", number(*level)),
                None => write!(f, "no candidate meets {}: every run failed", number(*level)),
            },
            TuneError::Uncertified { level, estimate } => write!(
                f,
                "the reference's estimated error {estimate:.2e} is above a tenth of the level {}: the study cannot certify it",
                number(*level)
            ),
            TuneError::Argument(a) => write!(f, "{a}"),
        }
    }
}

fn thread_cpu() -> Option<f64> {
    // first field of schedstat: nanoseconds this thread ran on a CPU
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse::<f64>().ok().map(|ns| ns * 1e-9)
}

impl Study {
    /// The study of the scene file `path` with constant `inputs`, observing `point` (None: the
    /// point of the scene's table, else the port `tip`, else the last port), over `horizon`
    /// (None: the scene's stop time).
    pub fn new(
        path: &Path,
        inputs: &[(String, f64)],
        point: Option<&str>,
        horizon: Option<f64>,
    ) -> std::result::Result<Study, TuneError> {
        let iface = Interface::from_scene_file(path).map_err(|e| TuneError::Setup(e.to_string()))?;
        let sc = &iface.scene;
        let step = sc.experiment.step.ok_or(TuneError::NoStep)?;
        let start = sc.experiment.start.unwrap_or(0.0);
        let horizon = match horizon {
            Some(h) => h,
            None => sc.experiment.stop.map(|s| s - start).ok_or(TuneError::NoHorizon)?,
        };
        let point = match point.or(sc.accuracy.as_ref().map(|a| a.point.as_str())) {
            Some(p) => sc.port(p).ok_or_else(|| TuneError::UnknownPoint(p.to_owned()))?,
            None => sc.port("tip").unwrap_or(sc.ports.len() - 1),
        };
        let mut port_inputs = vec![(Vec3::zeros(), Vec3::zeros()); sc.ports.len()];
        for (port, p) in sc.ports.iter().enumerate() {
            if let Some(load) = &p.load {
                let start = |v: &Option<[f64; 3]>| v.map(Vec3::from).unwrap_or_else(Vec3::zeros);
                port_inputs[port] = (start(&load.force), start(&load.moment));
            }
            if p.support == Some(Support::Driven) {
                port_inputs[port] = (Vec3::from(p.drive_start[0]), Vec3::from(p.drive_start[1]));
            }
        }
        for (name, value) in inputs {
            let unknown = || TuneError::UnknownInput(name.clone());
            let mut parts = name.rsplitn(3, '.');
            let (c, q, port) = (parts.next(), parts.next(), parts.next());
            let (Some(c), Some(q), Some(port)) = (c, q, port) else { return Err(unknown()) };
            let pi = sc.port(port).ok_or_else(unknown)?;
            let k = ["x", "y", "z"].iter().position(|x| *x == c).ok_or_else(unknown)?;
            let p = &sc.ports[pi];
            let driven = p.support == Some(Support::Driven);
            match (q, driven, &p.load) {
                ("force", false, Some(_)) | ("velocity", true, _) => port_inputs[pi].0[k] = *value,
                ("moment", false, Some(_)) | ("angularVelocity", true, _) => port_inputs[pi].1[k] = *value,
                _ => return Err(unknown()),
            }
        }
        let nominal = setup(sc, &|p| sc.params[p].start).map_err(|e| TuneError::Setup(e.to_string()))?;
        let length = nominal.spec.geometry.segments.iter().map(|s| s.length).sum();
        Ok(Study { iface, horizon, step, point, port_inputs, length, overrides: Vec::new() })
    }

    pub fn scene(&self) -> &Scene {
        &self.iface.scene
    }

    /// The study with parameters set away from their start values (name, value; an Integer
    /// parameter takes a whole number), the beam's length as they make it.
    pub fn with_parameters(mut self, set: &[(String, f64)]) -> std::result::Result<Study, TuneError> {
        for (name, x) in set {
            let p = self
                .scene()
                .param(name)
                .ok_or_else(|| TuneError::Argument(format!("--set {name}: the scene has no such parameter")))?;
            let v = match self.scene().params[p].start {
                ParamValue::Integer(_) => ParamValue::Integer(*x as i32),
                ParamValue::Boolean(_) => ParamValue::Boolean(*x != 0.0),
                ParamValue::Real(_) => ParamValue::Real(*x),
            };
            self.overrides.push((p, v));
        }
        let nominal = self.setup_of(&Discretisation {
            elements: vec![1; self.scene().segments.len()],
            order: 1,
            max_step: 1.0,
            step_tolerance: 0.0,
        })?;
        self.length = nominal.spec.geometry.segments.iter().map(|s| s.length).sum();
        Ok(self)
    }

    /// The nominal set-up with the discretisation `d` (accuracy 0: the table is not used).
    pub fn setup_of(&self, d: &Discretisation) -> std::result::Result<Setup, TuneError> {
        let sc = self.scene();
        let mut s = setup(sc, &|p| {
            if Some(p) == sc.accuracy.as_ref().map(|a| a.param) {
                ParamValue::Real(0.0)
            } else {
                self.overrides.iter().find(|(q, _)| *q == p).map_or(sc.params[p].start, |(_, v)| *v)
            }
        })
        .map_err(|e| TuneError::Setup(e.to_string()))?;
        for (seg, &n) in s.spec.geometry.segments.iter_mut().zip(&d.elements) {
            seg.elements = n;
        }
        s.spec.discretisation.order = d.order;
        s.max_step = Some(d.max_step);
        s.settings.error_control = (d.step_tolerance > 0.0).then(|| ErrorControl::new(d.step_tolerance));
        Ok(s)
    }

    /// Runs `d` over the horizon, advancing from communication point to communication point
    /// (the last may be shorter), with the study's constant inputs.
    pub fn run(&self, d: &Discretisation) -> std::result::Result<Run, TuneError> {
        self.run_on(d, self.step)
    }

    /// As [`Study::run`] with communication step `step` (the work of a run of the report whose
    /// step exceeds the scene's communication step).
    pub fn run_on(&self, d: &Discretisation, step: f64) -> std::result::Result<Run, TuneError> {
        self.run_limited(d, step, f64::INFINITY)
    }

    /// As [`Study::run_on`], stopped (as a failure) once its work passes `limit`: a candidate
    /// that costs more than a known solution need not finish.
    pub fn run_limited(&self, d: &Discretisation, step: f64, limit: f64) -> std::result::Result<Run, TuneError> {
        let s = self.setup_of(d)?;
        let size = ModelSize::of(&s.spec);
        let t0 = self.scene().experiment.start.unwrap_or(0.0);
        let mut run = Running::build(&s, t0).map_err(|e| TuneError::Setup(e.to_string()))?;
        let zero = Vec3::zeros();
        for (port, (a, b)) in self.port_inputs.iter().enumerate() {
            if self.scene().ports[port].support == Some(Support::Driven) {
                run.set_drive(port, *a, *b, zero, zero);
            } else {
                run.set_load(port, *a, *b, zero, zero);
            }
        }
        let position = |run: &Running| -> [f64; 3] {
            let c =
                |k| run.read(Probe::Port { port: self.point, quantity: Quantity::Position, component: k }).unwrap_or(f64::NAN);
            [c(0), c(1), c(2)]
        };
        let n = (self.horizon / step * (1.0 - 1e-12)).ceil() as usize;
        let mut trace = Vec::with_capacity(n + 1);
        let (mut iterations, mut factorisations, mut steps) = (0u64, 0u64, 0u64);
        let cpu0 = thread_cpu();
        let mut failure = run.initialize().err().map(|e| format!("initialisation: {e}"));
        iterations += run.simulation().last_iterations() as u64;
        factorisations += run.simulation().last_iterations() as u64;
        trace.push(position(&run));
        if failure.is_none() {
            for k in 1..=n {
                let t = if k == n { t0 + self.horizon } else { t0 + k as f64 * step };
                let result = run.advance_to(t);
                let c = run.counts();
                iterations += c.iterations.max(0) as u64;
                steps += c.steps.max(0) as u64;
                factorisations += result.as_ref().map_or(c.iterations.max(0) as u64, |s| s.factorisations as u64);
                if let Err(e) = result {
                    failure = Some(format!("at t = {}: {e}", number(t)));
                    break;
                }
                if work(iterations, factorisations, &size) > limit {
                    failure = Some(format!("stopped at t = {}: its work passed {limit:.3e}", number(t)));
                    break;
                }
                trace.push(position(&run));
            }
        }
        let cpu = cpu0.zip(thread_cpu()).map(|(a, b)| b - a);
        let work = work(iterations, factorisations, &size);
        Ok(Run { discretisation: d.clone(), trace, iterations, factorisations, steps, work, cpu, failure })
    }

    /// The error of `run` against `reference`: max over the communication points of the
    /// distance of the observed point over the beam's length (infinite for a failed run).
    pub fn error(&self, run: &Run, reference: &[[f64; 3]]) -> f64 {
        if run.failure.is_some() || run.trace.len() != reference.len() {
            return f64::INFINITY;
        }
        let d = |a: &[f64; 3], b: &[f64; 3]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
        let e = run.trace.iter().zip(reference).map(|(a, b)| d(a, b)).fold(0.0, f64::max) / self.length;
        if e.is_finite() {
            e
        } else {
            f64::INFINITY
        }
    }

    /// Where the reference of this study for `e_min` is kept between runs of the tuner
    /// (target/tune/, named by the scene, a hash of its interface, inputs, parameters set,
    /// horizon and level, and the library version).
    fn cache_file(&self, e_min: f64) -> Option<PathBuf> {
        use std::hash::{Hash, Hasher};
        let mut h = std::collections::hash_map::DefaultHasher::new();
        // the physics only: the set-up with a fixed discretisation (not the table or the start values of the numerics)
        let fixed =
            Discretisation { elements: vec![1; self.scene().segments.len()], order: 1, max_step: 1.0, step_tolerance: 0.0 };
        format!("{:?}", self.setup_of(&fixed).ok()?).hash(&mut h);
        for (a, b) in &self.port_inputs {
            for x in a.iter().chain(b.iter()) {
                x.to_bits().hash(&mut h);
            }
        }
        for (p, v) in &self.overrides {
            (p, format!("{v:?}")).hash(&mut h);
        }
        (self.horizon.to_bits(), self.step.to_bits(), self.point, e_min.to_bits(), quatbeam::scene::VERSION).hash(&mut h);
        Some(crate::target_dir().join("tune").join(format!("{}-{:016x}.reference", self.scene().name, h.finish())))
    }

    fn read_cached(&self, path: &Path) -> Option<Reference> {
        let text = std::fs::read_to_string(path).ok()?;
        let mut lines = text.lines();
        let head: Vec<f64> = lines.next()?.split(' ').map(|x| x.parse().ok()).collect::<Option<_>>()?;
        let [order, max_step, estimate, mesh_part, step_part] = head[..5] else { return None };
        let elements: Vec<usize> = head[5..].iter().map(|&n| n as usize).collect();
        let trace: Vec<[f64; 3]> = lines
            .map(|l| {
                let v: Vec<f64> = l.split(' ').map(|x| x.parse().ok()).collect::<Option<_>>()?;
                (v.len() == 3).then(|| [v[0], v[1], v[2]])
            })
            .collect::<Option<_>>()?;
        let discretisation = Discretisation { elements, order: order as usize, max_step, step_tolerance: 0.0 };
        let run = Run { discretisation, trace, iterations: 0, factorisations: 0, steps: 0, work: 0.0, cpu: None, failure: None };
        Some(Reference { run, estimate, mesh_part, step_part })
    }

    fn write_cached(&self, path: &Path, r: &Reference) {
        let d = &r.run.discretisation;
        let mut t = format!("{} {:e} {:e} {:e} {:e}", d.order, d.max_step, r.estimate, r.mesh_part, r.step_part);
        for n in &d.elements {
            let _ = write!(t, " {n}");
        }
        for p in &r.run.trace {
            let _ = write!(t, "\n{:e} {:e} {:e}", p[0], p[1], p[2]);
        }
        // a cache: a failure to write it only costs the next study its reference
        if let Some(dir) = path.parent() {
            let _ = std::fs::create_dir_all(dir);
        }
        let _ = std::fs::write(path, t);
    }

    fn uniform(&self, m: usize, order: usize, max_step: f64, step_tolerance: f64) -> Discretisation {
        Discretisation { elements: vec![m; self.scene().segments.len()], order, max_step, step_tolerance }
    }
}

/// The reference of a study and its estimated error.
pub struct Reference {
    pub run: Run,
    pub estimate: f64,
    pub mesh_part: f64,
    pub step_part: f64,
}

fn difference(study: &Study, a: &Run, b: &Run) -> std::result::Result<f64, TuneError> {
    for r in [a, b] {
        if let Some(f) = &r.failure {
            return Err(TuneError::Reference(format!("{} failed {f}", r.discretisation)));
        }
    }
    Ok(study.error(a, &b.trace))
}

/// The reference by refinement (module docs, step 1) for the tightest level `e_min`.
pub fn reference(study: &Study, e_min: f64, log: &mut dyn FnMut(&str)) -> std::result::Result<Reference, TuneError> {
    let cache = study.cache_file(e_min);
    if let Some(r) = cache.as_deref().and_then(|c| study.read_cached(c)) {
        log(&format!(
            "  the reference of an earlier study, {}",
            cache.as_deref().map(|c| c.display().to_string()).unwrap_or_default()
        ));
        return Ok(r);
    }
    let r = refine(study, e_min, log)?;
    if let Some(c) = &cache {
        study.write_cached(c, &r);
    }
    Ok(r)
}

fn refine(study: &Study, e_min: f64, log: &mut dyn FnMut(&str)) -> std::result::Result<Reference, TuneError> {
    let order = 4;
    let h0 = study.step / 8.0;
    let mut m = 4;
    let mut coarse = study.run(&study.uniform(m, order, h0, 0.0))?;
    let mesh_part = loop {
        let fine = study.run(&study.uniform(2 * m, order, h0, 0.0))?;
        let d = difference(study, &coarse, &fine)?;
        log(&format!("  reference mesh: {} vs {} el: {d:.3e}", m, 2 * m));
        if d <= e_min / 20.0 {
            break d;
        }
        if m >= 64 {
            return Err(TuneError::Reference(format!(
                "the mesh did not converge to {:.1e} by 128 elements per segment",
                e_min / 20.0
            )));
        }
        m *= 2;
        coarse = fine;
    };
    let mut h = h0;
    let mut run = coarse;
    let step_part = loop {
        let finer = study.run(&study.uniform(m, order, h / 2.0, 0.0))?;
        let d = difference(study, &run, &finer)?;
        log(&format!("  reference step: {} vs {}: {d:.3e}", number(h), number(h / 2.0)));
        if d <= e_min / 20.0 {
            // the finer run is the reference; the coarser's difference bounds its error
            run = finer;
            break d;
        }
        if h < study.step / 4096.0 {
            return Err(TuneError::Reference(format!("the step did not converge to {:.1e} by H/8192", e_min / 20.0)));
        }
        h /= 2.0;
        run = finer;
    };
    Ok(Reference { run, estimate: mesh_part + step_part, mesh_part, step_part })
}

/// One run of the candidate study with its error.
pub struct Measured {
    pub run: Run,
    pub error: f64,
}

/// The candidate study (module docs, step 2) against `reference` for the levels (any order).
pub fn candidates(
    study: &Study,
    reference: &Reference,
    levels: &[f64],
    log: &mut dyn FnMut(&str),
) -> std::result::Result<Vec<Measured>, TuneError> {
    let tightest = levels.iter().copied().fold(f64::INFINITY, f64::min);
    let loosest = levels.iter().copied().fold(0.0, f64::max);
    let meets = |e: f64, level: f64| e <= MARGIN * (level - reference.estimate);
    let mut out: Vec<Measured> = Vec::new();
    let bound =
        |out: &[Measured]| out.iter().filter(|m| meets(m.error, tightest)).map(|m| m.run.work).fold(f64::INFINITY, f64::min);
    let mut branches: Vec<(usize, usize)> = ELEMENTS.iter().flat_map(|&m| ORDERS.iter().map(move |&p| (m, p))).collect();
    branches.sort_by_key(|&(m, p)| (m * p, p));
    for (m, p) in branches {
        let mut previous = f64::INFINITY;
        let mut best = f64::INFINITY;
        let mut finest_work = 0.0;
        for k in 0..=HALVINGS {
            let d = study.uniform(m, p, study.step / 2f64.powi(k as i32), 0.0);
            let run = study.run_limited(&d, study.step, bound(&out))?;
            finest_work = run.work;
            let error = study.error(&run, &reference.run.trace);
            let work = run.work;
            log(&format!(
                "  {d}: error {error:.3e}, work {work:.3e}{}",
                run.failure.as_deref().map(|f| format!(" (failed {f})")).unwrap_or_default()
            ));
            let over = work > bound(&out);
            out.push(Measured { run, error });
            best = best.min(error);
            if meets(error, tightest) || over || (error.is_finite() && error > 0.8 * previous) {
                break;
            }
            previous = error;
        }
        // error-controlled steps where the mesh can meet the loosest level
        if best <= loosest {
            for &tol in &STEP_TOLERANCES {
                // error control costing more than four times the finest fixed step tried is not pursued
                let d = study.uniform(m, p, study.step, tol);
                let run = study.run_limited(&d, study.step, bound(&out).min(4.0 * finest_work))?;
                let error = study.error(&run, &reference.run.trace);
                let work = run.work;
                log(&format!(
                    "  {d}: error {error:.3e}, work {work:.3e}{}",
                    run.failure.as_deref().map(|f| format!(" (failed {f})")).unwrap_or_default()
                ));
                let stop = !error.is_finite() || meets(error, tightest) || work > bound(&out);
                out.push(Measured { run, error });
                if stop {
                    break;
                }
            }
        }
    }
    Ok(out)
}

/// Whether the next refinement in time of `m` (its step halved, or its step tolerance divided
/// by 10, on the same mesh) also meets `level`, where the study made it: an error that grows
/// when the step is refined was a cancellation of errors at this step, not a converged result.
fn refined_holds(runs: &[Measured], m: &Measured, level: f64) -> bool {
    let d = &m.run.discretisation;
    let refined = |r: &Discretisation| {
        r.elements == d.elements
            && r.order == d.order
            && if d.step_tolerance > 0.0 {
                r.max_step == d.max_step && (r.step_tolerance - d.step_tolerance / 10.0).abs() < 1e-3 * r.step_tolerance
            } else {
                r.step_tolerance == 0.0 && r.max_step == d.max_step / 2.0
            }
    };
    runs.iter().filter(|r| refined(&r.run.discretisation)).all(|r| r.error <= level)
}

/// The least-work run meeting each level (module docs, step 4), loosest level first.
pub fn choose(reference: &Reference, runs: &[Measured], levels: &[f64]) -> std::result::Result<Vec<Level>, TuneError> {
    let mut sorted = levels.to_vec();
    sorted.sort_by(|a, b| b.total_cmp(a));
    sorted
        .iter()
        .map(|&level| {
            if reference.estimate > level / 10.0 {
                return Err(TuneError::Uncertified { level, estimate: reference.estimate });
            }
            let ok = runs.iter().filter(|m| m.error <= MARGIN * (level - reference.estimate) && refined_holds(runs, m, level));
            match ok.min_by(|a, b| a.run.work.total_cmp(&b.run.work)) {
                Some(m) => {
                    let d = &m.run.discretisation;
                    Ok(Level {
                        error: level,
                        elements: d.elements.iter().map(|&n| n as i32).collect(),
                        order: d.order as i32,
                        max_step: d.max_step,
                        step_tolerance: d.step_tolerance,
                        measured_error: m.error,
                        work: m.run.work,
                        cpu: m.run.cpu,
                    })
                }
                None => {
                    let best = runs.iter().filter(|m| m.error.is_finite()).min_by(|a, b| a.error.total_cmp(&b.error));
                    Err(TuneError::NotMet { level, best: best.map(|m| (m.error, m.run.discretisation.to_string())) })
                }
            }
        })
        .collect()
}

/// The commit the study ran at (for the CPU column), if git says.
fn commit() -> String {
    std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .current_dir(crate::root())
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
        .unwrap_or_else(|| "unknown".into())
}

/// The parsed arguments of `tune`.
struct Args {
    scene: String,
    levels: Vec<f64>,
    horizon: Option<f64>,
    inputs: Vec<(String, f64)>,
    point: Option<String>,
    dry_run: bool,
    /// `--check`: measure the table's rows against a new reference (with `--set`), write nothing.
    check: bool,
    set: Vec<(String, f64)>,
}

fn parse_args(args: &[&str]) -> std::result::Result<Args, TuneError> {
    let bad = |a: &str| {
        TuneError::Argument(format!("tune: cannot read {a:?} (usage: cargo xtask tune SCENE --error 1e-2[,1e-3] [--horizon T] [--input port.force.z=-80 ..] [--point PORT] [--dry-run])"))
    };
    let mut it = args.iter().copied();
    let mut parsed = Args {
        scene: String::new(),
        levels: Vec::new(),
        horizon: None,
        inputs: Vec::new(),
        point: None,
        dry_run: false,
        check: false,
        set: Vec::new(),
    };
    while let Some(a) = it.next() {
        let mut value = |flag: &str| -> std::result::Result<String, TuneError> {
            match a.strip_prefix(&format!("{flag}=")) {
                Some(v) => Ok(v.to_owned()),
                None => it.next().map(str::to_owned).ok_or_else(|| bad(a)),
            }
        };
        if a == "--dry-run" {
            parsed.dry_run = true;
        } else if a == "--check" {
            parsed.check = true;
        } else if a.starts_with("--set") {
            let v = value("--set")?;
            let (n, x) = v.split_once('=').ok_or_else(|| bad(&v))?;
            parsed.set.push((n.to_owned(), x.parse().map_err(|_| bad(&v))?));
        } else if a.starts_with("--error") {
            let v = value("--error")?;
            for t in v.split(',') {
                let e: f64 = t.trim().parse().map_err(|_| bad(t))?;
                if !(e > 0.0 && e < 1.0) {
                    return Err(bad(t));
                }
                parsed.levels.push(e);
            }
        } else if a.starts_with("--horizon") {
            let v = value("--horizon")?;
            parsed.horizon = Some(v.parse().ok().filter(|h: &f64| *h > 0.0).ok_or_else(|| bad(&v))?);
        } else if a.starts_with("--input") {
            let v = value("--input")?;
            let (n, x) = v.split_once('=').ok_or_else(|| bad(&v))?;
            parsed.inputs.push((n.to_owned(), x.parse().map_err(|_| bad(&v))?));
        } else if a.starts_with("--point") {
            parsed.point = Some(value("--point")?);
        } else if parsed.scene.is_empty() && !a.starts_with("--") {
            parsed.scene = a.to_owned();
        } else {
            return Err(bad(a));
        }
    }
    if parsed.scene.is_empty() || (parsed.levels.is_empty() && !parsed.check) {
        return Err(bad(&args.join(" ")));
    }
    Ok(parsed)
}

/// `--check`: the rows of the scene's table against a new reference made for the tightest of
/// `levels` (default: the table's), for the parameters as `--set` (how far a row carries).
fn check(study: &Study, levels: &[f64]) -> Result<()> {
    let table = study
        .scene()
        .accuracy
        .clone()
        .ok_or_else(|| Error::Tune(TuneError::Argument("--check: the scene has no accuracy table".into())))?;
    let e_min = if levels.is_empty() {
        table.levels.iter().map(|l| l.error).fold(1.0, f64::min)
    } else {
        levels.iter().copied().fold(1.0, f64::min)
    };
    let mut log = |s: &str| eprintln!("{s}");
    let reference = reference(study, e_min, &mut log).map_err(Error::Tune)?;
    println!(
        "reference {}: estimated error {:.2e}; parameters {:?}",
        reference.run.discretisation,
        reference.estimate,
        study.overrides.iter().map(|(p, v)| (study.scene().params[*p].name.clone(), *v)).collect::<Vec<_>>()
    );
    for l in &table.levels {
        let d = Discretisation {
            elements: l.elements.iter().map(|&n| n as usize).collect(),
            order: l.order as usize,
            max_step: l.max_step,
            step_tolerance: l.step_tolerance,
        };
        let run = study.run(&d).map_err(Error::Tune)?;
        let e = study.error(&run, &reference.run.trace);
        let verdict = if e <= l.error { "meets" } else { "misses" };
        println!("row {} ({d}): error {e:.3e} ({:.2} x the level): {verdict} it", number(l.error), e / l.error);
    }
    Ok(())
}

/// `cargo xtask tune`.
pub fn tune_command(args: &[&str]) -> Result<()> {
    let a = parse_args(args).map_err(Error::Tune)?;
    let path = scene_path(&a.scene)?;
    // inputs: as given, else those the scene's table was tuned with
    let text = read(&path)?;
    let iface = Interface::from_scene_file(&path).map_err(|error| Error::Scene { path: path.clone(), error })?;
    let inputs = if a.inputs.is_empty() {
        iface.scene.accuracy.as_ref().map(|t| t.inputs.clone()).unwrap_or_default()
    } else {
        a.inputs.clone()
    };
    let study =
        Study::new(&path, &inputs, a.point.as_deref(), a.horizon).and_then(|s| s.with_parameters(&a.set)).map_err(Error::Tune)?;
    if a.check {
        return check(&study, &a.levels);
    }
    let mut log = |s: &str| eprintln!("{s}");
    let e_min = a.levels.iter().copied().fold(f64::INFINITY, f64::min);
    let point = study.scene().ports[study.point].name.clone();
    eprintln!(
        "tune {}: horizon {} s, error of the {point} position over L = {} m at every {} s, inputs {:?}",
        study.scene().name,
        number(study.horizon),
        number(study.length),
        number(study.step),
        inputs
    );
    eprintln!("reference for {e_min:e}:");
    let reference = reference(&study, e_min, &mut log).map_err(Error::Tune)?;
    eprintln!(
        "reference {}: estimated error {:.2e} (mesh {:.2e}, step {:.2e})",
        reference.run.discretisation, reference.estimate, reference.mesh_part, reference.step_part
    );
    eprintln!("candidates:");
    let runs = candidates(&study, &reference, &a.levels, &mut log).map_err(Error::Tune)?;
    let levels = choose(&reference, &runs, &a.levels).map_err(Error::Tune)?;
    let mut report = String::new();
    let _ = writeln!(report, "| run | error | steps | Newton iterations | factorisations | work | CPU (s) | CPU / work (ns) |");
    let _ = writeln!(report, "|---|---|---|---|---|---|---|---|");
    let mut by_work: Vec<&Measured> = runs.iter().filter(|m| m.error.is_finite()).collect();
    by_work.sort_by(|a, b| a.run.work.total_cmp(&b.run.work));
    for m in by_work {
        let cpu = m.run.cpu.map(|c| format!("{c:.4}")).unwrap_or_default();
        let ratio = m.run.cpu.map(|c| format!("{:.1}", c / m.run.work * 1e9)).unwrap_or_default();
        let r = &m.run;
        let _ = writeln!(
            report,
            "| {} | {:.3e} | {} | {} | {} | {:.3e} | {cpu} | {ratio} |",
            r.discretisation, m.error, r.steps, r.iterations, r.factorisations, r.work
        );
    }
    println!("{report}");
    for l in &levels {
        println!(
            "level {}: {} el x order {}, maxStep {}, stepTolerance {}: error {:.3e}, work {:.3e}, CPU {:.4} s",
            number(l.error),
            l.elements.iter().map(|n| n.to_string()).collect::<Vec<_>>().join("+"),
            l.order,
            number(l.max_step),
            number(l.step_tolerance),
            l.measured_error,
            l.work,
            l.cpu.unwrap_or(f64::NAN)
        );
    }
    let r = &reference.run.discretisation;
    let described = format!(
        "cargo xtask tune at {}: {} el x order {}, h = {}, estimated error {:.1e}; CPU of this machine at that commit",
        commit(),
        r.elements.iter().map(|n| n.to_string()).collect::<Vec<_>>().join("+"),
        r.order,
        number(r.max_step),
        reference.estimate
    );
    let table = table_xml(study.horizon, &point, &inputs, &described, &levels);
    if a.dry_run {
        println!("{table}");
        return Ok(());
    }
    let written = write_table(&text, &table);
    quatbeam::scene::parse_with_files(&written, &|f: &str| {
        std::fs::read_to_string(path.with_file_name(f))
            .map_err(|e| quatbeam::scene::SceneError::File { file: f.into(), problem: e.to_string() })
    })
    .map_err(|error| Error::Scene { path: path.clone(), error })?;
    std::fs::write(&path, written).map_err(io("write", &path))?;
    println!("wrote the accuracy table into {}; run `cargo xtask interfaces`", path.display());
    Ok(())
}

#[cfg(test)]
mod tests_support {
    use std::path::PathBuf;

    /// A reference trace of the report (tests/data/reference_*_tip.csv: t, x, y, z).
    pub fn report_reference(name: &str) -> Vec<[f64; 3]> {
        let path = crate::root().join("tests/data").join(name);
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        text.lines()
            .filter(|l| !l.starts_with('#') && !l.starts_with('t'))
            .map(|l| {
                let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
                [v[1], v[2], v[3]]
            })
            .collect()
    }

    pub fn scene(name: &str) -> PathBuf {
        crate::root().join("scenes").join(format!("{name}.xml"))
    }
}

#[cfg(test)]
mod tests {
    use super::tests_support::*;
    use super::*;

    /// The cheapest runs of the report's Pareto front (docs/performance.md, "Pareto fronts",
    /// quatbeam) at each level, cheapest first: elements per segment, order, step. The test
    /// compares with the first whose step is at most the scene's communication step: S1's
    /// cheapest at 1e-2 steps 0.2 s and samples its 0.1 s outputs by Hermite interpolation, which
    /// an FMU with 0.1 s communication steps cannot do (docs/tuning.md); the next is the front's
    /// 1 el/leg x order 4 at 0.1 s.
    type Front = [(f64, &'static [(usize, usize, f64)]); 2];
    const S3_FRONT: Front = [(1e-2, &[(4, 2, 1e-3)]), (1e-3, &[(4, 3, 1.25e-4)])];
    const S1_FRONT: Front = [(1e-2, &[(2, 2, 0.2), (1, 4, 0.1)]), (1e-3, &[(4, 2, 0.05)])];

    /// Issue 12, the tuner's must-show: for S3 (= the default scene, `cantilever.xml` with the
    /// S3 tip force) and S1 (`right-angle.xml`) at 1e-2 and 1e-3, the recorded row meets the
    /// level against the report's reference (the same scene, horizon, output points and error
    /// measure as report/common.py) and costs, in the work measure, at most 1.5 times the
    /// cheapest run of the report's Pareto front at that level, run through the same runtime.
    #[test]
    fn recorded_rows_meet_their_levels_and_cost_at_most_the_front() {
        for (file, reference, front) in
            [("cantilever", "reference_s3_tip.csv", &S3_FRONT), ("right-angle", "reference_s1_tip.csv", &S1_FRONT)]
        {
            let path = scene(file);
            let iface = Interface::from_scene_file(&path).unwrap();
            let table = iface.scene.accuracy.clone().unwrap_or_else(|| panic!("{file} has an accuracy table"));
            let study = Study::new(&path, &table.inputs, Some(&table.point), Some(table.horizon)).unwrap();
            let reference = report_reference(reference);
            assert_eq!(reference.len(), (table.horizon / study.step).round() as usize + 1, "{file}: the report's output grid");
            for &(level, runs) in front.iter() {
                for &(m, p, h) in runs.iter().filter(|r| r.2 > study.step * (1.0 + 1e-12)) {
                    let w = study.run_on(&study.uniform(m, p, h, 0.0), h).unwrap().work;
                    println!("{file} at {level:e}: the front's {m} el x order {p} at h = {h} steps longer than the communication step (work {w:.3e}): not comparable");
                }
                let &(m, p, h) = runs.iter().find(|r| r.2 <= study.step * (1.0 + 1e-12)).unwrap();
                let row = table.select(level).unwrap_or_else(|| panic!("{file}: a row for {level}"));
                let d = Discretisation {
                    elements: row.elements.iter().map(|&n| n as usize).collect(),
                    order: row.order as usize,
                    max_step: row.max_step,
                    step_tolerance: row.step_tolerance,
                };
                let run = study.run(&d).unwrap();
                assert!(run.failure.is_none(), "{file} {d}: {:?}", run.failure);
                let error = study.error(&run, &reference);
                let cheapest = study.run_on(&study.uniform(m, p, h, 0.0), h).unwrap();
                assert!(cheapest.failure.is_none());
                let ratio = run.work / cheapest.work;
                println!(
                    "{file} at {level:e}: {d}: error {error:.3e} against the report's reference (recorded {:.3e}), work {:.3e} = {ratio:.2} x the front's cheapest ({m} el x order {p}, h = {h})",
                    row.measured_error, run.work
                );
                assert!(error <= level, "{file} {d}: error {error:.3e} above {level:e}");
                assert!(ratio <= 1.5, "{file} {d}: {ratio:.2} x the work of the front's cheapest");
                // the table is current: its work is this run's (Newton's iteration counts may move a little)
                let drift = run.work / row.work;
                assert!((0.8..=1.25).contains(&drift), "{file} {d}: work {:.3e}, recorded {:.3e}: re-tune", run.work, row.work);
            }
        }
    }

    /// The runtime runs of the study reproduce the report's library runs: 4 el x order 2 at
    /// 1 ms on S3 is off the report's reference by the report's 4.73e-3 (docs/performance.md).
    #[test]
    fn the_study_measures_as_the_report() {
        let inputs = [("tip.force.y".to_owned(), 30.0), ("tip.force.z".to_owned(), -80.0)];
        let study = Study::new(&scene("cantilever"), &inputs, None, None).unwrap();
        let run = study.run(&study.uniform(4, 2, 1e-3, 0.0)).unwrap();
        let e = study.error(&run, &report_reference("reference_s3_tip.csv"));
        assert!((e - 4.73e-3).abs() < 0.005e-3, "{e:.4e}");
        // the work measure is deterministic: the same run gives the same work
        assert_eq!(study.run(&study.uniform(4, 2, 1e-3, 0.0)).unwrap().work, run.work);
    }

    /// The table is written in place: the rest of the file byte for byte, a second write
    /// replaces the first table.
    #[test]
    fn the_table_is_written_in_place() {
        let text = std::fs::read_to_string(scene("tumbling")).unwrap();
        let level = |e: f64| Level {
            error: e,
            elements: vec![2],
            order: 3,
            max_step: 1e-3,
            step_tolerance: 0.0,
            measured_error: e / 2.0,
            work: 1e6,
            cpu: Some(0.01),
        };
        let t1 = table_xml(1.0, "tip", &[], "test", &[level(1e-2)]);
        let t2 = table_xml(1.0, "tip", &[("tip.force.z".into(), -80.0)], "test", &[level(1e-2), level(1e-3)]);
        let once = write_table(&text, &t1);
        let close = text.rfind("</scene>").unwrap();
        assert!(once.starts_with(&text[..close]) && once.ends_with(&text[close..]), "only the table is added");
        let twice = write_table(&once, &t2);
        assert!(twice.starts_with(&text[..close]) && twice.ends_with(&text[close..]));
        assert!(
            twice.contains("tip.force.z=-80") && twice.matches("<level ").count() == 2 && twice.matches("<accuracy").count() == 1
        );
        assert_eq!(write_table(&twice, &t1), once, "replacing restores the first");
    }

    /// The choice: the least work among the runs within the margin of each level, refused when
    /// the reference cannot certify a level or no run meets it.
    #[test]
    fn the_cheapest_run_within_the_margin_is_chosen() {
        let run = |m: usize, work: f64, error: f64| Measured {
            run: Run {
                discretisation: Discretisation { elements: vec![m], order: 2, max_step: 1e-3, step_tolerance: 0.0 },
                trace: Vec::new(),
                iterations: 1,
                factorisations: 1,
                steps: 1,
                work,
                cpu: None,
                failure: None,
            },
            error,
        };
        let r = Reference { run: run(64, 1e9, 0.0).run, estimate: 1e-4, mesh_part: 0.0, step_part: 1e-4 };
        // 0.9 x (1e-2 - 1e-4) = 8.91e-3: 8.9e-3 meets, 9e-3 does not
        let runs = [run(1, 1.0, 9e-3), run(2, 2.0, 8.9e-3), run(4, 3.0, 5e-4), run(8, 4.0, 1e-4)];
        let chosen = choose(&r, &runs, &[1e-3, 1e-2]).unwrap();
        assert_eq!(chosen.iter().map(|l| (l.error, l.elements[0])).collect::<Vec<_>>(), vec![(1e-2, 2), (1e-3, 4)]);
        assert!(matches!(choose(&r, &runs, &[1e-4]), Err(TuneError::Uncertified { .. })));
        let r = Reference { estimate: 1e-6, ..r };
        assert!(matches!(choose(&r, &runs, &[1e-4]), Err(TuneError::NotMet { .. })));
    }
}

#[cfg(test)]
mod default_scene {
    use super::tests_support::*;
    use super::*;

    /// The default scene before (8 el x order 2 at 1 ms, the start values until issue 12) and
    /// after its re-tuning (its start values now), over its 1 s horizon at 1 ms communication
    /// steps with the S3 tip force: the error against the report's reference and the work, and
    /// the CPU per communication step of the runtime (for README; the FMI layer adds about 1 us,
    /// docs/performance.md). `cargo test --release -p xtask default_scene -- --nocapture`.
    #[test]
    fn the_default_scene_before_and_after_retuning() {
        let inputs = [("tip.force.y".to_owned(), 30.0), ("tip.force.z".to_owned(), -80.0)];
        let study = Study::new(&scene("cantilever"), &inputs, None, None).unwrap();
        let reference = report_reference("reference_s3_tip.csv");
        let sc = study.scene();
        let start = |name: &str| match sc.params[sc.param(name).unwrap()].start {
            ParamValue::Integer(n) => n as f64,
            ParamValue::Real(x) => x,
            ParamValue::Boolean(_) => unreachable!(),
        };
        let now = Discretisation {
            elements: vec![start("elements") as usize],
            order: start("order") as usize,
            max_step: start("maxStep"),
            step_tolerance: 0.0,
        };
        let before = Discretisation { elements: vec![8], order: 2, max_step: 1e-3, step_tolerance: 0.0 };
        let mut measured = Vec::new();
        for d in [&before, &now] {
            // CPU: the median of three runs (for information only; nothing is asserted on it)
            let runs: Vec<Run> = (0..3).map(|_| study.run(d).unwrap()).collect();
            let mut cpu: Vec<f64> = runs.iter().filter_map(|r| r.cpu).collect();
            cpu.sort_by(f64::total_cmp);
            let e = study.error(&runs[0], &reference);
            let per_step = cpu.get(cpu.len() / 2).map(|c| c / (reference.len() - 1) as f64 * 1e6).unwrap_or(f64::NAN);
            println!("default scene, {d}: error {e:.3e} over 1 s, work {:.3e}, CPU {per_step:.1} us per 1 ms step", runs[0].work);
            measured.push((e, runs[0].work));
        }
        let (before, after) = (measured[0], measured[1]);
        assert!(before.0 > 1e-2, "the old default missed 1e-2 (the issue: 1.4e-2): {:.3e}", before.0);
        assert!(after.0 <= 1e-2, "the default meets 1e-2 of the length over its horizon: {:.3e}", after.0);
        assert!(after.1 < before.1, "and costs less work");
    }
}
