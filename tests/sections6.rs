//! Full 6x6 sections along the span (issue 11): the kernel tangents of coupled sections with an
//! offset centre of mass and per-strain damping against dual numbers and finite differences,
//! linear theory against the closed form from the compliance, energy conservation of the
//! midpoint scheme in free flight, the short form of the damping, and the refusals of bad
//! station data.

mod sections;

use quatbeam::element::{point_residual, point_residual_and_tangent, point_residual_and_tangent_dual, PointData};
use quatbeam::math::{exp_map_matrix, quat_exp, quat_log, rot, Vec3};
use quatbeam::model::{
    BeamModel, Discretisation, Geometry, ModelError, ModelSpec, NodeRef, Section, SectionData, Segment, Station, StationProblem,
    SupportKind,
};
use quatbeam::section::{CrossSection, Damping, Mat6};
use quatbeam::shape::NodePlacement;
use quatbeam::simulation::{Scheme, Simulation, SolverSettings};
use sections::{coupled, coupled_stations, mass, spd, to_rows, Rng};

const DIAG: [f64; 6] = [2.0e4, 1.2e4, 0.9e4, 60.0, 90.0, 140.0];
const JC: [f64; 3] = [0.03, 0.012, 0.018];

fn random_point(rng: &mut Rng, eta: f64) -> (PointData, [Vec3; 4]) {
    let rot_n = exp_map_matrix(&rng.vec(1.0));
    let dr_n = rot_n * (Vec3::x() + rng.vec(0.01));
    let d = PointData {
        rot_n,
        dr_n,
        g_n: rot_n.transpose() * dr_n,
        gamma_n: rot_n.transpose() * dr_n,
        kappa_n: rng.vec(0.3),
        gamma0: Vec3::x(),
        kappa0: rng.vec(0.1),
        section: 0,
        v_n: rng.vec(1.0),
        a_n: rng.vec(1.0),
        omega_n: rng.vec(1.0),
        alpha_n: rng.vec(1.0),
        n_ext: rng.vec(2.0),
        gravity: rng.vec(10.0),
        m_ext: rng.vec(3.0),
        nf_ext: rng.vec(5.0),
        mf_ext: rng.vec(2.0),
        line_loaded: true,
        eta,
    };
    let u = [rng.vec(1.0), rng.vec(0.5), rng.vec(4.0), rng.vec(2.0)];
    (d, u)
}

/// The sections of the kernel checks: coupled stiffness and offset centre of mass with uniform
/// damping, with per-strain damping, and a coupled stiffness with the centre of mass on the
/// reference line.
fn kernel_sections(rng: &mut Rng) -> Vec<(CrossSection, &'static str)> {
    let c = spd(rng, DIAG);
    let m = mass(rng, 1.3, Vec3::new(0.02, 0.15, -0.1), JC);
    let m0 = mass(rng, 1.3, Vec3::zeros(), JC);
    vec![
        (CrossSection::from_matrices(&c, &m, &Damping::Uniform(0.01)).unwrap(), "coupled, offset, uniform damping"),
        (
            CrossSection::from_matrices(&c, &m, &Damping::PerStrain([0.01, 0.002, 0.03, 0.005, 0.02, 0.001])).unwrap(),
            "coupled, offset, per-strain damping",
        ),
        (CrossSection::from_matrices(&c, &m0, &Damping::Uniform(0.0)).unwrap(), "coupled, centred, undamped"),
        (
            CrossSection::from_section(
                &Section { ea: 2e4, ga2: 1.2e4, ga3: 0.9e4, gj: 60.0, ei2: 90.0, ei3: 140.0, rho_a: 1.3, rho_j: JC },
                &Damping::Uniform(0.01),
            ),
            "diagonal (general path with line loads)",
        ),
    ]
}

