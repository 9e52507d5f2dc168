//! The accuracy table, `<accuracy>`: what `cargo xtask tune` measured for the scene at its
//! nominal parameters, one `<level>` per requested error (elements per segment, order,
//! maxStep, stepTolerance, the measured error, the work and the CPU of the run), and the
//! parameter `accuracy` that selects the cheapest row meeting a requested error when the
//! model is set up (0: the discretisation as given). docs/tuning.md.
//!
//! ```xml
//! <accuracy horizon="1" point="tip" inputs="tip.force.y=30 tip.force.z=-80" reference="...">
//!   <level error="1e-2" elements="4" order="2" maxStep="0.001" stepTolerance="0"
//!          measuredError="4.73e-3" work="1.2e6" cpu="0.05"/>
//! </accuracy>
//! ```

use crate::error::{Entity, SceneError, Violation, R};
use crate::geometry::MAX_ELEMENTS;
use crate::interface::number;
use crate::params::{field, Builder, Rule, P};
use crate::solver::{MIN_MAX_STEP, STEP_TOLERANCE_RANGE};
use serde::Deserialize;
use std::fmt;

/// `<accuracy>` as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawAccuracy {
    #[serde(rename = "@horizon")]
    pub horizon: Option<String>,
    #[serde(rename = "@point")]
    pub point: Option<String>,
    #[serde(rename = "@inputs")]
    pub inputs: Option<String>,
    #[serde(rename = "@reference")]
    pub reference: Option<String>,
    #[serde(rename = "level", default)]
    pub levels: Vec<RawLevel>,
}

/// `<level>` as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RawLevel {
    #[serde(rename = "@error")]
    pub error: Option<String>,
    #[serde(rename = "@elements")]
    pub elements: Option<String>,
    #[serde(rename = "@order")]
    pub order: Option<String>,
    #[serde(rename = "@maxStep")]
    pub max_step: Option<String>,
    #[serde(rename = "@stepTolerance")]
    pub step_tolerance: Option<String>,
    #[serde(rename = "@measuredError")]
    pub measured_error: Option<String>,
    #[serde(rename = "@work")]
    pub work: Option<String>,
    #[serde(rename = "@cpu")]
    pub cpu: Option<String>,
}

/// One row: the discretisation chosen for an error level and what it measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    /// The requested error (of the observed point, over the scene's total length).
    pub error: f64,
    /// Elements of every segment, in file order.
    pub elements: Vec<i32>,
    pub order: i32,
    /// Largest internal step (s).
    pub max_step: f64,
    /// 0: fixed steps of maxStep; else error-controlled steps at this tolerance.
    pub step_tolerance: f64,
    /// The error measured against the study's reference.
    pub measured_error: f64,
    /// The deterministic work measure of the run (xtask/src/tune.rs): orders the rows.
    pub work: f64,
    /// CPU seconds of the run, for information (the commit it was measured at is in `reference`).
    pub cpu: Option<f64>,
}

/// The checked table and its parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Accuracy {
    /// The horizon of the study (s).
    pub horizon: f64,
    /// The port whose position the error measures.
    pub point: String,
    /// Inputs held at these values during the study (`name=value`), as written.
    pub inputs: Vec<(String, f64)>,
    /// How the reference was made and when (free text).
    pub reference: String,
    pub levels: Vec<Level>,
    /// The parameter `accuracy`: the requested error, 0 = the discretisation as given.
    pub param: P,
}

impl Accuracy {
    /// The cheapest row (least work) whose level is at most `requested`, if any.
    pub fn select(&self, requested: f64) -> Option<&Level> {
        self.levels.iter().filter(|l| l.error <= requested).min_by(|a, b| a.work.total_cmp(&b.work))
    }

    /// The levels, loosest first, as text for messages ("1e-2, 1e-3").
    pub fn levels_text(&self) -> String {
        let mut e: Vec<f64> = self.levels.iter().map(|l| l.error).collect();
        e.sort_by(|a, b| b.total_cmp(a));
        e.iter().map(|x| number(*x)).collect::<Vec<_>>().join(", ")
    }

