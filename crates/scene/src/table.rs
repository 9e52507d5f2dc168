//! A section table along a segment: stations (rows) at fractions `eta` of the segment, each
//! with a 6x6 stiffness and a 6x6 mass matrix in the material frame (or the short form
//! EA..rhoJ3) and an initial twist; given inline (`<row>` elements of `<section>`) or as a CSV
//! file next to the scene (`<section file="..." convention="beamdyn"/>`).
//!
//! Matrices are kept in quatbeam's order: strains (Gamma1 extension, Gamma2, Gamma3 shear,
//! K1 torsion, K2, K3 bending), velocities (v1, v2, v3, w1, w2, w3), axis 1 along the beam.
//! `convention="beamdyn"` reads BeamDyn's order (axis 3 along the beam: shear 1, shear 2,
//! extension 3, bending 1, bending 2, torsion 3) and BeamDyn's twist sign, converted here,
//! once ([`convert`]). Every row is checked with a message naming the row (file line) and
//! what is wrong: stations strictly increasing from 0 to 1, stiffness symmetric (relative
//! 1e-6) and positive definite, mass symmetric and positive definite with the rigid-section
//! form (m I, the centre-of-mass coupling skew, no offset along the beam axis).

use crate::error::{Entity, RowProblem, SceneError, Violation, R};
use serde::Deserialize;

/// `<row>`: one station of an inline table.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawRow {
    #[serde(rename = "@eta")]
    pub eta: Option<String>,
    #[serde(rename = "@twist")]
    pub twist: Option<String>,
    /// 36 numbers, row-major.
    #[serde(rename = "@stiffness")]
    pub stiffness: Option<String>,
    /// 36 numbers, row-major.
    #[serde(rename = "@mass")]
    pub mass: Option<String>,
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
}

/// A 6x6 matrix, row-major.
pub type Mat6 = [[f64; 6]; 6];

/// The axis order a table's matrices are written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// Axis 1 along the beam: (extension, shear 2, shear 3, torsion, bending 2, bending 3).
    Quatbeam,
    /// OpenFAST BeamDyn's: axis 3 along the beam, (shear 1, shear 2, extension 3, bending 1,
    /// bending 2, torsion 3); permuted on reading.
    BeamDyn,
}

impl Convention {
    pub fn name(self) -> &'static str {
        match self {
            Convention::Quatbeam => "quatbeam",
            Convention::BeamDyn => "beamdyn",
        }
    }
}

/// One station of a table, in quatbeam's order.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Fraction of the segment's length (0 at its start, 1 at its end).
    pub eta: f64,
    /// Initial twist of the section axes about the reference line (rad).
    pub twist: f64,
    /// Sectional stiffness (symmetric, positive definite).
    pub stiffness: Mat6,
    /// Sectional mass per length (symmetric, positive definite, rigid-section form).
    pub mass: Mat6,
}

/// A checked section table.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// The CSV file it was read from (a name next to the scene file), if any.
    pub file: Option<String>,
    /// The convention it was written in (its matrices are kept in quatbeam's).
    pub convention: Convention,
    /// Whether the rows carry mass (a table without is massless: static scenes only, its
    /// mass matrices zero).
    pub has_mass: bool,
    pub rows: Vec<Row>,
}

impl Table {
    /// Every number of the table in one line (what the interface's GUID covers).
    pub fn canonical_text(&self) -> String {
        let mut t = format!("convention={} mass={} rows={}", self.convention.name(), self.has_mass, self.rows.len());
        for r in &self.rows {
            t.push_str(&format!(" | {:x} {:x}", r.eta.to_bits(), r.twist.to_bits()));
            for x in r.stiffness.iter().chain(&r.mass).flatten() {
                t.push_str(&format!(" {:x}", x.to_bits()));
            }
        }
        t
    }
}

