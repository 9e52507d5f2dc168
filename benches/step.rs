//! Cost per time step and per Newton iteration on scene S3 (steel rod cantilever, tip force
//! step F = `S3_FORCE`, docs/scenes.md S3), split into assembly (residual + tangent) and linear
//! solve (factor + solve), plus the dual-number overhead of the integration-point kernel.
//!
//! Run with `cargo bench --bench step` (plain `std::time::Instant`, no criterion). Every case
//! is measured in `REPEATS` rounds (+1 warm-up round), the cases interleaved round by round so
//! that a busy spell of a shared machine hits all of them alike; each reported number is the
//! median over the rounds. See docs/benchmarks.md for what each column means.
//!
//! * step, iteration: per round, `STEPS` calls of `advance(h, h)` from t = 0 (after
//!   `initialize`, always from the same start state), the whole run timed; per step = run
//!   time / steps, per iteration = run time / Newton iterations (`StepStats::iterations`).
//! * `step_jacobian`: at `STATES` states along the run (every `STEPS / STATES` steps), with the
//!   step predictor as unknowns; includes `prepare_points`, one assembly of residual + tangent
//!   and the copy of the tangent into a dense `DMatrix` (+ clone of the residual).
//! * dense copy: the same `DMatrix` allocation and scatter, replicated here, so that
//!   `step_jacobian - dense copy` estimates prepare + assembly.
//! * LU: a `LinearSolver` on the pattern rebuilt exactly as `Simulation::new` builds it, filled
//!   with the `step_jacobian` tangent; `factor()` + `solve_in_place()` timed (Auto, which
//!   resolves to BlockBanded here, plus Banded and SparseLu for reference).
//! * rest/it = per iteration - LU(Auto): everything in a Newton iteration that is not the
//!   linear solve (assembly, plus per-step work amortised over the step's iterations).
//! * asm/call (advance) = (step - it/step * LU(Auto)) / (it/step + 1): one assembly derived
//!   from `advance` alone (Newton assembles once more than it solves: the last assembly only
//!   checks convergence). Since commit 839a23c that check is a residual-only assembly in most
//!   steps, so the column spreads a cheap assembly over the tangent ones and understates a
//!   residual + tangent assembly; use `step_jacobian - dense copy` for that.
//! * kernel: `point_residual::<f64>` vs `point_residual_and_blocks` (the residual and the blocks of
//!   its hand-derived tangent, one point at a time, the assembly's kernel for an unpaired point;
//!   the assembly evaluates pairs of plain points in SSE2 lanes) over all integration points of
//!   the model at a mid-run state (t = 0.1 s), predictor inputs.
//! * it / banded: per Newton iteration / banded LU (factor + solve), taken within each round.
//! * split table: per Newton iteration, assembly (`step_jacobian - dense copy`), factorisation
//!   of the Auto solver (factor + solve minus solve; Banded before commit 5354149, BlockBanded
//!   since), its solve (`solve_in_place` alone on the factored matrix) and the rest (per-step work spread over the iterations, residual-only
//!   checks). `-- --json PATH` writes it as JSON for report/run.py.

mod common;
use common::spread;
use std::hint::black_box;
use std::time::Instant;

/// The median of a sample taken by value (the bench's call sites hand over their vectors).
fn median(v: Vec<f64>) -> f64 {
    common::median(&v)
}

use nalgebra::DMatrix;
use quatbeam::assembly::{element_unknowns, local_inputs, Assembly};
use quatbeam::element::{point_residual, point_residual_and_blocks, PointData, PointTangent};
use quatbeam::linsolve::{LinearSolver, LinearSolverKind, SparsityPattern};
use quatbeam::math::Vec3;
use quatbeam::model::BeamModel;
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings, TangentUpdate};

