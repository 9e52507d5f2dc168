//! The FMI 2.0 `modelDescription.xml` of a scene, written with serde from its version-neutral
//! [`Interface`]: one `Serialize` type per element of the schema, rendered by quick-xml's
//! serializer (the elements FMI 2 and 3 share are in [`crate::fmi::xml`]), and the house layout around them (root and `<CoSimulation>` attributes one per
//! line, one line per unit, category, variable and unknown, blank lines between sections,
//! the numbering comments). `cargo xtask` packs this text; the FMU does not need it at run
//! time (it compares GUIDs, which hash the interface).

use crate::fmi::xml::{element, one_attribute_per_line, units_categories_experiment};
use crate::fmi::MODEL_IDENTIFIER;
use quatbeam_scene::interface::{value_text, Causality, Interface, Kind, Variable};
use serde::Serialize;

/// Attributes of `<fmiModelDescription>`.
#[derive(Serialize)]
struct ModelDescription<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: &'a str,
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
    #[serde(rename = "@generationDateAndTime", skip_serializing_if = "Option::is_none")]
    generation_date: Option<&'a str>,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'a str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
}

/// `<CoSimulation>`: the capability flags.
#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

const CO_SIMULATION: CoSimulation = CoSimulation {
    model_identifier: MODEL_IDENTIFIER,
    needs_execution_tool: false,
    can_handle_variable_communication_step_size: true,
    can_interpolate_inputs: true,
    max_output_derivative_order: 0,
    can_run_asynchronuously: false,
    can_be_instantiated_only_once_per_process: false,
    can_not_use_memory_management_functions: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    provides_directional_derivative: false,
};

/// `<ScalarVariable>` with its type element.
#[derive(Serialize)]
struct ScalarVariable<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "$value")]
    value: Type,
}

/// The type element of a variable: `<Real .../>`, `<Integer .../>`, ...
#[derive(Serialize)]
enum Type {
    Real(Attributes),
    Integer(Attributes),
    Boolean(Attributes),
    String(Attributes),
}

/// Attributes of the type element (unit and display unit for Real only).
#[derive(Serialize)]
struct Attributes {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
}

/// `<Unknown>` of `<Outputs>` / `<InitialUnknowns>` (1-based variable indices).
#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies")]
    dependencies: String,
    #[serde(rename = "@dependenciesKind", skip_serializing_if = "Option::is_none")]
    dependencies_kind: Option<String>,
}

fn variable(v: &Variable) -> ScalarVariable<'_> {
    let attributes = Attributes {
        unit: v.unit,
        display_unit: v.display_unit,
        start: v.start.map(value_text),
        min: v.min.map(value_text),
        max: v.max.map(value_text),
    };
    ScalarVariable {
        name: &v.name,
        value_reference: v.vr,
        causality: v.causality.name(),
        variability: v.variability.name(),
        initial: match v.causality {
            Causality::Parameter => Some("exact"),
            Causality::Output => Some("calculated"),
            _ => None,
        },
        description: &v.description,
        value: match v.kind {
            Kind::Real => Type::Real(attributes),
            Kind::Integer => Type::Integer(attributes),
            Kind::Boolean => Type::Boolean(attributes),
            Kind::String => Type::String(attributes),
        },
    }
}

/// The `modelDescription.xml` text of a scene's interface, as committed in `modelDescription/`
/// (no generation date, so the copies are reproducible).
pub fn model_description(iface: &Interface) -> String {
    model_description_generated(iface, None)
}

