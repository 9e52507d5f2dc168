//! The benchmark scenes of `docs/scenes.md` as model specifications and load functions, shared by
//! tests, benchmarks and examples.

use crate::math::{quat_exp, Quat, Vec3};
use crate::model::{Discretisation, Geometry, ModelSpec, NodeRef, Section, Segment, SupportKind};
use crate::shape::NodePlacement;
use std::f64::consts::PI;

fn frame(q: Quat) -> [f64; 4] {
    [q.w, q.i, q.j, q.k]
}

fn rz(angle: f64) -> Quat {
    quat_exp(&Vec3::new(0.0, 0.0, angle))
}

fn disc(order: usize, placement: NodePlacement) -> Discretisation {
    Discretisation { order, placement, quadrature_points: None }
}

/// A straight beam along +x from the origin, supported at its start.
fn straight_along_x(
    length: f64,
    elements: usize,
    section: Section,
    support: SupportKind,
    order: usize,
    placement: NodePlacement,
) -> ModelSpec {
    ModelSpec {
        geometry: Geometry {
            origin: [0.0; 3],
            initial_frame: [1.0, 0.0, 0.0, 0.0],
            segments: vec![Segment::straight(length, elements, section)],
        },
        discretisation: disc(order, placement),
        supports: vec![(NodeRef::Start, support)],
        gravity: [0.0; 3],
        damping: 0.0,
    }
}

/// S3 steel rod section (d = 0.01 m, E = 210 GPa, G = 80.77 GPa, rho = 7850, k = 0.886).
pub const S3_SECTION: Section = Section {
    ea: 1.649336e7,
    ga2: 5.6204e6,
    ga3: 5.6204e6,
    gj: 79.2943,
    ei2: 103.0835,
    ei3: 103.0835,
    rho_a: 0.616538,
    rho_j: [7.70672e-6, 3.85336e-6, 3.85336e-6],
};

/// S3 tip force (N), applied as a step at t = 0.
pub const S3_FORCE: [f64; 3] = [0.0, 30.0, -80.0];

/// S3 / S3r: steel rod cantilever along +x, L = 1 m, clamped at x = 0.
pub fn s3(elements: usize, order: usize, placement: NodePlacement) -> ModelSpec {
    straight_along_x(1.0, elements, S3_SECTION, SupportKind::Clamped, order, placement)
}

/// S3r smooth ramp factor: (1 - cos(pi t / 0.1)) / 2 for t < 0.1, then 1; and its derivative.
pub fn s3r_ramp(t: f64) -> (f64, f64) {
    if t < 0.1 {
        ((1.0 - (PI * t / 0.1).cos()) / 2.0, PI / 0.1 * (PI * t / 0.1).sin() / 2.0)
    } else {
        (1.0, 0.0)
    }
}

/// S1 right-angle cantilever section.
pub const S1_SECTION: Section =
    Section { ea: 1e6, ga2: 1e6, ga3: 1e6, gj: 1e3, ei2: 1e3, ei3: 1e3, rho_a: 1.0, rho_j: [20.0, 10.0, 10.0] };

/// S1: leg 1 (0,0,0)-(0,10,0), leg 2 (0,10,0)-(-10,10,0), rigid elbow, clamped root.
/// The elbow node is `NodeRef::SegmentEnd(0)`, the free end `NodeRef::End`.
pub fn s1(elements_per_leg: usize, order: usize, placement: NodePlacement) -> ModelSpec {
    ModelSpec {
        geometry: Geometry {
            origin: [0.0; 3],
            initial_frame: frame(rz(PI / 2.0)),
            segments: vec![
                Segment::straight(10.0, elements_per_leg, S1_SECTION),
                Segment::straight(10.0, elements_per_leg, S1_SECTION).with_start_frame(rz(PI)),
            ],
        },
        discretisation: disc(order, placement),
        supports: vec![(NodeRef::Start, SupportKind::Clamped)],
        gravity: [0.0; 3],
        damping: 0.0,
    }
}

/// S1 elbow force F_z(t) and its derivative.
pub fn s1_force(t: f64) -> (f64, f64) {
    if t <= 1.0 {
        (50.0 * t, 50.0)
    } else if t <= 2.0 {
        (50.0 * (2.0 - t), -50.0)
    } else {
        (0.0, 0.0)
    }
}

/// S2 section (Zupan & Zupan: rhoJ = diag(10, 10, 10); `simo_inertia` gives diag(20, 10, 10)).
pub fn s2_section(simo_inertia: bool) -> Section {
    Section {
        ea: 1e4,
        ga2: 1e4,
        ga3: 1e4,
        gj: 500.0,
        ei2: 500.0,
        ei3: 500.0,
        rho_a: 1.0,
        rho_j: if simo_inertia { [20.0, 10.0, 10.0] } else { [10.0, 10.0, 10.0] },
    }
}

