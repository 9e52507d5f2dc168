//! The elements and the layout both `modelDescription.xml` writers share (FMI 2.0 and 3.0 have
//! the same `<UnitDefinitions>`, `<LogCategories>` and `<DefaultExperiment>`): serde types
//! rendered by quick-xml, one element a line, the root and capability attributes one a line.

use crate::fmi::LOG_CATEGORIES;
use quatbeam_scene::interface::{number, Interface};
use serde::Serialize;

/// `<Unit>` of `<UnitDefinitions>`.
#[derive(Serialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base_unit: BaseUnit,
    #[serde(rename = "DisplayUnit")]
    display_units: Vec<DisplayUnit>,
}

/// `<BaseUnit>`: the SI exponents (absent = 0).
#[derive(Default, Serialize)]
pub struct BaseUnit {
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
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: &'static str,
}

/// `<Category>` of `<LogCategories>`.
#[derive(Serialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: &'static str,
    #[serde(rename = "@description")]
    pub description: &'static str,
}

#[derive(Serialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", skip_serializing_if = "Option::is_none")]
    pub start_time: Option<String>,
    #[serde(rename = "@stopTime", skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<String>,
    #[serde(rename = "@stepSize", skip_serializing_if = "Option::is_none")]
    pub step_size: Option<String>,
}

/// A unit of the scene compiler as `<Unit>`.
pub fn unit(u: &quatbeam_scene::UnitDef) -> Unit {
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

/// One element as XML text (attributes in double quotes, `&<>"` escaped).
pub fn element<T: Serialize>(name: &str, value: &T) -> String {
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
pub fn one_attribute_per_line(empty_element: &str, indent: &str, close: &str) -> String {
    let inner = empty_element.trim_start_matches('<').trim_end_matches("/>");
    let mut parts = inner.split_once(' ').map(|(tag, attrs)| (tag, attrs.split("\" "))).into_iter().flat_map(|(tag, attrs)| {
        std::iter::once(tag.to_owned()).chain(attrs.map(|a| if a.ends_with('"') { a.to_owned() } else { format!("{a}\"") }))
    });
    let tag = parts.next().unwrap_or_default();
    let attrs: Vec<String> = parts.map(|a| format!("\n{indent}  {a}")).collect();
    format!("{indent}<{tag}{}{close}", attrs.concat())
}

/// `<UnitDefinitions>`, `<LogCategories>` and `<DefaultExperiment>` (if the scene has one) of
/// a scene's interface, indented, with a blank line after each.
pub fn units_categories_experiment(iface: &Interface) -> String {
    let mut s = "  <UnitDefinitions>\n".to_owned();
    for u in iface.units() {
        s += &format!("    {}\n", element("Unit", &unit(u)));
    }
    s += "  </UnitDefinitions>\n\n  <LogCategories>\n";
    for &(name, description) in LOG_CATEGORIES {
        s += &format!("    {}\n", element("Category", &Category { name, description }));
    }
    s += "  </LogCategories>\n\n";
    let e = &iface.scene.experiment;
    if e.start.is_some() || e.stop.is_some() || e.step.is_some() {
        let de =
            DefaultExperiment { start_time: e.start.map(number), stop_time: e.stop.map(number), step_size: e.step.map(number) };
        s += &format!("  {}\n\n", element("DefaultExperiment", &de));
    }
    s
}
