//! Work-precision sweep of quatbeam on the benchmark scenes S3 (step load), S3r (smooth ramp),
//! S1 (right-angle cantilever) and S2 (flying spaghetti), docs/scenes.md. Used by `report/run.sh`.
//!
//! ```text
//! cargo run --release --example sweep -- [OPTIONS] [CELL ...]  > runs.jsonl
//! CELL   scene=s3,el=8,order=2,h=1e-3[,scheme=mid|bg:BETA:GAMMA][,placement=equi|gl]
//!        [,tol=1e-8][,t_end=1][,repeats=5][,qp=N][,inertia=zz|simo][,step_tol=1e-4][,host_inputs=1]
//! ```
//! `step_tol`: error-controlled internal steps (`SolverSettings::error_control`, the FMU's
//! `stepTolerance`) with `h` as the largest step; the run advances one output interval per call
//! (the loads linear over it, as a host gives them) and records the accumulated estimate and
//! the rejected steps. `host_inputs=1`: fixed steps h, but the loads linear over each output
//! interval as with `step_tol` (the time reference of error-controlled runs on the same inputs).
//! `qp`: Gauss points per element (default: the library's rule, reduced integration with
//! `order` points); `inertia` (S2 only): rhoJ = diag(10,10,10) of Zupan & Zupan (`zz`, default)
//! or diag(20,10,10) of Simo & Vu-Quoc (`simo`).
//! Without CELL arguments the cells are read from standard input, one flat JSON object per
//! line (or a JSON array of such objects), with the same keys, e.g.
//! `{"scene":"s1","el":8,"order":3,"h":0.05}`.
//!
//! Options: `--repeats N` (largest number of timed repeats of a cheap cell, default 5),
//! `--budget S` (stop repeating once the timed runs add up to S CPU seconds, default 1.0),
//! `--t-end T` (shorter horizon for every cell: smoke tests), `--tag NAME` (copied into
//! every record unless the cell has its own `tag`).
//!
//! Every cell writes one JSON line: the cell, `ok`, the failure message if any, `cpu_s` (the
//! median CPU time of the timed repeats: this thread's CPU clock, `CLOCK_THREAD_CPUTIME_ID`,
//! around `initialize` and the stepping loop; model build and solver set-up excluded), all
//! repeat times, internal steps, Newton iterations, tangent factorisations, step halvings, the number of unknowns, and
//! the trajectories at the fixed output times: S3/S3r the tip (last node) every 1e-3 s from 0
//! to `t_end` (default 1 s); S1 the free end (last node) and the elbow every 0.1 from 0 to
//! `t_end` (default 30); S2 end A (node 0, where the loads act) and end B (last node) every 0.1
//! from 0 to `t_end` (default 30), and the total energy (kinetic + strain) at the output times
//! that are step states (`energy_t`, `energy`; at every step end instead if h does not divide
//! the output interval; its evaluation is excluded from `cpu_s`). With an internal step h no larger than the output interval and
//! dividing it, outputs are states of the solver; otherwise they are cubic Hermite
//! interpolants of the step states (position and velocity).
//!
//! Loads: S3 the constant force (0, 30, -80) N from t = 0 (a step, with the consistent initial
//! acceleration); S3r F (1 - cos(pi t / 0.1)) / 2 for t < 0.1 s, then F, linear over every
//! internal step between its end values; S1 the elbow force F_z of `scenes::s1_force`,
//! piecewise linear with breaks at t = 1 and 2 (exact for steps dividing 1); S2 the dead force
//! (p/10, 0, 0) and moment (0, p, p/2) at end A with p of `scenes::s2_p`, piecewise linear with
//! breaks at t = 2.5 and 5 (exact for steps dividing 2.5), linear over every internal step.

use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, NodeRef};
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{ErrorControl, Scheme, Simulation, SolverSettings};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::{Read, Write};
use std::process::ExitCode;

// ---------------------------------------------------------------------------------------------
// A minimal reader for flat JSON objects (string, number, bool and null values).

#[derive(Clone, Debug)]
enum Val {
    Num(f64),
    Str(String),
    Bool(bool),
    Null,
}

struct Parser<'a> {
    s: &'a [u8],
    i: usize,
}