    /// The behavioural data for the interface's canonical text (the GUID follows the rows).
    pub fn canonical_text(&self) -> String {
        let rows: Vec<String> = self
            .levels
            .iter()
            .map(|l| {
                let el: Vec<String> = l.elements.iter().map(|n| n.to_string()).collect();
                format!(
                    "[error={} elements={} order={} maxStep={} stepTolerance={} work={}]",
                    number(l.error),
                    el.join(" "),
                    l.order,
                    number(l.max_step),
                    number(l.step_tolerance),
                    number(l.work)
                )
            })
            .collect();
        rows.join(" ")
    }
}

/// What is wrong with the accuracy table (the attribute, where it is one).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AccuracyProblem {
    /// A datum that is not a finite number (attribute, text).
    NotANumber(&'static str, String),
    /// A datum outside its range (attribute, text, the range in words).
    Outside(&'static str, String, &'static str),
    /// The row is missing this attribute.
    Missing(&'static str),
    /// Not one element count per segment.
    ElementCount { segments: usize, found: usize },
    /// measuredError above the row's error.
    NotMet { error: String, measured: String },
    /// Two rows for the same error level.
    SameLevel(String),
    /// `point` names no port.
    UnknownPoint(String),
    /// An `inputs` entry that is not `name=number`.
    Input(String),
    /// A table without rows.
    Empty,
}

impl AccuracyProblem {
    /// The attribute the problem is in, for the error's place in the file.
    pub(crate) fn attribute(&self) -> Option<&'static str> {
        match self {
            AccuracyProblem::NotANumber(a, _) | AccuracyProblem::Outside(a, ..) => Some(a),
            AccuracyProblem::ElementCount { .. } => Some("elements"),
            AccuracyProblem::NotMet { .. } => Some("measuredError"),
            AccuracyProblem::SameLevel(_) => Some("error"),
            AccuracyProblem::UnknownPoint(_) => Some("point"),
            AccuracyProblem::Input(_) => Some("inputs"),
            AccuracyProblem::Missing(_) | AccuracyProblem::Empty => None,
        }
    }
}

impl fmt::Display for AccuracyProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AccuracyProblem::NotANumber(a, t) => write!(f, "{a} = {t:?} is not a finite number"),
            AccuracyProblem::Outside(a, t, range) => write!(f, "{a} = {t} must be {range}"),
            AccuracyProblem::Missing(a) => write!(f, "{a} is missing"),
            AccuracyProblem::ElementCount { segments, found } => write!(
                f,
                "elements gives {found} count{} but the beam has {segments} segment{}: give one count per segment, in file order",
                if *found == 1 { "" } else { "s" },
                if *segments == 1 { "" } else { "s" }
            ),
            AccuracyProblem::NotMet { error, measured } => {
                write!(f, "measuredError = {measured} is above the level's error = {error}: the row does not meet its level")
            }
            AccuracyProblem::SameLevel(e) => write!(f, "a second row for error = {e}"),
            AccuracyProblem::UnknownPoint(p) => write!(f, "point = {p:?} names no port"),
            AccuracyProblem::Input(t) => write!(f, "inputs entry {t:?} must be name=number"),
            AccuracyProblem::Empty => f.write_str("the table has no <level> rows"),
        }
    }
}

fn rule(at: Entity, p: AccuracyProblem) -> SceneError {
    SceneError::rule(at, Violation::Accuracy(p))
}

fn real(at: &Entity, name: &'static str, text: &str) -> R<f64> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(rule(at.clone(), AccuracyProblem::NotANumber(name, text.to_owned()))),
    }
}

fn within(at: &Entity, name: &'static str, text: &str, ok: impl Fn(f64) -> bool, range: &'static str) -> R<f64> {
    let x = real(at, name, text)?;
    if ok(x) {
        Ok(x)
    } else {
        Err(rule(at.clone(), AccuracyProblem::Outside(name, text.trim().to_owned(), range)))
    }
}

