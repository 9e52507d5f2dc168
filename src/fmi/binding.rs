//! The scene an instance runs: its interface (computed by the scene compiler from the scene
//! file at instantiation), the variable look-up, and the binding of every variable to a
//! parameter, load, drive or probe of the [`Running`] scene.
//!
//! Nothing here is per process: each instance holds an [`Arc`] of its [`SceneInterface`]
//! (shared with its FMU states), so instances of different scenes live side by side in one
//! loaded library.

use crate::math::Vec3;
use crate::runtime::{setup, ParamError, Running, Setup};
use crate::scene::interface::{Interface, Kind, Role, Variable};
use crate::scene::{ParamValue, SceneError};
use std::collections::HashMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Name of the scene file inside the FMU's `resources/`.
pub const SCENE_FILE: &str = "scene.xml";

/// The built-in default scene (`scenes/cantilever.xml`, chosen by `build.rs`), used when the
/// FMU's resources hold no scene file.
pub const DEFAULT_SCENE: &str = include_str!(env!("QUATBEAM_DEFAULT_SCENE"));

/// The value of one variable.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// A value as a user writes it (`-80`, `true`, `"text"`), for the log.
impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Real(x) => write!(f, "{x}"),
            Value::Integer(i) => write!(f, "{i}"),
            Value::Boolean(b) => write!(f, "{b}"),
            Value::String(s) => write!(f, "\"{s}\""),
        }
    }
}

impl Value {
    /// The start value of a variable (outputs and time: zero of their type, unused).
    pub fn start_of(v: &Variable) -> Value {
        match (v.start, v.kind) {
            (Some(ParamValue::Real(x)), _) => Value::Real(x),
            (Some(ParamValue::Integer(x)), _) => Value::Integer(x),
            (Some(ParamValue::Boolean(x)), _) => Value::Boolean(x),
            (None, Kind::Integer) => Value::Integer(0),
            (None, Kind::Boolean) => Value::Boolean(false),
            (None, Kind::String) => Value::String(String::new()),
            (None, Kind::Real) => Value::Real(0.0),
        }
    }
}

/// Why an instance cannot get its scene.
#[derive(Debug)]
pub enum LoadError {
    /// The built-in scene does not compile (a broken build).
    BuiltIn(SceneError),
    /// No scene file, and the GUID is not the built-in scene's.
    NoSceneFile { guid: String, built_in: String, resources: Option<PathBuf> },
    /// The scene file cannot be read.
    Read { file: PathBuf, error: std::io::Error },
    /// The scene file does not compile.
    Refused { file: PathBuf, error: SceneError },
    /// The scene file's interface has another GUID than the host's.
    Guid { guid: String, file: PathBuf, interface: String },
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::BuiltIn(e) => write!(f, "the built-in scene: {e}"),
            LoadError::NoSceneFile { guid, built_in, resources } => {
                let where_ = match resources {
                    Some(r) => format!("{} has no {SCENE_FILE}", r.display()),
                    None => "the host gave no usable fmuResourceLocation".into(),
                };
                write!(
                    f,
                    "fmuGUID {guid} does not match the built-in scene's {built_in}, and {where_}: the modelDescription.xml and the binary come from different builds, or the FMU lost its resources/{SCENE_FILE}"
                )
            }
            LoadError::Read { file, error } => write!(f, "cannot read the scene file {}: {error}", file.display()),
            LoadError::Refused { file, error } => write!(f, "the scene file {} is refused: {error}", file.display()),
            LoadError::Guid { guid, file, interface } => write!(
                f,
                "fmuGUID {guid} does not match the interface of the scene file {} ({interface}): the modelDescription.xml, the scene file and the binary must come from one `cargo xtask fmu`",
                file.display()
            ),
        }
    }
}

impl std::error::Error for LoadError {}

/// A scene's interface at run time.
#[derive(Debug)]
pub struct SceneInterface {
    pub iface: Interface,
    by_ref: HashMap<(Kind, u32), usize>,
    /// Get/set look-up without hashing: per type, variable index + 1 at
    /// `dense[kind][vr]` (0: none); None (then `by_ref` answers) if a value reference is
    /// above [`DENSE_VR_LIMIT`].
    dense: Option<[Vec<u32>; 4]>,
    /// Per port, the variable index of each load input component (force, moment) and drive
    /// input component (velocity, angular velocity), so that [`SceneInterface::apply_inputs`]
    /// visits the inputs only and allocates nothing.
    port_inputs: Vec<PortInputs>,
    /// Per line load and station, the variable index of each line force and moment component.
    line_inputs: Vec<Vec<[[Option<usize>; 3]; 2]>>,
}