impl<'a> Parser<'a> {
    fn ws(&mut self) {
        while self.i < self.s.len() && (self.s[self.i] as char).is_whitespace() {
            self.i += 1;
        }
    }
    fn peek(&mut self) -> Option<u8> {
        self.ws();
        self.s.get(self.i).copied()
    }
    fn expect(&mut self, c: u8) -> Result<(), String> {
        if self.peek() == Some(c) {
            self.i += 1;
            Ok(())
        } else {
            Err(format!("expected '{}' at byte {}", c as char, self.i))
        }
    }
    fn string(&mut self) -> Result<String, String> {
        self.expect(b'"')?;
        let mut out = String::new();
        while self.i < self.s.len() {
            let c = self.s[self.i];
            self.i += 1;
            match c {
                b'"' => return Ok(out),
                b'\\' => {
                    let e = *self.s.get(self.i).ok_or("unterminated escape")?;
                    self.i += 1;
                    out.push(match e {
                        b'n' => '\n',
                        b't' => '\t',
                        other => other as char,
                    });
                }
                _ => out.push(c as char),
            }
        }
        Err("unterminated string".into())
    }
    fn value(&mut self) -> Result<Val, String> {
        match self.peek() {
            Some(b'"') => Ok(Val::Str(self.string()?)),
            Some(b't') if self.s[self.i..].starts_with(b"true") => {
                self.i += 4;
                Ok(Val::Bool(true))
            }
            Some(b'f') if self.s[self.i..].starts_with(b"false") => {
                self.i += 5;
                Ok(Val::Bool(false))
            }
            Some(b'n') if self.s[self.i..].starts_with(b"null") => {
                self.i += 4;
                Ok(Val::Null)
            }
            Some(_) => {
                let start = self.i;
                while self.i < self.s.len() && matches!(self.s[self.i], b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E') {
                    self.i += 1;
                }
                let text = std::str::from_utf8(&self.s[start..self.i]).map_err(|e| e.to_string())?;
                text.parse::<f64>().map(Val::Num).map_err(|e| format!("bad number '{text}': {e}"))
            }
            None => Err("unexpected end of input".into()),
        }
    }
    fn object(&mut self) -> Result<BTreeMap<String, Val>, String> {
        self.expect(b'{')?;
        let mut m = BTreeMap::new();
        if self.peek() == Some(b'}') {
            self.i += 1;
            return Ok(m);
        }
        loop {
            let k = self.string()?;
            self.expect(b':')?;
            let v = self.value()?;
            m.insert(k, v);
            match self.peek() {
                Some(b',') => self.i += 1,
                Some(b'}') => {
                    self.i += 1;
                    return Ok(m);
                }
                _ => return Err(format!("expected ',' or '}}' at byte {}", self.i)),
            }
        }
    }
    /// Objects one after another, optionally inside one array.
    fn objects(&mut self) -> Result<Vec<BTreeMap<String, Val>>, String> {
        let mut out = Vec::new();
        let in_array = self.peek() == Some(b'[');
        if in_array {
            self.i += 1;
        }
        loop {
            match self.peek() {
                None => break,
                Some(b']') if in_array => {
                    self.i += 1;
                    break;
                }
                Some(b',') => self.i += 1,
                _ => out.push(self.object()?),
            }
        }
        Ok(out)
    }
}

// ---------------------------------------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq)]
enum Scene {
    S3,
    S3r,
    S1,
    S2,
}

impl Scene {
    fn name(self) -> &'static str {
        match self {
            Scene::S3 => "s3",
            Scene::S3r => "s3r",
            Scene::S1 => "s1",
            Scene::S2 => "s2",
        }
    }
    fn output_dt(self) -> f64 {
        match self {
            Scene::S1 | Scene::S2 => 0.1,
            _ => 1e-3,
        }
    }
    fn default_t_end(self) -> f64 {
        match self {
            Scene::S1 | Scene::S2 => 30.0,
            _ => 1.0,
        }
    }
}

