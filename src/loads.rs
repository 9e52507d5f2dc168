//! Loads and drives: what acts on the beam from outside, as functions of time.
//!
//! Point loads act on nodes (dead, in global components, or follower, in the node's material
//! frame); drives prescribe the motion of driven supports. Both are linear in time from the
//! moment they were last set, so that a host's input slopes are followed exactly within its
//! step. Line loads ([`LineLoad`]) are a force and a moment per unit length given at stations
//! along a segment or the whole beam, linear in between, dead (global) or follower (material),
//! each station's value linear in time like a point load; gravity (`rhoA g`) comes from the
//! model.
//!
//! How they enter a step: point loads by docs/theory.md (3.8) and (4.9), line loads by (3.8a)
//! and (4.9a), drives by (6.1). A load or drive may carry a scheduled part ([`Profile`], a
//! scene's `<schedule>`) that adds to the values set; it belongs to the model's definition and
//! is kept when a snapshot is restored ([`Loads::restore`]).

use crate::math::Vec3;
use crate::model::{BeamModel, SupportKind};
use crate::profile::Profile;
use std::fmt;
use std::sync::Arc;

/// A force and a moment (global or material components, as the context says).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench {
    pub force: Vec3,
    pub moment: Vec3,
}

impl Wrench {
    pub fn new(force: Vec3, moment: Vec3) -> Self {
        Wrench { force, moment }
    }
    pub fn zero() -> Self {
        Wrench::default()
    }
}

/// A point load, linear in time plus its schedule:
/// `F(t) = force + force_rate (t - t_set) + profile(t)`.
#[derive(Clone, Debug, PartialEq)]
pub struct PointLoad {
    /// Node it acts on.
    pub node: usize,
    /// Follower: force and moment given in the node's material frame; else global (dead).
    pub follower: bool,
    pub force: Vec3,
    pub moment: Vec3,
    pub force_rate: Vec3,
    pub moment_rate: Vec3,
    /// Time at which `force` and `moment` hold.
    pub t_set: f64,
    /// Scheduled force and moment, added (same frame as `force`, `moment`).
    pub profile: Option<Arc<Profile>>,
}

impl PointLoad {
    /// Force and moment at time t.
    pub fn at(&self, t: f64) -> Wrench {
        let dt = t - self.t_set;
        let w = Wrench { force: self.force + self.force_rate * dt, moment: self.moment + self.moment_rate * dt };
        match &self.profile {
            Some(p) => {
                let (f, m) = p.at(t);
                Wrench { force: w.force + f, moment: w.moment + m }
            }
            None => w,
        }
    }

    /// The set part only (without the schedule), at time t.
    fn set_at(&self, t: f64) -> Wrench {
        let dt = t - self.t_set;
        Wrench { force: self.force + self.force_rate * dt, moment: self.moment + self.moment_rate * dt }
    }
}

/// Prescribed motion of a driven node, linear in time plus its schedule (global components).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Drive {
    pub velocity: Vec3,
    pub angular_velocity: Vec3,
    pub velocity_rate: Vec3,
    pub angular_rate: Vec3,
    pub t_set: f64,
    /// Scheduled velocity and angular velocity, added.
    pub profile: Option<Arc<Profile>>,
}

impl Drive {
    /// Velocity and angular velocity (global) at time t.
    pub fn at(&self, t: f64) -> (Vec3, Vec3) {
        let dt = t - self.t_set;
        let (v, w) = (self.velocity + self.velocity_rate * dt, self.angular_velocity + self.angular_rate * dt);
        match &self.profile {
            Some(p) => {
                let (pv, pw) = p.at(t);
                (v + pv, w + pw)
            }
            None => (v, w),
        }
    }

    /// Acceleration and angular acceleration (global) at time t.
    pub fn rate_at(&self, t: f64) -> (Vec3, Vec3) {
        match &self.profile {
            Some(p) => {
                let (a, alpha) = p.rate(t);
                (self.velocity_rate + a, self.angular_rate + alpha)
            }
            None => (self.velocity_rate, self.angular_rate),
        }
    }
}