/// Value references up to this use the dense look-up table (the generator lays them out in
/// blocks of a few hundred).
const DENSE_VR_LIMIT: u32 = 1 << 16;

fn kind_slot(kind: Kind) -> usize {
    match kind {
        Kind::Real => 0,
        Kind::Integer => 1,
        Kind::Boolean => 2,
        Kind::String => 3,
    }
}

/// The input variables of one port: `[force or velocity, moment or angular velocity][component]`.
#[derive(Clone, Debug, Default)]
struct PortInputs {
    /// The port carries a load (its inputs may be only force or only moment).
    has_load: bool,
    load: [[Option<usize>; 3]; 2],
    /// Some if the port has drive inputs.
    drive: Option<[[Option<usize>; 3]; 2]>,
}

impl SceneInterface {
    pub fn new(iface: Interface) -> Arc<SceneInterface> {
        let by_ref = iface.variables.iter().enumerate().map(|(i, v)| ((v.kind, v.vr), i)).collect();
        let dense = iface.variables.iter().all(|v| v.vr <= DENSE_VR_LIMIT).then(|| {
            let mut dense: [Vec<u32>; 4] = Default::default();
            for (i, v) in iface.variables.iter().enumerate() {
                let table = &mut dense[kind_slot(v.kind)];
                let at = v.vr as usize;
                if table.len() <= at {
                    table.resize(at + 1, 0);
                }
                // as `by_ref` (collected in order, the last one wins); value references are
                // unique per type anyway (the generator checks)
                table[at] = u32::try_from(i + 1).unwrap_or(0);
            }
            dense
        });
        let mut port_inputs: Vec<PortInputs> =
            iface.scene.ports.iter().map(|p| PortInputs { has_load: p.load.is_some(), ..PortInputs::default() }).collect();
        let mut line_inputs: Vec<Vec<[[Option<usize>; 3]; 2]>> =
            iface.scene.line_loads.iter().map(|l| vec![[[None; 3]; 2]; l.at.len()]).collect();
        for (i, v) in iface.variables.iter().enumerate() {
            match v.role {
                Role::Load { port, moment, component } => {
                    if let Some(p) = port_inputs.get_mut(port) {
                        p.load[usize::from(moment)][component] = Some(i);
                    }
                }
                Role::Drive { port, angular, component } => {
                    if let Some(p) = port_inputs.get_mut(port) {
                        p.drive.get_or_insert([[None; 3]; 2])[usize::from(angular)][component] = Some(i);
                    }
                }
                Role::LineLoad { load, station, moment, component } => {
                    if let Some(st) = line_inputs.get_mut(load).and_then(|l: &mut Vec<_>| l.get_mut(station)) {
                        st[usize::from(moment)][component] = Some(i);
                    }
                }
                _ => {}
            }
        }
        Arc::new(SceneInterface { iface, by_ref, dense, port_inputs, line_inputs })
    }

    /// The built-in default scene (`cantilever`).
    pub fn default_scene() -> Result<Arc<SceneInterface>, LoadError> {
        Interface::from_scene_text(DEFAULT_SCENE).map(SceneInterface::new).map_err(LoadError::BuiltIn)
    }