#[derive(Clone, Debug)]
struct Cell {
    scene: Scene,
    elements: usize,
    order: usize,
    h: f64,
    scheme: Scheme,
    scheme_name: String,
    placement: NodePlacement,
    tolerance: f64,
    t_end: f64,
    repeats: usize,
    tag: String,
    /// Gauss points per element; None: the library's default (reduced, `order` points).
    quadrature_points: Option<usize>,
    /// S2: Simo & Vu-Quoc's rhoJ = diag(20, 10, 10) instead of Zupan & Zupan's diag(10, 10, 10).
    simo_inertia: bool,
    /// Error-controlled steps with this tolerance (`h` the largest step); None: fixed steps h.
    step_tol: Option<f64>,
    /// The loads linear over each output interval (always so with `step_tol`), not over each step.
    host_inputs: bool,
}

fn cell_from_map(m: &BTreeMap<String, Val>, defaults: &Defaults) -> Result<Cell, String> {
    let num = |k: &str| -> Result<Option<f64>, String> {
        match m.get(k) {
            None | Some(Val::Null) => Ok(None),
            Some(Val::Num(x)) => Ok(Some(*x)),
            Some(Val::Str(s)) => s.parse::<f64>().map(Some).map_err(|e| format!("{k}: {e}")),
            Some(Val::Bool(b)) => Err(format!("{k}: not a number: {b}")),
        }
    };
    let text = |k: &str| -> Option<String> {
        match m.get(k) {
            Some(Val::Str(s)) => Some(s.clone()),
            Some(Val::Num(x)) => Some(format!("{x}")),
            _ => None,
        }
    };
    let scene = match text("scene").as_deref() {
        Some("s3") | Some("S3") => Scene::S3,
        Some("s3r") | Some("S3r") | Some("S3R") => Scene::S3r,
        Some("s1") | Some("S1") => Scene::S1,
        Some("s2") | Some("S2") => Scene::S2,
        other => return Err(format!("scene must be s3, s3r, s1 or s2, got {other:?}")),
    };
    let elements = num("el")?.or(num("elements")?).ok_or("el (elements; per leg for S1) is required")? as usize;
    let order = num("order")?.unwrap_or(2.0) as usize;
    let h = num("h")?.ok_or("h (internal step) is required")?;
    let scheme_name = text("scheme").unwrap_or_else(|| "mid".into());
    let scheme = parse_scheme(&scheme_name)?;
    let placement = match text("placement").as_deref() {
        None | Some("equi") | Some("equispaced") => NodePlacement::Equispaced,
        Some("gl") | Some("lobatto") | Some("gausslobatto") => NodePlacement::GaussLobatto,
        Some(p) => return Err(format!("placement must be equi or gl, got {p}")),
    };
    let tolerance = num("tol")?.unwrap_or(SolverSettings::default().tolerance);
    let step_tol = num("step_tol")?;
    let host_inputs = step_tol.is_some() || num("host_inputs")?.is_some_and(|x| x != 0.0);
    let t_end = defaults.t_end.or(num("t_end")?).unwrap_or(scene.default_t_end());
    let repeats = num("repeats")?.map(|x| x as usize).unwrap_or(defaults.repeats).max(1);
    if elements == 0 || !(1..=6).contains(&order) || h.is_nan() || h <= 0.0 || t_end.is_nan() || t_end <= 0.0 {
        return Err(format!("unusable cell {m:?}"));
    }
    let tag = text("tag").unwrap_or_else(|| defaults.tag.clone());
    let quadrature_points = num("qp")?.map(|x| x as usize);
    if quadrature_points.is_some_and(|q| !(1..=10).contains(&q)) {
        return Err(format!("qp must be in 1..=10: {m:?}"));
    }
    let simo_inertia = match text("inertia").as_deref() {
        None | Some("zz") | Some("zupan") => false,
        Some("simo") if scene == Scene::S2 => true,
        Some(i) => return Err(format!("inertia must be zz or simo (S2 only), got {i}")),
    };
    Ok(Cell {
        scene,
        elements,
        order,
        h,
        scheme,
        scheme_name,
        placement,
        tolerance,
        t_end,
        repeats,
        tag,
        quadrature_points,
        simo_inertia,
        step_tol,
        host_inputs,
    })
}