/// A station of a line load: its position (fraction of the segment, or of the whole beam) and
/// its force and moment per unit length with their rates, `value(t) = value + rate (t - t_set)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineStation {
    pub at: f64,
    pub force: Vec3,
    pub moment: Vec3,
    pub force_rate: Vec3,
    pub moment_rate: Vec3,
}

/// A distributed force and moment per unit length, linear between its stations (zero outside
/// them), dead (global components) or follower (material components of the section frame).
#[derive(Clone, Debug, PartialEq)]
pub struct LineLoad {
    /// The segment the stations' fractions refer to; `None`: fractions of the whole beam.
    pub segment: Option<usize>,
    pub follower: bool,
    pub stations: Vec<LineStation>,
    /// Time at which the stations' values hold.
    pub t_set: f64,
    /// The integration points the load acts on: (model-wide point index, station interval k,
    /// weight t of station k + 1), resolved from the model when the load is added.
    pub points: Vec<(usize, usize, f64)>,
}

impl LineLoad {
    /// The stations' values (force, moment per length) at time t.
    pub fn at(&self, t: f64) -> Vec<Wrench> {
        (0..self.stations.len()).map(|k| self.station_at(k, t)).collect()
    }

    /// The value of station `k` at time t (`at(t)[k]`, without a vector; a step evaluates its
    /// line loads through this, allocation-free). Panics if `k` is not a station.
    #[inline]
    pub fn station_at(&self, k: usize, t: f64) -> Wrench {
        let dt = t - self.t_set;
        let s = &self.stations[k];
        Wrench { force: s.force + s.force_rate * dt, moment: s.moment + s.moment_rate * dt }
    }
}

/// A line load that cannot be placed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LineLoadError {
    /// The segment index is not one of the model's.
    NoSegment { segment: usize, segments: usize },
    /// Fewer than one station, a position not finite or outside 0..1, or positions not
    /// increasing (`station` is the index of the first bad one).
    BadStation { station: usize, at: f64 },
}

impl fmt::Display for LineLoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LineLoadError::NoSegment { segment, segments } => {
                write!(f, "line load on segment {segment}: the beam has segments 0 to {}", segments.saturating_sub(1))
            }
            LineLoadError::BadStation { station, at } => write!(
                f,
                "line load station {station} at {at}: stations must be within 0..1 and in increasing order (at least one)"
            ),
        }
    }
}

impl std::error::Error for LineLoadError {}

/// Every load and drive of a simulation, with the start of the next static load path.
#[derive(Clone, Debug, PartialEq)]
pub struct Loads {
    /// Point loads, in the order they were added (their index is their id).
    pub point: Vec<PointLoad>,
    /// Drive of every node (`Some` exactly for the driven supports).
    pub drives: Vec<Option<Drive>>,
    /// Point-load values of the last static equilibrium (start of the next static load path),
    /// one per point load.
    pub static_start: Vec<Wrench>,
    /// Line loads, in the order they were added (their index is their id).
    pub line: Vec<LineLoad>,
    /// Station values of every line load at the last static equilibrium (zero before the first).
    pub static_line: Vec<Vec<Wrench>>,
    /// Fraction of gravity at the last static equilibrium: 0 before the first, then 1.
    pub static_gravity: f64,
}

impl Loads {
    /// No load; a zero drive on every driven support.
    pub fn new(support: &[Option<SupportKind>]) -> Self {
        let drives = support.iter().map(|s| (*s == Some(SupportKind::Driven)).then(Drive::default)).collect();
        Loads {
            point: Vec::new(),
            drives,
            static_start: Vec::new(),
            line: Vec::new(),
            static_line: Vec::new(),
            static_gravity: 0.0,
        }
    }

