//! Why a scene file is refused: one typed value per rule, with the entity, attribute and
//! value at fault. `Display` gives the message a user reads (the FMU logs it at
//! instantiation, `cargo xtask` prints it).

use std::fmt;

/// The result of checking a scene file.
pub(crate) type R<T> = Result<T, SceneError>;

/// The element of the scene file an error is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Entity {
    /// The scene as a whole (messages name what is missing themselves).
    Scene,
    Geometry,
    /// A segment by its name, or its 1-based position if it has none.
    Segment(String),
    /// A section by its name, or its 1-based position if it has none.
    Section(String),
    Discretisation,
    Solver,
    /// `<environment>`.
    Environment,
    /// An output station by its name.
    Station(String),
    /// A line load by its name.
    LineLoad(String),
    /// A port by its name.
    Port(String),
    /// The scene's whole-beam `<outputs>`.
    Outputs,
    /// The accuracy table, `<accuracy>`.
    Accuracy,
    /// A row of the accuracy table, by its 1-based position.
    AccuracyLevel(usize),
}

impl fmt::Display for Entity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Entity::Scene => f.write_str("the scene"),
            Entity::Geometry => f.write_str("<geometry>"),
            Entity::Segment(s) => write!(f, "segment {s}"),
            Entity::Section(s) => write!(f, "section {s}"),
            Entity::Discretisation => f.write_str("discretisation"),
            Entity::Solver => f.write_str("solver"),
            Entity::Environment => f.write_str("<environment>"),
            Entity::Station(s) => write!(f, "station {s}"),
            Entity::LineLoad(s) => write!(f, "line load {s}"),
            Entity::Port(p) => write!(f, "port {p}"),
            Entity::Outputs => f.write_str("<outputs>"),
            Entity::Accuracy => f.write_str("<accuracy>"),
            Entity::AccuracyLevel(k) => write!(f, "<accuracy> row {k}"),
        }
    }
}

/// What is wrong with the text of a numeric or Boolean datum.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ValueProblem {
    /// Not this many numbers.
    Count(usize),
    /// This token is not a number.
    NotANumber(String),
    /// This token is a number but not finite.
    NotFinite(String),
    NotAnInteger,
    NotABoolean,
}