/// The hand-derived kernel tangents of coupled sections equal the dual-number Jacobian (to
/// 1e-12 of its largest entry) for the midpoint scheme, scheme A and the static step, at
/// rotations per step from 1e-4 to 2.5 rad, with and without line loads (dead and follower
/// force and moment per length); the dual-number Jacobian equals central differences of the
/// residual (to 1e-6 of the largest entry).
#[test]
fn coupled_kernel_tangents_match_dual_numbers_and_differences() {
    let kinds = [
        Scheme::Midpoint,
        Scheme::BetaGamma { beta: 0.6, gamma: 0.55 },
        Scheme::BetaGamma { beta: 0.5, gamma: 0.5 },
        Scheme::Static,
    ];
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    for kind in kinds {
        for trial in 0..4 {
            for (s, label) in kernel_sections(&mut rng) {
                for (scale, loaded) in [(1e-4, true), (0.3, false), (1.0, true), (1.0, false), (2.5, true)] {
                    let (mut d, mut u) = random_point(&mut rng, s.eta);
                    d.eta = s.eta;
                    d.line_loaded = loaded;
                    if !loaded {
                        (d.m_ext, d.nf_ext, d.mf_ext) = (Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
                    }
                    let h = if kind == Scheme::Static { 1.0 } else { 0.25 };
                    u[2] = u[2].normalize() * (scale / h);
                    let (f, jac) = point_residual_and_tangent(&d, &s, kind, h, &u);
                    let (fd, jd) = point_residual_and_tangent_dual(&d, &s, kind, h, &u);
                    for k in 0..4 {
                        assert!((f[k] - fd[k]).norm() <= 1e-12 * (1.0 + fd[k].norm()), "{kind:?} {label}: residuals differ");
                    }
                    let jmax = jd.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
                    for i in 0..12 {
                        for j in 0..12 {
                            assert!(
                                (jac[i][j] - jd[i][j]).abs() <= 1e-12 * jmax,
                                "{kind:?} {label} trial {trial} rotation {scale} ({i},{j}): hand {} dual {}",
                                jac[i][j],
                                jd[i][j]
                            );
                        }
                    }
                    if scale != 1.0 {
                        continue;
                    }
                    for j in 0..12 {
                        let eps = 1e-6;
                        let (mut up, mut um) = (u, u);
                        up[j / 3][j % 3] += eps;
                        um[j / 3][j % 3] -= eps;
                        let fp = point_residual::<f64>(&d, &s, kind, h, &up);
                        let fm = point_residual::<f64>(&d, &s, kind, h, &um);
                        for i in 0..12 {
                            let fdiff = (fp[i / 3][i % 3] - fm[i / 3][i % 3]) / (2.0 * eps);
                            assert!(
                                (fdiff - jd[i][j]).abs() <= 1e-6 * jmax,
                                "{kind:?} {label} ({i},{j}): differences {fdiff} dual {}",
                                jd[i][j]
                            );
                        }
                    }
                }
            }
        }
    }
}

/// A straight cantilever along global x with the identity frame and one coupled section.
fn cantilever(c: &Mat6, m: &Mat6, length: f64, elements: usize, order: usize) -> ModelSpec {
    let station = |at| Station { at, section: SectionData::Full { stiffness: to_rows(c), mass: to_rows(m) }, twist: 0.0 };
    let seg = Segment::straight(length, elements, dummy_section()).with_stations(vec![station(0.0), station(1.0)]);
    ModelSpec {
        geometry: Geometry { origin: [0.0; 3], initial_frame: [1.0, 0.0, 0.0, 0.0], segments: vec![seg] },
        discretisation: Discretisation { order, placement: NodePlacement::Equispaced, quadrature_points: None },
        supports: vec![(NodeRef::Start, SupportKind::Clamped)],
        gravity: [0.0; 3],
        damping: 0.0,
    }
}

/// The short form used where stations replace it (never read then).
fn dummy_section() -> Section {
    Section { ea: 1.0, ga2: 1.0, ga3: 1.0, gj: 1.0, ei2: 1.0, ei3: 1.0, rho_a: 0.0, rho_j: [0.0; 3] }
}

/// Linear theory of a straight cantilever (length L, clamped at x = 0, dead tip force F and
/// moment M): the section resultants are `s(x) = (F, M + (L - x) e1 x F)`, the strains
/// `e(x) = C^-1 s(x) = e_a + (L - x) e_b`, and integrating `theta' = kappa`, `u' = gamma +
/// theta x e1` from the clamp gives the tip rotation `L kappa_a + L^2/2 kappa_b` and
/// displacement `L gamma_a + L^2/2 gamma_b + (L^2/2 kappa_a + L^3/3 kappa_b) x e1`.
fn linear_tip(c: &Mat6, length: f64, f: Vec3, m: Vec3) -> (Vec3, Vec3) {
    let ci = c.try_inverse().unwrap();
    let sa = nalgebra::Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z);
    let b = Vec3::x().cross(&f);
    let sb = nalgebra::Vector6::new(0.0, 0.0, 0.0, b.x, b.y, b.z);
    let (ea, eb) = (ci * sa, ci * sb);
    let g = |e: &nalgebra::Vector6<f64>| Vec3::new(e[0], e[1], e[2]);
    let k = |e: &nalgebra::Vector6<f64>| Vec3::new(e[3], e[4], e[5]);
    let l = length;
    let theta = k(&ea) * l + k(&eb) * (l * l / 2.0);
    let u = g(&ea) * l + g(&eb) * (l * l / 2.0) + (k(&ea) * (l * l / 2.0) + k(&eb) * (l * l * l / 3.0)).cross(&Vec3::x());
    (u, theta)
}