/// Where BeamDyn's index of each quatbeam strain (or velocity) component sits: quatbeam's
/// (extension 1, shear 2, shear 3, torsion 1, bending 2, bending 3) are BeamDyn's (extension 3,
/// shear 1, shear 2, torsion 3, bending 1, bending 2). Axes (1, 2, 3) of quatbeam are BeamDyn's
/// (3, 1, 2): a cyclic relabelling, a proper rotation, so no sign changes.
pub const BEAMDYN_INDEX: [usize; 6] = [2, 0, 1, 5, 3, 4];

/// A BeamDyn-ordered 6x6 matrix in quatbeam's order: `Q[i][j] = B[p[i]][p[j]]`.
pub fn from_beamdyn(b: &Mat6) -> Mat6 {
    let p = BEAMDYN_INDEX;
    let mut q = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            q[i][j] = b[p[i]][p[j]];
        }
    }
    q
}

/// A row written in `convention` in quatbeam's: BeamDyn's matrices permuted
/// ([`from_beamdyn`]) and its twist negated (BeamDyn's input twist turns the section about
/// minus its axis 3, the reference line: its reader stores the negated value as the
/// right-handed rotation angle, BeamDyn's `kp_coordinate(:,4) = -twist`), quatbeam's kept.
/// The one place where a convention is applied.
pub fn convert(convention: Convention, twist: f64, stiffness: Mat6, mass: Option<Mat6>) -> (f64, Mat6, Option<Mat6>) {
    match convention {
        Convention::Quatbeam => (twist, stiffness, mass),
        Convention::BeamDyn => (-twist, from_beamdyn(&stiffness), mass.map(|m| from_beamdyn(&m))),
    }
}

/// A diagonal matrix.
fn diag(d: [f64; 6]) -> Mat6 {
    let mut m = [[0.0; 6]; 6];
    for i in 0..6 {
        m[i][i] = d[i];
    }
    m
}

/// Whether `m` is positive definite (Cholesky with pivots above round-off of its scale).
fn positive_definite(m: &Mat6) -> bool {
    let scale = (0..6).map(|i| m[i][i].abs()).fold(0.0, f64::max);
    if scale.is_nan() || scale <= 0.0 {
        return false;
    }
    let mut l = [[0.0; 6]; 6];
    for j in 0..6 {
        let (done, _) = l[j].split_at(j);
        let d = m[j][j] - done.iter().map(|x| x * x).sum::<f64>();
        if d.is_nan() || d <= 1e-13 * scale {
            return false;
        }
        let pivot = d.sqrt();
        l[j][j] = pivot;
        for i in j + 1..6 {
            let s = m[i][j] - l[i][..j].iter().zip(&l[j][..j]).map(|(a, b)| a * b).sum::<f64>();
            l[i][j] = s / pivot;
        }
    }
    true
}

/// Checks symmetry (relative 1e-6 of the diagonal scale) and returns the symmetric part.
fn symmetric(m: &Mat6, matrix: &'static str) -> Result<Mat6, RowProblem> {
    let mut s = *m;
    for i in 0..6 {
        for j in i + 1..6 {
            let (a, b) = (m[i][j], m[j][i]);
            let scale = (m[i][i].abs() * m[j][j].abs()).sqrt().max(a.abs()).max(b.abs());
            if (a - b).abs() > 1e-6 * scale {
                return Err(RowProblem::NotSymmetric { matrix, i: i + 1, j: j + 1, a, b });
            }
            s[i][j] = 0.5 * (a + b);
            s[j][i] = s[i][j];
        }
    }
    Ok(s)
}

