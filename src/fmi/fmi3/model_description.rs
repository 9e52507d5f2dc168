//! The FMI 3.0 `modelDescription.xml` of a scene, written with serde from the same
//! version-neutral [`Interface`] as FMI 2's: the same variables with the same names, value
//! references (unique over all types, as FMI 3 requires), causalities, variabilities, units,
//! starts and bounds; the element of each variable is its FMI 3 type (`<Float64>`, `<Int32>`,
//! `<Boolean>`), and `instantiationToken` is FMI 2's GUID (a hash of the interface), which
//! fmi3InstantiateCoSimulation checks. Float64 inputs and outputs carry
//! `intermediateUpdate="true"` (the FMU provides intermediate update).

use super::api::type_name;
use super::layout::{Layout, Var as Fmi3Var};
use crate::fmi::xml::{element, one_attribute_per_line, units_categories_experiment};
use crate::fmi::MODEL_IDENTIFIER;
use crate::scene::Quantity;
use quatbeam_scene::interface::{value_text, Causality, Interface, Kind, Variable};
use serde::Serialize;

/// Attributes of `<fmiModelDescription>`.
#[derive(Serialize)]
struct ModelDescription<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@instantiationToken")]
    instantiation_token: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@author")]
    author: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@copyright")]
    copyright: &'a str,
    #[serde(rename = "@license")]
    license: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'a str,
}

/// `<CoSimulation>`: the capability flags.
#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    provides_adjoint_derivatives: bool,
    #[serde(rename = "@providesPerElementDependencies")]
    provides_per_element_dependencies: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    provides_intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    might_return_early_from_do_step: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    can_return_early_after_intermediate_update: bool,
    #[serde(rename = "@hasEventMode")]
    has_event_mode: bool,
}

const CO_SIMULATION: CoSimulation = CoSimulation {
    model_identifier: MODEL_IDENTIFIER,
    needs_execution_tool: false,
    can_be_instantiated_only_once_per_process: false,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivatives: false,
    provides_adjoint_derivatives: false,
    provides_per_element_dependencies: false,
    can_handle_variable_communication_step_size: true,
    max_output_derivative_order: 0,
    provides_intermediate_update: true,
    might_return_early_from_do_step: false,
    can_return_early_after_intermediate_update: true,
    has_event_mode: false,
};

/// A variable element (`<Float64 .../>`, ...): its attributes.
#[derive(Serialize)]
struct Var<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@intermediateUpdate", skip_serializing_if = "Option::is_none")]
    intermediate_update: Option<bool>,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "Dimension")]
    dimensions: Vec<Dimension>,
}

/// `<Dimension>` of an array: a structural parameter's value reference or a fixed size.
#[derive(Serialize)]
struct Dimension {
    #[serde(rename = "@valueReference", skip_serializing_if = "Option::is_none")]
    value_reference: Option<u32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<usize>,
}

/// `<Output>` / `<InitialUnknown>` of `<ModelStructure>` (value references, not indices).
#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@dependencies")]
    dependencies: String,
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    dependencies_kind: Option<String>,
}

fn variable(v: &Variable) -> Var<'_> {
    Var {
        name: &v.name,
        value_reference: v.vr,
        // the descriptions name the FMI 2 step function; in FMI 3 it is fmi3DoStep
        description: v.description.replace("fmi2DoStep", "fmi3DoStep"),
        causality: v.causality.name(),
        variability: v.variability.name(),
        intermediate_update: (v.kind == Kind::Real && matches!(v.causality, Causality::Input | Causality::Output))
            .then_some(true),
        unit: v.unit,
        display_unit: v.display_unit,
        min: v.min.map(value_text),
        max: v.max.map(value_text),
        start: v.start.map(value_text),
        initial: match v.causality {
            Causality::Parameter => Some("exact"),
            Causality::Output => Some("calculated"),
            _ => None,
        },
        dimensions: Vec::new(),
    }
}

/// The element of an FMI 3 variable that is not a scalar of the interface: the structural
/// parameter `shape.points` or an array of the shape.
fn shape_element<'a>(iface: &'a Interface, var: &Fmi3Var, points_vr: u32) -> Var<'a> {
    let base = |name, vr, description, causality, variability| Var {
        name,
        value_reference: vr,
        description,
        causality,
        variability,
        intermediate_update: None,
        unit: None,
        display_unit: None,
        min: None,
        max: None,
        start: None,
        initial: None,
        dimensions: Vec::new(),
    };
    match var {
        Fmi3Var::Points { vr, n } => Var {
            start: Some(n.to_string()),
            ..base(
                "shape.points",
                *vr,
                "Centreline points of shape.position and shape.orientation, equally spaced in arc length from the start (fixed by the scene file's <shape points>)".into(),
                "structuralParameter",
                "fixed",
            )
        },
        Fmi3Var::Array { name, vr, elements, columns, quantity } => {
            let first = &iface.variables[elements[0]];
            let what = match quantity {
                Quantity::Position => "position, global x y z",
                Quantity::Orientation => "orientation quaternion (material to global), w x y z",
                Quantity::Force => "internal force resultant (the part beyond the point on the part before it), global x y z",
                _ => "internal moment resultant (the part beyond the point on the part before it), global x y z",
            };
            Var {
                intermediate_update: Some(true),
                unit: first.unit,
                display_unit: first.display_unit,
                initial: Some("calculated"),
                dimensions: vec![
                    Dimension { value_reference: Some(points_vr), start: None },
                    Dimension { value_reference: None, start: Some(*columns) },
                ],
                ..base(name, *vr, format!("Centreline points (shape.points rows, from the start): {what}"), "output", "continuous")
            }
        }
        Fmi3Var::Scalar(i) => variable(&iface.variables[*i]),
    }
}