fn parse_scheme(s: &str) -> Result<Scheme, String> {
    if s == "mid" || s == "midpoint" {
        return Ok(Scheme::Midpoint);
    }
    let parts: Vec<&str> = s.split(':').collect();
    if parts[0] == "bg" {
        let beta = parts.get(1).map(|x| x.parse::<f64>()).transpose().map_err(|e| e.to_string())?.unwrap_or(0.5);
        let gamma = parts.get(2).map(|x| x.parse::<f64>()).transpose().map_err(|e| e.to_string())?.unwrap_or(0.5);
        return Ok(Scheme::BetaGamma { beta, gamma });
    }
    Err(format!("scheme must be mid or bg:BETA:GAMMA, got {s}"))
}

/// `scene=s3,el=8,order=2,h=1e-3` into the same map the JSON reader makes.
fn cell_arg(a: &str) -> Result<BTreeMap<String, Val>, String> {
    let mut m = BTreeMap::new();
    for kv in a.split(',').filter(|s| !s.is_empty()) {
        let (k, v) = kv.split_once('=').ok_or_else(|| format!("cell entry '{kv}' is not key=value"))?;
        let val = match v.parse::<f64>() {
            Ok(x) if k != "scheme" && k != "scene" && k != "inertia" => Val::Num(x),
            _ => Val::Str(v.to_string()),
        };
        m.insert(k.to_string(), val);
    }
    Ok(m)
}

// ---------------------------------------------------------------------------------------------

fn thread_cpu_seconds() -> f64 {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: clock_gettime writes into the timespec we own.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID) failed");
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// A prepared run: the simulation right after set-up (cloned for every timed repeat).
struct Prepared {
    sim: Simulation,
    load: usize,
    /// Nodes recorded: the tip (last node), and for S1 the elbow; S2 end A (node 0) and end B.
    nodes: Vec<usize>,
    ndof: usize,
    total_length: f64,
}

fn prepare(c: &Cell) -> Result<Prepared, String> {
    let mut spec = match c.scene {
        Scene::S3 | Scene::S3r => scenes::s3(c.elements, c.order, c.placement),
        Scene::S1 => scenes::s1(c.elements, c.order, c.placement),
        Scene::S2 => scenes::s2(c.elements, c.order, c.placement, c.simo_inertia),
    };
    if c.quadrature_points.is_some() {
        spec.discretisation.quadrature_points = c.quadrature_points;
    }
    let model = BeamModel::build(&spec).map_err(|e| e.to_string())?;
    let tip = model.last_node();
    let total_length = model.total_length();
    let (nodes, load_node) = match c.scene {
        Scene::S1 => {
            let elbow = model.node(NodeRef::SegmentEnd(0)).map_err(|e| e.to_string())?;
            (vec![tip, elbow], elbow)
        }
        // end A (node 0) carries the loads; end B is the last node
        Scene::S2 => (vec![0, tip], 0),
        _ => (vec![tip], tip),
    };
    // free nodes times 6 (the root is clamped; S2 is completely free)
    let ndof = 6 * (model.node_count() - if c.scene == Scene::S2 { 0 } else { 1 });
    let settings = SolverSettings {
        scheme: c.scheme,
        tolerance: c.tolerance,
        error_control: c.step_tol.map(ErrorControl::new),
        ..Default::default()
    };
    let mut sim = Simulation::new(model, settings).map_err(|e| e.to_string())?;
    let load = sim.add_point_load(load_node, false);
    Ok(Prepared { sim, load, nodes, ndof, total_length })
}

/// Load value at t: force and moment (global, dead).
fn load_at(scene: Scene, t: f64) -> (Vec3, Vec3) {
    let f = Vec3::new(scenes::S3_FORCE[0], scenes::S3_FORCE[1], scenes::S3_FORCE[2]);
    match scene {
        Scene::S3 => (f, Vec3::zeros()),
        Scene::S3r => (f * scenes::s3r_ramp(t).0, Vec3::zeros()),
        Scene::S1 => (Vec3::new(0.0, 0.0, scenes::s1_force(t).0), Vec3::zeros()),
        Scene::S2 => {
            let p = scenes::s2_p(t).0;
            (Vec3::new(p / 10.0, 0.0, 0.0), Vec3::new(0.0, p, p / 2.0))
        }
    }
}