const H: f64 = 1e-3;
const STEPS: usize = 200;
const REPEATS: usize = 15;
const STATES: usize = 10;
/// Timed batches per state and round of the micro measurements (step_jacobian, dense copy,
/// LU), and per round of the kernel; each batch repeats the call for about `BATCH_SECONDS`,
/// short enough that few batches are hit by a scheduler preemption on a loaded machine.
const MICRO_SAMPLES: usize = 3;
const KERNEL_SAMPLES: usize = 9;
const BATCH_SECONDS: f64 = 2e-4;

struct Case {
    name: &'static str,
    elements: usize,
    order: usize,
    scheme: Scheme,
    /// The tangent kept across steps (`TangentUpdate::AcrossSteps`); false: exact Newton.
    reuse_tangent: bool,
}

fn setup(case: &Case) -> Simulation {
    let model = BeamModel::build(&scenes::s3(case.elements, case.order, NodePlacement::Equispaced)).expect("S3 model");
    let tip = model.last_node();
    let tangent = if case.reuse_tangent { TangentUpdate::AcrossSteps } else { TangentUpdate::EveryIteration };
    let settings = SolverSettings { scheme: case.scheme, tangent, ..SolverSettings::default() };
    let mut sim = Simulation::new(model, settings).expect("simulation");
    let id = sim.add_point_load(tip, false);
    sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    sim.initialize().expect("initial acceleration");
    sim
}

/// The Newton pattern exactly as `Simulation::new` builds it; also the free-dof numbering.
fn newton_pattern(model: &BeamModel) -> (SparsityPattern, Vec<Option<usize>>) {
    quatbeam::assembly::newton_pattern(model).expect("pattern")
}

/// One timed run of STEPS steps from `base`: (seconds, Newton iterations, steps).
fn time_run(base: &Simulation) -> (f64, usize, usize) {
    let mut sim = base.clone();
    let (mut its, mut steps) = (0, 0);
    let t = Instant::now();
    for _ in 0..STEPS {
        let s = sim.advance(H, H).expect("S3 step");
        its += s.iterations;
        steps += s.steps;
    }
    let dt = t.elapsed().as_secs_f64();
    black_box(&sim);
    (dt, its, steps)
}

/// Appends `count` samples of the seconds per call of `f`, each the mean over a batch of calls
/// sized (from one warm-up and one calibration call) to last about `BATCH_SECONDS`.
fn sample(out: &mut Vec<f64>, count: usize, mut f: impl FnMut()) {
    f();
    let t = Instant::now();
    f();
    let n = ((BATCH_SECONDS / t.elapsed().as_secs_f64().max(1e-9)) as usize).clamp(1, 100_000);
    for _ in 0..count {
        let t = Instant::now();
        for _ in 0..n {
            f();
        }
        out.push(t.elapsed().as_secs_f64() / n as f64);
    }
}

/// A state along the run, with the Newton system of its first iteration.
struct StateData {
    sim: Simulation,
    /// step predictor (the unknowns of the first Newton iteration)
    u: Vec<f64>,
    /// full residual (6 per node) and tangent values in the CSC order of the pattern
    res: Vec<f64>,
    vals: Vec<f64>,
    /// right-hand side over the free dofs
    rhs: Vec<f64>,
}

/// Everything a case needs, prepared once (untimed).
struct Prepared {
    base: Simulation,
    states: Vec<StateData>,
    pattern: SparsityPattern,
    dof: Vec<Option<usize>>,
    nall: usize,
    /// Auto, Banded, SparseLu
    solvers: Vec<LinearSolver>,
    kind: Scheme,
    points: Vec<(PointData, [Vec3; 4])>,
}

