//! Binding of the FMI variables to the beam: which variable is which load component or
//! output probe, derived from the variable names, and the default scene (`cantilever`) that
//! turns the parameter values into a [`ModelSpec`] and [`SolverSettings`].
//!
//! The binding is data-driven: inputs are `<point>.<force|moment>.<x|y|z>`, outputs
//! `<point>.<position|velocity|acceleration|angularVelocity|force|moment>.<x|y|z>`,
//! `<point>.orientation.<w|x|y|z>`, `energy.<kinetic|strain>` and `solver.iterations`, where a
//! point is a named node of the scene ([`POINTS`]). Adding a port to the XML needs no Rust
//! code as long as it follows that grammar; a new scene needs a new [`SceneParameters`] reader.

use super::instance::Value;
use super::variables::{Causality, Kind, VARIABLES};
use crate::math::{Quat, Vec3};
use crate::model::{
    frame_along, BeamModel, Discretisation, Geometry, ModelSpec, NodeRef, Section, Segment, SupportKind,
};
use crate::shape::NodePlacement;
use crate::simulation::{Scheme, Simulation, SolverSettings};

/// A named node of the scene that variable names refer to.
#[derive(Clone, Copy, Debug)]
pub struct Point {
    pub name: &'static str,
    pub node: NodeRef,
    /// Whether the node is supported (has a reaction to report).
    pub supported: bool,
}

/// The cantilever's named points.
pub const POINTS: &[Point] = &[
    Point { name: "root", node: NodeRef::Start, supported: true },
    Point { name: "tip", node: NodeRef::End, supported: false },
];

/// A kinematic or reaction quantity at a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Position,
    Velocity,
    Acceleration,
    AngularVelocity,
    /// Quaternion, component 0..4 = w, x, y, z.
    Orientation,
    ReactionForce,
    ReactionMoment,
}

/// What an output reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Probe {
    At { point: usize, quantity: Quantity, component: usize },
    KineticEnergy,
    StrainEnergy,
    Iterations,
}

/// What a variable is bound to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    Time,
    /// Read by name when the model is built (and, if tunable, at every step).
    Parameter,
    /// Component `component` (0..3) of the force (or moment) of load `load`.
    Load { load: usize, moment: bool, component: usize },
    Output(Probe),
}

/// The roles of all variables (aligned with [`VARIABLES`]) and the loaded points.
#[derive(Clone, Debug)]
pub struct Binding {
    pub roles: Vec<Role>,
    /// Point index of each load, in order of first appearance among the inputs.
    pub load_points: Vec<usize>,
}

fn axis(c: &str) -> Option<usize> {
    ["x", "y", "z"].iter().position(|a| *a == c)
}

fn point(name: &str) -> Option<usize> {
    POINTS.iter().position(|p| p.name == name)
}

impl Binding {
    /// Derives the binding from the variable names; an error names the variable.
    pub fn resolve() -> Result<Binding, String> {
        let mut roles = Vec::with_capacity(VARIABLES.len());
        let mut load_points: Vec<usize> = Vec::new();
        for v in VARIABLES {
            let parts: Vec<&str> = v.name.split('.').collect();
            let bad = |why: &str| format!("variable {:?} (vr {}): {why}", v.name, v.vr);
            let role = match v.causality {
                Causality::Independent => Role::Time,
                Causality::Parameter => Role::Parameter,
                Causality::Input => {
                    let (p, moment, c) = match parts.as_slice() {
                        [p, "force", c] => (*p, false, *c),
                        [p, "moment", c] => (*p, true, *c),
                        _ => return Err(bad("an input must be <point>.<force|moment>.<x|y|z>")),
                    };
                    let pi = point(p).ok_or_else(|| bad("unknown point"))?;
                    let component = axis(c).ok_or_else(|| bad("component must be x, y or z"))?;
                    if v.kind() != Kind::Real {
                        return Err(bad("a load input must be Real"));
                    }
                    let load = match load_points.iter().position(|&q| q == pi) {
                        Some(l) => l,
                        None => {
                            load_points.push(pi);
                            load_points.len() - 1
                        }
                    };
                    Role::Load { load, moment, component }
                }
                Causality::Output => Role::Output(match parts.as_slice() {
                    ["energy", "kinetic"] => Probe::KineticEnergy,
                    ["energy", "strain"] => Probe::StrainEnergy,
                    ["solver", "iterations"] => Probe::Iterations,
                    [p, q, c] => {
                        let pi = point(p).ok_or_else(|| bad("unknown point"))?;
                        let quantity = match *q {
                            "position" => Quantity::Position,
                            "velocity" => Quantity::Velocity,
                            "acceleration" => Quantity::Acceleration,
                            "angularVelocity" => Quantity::AngularVelocity,
                            "orientation" => Quantity::Orientation,
                            "force" => Quantity::ReactionForce,
                            "moment" => Quantity::ReactionMoment,
                            _ => return Err(bad("unknown output quantity")),
                        };
                        let component = if quantity == Quantity::Orientation {
                            ["w", "x", "y", "z"].iter().position(|a| a == c)
                        } else {
                            axis(c)
                        }
                        .ok_or_else(|| bad("unknown component"))?;
                        let reaction = matches!(quantity, Quantity::ReactionForce | Quantity::ReactionMoment);
                        if reaction && !POINTS[pi].supported {
                            return Err(bad("reactions exist only at supported points"));
                        }
                        Probe::At { point: pi, quantity, component }
                    }
                    _ => return Err(bad("unknown output")),
                }),
                Causality::Local => return Err(bad("local variables are not supported")),
            };
            let expected = match role {
                Role::Output(Probe::Iterations) => Kind::Integer,
                Role::Parameter => v.kind(),
                _ => Kind::Real,
            };
            if v.kind() != expected {
                return Err(bad("has the wrong type for its role"));
            }
            roles.push(role);
        }
        Ok(Binding { roles, load_points })
    }
}

