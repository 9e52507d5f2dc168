//! The scene runtime: a scene's checked [`Setup`] in time, with a typed API and nothing of
//! FMI. Build it from the set-up, set each port's load or drive input with its slope, advance
//! to a time (dynamics with internal steps of at most `maxStep`, or static equilibrium, as the
//! set-up says), read a [`Probe`], ask for the last advance's statistics, snapshot and restore.
//! The FMI front ends (`crate::fmi`) sit on top; library users can drive a scene the same way.
//!
//! ```
//! use quatbeam::runtime::{setup, Running};
//! use quatbeam::scene::interface::{Interface, Probe};
//! use quatbeam::scene::Quantity;
//! let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/cantilever.xml")).unwrap();
//! let iface = Interface::from_scene_text(&text).unwrap();
//! let s = setup(&iface.scene, &|p| iface.scene.params[p].start).unwrap();
//! let mut run = Running::build(&s, 0.0).unwrap();
//! let tip = iface.scene.port("tip").unwrap();
//! let z = quatbeam::math::Vec3::new(0.0, 0.0, -80.0);
//! run.set_load(tip, z, quatbeam::math::Vec3::zeros(), quatbeam::math::Vec3::zeros(), quatbeam::math::Vec3::zeros());
//! run.initialize().unwrap();
//! run.advance_to(1e-3).unwrap();
//! let w = run.read(Probe::Port { port: tip, quantity: Quantity::Position, component: 2 }).unwrap();
//! assert!(w < 0.0);
//! ```

mod material;
mod setup;

pub use setup::{setup, ModelSize, Must, ParamError, Setup, MEMORY_BUDGET};

use crate::indicator::spatial_estimate;
use crate::loads::{LineLoadError, Wrench};
use crate::math::{rot, Vec3};
use crate::model::{BeamModel, ModelError};
use crate::scene::interface::Probe;
use crate::scene::{Global, Quantity, StationQuantity};
use crate::simulation::{AdvanceError, Simulation, Snapshot, StateError, StepError, StepStats};
use crate::station::{self, locate, Place, StationError, StationPoint};
use std::fmt;

/// Why a set-up cannot be built into a running simulation.
#[derive(Clone, Debug, PartialEq)]
pub enum BuildError {
    /// The beam model (geometry, discretisation, supports) is refused.
    Model(ModelError),
    /// The solver cannot be set up for the model.
    Solver(StepError),
    /// An output station names no point of the beam.
    Station(StationError),
    /// A line load cannot be placed on the beam.
    LineLoad(LineLoadError),
    /// A point of the scene's `<shape>` is not on the beam.
    Shape(StationError),
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildError::Model(e) => write!(f, "the beam model cannot be built: {e}"),
            BuildError::Solver(e) => write!(f, "the solver cannot be set up: {e}"),
            BuildError::Station(e) => write!(f, "an output station cannot be placed: {e}"),
            BuildError::LineLoad(e) => write!(f, "a line load cannot be placed: {e}"),
            BuildError::Shape(e) => write!(f, "the shape outputs cannot be placed: {e}"),
        }
    }
}

impl std::error::Error for BuildError {}

impl From<ModelError> for BuildError {
    fn from(e: ModelError) -> BuildError {
        BuildError::Model(e)
    }
}

/// Why the initial state cannot be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum InitError {
    /// Static: no equilibrium under the initial inputs.
    Static(AdvanceError),
    /// Dynamic: no consistent initial acceleration.
    Dynamic(StepError),
}

impl fmt::Display for InitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InitError::Static(e) => write!(f, "static equilibrium under the initial inputs not found: {e}"),
            InitError::Dynamic(e) => write!(f, "the initial state cannot be computed (consistent initial acceleration): {e}"),
        }
    }
}

impl std::error::Error for InitError {}

/// Why [`Running::advance_to`] did not reach its target.
#[derive(Clone, Debug, PartialEq)]
pub enum AdvanceToError {
    /// The advance would need more than `limit` internal steps of at most maxStep (the
    /// core's `SolverSettings::max_steps_per_call`, 100,000 by default: about 9 s of work on
    /// the default cantilever; docs/reliability.md, "Parameter bounds"): refused by the core
    /// before any work, the state is unchanged.
    TooManySteps { time: f64, duration: f64, max_step: f64, limit: usize },
    /// A step failed: the state is that of the last completed internal step.
    Failed(AdvanceError),
}

impl AdvanceToError {
    /// The time of the state the advance left.
    pub fn last_successful_time(&self) -> Option<f64> {
        match self {
            AdvanceToError::TooManySteps { .. } => None,
            AdvanceToError::Failed(e) => Some(e.last_successful_time),
        }
    }
}

