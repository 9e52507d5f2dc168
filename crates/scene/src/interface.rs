//! The version-neutral co-simulation interface of a scene: its variables with their roles
//! (what each is bound to), causalities, variabilities, units and value references, the
//! output dependencies at initialisation, and a GUID over a canonical text of all of it.
//! No FMI XML here: each FMI front end writes its own model description from this.
//!
//! Value references: 0 time; parameters from B (structure) and B + 50 (discretisation,
//! solver, load frames); inputs from 2B; outputs from 3B; each block of related data starts a
//! new decade. B = 100, or 1000 for scenes too large for that.

use crate::error::SceneError;
use crate::lineload::LineLoad;
use crate::outputs::Global;
use crate::params::{Group, ParamValue, Rule, P};
use crate::port::{Load, Port, Quantity, Support};
use crate::scene::Scene;
use crate::section::SectionForm;
use crate::station::StationQuantity;
use crate::units::{UnitDef, UNITS};
use std::fmt::Write as _;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Independent,
}

impl Causality {
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Independent => "independent",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// FMI base type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    String,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "Real",
            Kind::Integer => "Integer",
            Kind::Boolean => "Boolean",
            Kind::String => "String",
        }
    }
}

/// What an output reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Probe {
    /// A quantity at a port, global frame (orientation: w, x, y, z).
    Port { port: usize, quantity: Quantity, component: usize },
    /// A quantity at `port` relative to port `to`, in the frame of `to`.
    Relative { port: usize, to: usize, quantity: Quantity, component: usize },
    /// A quantity at output station `station` (global, or local: its material axes).
    Station { station: usize, quantity: StationQuantity, component: usize },
    /// A whole-beam or solver output (`component` of a vector).
    Global { output: Global, component: usize },
    /// Point `point` of the `points` of the scene's `<shape>` (position or orientation,
    /// global frame).
    Shape { point: usize, points: usize, quantity: Quantity, component: usize },
}

/// What a variable is bound to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    Time,
    /// Parameter `P` of the scene.
    Param(P),
    /// Component of the force (or moment) input of the load at `port`.
    Load {
        port: usize,
        moment: bool,
        component: usize,
    },
    /// Component of the velocity (or angular velocity) input of the driven support at `port`.
    Drive {
        port: usize,
        angular: bool,
        component: usize,
    },
    /// Component of the line force (or line moment) input at station `station` (0-based) of
    /// line load `load`.
    LineLoad {
        load: usize,
        station: usize,
        moment: bool,
        component: usize,
    },
    Output(Probe),
}

/// One `<ScalarVariable>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub kind: Kind,
    pub start: Option<ParamValue>,
    pub min: Option<ParamValue>,
    pub max: Option<ParamValue>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub role: Role,
}

/// A scene with its interface.
#[derive(Clone, Debug)]
pub struct Interface {
    pub scene: Scene,
    /// In `<ModelVariables>` order (XML index = position + 1).
    pub variables: Vec<Variable>,
    /// Variable index of each scene parameter.
    pub param_var: Vec<usize>,
    /// FNV-1a-128 of [`Interface::canonical_text`], as `{8-4-4-4-12}` hex.
    pub guid: String,
}

impl Interface {
    /// Parses a scene given as text and generates its interface (a scene that refers to a file
    /// needs [`Interface::from_scene_file`]).
    pub fn from_scene_text(text: &str) -> Result<Interface, SceneError> {
        generate(crate::parse(text)?)
    }

    /// Reads a scene file and the files it refers to (plain names in its folder: in an FMU,
    /// `resources/`) and generates its interface.
    pub fn from_scene_file(path: &std::path::Path) -> Result<Interface, SceneError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| SceneError::File { file: path.display().to_string(), problem: e.to_string() })?;
        Interface::from_scene_text_in(&text, path.parent().unwrap_or(std::path::Path::new("")))
    }

    /// The interface of a scene text whose referenced files (plain names) are in `dir`.
    pub fn from_scene_text_in(text: &str, dir: &std::path::Path) -> Result<Interface, SceneError> {
        let read = |p: &std::path::Path| {
            std::fs::read_to_string(p).map_err(|e| SceneError::File { file: p.display().to_string(), problem: e.to_string() })
        };
        generate(crate::parse_with_files(text, &|name: &str| read(&dir.join(name)))?)
    }

    /// Index of the variable called `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }
}