fn level(at: &Entity, raw: &RawLevel, segments: usize) -> R<Level> {
    let need = |v: &Option<String>, name: &'static str| -> R<String> {
        v.clone().ok_or_else(|| rule(at.clone(), AccuracyProblem::Missing(name)))
    };
    let error = within(at, "error", &need(&raw.error, "error")?, |x| x > 0.0 && x < 1.0, "in (0, 1)")?;
    let elements_text = need(&raw.elements, "elements")?;
    let elements = elements_text
        .split_whitespace()
        .map(|t| match t.parse::<i32>() {
            Ok(n) if (1..=MAX_ELEMENTS).contains(&n) => Ok(n),
            _ => Err(rule(at.clone(), AccuracyProblem::Outside("elements", t.to_owned(), "whole numbers from 1 to 10000"))),
        })
        .collect::<R<Vec<i32>>>()?;
    if elements.len() != segments {
        return Err(rule(at.clone(), AccuracyProblem::ElementCount { segments, found: elements.len() }));
    }
    let order_text = need(&raw.order, "order")?;
    let order = match order_text.trim().parse::<i32>() {
        Ok(n) if (1..=6).contains(&n) => n,
        _ => return Err(rule(at.clone(), AccuracyProblem::Outside("order", order_text, "a whole number from 1 to 6"))),
    };
    let max_step = within(at, "maxStep", &need(&raw.max_step, "maxStep")?, |x| x >= MIN_MAX_STEP, "at least 1e-9 s")?;
    let step_tolerance = match &raw.step_tolerance {
        Some(t) => within(
            at,
            "stepTolerance",
            t,
            |x| x == 0.0 || (1e-12..=STEP_TOLERANCE_RANGE.1).contains(&x),
            "0 (fixed steps) or from 1e-12 to 0.1",
        )?,
        None => 0.0,
    };
    let measured_text = need(&raw.measured_error, "measuredError")?;
    let measured_error = within(at, "measuredError", &measured_text, |x| x >= 0.0, ">= 0")?;
    if measured_error > error {
        return Err(rule(at.clone(), AccuracyProblem::NotMet { error: number(error), measured: measured_text.trim().into() }));
    }
    let work = within(at, "work", &need(&raw.work, "work")?, |x| x > 0.0, "> 0")?;
    let cpu = raw.cpu.as_deref().map(|t| within(at, "cpu", t, |x| x >= 0.0, ">= 0 s")).transpose()?;
    Ok(Level { error, elements, order, max_step, step_tolerance, measured_error, work, cpu })
}

/// `<accuracy>`: the rows checked against the scene (segments, ports), and the parameter
/// `accuracy` (start value 0).
pub(crate) fn accuracy(b: &mut Builder, raw: Option<&RawAccuracy>, segments: usize, ports: &[String]) -> R<Option<Accuracy>> {
    let Some(raw) = raw else { return Ok(None) };
    let at = Entity::Accuracy;
    let horizon = match &raw.horizon {
        Some(t) => within(&at, "horizon", t, |x| x > 0.0, "> 0 s")?,
        None => return Err(rule(at, AccuracyProblem::Missing("horizon"))),
    };
    let point = raw.point.clone().ok_or_else(|| rule(at.clone(), AccuracyProblem::Missing("point")))?;
    if !ports.contains(&point) {
        return Err(rule(at, AccuracyProblem::UnknownPoint(point)));
    }
    let inputs = raw
        .inputs
        .as_deref()
        .unwrap_or("")
        .split_whitespace()
        .map(|e| {
            let bad = || rule(Entity::Accuracy, AccuracyProblem::Input(e.to_owned()));
            let (name, value) = e.split_once('=').ok_or_else(bad)?;
            let x = value.parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(bad)?;
            if name.is_empty() {
                return Err(bad());
            }
            Ok((name.to_owned(), x))
        })
        .collect::<R<Vec<_>>>()?;
    if raw.levels.is_empty() {
        return Err(rule(at, AccuracyProblem::Empty));
    }
    let mut levels: Vec<Level> = Vec::new();
    for (k, rl) in raw.levels.iter().enumerate() {
        let here = Entity::AccuracyLevel(k + 1);
        let l = level(&here, rl, segments)?;
        if levels.iter().any(|o| o.error == l.error) {
            return Err(rule(here, AccuracyProblem::SameLevel(number(l.error))));
        }
        levels.push(l);
    }
    b.align();
    let param = b.real(
        "accuracy".into(),
        "0",
        &field(None, None, Rule::Range(0.0, 1.0)),
        format!(
            "Requested error (the {point} position over the beam's length, over {} s, at the nominal parameters and inputs; docs/tuning.md): the cheapest discretisation of the scene's accuracy table whose level is at most it replaces elements, order, maxStep and stepTolerance; 0 = use them as given. Levels: {}",
            number(horizon),
            {
                let mut e: Vec<f64> = levels.iter().map(|l| l.error).collect();
                e.sort_by(|a, b| b.total_cmp(a));
                e.iter().map(|x| number(*x)).collect::<Vec<_>>().join(", ")
            }
        ),
    )?;
    Ok(Some(Accuracy { horizon, point, inputs, reference: raw.reference.clone().unwrap_or_default(), levels, param }))
}