impl fmt::Display for AdvanceToError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AdvanceToError::TooManySteps { time, duration, max_step, limit } => write!(
                f,
                "the step from t = {time} of {duration} s would take {:.0} internal steps of maxStep = {max_step} s; the limit is {limit} per step: raise maxStep to at least {} s or take shorter communication steps (nothing was done)",
                (duration / max_step).ceil(),
                crate::scene::interface::number(duration / *limit as f64),
            ),
            AdvanceToError::Failed(e) => e.error.fmt(f),
        }
    }
}

impl std::error::Error for AdvanceToError {}

impl From<AdvanceError> for AdvanceToError {
    fn from(e: AdvanceError) -> AdvanceToError {
        AdvanceToError::Failed(e)
    }
}

/// A probe that has no value in this scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReadError {
    /// A reaction asked of a node without support (the port index).
    NotSupported(usize),
}

/// Newton iterations, internal steps and halvings of the last advance (0 after set-up).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    pub iterations: i32,
    pub steps: i32,
    pub halvings: i32,
}

/// A built model in time: the simulation, the node of every port, the load of every loaded
/// port, how it advances (static or dynamic, maxStep, load steps) and what the last advance
/// did.
#[derive(Clone)]
pub struct Running {
    sim: Simulation,
    nodes: Vec<usize>,
    /// Every output station, resolved into its element once.
    stations: Vec<StationPoint>,
    load_ids: Vec<Option<usize>>,
    /// Per line load: its id in the simulation and the stations' values and rates as last set.
    line_loads: Vec<(usize, Vec<Wrench>, Vec<Wrench>)>,
    static_mode: bool,
    load_steps: usize,
    /// Largest internal step (None: one internal step per advance).
    max_step: Option<f64>,
    counts: Counts,
    /// The points of the scene's `<shape>`, located once (equally spaced in reference arc
    /// length from the start), read when asked.
    shape: Vec<StationPoint>,
}

impl Running {
    /// Builds model and simulation from a checked set-up, starting at `t0`.
    pub fn build(setup: &Setup, t0: f64) -> Result<Running, BuildError> {
        let model = BeamModel::build(&setup.spec)?;
        let nodes = setup.ports.iter().map(|n| model.node(*n)).collect::<Result<Vec<_>, _>>()?;
        let stations =
            setup.stations.iter().map(|p| locate(&model, *p)).collect::<Result<Vec<_>, _>>().map_err(BuildError::Station)?;
        let mut sim = Simulation::new(model, setup.settings).map_err(BuildError::Solver)?;
        sim.set_time(t0);
        let load_ids: Vec<Option<usize>> =
            setup.loads.iter().zip(&nodes).map(|(l, &node)| l.map(|follower| sim.add_point_load(node, follower))).collect();
        if let Some((v, w, about)) = setup.initial {
            sim.set_rigid_velocity(v, w, about);
        }
        let zero = Wrench { force: Vec3::zeros(), moment: Vec3::zeros() };
        let line_loads = setup
            .line_loads
            .iter()
            .map(|(at, follower)| {
                let id = sim.add_line_load(None, at, *follower).map_err(BuildError::LineLoad)?;
                Ok((id, vec![zero; at.len()], vec![zero; at.len()]))
            })
            .collect::<Result<Vec<_>, BuildError>>()?;
        let shape = match setup.shape_points {
            None => Vec::new(),
            Some(n) => {
                let length = sim.model().total_length();
                (0..n)
                    .map(|i| station::locate(sim.model(), Place::ArcLength(length * i as f64 / (n - 1).max(1) as f64)))
                    .collect::<Result<_, _>>()
                    .map_err(BuildError::Shape)?
            }
        };
        // scheduled loads and drives (the scene's <schedule>s): added to the inputs
        for (pi, profile) in setup.schedules.iter().enumerate().filter(|(_, p)| p.is_some()) {
            match load_ids[pi] {
                Some(id) => sim.set_load_profile(id, profile.clone()),
                None => sim.set_drive_profile(nodes[pi], profile.clone()),
            }
        }
        Ok(Running {
            sim,
            nodes,
            stations,
            load_ids,
            line_loads,
            static_mode: setup.static_mode,
            load_steps: setup.load_steps,
            max_step: setup.max_step,
            counts: Counts::default(),
            shape,
        })
    }

    /// The simulation (read only: time, state, diagnostics).
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// Takes the tunable part of a new set-up of the same scene (maxStep), from the next
    /// advance on.
    pub fn retune(&mut self, setup: &Setup) {
        self.max_step = setup.max_step;
    }