/// "Tip", "Elbow", "EndA": a port name at the start of a description.
fn title(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

const XYZ: [&str; 3] = ["x", "y", "z"];

/// Allocates value references: `next` counts within the current block, `align` starts a decade.
struct Counter {
    next: u32,
}

impl Counter {
    fn align(&mut self) {
        self.next = self.next.div_ceil(10) * 10;
    }
    fn take(&mut self) -> u32 {
        self.next += 1;
        self.next - 1
    }
}

fn real_output(
    name: String,
    vr: u32,
    unit: Option<&'static str>,
    display: Option<&'static str>,
    description: String,
    probe: Probe,
) -> Variable {
    Variable {
        name,
        vr,
        causality: Causality::Output,
        variability: Variability::Continuous,
        kind: Kind::Real,
        start: None,
        min: None,
        max: None,
        unit,
        display_unit: display,
        description,
        role: Role::Output(probe),
    }
}

fn quantity_unit(q: Quantity) -> (Option<&'static str>, Option<&'static str>) {
    match q {
        Quantity::Position => (Some("m"), Some("mm")),
        Quantity::Velocity => (Some("m/s"), None),
        Quantity::Acceleration => (Some("m/s2"), None),
        Quantity::Orientation => (None, None),
        Quantity::AngularVelocity => (Some("rad/s"), Some("deg/s")),
        Quantity::AngularAcceleration => (Some("rad/s2"), None),
        Quantity::Force => (Some("N"), Some("kN")),
        Quantity::Moment => (Some("N.m"), None),
    }
}

fn station_unit(q: StationQuantity) -> (Option<&'static str>, Option<&'static str>) {
    match q {
        StationQuantity::Position => (Some("m"), Some("mm")),
        StationQuantity::Velocity => (Some("m/s"), None),
        StationQuantity::Orientation => (None, None),
        StationQuantity::AngularVelocity => (Some("rad/s"), Some("deg/s")),
        StationQuantity::Force | StationQuantity::LocalForce => (Some("N"), Some("kN")),
        StationQuantity::Moment | StationQuantity::LocalMoment => (Some("N.m"), Some("kN.m")),
    }
}

fn station_description(st: &str, q: StationQuantity, c: usize) -> String {
    let t = title(st);
    let comp = ["w", "x", "y", "z"];
    let inner = "the part of the beam beyond the station on the part before it";
    match q {
        StationQuantity::Position => format!("{t} station position, global {}", XYZ[c]),
        StationQuantity::Velocity => format!("{t} station velocity, global {}", XYZ[c]),
        StationQuantity::Orientation if c == 0 => {
            format!("{t} station orientation: unit quaternion (section frame to global), scalar part")
        }
        StationQuantity::Orientation => format!("{t} station orientation quaternion, {} part", comp[c]),
        StationQuantity::AngularVelocity => format!("{t} station angular velocity, global {}", XYZ[c]),
        StationQuantity::Force => format!("Internal force at station {st} (of {inner}), global {}", XYZ[c]),
        StationQuantity::Moment => {
            format!("Internal moment at station {st} (of {inner}, about the station point), global {}", XYZ[c])
        }
        StationQuantity::LocalForce => {
            format!("Internal force at station {st}, along its material axis {} (axis 1: axial force)", c + 1)
        }
        StationQuantity::LocalMoment => {
            format!("Internal moment at station {st}, about its material axis {} (axis 1: torsion)", c + 1)
        }
    }
}

fn port_description(port: &str, q: Quantity, c: usize) -> String {
    let t = title(port);
    let comp = ["w", "x", "y", "z"];
    match q {
        Quantity::Position => format!("{t} position, global {}", XYZ[c]),
        Quantity::Velocity => format!("{t} velocity, global {}", XYZ[c]),
        Quantity::Acceleration => format!("{t} acceleration, global {}", XYZ[c]),
        Quantity::Orientation if c == 0 => format!("{t} orientation: unit quaternion (material to global), scalar part"),
        Quantity::Orientation => format!("{t} orientation quaternion, {} part", comp[c]),
        Quantity::AngularVelocity => format!("{t} angular velocity, global {}", XYZ[c]),
        Quantity::AngularAcceleration => format!("{t} angular acceleration, global {}", XYZ[c]),
        Quantity::Force => format!("Force the beam exerts on its {port} support, global {}", XYZ[c]),
        Quantity::Moment => format!("Moment the beam exerts on its {port} support, about the {port} point, global {}", XYZ[c]),
    }
}

fn relative_description(port: &str, to: &str, q: Quantity, c: usize) -> String {
    let t = title(port);
    let axis = c + 1;
    let comp = ["w", "x", "y", "z"];
    match q {
        Quantity::Position => format!("{t} position relative to {to}, along {to} material axis {axis}: R_{to}^T (r_{port} - r_{to})"),
        Quantity::Velocity => format!(
            "{t} velocity relative to the moving frame of {to}, along {to} material axis {axis}: R_{to}^T (v_{port} - v_{to} - w_{to} x (r_{port} - r_{to}))"
        ),
        Quantity::Orientation if c == 0 => format!("{t} orientation relative to {to}: unit quaternion q_{to}* q_{port}, scalar part"),
        Quantity::Orientation => format!("{t} orientation relative to {to} (q_{to}* q_{port}), {} part", comp[c]),
        _ => format!("{t} angular velocity relative to {to}, along {to} material axis {axis}: R_{to}^T (w_{port} - w_{to})"),
    }
}

fn global_description(g: Global, c: usize) -> (String, Option<&'static str>, Option<&'static str>) {
    match g {
        Global::KineticEnergy => ("Kinetic energy of the whole beam".into(), Some("J"), None),
        Global::StrainEnergy => ("Elastic strain energy of the whole beam".into(), Some("J"), None),
        Global::TotalEnergy => ("Kinetic plus strain energy of the whole beam (work of the loads not included)".into(), Some("J"), None),
        Global::LinearMomentum => (format!("Linear momentum of the whole beam, global {}", XYZ[c]), Some("N.s"), None),
        Global::AngularMomentum => (
            format!("Angular momentum of the whole beam about the global origin, global {}", XYZ[c]),
            Some("N.m.s"),
            None,
        ),
        Global::Iterations => (
            "Newton iterations of the last fmi2DoStep, summed over its internal steps (0 after initialisation)".into(),
            None,
            None,
        ),
        Global::Steps => (
            "Internal time steps (static: load increments) of the last fmi2DoStep, after subdivision and halving (0 after initialisation)".into(),
            None,
            None,
        ),
        Global::Halvings => ("Step halvings needed in the last fmi2DoStep (0 after initialisation)".into(), None, None),
        Global::QuaternionNormError => (
            "Largest | |q| - 1 | over every stored quaternion, nodes and integration points (a diagnostic: round-off level)".into(),
            None,
            None,
        ),
        Global::CompatibilityDrift => (
            "Largest |Gamma - R^T r'| over the integration points: drift of the strain integration from compatibility (a diagnostic)".into(),
            None,
            None,
        ),
        Global::ErrorEstimate => (
            "Estimate of the local time error of the last internal step, relative to the beam length (rotations in rad); 0 without time error control (stepTolerance or a host tolerance). An estimate, not a bound".into(),
            None,
            None,
        ),
        Global::AccumulatedErrorEstimate => (
            "Sum of the local time error estimates since the start, relative to the beam length: an estimate of the time error of the positions (measured 2 to 40 times above it on the benchmark scenes), not a bound; 0 without time error control".into(),
            None,
            None,
        ),
        Global::StepSize => ("Length of the last internal time step".into(), Some("s"), None),
        Global::SpatialErrorEstimate => (
            "Estimate of the mesh (spatial discretisation) error of the free end's position, relative to the beam length, for the current state: stress and chord parts from the element interpolation. An estimate, not a bound: measured within 10x of the mesh error under point loads, up to 14x under it where vibration modes accumulate phase error, far over it for order-1 elements under distributed loads (docs/accuracy.md)".into(),
            None,
            None,
        ),
    }
}

fn bounds(rule: Rule) -> (Option<ParamValue>, Option<ParamValue>) {
    match rule {
        Rule::NonNegative => (Some(ParamValue::Real(0.0)), None),
        Rule::UnitInterval => (None, Some(ParamValue::Real(1.0))),
        Rule::Range(lo, hi) => (Some(ParamValue::Real(lo)), Some(ParamValue::Real(hi))),
        Rule::AtLeast(lo) => (Some(ParamValue::Real(lo)), None),
        Rule::Int { lo, hi } => (Some(ParamValue::Integer(lo)), Some(ParamValue::Integer(hi))),
        _ => (None, None),
    }
}

/// The variables with value references in blocks of `b`; None if a block overflows.
fn layout(scene: &Scene, b: u32) -> Option<(Vec<Variable>, Vec<usize>)> {
    let mut vars = vec![Variable {
        name: "time".into(),
        vr: 0,
        causality: Causality::Independent,
        variability: Variability::Continuous,
        kind: Kind::Real,
        start: None,
        min: None,
        max: None,
        unit: Some("s"),
        display_unit: None,
        description: "Simulation time".into(),
        role: Role::Time,
    }];
    let mut c = Counter { next: b };
    let param_var = parameters(scene, b, &mut c, &mut vars);
    if c.next > 2 * b {
        return None;
    }
    let mut c = Counter { next: 2 * b };
    for (pi, port) in scene.ports.iter().enumerate() {
        c.align();
        if let Some(load) = &port.load {
            load_inputs(scene, pi, load, &mut c, &mut vars);
        }
        if port.support == Some(Support::Driven) {
            drive_inputs(pi, port, &mut c, &mut vars);
        }
    }
    for (li, l) in scene.line_loads.iter().enumerate() {
        c.align();
        line_inputs(scene, li, l, &mut c, &mut vars);
    }
    if c.next > 3 * b {
        return None;
    }
    let mut c = Counter { next: 3 * b };
    outputs(scene, &mut c, &mut vars);
    if c.next > 4 * b {
        return None;
    }
    Some((vars, param_var))
}

/// The parameters from `b` (structure) and `b + b/2` (numerics); the variable index of each.
fn parameters(scene: &Scene, b: u32, c: &mut Counter, vars: &mut Vec<Variable>) -> Vec<usize> {
    let mut param_var = Vec::with_capacity(scene.params.len());
    let mut in_numerics = false;
    for (i, p) in scene.params.iter().enumerate() {
        if p.group == Group::Numerics && !in_numerics {
            in_numerics = true;
            c.align();
            c.next = c.next.max(b + b / 2);
        } else if p.align {
            c.align();
        }
        let (min, max) = bounds(p.rule);
        let kind = match p.start {
            ParamValue::Real(_) => Kind::Real,
            ParamValue::Integer(_) => Kind::Integer,
            ParamValue::Boolean(_) => Kind::Boolean,
        };
        param_var.push(vars.len());
        vars.push(Variable {
            name: p.name.clone(),
            vr: c.take(),
            causality: Causality::Parameter,
            variability: if p.tunable { Variability::Tunable } else { Variability::Fixed },
            kind,
            start: Some(p.start),
            min,
            max,
            unit: p.unit,
            display_unit: p.display_unit,
            description: p.description.clone(),
            role: Role::Param(i),
        });
    }
    param_var
}

/// The force and moment inputs of the load at port `pi`.
fn load_inputs(scene: &Scene, pi: usize, load: &Load, c: &mut Counter, vars: &mut Vec<Variable>) {
    let pn = &scene.ports[pi].name;
    let follower = load.follower.map(|f| scene.params[f].name.clone());
    for (moment, start, word, unit, display) in
        [(false, load.force, "Force", "N", Some("kN")), (true, load.moment, "Moment", "N.m", None)]
    {
        let Some(start) = start else { continue };
        for k in 0..3 {
            let description = match &follower {
                Some(f) => {
                    format!("{word} at the {pn}, {} component (global, or {pn} material axis {} if {f})", XYZ[k], k + 1)
                }
                None => format!("{word} at the {pn}, global {} (dead load)", XYZ[k]),
            };
            vars.push(Variable {
                name: format!("{pn}.{}.{}", if moment { "moment" } else { "force" }, XYZ[k]),
                vr: c.take(),
                causality: Causality::Input,
                variability: Variability::Continuous,
                kind: Kind::Real,
                start: Some(ParamValue::Real(start[k])),
                min: None,
                max: None,
                unit: Some(unit),
                display_unit: display,
                description,
                role: Role::Load { port: pi, moment, component: k },
            });
        }
    }
}

/// The line force and moment inputs at every station of line load `li`.
fn line_inputs(scene: &Scene, li: usize, l: &LineLoad, c: &mut Counter, vars: &mut Vec<Variable>) {
    let follower = l.follower.map(|f| scene.params[f].name.clone());
    for (k, at) in l.at.iter().enumerate() {
        for (moment, start, word, unit) in [(false, l.force, "Line force", "N/m"), (true, l.moment, "Line moment", "N.m/m")] {
            let Some(start) = start else { continue };
            for (j, axis) in XYZ.iter().enumerate() {
                let frame = match &follower {
                    Some(f) => format!("{axis} component (global, or material axis {} there if {f})", j + 1),
                    None => format!("global {axis} (dead load)"),
                };
                vars.push(Variable {
                    name: format!("{}[{}].{}.{axis}", l.name, k + 1, if moment { "moment" } else { "force" }),
                    vr: c.take(),
                    causality: Causality::Input,
                    variability: Variability::Continuous,
                    kind: Kind::Real,
                    start: Some(ParamValue::Real(start[j])),
                    min: None,
                    max: None,
                    unit: Some(unit),
                    display_unit: None,
                    description: format!(
                        "{word} per length of {} at station {} (fraction {} of the beam's length; linear between stations), {frame}",
                        l.name,
                        k + 1,
                        number(*at)
                    ),
                    role: Role::LineLoad { load: li, station: k, moment, component: j },
                });
            }
        }
    }
}

/// The velocity and angular velocity inputs of the driven support at port `pi`.
fn drive_inputs(pi: usize, port: &Port, c: &mut Counter, vars: &mut Vec<Variable>) {
    let pn = &port.name;
    for (angular, word, unit, display, field) in
        [(false, "Velocity", "m/s", None, "velocity"), (true, "Angular velocity", "rad/s", Some("deg/s"), "angularVelocity")]
    {
        for (k, axis) in XYZ.iter().enumerate() {
            vars.push(Variable {
                    name: format!("{pn}.{field}.{axis}"),
                    vr: c.take(),
                    causality: Causality::Input,
                    variability: Variability::Continuous,
                    kind: Kind::Real,
                    start: Some(ParamValue::Real(port.drive_start[usize::from(angular)][k])),
                    min: None,
                    max: None,
                    unit: Some(unit),
                    display_unit: display,
                    description: format!(
                        "{word} of the driven support {pn}, global {axis} (prescribed: held over a step, or linear with fmi2SetRealInputDerivatives)"
                    ),
                    role: Role::Drive { port: pi, angular, component: k },
                });
        }
    }
}

/// The port outputs (global, then relative), then the whole-beam outputs, from the counter on.
fn outputs(scene: &Scene, c: &mut Counter, vars: &mut Vec<Variable>) {
    for (pi, port) in scene.ports.iter().enumerate() {
        c.align();
        for &q in &port.outputs {
            let (unit, display) = quantity_unit(q);
            for (k, comp) in q.components().iter().enumerate() {
                vars.push(real_output(
                    format!("{}.{}.{comp}", port.name, q.name()),
                    c.take(),
                    unit,
                    display,
                    port_description(&port.name, q, k),
                    Probe::Port { port: pi, quantity: q, component: k },
                ));
            }
        }
        if let Some((to, qs)) = &port.relative {
            for &q in qs {
                let (unit, display) = quantity_unit(q);
                for (k, comp) in q.components().iter().enumerate() {
                    vars.push(real_output(
                        format!("{}.relative.{}.{comp}", port.name, q.name()),
                        c.take(),
                        unit,
                        display,
                        relative_description(&port.name, &scene.ports[*to].name, q, k),
                        Probe::Relative { port: pi, to: *to, quantity: q, component: k },
                    ));
                }
            }
        }
    }
    for (si, st) in scene.stations.iter().enumerate() {
        c.align();
        for &q in &st.outputs {
            let (unit, display) = station_unit(q);
            for (k, comp) in q.components().iter().enumerate() {
                vars.push(real_output(
                    format!("{}.{}.{comp}", st.name, q.name()),
                    c.take(),
                    unit,
                    display,
                    station_description(&st.name, q, k),
                    Probe::Station { station: si, quantity: q, component: k },
                ));
            }
        }
    }
    let mut group = "";
    for &g in &scene.globals {
        let head = g.name().split('.').next().unwrap_or("");
        if head != group {
            c.align();
            group = head;
        }
        let n = if g.is_vector() { 3 } else { 1 };
        for (k, axis) in XYZ.iter().enumerate().take(n) {
            let (description, unit, display) = global_description(g, k);
            let name = if g.is_vector() { format!("{}.{axis}", g.name()) } else { g.name().to_owned() };
            let mut v = real_output(name, c.take(), unit, display, description, Probe::Global { output: g, component: k });
            if g.is_integer() {
                v.kind = Kind::Integer;
                v.variability = Variability::Discrete;
            }
            vars.push(v);
        }
    }
    if let Some(shape) = scene.shape {
        c.align();
        let resultants: &[Quantity] = if shape.resultants { &[Quantity::Force, Quantity::Moment] } else { &[] };
        for point in 0..shape.points {
            let at = crate::interface::number(shape.fraction(point));
            for &q in [Quantity::Position, Quantity::Orientation].iter().chain(resultants) {
                let (unit, display) = quantity_unit(q);
                for (k, comp) in q.components().iter().enumerate() {
                    let what = match q {
                        Quantity::Position => format!("position, global {comp}"),
                        Quantity::Orientation => format!("orientation quaternion (material to global), {comp} part"),
                        Quantity::Force => {
                            format!("internal force resultant (the part beyond the point on the part before it), global {comp}")
                        }
                        _ => {
                            format!("internal moment resultant (the part beyond the point on the part before it), global {comp}")
                        }
                    };
                    vars.push(real_output(
                        format!("shape[{point}].{}.{comp}", q.name()),
                        c.take(),
                        unit,
                        display,
                        format!(
                            "Centreline point {point} of {} (at {at} of the arc length from the start): {what}",
                            shape.points
                        ),
                        Probe::Shape { point, points: shape.points, quantity: q, component: k },
                    ));
                }
            }
        }
    }
}

/// The interface of a checked scene.
pub fn generate(scene: Scene) -> Result<Interface, SceneError> {
    let (variables, param_var) = layout(&scene, 100)
        .or_else(|| layout(&scene, 1000))
        .ok_or_else(|| SceneError::TooManyVariables { scene: scene.name.clone() })?;
    let mut names = std::collections::BTreeSet::new();
    for v in &variables {
        if !names.insert(v.name.as_str()) {
            return Err(SceneError::TwoVariables { scene: scene.name.clone(), name: v.name.clone() });
        }
    }
    let mut iface = Interface { scene, variables, param_var, guid: String::new() };
    iface.guid = guid_of(&iface.canonical_text());
    Ok(iface)
}

impl Interface {
    /// The units the variables use, in the order of [`UNITS`].
    pub fn units(&self) -> Vec<&'static UnitDef> {
        let used: std::collections::BTreeSet<&str> = self.variables.iter().filter_map(|v| v.unit).collect();
        UNITS.iter().filter(|u| used.contains(u.name)).collect()
    }

    /// The inputs (variable indices) output `i` depends on at initialisation: the consistent
    /// initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs, every other
    /// output at t0 on none.
    pub fn initial_dependencies(&self, i: usize) -> Vec<usize> {
        let accel = matches!(
            self.variables[i].role,
            Role::Output(Probe::Port { quantity: Quantity::Acceleration | Quantity::AngularAcceleration, .. })
        );
        if !accel {
            return Vec::new();
        }
        (0..self.variables.len())
            .filter(|&k| matches!(self.variables[k].role, Role::Load { .. } | Role::LineLoad { .. }))
            .collect()
    }

    /// The interface as one text, every datum a front end writes into its model description
    /// (names, value references, causalities, variabilities, types, start values, bounds,
    /// units, descriptions, dependencies, experiment, the compiler version), one line per item:
    /// what the GUID hashes.
    pub fn canonical_text(&self) -> String {
        let s = &self.scene;
        let mut t = String::new();
        let opt = |x: Option<f64>| x.map(number).unwrap_or_default();
        let _ = writeln!(t, "quatbeam interface 1, scene compiler {}", crate::VERSION);
        let _ = writeln!(t, "scene {:?}", s.name);
        let _ = writeln!(t, "description {:?}", s.description);
        let e = &s.experiment;
        let _ = writeln!(t, "experiment start={} stop={} step={}", opt(e.start), opt(e.stop), opt(e.step));
        for u in self.units() {
            let base: Vec<String> = u.base.iter().map(|(k, e)| format!("{k}={e}")).collect();
            let display: Vec<String> = u.display.iter().map(|(n, f)| format!("{n}={f}")).collect();
            let _ = writeln!(t, "unit {:?} base {} display {}", u.name, base.join(" "), display.join(" "));
        }
        let val = |v: Option<ParamValue>| v.map(value_text).unwrap_or_default();
        for (i, v) in self.variables.iter().enumerate() {
            let deps: Vec<String> = self.initial_dependencies(i).iter().map(|d| d.to_string()).collect();
            let _ = writeln!(
                t,
                "variable {i} {:?} vr={} {} {} {} start={} min={} max={} unit={} display={} depends=[{}] description={:?}",
                v.name,
                v.vr,
                v.causality.name(),
                v.variability.name(),
                v.kind.name(),
                val(v.start),
                val(v.min),
                val(v.max),
                v.unit.unwrap_or(""),
                v.display_unit.unwrap_or(""),
                deps.join(" "),
                v.description
            );
        }
        for sec in &s.sections {
            if let SectionForm::Table(table) = &sec.form {
                let _ = writeln!(t, "table {:?} {}", sec.name.as_deref().unwrap_or(""), table.canonical_text());
            }
        }
        // the time tables of the ports (scene data that are no variables; absent: no line)
        for p in &s.ports {
            for sc in &p.schedules {
                let _ = writeln!(t, "schedule port={:?} {:?} {:?}", p.name, sc.table, sc.amplitudes);
            }
        }
        // the accuracy table's rows (what the parameter accuracy selects; absent: no line)
        if let Some(a) = &s.accuracy {
            let _ = writeln!(t, "accuracy point={:?} {}", a.point, a.canonical_text());
        }
        t
    }
}

/// Shortest text that reads back as `x` (plain or exponent form, whichever is shorter).
pub fn number(x: f64) -> String {
    let plain = format!("{x}");
    let exp = format!("{x:e}");
    if exp.len() < plain.len() {
        exp
    } else {
        plain
    }
}

/// A start value or bound as text (reals by [`number`]).
pub fn value_text(v: ParamValue) -> String {
    match v {
        ParamValue::Real(x) => number(x),
        ParamValue::Integer(i) => i.to_string(),
        ParamValue::Boolean(b) => b.to_string(),
    }
}

/// FNV-1a, 128 bit: a fingerprint of the interface (not a security hash).
fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    bytes.iter().fold(OFFSET, |h, &b| (h ^ b as u128).wrapping_mul(PRIME))
}

/// The GUID of a canonical text: FNV-1a-128 written as `{8-4-4-4-12}` hex.
pub fn guid_of(canonical: &str) -> String {
    let h = fnv1a_128(canonical.as_bytes());
    let x = format!("{h:032x}");
    format!("{{{}-{}-{}-{}-{}}}", &x[0..8], &x[8..12], &x[12..16], &x[16..20], &x[20..32])
}
