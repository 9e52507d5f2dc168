//! A cross-section, `<section>`, in one of three forms:
//!
//! - the short form: its stiffness (EA, GA2, GA3, GJ, EI2, EI3) and, all or none, its mass
//!   data (rhoA, rhoJ1..3), each a parameter;
//! - material and shape: E, G or nu, rho (optional) and a `shape` (circle, tube, rectangle)
//!   with its dimensions, each a parameter, the resultants derived from them when the model
//!   is set up (so one parameter, a diameter or E, changes every resultant consistently);
//! - a section table along the span: `<row>` stations inline or a CSV `file` next to the
//!   scene (`table.rs`), each station a full 6x6 stiffness and mass matrix or the short form,
//!   with its initial twist. Table entries are data of the scene, not parameters (the GUID
//!   covers them).

use crate::error::{Entity, SceneError, Violation, R};
use crate::params::{field, identifier, label, Builder, Rule, P};
use crate::table::{table, RawRow, Table};
use serde::Deserialize;

/// `<section>`: short form, material and shape, or a table (inline rows or a file).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawSection {
    #[serde(rename = "@name")]
    pub name: Option<String>,
    #[serde(rename = "@EA")]
    pub ea: Option<String>,
    #[serde(rename = "@GA2")]
    pub ga2: Option<String>,
    #[serde(rename = "@GA3")]
    pub ga3: Option<String>,
    #[serde(rename = "@GJ")]
    pub gj: Option<String>,
    #[serde(rename = "@EI2")]
    pub ei2: Option<String>,
    #[serde(rename = "@EI3")]
    pub ei3: Option<String>,
    #[serde(rename = "@rhoA")]
    pub rho_a: Option<String>,
    #[serde(rename = "@rhoJ1")]
    pub rho_j1: Option<String>,
    #[serde(rename = "@rhoJ2")]
    pub rho_j2: Option<String>,
    #[serde(rename = "@rhoJ3")]
    pub rho_j3: Option<String>,
    /// Material and shape: Young's modulus.
    #[serde(rename = "@E")]
    pub e: Option<String>,
    /// Shear modulus (or `nu`).
    #[serde(rename = "@G")]
    pub g: Option<String>,
    /// Poisson's ratio (or `G`).
    #[serde(rename = "@nu")]
    pub nu: Option<String>,
    /// Density.
    #[serde(rename = "@rho")]
    pub rho: Option<String>,
    /// circle, tube or rectangle.
    #[serde(rename = "@shape")]
    pub shape: Option<String>,
    /// Outer diameter of a circle or tube.
    #[serde(rename = "@diameter")]
    pub diameter: Option<String>,
    /// Wall thickness of a tube.
    #[serde(rename = "@thickness")]
    pub thickness: Option<String>,
    /// Side of a rectangle along section axis 2.
    #[serde(rename = "@width")]
    pub width: Option<String>,
    /// Side of a rectangle along section axis 3.
    #[serde(rename = "@height")]
    pub height: Option<String>,
    /// A section table in a CSV file next to the scene file.
    #[serde(rename = "@file")]
    pub file: Option<String>,
    /// Axis convention of the table's matrices: quatbeam (default) or beamdyn.
    #[serde(rename = "@convention")]
    pub convention: Option<String>,
    /// Inline table rows (stations).
    #[serde(rename = "row", default)]
    pub rows: Vec<RawRow>,
}

/// The shape of a section given by material and shape (dimensions are parameters).
#[derive(Clone, Debug, PartialEq)]
pub enum CrossShape {
    /// Solid circle of this diameter.
    Circle { diameter: P },
    /// Circular tube: outer diameter and wall thickness.
    Tube { diameter: P, thickness: P },
    /// Solid rectangle: side along section axis 2 (width) and along axis 3 (height).
    Rectangle { width: P, height: P },
}

/// The shear modulus, or Poisson's ratio from which it follows (G = E / (2 (1 + nu))).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shear {
    G(P),
    Nu(P),
}