/// Typed access to the current parameter values by name.
pub struct Params<'a> {
    pub values: &'a [Value],
}

impl Params<'_> {
    fn find(&self, name: &str) -> Result<&Value, String> {
        VARIABLES
            .iter()
            .position(|v| v.name == name)
            .and_then(|i| self.values.get(i))
            .ok_or_else(|| format!("the interface has no parameter {name:?}"))
    }
    pub fn real(&self, name: &str) -> Result<f64, String> {
        match self.find(name)? {
            Value::Real(x) => Ok(*x),
            _ => Err(format!("parameter {name:?} is not Real")),
        }
    }
    pub fn integer(&self, name: &str) -> Result<i32, String> {
        match self.find(name)? {
            Value::Integer(x) => Ok(*x),
            _ => Err(format!("parameter {name:?} is not Integer")),
        }
    }
    pub fn boolean(&self, name: &str) -> Result<bool, String> {
        match self.find(name)? {
            Value::Boolean(x) => Ok(*x),
            _ => Err(format!("parameter {name:?} is not Boolean")),
        }
    }

    /// A Real that must be finite and > 0 (or >= 0 with `allow_zero`).
    fn positive(&self, name: &str, allow_zero: bool) -> Result<f64, String> {
        let x = self.real(name)?;
        let ok = x.is_finite() && (x > 0.0 || (allow_zero && x == 0.0));
        if ok {
            Ok(x)
        } else {
            Err(format!("parameter {name} = {x} is not allowed: it must be finite and {}", if allow_zero { ">= 0" } else { "> 0" }))
        }
    }
    /// A Real in (lo, hi] (`hi_closed`) or (lo, hi).
    fn in_interval(&self, name: &str, lo: f64, hi: f64, hi_closed: bool) -> Result<f64, String> {
        let x = self.real(name)?;
        if x.is_finite() && x > lo && (x < hi || (hi_closed && x == hi)) {
            Ok(x)
        } else {
            Err(format!("parameter {name} = {x} is not allowed: it must be in ({lo}, {hi}{}", if hi_closed { "]" } else { ")" }))
        }
    }
    fn finite(&self, name: &str) -> Result<f64, String> {
        let x = self.real(name)?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(format!("parameter {name} = {x} is not allowed: it must be finite"))
        }
    }
    fn int_in(&self, name: &str, lo: i32, hi: i32) -> Result<usize, String> {
        let n = self.integer(name)?;
        if (lo..=hi).contains(&n) {
            Ok(n as usize)
        } else {
            Err(format!("parameter {name} = {n} is not allowed: it must be in {lo}..={hi}"))
        }
    }
}

/// Largest element count accepted (a typo such as 2e9 elements must fail with a message,
/// not abort the host on memory exhaustion).
pub const MAX_ELEMENTS: i32 = 10_000;

/// Everything the cantilever scene reads from its parameters, validated.
#[derive(Clone, Debug)]
pub struct SceneParameters {
    pub spec: ModelSpec,
    pub settings: SolverSettings,
    pub max_step: f64,
    pub static_mode: bool,
    pub follower: bool,
}