    /// Sets the load input of `port` (force, moment at the current time, and their slopes for
    /// the next advance). A port without a load ignores it.
    pub fn set_load(&mut self, port: usize, force: Vec3, moment: Vec3, force_rate: Vec3, moment_rate: Vec3) {
        if let Some(Some(id)) = self.load_ids.get(port) {
            self.sim.set_load(*id, force, moment);
            self.sim.set_load_rate(*id, force_rate, moment_rate);
        }
    }

    /// Sets the line load input at `station` of line load `load` (line force and moment per
    /// length at the current time, and their slopes for the next advance); the other
    /// stations keep their values.
    pub fn set_line_load(&mut self, load: usize, station: usize, force: Vec3, moment: Vec3, force_rate: Vec3, moment_rate: Vec3) {
        let Some((id, values, rates)) = self.line_loads.get_mut(load) else { return };
        if station >= values.len() {
            return;
        }
        values[station] = Wrench { force, moment };
        rates[station] = Wrench { force: force_rate, moment: moment_rate };
        self.sim.set_line_load(*id, values);
        self.sim.set_line_load_rate(*id, rates);
    }

    /// Sets the drive input of the driven support at `port` (velocity, angular velocity at
    /// the current time, and their slopes for the next advance).
    pub fn set_drive(&mut self, port: usize, velocity: Vec3, angular_velocity: Vec3, velocity_rate: Vec3, angular_rate: Vec3) {
        self.sim.set_drive(self.nodes[port], velocity, angular_velocity, velocity_rate, angular_rate);
    }

    /// The consistent initial state under the current inputs: static equilibrium (in
    /// `loadSteps` increments) or the consistent initial acceleration.
    pub fn initialize(&mut self) -> Result<(), InitError> {
        if self.static_mode {
            // Static mode: the state at t0 is the equilibrium under the inputs at t0.
            self.sim.solve_static(0.0, self.load_steps).map(|_| ()).map_err(InitError::Static)
        } else {
            self.sim.initialize().map_err(InitError::Dynamic)
        }
    }

    /// Forgets the statistics of the last advance.
    pub fn reset_counts(&mut self) {
        self.counts = Counts::default();
    }

    /// Advances to `target` (exactly): static equilibrium under the inputs at `target`, or
    /// dynamics in internal steps of at most maxStep (and of at most the duration: a maxStep
    /// far above it does not make the advance negligible). An advance that would need more
    /// than the core's `max_steps_per_call` is refused before any work
    /// ([`AdvanceToError::TooManySteps`]); on a failed step the state is that of the last
    /// completed internal step ([`AdvanceError::last_successful_time`]).
    pub fn advance_to(&mut self, target: f64) -> Result<StepStats, AdvanceToError> {
        let duration = (target - self.sim.time()).max(0.0);
        let result = if self.static_mode {
            self.sim.solve_static(duration, self.load_steps)
        } else {
            // no maxStep in the scene: one internal step per advance
            let max_step = self.max_step.map_or(duration, |m| m.min(duration)).max(f64::MIN_POSITIVE);
            self.sim.advance(duration, max_step)
        };
        // refused before any work: the state and the counts of the last advance stay
        if let Err(AdvanceError { error: StepError::TooManySteps { duration, max_step, limit, .. }, .. }) = result {
            return Err(AdvanceToError::TooManySteps { time: self.sim.time(), duration, max_step, limit });
        }
        let count = |n: usize| i32::try_from(n).unwrap_or(i32::MAX);
        let stats = result.as_ref().copied().unwrap_or_default();
        self.counts =
            Counts { iterations: count(self.sim.last_iterations()), steps: count(stats.steps), halvings: count(stats.halvings) };
        Ok(result?)
    }

    /// The largest internal step of a dynamic advance (None: static mode, or one internal
    /// step per advance): where a front end may pause an advance (FMI 3 intermediate update).
    pub fn internal_step(&self) -> Option<f64> {
        if self.static_mode {
            None
        } else {
            self.max_step
        }
    }

    /// What the last advance did (0 after set-up and after [`Running::reset_counts`]).
    pub fn counts(&self) -> Counts {
        self.counts
    }

    /// Restores the counts saved with a snapshot.
    pub fn set_counts(&mut self, counts: Counts) {
        self.counts = counts;
    }

    /// The simulation state.
    pub fn snapshot(&self) -> Snapshot {
        self.sim.snapshot()
    }

    /// Restores a state of the same model.
    pub fn restore(&mut self, snapshot: &Snapshot) -> Result<(), StateError> {
        self.sim.restore(snapshot)
    }

