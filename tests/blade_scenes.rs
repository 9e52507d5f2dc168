//! Blade-grade scenes through the scene runtime: sections from material and shape against
//! Timoshenko's cantilever, the coupled composite beam against BeamDyn's published solution,
//! and the NREL 5-MW blade (its table read in BeamDyn's convention) against the exact static
//! root moment and BeamDyn's gravity case at 0.5 s (short horizons; the 30 s comparison is
//! `python -m quatbeam_report.blade`, docs/blade.md).

use quatbeam::math::Vec3;
use quatbeam::runtime::{setup, Running};
use quatbeam::scene::interface::{Interface, Probe};
use quatbeam::scene::{ParamValue, Quantity, StationQuantity};
use std::path::PathBuf;

fn scene_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenes").join(format!("{name}.xml"))
}

/// The scene `iface` built with parameters `set` (by name) over the start values.
fn build(iface: &Interface, set: &[(&str, ParamValue)]) -> Running {
    let sc = &iface.scene;
    let over: Vec<(usize, ParamValue)> =
        set.iter().map(|(n, v)| (sc.param(n).unwrap_or_else(|| panic!("no parameter {n}")), *v)).collect();
    let s = setup(sc, &|p| over.iter().find(|(k, _)| *k == p).map_or(sc.params[p].start, |(_, v)| *v)).unwrap();
    Running::build(&s, 0.0).unwrap()
}

fn station_vec(run: &Running, iface: &Interface, station: &str, q: StationQuantity) -> Vec3 {
    let s = iface.scene.stations.iter().position(|x| x.name == station).unwrap();
    let c = |component| run.read(Probe::Station { station: s, quantity: q, component }).unwrap();
    Vec3::new(c(0), c(1), c(2))
}

fn port_vec(run: &Running, iface: &Interface, port: &str, q: Quantity) -> Vec3 {
    let p = iface.scene.port(port).unwrap();
    let c = |component| run.read(Probe::Port { port: p, quantity: q, component }).unwrap();
    Vec3::new(c(0), c(1), c(2))
}

