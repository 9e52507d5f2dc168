//! The scene an instance runs: its interface (computed from the scene file at
//! fmi2Instantiate), the binding of every variable to a parameter, load, drive or probe, and
//! the running simulation.
//!
//! Nothing here is per process: each instance holds an [`Arc`] of its [`SceneInterface`]
//! (shared with its FMU states), so instances of different scenes live side by side in one
//! loaded library.

use super::instance::Value;
use super::variables::{DEFAULT_SCENE, GUID};
use crate::math::{rot, Vec3};
use crate::model::BeamModel;
use crate::scene::format::{Global, ParamValue, Quantity};
use crate::scene::interface::{Interface, Kind, Probe, Role, Variable};
use crate::scene::{setup, Setup};
use crate::simulation::Simulation;
use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;

/// Name of the scene file inside the FMU's `resources/`.
pub const SCENE_FILE: &str = "scene.xml";

/// A scene's interface at run time.
#[derive(Debug)]
pub struct SceneInterface {
    pub iface: Interface,
    by_ref: HashMap<(Kind, u32), usize>,
}

impl SceneInterface {
    pub fn new(iface: Interface) -> Arc<SceneInterface> {
        let by_ref = iface.variables.iter().enumerate().map(|(i, v)| ((v.kind, v.vr), i)).collect();
        Arc::new(SceneInterface { iface, by_ref })
    }

    /// The compiled-in default scene (`cantilever`).
    pub fn default_scene() -> Result<Arc<SceneInterface>, String> {
        Interface::from_scene_text(DEFAULT_SCENE).map(SceneInterface::new).map_err(|e| format!("the built-in scene: {e}"))
    }

    /// The scene of an FMU: `resources/scene.xml` if the host gave a resource location that
    /// holds one, else the built-in default scene. Its interface must hash to `guid`.
    pub fn load(resources: Option<&Path>, guid: &str) -> Result<Arc<SceneInterface>, String> {
        let file = resources.map(|r| r.join(SCENE_FILE)).filter(|f| f.is_file());
        let Some(file) = file else {
            if guid == GUID {
                return SceneInterface::default_scene();
            }
            let where_ = match resources {
                Some(r) => format!("{} has no {SCENE_FILE}", r.display()),
                None => "the host gave no usable fmuResourceLocation".into(),
            };
            return Err(format!(
                "fmuGUID {guid} does not match the built-in scene's {GUID}, and {where_}: the modelDescription.xml and the binary come from different builds, or the FMU lost its resources/{SCENE_FILE}"
            ));
        };
        let text = std::fs::read_to_string(&file).map_err(|e| format!("cannot read the scene file {}: {e}", file.display()))?;
        let iface = Interface::from_scene_text(&text).map_err(|e| format!("the scene file {} is refused: {e}", file.display()))?;
        if iface.guid != guid {
            return Err(format!(
                "fmuGUID {guid} does not match the interface of the scene file {} ({}): the modelDescription.xml, the scene file and the binary must come from one `cargo xtask fmu`",
                file.display(),
                iface.guid
            ));
        }
        Ok(SceneInterface::new(iface))
    }

    pub fn variables(&self) -> &[Variable] {
        &self.iface.variables
    }

    pub fn guid(&self) -> &str {
        &self.iface.guid
    }

    /// Index of the variable of type `kind` with value reference `vr`.
    pub fn lookup(&self, kind: Kind, vr: u32) -> Option<usize> {
        self.by_ref.get(&(kind, vr)).copied()
    }

    /// "name (vr n)" of variable `i`, for messages.
    pub fn describe(&self, i: usize) -> String {
        let v = &self.iface.variables[i];
        format!("{} (vr {})", v.name, v.vr)
    }

    /// Checks every parameter value and builds what they define.
    pub fn setup(&self, values: &[Value]) -> Result<Setup, String> {
        let value = |p: usize| match values.get(self.iface.param_var[p]) {
            Some(Value::Real(x)) => ParamValue::Real(*x),
            Some(Value::Integer(x)) => ParamValue::Integer(*x),
            Some(Value::Boolean(x)) => ParamValue::Boolean(*x),
            _ => self.iface.scene.params[p].start,
        };
        setup(&self.iface.scene, &value)
    }
}

/// A built model in time: the simulation, the node of every port and the load id of every
/// loaded port.
#[derive(Clone)]
pub struct Running {
    pub sim: Simulation,
    pub nodes: Vec<usize>,
    pub load_ids: Vec<Option<usize>>,
    pub static_mode: bool,
    pub load_steps: usize,
}