/// `text` with its `<accuracy>` element replaced by `table` (or `table` inserted before
/// `</scene>`), every other byte kept. `table` is the element's text without indentation of
/// its first line; it is indented by two spaces.
pub fn write_table(text: &str, table: &str) -> String {
    let indented: String = table.lines().map(|l| format!("  {l}")).collect::<Vec<_>>().join("\n");
    if let (Some(start), Some(end)) = (text.find("<accuracy"), text.find("</accuracy>")) {
        let line_start = text[..start].rfind('\n').map_or(0, |i| i + 1);
        let indent_only = text[line_start..start].chars().all(|c| c == ' ' || c == '\t');
        let from = if indent_only { line_start } else { start };
        return format!("{}{}{}", &text[..from], indented, &text[end + "</accuracy>".len()..]);
    }
    match text.rfind("</scene>") {
        Some(close) => format!("{}{}\n{}", &text[..close], indented, &text[close..]),
        None => format!("{text}{indented}\n"),
    }
}

/// The `<accuracy>` element of `a` (without its parameter) as scene-file text.
pub fn table_xml(horizon: f64, point: &str, inputs: &[(String, f64)], reference: &str, levels: &[Level]) -> String {
    let esc = |s: &str| s.replace('&', "&amp;").replace('"', "&quot;").replace('<', "&lt;").replace('>', "&gt;");
    let inputs: Vec<String> = inputs.iter().map(|(n, x)| format!("{n}={}", number(*x))).collect();
    let mut t = format!(
        "<accuracy horizon=\"{}\" point=\"{}\" inputs=\"{}\"\n          reference=\"{}\">\n",
        number(horizon),
        esc(point),
        inputs.join(" "),
        esc(reference)
    );
    for l in levels {
        let el: Vec<String> = l.elements.iter().map(|n| n.to_string()).collect();
        t.push_str(&format!(
            "  <level error=\"{}\" elements=\"{}\" order=\"{}\" maxStep=\"{}\" stepTolerance=\"{}\" measuredError=\"{:.3e}\" work=\"{:.0}\"{}/>\n",
            number(l.error),
            el.join(" "),
            l.order,
            number(l.max_step),
            number(l.step_tolerance),
            l.measured_error,
            l.work,
            l.cpu.map(|c| format!(" cpu=\"{c:.4}\"")).unwrap_or_default()
        ));
    }
    t.push_str("</accuracy>");
    t
}

#[cfg(test)]
mod tests {
    use crate::{parse, Entity, SceneError, Violation};