    /// The scene of an FMU: `resources/scene.xml` if the host gave a resource location that
    /// holds one, else the built-in default scene. Its interface must have the GUID `guid`.
    pub fn load(resources: Option<&Path>, guid: &str) -> Result<Arc<SceneInterface>, LoadError> {
        let file = resources.map(|r| r.join(SCENE_FILE)).filter(|f| f.is_file());
        let Some(file) = file else {
            let built_in = SceneInterface::default_scene()?;
            if guid == built_in.guid() {
                return Ok(built_in);
            }
            return Err(LoadError::NoSceneFile {
                guid: guid.to_owned(),
                built_in: built_in.guid().to_owned(),
                resources: resources.map(Path::to_path_buf),
            });
        };
        if let Err(error) = std::fs::read_to_string(&file) {
            return Err(LoadError::Read { file, error });
        }
        // the scene and the files it refers to (section tables), next to it in resources/
        let iface = match Interface::from_scene_file(&file) {
            Ok(i) => i,
            Err(error) => return Err(LoadError::Refused { file, error }),
        };
        if iface.guid != guid {
            return Err(LoadError::Guid { guid: guid.to_owned(), file, interface: iface.guid });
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
        let Some(dense) = &self.dense else { return self.by_ref.get(&(kind, vr)).copied() };
        match dense[kind_slot(kind)].get(vr as usize) {
            Some(&k) if k > 0 => Some(k as usize - 1),
            _ => None,
        }
    }

    /// "name (vr n)" of variable `i`, for messages.
    pub fn describe(&self, i: usize) -> String {
        let v = &self.iface.variables[i];
        format!("{} (vr {})", v.name, v.vr)
    }

    /// Checks every parameter value and builds what they define.
    pub fn setup(&self, values: &[Value]) -> Result<Setup, ParamError> {
        let value = |p: usize| match values.get(self.iface.param_var[p]) {
            Some(Value::Real(x)) => ParamValue::Real(*x),
            Some(Value::Integer(x)) => ParamValue::Integer(*x),
            Some(Value::Boolean(x)) => ParamValue::Boolean(*x),
            _ => self.iface.scene.params[p].start,
        };
        setup(&self.iface.scene, &value)
    }

    /// Sets every load and drive of `running` from the input values (at the current time)
    /// and their slopes.
    pub fn apply_inputs(&self, running: &mut Running, values: &[Value], slopes: &[f64]) {
        // value and slope of a 3-vector input; a missing or non-Real component is 0
        let read = |vars: &[Option<usize>; 3]| {
            let (mut x, mut dx) = (Vec3::zeros(), Vec3::zeros());
            for (c, var) in vars.iter().enumerate() {
                if let Some(i) = *var {
                    if let Value::Real(v) = values[i] {
                        x[c] = v;
                        dx[c] = slopes[i];
                    }
                }
            }
            (x, dx)
        };
        for (port, p) in self.port_inputs.iter().enumerate() {
            if p.has_load {
                let ((f, df), (m, dm)) = (read(&p.load[0]), read(&p.load[1]));
                running.set_load(port, f, m, df, dm);
            }
            if let Some(d) = &p.drive {
                let ((v, dv), (w, dw)) = (read(&d[0]), read(&d[1]));
                running.set_drive(port, v, w, dv, dw);
            }
        }
        for (load, stations) in self.line_inputs.iter().enumerate() {
            for (station, st) in stations.iter().enumerate() {
                let ((f, df), (m, dm)) = (read(&st[0]), read(&st[1]));
                running.set_line_load(load, station, f, m, df, dm);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The hash-free look-up answers as the map does, for every variable and for value
    /// references that are not there.
    #[test]
    fn dense_lookup_equals_the_map() {
        let si = SceneInterface::default_scene().unwrap();
        assert!(si.dense.is_some());
        for (i, v) in si.variables().iter().enumerate() {
            assert_eq!(si.lookup(v.kind, v.vr), Some(i));
            assert_eq!(si.lookup(v.kind, v.vr), si.by_ref.get(&(v.kind, v.vr)).copied());
        }
        for kind in [Kind::Real, Kind::Integer, Kind::Boolean, Kind::String] {
            for vr in (0..400).chain([DENSE_VR_LIMIT, u32::MAX]) {
                assert_eq!(si.lookup(kind, vr), si.by_ref.get(&(kind, vr)).copied(), "{kind:?} {vr}");
            }
        }
    }

    #[test]
    fn every_variable_has_a_role_and_loads_bind() {
        let si = SceneInterface::default_scene().unwrap();
        let loads = si.variables().iter().filter(|v| matches!(v.role, Role::Load { .. })).count();
        assert_eq!(loads, 6);
        let s = si.setup(&si.variables().iter().map(Value::start_of).collect::<Vec<_>>()).unwrap();
        assert_eq!(s.loads, vec![Some(false), None]);
        assert_eq!(s.max_step, Some(1e-3));
    }

    /// Without a scene file only the built-in scene's GUID is accepted.
    #[test]
    fn the_built_in_scene_answers_to_its_own_guid_only() {
        let si = SceneInterface::default_scene().unwrap();
        assert!(SceneInterface::load(None, si.guid()).is_ok());
        let e = SceneInterface::load(None, "{00000000-0000-0000-0000-000000000000}").unwrap_err();
        assert!(matches!(e, LoadError::NoSceneFile { .. }));
        assert!(e.to_string().starts_with("fmuGUID {00000000-0000-0000-0000-000000000000} does not match the built-in scene's"));
    }
}