/// A rule of the format that an entity breaks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Violation {
    /// A required attribute is absent.
    Missing(&'static str),
    /// More than one of axis, rotation, frame.
    SeveralFrames,
    /// The first segment states a frame (it takes the one of `<geometry>`).
    FirstSegmentFrame,
    /// `bend` on a straight segment.
    BendOnStraight,
    /// `curvature` on an arc.
    CurvatureOnArc,
    /// An arc without `bend`.
    ArcWithoutBend,
    /// Neither length nor radius and angle.
    NoShape,
    /// Some but not all of rhoA, rhoJ1..3.
    PartialMass,
    /// A segment names a section that does not exist.
    UnknownSection(String),
    /// A segment does not name its section although there are several.
    SectionNotNamed,
    /// `placement` is not a known node placement.
    Placement(String),
    /// `scheme` is not a known time scheme.
    Scheme(String),
    /// maxStep on a static scene without mass.
    MaxStepWithoutMass,
    /// `at` is not a node the scene has.
    At(String),
    /// Two ports on one node (the other port).
    SameNode(String),
    /// `support` is not free, clamped or driven.
    Support(String),
    /// `<drive>` on a port that is not a driven support.
    DriveWithoutDrivenSupport,
    /// `<load>` on a supported port.
    LoadOnSupport,
    /// `<load>` without force or moment.
    EmptyLoad,
    /// An output name that does not exist, with the ones that do.
    UnknownOutput { token: String, known: Vec<&'static str> },
    /// An output listed twice.
    OutputTwice(String),
    /// `solver.spatialErrorEstimate` on a beam supported at both ends.
    SpatialEstimateNeedsFreeEnd,
    /// A second `<outputs>` in the global frame.
    SecondGlobalOutputs,
    /// A second `<outputs relativeTo=...>`.
    SecondRelativeOutputs,
    /// A relative output that only exists in the global frame.
    NotRelative(&'static str),
    /// A reaction output at a port that is not supported.
    ReactionAtFreePort(&'static str),
    /// A velocity output of a driven support (it is the input).
    DrivenVelocityOutput(&'static str),
    /// `relativeTo` names no port.
    UnknownRelative(String),
    /// `relativeTo` names the port itself.
    RelativeToItself,
    /// A schedule with neither a table (times, values) nor a ramp, or both.
    ScheduleShape,
    /// start/duration given with a table.
    ScheduleStartWithTable,
    /// A table whose times and values differ in number (or are empty).
    ScheduleLengths { times: usize, values: usize },
    /// A table time not after the one before it.
    ScheduleTimesOrder(String, String),
    /// A ramp of zero or negative duration.
    ScheduleDuration(String),
    /// An unknown ramp kind.
    ScheduleRamp(String),
    /// A scheduled quantity the port has no input for.
    ScheduleQuantity(&'static str),
    /// An arc bending about material axis 1 (the beam's own axis: a twist, not a bend).
    BendAlongAxis,
    /// A segment whose start frame turns the beam back onto the segment before it.
    FoldBack(String),
    /// A schedule without any amplitude.
    ScheduleEmpty,
    /// `<shape points>` is not a whole number from 2 to 1000.
    ShapePoints(String),
    /// `<shape resultants>` is not true or false.
    ShapeResultants(String),
    /// A `<section>` with none of the forms' attributes.
    NoSectionForm,
    /// A `<section>` mixing the attributes of several forms.
    SeveralSectionForms,
    /// Both G and nu.
    BothGAndNu,
    /// `shape` is not circle, tube or rectangle.
    Shape(String),
    /// A dimension the shape does not have.
    NotForShape { attribute: &'static str, shape: String },
    /// `convention` is not quatbeam or beamdyn.
    Convention(String),
    /// A table both in a file and inline.
    FileAndRows,
    /// A table without rows.
    EmptyTable,
    /// The last station is not at 1 (or there is only one); the last eta, as text.
    TableEnd(String),
    /// A table file name that is not a plain name next to the scene.
    FileName(String),
    /// A table row (`row`: which, e.g. "row 3" or "blade.csv line 5 (station 3)") is wrong.
    BadRow { row: String, problem: Box<RowProblem> },
    /// Both `damping` and `mu`.
    DampingAndMu,
    /// `at` of a station or line load is not a fraction list / arc length the format has.
    StationAt(String),
    /// A line load's stations are not increasing fractions from 0 to 1.
    LineLoadStations(String),
    /// The accuracy table (crates/scene/src/accuracy.rs).
    Accuracy(crate::accuracy::AccuracyProblem),
}

/// What is wrong with one row (station) of a section table.
#[derive(Clone, Debug, PartialEq)]
pub enum RowProblem {
    /// A datum the row needs is absent.
    Missing(&'static str),
    /// Not this many numbers.
    Count {
        what: &'static str,
        expected: usize,
        found: usize,
    },
    /// A field that is not a (finite) number.
    NotANumber(String),
    /// Neither the full matrices (stiffness, mass) nor the short form (EA .. rhoJ3), or both.
    Form,
    /// A header problem (a column missing or unknown).
    Column(String),
    /// eta outside 0..1.
    EtaOutside(f64),
    /// The first station is not at 0.
    FirstNotAtStart(f64),
    /// eta not above the previous station's.
    NotIncreasing {
        eta: f64,
        previous: f64,
    },
    /// Entry (i, j) differs from (j, i) (1-based).
    NotSymmetric {
        matrix: &'static str,
        i: usize,
        j: usize,
        a: f64,
        b: f64,
    },
    NotPositiveDefinite {
        matrix: &'static str,
    },
    /// The mass per length is not positive.
    MassNotPositive(f64),
    /// The mass matrix is not of the rigid-section form (what is wrong).
    MassForm(&'static str),
    /// Some rows have mass data and others not.
    MassInSomeRows,
}

/// Values in a row problem are finite numbers read from the table (never NaN), so equality is total.
impl Eq for RowProblem {}

impl fmt::Display for RowProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = |x: &f64| crate::interface::number(*x);
        match self {
            RowProblem::Missing(w) => write!(f, "{w} is missing"),
            RowProblem::Count { what, expected, found } => write!(f, "{expected} {what} expected, {found} found"),
            RowProblem::NotANumber(s) => write!(f, "{s:?} is not a finite number"),
            RowProblem::Form => f.write_str(
                "give either stiffness and mass (36 numbers each, row-major) or the short form EA, GA2, GA3, GJ, EI2, EI3, rhoA, rhoJ1, rhoJ2, rhoJ3",
            ),
            RowProblem::Column(s) => write!(f, "header: {s}"),
            RowProblem::EtaOutside(e) => write!(f, "eta = {} must be a fraction of the segment, from 0 to 1", n(e)),
            RowProblem::FirstNotAtStart(e) => write!(f, "the first station must be at eta = 0 (the segment's start), not {}", n(e)),
            RowProblem::NotIncreasing { eta, previous } => {
                write!(f, "eta = {} must be greater than the previous station's {}", n(eta), n(previous))
            }
            RowProblem::NotSymmetric { matrix, i, j, a, b } => write!(
                f,
                "the {matrix} matrix is not symmetric: entry ({i}, {j}) = {} but ({j}, {i}) = {}",
                n(a),
                n(b)
            ),
            RowProblem::NotPositiveDefinite { matrix } => {
                write!(f, "the {matrix} matrix is not positive definite (a deformation or motion would cost no energy, or gain it)")
            }
            RowProblem::MassNotPositive(m) => write!(f, "the mass per length (entry (1, 1)) = {} must be > 0", n(m)),
            RowProblem::MassForm(w) => write!(f, "the mass matrix is not that of a rigid section: {w}"),
            RowProblem::MassInSomeRows => {
                f.write_str("give mass data in every row or in none (a table without mass is for static scenes)")
            }
        }
    }
}

impl fmt::Display for Violation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Violation::Missing(a) => write!(f, "{a} is missing"),
            Violation::SeveralFrames => f.write_str("give at most one of axis, rotation, frame"),
            Violation::FirstSegmentFrame => {
                f.write_str("the first segment takes its frame from <geometry> (axis, rotation or frame there)")
            }
            Violation::BendOnStraight => f.write_str("bend belongs to an arc (radius and angle)"),
            Violation::CurvatureOnArc => f.write_str("an arc takes radius, angle and bend, not curvature"),
            Violation::ArcWithoutBend => f.write_str("an arc needs bend (the material axis it bends about)"),
            Violation::NoShape => f.write_str("give either length (straight) or radius and angle (arc)"),
            Violation::PartialMass => {
                f.write_str("give all of rhoA, rhoJ1, rhoJ2, rhoJ3 or none (a massless, static-only section)")
            }
            Violation::UnknownSection(n) => write!(f, "section {n:?} is not defined"),
            Violation::SectionNotNamed => f.write_str("name its section (there are several)"),
            Violation::Placement(p) => write!(f, "placement = {p:?} must be equispaced or lobatto"),
            Violation::Scheme(s) => write!(f, "scheme = {s:?} must be midpoint (0) or beta-gamma (1)"),
            Violation::MaxStepWithoutMass => f.write_str("maxStep is meaningless for a massless static scene"),
            Violation::At(at) => write!(
                f,
                "at = {at:?} must be start, end, <segment>.start or <segment>.end (segments are named by their name attribute)"
            ),
            Violation::SameNode(other) => write!(f, "sits on the same node as port {other}"),
            Violation::Support(s) => write!(f, "support = {s:?} must be free, clamped or driven"),
            Violation::DriveWithoutDrivenSupport => f.write_str("<drive> needs support=\"driven\""),
            Violation::LoadOnSupport => f.write_str("a load on a supported node acts on the support, not the beam"),
            Violation::EmptyLoad => f.write_str("<load> needs force and/or moment (their start values)"),
            Violation::UnknownOutput { token, known } => write!(f, "unknown output {token:?} (one of {})", known.join(", ")),
            Violation::OutputTwice(t) => write!(f, "output {t} listed twice"),
            Violation::SpatialEstimateNeedsFreeEnd => f.write_str(
                "solver.spatialErrorEstimate needs a free beam end (it estimates the error of that end's position); both ends are supported"
            ),
            Violation::SecondGlobalOutputs => f.write_str("one <outputs> in the global frame only"),
            Violation::SecondRelativeOutputs => f.write_str("one <outputs relativeTo=...> only"),
            Violation::NotRelative(q) => {
                write!(f, "relative outputs are position, velocity, orientation, angularVelocity (not {q})")
            }
            Violation::ReactionAtFreePort(q) => write!(f, "the reaction {q} exists only at a supported port"),
            Violation::DrivenVelocityOutput(q) => write!(f, "{q} of a driven support is its input, not an output"),
            Violation::UnknownRelative(o) => write!(f, "relativeTo = {o:?} names no port"),
            Violation::RelativeToItself => f.write_str("relativeTo names the port itself"),
            Violation::ScheduleShape => {
                f.write_str("a <schedule> takes either times and values (a table) or ramp and duration (a smooth ramp)")
            }
            Violation::ScheduleStartWithTable => {
                f.write_str("start and duration belong to a ramp; a table gives its times in times")
            }
            Violation::ScheduleLengths { times, values } => {
                write!(f, "the schedule has {times} times and {values} values; give one value per time (at least one)")
            }
            Violation::ScheduleTimesOrder(a, b) => write!(f, "the schedule's times must increase ({a} is followed by {b})"),
            Violation::ScheduleDuration(d) => write!(f, "the schedule's ramp duration = {d} must be > 0"),
            Violation::ScheduleRamp(r) => write!(f, "ramp = \"{r}\" must be cosine or cycloidal"),
            Violation::ScheduleQuantity(q) => write!(
                f,
                "a scheduled {q} needs {}",
                if q.starts_with('v') || q.starts_with('a') { "support=\"driven\" on the port" } else { "a <load> on the port" }
            ),
            Violation::BendAlongAxis => f.write_str(
                "bend is along the beam's own axis (material axis 1): an arc bends about axis 2 or 3; a twist is pretwist",
            ),
            Violation::FoldBack(before) => write!(
                f,
                "its start frame turns the beam back by 180 degrees onto {before}: the segments would lie on each other"
            ),
            Violation::ScheduleEmpty => {
                f.write_str("a <schedule> needs the amplitude it multiplies: force, moment, velocity or angularVelocity")
            }
            Violation::ShapePoints(p) => write!(f, "<shape points = {p:?}> must be a whole number from 2 to 1000"),
            Violation::ShapeResultants(r) => write!(f, "<shape resultants = {r:?}> must be true or false"),
            Violation::NoSectionForm => f.write_str(
                "give the short form (EA .. EI3, rhoA .. rhoJ3), material and shape (E, G or nu, rho, shape and its dimensions) or a table (file, or <row> stations)",
            ),
            Violation::SeveralSectionForms => f.write_str(
                "mixes the attributes of several forms: give the short form, material and shape, or a table, not several",
            ),
            Violation::BothGAndNu => f.write_str("give G or nu, not both"),
            Violation::Shape(s) => write!(f, "shape = {s:?} must be circle, tube or rectangle"),
            Violation::NotForShape { attribute, shape } => write!(f, "{attribute} is not a dimension of a {shape}"),
            Violation::Convention(c) => write!(f, "convention = {c:?} must be quatbeam or beamdyn"),
            Violation::FileAndRows => f.write_str("give the table in a file or as <row> stations, not both"),
            Violation::EmptyTable => f.write_str("the section table has no stations"),
            Violation::TableEnd(e) => {
                write!(f, "the last station must be at eta = 1 (the segment's end), not {e}: a table needs stations at 0 and 1")
            }
            Violation::FileName(n) => write!(
                f,
                "file = {n:?} must be a plain file name next to the scene file (letters, digits, '-', '_', '.'; no folders)"
            ),
            Violation::BadRow { row, problem } => write!(f, "{row}: {problem}"),
            Violation::DampingAndMu => f.write_str("give damping (one time constant) or mu (six), not both"),
            Violation::StationAt(a) => write!(f, "at = {a:?} must be a fraction of the beam's length from 0 to 1"),
            Violation::LineLoadStations(a) => {
                write!(f, "at = {a:?} must list at least two increasing fractions of the beam's length from 0 to 1")
            }
            Violation::Accuracy(p) => write!(f, "{p}"),
        }
    }
}

/// Why a scene file does not compile.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SceneError {
    /// A reader's message that has no plainer form here.
    Xml(String),
    /// Not well-formed XML.
    Syntax { message: String, line: usize, column: usize },
    /// An attribute the element does not have.
    UnknownAttribute { element: String, attribute: String, line: usize, column: usize, suggestion: Option<String> },
    /// An element the format does not have where it stands.
    UnknownElement { element: String, parent: String, line: usize, column: usize, suggestion: Option<String> },
    /// A required attribute (`@name`) or child element is absent.
    MissingField { element: String, field: String, line: usize, column: usize },
    /// Any other error, with where in the file it is.
    Located { line: usize, column: usize, error: Box<SceneError> },
    /// The scene name is not usable as a file name.
    SceneName(String),
    /// A name that must be an identifier is not (`kind`: segment, section, port).
    NotAnIdentifier { kind: &'static str, name: String },
    /// Two entities of one kind (segments, sections) share a name.
    TwoNamed { kinds: &'static str, name: String },
    /// A port name is taken (by another port or a reserved word).
    PortNameTaken(String),
    /// The text of datum `name` (a parameter name, or which attribute) is not a valid value.
    Value { name: String, text: String, problem: ValueProblem },
    /// The scene lacks an entity it needs (`what`: `"<section>"`, `"<port>"`, `"<segment>"`).
    Needs(&'static str),
    /// `<initial>` with neither velocity nor angular velocity.
    InitialWithoutMotion,
    /// With several sections, one has no name.
    UnnamedSection,
    /// A dynamic scene with a massless section.
    DynamicWithoutMass,
    /// Two parameters would have the same name.
    TwoParameters(String),
    /// An entity breaks a rule of the format.
    Rule { at: Entity, rule: Violation },
    /// A file the scene refers to cannot be read (`problem`: the reason, or that the scene was
    /// compiled from text, with no folder to look in).
    File { file: String, problem: String },
    /// More variables than the value-reference blocks hold.
    TooManyVariables { scene: String },
    /// Two interface variables would have the same name.
    TwoVariables { scene: String, name: String },
}

impl SceneError {
    /// `at` breaks `rule`.
    pub fn rule(at: Entity, rule: Violation) -> SceneError {
        SceneError::Rule { at, rule }
    }

    /// The error without its place in the file.
    pub fn unlocated(&self) -> &SceneError {
        match self {
            SceneError::Located { error, .. } => error,
            e => e,
        }
    }

    /// Line and column in the scene file, where known.
    pub fn line_column(&self) -> Option<(usize, usize)> {
        match self {
            SceneError::Syntax { line, column, .. }
            | SceneError::UnknownAttribute { line, column, .. }
            | SceneError::UnknownElement { line, column, .. }
            | SceneError::MissingField { line, column, .. }
            | SceneError::Located { line, column, .. } => Some((*line, *column)),
            _ => None,
        }
    }

    /// This error with its place in `text` (the scene file it came from), where one is found.
    pub(crate) fn located(self, text: &str) -> SceneError {
        if self.line_column().is_some() {
            return self;
        }
        match place(text, &self) {
            Some((line, column)) => SceneError::Located { line, column, error: Box::new(self) },
            None => self,
        }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::Xml(e) => write!(f, "not a valid scene file: {e}"),
            SceneError::Syntax { message, line, column } => {
                write!(f, "not well-formed XML at line {line}, column {column}: {message}")
            }
            SceneError::UnknownAttribute { element, attribute, line, column, suggestion } => {
                write!(f, "unknown attribute {attribute} on <{element}> (line {line}, column {column})")?;
                match suggestion {
                    Some(s) => write!(f, "; did you mean {s}?"),
                    None => Ok(()),
                }
            }
            SceneError::UnknownElement { element, parent, line, column, suggestion } => {
                write!(f, "unknown element <{element}> in <{parent}> (line {line}, column {column})")?;
                match suggestion {
                    Some(s) => write!(f, "; did you mean <{s}>?"),
                    None => Ok(()),
                }
            }
            SceneError::MissingField { element, field, line, column } => match field.strip_prefix('@') {
                Some(a) => write!(f, "<{element}> (line {line}, column {column}) needs the attribute {a}"),
                None => write!(f, "<{element}> (line {line}, column {column}) needs a <{field}> element"),
            },
            SceneError::Located { line, column, error } => write!(f, "{error} (line {line}, column {column})"),
            SceneError::SceneName(n) => {
                write!(f, "scene name {n:?} must be lower-case letters, digits and '-' (it names the FMU file)")
            }
            SceneError::NotAnIdentifier { kind, name } => {
                write!(f, "{kind} name {name:?} must be an identifier (letters, digits, _)")
            }
            SceneError::TwoNamed { kinds, name } => write!(f, "two {kinds} are named {name:?}"),
            SceneError::PortNameTaken(n) => write!(f, "port name {n:?} is taken"),
            SceneError::Value { name, text, problem } => match problem {
                ValueProblem::Count(n) => {
                    write!(f, "{name} = {text:?}: {n} number{} expected", if *n == 1 { "" } else { "s" })
                }
                ValueProblem::NotANumber(s) => write!(f, "{name} = {text:?}: {s:?} is not a number"),
                ValueProblem::NotFinite(s) => write!(f, "{name} = {text:?}: {s:?} is not finite"),
                ValueProblem::NotAnInteger => write!(f, "{name} = {text:?} is not an integer"),
                ValueProblem::NotABoolean => write!(f, "{name} = {text:?} must be true or false"),
            },
            SceneError::Needs(what) if *what == "<segment>" => f.write_str("<geometry> needs at least one <segment>"),
            SceneError::Needs(what) => write!(f, "the scene needs at least one {what}"),
            SceneError::InitialWithoutMotion => f.write_str("<initial> needs velocity or angularVelocity"),
            SceneError::UnnamedSection => f.write_str("with several sections, each needs a name (segments refer to it)"),
            SceneError::DynamicWithoutMass => {
                f.write_str("a dynamic scene needs rhoA, rhoJ1, rhoJ2 and rhoJ3 on every section (or <solver static=\"true\">)")
            }
            SceneError::TwoParameters(n) => {
                write!(f, "two data are called {n:?}: name the entities (segments, sections) so their parameters differ")
            }
            SceneError::Rule { at, rule } => write!(f, "{at}: {rule}"),
            SceneError::File { file, problem } => write!(f, "cannot read the file {file:?} the scene refers to: {problem}"),
            SceneError::TooManyVariables { scene } => {
                write!(f, "scene {scene}: too many variables for the value-reference blocks")
            }
            SceneError::TwoVariables { scene, name } => write!(f, "scene {scene}: two variables are called {name:?}"),
        }
    }
}

impl std::error::Error for SceneError {}

// ------------------------------------------------------------------ where in the file

/// A start tag of the scene file: element name, byte offset of its `<`, its attributes with
/// the byte offset of each name, its parent (index).
struct Tag {
    name: String,
    at: usize,
    attributes: Vec<(String, String, usize)>,
    parent: Option<usize>,
}

/// Every start tag of `text` in document order; stops at the first XML syntax error and
/// returns its byte offset too.
fn tags(text: &str) -> (Vec<Tag>, Option<usize>) {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(text);
    let mut out: Vec<Tag> = Vec::new();
    let mut open: Vec<usize> = Vec::new();
    loop {
        let start = reader.buffer_position() as usize;
        match reader.read_event() {
            Ok(Event::Start(e)) | Ok(Event::Empty(e)) => {
                let empty = text.as_bytes().get(reader.buffer_position() as usize - 2) == Some(&b'/');
                let end = reader.buffer_position() as usize;
                let raw = &text[start..end.min(text.len())];
                let mut attributes = Vec::new();
                for a in e.attributes().flatten() {
                    let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
                    let value = a.unescape_value().map(|v| v.into_owned()).unwrap_or_default();
                    let offset = find_attribute(raw, &key).map(|o| start + o).unwrap_or(start);
                    attributes.push((key, value, offset));
                }
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                out.push(Tag { name, at: start, attributes, parent: open.last().copied() });
                if !empty {
                    open.push(out.len() - 1);
                }
            }
            Ok(Event::End(_)) => {
                open.pop();
            }
            Ok(Event::Eof) => return (out, None),
            Ok(_) => {}
            Err(_) => return (out, Some(reader.error_position() as usize)),
        }
    }
}

/// Offset of attribute `key` (a whole name followed by `=`) in a raw start tag.
fn find_attribute(raw: &str, key: &str) -> Option<usize> {
    let b = raw.as_bytes();
    let mut from = 0;
    while let Some(i) = raw[from..].find(key).map(|i| i + from) {
        let before = i.checked_sub(1).map(|j| b[j]);
        let after = raw[i + key.len()..].trim_start().starts_with('=');
        if before.is_some_and(|c| c.is_ascii_whitespace()) && after {
            return Some(i);
        }
        from = i + key.len();
    }
    None
}

/// 1-based line and column (in characters) of a byte offset.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map(|l| l.chars().count()).unwrap_or(0) + 1;
    (line, column)
}

/// The closest name to `wrong` among `known` (at most a third of its letters differ).
fn closest<'a>(wrong: &str, known: &[&'a str]) -> Option<&'a str> {
    fn distance(a: &str, b: &str) -> usize {
        let (a, b): (Vec<char>, Vec<char>) = (a.to_lowercase().chars().collect(), b.to_lowercase().chars().collect());
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for i in 1..=a.len() {
            let mut prev = row[0];
            row[0] = i;
            for j in 1..=b.len() {
                let cur = row[j];
                row[j] = (row[j] + 1).min(row[j - 1] + 1).min(prev + usize::from(a[i - 1] != b[j - 1]));
                prev = cur;
            }
        }
        row[b.len()]
    }
    known
        .iter()
        .map(|k| (distance(wrong, k), *k))
        .filter(|(d, _)| *d <= wrong.chars().count().div_ceil(3).max(1))
        .min_by_key(|(d, _)| *d)
        .map(|(_, k)| k)
}

