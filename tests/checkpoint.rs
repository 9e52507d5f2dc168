//! Checkpoints through the library API: a snapshot encoded to bytes, decoded and restored into
//! a fresh simulation of the same model continues bit for bit, also where Newton keeps its
//! factorised tangent across steps (`TangentUpdate::AcrossSteps`: the snapshot carries it,
//! docs/theory.md (6.5e)) or for the first increment after a rough step (`PerStep`, (6.5f));
//! bytes of another model, of an older format or damaged bytes are refused with a typed
//! error.

use quatbeam::linsolve::LinearSolverKind;
use quatbeam::math::Vec3;
use quatbeam::model::{BeamModel, NodeRef};
use quatbeam::newton::NextStart;
use quatbeam::scenes;
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings, StateError, StepStats, TangentUpdate};
use quatbeam::state::{BeamState, DecodeError, InvalidState, Snapshot, FORMAT};

fn s1(scheme: Scheme) -> (Simulation, usize) {
    s1_with(SolverSettings { scheme, ..Default::default() })
}

fn s1_with(settings: SolverSettings) -> (Simulation, usize) {
    let mut spec = scenes::s1(2, 2, NodePlacement::Equispaced);
    spec.gravity = [0.0, 0.0, -1.0];
    let model = BeamModel::build(&spec).unwrap();
    let elbow = model.node(NodeRef::SegmentEnd(0)).unwrap();
    let mut sim = Simulation::new(model, settings).unwrap();
    let id = sim.add_point_load(elbow, true);
    sim.set_load(id, Vec3::new(0.0, 0.0, 20.0), Vec3::new(1.0, 0.0, 0.0));
    sim.set_load_rate(id, Vec3::new(0.0, 5.0, -10.0), Vec3::zeros());
    (sim, id)
}

fn bytes(s: &Snapshot) -> Vec<u8> {
    let mut out = Vec::new();
    s.encode(&mut out);
    out
}

#[test]
fn encoded_snapshot_continues_bit_for_bit() {
    // h = 0.01: S1's steps' kept increments contract well and the next one inherits the
    // factorisation under PerStep too (docs/theory.md (6.5g)); at h = 0.25 a step hands it to
    // the next one's first increment (6.5f) or the next one starts fresh
    for (scheme, tangent, h) in [
        (Scheme::Midpoint, TangentUpdate::PerStep, 0.25),
        (Scheme::BetaGamma { beta: 0.6, gamma: 0.55 }, TangentUpdate::PerStep, 0.25),
        (Scheme::Midpoint, TangentUpdate::PerStep, 0.01),
        (Scheme::Midpoint, TangentUpdate::AcrossSteps, 0.25),
        (Scheme::BetaGamma { beta: 0.6, gamma: 0.55 }, TangentUpdate::AcrossSteps, 0.25),
    ] {
        let settings = SolverSettings { scheme, tangent, ..Default::default() };
        let (mut sim, _) = s1_with(settings);
        sim.advance(4.0 * h, h).unwrap();
        if tangent == TangentUpdate::AcrossSteps {
            assert!(sim.snapshot().tangent.is_some());
        }
        if h < 0.25 {
            let next = sim.snapshot().tangent.map(|t| t.next);
            assert_eq!(next, Some(NextStart::Inherit), "the next step of S1 at h = {h} does not inherit");
        }
        let saved = bytes(&sim.snapshot());
        let (mut other, _) = s1_with(settings);
        other.restore(&Snapshot::decode(&saved).unwrap()).unwrap();
        assert_eq!(bytes(&other.snapshot()), saved);
        for _ in 0..4 {
            let s = sim.advance(h, h).unwrap();
            assert_eq!(other.advance(h, h).unwrap(), s, "{scheme:?} h = {h}");
            assert_eq!(bytes(&other.snapshot()), bytes(&sim.snapshot()), "{scheme:?} h = {h}");
        }
        // the beam state alone round-trips too
        let mut state = Vec::new();
        sim.state().encode(&mut state);
        assert_eq!(&BeamState::decode(&state).unwrap(), sim.state());
    }
}