fn prepare(case: &Case) -> Prepared {
    let base = setup(case);
    let model = base.model();
    let (pattern, dof) = newton_pattern(model);
    let nall = 6 * model.node_count();
    let mut free = vec![usize::MAX; pattern.n()];
    for (i, d) in dof.iter().enumerate() {
        if let Some(d) = d {
            for k in 0..6 {
                free[d + k] = 6 * i + k;
            }
        }
    }
    let mut solvers: Vec<LinearSolver> = [LinearSolverKind::Auto, LinearSolverKind::Banded, LinearSolverKind::SparseLu]
        .into_iter()
        .map(|k| LinearSolver::new(pattern.clone(), k).expect("solver"))
        .collect();
    // states every STEPS / STATES steps along the run
    let mut sim = base.clone();
    let mut states = Vec::new();
    for k in 0..STEPS {
        if k % (STEPS / STATES) == 0 {
            let mut s = sim.clone();
            let u = s.step_predictor(H);
            let (res, jac) = s.step_jacobian(H, &u, false);
            // values in CSC order and the right-hand side, as Newton hands them to the solver
            let vals: Vec<f64> = (0..pattern.n())
                .flat_map(|c| (pattern.col_ptr()[c]..pattern.col_ptr()[c + 1]).map(move |k| (k, c)))
                .map(|(k, c)| jac[(free[pattern.row_idx()[k]], free[c])])
                .collect();
            let mut rhs = vec![0.0; pattern.n()];
            for (i, d) in dof.iter().enumerate() {
                if let Some(d) = d {
                    rhs[*d..*d + 6].copy_from_slice(&res[6 * i..6 * i + 6]);
                }
            }
            // the solvers must solve: residual of the computed increment
            for solver in &mut solvers {
                solver.values_mut().copy_from_slice(&vals);
                let mut x = rhs.clone();
                solver.factor().expect("factor");
                solver.solve_in_place(&mut x).expect("solve");
                let mut r = rhs.clone();
                for (c, xc) in x.iter().enumerate() {
                    for k in pattern.col_ptr()[c]..pattern.col_ptr()[c + 1] {
                        r[pattern.row_idx()[k]] -= vals[k] * xc;
                    }
                }
                let rn = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let bn = rhs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                assert!(rn <= 1e-6 * bn.max(f64::MIN_POSITIVE), "linear solve residual {rn:e} vs rhs {bn:e}");
            }
            states.push(StateData { sim: s, u, res, vals, rhs });
        }
        sim.advance(H, H).expect("S3 step");
    }
    let kind = case.scheme;
    let points = point_inputs(&states[STATES / 2].sim);
    Prepared { base, states, pattern, dof, nall, solvers, kind, points }
}

/// Per-round results of a case (each entry one round; micro numbers are the round's median).
#[derive(Default)]
struct Rounds {
    step: Vec<f64>,
    iteration: Vec<f64>,
    iterations: usize,
    steps: usize,
    step_jacobian: Vec<f64>,
    dense_copy: Vec<f64>,
    /// Auto, Banded, SparseLu
    lu: [Vec<f64>; 3],
    /// Auto `solve_in_place` alone (forward and back substitution with the factors).
    auto_solve: Vec<f64>,
    kernel_plain: Vec<f64>,
    kernel_dual: Vec<f64>,
    /// per iteration / banded LU, within the round
    ratio: Vec<f64>,
}