/// The rigid-section form of a mass matrix (quatbeam order): translational block m I with
/// m > 0, the coupling block -m [c]x skew-symmetric with c1 = 0 (the centre of mass lies in
/// the section plane), and the whole matrix positive definite.
fn check_mass(m: &Mat6) -> Result<(), RowProblem> {
    let mass = m[0][0];
    if mass.is_nan() || mass <= 0.0 {
        return Err(RowProblem::MassNotPositive(mass));
    }
    let tol = 1e-6 * mass;
    let pairs = || (0..3).flat_map(|i| (0..3).map(move |j| (i, j)));
    if pairs().any(|(i, j)| (m[i][j] - if i == j { mass } else { 0.0 }).abs() > tol) {
        return Err(RowProblem::MassForm("the translational block must be the mass per length times the identity"));
    }
    let scale = (mass * (0..6).map(|i| m[i][i].abs()).fold(0.0, f64::max)).sqrt();
    for (i, j) in pairs() {
        {
            if (m[i][3 + j] + m[j][3 + i]).abs() > 1e-6 * scale.max(1e-300) {
                return Err(RowProblem::MassForm(
                    "the coupling of velocity and angular velocity must be skew (mass times the centre-of-mass offset)",
                ));
            }
        }
    }
    if m[1][5].abs() > 1e-6 * scale.max(1e-300) {
        return Err(RowProblem::MassForm("the centre of mass must lie in the section plane (no offset along axis 1)"));
    }
    if !positive_definite(m) {
        return Err(RowProblem::NotPositiveDefinite { matrix: "mass" });
    }
    Ok(())
}

/// A row's matrices checked (symmetric part kept) and the station order.
fn check_row(
    eta: f64,
    twist: f64,
    stiffness: Mat6,
    mass: Option<Mat6>,
    prev: Option<f64>,
    first: bool,
) -> Result<Row, RowProblem> {
    if !(0.0..=1.0).contains(&eta) {
        return Err(RowProblem::EtaOutside(eta));
    }
    if first && eta != 0.0 {
        return Err(RowProblem::FirstNotAtStart(eta));
    }
    if let Some(p) = prev {
        if eta <= p {
            return Err(RowProblem::NotIncreasing { eta, previous: p });
        }
    }
    let stiffness = symmetric(&stiffness, "stiffness")?;
    if !positive_definite(&stiffness) {
        return Err(RowProblem::NotPositiveDefinite { matrix: "stiffness" });
    }
    let mass = match mass {
        Some(m) => {
            let m = symmetric(&m, "mass")?;
            check_mass(&m)?;
            m
        }
        None => [[0.0; 6]; 6],
    };
    Ok(Row { eta, twist, stiffness, mass })
}

/// The numbers of a text (whitespace or commas), each finite.
fn numbers(text: &str) -> Result<Vec<f64>, RowProblem> {
    text.split(|c: char| c.is_whitespace() || c == ',')
        .filter(|s| !s.is_empty())
        .map(|s| match s.trim().parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(RowProblem::NotANumber(s.to_owned())),
        })
        .collect()
}

fn mat6(v: &[f64]) -> Mat6 {
    let mut m = [[0.0; 6]; 6];
    for i in 0..6 {
        for j in 0..6 {
            m[i][j] = v[6 * i + j];
        }
    }
    m
}

/// Short form in matrices: stiffness diag(EA, GA2, GA3, GJ, EI2, EI3), mass
/// diag(rhoA, rhoA, rhoA, rhoJ1, rhoJ2, rhoJ3) (None without the four masses).
fn short_matrices(k: [f64; 6], m: Option<[f64; 4]>) -> (Mat6, Option<Mat6>) {
    (diag(k), m.map(|m| diag([m[0], m[0], m[0], m[1], m[2], m[3]])))
}

const SHORT: [&str; 10] = ["EA", "GA2", "GA3", "GJ", "EI2", "EI3", "rhoA", "rhoJ1", "rhoJ2", "rhoJ3"];