/// Counts of the last fmi2DoStep, for the `solver.*` outputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Counts {
    pub iterations: i32,
    pub steps: i32,
    pub halvings: i32,
}

impl Running {
    /// Builds model and simulation from checked parameter values, starting at `t0`.
    pub fn build(setup: &Setup, t0: f64) -> Result<Running, String> {
        let model = BeamModel::build(&setup.spec).map_err(|e| format!("the beam model cannot be built: {e}"))?;
        let nodes = setup
            .ports
            .iter()
            .map(|n| model.node(*n))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| format!("the beam model cannot be built: {e}"))?;
        let mut sim = Simulation::new(model, setup.settings).map_err(|e| format!("the solver cannot be set up: {e}"))?;
        sim.set_time(t0);
        let load_ids = setup
            .loads
            .iter()
            .zip(&nodes)
            .map(|(l, &node)| l.map(|follower| sim.add_point_load(node, follower)))
            .collect();
        if let Some((v, w, about)) = setup.initial {
            sim.set_rigid_velocity(v, w, about);
        }
        Ok(Running { sim, nodes, load_ids, static_mode: setup.static_mode, load_steps: setup.load_steps })
    }

    /// Sets every load and drive from the input values (at the current time) and their slopes.
    pub fn apply_inputs(&mut self, si: &SceneInterface, values: &[Value], slopes: &[f64]) {
        let n = self.nodes.len();
        // per port: force or velocity, moment or angular velocity, and their rates
        let mut loads = vec![[Vec3::zeros(); 4]; n];
        let mut drives = vec![None::<[Vec3; 4]>; n];
        for (i, v) in si.variables().iter().enumerate() {
            let Value::Real(x) = values[i] else { continue };
            match v.role {
                Role::Load { port, moment, component } => {
                    let k = usize::from(moment);
                    loads[port][k][component] = x;
                    loads[port][k + 2][component] = slopes[i];
                }
                Role::Drive { port, angular, component } => {
                    let d = drives[port].get_or_insert([Vec3::zeros(); 4]);
                    let k = usize::from(angular);
                    d[k][component] = x;
                    d[k + 2][component] = slopes[i];
                }
                _ => {}
            }
        }
        for (port, id) in self.load_ids.iter().enumerate() {
            if let Some(id) = id {
                let [f, m, df, dm] = loads[port];
                self.sim.set_load(*id, f, m);
                self.sim.set_load_rate(*id, df, dm);
            }
        }
        for (port, d) in drives.iter().enumerate() {
            if let Some([v, w, dv, dw]) = d {
                self.sim.set_drive(self.nodes[port], *v, *w, *dv, *dw);
            }
        }
    }

    /// The value of an output. Whole-beam quantities are evaluated here, only when a host
    /// reads them: a scene without energy or momentum outputs never computes them.
    pub fn read(&self, si: &SceneInterface, probe: Probe, counts: Counts) -> Result<f64, String> {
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
                Quantity::Force => sim.support_reaction(node).and_then(|(f, _)| v3(f)),
                Quantity::Moment => sim.support_reaction(node).and_then(|(_, m)| v3(m)),
            }
        };
        Ok(match probe {
            Probe::Port { port, quantity, component } => kinematics(self.nodes[port], quantity)
                .ok_or_else(|| format!("{} is not a supported node", si.iface.scene.ports[port].name))?[component],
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
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::variables::VARIABLES;
    use super::*;

    /// The table build.rs compiled in and the interface computed at run time from the same
    /// scene file agree (names, value references, types, start values).
    #[test]
    fn compiled_in_table_equals_the_runtime_interface() {
        let si = SceneInterface::default_scene().unwrap();
        assert_eq!(si.guid(), GUID);
        assert_eq!(si.variables().len(), VARIABLES.len());
        for (a, b) in si.variables().iter().zip(VARIABLES) {
            assert_eq!((a.name.as_str(), a.vr, a.kind), (b.name, b.vr, b.kind()));
            assert_eq!(a.description, b.description);
        }
    }

    #[test]
    fn every_variable_has_a_role_and_loads_bind() {
        let si = SceneInterface::default_scene().unwrap();
        let loads = si.variables().iter().filter(|v| matches!(v.role, Role::Load { .. })).count();
        assert_eq!(loads, 6);
        let s = si.setup(&si.variables().iter().map(Value::start_of).collect::<Vec<_>>()).unwrap();
        assert_eq!(s.loads, vec![Some(false), None]);
    }
}
