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
            Violation::SecondGlobalOutputs => f.write_str("one <outputs> in the global frame only"),
            Violation::SecondRelativeOutputs => f.write_str("one <outputs relativeTo=...> only"),
            Violation::NotRelative(q) => {
                write!(f, "relative outputs are position, velocity, orientation, angularVelocity (not {q})")
            }
            Violation::ReactionAtFreePort(q) => write!(f, "the reaction {q} exists only at a supported port"),
            Violation::DrivenVelocityOutput(q) => write!(f, "{q} of a driven support is its input, not an output"),
            Violation::UnknownRelative(o) => write!(f, "relativeTo = {o:?} names no port"),
            Violation::RelativeToItself => f.write_str("relativeTo names the port itself"),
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
        }
    }
}

/// Why a scene file does not compile.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SceneError {
    /// Not well-formed XML, or an element or attribute the format does not have (the
    /// reader's message names it).
    Xml(String),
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
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SceneError::Xml(e) => write!(f, "not a valid scene file: {e}"),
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

impl From<quick_xml::DeError> for SceneError {
    fn from(e: quick_xml::DeError) -> SceneError {
        SceneError::Xml(e.to_string())
    }
}
