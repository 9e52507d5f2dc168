//! Loads and drives: what acts on the beam from outside, as functions of time.
//!
//! Point loads act on nodes (dead, in global components, or follower, in the node's material
//! frame); drives prescribe the motion of driven supports. Both are linear in time from the
//! moment they were last set, so that a host's input slopes are followed exactly within its
//! step. Distributed loads per unit length (today gravity, `rhoA g`, taken from the model) get
//! their own list here when they become inputs.
//!
//! How they enter a step: point loads by docs/theory.md (3.8) and (4.9), drives by (6.1).
//! A load or drive may carry a scheduled part ([`Profile`], a scene's `<schedule>`) that
//! adds to the values set; it belongs to the model's definition and is kept when a snapshot
//! is restored ([`Loads::restore`]).

use crate::math::Vec3;
use crate::model::SupportKind;
use crate::profile::Profile;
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
}

impl Loads {
    /// No load; a zero drive on every driven support.
    pub fn new(support: &[Option<SupportKind>]) -> Self {
        let drives = support.iter().map(|s| (*s == Some(SupportKind::Driven)).then(Drive::default)).collect();
        Loads { point: Vec::new(), drives, static_start: Vec::new() }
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
        for d in self.drives.iter_mut().flatten() {
            d.t_set = t0;
        }
    }

    /// The value of every point load at time t.
    pub fn at(&self, t: f64) -> Vec<Wrench> {
        self.point.iter().map(|l| l.at(t)).collect()
    }

    /// The drive of node i (zero for a node without one).
    pub fn drive(&self, node: usize) -> Drive {
        self.drives[node].clone().unwrap_or_default()
    }
}