/// One round of every measurement of a case.
fn round(p: &mut Prepared, out: &mut Rounds, keep: bool) {
    let (dt, its, steps) = time_run(&p.base);
    let (mut sj, mut copy, mut kp, mut kd) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut lu: [Vec<f64>; 3] = Default::default();
    let mut solve_only = Vec::new();
    for st in &mut p.states {
        let (sim, u) = (&mut st.sim, &st.u);
        sample(&mut sj, MICRO_SAMPLES, || {
            black_box(sim.step_jacobian(H, black_box(u), false));
        });
        // the dense copy step_jacobian makes (DMatrix allocation, scatter, residual clone)
        let (pattern, dof, nall, vals, res) = (&p.pattern, &p.dof, p.nall, &st.vals, &st.res);
        sample(&mut copy, MICRO_SAMPLES, || {
            let mut m = DMatrix::<f64>::zeros(nall, nall);
            let mut fr = vec![usize::MAX; pattern.n()];
            for (i, d) in dof.iter().enumerate() {
                if let Some(d) = d {
                    for k in 0..6 {
                        fr[d + k] = 6 * i + k;
                    }
                }
            }
            for c in 0..pattern.n() {
                for k in pattern.col_ptr()[c]..pattern.col_ptr()[c + 1] {
                    m[(fr[pattern.row_idx()[k]], fr[c])] = vals[k];
                }
            }
            black_box((m, res.clone()));
        });
        let mut x = st.rhs.clone();
        for (s, samples) in p.solvers.iter_mut().zip(lu.iter_mut()) {
            s.values_mut().copy_from_slice(&st.vals);
            let rhs = &st.rhs;
            sample(samples, MICRO_SAMPLES, || {
                x.copy_from_slice(rhs);
                s.factor().expect("factor");
                s.solve_in_place(black_box(&mut x)).expect("solve");
            });
        }
        // the Auto solver (the one Newton uses) holds the factors of this state now: the
        // substitutions alone
        let auto = &mut p.solvers[0];
        let rhs = &st.rhs;
        sample(&mut solve_only, MICRO_SAMPLES, || {
            x.copy_from_slice(rhs);
            auto.solve_in_place(black_box(&mut x)).expect("solve");
        });
    }
    let (kind, pts) = (p.kind, &p.points);
    let sections = &p.base.model().sections;
    sample(&mut kp, KERNEL_SAMPLES, || {
        for (pd, u) in pts {
            black_box(point_residual::<f64>(black_box(pd), &sections[pd.section], kind, H, black_box(u)));
        }
    });
    let mut blocks = PointTangent::default();
    sample(&mut kd, KERNEL_SAMPLES, || {
        for (pd, u) in pts {
            black_box(point_residual_and_blocks(black_box(pd), &sections[pd.section], kind, H, black_box(u), &mut blocks));
            black_box(&blocks);
        }
    });
    if !keep {
        return;
    }
    let npts = pts.len() as f64;
    out.step.push(dt / steps as f64);
    out.iteration.push(dt / its as f64);
    // the runs are deterministic: every round takes the same steps and iterations
    assert!(out.steps == 0 || (out.iterations, out.steps) == (its, steps), "rounds differ in iterations or steps");
    out.iterations = its;
    out.steps = steps;
    out.step_jacobian.push(median(sj));
    out.dense_copy.push(median(copy));
    for (o, l) in out.lu.iter_mut().zip(lu) {
        o.push(median(l));
    }
    out.auto_solve.push(median(solve_only));
    out.kernel_plain.push(median(kp) / npts);
    out.kernel_dual.push(median(kd) / npts);
    out.ratio.push(dt / its as f64 / out.lu[1].last().copied().unwrap_or(f64::NAN));
}

/// Point data and predictor inputs of every integration point, from the library's own point
/// preparation and local inputs (`Assembly::prepare_points`, `assembly::local_inputs`).
fn point_inputs(sim: &Simulation) -> Vec<(PointData, [Vec3; 4])> {
    let model = sim.model();
    let u = sim.step_predictor(H);
    let mut asm = Assembly::new(model, LinearSolverKind::Auto).expect("assembly");
    asm.prepare_points(model, sim.state(), 1.0);
    let mut out = Vec::new();
    for e in &model.elements {
        let ul = element_unknowns(e, &u);
        for gp in 0..e.weight.len() {
            out.push((asm.pdata[e.first_point + gp], local_inputs(e, gp, &ul)));
        }
    }
    out
}

fn na_if(na: bool, x: f64) -> String {
    if na {
        "n/a".into()
    } else {
        format!("{x:.1}")
    }
}