/// The names between backticks in a serde message (`unknown field `x`, expected `a`, `b``).
fn backticked(msg: &str) -> Vec<&str> {
    msg.split('`').skip(1).step_by(2).collect()
}

/// Required attributes and children, for the reader's "missing field" (element, field).
const REQUIRED: &[(&str, &str)] =
    &[("scene", "@name"), ("port", "@name"), ("port", "@at"), ("scene", "geometry"), ("scene", "discretisation")];

/// The reader's message in plain words, pointing at the place in the file.
pub(crate) fn plain_xml_error(text: &str, msg: &str) -> SceneError {
    let (tags, syntax) = tags(text);
    if let Some(at) = syntax {
        let (line, column) = line_column(text, at);
        let what = msg.strip_prefix("XML error: ").unwrap_or(msg);
        return SceneError::Syntax { message: what.replace('`', ""), line, column };
    }
    let names = backticked(msg);
    if msg.starts_with("unknown field") || msg.starts_with("unknown variant") {
        let Some(field) = names.first() else { return SceneError::Xml(msg.to_owned()) };
        let expected: Vec<&str> = names[1..].iter().map(|n| n.trim_start_matches('@')).collect();
        if let Some(attribute) = field.strip_prefix('@') {
            // the first element carrying that attribute
            for t in &tags {
                if let Some((_, _, at)) = t.attributes.iter().find(|(k, ..)| k == attribute) {
                    let (line, column) = line_column(text, *at);
                    return SceneError::UnknownAttribute {
                        element: t.name.clone(),
                        attribute: attribute.to_owned(),
                        line,
                        column,
                        suggestion: closest(attribute, &expected).map(str::to_owned),
                    };
                }
            }
        } else if let Some(t) = tags.iter().find(|t| t.name == *field) {
            let (line, column) = line_column(text, t.at);
            let parent = t.parent.map(|p| tags[p].name.clone()).unwrap_or_default();
            return SceneError::UnknownElement {
                element: field.to_string(),
                parent,
                line,
                column,
                suggestion: closest(field, &expected).map(str::to_owned),
            };
        }
    }
    if msg.starts_with("missing field") {
        if let Some(field) = names.first() {
            for (element, f) in REQUIRED.iter().filter(|(_, f)| f == field) {
                let lacking = (0..tags.len()).find(|&i| {
                    tags[i].name == *element
                        && match f.strip_prefix('@') {
                            Some(a) => !tags[i].attributes.iter().any(|(k, ..)| k == a),
                            None => !tags.iter().any(|c| c.parent == Some(i) && c.name == *f),
                        }
                });
                if let Some(t) = lacking.map(|i| &tags[i]) {
                    let (line, column) = line_column(text, t.at);
                    return SceneError::MissingField { element: t.name.clone(), field: f.to_string(), line, column };
                }
            }
        }
    }
    SceneError::Xml(msg.to_owned())
}