/// The table of `<section>` (inline rows or its file), checked.
pub(crate) fn table(s: &crate::section::RawSection, at: &Entity, read_file: &dyn Fn(&str) -> R<String>) -> R<Table> {
    let convention = match s.convention.as_deref() {
        None | Some("quatbeam") => Convention::Quatbeam,
        Some("beamdyn") => Convention::BeamDyn,
        Some(c) => return Err(SceneError::rule(at.clone(), Violation::Convention(c.to_owned()))),
    };
    if let Some(f) = &s.file {
        check_file_name(f, at)?;
    }
    let rows = match (&s.file, s.rows.is_empty()) {
        (Some(_), false) => return Err(SceneError::rule(at.clone(), Violation::FileAndRows)),
        (Some(f), true) => {
            let text = read_file(f)?;
            csv_rows(&text, f, convention, at)?
        }
        (None, false) => inline_rows(&s.rows, convention, at)?,
        (None, true) => return Err(SceneError::rule(at.clone(), Violation::EmptyTable)),
    };
    let (rows, has_mass) = rows;
    if rows.len() < 2 || rows.last().is_some_and(|r| r.eta != 1.0) {
        let last = rows.last().map_or(0.0, |r| r.eta);
        return Err(SceneError::rule(at.clone(), Violation::TableEnd(crate::interface::number(last))));
    }
    Ok(Table { file: s.file.clone(), convention, has_mass, rows })
}

/// A table file is a plain name next to the scene file (it is packed beside it into the FMU's
/// resources/).
fn check_file_name(f: &str, at: &Entity) -> R<()> {
    let plain = !f.is_empty()
        && f.chars().all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'))
        && !f.starts_with('.')
        && f != "scene.xml";
    if plain {
        Ok(())
    } else {
        Err(SceneError::rule(at.clone(), Violation::FileName(f.to_owned())))
    }
}

fn inline_rows(raw: &[RawRow], convention: Convention, at: &Entity) -> R<(Vec<Row>, bool)> {
    let mut rows: Vec<Row> = Vec::new();
    let mut has_mass = None;
    for (k, r) in raw.iter().enumerate() {
        let bad = |problem| {
            SceneError::rule(at.clone(), Violation::BadRow { row: format!("row {}", k + 1), problem: Box::new(problem) })
        };
        let one = |t: &Option<String>, what: &'static str| -> Result<f64, RowProblem> {
            let t = t.as_deref().ok_or(RowProblem::Missing(what))?;
            match numbers(t)?.as_slice() {
                [x] => Ok(*x),
                v => Err(RowProblem::Count { what, expected: 1, found: v.len() }),
            }
        };
        let matrix = |text: &String, what: &'static str| -> Result<Mat6, RowProblem> {
            let v = numbers(text)?;
            if v.len() != 36 {
                return Err(RowProblem::Count { what, expected: 36, found: v.len() });
            }
            Ok(mat6(&v))
        };
        let eta = one(&r.eta, "eta").map_err(bad)?;
        let twist = if r.twist.is_some() { one(&r.twist, "twist").map_err(bad)? } else { 0.0 };
        let stiff = [&r.ea, &r.ga2, &r.ga3, &r.gj, &r.ei2, &r.ei3];
        let masses = [&r.rho_a, &r.rho_j1, &r.rho_j2, &r.rho_j3];
        let short = stiff.iter().chain(&masses).any(|a| a.is_some());
        let (stiffness, mass) = match (&r.stiffness, short) {
            (Some(kt), false) => {
                (matrix(kt, "stiffness").map_err(bad)?, r.mass.as_ref().map(|m| matrix(m, "mass")).transpose().map_err(bad)?)
            }
            (None, true) if r.mass.is_none() => {
                let mut kv = [0.0; 6];
                for (i, t) in stiff.iter().enumerate() {
                    kv[i] = one(t, SHORT[i]).map_err(bad)?;
                }
                let mv = match masses.iter().filter(|m| m.is_some()).count() {
                    0 => None,
                    4 => {
                        let mut mv = [0.0; 4];
                        for (i, t) in masses.iter().enumerate() {
                            mv[i] = one(t, SHORT[6 + i]).map_err(bad)?;
                        }
                        Some(mv)
                    }
                    _ => return Err(bad(RowProblem::Missing("rhoA, rhoJ1, rhoJ2 and rhoJ3 (all or none)"))),
                };
                short_matrices(kv, mv)
            }
            _ => return Err(bad(RowProblem::Form)),
        };
        if *has_mass.get_or_insert(mass.is_some()) != mass.is_some() {
            return Err(bad(RowProblem::MassInSomeRows));
        }
        let (twist, stiffness, mass) = convert(convention, twist, stiffness, mass);
        let row = check_row(eta, twist, stiffness, mass, rows.last().map(|r| r.eta), k == 0).map_err(bad)?;
        rows.push(row);
    }
    Ok((rows, has_mass.unwrap_or(false)))
}