    /// The value of an output. Whole-beam quantities are evaluated here, only when asked
    /// for: a scene without energy or momentum outputs never computes them.
    pub fn read(&self, probe: Probe) -> Result<f64, ReadError> {
        let sim = &self.sim;
        let kinematics = |node: usize, q: Quantity| -> Option<[f64; 4]> {
            let v3 = |v: Vec3| Some([v.x, v.y, v.z, 0.0]);
            match q {
                Quantity::Position => v3(sim.node_position(node)),
                Quantity::Velocity => v3(sim.node_velocity(node)),
                Quantity::Acceleration => v3(sim.node_acceleration(node)),
                Quantity::AngularVelocity => v3(sim.node_angular_velocity(node)),
                Quantity::AngularAcceleration => v3(sim.node_angular_acceleration(node)),
                Quantity::Orientation => {
                    let q = sim.node_orientation(node);
                    Some([q.w, q.i, q.j, q.k])
                }
                Quantity::Force => sim.support_reaction(node).and_then(|r| v3(r.force)),
                Quantity::Moment => sim.support_reaction(node).and_then(|r| v3(r.moment)),
            }
        };
        let counts = self.counts;
        Ok(match probe {
            Probe::Port { port, quantity, component } => {
                kinematics(self.nodes[port], quantity).ok_or(ReadError::NotSupported(port))?[component]
            }
            Probe::Relative { port, to, quantity, component } => {
                let (a, b) = (self.nodes[port], self.nodes[to]);
                let rb = rot(&sim.node_orientation(b)).transpose();
                let d = sim.node_position(a) - sim.node_position(b);
                let wb = sim.node_angular_velocity(b);
                let v = match quantity {
                    Quantity::Position => rb * d,
                    Quantity::Velocity => rb * (sim.node_velocity(a) - sim.node_velocity(b) - wb.cross(&d)),
                    Quantity::AngularVelocity => rb * (sim.node_angular_velocity(a) - wb),
                    _ => {
                        let q = sim.node_orientation(b).conjugate() * sim.node_orientation(a);
                        return Ok([q.w, q.i, q.j, q.k][component]);
                    }
                };
                v[component]
            }
            Probe::Station { station, quantity, component } => {
                let point = &self.stations[station];
                let (model, state) = (sim.model(), sim.state());
                let v = match quantity {
                    StationQuantity::Orientation => {
                        let q = point.kinematics(model, state).orientation;
                        return Ok([q.w, q.i, q.j, q.k][component]);
                    }
                    StationQuantity::Position => point.kinematics(model, state).position,
                    StationQuantity::Velocity => point.kinematics(model, state).velocity,
                    StationQuantity::AngularVelocity => point.kinematics(model, state).angular_velocity,
                    StationQuantity::Force => point.values(model, state).force,
                    StationQuantity::Moment => point.values(model, state).moment,
                    StationQuantity::LocalForce => point.values(model, state).force_local,
                    StationQuantity::LocalMoment => point.values(model, state).moment_local,
                };
                v[component]
            }
            Probe::Shape { point, quantity, component, .. } => {
                let at = &self.shape[point];
                match quantity {
                    Quantity::Position => at.kinematics(sim.model(), sim.state()).position[component],
                    Quantity::Force => at.values(sim.model(), sim.state()).force[component],
                    Quantity::Moment => at.values(sim.model(), sim.state()).moment[component],
                    _ => {
                        let q = at.kinematics(sim.model(), sim.state()).orientation;
                        [q.w, q.i, q.j, q.k][component]
                    }
                }
            }
            Probe::Global { output, component } => match output {
                Global::KineticEnergy => sim.kinetic_energy(),
                Global::StrainEnergy => sim.strain_energy(),
                Global::TotalEnergy => sim.kinetic_energy() + sim.strain_energy(),
                Global::LinearMomentum => sim.linear_momentum()[component],
                Global::AngularMomentum => sim.angular_momentum()[component],
                Global::Iterations => f64::from(counts.iterations),
                Global::Steps => f64::from(counts.steps),
                Global::Halvings => f64::from(counts.halvings),
                Global::QuaternionNormError => sim.max_quaternion_norm_error(),
                Global::CompatibilityDrift => sim.compatibility_drift(),
                Global::ErrorEstimate => sim.last_error_estimate(),
                Global::AccumulatedErrorEstimate => sim.accumulated_error_estimate(),
                Global::StepSize => sim.last_step_size(),
                // the scene compiler refuses it on a beam without a free end
                Global::SpatialErrorEstimate => {
                    spatial_estimate(sim.model(), sim.state(), sim.loads(), sim.line_loads()).map_or(0.0, |s| s.estimate)
                }
            },
        })
    }
}