#[test]
fn foreign_or_damaged_checkpoints_are_refused() {
    let (mut sim, _) = s1(Scheme::Midpoint);
    sim.advance(0.5, 0.25).unwrap();
    let saved = bytes(&sim.snapshot());
    let truncated = Snapshot::decode(&saved[..saved.len() - 9]);
    assert!(matches!(truncated, Err(DecodeError::Length { .. })), "{truncated:?}");
    let mut garbled = saved.clone();
    garbled[40] ^= 0x01;
    assert_eq!(Snapshot::decode(&garbled), Err(DecodeError::Checksum));
    // a snapshot of another model decodes, but does not fit
    let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).unwrap();
    let mut s3 = Simulation::new(model, SolverSettings::default()).unwrap();
    let err = s3.restore(&Snapshot::decode(&saved).unwrap()).unwrap_err();
    assert!(matches!(err, StateError::Count { what: "nodes", .. }), "{err:?}");
    println!("{err}");
}

/// S3, the default scene (8 elements of order 2, h = 1 ms), and S1 (h = 10 ms, where most steps
/// inherit the factorisation), with every linear solver: a restored run continues bit for bit,
/// through steps that inherit the factorisation from before the snapshot. The same snapshot
/// without its kept tangent continues only within the Newton tolerance (the next step
/// refactorises): what the snapshot's tangent is there for.
#[test]
fn restored_runs_inherit_the_kept_factorisation_bit_for_bit() {
    let s3 = |kind| {
        let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).unwrap();
        let tip = model.last_node();
        let mut sim = Simulation::new(
            model,
            SolverSettings { linear_solver: kind, tangent: TangentUpdate::AcrossSteps, ..Default::default() },
        )
        .unwrap();
        let id = sim.add_point_load(tip, false);
        sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
        (sim, tip)
    };
    // S1 (4 elements of order 2 per leg) under a constant elbow force
    let s1 = |kind| {
        let model = BeamModel::build(&scenes::s1(4, 2, NodePlacement::Equispaced)).unwrap();
        let (tip, elbow) = (model.last_node(), model.node(NodeRef::SegmentEnd(0)).unwrap());
        let mut sim = Simulation::new(
            model,
            SolverSettings { linear_solver: kind, tangent: TangentUpdate::AcrossSteps, ..Default::default() },
        )
        .unwrap();
        let id = sim.add_point_load(elbow, false);
        sim.set_load(id, Vec3::new(0.0, 0.0, 20.0), Vec3::zeros());
        (sim, tip)
    };
    for (scene, h, build) in [("S3", 1e-3, &s3 as &dyn Fn(LinearSolverKind) -> (Simulation, usize)), ("S1", 1e-2, &s1)] {
        for kind in [LinearSolverKind::Auto, LinearSolverKind::Banded, LinearSolverKind::SparseLu] {
            let (mut sim, tip) = build(kind);
            // (S1: the 12th step's kept increments contracted well, so the 13th inherits)
            sim.advance(12.0 * h, h).unwrap();
            let snapshot = sim.snapshot();
            assert!(snapshot.tangent.is_some(), "{scene} {kind:?}: no kept tangent");
            let saved = bytes(&snapshot);
            let (mut restored, _) = build(kind);
            restored.restore(&Snapshot::decode(&saved).unwrap()).unwrap();
            let (mut dropped, _) = build(kind);
            dropped.restore(&Snapshot { tangent: None, ..snapshot.clone() }).unwrap();
            let (mut total, mut total_dropped) = (StepStats::default(), StepStats::default());
            for k in 0..20 {
                let s = sim.advance(h, h).unwrap();
                if scene == "S1" && k == 0 {
                    assert_eq!(s.factorisations, 0, "{kind:?}: the first step did not inherit the factorisation");
                }
                assert_eq!(restored.advance(h, h).unwrap(), s, "{scene} {kind:?}");
                assert_eq!(bytes(&restored.snapshot()), bytes(&sim.snapshot()), "{scene} {kind:?}");
                total.steps += s.steps;
                total.factorisations += s.factorisations;
                total.iterations += s.iterations;
                total_dropped.factorisations += dropped.advance(h, h).unwrap().factorisations;
            }
            let (a, b) = (sim.node_position(tip), dropped.node_position(tip));
            let off = (a - b).norm() / a.norm();
            println!("{scene} {kind:?}: {total:?}; without the kept tangent {total_dropped:?}, tip {off:.2e} relative off");
            if scene == "S1" {
                // steps inherited the factorisation: fewer factorisations than steps
                assert!(total.factorisations < total.steps, "{scene} {kind:?}: {total:?}");
                assert_ne!(bytes(&dropped.snapshot()), bytes(&sim.snapshot()), "{kind:?}: the kept tangent made no difference");
            }
            assert!(off < 1e-9, "{scene} {kind:?}: {off:e}");
        }
    }
}