/// Small tip load on a straight cantilever with a coupled section (extension-twist,
/// bend-twist, shear-bend couplings): the static tip displacement and rotation equal the closed
/// form of linear theory (`linear_tip`) to 1e-6 relative. Two elements of order 3 (reduced
/// integration) contain the exact solution (cubic displacement, quadratic rotation), so the
/// difference is the nonlinearity of the load (1e-8 of the length) and round-off. The couplings
/// are visible: the diagonal part of the same matrix gives a tip rotation more than 10 % off.
#[test]
fn coupled_cantilever_matches_linear_theory() {
    let mut rng = Rng(0xc0ff_ee00_1234_5678);
    let length = 2.0;
    // A composite-like section with explicit extension-twist (1,4) and bend-twist (4,5), (4,6)
    // couplings on top of random ones.
    let d: [f64; 6] = [5.0e6, 2.0e6, 1.5e6, 4.0e3, 6.0e3, 9.0e3];
    let mut r = Mat6::identity();
    for (i, j, v) in [(0, 3, 0.5), (3, 4, 0.4), (3, 5, -0.3), (1, 5, 0.3), (2, 4, -0.3), (0, 4, 0.2)] {
        r[(i, j)] = v;
        r[(j, i)] = v;
    }
    let c = Mat6::from_fn(|i, j| r[(i, j)] * (d[i] * d[j]).sqrt());
    assert!(c.symmetric_eigenvalues().min() > 0.0);
    let m = mass(&mut rng, 2.0, Vec3::new(0.0, 0.05, 0.02), [0.02, 0.01, 0.01]);
    for (f, mo) in [
        (Vec3::new(0.0, 0.0, -1e-3), Vec3::zeros()),
        (Vec3::new(3e-4, 0.0, 0.0), Vec3::zeros()),
        (Vec3::zeros(), Vec3::new(1e-4, 2e-4, -1e-4)),
    ] {
        let model = BeamModel::build(&cantilever(&c, &m, length, 2, 3)).unwrap();
        let tip = model.last_node();
        let settings = SolverSettings { tolerance: 1e-11, ..Default::default() };
        let mut sim = Simulation::new(model, settings).unwrap();
        let id = sim.add_point_load(tip, false);
        sim.set_load(id, f, mo);
        sim.solve_static(0.0, 1).unwrap();
        let u = sim.node_position(tip) - Vec3::new(length, 0.0, 0.0);
        let theta = quat_log(&sim.node_orientation(tip));
        let (u_lin, theta_lin) = linear_tip(&c, length, f, mo);
        let eu = (u - u_lin).norm() / u_lin.norm();
        let et = (theta - theta_lin).norm() / theta_lin.norm();
        let diag = Mat6::from_diagonal(&c.diagonal());
        let (_, theta_diag) = linear_tip(&diag, length, f, mo);
        let coupling = (theta_diag - theta_lin).norm() / theta_lin.norm();
        println!(
            "F = {f:?}, M = {mo:?}: tip displacement error {eu:.2e}, rotation error {et:.2e}; diagonal part off by {coupling:.2}"
        );
        assert!(eu <= 1e-6 && et <= 1e-6, "tip displacement error {eu:e}, rotation error {et:e}");
        assert!(coupling > 0.1, "the couplings are not visible: {coupling}");
    }
}