    /// Adds a zero line load with stations at the fractions `at` (of segment `segment`, or of
    /// the whole beam for `None`) at time t; returns its id. docs/theory.md (3.8a).
    pub fn add_line_load(
        &mut self,
        model: &BeamModel,
        segment: Option<usize>,
        at: &[f64],
        follower: bool,
        t: f64,
    ) -> Result<usize, LineLoadError> {
        let segments = &model.spec().geometry.segments;
        if let Some(s) = segment {
            if s >= segments.len() {
                return Err(LineLoadError::NoSegment { segment: s, segments: segments.len() });
            }
        }
        if at.is_empty() {
            return Err(LineLoadError::BadStation { station: 0, at: f64::NAN });
        }
        for (k, &a) in at.iter().enumerate() {
            if !(a.is_finite() && (0.0..=1.0).contains(&a)) || (k > 0 && a <= at[k - 1]) {
                return Err(LineLoadError::BadStation { station: k, at: a });
            }
        }
        // arc length of every integration point within the segment (or the beam)
        let (start, length) = match segment {
            Some(s) => (segments[..s].iter().map(|g| g.length).sum::<f64>(), segments[s].length),
            None => (0.0, model.total_length()),
        };
        let mut points = Vec::new();
        let mut s0 = 0.0;
        let mut seg_start = 0.0;
        let mut current = 0;
        for e in &model.elements {
            if e.segment != current {
                seg_start += segments[current].length;
                current = e.segment;
                s0 = seg_start;
            }
            for (g, sh) in e.shape.iter().enumerate() {
                // the point's arc length from the shape functions of the element's reference
                // arc length (nodes equally spaced in x along the element)
                let xi = xi_of(sh, model.spec().discretisation);
                let x = s0 + (xi + 1.0) * 0.5 * e.length;
                let f = (x - start) / length;
                if !(at[0]..=at[at.len() - 1]).contains(&f) {
                    continue;
                }
                let k = at.partition_point(|&a| a <= f).saturating_sub(1).min(at.len().saturating_sub(2));
                let w = if at.len() < 2 { 0.0 } else { ((f - at[k]) / (at[k + 1] - at[k])).clamp(0.0, 1.0) };
                points.push((e.first_point + g, k, w));
            }
            s0 += e.length;
        }
        let stations = at
            .iter()
            .map(|&a| LineStation {
                at: a,
                force: Vec3::zeros(),
                moment: Vec3::zeros(),
                force_rate: Vec3::zeros(),
                moment_rate: Vec3::zeros(),
            })
            .collect();
        self.line.push(LineLoad { segment, follower, stations, t_set: t, points });
        self.static_line.push(vec![Wrench::zero(); at.len()]);
        Ok(self.line.len() - 1)
    }

    /// Sets the station values (force and moment per length) of line load `id` at time t; the
    /// rates are kept. Missing values are left, extra ones ignored; an unknown id is ignored.
    pub fn set_line_load(&mut self, id: usize, values: &[Wrench], t: f64) {
        if let Some(l) = self.line.get_mut(id) {
            // station by station (no vector of the values at t: a host sets its inputs every
            // communication step, allocation-free); station k's value at t reads only station k
            for k in 0..l.stations.len() {
                let w = values.get(k).copied().unwrap_or_else(|| l.station_at(k, t));
                let s = &mut l.stations[k];
                s.force = w.force;
                s.moment = w.moment;
            }
            l.t_set = t;
        }
    }

    /// Sets the time derivatives of the station values of line load `id` from time t on.
    pub fn set_line_load_rate(&mut self, id: usize, rates: &[Wrench], t: f64) {
        if let Some(l) = self.line.get_mut(id) {
            for k in 0..l.stations.len() {
                let now = l.station_at(k, t);
                let s = &mut l.stations[k];
                s.force = now.force;
                s.moment = now.moment;
                if let Some(r) = rates.get(k) {
                    s.force_rate = r.force;
                    s.moment_rate = r.moment;
                }
            }
            l.t_set = t;
        }
    }

    /// The station values of every line load at time t.
    pub fn line_at(&self, t: f64) -> Vec<Vec<Wrench>> {
        let mut out = Vec::new();
        self.line_values_into(t, &mut out);
        out
    }

    /// [`Self::line_at`] into `out`, its allocations reused.
    pub fn line_values_into(&self, t: f64, out: &mut Vec<Vec<Wrench>>) {
        out.resize_with(self.line.len(), Vec::new);
        for (o, l) in out.iter_mut().zip(&self.line) {
            o.clear();
            o.extend((0..l.stations.len()).map(|k| l.station_at(k, t)));
        }
    }