/// A failed step (here: a load step that Newton does not reach, with no halving allowed) leaves
/// the kept factorisation as it was, though Newton factorised others while it tried: the run
/// then continues bit for bit like a restore of the state before the failure (S1 of
/// `restored_runs_inherit_the_kept_factorisation_bit_for_bit`, whose 13th step inherits).
#[test]
fn a_failed_step_keeps_the_kept_factorisation() {
    let model = BeamModel::build(&scenes::s1(4, 2, NodePlacement::Equispaced)).unwrap();
    let elbow = model.node(NodeRef::SegmentEnd(0)).unwrap();
    let settings = SolverSettings { max_halvings: 0, tangent: TangentUpdate::AcrossSteps, ..Default::default() };
    let mut sim = Simulation::new(model, settings).unwrap();
    let id = sim.add_point_load(elbow, false);
    let load = Vec3::new(0.0, 0.0, 20.0);
    sim.set_load(id, load, Vec3::zeros());
    sim.advance(0.12, 1e-2).unwrap();
    let before = sim.snapshot();
    assert!(before.tangent.is_some());
    let mut other = sim.clone();
    other.restore(&before).unwrap();
    // a force step far beyond S1's: Newton does not reach it
    sim.set_load(id, Vec3::new(0.0, 3e7, -8e7), Vec3::zeros());
    let err = sim.advance(1e-2, 1e-2).unwrap_err();
    println!("{err}");
    let after = sim.snapshot();
    assert_eq!(after.state, before.state);
    assert_eq!(after.tangent, before.tangent, "the failed step changed the kept tangent");
    sim.set_load(id, load, Vec3::zeros());
    other.set_load(id, load, Vec3::zeros());
    for k in 0..5 {
        let s = sim.advance(1e-2, 1e-2).unwrap();
        if k == 0 {
            assert_eq!(s.factorisations, 0, "the step after the failure did not inherit the factorisation");
        }
        assert_eq!(s, other.advance(1e-2, 1e-2).unwrap());
        assert_eq!(bytes(&sim.snapshot()), bytes(&other.snapshot()));
    }
}

/// The kept tangent is in the snapshot only where the next step uses it: across steps always;
/// under the per-step modified Newton after a step whose kept increments contracted well, which
/// the next step inherits (docs/theory.md (6.5g)), and after a rough or slow step (6.5f); never
/// under exact Newton. S1's smooth ramp at h = 0.01 inherits; at h = 0.5 its steps' kept
/// increments contract by more than 0.1 (neither rough nor slow) and the next step starts fresh.
/// S3 (the default scene, a force step on a steel rod) is rough at every step.
#[test]
fn only_runs_that_keep_tangents_carry_one() {
    for (tangent, h, carried) in [
        (TangentUpdate::AcrossSteps, 0.01, true),
        (TangentUpdate::PerStep, 0.01, true),
        (TangentUpdate::PerStep, 0.5, false),
        (TangentUpdate::EveryIteration, 0.01, false),
    ] {
        let (mut sim, _) = s1_with(SolverSettings { tangent, ..Default::default() });
        sim.advance(10.0 * h, h).unwrap();
        assert_eq!(sim.snapshot().tangent.is_some(), carried, "{tangent:?} h = {h}");
    }
    for (tangent, carried) in [(TangentUpdate::PerStep, true), (TangentUpdate::EveryIteration, false)] {
        let (mut sim, _) = s3_with(SolverSettings { tangent, ..Default::default() });
        sim.advance(0.02, 1e-3).unwrap();
        assert_eq!(sim.snapshot().tangent.is_some(), carried, "S3 {tangent:?}");
    }
}

fn s3_with(settings: SolverSettings) -> (Simulation, usize) {
    let model = BeamModel::build(&scenes::s3(8, 2, NodePlacement::Equispaced)).unwrap();
    let tip = model.last_node();
    let mut sim = Simulation::new(model, settings).unwrap();
    let id = sim.add_point_load(tip, false);
    sim.set_load(id, Vec3::from(scenes::S3_FORCE), Vec3::zeros());
    (sim, id)
}