/// The place an error of the checked scene refers to: the element of its entity, or the
/// attribute of its datum, as (line, column).
pub(crate) fn place(text: &str, e: &SceneError) -> Option<(usize, usize)> {
    let (tags, _) = tags(text);
    let named = |element: &str, label: &str| -> Option<usize> {
        let of_kind: Vec<usize> = (0..tags.len()).filter(|&i| tags[i].name == element).collect();
        of_kind
            .iter()
            .copied()
            .find(|&i| tags[i].attributes.iter().any(|(k, v, _)| k == "name" && v == label))
            .or_else(|| label.parse::<usize>().ok().and_then(|n| of_kind.get(n.checked_sub(1)?).copied()))
    };
    let within = |root: usize, attr: &str| -> Option<usize> {
        // the root or a descendant carrying the attribute
        (root..tags.len())
            .filter(|&i| {
                let mut p = Some(i);
                while let Some(j) = p {
                    if j == root {
                        return true;
                    }
                    p = tags[j].parent;
                }
                false
            })
            .find_map(|i| tags[i].attributes.iter().find(|(k, ..)| k == attr).map(|(_, _, at)| *at))
    };
    let first = |element: &str| tags.iter().position(|t| t.name == element);
    let offset = match e {
        SceneError::Rule { at, rule } => {
            let root = match at {
                Entity::Scene => first("scene"),
                Entity::Geometry => first("geometry"),
                Entity::Segment(l) => named("segment", l),
                Entity::Section(l) => named("section", l),
                Entity::Discretisation => first("discretisation"),
                Entity::Solver => first("solver"),
                Entity::Environment => first("environment"),
                Entity::Station(l) => named("station", l),
                Entity::LineLoad(l) => named("lineLoad", l),
                Entity::Port(p) => named("port", p),
                Entity::Outputs => {
                    tags.iter().position(|t| t.name == "outputs" && t.parent.is_some_and(|p| tags[p].name == "scene"))
                }
                Entity::Accuracy => first("accuracy"),
                Entity::AccuracyLevel(k) => (0..tags.len()).filter(|&i| tags[i].name == "level").nth(k.checked_sub(1)?),
            }?;
            let attribute = match rule {
                Violation::Missing(_) => None,
                Violation::At(_) => Some("at"),
                Violation::Support(_) => Some("support"),
                Violation::Placement(_) => Some("placement"),
                Violation::Scheme(_) => Some("scheme"),
                Violation::UnknownSection(_) => Some("section"),
                Violation::BendOnStraight | Violation::BendAlongAxis => Some("bend"),
                Violation::CurvatureOnArc => Some("curvature"),
                Violation::UnknownRelative(_) | Violation::RelativeToItself => Some("relativeTo"),
                Violation::ScheduleTimesOrder(..) | Violation::ScheduleLengths { .. } => Some("times"),
                Violation::ScheduleDuration(_) => Some("duration"),
                Violation::ScheduleRamp(_) => Some("ramp"),
                Violation::Accuracy(p) => p.attribute(),
                _ => None,
            };
            attribute.and_then(|a| within(root, a)).unwrap_or(tags[root].at)
        }
        SceneError::Value { name, .. } => {
            // "leg1.length" / "length" / "gravity.x" / "port tip: load force"
            if let Some(rest) = name.strip_prefix("port ") {
                let (port, what) = rest.split_once(": ")?;
                let root = named("port", port)?;
                within(root, what.rsplit(' ').next()?)?
            } else {
                let parts: Vec<&str> = name.split('.').collect();
                let candidates: Vec<(Option<&str>, &str)> = match parts.as_slice() {
                    [a] => vec![(None, *a)],
                    [a, b] => vec![(Some(*a), *b), (None, *a)],
                    [a, b, ..] => vec![(Some(*a), *b), (None, *a)],
                    [] => vec![],
                };
                candidates.into_iter().find_map(|(owner, attr)| match owner {
                    Some(o) => tags
                        .iter()
                        .position(|t| t.attributes.iter().any(|(k, v, _)| k == "name" && v == o))
                        .and_then(|root| within(root, attr)),
                    None => tags.iter().find_map(|t| t.attributes.iter().find(|(k, ..)| k == attr).map(|(_, _, at)| *at)),
                })?
            }
        }
        SceneError::TwoNamed { name, .. } | SceneError::NotAnIdentifier { name, .. } | SceneError::PortNameTaken(name) => tags
            .iter()
            .rev()
            .find_map(|t| t.attributes.iter().find(|(k, v, _)| k == "name" && v == name).map(|(_, _, at)| *at))?,
        SceneError::SceneName(_) => tags.first()?.at,
        SceneError::Needs("<segment>") => tags[first("geometry")?].at,
        SceneError::InitialWithoutMotion => tags[first("initial")?].at,
        _ => return None,
    };
    Some(line_column(text, offset))
}
