//! The scene, `<scene>`: its name, description and entities; [`parse`] reads a scene file and
//! calls each entity's parser in value-reference order.

use crate::accuracy::{accuracy, Accuracy, RawAccuracy};
use crate::discretisation::{discretisation, Placement, RawDiscretisation};
use crate::environment::{environment, RawEnvironment};
use crate::error::{plain_xml_error, SceneError, R};
use crate::experiment::{experiment, Experiment};
use crate::geometry::{
    check_fold_back, check_segment_names, elements, origin_and_frame, segment, segment_shape, Frame, RawGeometry, Segment,
};
use crate::initial::{initial, RawInitial};
use crate::lineload::{line_follower, line_load, LineLoad, RawLineLoad};
use crate::outputs::{check_free_end, globals, Global};
use crate::params::{check_unique_params, Builder, Group, Param, P, V3};
use crate::port::{follower, port, resolve_relative, Port, RawPort};
use crate::schedule::schedules;
use crate::section::{section, RawSection, Section};
use crate::shape::{shape, Centreline, RawShape};
use crate::solver::{solver, RawSolver, Solver};
use crate::station::{station, RawStation, Station};
use serde::Deserialize;

/// `<scene>`: the root, with the experiment times.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawScene {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", default)]
    pub description: String,
    #[serde(rename = "@startTime")]
    pub start_time: Option<String>,
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<String>,
    #[serde(rename = "@stepSize")]
    pub step_size: Option<String>,
    pub geometry: RawGeometry,
    #[serde(rename = "section", default)]
    pub sections: Vec<RawSection>,
    pub environment: Option<RawEnvironment>,
    pub initial: Option<RawInitial>,
    pub discretisation: RawDiscretisation,
    pub solver: Option<RawSolver>,
    #[serde(rename = "port", default)]
    pub ports: Vec<RawPort>,
    #[serde(rename = "lineLoad", default)]
    pub line_loads: Vec<RawLineLoad>,
    #[serde(rename = "station", default)]
    pub stations: Vec<RawStation>,
    pub outputs: Option<String>,
    pub shape: Option<RawShape>,
    pub accuracy: Option<RawAccuracy>,
}

/// A checked scene: the entities, each datum a parameter index.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub name: String,
    pub description: String,
    pub experiment: Experiment,
    /// Every parameter, in value-reference order.
    pub params: Vec<Param>,
    pub origin: Option<V3>,
    pub frame: Option<Frame>,
    pub segments: Vec<Segment>,
    pub sections: Vec<Section>,
    pub gravity: Option<V3>,
    pub damping: Option<P>,
    /// Per strain component damping coefficients mu1..mu6 (quatbeam's order).
    pub mu: Option<[P; 6]>,
    pub initial_velocity: Option<V3>,
    pub initial_angular_velocity: Option<V3>,
    pub initial_about: Option<V3>,
    pub order: P,
    pub placement: Placement,
    pub quadrature: Option<P>,
    pub solver: Solver,
    pub ports: Vec<Port>,
    pub line_loads: Vec<LineLoad>,
    pub stations: Vec<Station>,
    pub globals: Vec<Global>,
    /// The files the scene refers to (section tables), plain names next to the scene file.
    pub files: Vec<String>,
    /// The centreline outputs (`<shape>`), if any.
    pub shape: Option<Centreline>,
    /// The tuner's accuracy table and its parameter `accuracy`, if the file has one.
    pub accuracy: Option<Accuracy>,
}

impl Scene {
    /// Index of the parameter called `name`.
    pub fn param(&self, name: &str) -> Option<P> {
        self.params.iter().position(|p| p.name == name)
    }
    /// Index of the port called `name`.
    pub fn port(&self, name: &str) -> Option<usize> {
        self.ports.iter().position(|p| p.name == name)
    }
}

/// Parses and checks a scene given as text alone: a scene that refers to a file (a section
/// table) is refused, since there is no folder to read it from ([`parse_with_files`],
/// [`crate::interface::Interface::from_scene_file`]).
pub fn parse(text: &str) -> R<Scene> {
    parse_with_files(text, &|f: &str| {
        Err(SceneError::File {
            file: f.to_owned(),
            problem: "the scene was given as text, without the folder its files are in (compile it from its file)".into(),
        })
    })
}

/// Parses and checks a scene file: the entities in the order their parameters are laid out
/// (geometry, sections, environment, initial motion, stations; then the numerics block:
/// elements, discretisation, solver, load frames). `read_file` gives the text of a file the
/// scene refers to by name. Errors name the entity, the attribute and the value at fault, and
/// the line and column where the file says it.
pub fn parse_with_files(text: &str, read_file: &dyn Fn(&str) -> R<String>) -> R<Scene> {
    parse_unlocated(text, read_file).map_err(|e| e.located(text))
}