/// What a section's data are.
#[derive(Clone, Debug, PartialEq)]
pub enum SectionForm {
    /// EA, GA2, GA3, GJ, EI2, EI3 and (absent: a massless, static-only section) rhoA, rhoJ1..3.
    Diagonal { stiffness: [P; 6], mass: Option<[P; 4]> },
    /// E, G or nu, rho (absent: massless) and a shape.
    Material { e: P, shear: Shear, rho: Option<P>, shape: CrossShape },
    /// Stations along the segment (fractions 0..1), each a matrix or short-form section.
    Table(Table),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Section {
    pub name: Option<String>,
    pub form: SectionForm,
}

impl Section {
    /// Whether the section has mass data (a dynamic scene needs it on every section).
    pub fn has_mass(&self) -> bool {
        match &self.form {
            SectionForm::Diagonal { mass, .. } => mass.is_some(),
            SectionForm::Material { rho, .. } => rho.is_some(),
            SectionForm::Table(t) => t.has_mass,
        }
    }
}

/// Which form the attributes of `<section>` ask for.
fn form_of(s: &RawSection, at: &Entity) -> R<&'static str> {
    let short =
        [&s.ea, &s.ga2, &s.ga3, &s.gj, &s.ei2, &s.ei3, &s.rho_a, &s.rho_j1, &s.rho_j2, &s.rho_j3].iter().any(|a| a.is_some());
    let material =
        [&s.e, &s.g, &s.nu, &s.rho, &s.shape, &s.diameter, &s.thickness, &s.width, &s.height].iter().any(|a| a.is_some());
    let tabled = s.file.is_some() || !s.rows.is_empty() || s.convention.is_some();
    match (short, material, tabled) {
        (true, false, false) => Ok("short"),
        (false, true, false) => Ok("material"),
        (false, false, true) => Ok("table"),
        (false, false, false) => Err(SceneError::rule(at.clone(), Violation::NoSectionForm)),
        _ => Err(SceneError::rule(at.clone(), Violation::SeveralSectionForms)),
    }
}

/// A section in one of its forms; `read_file` gives the text of a table file next to the scene.
pub(crate) fn section(
    b: &mut Builder,
    s: &RawSection,
    k: usize,
    single_section: bool,
    before: &[Section],
    read_file: &dyn Fn(&str) -> R<String>,
) -> R<Section> {
    match &s.name {
        Some(n) if before.iter().any(|x| x.name.as_ref() == Some(n)) => {
            identifier("section", n)?;
            return Err(SceneError::TwoNamed { kinds: "sections", name: n.clone() });
        }
        Some(n) => identifier("section", n)?,
        None if !single_section => return Err(SceneError::UnnamedSection),
        None => {}
    }
    let at = Entity::Section(label(&s.name, k));
    b.align();
    let form = match form_of(s, &at)? {
        "short" => short_form(b, s, &at)?,
        "material" => material_form(b, s, &at)?,
        _ => SectionForm::Table(table(s, &at, read_file)?),
    };
    Ok(Section { name: s.name.clone(), form })
}

fn short_form(b: &mut Builder, s: &RawSection, at: &Entity) -> R<SectionForm> {
    let prefix = s.name.as_deref();
    let of = prefix.map(|n| format!(" of section {n}")).unwrap_or_default();
    let need = |v: &Option<String>, a: &'static str| v.clone().ok_or_else(|| SceneError::rule(at.clone(), Violation::Missing(a)));
    let n_unit = field(Some("N"), Some("kN"), Rule::Positive);
    let m_unit = field(Some("N.m2"), None, Rule::Positive);
    let shear = |axis: u8| format!("Shear stiffness along section axis {axis}, shear coefficient included{of} (> 0)");
    let stiffness = [
        b.real(Builder::name(prefix, "EA"), &need(&s.ea, "EA")?, &n_unit, format!("Axial stiffness E A{of} (> 0)"))?,
        b.real(Builder::name(prefix, "GA2"), &need(&s.ga2, "GA2")?, &n_unit, shear(2))?,
        b.real(Builder::name(prefix, "GA3"), &need(&s.ga3, "GA3")?, &n_unit, shear(3))?,
        b.real(Builder::name(prefix, "GJ"), &need(&s.gj, "GJ")?, &m_unit, format!("Torsional stiffness G J{of} (> 0)"))?,
        b.real(
            Builder::name(prefix, "EI2"),
            &need(&s.ei2, "EI2")?,
            &m_unit,
            format!("Bending stiffness about section axis 2{of} (> 0)"),
        )?,
        b.real(
            Builder::name(prefix, "EI3"),
            &need(&s.ei3, "EI3")?,
            &m_unit,
            format!("Bending stiffness about section axis 3{of} (> 0)"),
        )?,
    ];
    let masses = [&s.rho_a, &s.rho_j1, &s.rho_j2, &s.rho_j3];
    let mass = match masses.iter().filter(|m| m.is_some()).count() {
        0 => None,
        4 => {
            let text = |m: &Option<String>| m.clone().unwrap_or_default();
            let rho_a = b.real(
                Builder::name(prefix, "rhoA"),
                &text(&s.rho_a),
                &field(Some("kg/m"), None, Rule::Mass),
                format!("Mass per unit length{of} (> 0 in dynamic mode, >= 0 in static mode)"),
            )?;
            let kgm = field(Some("kg.m"), None, Rule::Mass);
            let j1 = b.real(
                Builder::name(prefix, "rhoJ1"),
                &text(&s.rho_j1),
                &kgm,
                format!("Torsional mass moment of inertia per unit length{of} (> 0 in dynamic mode, >= 0 in static mode)"),
            )?;
            let j2 = b.real(
                Builder::name(prefix, "rhoJ2"),
                &text(&s.rho_j2),
                &kgm,
                format!("Mass moment of inertia per unit length about section axis 2{of} (> 0 in dynamic mode)"),
            )?;
            let j3 = b.real(
                Builder::name(prefix, "rhoJ3"),
                &text(&s.rho_j3),
                &kgm,
                format!("Mass moment of inertia per unit length about section axis 3{of} (> 0 in dynamic mode)"),
            )?;
            Some([rho_a, j1, j2, j3])
        }
        _ => return Err(SceneError::rule(at.clone(), Violation::PartialMass)),
    };
    Ok(SectionForm::Diagonal { stiffness, mass })
}