/// After a rough step the next one solves its first increment with the factorisation the rough
/// step ended with and factorises only where that increment lands (docs/theory.md (6.5f)): one
/// factorisation per step on S3 where a fresh start needs two. A snapshot carries that
/// factorisation, so a restored run takes the same steps bit for bit.
#[test]
fn a_rough_step_hands_its_factorisation_to_the_next() {
    let (mut sim, _) = s3_with(SolverSettings::default());
    sim.advance(0.02, 1e-3).unwrap();
    // a state after a rough step (most of S3's are)
    for _ in 0..20 {
        if sim.snapshot().tangent.is_some() {
            break;
        }
        sim.advance(1e-3, 1e-3).unwrap();
    }
    assert!(sim.snapshot().tangent.is_some(), "no rough step in 40 steps of S3");
    let saved = bytes(&sim.snapshot());
    let without = bytes(&Snapshot { tangent: None, ..sim.snapshot() });
    println!("snapshot {} bytes, {} without the kept factorisation", saved.len(), without.len());
    let (mut other, _) = s3_with(SolverSettings::default());
    other.restore(&Snapshot::decode(&saved).unwrap()).unwrap();
    let (mut from_kept, mut total) = (0, 0);
    for _ in 0..40 {
        let s = sim.advance(1e-3, 1e-3).unwrap();
        assert_eq!(s, other.advance(1e-3, 1e-3).unwrap());
        assert_eq!(bytes(&sim.snapshot()), bytes(&other.snapshot()));
        from_kept += usize::from(s.factorisations == 1);
        total += s.factorisations;
    }
    println!("{from_kept} of 40 steps with one factorisation, {total} in all");
    // measured: 20 of 40 steps (t = 0.02 to 0.06 s) with one factorisation, 61 in all; a fresh
    // start at every step: 80 (two at nearly every step)
    assert!(from_kept >= 15 && total <= 68, "{from_kept} steps with one factorisation, {total} in all");
    // an exact-Newton run of the same snapshot is refused nothing: it ignores the kept factorisation
    let (mut exact, _) = s3_with(SolverSettings { tangent: TangentUpdate::EveryIteration, ..Default::default() });
    exact.restore(&Snapshot::decode(&saved).unwrap()).unwrap();
    exact.advance(1e-3, 1e-3).unwrap();
}

/// A checkpoint of an earlier format (2: without the kept tangent) is refused by its format
/// number, before anything of it is read.
#[test]
fn checkpoints_of_an_earlier_format_are_refused() {
    let (mut sim, _) = s1(Scheme::Midpoint);
    sim.advance(0.5, 0.25).unwrap();
    let mut old = bytes(&sim.snapshot());
    old[8..12].copy_from_slice(&2u32.to_le_bytes());
    assert_eq!(Snapshot::decode(&old), Err(DecodeError::Format { found: 2, supported: FORMAT }));
    println!("{}", Snapshot::decode(&old).unwrap_err());
}

/// The velocity history Newton's start extrapolates (docs/theory.md (6.1b)) is checked like the
/// rest of a decoded snapshot: steps that are not consecutive or values that are not finite are
/// refused; an in-memory snapshot with such a history restores without it (the start falls back
/// to the last step's means) and its run goes on.
#[test]
fn a_snapshots_velocity_history_is_checked() {
    let (mut sim, _) = s1(Scheme::Midpoint);
    let (fresh, _) = s1(Scheme::Midpoint);
    sim.advance(0.5, 0.1).unwrap();
    let good = sim.snapshot();
    assert_eq!(good.means.steps.len(), 3);
    assert_eq!(good.check(&fresh.snapshot()), Ok(()));
    let mut gap = good.clone();
    gap.means.steps[1].t0 += 0.05;
    let err = gap.check(&fresh.snapshot()).unwrap_err();
    assert!(matches!(err, InvalidState::Shape { what: "velocity history entries", index: 1 }), "{err:?}");
    println!("{err}");
    let mut nan = good.clone();
    nan.means.steps[2].u[7] = f64::NAN;
    assert!(matches!(nan.check(&fresh.snapshot()), Err(InvalidState::NotFinite { what: "velocity history entry", index: 2 })));
    let (mut restored, _) = s1(Scheme::Midpoint);
    restored.restore(&gap).unwrap();
    assert!(restored.snapshot().means.steps.is_empty());
    restored.advance(0.5, 0.1).unwrap();
}