/// A free beam of two segments with coupled stations, offset centres of mass and varying twist
/// (S2-like: pushed and twisted at one end for 0.5 s, then free). Scheme B conserves the energy
/// to the Newton tolerance and the linear momentum to round-off once the loads are off.
#[test]
fn midpoint_conserves_energy_with_coupled_offset_sections() {
    let mut rng = Rng(0x0123_4567_89ab_cdef);
    let seg0 = Segment::straight(1.2, 3, dummy_section()).with_stations(coupled_stations(&mut rng, DIAG, 1.3, 0.12, JC));
    let seg1 = Segment::arc(1.0, 0.9, [0.0, 0.3, 1.0], 3, dummy_section())
        .with_stations(coupled_stations(&mut rng, DIAG, 0.9, 0.08, JC));
    let spec = ModelSpec {
        geometry: Geometry { origin: [0.0; 3], initial_frame: [1.0, 0.0, 0.0, 0.0], segments: vec![seg0, seg1] },
        discretisation: Discretisation { order: 3, placement: NodePlacement::GaussLobatto, quadrature_points: None },
        supports: vec![],
        gravity: [0.0; 3],
        damping: 0.0,
    };
    let model = BeamModel::build(&spec).unwrap();
    let tip = model.last_node();
    let settings = SolverSettings { tolerance: 1e-12, ..Default::default() };
    let mut sim = Simulation::new(model, settings).unwrap();
    let id = sim.add_point_load(tip, false);
    let h = 0.01;
    let mut history = Vec::new();
    for k in 0..150 {
        let t = k as f64 * h;
        let (f, m) = if t < 0.5 - 1e-9 {
            (Vec3::new(20.0, -10.0, 40.0), Vec3::new(4.0, 2.0, -3.0))
        } else {
            (Vec3::zeros(), Vec3::zeros())
        };
        sim.set_load(id, f, m);
        sim.advance(h, h).unwrap_or_else(|e| panic!("step at t = {t}: {e}"));
        history.push((sim.time(), sim.kinetic_energy() + sim.strain_energy(), sim.linear_momentum()));
    }
    let after: Vec<_> = history.iter().filter(|(t, ..)| *t >= 0.5 + h - 1e-9).collect();
    let (e0, p0) = (after[0].1, after[0].2);
    let de = after.iter().map(|(_, e, _)| (e - e0).abs()).fold(0.0, f64::max) / e0;
    let dp = after.iter().map(|(_, _, p)| (p - p0).norm()).fold(0.0, f64::max) / p0.norm();
    let t_share = sim.kinetic_energy() / e0;
    println!("free flight with coupled offset sections: energy {e0:.6} (drift {de:.2e}), kinetic share {t_share:.2}, momentum drift {dp:.2e}");
    assert!(t_share > 0.1 && t_share < 0.99, "the test needs both kinetic and strain energy: {t_share}");
    assert!(de <= 1e-9, "energy drift {de:e}");
    assert!(dp <= 1e-10, "linear momentum drift {dp:e}");
}