    /// Adds a zero point load on `node` at time t; returns its id.
    pub fn add_point_load(&mut self, node: usize, follower: bool, t: f64) -> usize {
        self.point.push(PointLoad {
            node,
            follower,
            force: Vec3::zeros(),
            moment: Vec3::zeros(),
            force_rate: Vec3::zeros(),
            moment_rate: Vec3::zeros(),
            t_set: t,
            profile: None,
        });
        self.static_start.push(Wrench::zero());
        self.point.len() - 1
    }

    /// Sets the value of a load at time t; its rates are kept. An unknown id is ignored.
    pub fn set_load(&mut self, id: usize, force: Vec3, moment: Vec3, t: f64) {
        if let Some(l) = self.point.get_mut(id) {
            l.force = force;
            l.moment = moment;
            l.t_set = t;
        }
    }

    /// Sets the time derivative of a load from time t on. An unknown id is ignored.
    pub fn set_load_rate(&mut self, id: usize, force_rate: Vec3, moment_rate: Vec3, t: f64) {
        if let Some(l) = self.point.get_mut(id) {
            let w = l.set_at(t);
            (l.force, l.moment, l.force_rate, l.moment_rate, l.t_set) = (w.force, w.moment, force_rate, moment_rate, t);
        }
    }

    /// Prescribes the motion of a driven node from time t on (its schedule is kept); ignored
    /// for a node not driven.
    pub fn set_drive(&mut self, node: usize, drive: Drive) {
        if let Some(Some(d)) = self.drives.get_mut(node) {
            let profile = d.profile.take();
            *d = Drive { profile, ..drive };
        }
    }

    /// Gives load `id` its schedule (None: none). An unknown id is ignored.
    pub fn set_load_profile(&mut self, id: usize, profile: Option<Arc<Profile>>) {
        if let Some(l) = self.point.get_mut(id) {
            l.profile = profile;
        }
    }

    /// Gives the drive of `node` its schedule; ignored for a node not driven.
    pub fn set_drive_profile(&mut self, node: usize, profile: Option<Arc<Profile>>) {
        if let Some(Some(d)) = self.drives.get_mut(node) {
            d.profile = profile;
        }
    }

    /// Takes the values of `other` (a restored snapshot), keeping this simulation's
    /// schedules (they belong to the model, and snapshots do not carry them).
    pub fn restore(&mut self, other: &Loads) {
        let point: Vec<_> = self.point.iter().map(|l| l.profile.clone()).collect();
        let drives: Vec<_> = self.drives.iter().map(|d| d.as_ref().and_then(|d| d.profile.clone())).collect();
        *self = other.clone();
        for (l, p) in self.point.iter_mut().zip(point) {
            l.profile = p;
        }
        for (d, p) in self.drives.iter_mut().zip(drives) {
            if let Some(d) = d {
                d.profile = p;
            }
        }
    }

    /// Moves the reference time of every load and drive to t0 (values kept).
    pub fn set_time(&mut self, t0: f64) {
        for l in &mut self.point {
            l.t_set = t0;
        }
        for l in &mut self.line {
            l.t_set = t0;
        }
        for d in self.drives.iter_mut().flatten() {
            d.t_set = t0;
        }
    }

    /// The value of every point load at time t.
    pub fn at(&self, t: f64) -> Vec<Wrench> {
        let mut out = Vec::new();
        self.point_values_into(t, &mut out);
        out
    }

    /// [`Self::at`] into `out`, its allocation reused.
    pub fn point_values_into(&self, t: f64, out: &mut Vec<Wrench>) {
        out.clear();
        out.extend(self.point.iter().map(|l| l.at(t)));
    }

    /// The drive of node i (zero for a node without one).
    pub fn drive(&self, node: usize) -> Drive {
        self.drives[node].clone().unwrap_or_default()
    }
}

/// The local coordinate of an integration point from its shape-function values (the point whose
/// Lagrange weights these are): the weights' moment of the node positions.
fn xi_of(shape: &[f64], disc: crate::model::Discretisation) -> f64 {
    let nodes = crate::shape::node_positions(disc.order, disc.placement);
    shape.iter().zip(&nodes).map(|(s, x)| s * x).sum()
}
