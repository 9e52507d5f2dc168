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
    /// A schedule without any amplitude.
    ScheduleEmpty,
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
            Violation::ScheduleEmpty => {
                f.write_str("a <schedule> needs the amplitude it multiplies: force, moment, velocity or angularVelocity")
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