struct RunResult {
    cpu: f64,
    ok: bool,
    failure: Option<String>,
    fail_time: Option<f64>,
    steps: usize,
    iterations: usize,
    factorisations: usize,
    halvings: usize,
    max_iterations_per_step: usize,
    /// error control: the accumulated estimate at the end and the rejected steps
    accumulated_estimate: f64,
    rejected: usize,
    /// per recorded node: positions at the output times (up to the failure)
    traj: Vec<Vec<[f64; 3]>>,
    /// S2: (t, kinetic + strain energy) at the output times that are step states, or at every
    /// step end if h does not divide the output interval
    energy: Vec<(f64, f64)>,
}

fn hermite(t0: f64, r0: Vec3, v0: Vec3, t1: f64, r1: Vec3, v1: Vec3, t: f64) -> Vec3 {
    let dt = t1 - t0;
    let s = (t - t0) / dt;
    let h00 = 2.0 * s * s * s - 3.0 * s * s + 1.0;
    let h10 = s * s * s - 2.0 * s * s + s;
    let h01 = -2.0 * s * s * s + 3.0 * s * s;
    let h11 = s * s * s - s * s;
    r0 * h00 + v0 * (h10 * dt) + r1 * h01 + v1 * (h11 * dt)
}

fn run_once(c: &Cell, p: &Prepared) -> RunResult {
    let mut sim = p.sim.clone();
    let dt_out = c.scene.output_dt();
    let n_out = (c.t_end / dt_out).round() as usize;
    // one call of `advance` per step h (fixed steps), or per output interval with error control
    // or host inputs (the loads linear over it)
    let call = if c.host_inputs { dt_out } else { c.h };
    let ratio = dt_out / call;
    // calls per output interval, if the call divides it
    let per_out = if (ratio - ratio.round()).abs() < 1e-9 && ratio.round() >= 1.0 { Some(ratio.round() as usize) } else { None };
    let n_steps = (c.t_end / call * (1.0 - 1e-12)).ceil() as usize;
    let mut traj: Vec<Vec<[f64; 3]>> = vec![Vec::with_capacity(n_out + 1); p.nodes.len()];
    let mut prev: Vec<(Vec3, Vec3)> = Vec::new();
    let mut next_out = 1usize;
    let (mut steps, mut iterations, mut factorisations, mut halvings, mut max_it) = (0, 0, 0, 0, 0);
    let mut failure = None;
    let mut fail_time = None;
    let with_energy = c.scene == Scene::S2;
    let mut energy = Vec::new();

    let t_start = thread_cpu_seconds();
    let (f0, m0) = load_at(c.scene, 0.0);
    sim.set_load(p.load, f0, m0);
    let init = sim.initialize();
    for (k, &n) in p.nodes.iter().enumerate() {
        let r = sim.node_position(n);
        traj[k].push([r.x, r.y, r.z]);
        prev.push((r, sim.node_velocity(n)));
    }
    // the energy diagnostic is not part of the solve: its evaluation is taken out of the CPU time
    let mut excluded = 0.0;
    if with_energy {
        let c0 = thread_cpu_seconds();
        energy.push((0.0, sim.kinetic_energy() + sim.strain_energy()));
        excluded += thread_cpu_seconds() - c0;
    }
    if let Err(e) = init {
        failure = Some(format!("initialisation: {e}"));
        fail_time = Some(0.0);
    } else {
        let mut t = 0.0;
        for s in 0..n_steps {
            let t1 = if s + 1 == n_steps { c.t_end } else { (s + 1) as f64 * call };
            let h = t1 - t;
            if c.scene != Scene::S3 {
                let ((fa, ma), (fb, mb)) = (load_at(c.scene, t), load_at(c.scene, t1));
                sim.set_load(p.load, fa, ma);
                sim.set_load_rate(p.load, (fb - fa) / h, (mb - ma) / h);
            }
            match sim.advance(h, if c.host_inputs { c.h } else { h }) {
                Ok(st) => {
                    steps += st.steps;
                    iterations += st.iterations;
                    factorisations += st.factorisations;
                    halvings += st.halvings;
                    max_it = max_it.max(st.iterations / st.steps.max(1));
                }
                Err(e) => {
                    failure = Some(e.to_string());
                    fail_time = Some(e.last_successful_time);
                    iterations += sim.last_iterations();
                    break;
                }
            }
            // outputs
            match per_out {
                Some(m) => {
                    if (s + 1) % m == 0 {
                        for (k, &n) in p.nodes.iter().enumerate() {
                            let r = sim.node_position(n);
                            traj[k].push([r.x, r.y, r.z]);
                        }
                        if with_energy {
                            let c0 = thread_cpu_seconds();
                            energy.push((t1, sim.kinetic_energy() + sim.strain_energy()));
                            excluded += thread_cpu_seconds() - c0;
                        }
                        next_out += 1;
                    }
                }
                None => {
                    if with_energy {
                        let c0 = thread_cpu_seconds();
                        energy.push((t1, sim.kinetic_energy() + sim.strain_energy()));
                        excluded += thread_cpu_seconds() - c0;
                    }
                    let cur: Vec<(Vec3, Vec3)> = p.nodes.iter().map(|&n| (sim.node_position(n), sim.node_velocity(n))).collect();
                    while next_out <= n_out && (next_out as f64 * dt_out) <= t1 + 1e-9 * dt_out {
                        let to = next_out as f64 * dt_out;
                        for k in 0..p.nodes.len() {
                            let r = hermite(t, prev[k].0, prev[k].1, t1, cur[k].0, cur[k].1, to);
                            traj[k].push([r.x, r.y, r.z]);
                        }
                        next_out += 1;
                    }
                    prev = cur;
                }
            }
            t = t1;
        }
    }
    let cpu = thread_cpu_seconds() - t_start - excluded;
    let ok = failure.is_none();
    RunResult {
        cpu,
        ok,
        failure,
        fail_time,
        steps,
        iterations,
        factorisations,
        halvings,
        max_iterations_per_step: max_it,
        accumulated_estimate: sim.accumulated_error_estimate(),
        rejected: sim.rejected_steps(),
        traj,
        energy,
    }
}