/// A cantilever of a steel tube given by material and shape (E, nu, rho, diameter, thickness:
/// the resultants derived at set-up with Cowper's shear coefficient) under a small static tip
/// force: Timoshenko's tip deflection F L^3 / (3 E I) + F L / (k G A), to the geometric
/// nonlinearity of the small load (relative 1e-6). Changing the one parameter `diameter`
/// changes every resultant: the deflection follows the closed form at the new diameter too.
#[test]
fn a_tube_by_material_and_shape_gives_timoshenkos_deflection() {
    let cantilever = std::fs::read_to_string(scene_path("cantilever")).unwrap();
    let start = cantilever.find("<section ").unwrap();
    let end = start + cantilever[start..].find("/>").unwrap() + 2;
    let tube = r#"<section E="2.1e11" nu="0.3" rho="7850" shape="tube" diameter="0.05" thickness="0.01"/>"#;
    let segment = r#"<segment length="1" elements="4"/>"#;
    assert!(cantilever.contains(segment), "the default scene's segment changed: update this test");
    let text = format!("{}{tube}{}", &cantilever[..start], &cantilever[end..])
        .replace(r#"static="false""#, r#"static="true" loadSteps="1""#)
        .replace(segment, r#"<segment length="0.5" elements="4"/>"#);
    let iface = Interface::from_scene_text(&text).unwrap();
    let (e, nu, l, f): (f64, f64, f64, f64) = (2.1e11, 0.3, 0.5, 10.0);
    for d in [0.05, 0.08] {
        let mut run = build(&iface, &[("diameter", ParamValue::Real(d))]);
        let tip = iface.scene.port("tip").unwrap();
        run.set_load(tip, Vec3::new(0.0, 0.0, -f), Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        run.initialize().unwrap();
        let w = port_vec(&run, &iface, "tip", Quantity::Position).z;
        let (ro, ri) = (d / 2.0, d / 2.0 - 0.01);
        let area = std::f64::consts::PI * (ro * ro - ri * ri);
        let i = std::f64::consts::PI * (ro.powi(4) - ri.powi(4)) / 4.0;
        let m2 = (ri / ro).powi(2);
        let k = 6.0 * (1.0 + nu) * (1.0 + m2).powi(2) / ((7.0 + 6.0 * nu) * (1.0 + m2).powi(2) + (20.0 + 12.0 * nu) * m2);
        let g = e / (2.0 * (1.0 + nu));
        let timoshenko = f * l.powi(3) / (3.0 * e * i) + f * l / (k * g * area);
        assert!((-w / timoshenko - 1.0).abs() < 1e-6, "d = {d}: {} against {timoshenko}", -w);
    }
}

/// The composite beam of Wang et al. (2017) with bend-twist and bend-bend couplings, 150 lbf
/// at the tip: BeamDyn's converged tip displacement (the paper's, and Kynema's regression
/// values), in SI. quatbeam's converges to it: 4 elements of order 4 (the scene) within 2e-4
/// relative in every component, and 8 of order 6 within 1e-7 relative (the published digits).
#[test]
fn the_composite_beam_matches_beamdyns_converged_solution() {
    let iface = Interface::from_scene_file(&scene_path("composite-beam")).unwrap();
    let published = Vec3::new(-9.02726627566299e-2, -6.47488486259036e-2, 1.22973648292371) * 0.0254;
    for (elements, order, tol) in [(4, 4, 2e-4), (8, 6, 1e-7)] {
        let mut run = build(&iface, &[("elements", ParamValue::Integer(elements)), ("order", ParamValue::Integer(order))]);
        let tip = iface.scene.port("tip").unwrap();
        let f = Vec3::new(0.0, 0.0, 150.0 * 4.4482216152605);
        run.set_load(tip, f, Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        run.initialize().unwrap();
        let u = port_vec(&run, &iface, "tip", Quantity::Position) - Vec3::new(0.254, 0.0, 0.0);
        for c in 0..3 {
            assert!(
                (u[c] / published[c] - 1.0).abs() < tol,
                "{elements} x {order}: component {c}: {} against {} (relative {:.2e})",
                u[c],
                published[c],
                u[c] / published[c] - 1.0
            );
        }
        // the root reaction is the tip load and its moment about the root (statics, exact)
        let r = port_vec(&run, &iface, "root", Quantity::Force);
        assert!((r - f).norm() < 1e-8 * f.norm(), "{r}");
        let m = port_vec(&run, &iface, "root", Quantity::Moment);
        let arm = port_vec(&run, &iface, "tip", Quantity::Position);
        assert!((m - arm.cross(&f)).norm() < 1e-8 * m.norm(), "{m}");
        // the root section's internal resultants are the loads outboard of it: the tip force
        // and its moment about the root point (the station's moment from the integration
        // points, to their discretisation error)
        let sf = station_vec(&run, &iface, "rootSection", StationQuantity::Force);
        let sm = station_vec(&run, &iface, "rootSection", StationQuantity::Moment);
        assert!((sf - f).norm() < 1e-10 * f.norm(), "{elements} x {order}: station force {sf}");
        assert!((sm - m).norm() < tol * m.norm(), "{elements} x {order}: station moment {sm} against {m}");
    }
}

/// The NREL 5-MW blade solved statically under gravity: the root force is its weight and the
/// root moment gravity times its first mass moment (the mass per length linear between the 49
/// stations, as the model interpolates it: exact oracles of the static solve), to the
/// quadrature of the mass across the stations' kinks (converging with the elements) and the
/// shortening of the moment arms by the deflection; within 0.2 % of BeamDyn's static mean
/// 3.385e6 N.m (g times the trapezoid first moment).
#[test]
fn the_blade_static_root_moment_is_g_times_the_first_mass_moment() {
    let iface = Interface::from_scene_file(&scene_path("nrel5mw-blade")).unwrap();
    let table = match &iface.scene.sections[0].form {
        quatbeam::scene::SectionForm::Table(t) => t.clone(),
        other => panic!("{other:?}"),
    };
    // first moment of the piecewise linear m(s) about the root: exact per interval
    let l = 61.5;
    let mut first = 0.0;
    for w in table.rows.windows(2) {
        let (s0, s1) = (w[0].eta * l, w[1].eta * l);
        let (m0, m1) = (w[0].mass[0][0], w[1].mass[0][0]);
        let h = s1 - s0;
        first += h * (m0 * (2.0 * s0 + s1) + m1 * (s0 + 2.0 * s1)) / 6.0;
    }
    let exact = 9.8 * first;
    // measured: 6.6e-4 and 1.4e-3 at 8 elements, 6.0e-5 and 2.2e-6 at 32 (8 Gauss points per
    // element integrate the mass across the kinks of m(s) at the stations approximately)
    let mass = 16_844.752020967502; // the trapezoid over the stations: exact for piecewise linear m
    for (elements, order, quadrature, tol) in [(8, 4, 8, 2e-3), (32, 4, 8, 2e-4)] {
        let text = std::fs::read_to_string(scene_path("nrel5mw-blade"))
            .unwrap()
            .replace(r#"scheme="midpoint""#, r#"static="true" scheme="midpoint""#);
        let dir = std::env::temp_dir().join(format!("quatbeam-blade-static-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("nrel5mw-blade.xml"), &text).unwrap();
        std::fs::copy(scene_path("nrel5mw-blade").with_file_name("nrel5mw-sections.csv"), dir.join("nrel5mw-sections.csv"))
            .unwrap();
        let iface = Interface::from_scene_file(&dir.join("nrel5mw-blade.xml")).unwrap();
        let set = [
            ("blade.elements", ParamValue::Integer(elements)),
            ("order", ParamValue::Integer(order)),
            ("quadraturePoints", ParamValue::Integer(quadrature)),
        ];
        let mut run = build(&iface, &set);
        run.initialize().unwrap();
        let m = port_vec(&run, &iface, "root", Quantity::Moment);
        assert!((m.x / exact - 1.0).abs() < tol, "{elements} x {order}: root Mx {} against g S = {exact}", m.x);
        assert!((m.x / 3.385e6 - 1.0).abs() < 2e-3, "{}", m.x);
        let f = port_vec(&run, &iface, "root", Quantity::Force);
        assert!((f.y / (-9.8 * mass) - 1.0).abs() < tol && f.x.abs() < 1e-6 * f.y.abs(), "root force {f}");
        let tip = port_vec(&run, &iface, "tip", Quantity::Position) - Vec3::new(0.0, 0.0, 62.5);
        assert!(tip.y < -0.3 && tip.y > -0.6, "static tip deflection {tip}");
        // the root section's resultants, extrapolated from the first element's integration
        // points under the distributed weight: the support reaction to the discretisation error
        // (measured 9.4e-2 and 4.8e-2 at 8 elements, 1.8e-2 and 1.3e-2 at 32: the port's
        // reaction is the accurate root load, the station's converges to it)
        let sf = station_vec(&run, &iface, "rootSection", StationQuantity::Force);
        let sm = station_vec(&run, &iface, "rootSection", StationQuantity::Moment);
        let station_tol = if elements == 8 { 0.12 } else { 0.025 };
        assert!((sf - f).norm() < station_tol * f.norm(), "{elements}: station force {sf} against {f}");
        assert!((sm - m).norm() < station_tol * m.norm(), "{elements}: station moment {sm} against {m}");
        std::fs::remove_dir_all(&dir).ok();
    }
}

/// The gravity step of BeamDyn's case bd_5MW_dynamic_gravity_Az00 to t = 0.5 s: with BeamDyn's
/// discretisation (one element of order 5, fine quadrature, dt = 0.01 s) quatbeam reproduces
/// BeamDyn's tip displacement (0.09674689, -0.8793278, -0.008200127) m within 4 % in dx and
/// 0.5 % in dy, dz, and its root moment 5.448470e6 N.m within 1.5 % (BeamDyn reports the
/// instantaneous moment, quatbeam the mean over the step); the scene's own discretisation (6
/// elements of order 4, 6 Gauss points) is within 2.5 % of BeamDyn in dy, where BeamDyn's single element is off
/// the converged solution by 1.4 % (docs/blade.md).
#[test]
fn the_blade_gravity_step_against_beamdyn_at_half_a_second() {
    let beamdyn = [0.09674689, -0.8793278, -0.008200127];
    let scene = Interface::from_scene_file(&scene_path("nrel5mw-blade")).unwrap();
    let run_to = |iface: &Interface, set: &[(&str, ParamValue)]| {
        let mut run = build(iface, set);
        run.initialize().unwrap();
        for k in 1..=50 {
            run.advance_to(f64::from(k) * 0.01).unwrap();
        }
        let tip = port_vec(&run, iface, "tip", Quantity::Position) - Vec3::new(0.0, 0.0, 62.5);
        (tip, port_vec(&run, iface, "root", Quantity::Moment).x)
    };
    let beamdyn_mesh = [
        ("blade.elements", ParamValue::Integer(1)),
        ("order", ParamValue::Integer(5)),
        ("quadraturePoints", ParamValue::Integer(10)),
    ];
    let (tip, mx) = run_to(&scene, &beamdyn_mesh);
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(rel(tip.x, beamdyn[0]) < 0.04, "dx {}", tip.x);
    assert!(rel(tip.y, beamdyn[1]) < 0.005, "dy {}", tip.y);
    assert!(rel(tip.z, beamdyn[2]) < 0.01, "dz {}", tip.z);
    assert!(rel(mx, 5.448470e6) < 0.015, "Mx {mx}");
    let (tip, mx) = run_to(&scene, &[]);
    assert!(rel(tip.y, beamdyn[1]) < 0.025, "dy {}", tip.y);
    assert!(rel(mx, 5.448470e6) < 0.015, "Mx {mx}");
}

/// A uniform line load (two stations of equal value, the scene's `<lineLoad>` inputs) on the
/// static cantilever: the root reaction is q L and q L^2 / 2 (exact: the load is integrated
/// with the element quadrature), the tip deflection Timoshenko's q L^4 / (8 EI) + q L^2 / (2 GA)
/// to the geometric nonlinearity of the small load; a linear load from 0 at the root to q at
/// the tip gives q L / 2 and q L^2 / 3.
#[test]
fn line_load_inputs_reach_the_beam() {
    // 8 elements of order 2, the mesh these tolerances were set on (the default scene has 4 since issue 12)
    let segment = r#"<segment length="1" elements="4"/>"#;
    let cantilever = std::fs::read_to_string(scene_path("cantilever")).unwrap();
    assert!(cantilever.contains(segment), "the default scene's segment changed: update this test");
    let text = cantilever
        .replace(segment, r#"<segment length="1" elements="8"/>"#)
        .replace(r#"static="false""#, r#"static="true""#)
        .replace(
            "  <outputs>energy",
            "  <lineLoad name=\"q\" at=\"0 1\" force=\"0 0 0\" follower=\"false\"/>\n  <outputs>energy",
        );
    let iface = Interface::from_scene_text(&text).unwrap();
    let names: Vec<&str> = iface.variables.iter().map(|v| v.name.as_str()).collect();
    assert!(names.contains(&"q[2].force.z") && names.contains(&"q.follower"));
    let (q, l, ei, ga) = (1.0, 1.0, 103.0835, 5.6204e6);
    for (q0, q1, force, moment) in [(q, q, q * l, q * l * l / 2.0), (0.0, q, q * l / 2.0, q * l * l / 3.0)] {
        let mut run = build(&iface, &[]);
        let zero = Vec3::zeros();
        run.set_line_load(0, 0, Vec3::new(0.0, 0.0, -q0), zero, zero, zero);
        run.set_line_load(0, 1, Vec3::new(0.0, 0.0, -q1), zero, zero, zero);
        run.initialize().unwrap();
        let f = port_vec(&run, &iface, "root", Quantity::Force);
        let m = port_vec(&run, &iface, "root", Quantity::Moment);
        assert!((f.z + force).abs() < 1e-12 * force, "{f}");
        assert!((m.y - moment).abs() < 1e-5 * moment, "{m} against {moment}");
        if q0 == q1 {
            let w = port_vec(&run, &iface, "tip", Quantity::Position).z;
            let timoshenko = q * l.powi(4) / (8.0 * ei) + q * l * l / (2.0 * ga);
            assert!((-w / timoshenko - 1.0).abs() < 1e-5, "{} against {timoshenko}", -w);
        }
    }
}