/// Material and shape: every datum a parameter (the resultants follow at set-up).
fn material_form(b: &mut Builder, s: &RawSection, at: &Entity) -> R<SectionForm> {
    let prefix = s.name.as_deref();
    let of = prefix.map(|n| format!(" of section {n}")).unwrap_or_default();
    let need = |v: &Option<String>, a: &'static str| v.clone().ok_or_else(|| SceneError::rule(at.clone(), Violation::Missing(a)));
    let shape_name = need(&s.shape, "shape")?;
    let pa = field(Some("Pa"), Some("GPa"), Rule::Positive);
    let e = b.real(Builder::name(prefix, "E"), &need(&s.e, "E")?, &pa, format!("Young's modulus{of} (> 0)"))?;
    let shear = match (&s.g, &s.nu) {
        (Some(g), None) => Shear::G(b.real(Builder::name(prefix, "G"), g, &pa, format!("Shear modulus{of} (> 0)"))?),
        (None, Some(nu)) => Shear::Nu(b.real(
            Builder::name(prefix, "nu"),
            nu,
            &field(None, None, Rule::Range(-0.999, 0.5)),
            format!("Poisson's ratio{of}, from -0.999 to 0.5 (G = E / (2 (1 + nu)))"),
        )?),
        (Some(_), Some(_)) => return Err(SceneError::rule(at.clone(), Violation::BothGAndNu)),
        (None, None) => return Err(SceneError::rule(at.clone(), Violation::Missing("G or nu"))),
    };
    let rho = match &s.rho {
        Some(t) => Some(b.real(
            Builder::name(prefix, "rho"),
            t,
            &field(Some("kg/m3"), None, Rule::Mass),
            format!("Density{of} (> 0 in dynamic mode, >= 0 in static mode)"),
        )?),
        None => None,
    };
    let length = field(Some("m"), Some("mm"), Rule::Positive);
    let mut dim = |a: &Option<String>, n: &'static str, what: String| -> R<P> {
        b.real(Builder::name(prefix, n), &need(a, n)?, &length, what)
    };
    let unused = |attrs: &[(&Option<String>, &'static str)]| -> R<()> {
        match attrs.iter().find(|(a, _)| a.is_some()) {
            Some((_, n)) => Err(SceneError::rule(at.clone(), Violation::NotForShape { attribute: n, shape: shape_name.clone() })),
            None => Ok(()),
        }
    };
    let shape = match shape_name.as_str() {
        "circle" => {
            unused(&[(&s.thickness, "thickness"), (&s.width, "width"), (&s.height, "height")])?;
            CrossShape::Circle { diameter: dim(&s.diameter, "diameter", format!("Diameter of the solid circle{of} (> 0)"))? }
        }
        "tube" => {
            unused(&[(&s.width, "width"), (&s.height, "height")])?;
            let diameter = dim(&s.diameter, "diameter", format!("Outer diameter of the tube{of} (> 0)"))?;
            let thickness =
                dim(&s.thickness, "thickness", format!("Wall thickness of the tube{of} (> 0, at most half the diameter)"))?;
            CrossShape::Tube { diameter, thickness }
        }
        "rectangle" => {
            unused(&[(&s.diameter, "diameter"), (&s.thickness, "thickness")])?;
            let width = dim(&s.width, "width", format!("Side of the rectangle along section axis 2{of} (> 0)"))?;
            let height = dim(&s.height, "height", format!("Side of the rectangle along section axis 3{of} (> 0)"))?;
            CrossShape::Rectangle { width, height }
        }
        other => return Err(SceneError::rule(at.clone(), Violation::Shape(other.to_owned()))),
    };
    Ok(SectionForm::Material { e, shear, rho, shape })
}
