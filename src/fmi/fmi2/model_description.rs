//! The FMI 2.0 `modelDescription.xml` of a scene, written with serde from its version-neutral
//! [`Interface`]: one `Serialize` type per element of the schema, rendered by quick-xml's
//! serializer, and the house layout around them (root and `<CoSimulation>` attributes one per
//! line, one line per unit, category, variable and unknown, blank lines between sections,
//! the numbering comments). `cargo xtask` packs this text; the FMU does not need it at run
//! time (it compares GUIDs, which hash the interface).

use crate::fmi::{LOG_CATEGORIES, MODEL_IDENTIFIER};
use quatbeam_scene::interface::{number, value_text, Causality, Interface, Kind, Variable};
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

/// `<Unit>` of `<UnitDefinitions>`.
#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base_unit: BaseUnit,
    #[serde(rename = "DisplayUnit")]
    display_units: Vec<DisplayUnit>,
}

/// `<BaseUnit>`: the SI exponents (absent = 0).
#[derive(Default, Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    a: Option<i32>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none")]
    k: Option<i32>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none")]
    mol: Option<i32>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none")]
    cd: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    rad: Option<i32>,
}

#[derive(Serialize)]
struct DisplayUnit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: &'static str,
}

/// `<Category>` of `<LogCategories>`.
#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime", skip_serializing_if = "Option::is_none")]
    start_time: Option<String>,
    #[serde(rename = "@stopTime", skip_serializing_if = "Option::is_none")]
    stop_time: Option<String>,
    #[serde(rename = "@stepSize", skip_serializing_if = "Option::is_none")]
    step_size: Option<String>,
}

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

/// One element as XML text (attributes in double quotes, `&<>"` escaped).
fn element<T: Serialize>(name: &str, value: &T) -> String {
    let mut s = String::new();
    let mut ser = quick_xml::se::Serializer::with_root(&mut s, Some(name)).expect("a valid element name");
    ser.set_quote_level(quick_xml::se::QuoteLevel::Partial);
    // only strings, numbers and Booleans: writing into a String cannot fail
    value.serialize(ser).expect("a model description element serializes");
    s
}

/// An empty element with its attributes one per line, indented by `indent`; `close` ends it
/// (`>` to open the element, `/>` to close it). Attribute values are escaped, so `" ` only
/// occurs between two attributes.
fn one_attribute_per_line(empty_element: &str, indent: &str, close: &str) -> String {
    let inner = empty_element.trim_start_matches('<').trim_end_matches("/>");
    let mut parts = inner.split_once(' ').map(|(tag, attrs)| (tag, attrs.split("\" "))).into_iter().flat_map(|(tag, attrs)| {
        std::iter::once(tag.to_owned()).chain(attrs.map(|a| if a.ends_with('"') { a.to_owned() } else { format!("{a}\"") }))
    });
    let tag = parts.next().unwrap_or_default();
    let attrs: Vec<String> = parts.map(|a| format!("\n{indent}  {a}")).collect();
    format!("{indent}<{tag}{}{close}", attrs.concat())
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

fn unit(u: &quatbeam_scene::UnitDef) -> Unit {
    let mut base = BaseUnit::default();
    for &(k, e) in u.base {
        let slot = match k {
            "kg" => &mut base.kg,
            "m" => &mut base.m,
            "s" => &mut base.s,
            "A" => &mut base.a,
            "K" => &mut base.k,
            "mol" => &mut base.mol,
            "cd" => &mut base.cd,
            _ => &mut base.rad,
        };
        *slot = Some(e);
    }
    Unit {
        name: u.name,
        base_unit: base,
        display_units: u.display.iter().map(|&(name, factor)| DisplayUnit { name, factor }).collect(),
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
    s += "\n\n  <UnitDefinitions>\n";
    for u in iface.units() {
        s += &format!("    {}\n", element("Unit", &unit(u)));
    }
    s += "  </UnitDefinitions>\n\n  <LogCategories>\n";
    for &(name, description) in LOG_CATEGORIES {
        s += &format!("    {}\n", element("Category", &Category { name, description }));
    }
    s += "  </LogCategories>\n\n";
    let e = &scene.experiment;
    if e.start.is_some() || e.stop.is_some() || e.step.is_some() {
        let de =
            DefaultExperiment { start_time: e.start.map(number), stop_time: e.stop.map(number), step_size: e.step.map(number) };
        s += &format!("  {}\n\n", element("DefaultExperiment", &de));
    }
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
            let iface = Interface::from_scene_text(&std::fs::read_to_string(&f).unwrap())
                .unwrap_or_else(|e| panic!("{}: {e}", f.display()));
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