fn parse_unlocated(text: &str, read_file: &dyn Fn(&str) -> R<String>) -> R<Scene> {
    let raw: RawScene = quick_xml::de::from_str(text).map_err(|e| plain_xml_error(text, &e.to_string()))?;
    check_scene_name(&raw.name)?;
    let experiment = experiment(&raw.start_time, &raw.stop_time, &raw.step_size)?;
    let segs = &raw.geometry.segments;
    if segs.is_empty() {
        return Err(SceneError::Needs("<segment>"));
    }
    if raw.sections.is_empty() {
        return Err(SceneError::Needs("<section>"));
    }
    check_segment_names(segs)?;
    let mut b = Builder { params: Vec::new(), group: Group::Structure, align_next: false };
    let single_segment = segs.len() == 1 && segs[0].name.is_none();
    let shapes = segs.iter().enumerate().map(|(i, s)| segment_shape(&mut b, s, i, single_segment)).collect::<R<Vec<_>>>()?;
    let (origin, frame) = origin_and_frame(&mut b, &raw.geometry)?;
    let shapes_and_frames: Vec<Segment> = shapes
        .iter()
        .zip(segs)
        .map(|((shape, pretwist, f), s)| Segment {
            name: s.name.clone(),
            shape: shape.clone(),
            pretwist: *pretwist,
            frame: f.clone(),
            elements: 0,
            section: 0,
        })
        .collect();
    check_fold_back(&b.params, frame.as_ref(), &shapes_and_frames)?;
    let single_section = raw.sections.len() == 1;
    let mut sections = Vec::new();
    for (k, s) in raw.sections.iter().enumerate() {
        let section = section(&mut b, s, k, single_section, &sections, read_file)?;
        sections.push(section);
    }
    let mut segments =
        segs.iter().zip(shapes).enumerate().map(|(i, (s, shape))| segment(s, i, shape, &sections)).collect::<R<Vec<_>>>()?;
    b.align();
    let (gravity, damping, mu) = environment(&mut b, raw.environment.as_ref())?;
    b.align();
    let (initial_velocity, initial_angular_velocity, initial_about) = initial(&mut b, raw.initial.as_ref())?;
    let mut taken: Vec<String> = raw.ports.iter().map(|p| p.name.clone()).collect();
    let mut stations = Vec::new();
    for rs in &raw.stations {
        let st = station(&mut b, rs, &taken)?;
        taken.push(st.name.clone());
        stations.push(st);
    }
    let mut line_loads = Vec::new();
    for rl in &raw.line_loads {
        let l = line_load(rl, &taken)?;
        taken.push(l.name.clone());
        line_loads.push(l);
    }

    // numerics: elements, order, quadrature, solver, load frames
    b.group = Group::Numerics;
    b.align_next = false;
    for (i, s) in segs.iter().enumerate() {
        segments[i].elements = elements(&mut b, s, i, single_segment)?;
    }
    let (order, placement, quadrature) = discretisation(&mut b, &raw.discretisation)?;
    let solver = solver(&mut b, raw.solver.as_ref(), &sections)?;
    let mut ports = Vec::new();
    for rp in &raw.ports {
        let p = port(rp, segs, &ports)?;
        ports.push(p);
    }
    resolve_relative(&raw.ports, &mut ports)?;
    // load-frame switches: after the solver block (value-reference order of the cantilever)
    for (rp, p) in raw.ports.iter().zip(&mut ports) {
        follower(&mut b, rp, p)?;
    }
    for (rl, l) in raw.line_loads.iter().zip(&mut line_loads) {
        line_follower(&mut b, rl, l)?;
    }
    // schedule scales: after the load switches
    for (rp, p) in raw.ports.iter().zip(&mut ports) {
        (p.schedules, p.schedule_scale) = schedules(&mut b, rp, p.support, p.load.is_some())?;
    }
    // the accuracy parameter: last, so that a table leaves every other value reference as it was
    let port_names: Vec<String> = ports.iter().map(|p| p.name.clone()).collect();
    let accuracy = accuracy(&mut b, raw.accuracy.as_ref(), segs.len(), &port_names)?;
    let globals = globals(raw.outputs.as_deref().unwrap_or(""))?;
    check_free_end(&globals, &ports)?;
    let shape = shape(raw.shape.as_ref())?;
    if ports.is_empty() {
        return Err(SceneError::Needs("<port>"));
    }
    check_unique_params(&b.params)?;
    Ok(Scene {
        name: raw.name.clone(),
        description: raw.description.split_whitespace().collect::<Vec<_>>().join(" "),
        experiment,
        params: b.params,
        origin,
        frame,
        segments,
        sections,
        gravity,
        damping,
        mu,
        initial_velocity,
        initial_angular_velocity,
        initial_about,
        order,
        placement,
        quadrature,
        solver,
        ports,
        line_loads,
        stations,
        globals,
        files: raw.sections.iter().filter_map(|s| s.file.clone()).collect(),
        shape,
        accuracy,
    })
}

fn check_scene_name(name: &str) -> R<()> {
    let valid = !name.is_empty()
        && name.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '-')
        && !name.starts_with('-');
    if valid {
        Ok(())
    } else {
        Err(SceneError::SceneName(name.to_owned()))
    }
}