/// Six equal per-strain coefficients are the single `damping` (bit-identical results, midpoint
/// and scheme A), and unequal ones change them.
#[test]
fn per_strain_damping_short_form_is_bit_identical() {
    let sec =
        Section { ea: 2.0e4, ga2: 1.2e4, ga3: 0.9e4, gj: 60.0, ei2: 90.0, ei3: 140.0, rho_a: 1.3, rho_j: [0.03, 0.012, 0.018] };
    let spec = |mu: Option<[f64; 6]>, eta: f64| {
        let mut seg = Segment::straight(1.0, 4, sec);
        seg.damping = mu;
        ModelSpec {
            geometry: Geometry { origin: [0.0; 3], initial_frame: [1.0, 0.0, 0.0, 0.0], segments: vec![seg] },
            discretisation: Discretisation::default(),
            supports: vec![(NodeRef::Start, SupportKind::Clamped)],
            gravity: [0.0, 0.0, -9.81],
            damping: eta,
        }
    };
    for scheme in [Scheme::Midpoint, Scheme::BetaGamma { beta: 0.6, gamma: 0.6 }] {
        let run = |spec: ModelSpec| {
            let model = BeamModel::build(&spec).unwrap();
            let tip = model.last_node();
            let mut sim = Simulation::new(model, SolverSettings { scheme, ..Default::default() }).unwrap();
            let id = sim.add_point_load(tip, false);
            sim.set_load(id, Vec3::new(0.0, 3.0, -5.0), Vec3::new(1.0, 0.0, 0.0));
            sim.advance(0.2, 0.01).unwrap();
            sim.snapshot()
        };
        let short = run(spec(None, 0.004));
        let six = run(spec(Some([0.004; 6]), 0.0));
        assert!(short.state == six.state, "{scheme:?}: six equal coefficients differ from the short form");
        let unequal = run(spec(Some([0.004, 0.004, 0.004, 0.004, 0.001, 0.004]), 0.0));
        assert!(short.state != unequal.state, "{scheme:?}: per-strain coefficients have no effect");
    }
}

/// Bad station data is refused with the segment and station named.
#[test]
fn bad_stations_are_refused_naming_the_station() {
    let mut rng = Rng(99);
    let good = coupled(&mut rng, DIAG, 1.0, Vec3::new(0.0, 0.1, 0.0), JC);
    let SectionData::Full { stiffness, mass } = good.clone() else { unreachable!() };
    let st = |at: f64, section: &SectionData| Station { at, section: section.clone(), twist: 0.0 };
    let build = |stations: Vec<Station>| {
        let spec = ModelSpec {
            geometry: Geometry {
                origin: [0.0; 3],
                initial_frame: [1.0, 0.0, 0.0, 0.0],
                segments: vec![
                    Segment::straight(1.0, 2, dummy_section()),
                    Segment::straight(1.0, 2, dummy_section()).with_stations(stations),
                ],
            },
            discretisation: Discretisation::default(),
            supports: vec![],
            gravity: [0.0; 3],
            damping: 0.0,
        };
        BeamModel::build(&spec).map(|_| ()).unwrap_err()
    };
    let mut nonsym = stiffness.clone();
    nonsym[1][4] *= 1.01;
    let mut not_pd = stiffness.clone();
    not_pd[0][3] = 1.5 * (not_pd[0][0] * not_pd[3][3]).sqrt();
    not_pd[3][0] = not_pd[0][3];
    let mut not_rigid = mass.clone();
    not_rigid[0][0] *= 1.1;
    let mut not_psd = mass.clone();
    not_psd[3][3] = -0.1;
    let mut nonsym_mass = mass.clone();
    nonsym_mass[4][5] += 0.01;
    let full = |s, m| SectionData::Full { stiffness: s, mass: m };
    type Case = (Vec<Station>, usize, fn(&StationProblem) -> bool);
    let cases: Vec<Case> = vec![
        (vec![st(0.0, &good), st(1.0, &full(nonsym, mass.clone()))], 1, |p| {
            matches!(p, StationProblem::NotSymmetric { matrix: "stiffness", row: 1, col: 4 })
        }),
        (vec![st(0.0, &full(not_pd, mass.clone())), st(1.0, &good)], 0, |p| {
            matches!(p, StationProblem::StiffnessNotPositiveDefinite)
        }),
        (vec![st(0.0, &good), st(1.0, &full(stiffness.clone(), not_rigid))], 1, |p| {
            matches!(p, StationProblem::MassNotRigid { .. })
        }),
        (vec![st(0.0, &good), st(0.5, &full(stiffness.clone(), not_psd)), st(1.0, &good)], 1, |p| {
            matches!(p, StationProblem::MassNotPositive)
        }),
        (vec![st(0.0, &good), st(1.0, &full(stiffness.clone(), nonsym_mass))], 1, |p| {
            matches!(p, StationProblem::NotSymmetric { matrix: "mass", .. })
        }),
        (vec![st(0.0, &good), st(0.6, &good), st(0.4, &good), st(1.0, &good)], 2, |p| {
            matches!(p, StationProblem::OutOfOrder { .. })
        }),
        (vec![st(0.1, &good), st(1.0, &good)], 0, |p| matches!(p, StationProblem::FirstNotAtStart { .. })),
        (vec![st(0.0, &good), st(0.9, &good)], 1, |p| matches!(p, StationProblem::LastNotAtEnd { .. })),
        (vec![st(0.0, &good), st(1.5, &good)], 1, |p| matches!(p, StationProblem::OutsideSegment { .. })),
    ];
    for (stations, want_station, ok) in cases {
        match build(stations) {
            ModelError::BadStation { segment: 1, station, problem } if station == want_station && ok(&problem) => {
                let text = ModelError::BadStation { segment: 1, station, problem }.to_string();
                assert!(text.starts_with(&format!("segment 1, station {station}: ")), "{text}");
                println!("{text}");
            }
            other => panic!("expected a refusal of station {want_station}, got {other:?}"),
        }
    }
}