fn json_str(s: &str) -> String {
    let mut o = String::from("\"");
    for ch in s.chars() {
        match ch {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            '\n' => o.push_str("\\n"),
            c if (c as u32) < 0x20 => {
                let _ = write!(o, "\\u{:04x}", c as u32);
            }
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

fn json_num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:e}")
    } else {
        "null".into()
    }
}

/// 1-minute load average of the machine (recorded with every run: the machine is shared).
fn load1() -> f64 {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next().and_then(|x| x.parse().ok()))
        .unwrap_or(f64::NAN)
}

fn run_cell(c: &Cell, d: &Defaults) -> String {
    let mut o = String::new();
    let placement = match c.placement {
        NodePlacement::Equispaced => "equi",
        NodePlacement::GaussLobatto => "gl",
    };
    let _ = write!(
        o,
        "{{\"code\":\"quatbeam\",\"tag\":{},\"scene\":\"{}\",\"elements\":{},\"order\":{},\"h\":{},\"scheme\":{},\"placement\":\"{placement}\",\"tol\":{},\"t_end\":{},\"output_dt\":{},\"qp\":{}",
        json_str(&c.tag),
        c.scene.name(),
        c.elements,
        c.order,
        json_num(c.h),
        json_str(&c.scheme_name),
        json_num(c.tolerance),
        json_num(c.t_end),
        json_num(c.scene.output_dt()),
        c.quadrature_points.map(|q| q.to_string()).unwrap_or("null".into())
    );
    if c.scene == Scene::S2 {
        let _ = write!(o, ",\"inertia\":\"{}\"", if c.simo_inertia { "simo" } else { "zz" });
    }
    if let Some(tol) = c.step_tol {
        let _ = write!(o, ",\"step_tol\":{}", json_num(tol));
    } else if c.host_inputs {
        o.push_str(",\"host_inputs\":true");
    }
    let p = match prepare(c) {
        Ok(p) => p,
        Err(e) => {
            let _ = write!(o, ",\"ok\":false,\"failure\":{},\"fail_time\":0}}", json_str(&format!("set-up: {e}")));
            return o;
        }
    };
    // the first run, then repeats while cheap
    let first = run_once(c, &p);
    let mut times = vec![first.cpu];
    if first.ok {
        while times.len() < c.repeats && times.iter().sum::<f64>() < d.budget {
            times.push(run_once(c, &p).cpu);
        }
    }
    let mut sorted = times.clone();
    sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let median = sorted[sorted.len() / 2];
    let median = if sorted.len() % 2 == 0 { 0.5 * (median + sorted[sorted.len() / 2 - 1]) } else { median };
    let r = first;
    let _ = write!(
        o,
        ",\"load1\":{},\"ok\":{},\"failure\":{},\"fail_time\":{},\"cpu_s\":{},\"cpu_all\":[{}],\"steps\":{},\"newton\":{},\"factorisations\":{},\"halvings\":{},\"max_newton_per_step\":{},\"dofs\":{},\"total_length\":{}",
        json_num(load1()),
        r.ok,
        r.failure.as_deref().map(json_str).unwrap_or("null".into()),
        r.fail_time.map(json_num).unwrap_or("null".into()),
        json_num(median),
        times.iter().map(|x| json_num(*x)).collect::<Vec<_>>().join(","),
        r.steps,
        r.iterations,
        r.factorisations,
        r.halvings,
        r.max_iterations_per_step,
        p.ndof,
        json_num(p.total_length)
    );
    if c.step_tol.is_some() {
        let _ = write!(o, ",\"accumulated_estimate\":{},\"rejected\":{}", json_num(r.accumulated_estimate), r.rejected);
    }
    let names: &[&str] = match c.scene {
        Scene::S1 => &["tip", "elbow"],
        Scene::S2 => &["end_a", "end_b"],
        _ => &["tip"],
    };
    for (k, name) in names.iter().enumerate() {
        let _ = write!(o, ",\"{name}\":[");
        for (i, r) in r.traj[k].iter().enumerate() {
            if i > 0 {
                o.push(',');
            }
            let _ = write!(o, "[{:.12e},{:.12e},{:.12e}]", r[0], r[1], r[2]);
        }
        o.push(']');
    }
    if c.scene == Scene::S2 {
        let ts: Vec<String> = r.energy.iter().map(|(t, _)| format!("{t:.12e}")).collect();
        let es: Vec<String> = r.energy.iter().map(|(_, e)| format!("{e:.15e}")).collect();
        let _ = write!(o, ",\"energy_t\":[{}],\"energy\":[{}]", ts.join(","), es.join(","));
    }
    o.push('}');
    o
}