/// A factorisation kept from an earlier step follows the frames of the nodes it was made in
/// (docs/theory.md (6.5h)). Oracle: objectivity. S2's free beam in flight (no load after
/// t = 5, h = 0.1: Courant number 6, every node's frame followed), under `AcrossSteps` (chains
/// of steps on one factorisation), carries a kept tangent in its snapshot; the same snapshot with
/// a rigid rotation Q (2.3 rad) superposed on the state (positions, frames, velocities, the
/// velocity history) while the tangent's matrix and frames stay as they were made must continue
/// as the rotated copy of the original: the same Newton iterations and factorisations at every
/// step, positions rotated to round-off (measured: 9 of the 12 steps on the kept factorisation
/// alone, 10 to 21 iterations each). Without the turn (the matrix of the unrotated frames applied
/// in the rotated ones) the counts part at the first step (8 iterations against 7). The same with
/// the middle node clamped, whose free dofs Newton gathers instead of solving in place. Over longer
/// runs the counts of the two part where a chain of some 20 kept iterations meets its stopping
/// test within round-off (step 17 here).
#[test]
fn a_kept_factorisation_follows_the_frames_of_its_nodes() {
    // free (the free nodes consecutive: the increment solved in place) and with its middle node
    // clamped (the free dofs gathered around it)
    for clamp in [None, Some(3)] {
        kept_factorisation_follows_the_frames(clamp);
    }
}

fn kept_factorisation_follows_the_frames(clamp: Option<usize>) {
    use quatbeam::math::{quat_exp, rot};
    use quatbeam::model::SupportKind;
    let h = 0.1;
    let mut spec = scenes::s2(2, 3, NodePlacement::Equispaced, false);
    spec.discretisation.quadrature_points = Some(4);
    if let Some(c) = clamp {
        spec.supports = vec![(NodeRef::Index(c), SupportKind::Clamped)];
    }
    let model = BeamModel::build(&spec).unwrap();
    let settings =
        SolverSettings { consistent_initial_acceleration: false, tangent: TangentUpdate::AcrossSteps, ..Default::default() };
    let mut sim = Simulation::new(model.clone(), settings).unwrap();
    let id = sim.add_point_load(0, false);
    let mut k = 0;
    // through the loads (to t = 5) and on until a step hands its factorisation on
    loop {
        let [force, moment, force_rate, moment_rate] = scenes::s2_load_over(k as f64 * h, h);
        sim.set_load(id, force, moment);
        sim.set_load_rate(id, force_rate, moment_rate);
        sim.advance(h, h).unwrap();
        k += 1;
        if sim.time() > 5.5 && sim.snapshot().tangent.as_ref().is_some_and(|t| t.next != NextStart::Fresh) {
            break;
        }
        assert!(k < 200, "no step of S2 in flight handed its factorisation on");
    }
    let snap = sim.snapshot();
    let q = quat_exp(&Vec3::new(1.1, -1.7, 1.0));
    let r = rot(&q);
    let mut turned = snap.clone();
    for n in &mut turned.state.nodes {
        (n.r, n.q, n.v, n.a) = (r * n.r, q * n.q, r * n.v, r * n.a);
    }
    for p in &mut turned.state.points {
        (p.q, p.dr) = (q * p.q, r * p.dr);
    }
    for st in &mut turned.means.steps {
        for u in st.u.chunks_exact_mut(6) {
            let v = r * Vec3::new(u[0], u[1], u[2]);
            u[..3].copy_from_slice(v.as_slice());
        }
    }
    for l in &mut turned.loads.point {
        assert!(l.force == Vec3::zeros() && l.moment == Vec3::zeros() && l.force_rate == Vec3::zeros());
    }
    let t = turned.tangent.as_ref().unwrap();
    assert_eq!(t.frames, snap.tangent.as_ref().unwrap().frames, "the tangent keeps the frames it was made in");
    let mut other = Simulation::new(model, settings).unwrap();
    other.add_point_load(0, false);
    other.restore(&turned).unwrap();
    let (mut kept_steps, scale) = (0, sim.model().total_length());
    for step in 0..12 {
        let (a, b) = (sim.advance(h, h).unwrap(), other.advance(h, h).unwrap());
        assert_eq!((a.iterations, a.factorisations), (b.iterations, b.factorisations), "clamped {clamp:?}, step {step}");
        kept_steps += usize::from(a.factorisations == 0);
        for i in 0..sim.model().node_count() {
            let d = (r * sim.node_position(i) - other.node_position(i)).norm() / scale;
            assert!(d < 1e-11, "clamped {clamp:?}, step {step}, node {i}: {d:e}");
        }
    }
    println!(
        "S2 in flight (clamped {clamp:?}), 12 steps after t = {:.1}: {kept_steps} from the kept factorisation alone",
        snap.state.time
    );
    assert!(kept_steps >= 5, "{kept_steps}");
}