/// Stations: the sections are linear between stations (a diagonal table stays diagonal), the
/// initial twist makes the reference frames and the twist rate K0_1 = d(twist)/ds.
#[test]
fn stations_interpolate_sections_and_twist() {
    let s0 = Section { ea: 1e4, ga2: 5e3, ga3: 5e3, gj: 10.0, ei2: 20.0, ei3: 40.0, rho_a: 2.0, rho_j: [0.2, 0.1, 0.1] };
    let s1 = Section { ea: 3e4, ga2: 7e3, ga3: 9e3, gj: 30.0, ei2: 10.0, ei3: 80.0, rho_a: 1.0, rho_j: [0.4, 0.3, 0.1] };
    let stations = vec![
        Station { at: 0.0, section: SectionData::Diagonal(s0), twist: 0.2 },
        Station { at: 1.0, section: SectionData::Diagonal(s1), twist: -0.6 },
    ];
    let length = 4.0;
    let seg = Segment::straight(length, 3, dummy_section()).with_stations(stations);
    let spec = ModelSpec {
        geometry: Geometry { origin: [0.0; 3], initial_frame: [1.0, 0.0, 0.0, 0.0], segments: vec![seg] },
        discretisation: Discretisation { order: 2, placement: NodePlacement::Equispaced, quadrature_points: Some(3) },
        supports: vec![],
        gravity: [0.0; 3],
        damping: 0.0,
    };
    let model = BeamModel::build(&spec).unwrap();
    assert_eq!(model.sections.len(), model.points.len());
    let mut s_acc = 0.0;
    for e in &model.elements {
        for (gp, p) in model.points[e.first_point..e.first_point + e.weight.len()].iter().enumerate() {
            // arc length of the point from the shape functions of the straight element
            let x: f64 = e.nodes.iter().enumerate().map(|(a, &n)| e.shape[gp][a] * model.node_x0[n].x).sum();
            let f = x / length;
            let sec = &model.sections[p.section];
            assert!(sec.is_plain());
            let (n, mm) = sec.stiffness_diagonals();
            assert!((n.x - (1e4 + 2e4 * f)).abs() < 1e-9 * 3e4 && (mm.z - (40.0 + 40.0 * f)).abs() < 1e-9 * 80.0);
            assert!((sec.rho_a() - (2.0 - f)).abs() < 1e-12);
            let twist = 0.2 - 0.8 * f;
            let q_want = quat_exp(&(Vec3::x() * twist));
            assert!((rot(&p.q0) - rot(&q_want)).norm() < 1e-13);
            assert!((p.kappa0 - Vec3::new(-0.8 / length, 0.0, 0.0)).norm() < 1e-14);
        }
        s_acc += e.length;
    }
    assert!((s_acc - length).abs() < 1e-12);
    // nodes carry the twisted frames too, the first one included
    assert!((rot(&model.node_q0[0]) - exp_map_matrix(&(Vec3::x() * 0.2))).norm() < 1e-14);
    let last = model.last_node();
    assert!((rot(&model.node_q0[last]) - exp_map_matrix(&(Vec3::x() * -0.6))).norm() < 1e-13);
    // the reference state is unstrained
    let sim = Simulation::new(model, SolverSettings::default()).unwrap();
    assert_eq!(sim.strain_energy(), 0.0);
}