/// The same text with `generationDateAndTime` (ISO 8601 UTC, e.g. `2026-12-17T09:00:00Z`):
/// what a packed FMU carries. The date is outside the GUID's canonical text.
pub fn model_description_generated(iface: &Interface, generation_date: Option<&str>) -> String {
    let scene = &iface.scene;
    let name = &scene.name;
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <!--\n  The FMI 2.0 interface of the quatbeam scene \"{name}\", generated from scenes/{name}.xml by\n  \
         src/fmi/fmi2/model_description.rs. Do not edit: change the scene file and run `cargo xtask interfaces`.\n  \
         The FMU computes this same interface from its resources/scene.xml at fmi2Instantiate and refuses a\n  \
         guid that differs (the guid is a hash of the interface: every variable with its attributes).\n-->\n"
    );
    let root = ModelDescription {
        fmi_version: "2.0",
        model_name: format!("quatbeam.{name}"),
        guid: &iface.guid,
        description: &scene.description,
        author: "quatbeam developers",
        version: quatbeam_scene::VERSION,
        copyright: "quatbeam developers",
        license: "MIT OR Apache-2.0",
        generation_tool: format!("quatbeam {}", quatbeam_scene::VERSION),
        generation_date,
        variable_naming_convention: "structured",
        number_of_event_indicators: 0,
    };
    s += &one_attribute_per_line(&element("fmiModelDescription", &root), "", ">");
    s += "\n\n";
    s += &one_attribute_per_line(&element("CoSimulation", &CO_SIMULATION), "  ", "/>");
    s += "\n\n";
    s += &units_categories_experiment(iface);
    s += "  <ModelVariables>\n";
    for (i, v) in iface.variables.iter().enumerate() {
        s += &format!("    <!-- {} -->{}\n", i + 1, element("ScalarVariable", &variable(v)));
    }
    s += "  </ModelVariables>\n\n  <ModelStructure>\n    <Outputs>\n";
    let outputs: Vec<usize> = (0..iface.variables.len()).filter(|&i| iface.variables[i].causality == Causality::Output).collect();
    for &i in &outputs {
        s += &format!(
            "      {}\n",
            element("Unknown", &Unknown { index: i + 1, dependencies: String::new(), dependencies_kind: None })
        );
    }
    s += "    </Outputs>\n    <InitialUnknowns>\n";
    s += "      <!-- the consistent initial acceleration M a0 = F(t0) - Fint(t0) depends on the load inputs set in initialization mode; every other output at t0 does not -->\n";
    for &i in &outputs {
        let deps = iface.initial_dependencies(i);
        let unknown = Unknown {
            index: i + 1,
            dependencies: deps.iter().map(|d| (d + 1).to_string()).collect::<Vec<_>>().join(" "),
            dependencies_kind: (!deps.is_empty()).then(|| vec!["dependent"; deps.len()].join(" ")),
        };
        s += &format!("      {}\n", element("Unknown", &unknown));
    }
    s += "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    /// The interfaces carry the library's version (the scene compiler's is kept equal).
    #[test]
    fn version_is_the_crate_version() {
        assert_eq!(quatbeam_scene::VERSION, env!("CARGO_PKG_VERSION"));
    }

    /// A packed FMU's text is the committed one plus its generation date, one attribute; the
    /// generation tool names the release.
    #[test]
    fn the_generation_date_is_one_attribute_outside_the_copies() {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/cantilever.xml")).unwrap();
        let iface = Interface::from_scene_text(&text).unwrap();
        let plain = model_description(&iface);
        let dated = model_description_generated(&iface, Some("2026-12-17T09:00:00Z"));
        assert!(!plain.contains("generationDateAndTime"));
        assert_eq!(dated.replacen("\n  generationDateAndTime=\"2026-12-17T09:00:00Z\"", "", 1), plain);
        assert!(plain.contains(&format!("\n  generationTool=\"quatbeam {}\"", env!("CARGO_PKG_VERSION"))), "{plain}");
        assert!(plain.contains(&format!("\n  version=\"{}\"", env!("CARGO_PKG_VERSION"))));
    }

    /// Each committed modelDescription/<scene>.xml is the text its scene file generates.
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
            let md = root.join("modelDescription").join(format!("{}.xml", iface.scene.name));
            let committed = std::fs::read_to_string(&md).unwrap_or_default();
            assert!(
                committed == model_description(&iface),
                "{} is stale (or missing): run `cargo xtask interfaces`",
                md.display()
            );
        }
    }
}