/// The FMI 3.0 `modelDescription.xml` text of a scene's interface.
pub fn model_description(iface: &Interface) -> String {
    let scene = &iface.scene;
    let name = &scene.name;
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <!--\n  The FMI 3.0 interface of the quatbeam scene \"{name}\", generated from scenes/{name}.xml by\n  \
         src/fmi/fmi3/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.\n  \
         The FMU computes this same interface from its resources/scene.xml at fmi3InstantiateCoSimulation and\n  \
         refuses an instantiationToken that differs (a hash of the interface, the guid of the FMI 2.0 FMU).\n-->\n"
    );
    let root = ModelDescription {
        fmi_version: "3.0",
        model_name: format!("quatbeam.{name}"),
        instantiation_token: &iface.guid,
        description: &scene.description,
        author: "quatbeam developers",
        version: quatbeam_scene::VERSION,
        copyright: "quatbeam developers",
        license: "MIT OR Apache-2.0",
        generation_tool: format!("quatbeam scene compiler (scenes/{name}.xml)"),
        variable_naming_convention: "structured",
    };
    s += &one_attribute_per_line(&element("fmiModelDescription", &root), "", ">");
    s += "\n\n";
    s += &one_attribute_per_line(&element("CoSimulation", &CO_SIMULATION), "  ", "/>");
    s += "\n\n";
    s += &units_categories_experiment(iface);
    let layout = Layout::new(iface);
    let points_vr = layout.points_vr.unwrap_or_default();
    s += "  <ModelVariables>\n";
    for var in &layout.vars {
        let (tag, v) = match var {
            Fmi3Var::Scalar(i) => (type_name(iface.variables[*i].kind), variable(&iface.variables[*i])),
            Fmi3Var::Points { .. } => ("UInt64", shape_element(iface, var, points_vr)),
            Fmi3Var::Array { .. } => ("Float64", shape_element(iface, var, points_vr)),
        };
        s += &format!("    {}\n", element(tag, &v));
    }
    s += "  </ModelVariables>\n\n  <ModelStructure>\n";
    // the outputs: (value reference, interface index of a scalar)
    let outputs: Vec<(u32, Option<usize>)> = layout
        .vars
        .iter()
        .filter_map(|var| match var {
            Fmi3Var::Scalar(i) if iface.variables[*i].causality == Causality::Output => Some((iface.variables[*i].vr, Some(*i))),
            Fmi3Var::Array { vr, .. } => Some((*vr, None)),
            _ => None,
        })
        .collect();
    for &(vr, _) in &outputs {
        let unknown = Unknown { value_reference: vr, dependencies: String::new(), dependencies_kind: None };
        s += &format!("    {}\n", element("Output", &unknown));
    }
    s += "    <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->\n";
    for &(vr, scalar) in &outputs {
        let deps = scalar.map(|i| iface.initial_dependencies(i)).unwrap_or_default();
        let unknown = Unknown {
            value_reference: vr,
            dependencies: deps.iter().map(|&d| iface.variables[d].vr.to_string()).collect::<Vec<_>>().join(" "),
            dependencies_kind: (!deps.is_empty()).then(|| vec!["dependent"; deps.len()].join(" ")),
        };
        s += &format!("    {}\n", element("InitialUnknown", &unknown));
    }
    s += "  </ModelStructure>\n</fmiModelDescription>\n";
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// Each committed modelDescription/<scene>.fmi3.xml is the text its scene file generates.
    #[test]
    fn committed_interfaces_are_up_to_date() {
        let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
        let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("scenes"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "xml"))
            .collect();
        files.sort();
        assert!(files.len() >= 5, "{files:?}");
        for f in files {
            let iface = Interface::from_scene_file(&f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
            let md = root.join("modelDescription").join(format!("{}.fmi3.xml", iface.scene.name));
            let committed = std::fs::read_to_string(&md).unwrap_or_default();
            assert!(
                committed == model_description(&iface),
                "{} is stale (or missing): run `cargo xtask interfaces`",
                md.display()
            );
        }
    }
}