fn main() {
    // `cargo bench --bench step -- --json PATH`: also write the split table as JSON (report/run.py)
    let args: Vec<String> = std::env::args().collect();
    let json_path = args.iter().position(|a| a == "--json").and_then(|i| args.get(i + 1)).cloned();
    let bg = Scheme::BetaGamma { beta: 0.5, gamma: 0.5 };
    let case = |name, elements, order, scheme| Case { name, elements, order, scheme, reuse_tangent: false };
    let cases = [
        case("8 el. P2, midpoint", 8, 2, Scheme::Midpoint),
        case("8 el. P4, midpoint", 8, 4, Scheme::Midpoint),
        case("32 el. P2, midpoint", 32, 2, Scheme::Midpoint),
        case("8 el. P2, beta-gamma 1/2", 8, 2, bg),
        // not a default: the factorised tangent kept while Newton contracts by 4 per iteration
        Case { reuse_tangent: true, ..case("8 el. P2, midpoint, reuse_tangent", 8, 2, Scheme::Midpoint) },
    ];
    let mut prepared: Vec<Prepared> = cases.iter().map(prepare).collect();
    let mut rounds: Vec<Rounds> = cases.iter().map(|_| Rounds::default()).collect();
    // rounds over all cases, interleaved, so that a busy spell of the machine hits all alike
    for r in 0..=REPEATS {
        for (p, out) in prepared.iter_mut().zip(rounds.iter_mut()) {
            round(p, out, r > 0);
        }
    }
    let us = 1e6;
    println!(
        "S3 (docs/scenes.md), tip force step, h = {H}: {REPEATS} rounds (+1 warm-up) of {STEPS} steps from t = 0, \
         micro timings at {STATES} states x {MICRO_SAMPLES} batches of ~{:.0} us per round; medians over rounds, times in us\n",
        BATCH_SECONDS * us
    );
    println!("| case | dofs | it/step | step | Newton it | step_jacobian | dense copy | sj - copy | LU f+s (Auto) | banded f+s | sparse f+s | rest/it | asm/call (advance) | it / banded |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for ((case, p), r) in cases.iter().zip(&prepared).zip(&rounds) {
        let step = median(r.step.clone());
        let it = median(r.iteration.clone());
        let its_per_step = r.iterations as f64 / r.steps as f64;
        let sj = median(r.step_jacobian.clone());
        let copy = median(r.dense_copy.clone());
        let [la, lb, ls] = [0, 1, 2].map(|k| median(r.lu[k].clone()));
        println!(
            "| {} | {} | {:.2} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} | {:.1} ({:?}) | {:.1} | {:.1} | {} | {} | {:.2} |",
            case.name,
            p.pattern.n(),
            its_per_step,
            step * us,
            it * us,
            sj * us,
            copy * us,
            (sj - copy) * us,
            la * us,
            p.solvers[0].kind(),
            lb * us,
            ls * us,
            // both assume one factorisation per iteration: not so when the tangent is reused
            na_if(case.reuse_tangent, (it - la) * us),
            na_if(case.reuse_tangent, (step - its_per_step * la) / (its_per_step + 1.0) * us),
            median(r.ratio.clone()),
        );
    }
    println!(
        "\nkernel per integration point (all points at t = {:.2} s, predictor inputs), times in ns\n",
        (STATES / 2 * (STEPS / STATES)) as f64 * H
    );
    println!("| case | points | point_residual::<f64> | point_residual_and_blocks | ratio | points x tangent [us] | of sj - copy | of asm/call (advance) |");
    println!("|---|---|---|---|---|---|---|---|");
    for ((case, p), r) in cases.iter().zip(&prepared).zip(&rounds) {
        let (kp, kd) = (median(r.kernel_plain.clone()), median(r.kernel_dual.clone()));
        let npts = p.points.len() as f64;
        let step = median(r.step.clone());
        let its_per_step = r.iterations as f64 / r.steps as f64;
        let la = median(r.lu[0].clone());
        let asm = (step - its_per_step * la) / (its_per_step + 1.0);
        let sj = median(r.step_jacobian.clone()) - median(r.dense_copy.clone());
        println!(
            "| {} | {} | {:.0} | {:.0} | {:.1} | {:.1} | {:.0} % | {} |",
            case.name,
            p.points.len(),
            kp * 1e9,
            kd * 1e9,
            kd / kp,
            npts * kd * us,
            100.0 * npts * kd / sj,
            if case.reuse_tangent { "n/a".to_string() } else { format!("{:.0} %", 100.0 * npts * kd / asm) },
        );
    }
    println!(
        "\nper Newton iteration: assembly, factorisation, solve (Auto = {:?}), times in us\n",
        prepared.first().map(|p| p.solvers[0].kind())
    );
    println!("| case | dofs | it/step | step | Newton it | assembly (residual + tangent) | factorisation | solve | rest | it / (factor + solve), Auto |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut json = Vec::new();
    for ((case, p), r) in cases.iter().zip(&prepared).zip(&rounds) {
        if case.reuse_tangent {
            continue;
        }
        let step = median(r.step.clone());
        let it = median(r.iteration.clone());
        let its_per_step = r.iterations as f64 / r.steps as f64;
        let asm = median(r.step_jacobian.clone()) - median(r.dense_copy.clone());
        let fs = median(r.lu[0].clone());
        let solve = median(r.auto_solve.clone());
        let factor = fs - solve;
        let rest = it - asm - fs;
        let times = [step, it, asm, factor, solve, rest].map(|x| x * us);
        // against the factor + solve Newton really uses (Auto), from the medians
        let ratio = it / fs;
        let cells: Vec<String> = times.iter().map(|x| format!("{x:.1}")).collect();
        println!("| {} | {} | {its_per_step:.2} | {} | {ratio:.2} |", case.name, p.pattern.n(), cells.join(" | "));
        let fields: Vec<String> = ["step_us", "iteration_us", "assembly_us", "factor_us", "solve_us", "rest_us"]
            .iter()
            .zip(times)
            .map(|(k, x)| format!("\"{k}\": {x:.3}"))
            .collect();
        json.push(format!(
            "{{\"case\": \"{}\", \"dofs\": {}, \"iterations_per_step\": {its_per_step:.4}, {}, \"iteration_per_lu\": {ratio:.4}, \"step_spread\": {:.4}}}",
            case.name,
            p.pattern.n(),
            fields.join(", "),
            spread(&r.step),
        ));
    }
    if let Some(path) = json_path {
        let text = format!("{{\"h\": {H}, \"rounds\": {REPEATS}, \"steps\": {STEPS}, \"cases\": [\n{}\n]}}\n", json.join(",\n"));
        if let Err(e) = std::fs::write(&path, text) {
            eprintln!("cannot write {path}: {e}");
            std::process::exit(1);
        }
    }
    let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
    println!("\nfastest round (least disturbed by other load), times in us\n");
    println!("| case | step | Newton it | sj - copy | banded f+s | it / banded | kernel dual / f64 |");
    println!("|---|---|---|---|---|---|---|");
    for (case, r) in cases.iter().zip(&rounds) {
        let sjc: Vec<f64> = r.step_jacobian.iter().zip(&r.dense_copy).map(|(a, b)| a - b).collect();
        println!(
            "| {} | {:.1} | {:.1} | {:.1} | {:.1} | {:.2} | {:.1} |",
            case.name,
            min(&r.step) * us,
            min(&r.iteration) * us,
            min(&sjc) * us,
            min(&r.lu[1]) * us,
            min(&r.iteration) / min(&r.lu[1]),
            min(&r.kernel_dual) / min(&r.kernel_plain),
        );
    }
    println!("\nspread over the {REPEATS} rounds, (max - min) / median\n");
    println!("| case | step | Newton it | step_jacobian | banded f+s | it / banded | kernel (dual) |");
    println!("|---|---|---|---|---|---|---|");
    for (case, r) in cases.iter().zip(&rounds) {
        println!(
            "| {} | {:.0} % | {:.0} % | {:.0} % | {:.0} % | {:.0} % | {:.0} % |",
            case.name,
            100.0 * spread(&r.step),
            100.0 * spread(&r.iteration),
            100.0 * spread(&r.step_jacobian),
            100.0 * spread(&r.lu[1]),
            100.0 * spread(&r.ratio),
            100.0 * spread(&r.kernel_dual),
        );
    }
}