/// The columns a table file may have.
enum Columns {
    /// Column index of eta, twist (and its factor to rad), K11..K66 and M11..M66 (if given).
    Full { eta: usize, twist: Option<(usize, f64)>, k: Box<[usize; 36]>, m: Option<Box<[usize; 36]>> },
    /// Column index of eta, twist, EA..EI3 and rhoA..rhoJ3 (if given).
    Short { eta: usize, twist: Option<(usize, f64)>, k: [usize; 6], m: Option<[usize; 4]> },
}

fn columns(header: &[&str]) -> Result<Columns, RowProblem> {
    let find = |name: &str| header.iter().position(|h| *h == name);
    let mut known: Vec<String> = vec!["eta".into(), "twist".into(), "twist_deg".into()];
    let eta = find("eta").ok_or(RowProblem::Missing("eta"))?;
    let twist = match (find("twist"), find("twist_deg")) {
        (Some(_), Some(_)) => return Err(RowProblem::Column("twist and twist_deg".into())),
        (Some(i), None) => Some((i, 1.0)),
        (None, Some(i)) => Some((i, std::f64::consts::PI / 180.0)),
        (None, None) => None,
    };
    let mut all = |names: &[String]| -> Result<Option<Vec<usize>>, RowProblem> {
        let found: Vec<Option<usize>> = names.iter().map(|n| find(n)).collect();
        known.extend(names.iter().cloned());
        match found.iter().position(Option::is_none) {
            None => Ok(Some(found.into_iter().flatten().collect())),
            Some(_) if found.iter().all(Option::is_none) => Ok(None),
            Some(i) => Err(RowProblem::Column(format!("{} is missing", names[i]))),
        }
    };
    let matrix = |letter: &str| (0..36).map(|i| format!("{letter}{}{}", i / 6 + 1, i % 6 + 1)).collect::<Vec<_>>();
    let cols = if let Some(k) = all(&matrix("K"))? {
        let m = all(&matrix("M"))?;
        let k = Box::new(k.try_into().unwrap_or([0; 36]));
        Columns::Full { eta, twist, k, m: m.map(|m| Box::new(m.try_into().unwrap_or([0; 36]))) }
    } else {
        let names: Vec<String> = SHORT.iter().map(|s| (*s).to_owned()).collect();
        let k = all(&names[..6])?.ok_or_else(|| {
            RowProblem::Column(
                "give K11..K66 (and M11..M66) or EA, GA2, GA3, GJ, EI2, EI3 (and rhoA, rhoJ1, rhoJ2, rhoJ3)".into(),
            )
        })?;
        let m = all(&names[6..])?;
        Columns::Short { eta, twist, k: k.try_into().unwrap_or([0; 6]), m: m.map(|m| m.try_into().unwrap_or([0; 4])) }
    };
    if let Some(h) = header.iter().find(|h| !known.iter().any(|k| k == *h)) {
        return Err(RowProblem::Column(format!("{h} is not a column of a section table")));
    }
    Ok(cols)
}