/// A freshly built [`Running`], keyed by what its set-up was made from (the caller's key, e.g.
/// the parameter values) and its start time: decoding a serialised FMU state restores a
/// snapshot into a clone of it instead of checking the parameters and building the model,
/// the simulation and its solver set-up again for every state of the same model. The clone
/// is what [`Running::build`] would return (it depends on nothing else), so the decoded state
/// is the same either way.
pub struct BuildCache<K> {
    last: Option<(K, u64, Running)>,
}

impl<K> Default for BuildCache<K> {
    fn default() -> Self {
        BuildCache { last: None }
    }
}

impl<K: PartialEq> BuildCache<K> {
    /// A clone of the cached build if `key` and `t0` are those it was made for, else
    /// `Running::build(setup()?, t0)` (then cached).
    pub fn build<E: From<BuildError>>(
        &mut self,
        key: K,
        t0: f64,
        setup: impl FnOnce() -> Result<Setup, E>,
    ) -> Result<Running, E> {
        self.fresh(key, t0, setup).cloned()
    }

    /// The cached build for `key` and `t0` (built and cached first if it is not the one
    /// cached), without cloning it: e.g. to check a snapshot against the model's shape.
    pub fn fresh<E: From<BuildError>>(
        &mut self,
        key: K,
        t0: f64,
        setup: impl FnOnce() -> Result<Setup, E>,
    ) -> Result<&Running, E> {
        let hit = matches!(&self.last, Some((k, t, _)) if *k == key && *t == t0.to_bits());
        let entry = match self.last.take() {
            Some(entry) if hit => entry,
            _ => (key, t0.to_bits(), Running::build(&setup()?, t0)?),
        };
        let (_, _, running) = self.last.insert(entry);
        Ok(running)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::interface::Interface;

    fn scene(name: &str) -> (Interface, Setup) {
        let path = format!("{}/scenes/{name}.xml", env!("CARGO_MANIFEST_DIR"));
        let iface = Interface::from_scene_text(&std::fs::read_to_string(path).unwrap()).unwrap();
        let s = setup(&iface.scene, &|p| iface.scene.params[p].start).unwrap();
        (iface, s)
    }

    /// The runtime makes the choice the set-up states: dynamics in steps of maxStep, or a
    /// static solve in loadSteps increments; the counts are those of the last advance.
    #[test]
    fn static_or_dynamic_as_the_setup_says() {
        let (iface, s) = scene("cantilever");
        let mut run = Running::build(&s, 0.0).unwrap();
        let tip = iface.scene.port("tip").unwrap();
        run.set_load(tip, Vec3::new(0.0, 0.0, -80.0), Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        run.initialize().unwrap();
        assert_eq!(run.counts(), Counts::default());
        let stats = run.advance_to(5e-3).unwrap();
        assert_eq!((stats.steps, run.counts().steps), (5, 5), "maxStep = 1e-3");
        assert!(run.counts().iterations > 0);
        let (_, s) = scene("bend-45");
        assert!(s.static_mode && s.load_steps == 5);
        let mut run = Running::build(&s, 0.0).unwrap();
        run.initialize().unwrap();
        let stats = run.advance_to(1.0).unwrap();
        assert!(stats.steps >= 5, "{stats:?}");
        assert_eq!(run.simulation().time(), 1.0);
    }

    /// `solver.spatialErrorEstimate` of a scene's `<outputs>` is the indicator of the running
    /// state (docs/theory.md (11.7)): round-off unloaded, and smaller on the finer mesh under the
    /// static tip force.
    #[test]
    fn spatial_error_estimate_is_read_from_the_state() {
        let path = format!("{}/scenes/bend-45.xml", env!("CARGO_MANIFEST_DIR"));
        let text =
            std::fs::read_to_string(path).unwrap().replacen("<outputs>energy", "<outputs>solver.spatialErrorEstimate energy", 1);
        let iface = Interface::from_scene_text(&text).unwrap();
        let probe = iface.variables.iter().find(|v| v.name == "solver.spatialErrorEstimate").unwrap().role;
        let estimate = |elements: i32| {
            let s = setup(&iface.scene, &|p| {
                if iface.scene.params[p].name.ends_with("elements") {
                    crate::scene::ParamValue::Integer(elements)
                } else {
                    iface.scene.params[p].start
                }
            })
            .unwrap();
            let mut run = Running::build(&s, 0.0).unwrap();
            run.initialize().unwrap();
            let crate::scene::interface::Role::Output(probe) = probe else { panic!("{probe:?}") };
            let before = run.read(probe).unwrap();
            run.advance_to(1.0).unwrap();
            (before, run.read(probe).unwrap())
        };
        let (zero, coarse) = estimate(2);
        let (_, fine) = estimate(8);
        assert!(zero < 1e-14, "unloaded: {zero:.1e}, round-off");
        assert!(coarse > 0.0 && fine < coarse, "{coarse:.2e} {fine:.2e}");
    }

    /// Time error control from the scene's `stepTolerance` and from a host tolerance: the steps
    /// are chosen by the controller (at most maxStep, landing on every communication point),
    /// the tip agrees with a fine fixed-step run to the tolerance's order, and the estimates are
    /// outputs. `stepTolerance = 0` is the fixed-step run, bit for bit.
    #[test]
    fn step_tolerance_and_host_tolerance_switch_error_control_on() {
        let path = format!("{}/scenes/cantilever.xml", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(path).unwrap();
        let with = |tol: &str| {
            let t = text.replacen("<solver ", &format!("<solver stepTolerance=\"{tol}\" "), 1);
            let iface = Interface::from_scene_text(&t).unwrap();
            let s = setup(&iface.scene, &|p| iface.scene.params[p].start).unwrap();
            (iface, s)
        };
        let run_to = |s: &Setup, tip: usize, end: f64, comm: f64| {
            // the smooth load of S3r (a step load excites modes of 1e5 Hz that the control
            // resolves: docs/accuracy.md)
            let f = Vec3::new(0.0, 30.0, -80.0);
            let mut run = Running::build(s, 0.0).unwrap();
            run.initialize().unwrap();
            let n = (end / comm).round() as usize;
            let mut steps = 0;
            for k in 1..=n {
                let t = (k - 1) as f64 * comm;
                let (a0, a1) = (crate::scenes::s3r_ramp(t).0, crate::scenes::s3r_ramp(t + comm).0);
                run.set_load(tip, f * a0, Vec3::zeros(), f * ((a1 - a0) / comm), Vec3::zeros());
                steps += run.advance_to(k as f64 * comm).unwrap().steps;
                assert_eq!(run.simulation().time(), k as f64 * comm);
            }
            (run, steps)
        };
        let (iface, fixed) = scene("cantilever");
        let tip = iface.scene.port("tip").unwrap();
        let node = |run: &Running| run.simulation().node_position(run.nodes[tip]);
        let (a, _) = run_to(&fixed, tip, 0.02, 1e-3);
        let (_, zero) = with("0");
        assert!(zero.settings.error_control.is_none());
        let (b, _) = run_to(&zero, tip, 0.02, 1e-3);
        assert_eq!(node(&a).map(f64::to_bits), node(&b).map(f64::to_bits));
        let (_, controlled) = with("1e-4");
        assert_eq!(controlled.settings.error_control.map(|e| e.tolerance), Some(1e-4));
        let mut fine = fixed.clone();
        fine.max_step = Some(1e-5);
        let (reference, _) = run_to(&fine, tip, 0.02, 1e-3);
        let (c, steps) = run_to(&controlled, tip, 0.02, 1e-3);
        let error = (node(&c) - node(&reference)).norm();
        let sim = c.simulation();
        assert!(sim.accumulated_error_estimate() > 0.0 && sim.last_error_estimate() > 0.0);
        assert!(sim.last_step_size() > 0.0 && sim.last_step_size() <= 1e-3);
        assert!(error < 1e-4 * 0.02 * 10.0, "error {error:.2e} in {steps} steps");
        // a host tolerance alone leaves the steps fixed (docs/accuracy.md) ...
        let mut held = fixed.clone();
        held.use_host_tolerance(Some(1e-3), Some(0.02));
        assert!(held.settings.error_control.is_none());
        // ... and replaces the scene's where that switched error control on: over the
        // experiment's duration
        let mut host = controlled.clone();
        host.use_host_tolerance(Some(1e-3), Some(0.02));
        let ec = host.settings.error_control.unwrap();
        assert_eq!((ec.tolerance, ec.time_scale), (1e-3, 0.02));
        let (h, _) = run_to(&host, tip, 0.02, 1e-3);
        assert!(h.simulation().accumulated_error_estimate() <= 1e-3 * 1.01);
    }

    /// Error control on a step load into the stiff rod (S3, tolerance 1e-4 on the default mesh,
    /// where the estimate resolves fast modes: docs/accuracy.md, "Limits") either completes the
    /// 20 communication steps or stops with words a user can act on; it never ends in an
    /// unexplained error.
    #[test]
    fn error_control_on_a_step_load_completes_or_says_why() {
        let (iface, mut s) = scene("cantilever");
        s.settings.error_control = Some(crate::simulation::ErrorControl { tolerance: 1e-4, time_scale: 1.0 });
        let tip = iface.scene.port("tip").unwrap();
        let mut run = Running::build(&s, 0.0).unwrap();
        run.set_load(tip, Vec3::new(0.0, 30.0, -80.0), Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        run.initialize().unwrap();
        let mut outcome = Ok(());
        for k in 1..=20 {
            if let Err(e) = run.advance_to(k as f64 * 1e-3) {
                outcome = Err(e);
                break;
            }
        }
        if let Err(e) = outcome {
            let words = e.to_string();
            assert!(words.contains("step tolerance") || words.contains("halving"), "{words}");
        }
    }

    /// The cantilever with `maxStep` set, loaded at its tip.
    fn loaded_cantilever(max_step: f64) -> (Running, Probe) {
        loaded_scene("cantilever", "maxStep", max_step)
    }

    /// A scene with one real parameter set, loaded at its tip.
    fn loaded_scene(scene: &str, name: &str, value: f64) -> (Running, Probe) {
        let path = format!("{}/scenes/{scene}.xml", env!("CARGO_MANIFEST_DIR"));
        let iface = Interface::from_scene_text(&std::fs::read_to_string(path).unwrap()).unwrap();
        let sc = &iface.scene;
        let k = sc.param(name).unwrap();
        let s = setup(sc, &|p| if p == k { crate::scene::ParamValue::Real(value) } else { sc.params[p].start }).unwrap();
        let tip = sc.port("tip").unwrap();
        let mut run = Running::build(&s, 0.0).unwrap();
        run.set_load(tip, Vec3::new(0.0, 0.0, -80.0), Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        run.initialize().unwrap();
        (run, Probe::Port { port: tip, quantity: Quantity::Position, component: 2 })
    }

    /// A maxStep far above the communication step is the communication step: the advance is
    /// not taken as negligible (issue 14: at 1e6 times the step the tip froze with 0 Newton
    /// iterations), and gives the same result as maxStep = the step.
    #[test]
    fn a_max_step_far_above_the_step_does_not_freeze_the_beam() {
        let (mut reference, z) = loaded_cantilever(1e-3);
        for max_step in [1e3, 1e6] {
            let (mut run, _) = loaded_cantilever(max_step);
            for k in 1..=3 {
                let t = f64::from(k) * 1e-3;
                let stats = run.advance_to(t).unwrap();
                if max_step == 1e3 {
                    reference.advance_to(t).unwrap();
                }
                assert_eq!(stats.steps, 1, "maxStep = {max_step}");
                assert!(run.counts().iterations > 0, "maxStep = {max_step}: no Newton iteration");
            }
            assert!(run.read(z).unwrap() < -1e-6, "maxStep = {max_step}: the tip did not move");
            assert_eq!(run.read(z).unwrap().to_bits(), reference.read(z).unwrap().to_bits(), "maxStep = {max_step}");
        }
    }

    /// An advance that would need more than 100,000 internal steps is refused
    /// before any work, with the numbers and what to change; the state is unchanged and a
    /// shorter advance then works.
    #[test]
    fn an_advance_of_too_many_internal_steps_is_refused() {
        let (mut run, z) = loaded_cantilever(1e-9);
        let before = run.snapshot();
        let t = std::time::Instant::now();
        let e = run.advance_to(1e-3).unwrap_err();
        assert!(t.elapsed().as_secs_f64() < 0.1);
        assert_eq!(e, AdvanceToError::TooManySteps { time: 0.0, duration: 1e-3, max_step: 1e-9, limit: 100_000 });
        assert_eq!(e.last_successful_time(), None);
        assert_eq!(
            e.to_string(),
            "the step from t = 0 of 0.001 s would take 1000000 internal steps of maxStep = 0.000000001 s; the limit is 100000 per \
             step: raise maxStep to at least 1e-8 s or take shorter communication steps (nothing was done)"
        );
        assert_eq!(run.snapshot(), before);
        let stats = run.advance_to(1e-5).unwrap();
        assert_eq!(stats.steps, 10_000);
        assert!(run.read(z).unwrap() < 0.0);
    }

    /// The tolerance's bounds work: at 1e-14 (the floor) and 0.1 (the ceiling) the loaded
    /// cantilever's steps converge.
    #[test]
    fn the_tolerance_bounds_converge() {
        for tolerance in [1e-14, 0.1] {
            let (mut run, z) = loaded_scene("cantilever", "tolerance", tolerance);
            for k in 1..=20 {
                run.advance_to(f64::from(k) * 1e-3).unwrap_or_else(|e| panic!("tolerance = {tolerance}: {e}"));
            }
            assert!(run.read(z).unwrap() < 0.0);
        }
    }

    /// A restored snapshot continues exactly as the original; a reaction asked of a free
    /// port is a typed error.
    #[test]
    fn snapshot_restore_and_probes() {
        let (iface, s) = scene("cantilever");
        let tip = iface.scene.port("tip").unwrap();
        let mut run = Running::build(&s, 0.0).unwrap();
        run.set_load(tip, Vec3::new(0.0, 0.0, -80.0), Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        run.initialize().unwrap();
        run.advance_to(1e-3).unwrap();
        let snap = run.snapshot();
        let mut copy = BuildCache::default().build((), 0.0, || Ok::<_, BuildError>(s.clone())).unwrap();
        copy.restore(&snap).unwrap();
        run.advance_to(2e-3).unwrap();
        copy.advance_to(2e-3).unwrap();
        let z = Probe::Port { port: tip, quantity: Quantity::Position, component: 2 };
        assert_eq!(run.read(z).unwrap().to_bits(), copy.read(z).unwrap().to_bits());
        let force = Probe::Port { port: tip, quantity: Quantity::Force, component: 2 };
        assert_eq!(run.read(force), Err(ReadError::NotSupported(tip)));
    }
}

#[cfg(test)]
mod memory {
    use super::*;
    use crate::scene::interface::Interface;

    /// A cantilever of `segments` segments of `elements` elements of `order`.
    pub(super) fn chain_scene(segments: usize, elements: usize, order: usize, quadrature: Option<usize>) -> String {
        let q = quadrature.map_or(String::new(), |q| format!(r#" quadraturePoints="{q}""#));
        let segs: String = (0..segments).map(|i| format!(r#"<segment name="s{i}" length="1" elements="{elements}"/>"#)).collect();
        format!(
            r#"<scene name="chain" startTime="0" stopTime="1" stepSize="0.001">
  <geometry axis="1 0 0">{segs}</geometry>
  <section EA="1.649336e7" GA2="5.6204e6" GA3="5.6204e6" GJ="79.2943" EI2="103.0835" EI3="103.0835"
           rhoA="0.616538" rhoJ1="7.70672e-6" rhoJ2="3.85336e-6" rhoJ3="3.85336e-6"/>
  <discretisation order="{order}"{q}/>
  <solver maxStep="0.001"/>
  <port name="root" at="start" support="clamped"/>
</scene>"#
        )
    }

    fn rss_bytes() -> usize {
        let s = std::fs::read_to_string("/proc/self/status").unwrap();
        let line = s.lines().find(|l| l.starts_with("VmRSS:")).unwrap();
        line.split_whitespace().nth(1).unwrap().parse::<usize>().unwrap() * 1024
    }

    /// Measured resident memory of a built, initialised scene that took one step, against
    /// the set-up's estimate. Run alone:
    /// `cargo test --release --lib runtime::memory -- --ignored --nocapture --test-threads=1`.
    #[test]
    #[ignore]
    fn measured_memory_against_the_estimate() {
        let cases = std::env::var("QUATBEAM_MEMORY_CASES").unwrap_or_else(|_| "1x1000x2".into());
        for case in cases.split_whitespace() {
            let n: Vec<usize> = case.split('x').map(|x| x.parse().unwrap()).collect();
            let (segments, elements, order) = (n[0], n[1], n[2]);
            let quadrature = n.get(3).copied();
            let iface = Interface::from_scene_text(&chain_scene(segments, elements, order, quadrature)).unwrap();
            let before = rss_bytes();
            let t = std::time::Instant::now();
            let s = setup(&iface.scene, &|p| iface.scene.params[p].start).unwrap();
            let mut run = Running::build(&s, 0.0).unwrap();
            run.initialize().unwrap();
            let built = t.elapsed().as_secs_f64();
            let t = std::time::Instant::now();
            run.advance_to(1e-3).unwrap();
            let step = t.elapsed().as_secs_f64();
            let used = rss_bytes().saturating_sub(before);
            let nodes = run.simulation().model().node_count();
            let points = run.simulation().model().points.len();
            println!(
                "{segments} x {elements} elements of order {order}: {nodes} nodes, measured {:.1} MiB ({:.0} B/node), {points} points, set-up {built:.2} s, one step {step:.3} s",
                used as f64 / 1048576.0,
                used as f64 / nodes as f64,
            );
            drop(run);
        }
    }
}