/// S2 flying spaghetti: free beam of length 10 from (6,0,0) (end A, node 0) to (0,0,8).
pub fn s2(elements: usize, order: usize, placement: NodePlacement, simo_inertia: bool) -> ModelSpec {
    let d = Vec3::new(-6.0, 0.0, 8.0);
    ModelSpec {
        geometry: Geometry {
            origin: [6.0, 0.0, 0.0],
            initial_frame: frame(crate::model::frame_along(d)),
            segments: vec![Segment::straight(10.0, elements, s2_section(simo_inertia))],
        },
        discretisation: disc(order, placement),
        supports: vec![],
        gravity: [0.0; 3],
        damping: 0.0,
    }
}

/// S2 load history p(t) and its derivative: force (p/10, 0, 0), moment (0, p, p/2) at end A.
pub fn s2_p(t: f64) -> (f64, f64) {
    if t <= 2.5 {
        (80.0 * t, 80.0)
    } else if t <= 5.0 {
        (400.0 - 80.0 * t, -80.0)
    } else {
        (0.0, 0.0)
    }
}

/// The S2 end-A load over the step [t, t + h] as a host sets it: force, moment and their rates
/// (slopes). The history is piecewise linear with breaks at multiples of 2.5: the rate is
/// p'(t) inside a piece and the secant across a break, exact for h dividing 2.5.
pub fn s2_load_over(t: f64, h: f64) -> [Vec3; 4] {
    let (p, dp) = s2_p(t);
    let (p1, _) = s2_p(t + h);
    let rate = if (p1 - p - dp * h).abs() < 1e-9 { dp } else { (p1 - p) / h };
    let force = |p: f64| Vec3::new(p / 10.0, 0.0, 0.0);
    let moment = |p: f64| Vec3::new(0.0, p, p / 2.0);
    [force(p), moment(p), force(rate), moment(rate)]
}

/// S4 roll-up: L = 10 along +x, clamped at x = 0; the tip moment is k 2 pi EI / L about +z.
pub fn s4(elements: usize, order: usize, placement: NodePlacement) -> ModelSpec {
    let section = Section { ea: 1e6, ga2: 1e6, ga3: 1e6, gj: 100.0, ei2: 100.0, ei3: 100.0, rho_a: 0.0, rho_j: [0.0; 3] };
    straight_along_x(10.0, elements, section, SupportKind::Clamped, order, placement)
}

/// S4 exact tip position for k.
pub fn s4_exact_tip(k: f64) -> Vec3 {
    let (l, ei) = (10.0, 100.0);
    let m = k * 2.0 * PI * ei / l;
    let r = ei / m;
    let th = m * l / ei;
    Vec3::new(r * th.sin(), r * (1.0 - th.cos()), 0.0)
}

/// S5 45-degree bend: arc of radius 100 from (0,0,0) with tangent +y about centre (100,0,0).
pub fn s5(elements: usize, order: usize, placement: NodePlacement) -> ModelSpec {
    let section =
        Section { ea: 1e7, ga2: 4.16667e6, ga3: 4.16667e6, gj: 8.333e5, ei2: 8.333e5, ei3: 8.333e5, rho_a: 0.0, rho_j: [0.0; 3] };
    // frame Rz(90°): e1 = +y, e2 = -x, e3 = +z; the tangent turns towards +x: about -e3.
    ModelSpec {
        geometry: Geometry {
            origin: [0.0; 3],
            initial_frame: frame(rz(PI / 2.0)),
            segments: vec![Segment::arc(100.0, PI / 4.0, [0.0, 0.0, -1.0], elements, section)],
        },
        discretisation: disc(order, placement),
        supports: vec![(NodeRef::Start, SupportKind::Clamped)],
        gravity: [0.0; 3],
        damping: 0.0,
    }
}

/// S6 spin-up beam: L = 10 along +x, driven root (the hub).
pub fn s6(elements: usize, order: usize, placement: NodePlacement) -> ModelSpec {
    let section =
        Section { ea: 2.8e7, ga2: 1e7, ga3: 1e7, gj: 1.4e4, ei2: 1.4e4, ei3: 1.4e4, rho_a: 1.2, rho_j: [1.2e-3, 6e-4, 6e-4] };
    straight_along_x(10.0, elements, section, SupportKind::Driven, order, placement)
}

/// S6 hub angle, rate and acceleration for the final rate `ws` reached at `ts`.
pub fn s6_hub(t: f64, ws: f64, ts: f64) -> (f64, f64, f64) {
    if t <= ts {
        let c = (ts / (2.0 * PI)).powi(2);
        let w = 2.0 * PI / ts;
        (
            ws / ts * (t * t / 2.0 + c * ((w * t).cos() - 1.0)),
            ws / ts * (t - c * w * (w * t).sin()),
            ws / ts * (1.0 - c * w * w * (w * t).cos()),
        )
    } else {
        (ws * (t - ts / 2.0), ws, 0.0)
    }
}