/// The rows of a CSV table: comment lines (`#`) and blank lines skipped, a header naming the
/// columns, one station per line; messages name the file line.
fn csv_rows(text: &str, file: &str, convention: Convention, at: &Entity) -> R<(Vec<Row>, bool)> {
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let bad_at = |line: usize, station: Option<usize>, problem| {
        let row = match station {
            Some(s) => format!("{file} line {} (station {s})", line + 1),
            None => format!("{file} line {}", line + 1),
        };
        SceneError::rule(at.clone(), Violation::BadRow { row, problem: Box::new(problem) })
    };
    let Some((hl, header)) = lines.next() else {
        return Err(SceneError::rule(at.clone(), Violation::EmptyTable));
    };
    let header: Vec<&str> = header.split(',').map(str::trim).collect();
    let cols = columns(&header).map_err(|p| bad_at(hl, None, p))?;
    let has_mass = match &cols {
        Columns::Full { m, .. } => m.is_some(),
        Columns::Short { m, .. } => m.is_some(),
    };
    let mut rows: Vec<Row> = Vec::new();
    for (n, (line, l)) in lines.enumerate() {
        let bad = |p| bad_at(line, Some(n + 1), p);
        let fields: Vec<&str> = l.split(',').map(str::trim).collect();
        if fields.len() != header.len() {
            return Err(bad(RowProblem::Count { what: "columns", expected: header.len(), found: fields.len() }));
        }
        let v = fields
            .iter()
            .map(|f| match f.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(RowProblem::NotANumber((*f).to_owned())),
            })
            .collect::<Result<Vec<f64>, _>>()
            .map_err(bad)?;
        let (eta, twist) = match &cols {
            Columns::Full { eta, twist, .. } | Columns::Short { eta, twist, .. } => {
                (v[*eta], twist.map_or(0.0, |(c, f)| v[c] * f))
            }
        };
        let (stiffness, mass) = match &cols {
            Columns::Full { k, m, .. } => (mat6(&k.map(|c| v[c])), m.as_ref().map(|m| mat6(&m.map(|c| v[c])))),
            Columns::Short { k, m, .. } => short_matrices(k.map(|c| v[c]), m.map(|m| m.map(|c| v[c]))),
        };
        let (twist, stiffness, mass) = convert(convention, twist, stiffness, mass);
        let row = check_row(eta, twist, stiffness, mass, rows.last().map(|r| r.eta), n == 0).map_err(bad)?;
        rows.push(row);
    }
    Ok((rows, has_mass))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The permutation maps BeamDyn's NREL 5MW root section onto quatbeam's order: EA first,
    /// the shear stiffnesses next, GJ fourth, the bending stiffnesses last; an off-diagonal
    /// coupling moves with its row and column (BeamDyn's extension-twist K36 is quatbeam's K14).
    #[test]
    fn the_beamdyn_permutation_is_done_once_and_right() {
        let mut b = diag([9.72948e8, 9.72948e8, 9.72948e9, 1.81136e10, 1.811e10, 5.5644e9]);
        b[2][5] = 1.0e7;
        b[5][2] = 1.0e7;
        b[0][4] = -2.0e6; // shear 1 with bending about 2: quatbeam's shear 2 with bending 3
        b[4][0] = -2.0e6;
        let q = from_beamdyn(&b);
        let d: Vec<f64> = (0..6).map(|i| q[i][i]).collect();
        assert_eq!(d, vec![9.72948e9, 9.72948e8, 9.72948e8, 5.5644e9, 1.81136e10, 1.811e10]);
        assert_eq!((q[0][3], q[3][0]), (1.0e7, 1.0e7));
        assert_eq!((q[1][5], q[5][1]), (-2.0e6, -2.0e6));
        let nonzero = q.iter().flatten().filter(|x| **x != 0.0).count();
        assert_eq!(nonzero, 10);
        // a permutation: applying its inverse gives the matrix back
        let mut back = [[0.0; 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                back[BEAMDYN_INDEX[i]][BEAMDYN_INDEX[j]] = q[i][j];
            }
        }
        assert_eq!(back, b);
    }

    #[test]
    fn positive_definiteness_and_symmetry() {
        let mut k = diag([1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert!(positive_definite(&k));
        k[0][3] = 2.1; // k11 k44 = 4 < 2.1^2
        k[3][0] = 2.1;
        assert!(!positive_definite(&k));
        k[3][0] = 2.0;
        assert_eq!(symmetric(&k, "stiffness"), Err(RowProblem::NotSymmetric { matrix: "stiffness", i: 1, j: 4, a: 2.1, b: 2.0 }));
    }
}