/// Gravity with offset centres of mass: in free fall with coupled stations, scheme B conserves
/// T + U + V with the potential of the centres of mass, V = -sum_g w_g rhoA g . (r_g + R_g c)
/// (docs/theory.md 4.3), to the Newton tolerance; without the moment of gravity at the centre of
/// mass (1.13) it would not.
#[test]
fn midpoint_conserves_energy_under_gravity_with_offsets() {
    let mut rng = Rng(0x7777_0000_1111_2222);
    let seg = Segment::straight(1.5, 4, dummy_section()).with_stations(coupled_stations(&mut rng, DIAG, 1.3, 0.15, JC));
    let g = Vec3::new(0.0, -3.0, -9.81);
    let spec = ModelSpec {
        geometry: Geometry { origin: [0.0; 3], initial_frame: [1.0, 0.0, 0.0, 0.0], segments: vec![seg] },
        discretisation: Discretisation { order: 3, placement: NodePlacement::GaussLobatto, quadrature_points: None },
        supports: vec![],
        gravity: g.into(),
        damping: 0.0,
    };
    let model = BeamModel::build(&spec).unwrap();
    let mut sim =
        Simulation::new(model, SolverSettings { tolerance: 1e-12, consistent_initial_acceleration: false, ..Default::default() })
            .unwrap();
    sim.set_rigid_velocity(Vec3::new(1.0, 0.5, 2.0), Vec3::new(3.0, -2.0, 4.0), Vec3::zeros());
    let potential = |sim: &Simulation| {
        let (m, s) = (sim.model(), sim.state());
        let mut v = 0.0;
        for e in &m.elements {
            for gp in 0..e.weight.len() {
                let pi = e.first_point + gp;
                let sec = m.point_section(pi);
                let r: Vec3 = e.nodes.iter().enumerate().map(|(a, &n)| s.nodes[n].r * e.shape[gp][a]).sum();
                let c = sec.offset().unwrap_or_else(Vec3::zeros);
                v -= e.weight[gp] * sec.rho_a() * g.dot(&(r + rot(&s.points[pi].q) * c));
            }
        }
        v
    };
    let energy = |sim: &Simulation| sim.kinetic_energy() + sim.strain_energy() + potential(sim);
    let e0 = energy(&sim);
    let scale = sim.kinetic_energy();
    let mut drift = 0.0f64;
    for _ in 0..80 {
        sim.advance(0.01, 0.01).unwrap();
        drift = drift.max((energy(&sim) - e0).abs() / scale);
    }
    println!(
        "free fall with offsets: energy drift {drift:.2e} of the initial kinetic energy {scale:.3}, strain energy {:.3}",
        sim.strain_energy()
    );
    assert!(sim.strain_energy() > 5e-5 * scale, "the beam must deform");
    assert!(drift <= 1e-9, "energy drift {drift:e}");
}