    /// The default scene without its own accuracy table.
    fn cantilever() -> String {
        let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/cantilever.xml")).unwrap();
        match (text.find("  <accuracy"), text.find("</accuracy>\n")) {
            (Some(a), Some(b)) => format!("{}{}", &text[..a], &text[b + "</accuracy>\n".len()..]),
            _ => text,
        }
    }

    const TABLE: &str = r#"<accuracy horizon="1" point="tip" inputs="tip.force.y=30 tip.force.z=-80" reference="r">
    <level error="1e-2" elements="4" order="2" maxStep="0.001" stepTolerance="0" measuredError="4.7e-3" work="1000" cpu="0.05"/>
    <level error="1e-3" elements="4" order="3" maxStep="0.000125" measuredError="7.4e-4" work="5000"/>
  </accuracy>
</scene>"#;

    fn with(table: &str) -> String {
        cantilever().replacen("</scene>", table, 1)
    }

    #[test]
    fn a_table_parses_and_selects_the_cheapest_row_meeting_a_request() {
        let s = parse(&with(TABLE)).unwrap();
        let a = s.accuracy.as_ref().unwrap();
        assert_eq!(s.params[a.param].name, "accuracy");
        assert_eq!(a.point, "tip");
        assert_eq!(a.inputs, vec![("tip.force.y".to_owned(), 30.0), ("tip.force.z".to_owned(), -80.0)]);
        assert_eq!(a.select(1e-2).map(|l| l.order), Some(2));
        assert_eq!(a.select(5e-3).map(|l| l.order), Some(3), "the 1e-2 row does not promise 5e-3");
        assert_eq!(a.select(1e-3).map(|l| l.order), Some(3));
        assert!(a.select(1e-4).is_none());
        assert_eq!(a.levels_text(), "0.01, 1e-3");
        // the parameter comes last: every other value reference stays
        let plain = parse(&cantilever()).unwrap();
        assert_eq!(s.params.len(), plain.params.len() + 1);
        assert_eq!(&s.params[..plain.params.len()], &plain.params[..]);
    }

    #[test]
    fn table_errors_are_located_and_in_words() {
        for (from, to, expect) in [
            (
                "elements=\"4\" order=\"2\"",
                "elements=\"4 4\" order=\"2\"",
                "<accuracy> row 1: elements gives 2 counts but the beam has 1 segment",
            ),
            ("elements=\"4\" order=\"2\"", "elements=\"4 4\" order=\"2\"", "(line 27, column 25)"),
            ("order=\"3\"", "order=\"9\"", "<accuracy> row 2: order = 9 must be a whole number from 1 to 6"),
            (
                "measuredError=\"7.4e-4\"",
                "measuredError=\"2e-3\"",
                "row 2: measuredError = 2e-3 is above the level's error = 1e-3",
            ),
            ("error=\"1e-3\"", "error=\"1e-2\"", "row 2: a second row for error = 0.01"),
            ("point=\"tip\"", "point=\"tail\"", "<accuracy>: point = \"tail\" names no port"),
            ("maxStep=\"0.000125\"", "maxStep=\"x\"", "row 2: maxStep = \"x\" is not a finite number"),
            ("tip.force.z=-80", "tip.force.z", "inputs entry \"tip.force.z\" must be name=number"),
            (" work=\"5000\"", "", "row 2: work is missing"),
        ] {
            let text = with(TABLE).replacen(from, to, 1);
            let msg = parse(&text).expect_err(expect).to_string();
            assert!(msg.contains(expect), "{msg}\n  expected: {expect}");
        }
        let err = parse(&with(TABLE).replacen("order=\"3\"", "order=\"9\"", 1)).unwrap_err();
        assert!(matches!(err.unlocated(), SceneError::Rule { at: Entity::AccuracyLevel(2), rule: Violation::Accuracy(_) }));
        let msg = parse(&with(TABLE).replacen("horizon=\"1\"", "horizn=\"1\"", 1)).unwrap_err().to_string();
        assert!(msg.contains("unknown attribute horizn on <accuracy>") && msg.contains("did you mean horizon?"), "{msg}");
    }
}