struct Defaults {
    repeats: usize,
    budget: f64,
    t_end: Option<f64>,
    tag: String,
}

fn run() -> Result<(), String> {
    let mut d = Defaults { repeats: 5, budget: 1.0, t_end: None, tag: String::new() };
    let mut maps = Vec::new();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().cloned().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--repeats" => d.repeats = value()?.parse().map_err(|e| format!("--repeats: {e}"))?,
            "--budget" => d.budget = value()?.parse().map_err(|e| format!("--budget: {e}"))?,
            "--t-end" => d.t_end = Some(value()?.parse().map_err(|e| format!("--t-end: {e}"))?),
            "--tag" => d.tag = value()?,
            "-h" | "--help" => {
                println!("usage: sweep [--repeats N] [--budget S] [--t-end T] [--tag NAME] [CELL ...] (cells as JSON lines on stdin if none)");
                return Ok(());
            }
            s if s.starts_with("--") => return Err(format!("unknown option {s}")),
            s => maps.push(cell_arg(s)?),
        }
    }
    if maps.is_empty() {
        let mut text = String::new();
        std::io::stdin().read_to_string(&mut text).map_err(|e| e.to_string())?;
        maps = Parser { s: text.as_bytes(), i: 0 }.objects()?;
    }
    let cells = maps.iter().map(|m| cell_from_map(m, &d)).collect::<Result<Vec<_>, _>>()?;
    let stdout = std::io::stdout();
    for c in &cells {
        let line = run_cell(c, &d);
        let mut lock = stdout.lock();
        writeln!(lock, "{line}").map_err(|e| e.to_string())?;
        lock.flush().map_err(|e| e.to_string())?;
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("sweep: {e}");
            ExitCode::FAILURE
        }
    }
}