impl SceneParameters {
    /// Reads and checks every parameter; the first violation is returned, naming the
    /// variable and its value.
    pub fn read(p: &Params) -> Result<SceneParameters, String> {
        let static_mode = p.boolean("static")?;
        let follower = p.boolean("followerLoad")?;
        let length = p.positive("length", false)?;
        let d = Vec3::new(p.finite("axis.x")?, p.finite("axis.y")?, p.finite("axis.z")?);
        let n = d.norm();
        if !(n.is_finite() && n > 1e-300) {
            return Err(format!(
                "parameters axis = ({}, {}, {}) are not allowed: the direction must be finite and non-zero",
                d.x, d.y, d.z
            ));
        }
        // Mass may be zero only where inertia plays no role.
        let massless_ok = static_mode;
        let section = Section {
            ea: p.positive("EA", false)?,
            ga2: p.positive("GA2", false)?,
            ga3: p.positive("GA3", false)?,
            gj: p.positive("GJ", false)?,
            ei2: p.positive("EI2", false)?,
            ei3: p.positive("EI3", false)?,
            rho_a: p.positive("rhoA", massless_ok)?,
            rho_j: [p.positive("rhoJ1", massless_ok)?, p.positive("rhoJ2", massless_ok)?, p.positive("rhoJ3", massless_ok)?],
        };
        let gravity = [p.finite("gravity.x")?, p.finite("gravity.y")?, p.finite("gravity.z")?];
        let damping = p.positive("damping", true)?;
        let elements = p.int_in("elements", 1, MAX_ELEMENTS)?;
        let order = p.int_in("order", 1, 6)?;
        let scheme = match p.int_in("scheme", 0, 1)? {
            0 => Scheme::Midpoint,
            _ => Scheme::BetaGamma { beta: p.in_interval("beta", 0.0, 1.0, true)?, gamma: p.in_interval("gamma", 0.0, 1.0, true)? },
        };
        let max_step = p.positive("maxStep", false)?;
        let tolerance = p.in_interval("tolerance", 0.0, 1.0, false)?;
        let max_iterations = p.int_in("maxIterations", 1, 10_000)?;
        let frame: Quat = frame_along(d);
        let spec = ModelSpec {
            geometry: Geometry {
                origin: [0.0; 3],
                initial_frame: [frame.w, frame.i, frame.j, frame.k],
                segments: vec![Segment::straight(length, elements, section)],
            },
            discretisation: Discretisation { order, placement: NodePlacement::Equispaced, quadrature_points: None },
            supports: POINTS
                .iter()
                .filter(|pt| pt.supported)
                .map(|pt| (pt.node, SupportKind::Clamped))
                .collect(),
            gravity,
            damping,
        };
        let settings = SolverSettings { scheme, tolerance, max_iterations, ..SolverSettings::default() };
        Ok(SceneParameters { spec, settings, max_step, static_mode, follower })
    }
}

/// A built model in time: the simulation plus the node index of every point and the load id
/// of every loaded point.
#[derive(Clone)]
pub struct Running {
    pub sim: Simulation,
    pub nodes: Vec<usize>,
    pub load_ids: Vec<usize>,
    pub static_mode: bool,
}

impl Running {
    /// Builds model and simulation from validated parameters, starting at `t0`.
    pub fn build(scene: &SceneParameters, binding: &Binding, t0: f64) -> Result<Running, String> {
        let model = BeamModel::build(&scene.spec).map_err(|e| format!("the beam model cannot be built: {e}"))?;
        let nodes = POINTS
            .iter()
            .map(|pt| model.node(pt.node))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| format!("the beam model cannot be built: {e}"))?;
        let mut sim = Simulation::new(model, scene.settings).map_err(|e| format!("the solver cannot be set up: {e}"))?;
        sim.set_time(t0);
        let load_ids = binding.load_points.iter().map(|&p| sim.add_point_load(nodes[p], scene.follower)).collect();
        Ok(Running { sim, nodes, load_ids, static_mode: scene.static_mode })
    }

    /// Sets every load from the input values (at the current time) and their slopes.
    pub fn apply_inputs(&mut self, binding: &Binding, values: &[Value], slopes: &[f64]) {
        let n = self.load_ids.len();
        let mut f = vec![[Vec3::zeros(); 4]; n]; // force, moment, force rate, moment rate
        for (i, role) in binding.roles.iter().enumerate() {
            if let (Role::Load { load, moment, component }, Value::Real(x)) = (role, &values[i]) {
                let k = usize::from(*moment);
                f[*load][k][*component] = *x;
                f[*load][k + 2][*component] = slopes[i];
            }
        }
        for (id, [force, moment, force_rate, moment_rate]) in self.load_ids.iter().zip(f) {
            self.sim.set_load(*id, force, moment);
            self.sim.set_load_rate(*id, force_rate, moment_rate);
        }
    }

    /// The value of an output (`iterations` is kept by the FMI side).
    pub fn read(&self, probe: Probe, iterations: i32) -> Result<f64, String> {
        let sim = &self.sim;
        Ok(match probe {
            Probe::KineticEnergy => sim.kinetic_energy(),
            Probe::StrainEnergy => sim.strain_energy(),
            Probe::Iterations => f64::from(iterations),
            Probe::At { point, quantity, component: c } => {
                let node = self.nodes[point];
                match quantity {
                    Quantity::Position => sim.node_position(node)[c],
                    Quantity::Velocity => sim.node_velocity(node)[c],
                    Quantity::Acceleration => sim.node_acceleration(node)[c],
                    Quantity::AngularVelocity => sim.node_angular_velocity(node)[c],
                    Quantity::Orientation => {
                        let q = sim.node_orientation(node);
                        [q.w, q.i, q.j, q.k][c]
                    }
                    Quantity::ReactionForce | Quantity::ReactionMoment => {
                        let (f, m) = sim
                            .support_reaction(node)
                            .ok_or_else(|| format!("{} is not a supported node", POINTS[point].name))?;
                        if quantity == Quantity::ReactionForce { f[c] } else { m[c] }
                    }
                }
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_interface_binds() {
        let b = Binding::resolve().expect("binding");
        assert_eq!(b.load_points, vec![1]);
        assert_eq!(b.roles.iter().filter(|r| matches!(r, Role::Load { .. })).count(), 6);
    }
}
