//! Section tables, material sections, line loads and output stations in scene files: the NREL
//! 5MW blade table read in BeamDyn's convention, the interfaces of the blade scenes, and every
//! refusal of a bad table naming the station (row or file line) and what is wrong.

use quatbeam_scene::interface::{Interface, Role};
use quatbeam_scene::{parse_with_files, SceneError, SectionForm, Table};
use std::path::PathBuf;

fn scenes() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenes")
}

fn blade() -> Interface {
    Interface::from_scene_file(&scenes().join("nrel5mw-blade.xml")).unwrap()
}

/// The blade scene's text.
fn blade_text() -> String {
    std::fs::read_to_string(scenes().join("nrel5mw-blade.xml")).unwrap()
}

fn csv() -> String {
    std::fs::read_to_string(scenes().join("nrel5mw-sections.csv")).unwrap()
}

/// The blade with line loads and stations.
fn blade_full() -> Interface {
    let csv = csv();
    quatbeam_scene::interface::generate(parse_with_files(&blade_text(), &|_| Ok(csv.clone())).unwrap()).unwrap()
}

fn table(iface: &Interface) -> &Table {
    match &iface.scene.sections[0].form {
        SectionForm::Table(t) => t,
        other => panic!("{other:?}"),
    }
}

/// The blade's table, read with convention="beamdyn": 49 stations, the root section in
/// quatbeam's order (EA, the two shear stiffnesses, GJ, the bending stiffnesses; masses m, m,
/// m, then the polar inertia i33 = i11 + i22 first), BeamDyn's twist negated, and the blade's
/// mass and first mass moment (trapezoid over the stations, as the data README states them:
/// 16,844.8 kg and 3.4544e5 kg.m).
#[test]
fn the_nrel_table_reads_in_quatbeam_order() {
    let iface = blade();
    let t = table(&iface);
    assert_eq!(t.rows.len(), 49);
    assert!(t.has_mass);
    let root = &t.rows[0];
    let k: Vec<f64> = (0..6).map(|i| root.stiffness[i][i]).collect();
    assert_eq!(k, vec![9.72948e9, 9.72948e8, 9.72948e8, 5.5644e9, 1.81136e10, 1.811e10]);
    let m: Vec<f64> = (0..6).map(|i| root.mass[i][i]).collect();
    assert_eq!(m, vec![678.935, 678.935, 678.935, 1945.9, 973.04, 972.86]);
    assert!((root.twist + 13.308f64.to_radians()).abs() < 1e-15, "{}", root.twist);
    let tip = &t.rows[48];
    assert_eq!((tip.eta, tip.twist), (1.0, 0.0));
    let len = 61.5;
    let (mut mass, mut first) = (0.0, 0.0);
    for w in t.rows.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let ds = (b.eta - a.eta) * len;
        mass += 0.5 * (a.mass[0][0] + b.mass[0][0]) * ds;
        first += 0.5 * (a.mass[0][0] * a.eta * len + b.mass[0][0] * b.eta * len) * ds;
    }
    assert!((mass - 16_844.8).abs() < 0.1, "{mass}");
    assert!((first / 3.4544e5 - 1.0).abs() < 1e-4, "{first}");
    assert!((9.8 * first / 3.385e6 - 1.0).abs() < 1e-3, "g times the first mass moment: {}", 9.8 * first);
}

/// The blade scene carries exactly its own variables: the table is data (no parameter per
/// entry), mu1..mu6 are parameters, the line loads give six stations of force and moment
/// inputs, the driven root its velocity inputs, the stations their outputs.
#[test]
fn the_blade_interface() {
    let iface = blade_full();
    let names: Vec<&str> = iface.variables.iter().map(|v| v.name.as_str()).collect();
    for n in ["mu1", "mu6", "blade.length", "aero[1].force.x", "aero[6].moment.z", "root.angularVelocity.x"] {
        assert!(names.contains(&n), "{n}");
    }
    for n in ["rootSection.localMoment.x", "span50.angularVelocity.z", "span75.localForce.x", "root.moment.x", "tip.position.y"] {
        assert!(names.contains(&n), "{n}");
    }
    assert!(!names.iter().any(|n| n.contains("K11") || n.starts_with("table.")), "table entries are not parameters");
    let line = iface.variables.iter().filter(|v| matches!(v.role, Role::LineLoad { .. })).count();
    assert_eq!(line, 6 * 6);
    let params = iface.variables.iter().filter(|v| matches!(v.role, Role::Param(_))).count();
    assert!(params < 40, "{params} parameters");
    let v = &iface.variables[iface.index_of("aero[3].force.y").unwrap()];
    assert_eq!(v.unit, Some("N/m"));
    assert!(v.description.contains("fraction 0.4"), "{}", v.description);
    // the composite beam: a massless table, static only
    let c = Interface::from_scene_file(&scenes().join("composite-beam.xml")).unwrap();
    assert!(!c.scene.sections[0].has_mass());
    let t = match &c.scene.sections[0].form {
        SectionForm::Table(t) => t,
        other => panic!("{other:?}"),
    };
    assert_eq!(t.rows[0].stiffness[3][4], 50.5374361151);
    assert_eq!(t.rows[0].stiffness[4][3], 50.5374361151);
}

/// A table entry is part of the interface's identity: an edited CSV changes the GUID.
#[test]
fn the_guid_covers_the_table() {
    let text = std::fs::read_to_string(scenes().join("nrel5mw-blade.xml")).unwrap();
    let csv = std::fs::read_to_string(scenes().join("nrel5mw-sections.csv")).unwrap();
    let with = |csv: String| {
        let s = parse_with_files(&text, &|_| Ok(csv.clone())).unwrap();
        quatbeam_scene::interface::generate(s).unwrap().guid
    };
    let a = with(csv.clone());
    assert_eq!(a, blade().guid);
    let b = with(csv.replacen("972948000.0", "972948001.0", 1));
    assert_ne!(a, b);
}

/// A scene given as text alone cannot read its table: the message names the file.
#[test]
fn a_table_file_needs_the_scene_file() {
    let text = std::fs::read_to_string(scenes().join("nrel5mw-blade.xml")).unwrap();
    let e = Interface::from_scene_text(&text).unwrap_err();
    assert!(matches!(&e, SceneError::File { file, .. } if file == "nrel5mw-sections.csv"), "{e}");
    let e = Interface::from_scene_file(&scenes().join("no-such-scene.xml")).unwrap_err();
    assert!(e.to_string().contains("no-such-scene.xml"), "{e}");
}

/// The blade scene with its table file replaced by `csv`: the error's message.
fn blade_with_csv(csv: &str) -> String {
    let text = std::fs::read_to_string(scenes().join("nrel5mw-blade.xml")).unwrap();
    parse_with_files(&text, &|_| Ok(csv.to_owned())).map(|_| ()).unwrap_err().to_string()
}

/// Bad tables are refused with the file line, the station and what is wrong, in words.
#[test]
fn bad_table_files_name_the_station() {
    let csv = std::fs::read_to_string(scenes().join("nrel5mw-sections.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    let header = lines.iter().position(|l| l.starts_with("eta,")).unwrap();
    // line numbers in messages are 1-based file lines; station k is data line k
    let station_line = |k: usize| header + 1 + k;
    let edit = |k: usize, f: &dyn Fn(&mut Vec<String>)| {
        let mut ls: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
        let mut fields: Vec<String> = ls[header + k].split(',').map(str::to_owned).collect();
        f(&mut fields);
        ls[header + k] = fields.join(",");
        ls.join("\n")
    };
    let col = |name: &str| lines[header].split(',').position(|h| h == name).unwrap();
    // K12 != K21 at station 3
    let e = blade_with_csv(&edit(3, &|f| f[col("K12")] = "1e7".into()));
    assert!(
        e.contains(&format!("nrel5mw-sections.csv line {} (station 3): the stiffness matrix is not symmetric", station_line(3))),
        "{e}"
    );
    // a negative bending stiffness at station 10
    let e = blade_with_csv(&edit(10, &|f| f[col("K44")] = "-1".into()));
    assert!(e.contains("(station 10): the stiffness matrix is not positive definite"), "{e}");
    // stations out of order
    let e = blade_with_csv(&edit(5, &|f| f[0] = "0.001".into()));
    assert!(e.contains("(station 5): eta = 1e-3 must be greater than the previous station's 0.03577"), "{e}");
    // first station not at 0, last not at 1
    let e = blade_with_csv(&edit(1, &|f| f[0] = "0.0001".into()));
    assert!(e.contains("(station 1): the first station must be at eta = 0"), "{e}");
    let e = blade_with_csv(&edit(49, &|f| f[0] = "0.999".into()));
    assert!(e.contains("section table: the last station must be at eta = 1 (the segment's end), not 0.999"), "{e}");
    // a mass matrix not of a rigid section, a non-number, a short line, a missing column
    let e = blade_with_csv(&edit(7, &|f| f[col("M22")] = "1".into()));
    assert!(e.contains("(station 7): the mass matrix is not that of a rigid section: the translational block"), "{e}");
    let e = blade_with_csv(&edit(2, &|f| f[col("K33")] = "lots".into()));
    assert!(e.contains("(station 2): \"lots\" is not a finite number"), "{e}");
    let e = blade_with_csv(&edit(2, &|f| {
        f.pop();
    }));
    assert!(e.contains("(station 2): 74 columns expected, 73 found"), "{e}");
    let e = blade_with_csv(&csv.replacen(",K66,", ",K67,", 1));
    assert!(e.contains(&format!("line {}: header: K66 is missing", header + 1)), "{e}");
    assert!(e.starts_with("section table: "), "{e}");
}

/// Inline rows and the other forms of `<section>`: refusals name the row or the attribute.
#[test]
fn bad_inline_rows_and_sections() {
    let base = std::fs::read_to_string(scenes().join("composite-beam.xml")).unwrap();
    let parse = |text: &str| quatbeam_scene::parse(text).map(|_| ()).unwrap_err().to_string();
    let e = parse(&base.replacen("0 0 0 50.5374361151 169.66344254", "0 0 0 50.6 169.66344254", 1));
    assert!(
        e.contains("section 1: row 1: the stiffness matrix is not symmetric: entry (4, 5) = 50.5374361151 but (5, 4) = 50.6"),
        "{e}"
    );
    let e = parse(&base.replacen("0 0 0 48.6720565878", "0 0 0 4.86720565878", 1));
    assert!(e.contains("row 1: the stiffness matrix is not positive definite"), "{e}");
    let e = parse(&base.replacen("<row eta=\"1\"", "<row eta=\"0\"", 1));
    assert!(e.contains("row 2: eta = 0 must be greater than the previous station's 0"), "{e}");
    let e = parse(&base.replacen("6085923.36735 0 0 0 0 0\n", "6085923.36735 0 0 0 0\n", 1));
    assert!(e.contains("row 1: 36 stiffness expected, 35 found"), "{e}");
    let e = parse(&base.replacen("<row eta=\"0\"", "<row eta=\"0\" EA=\"1\"", 1));
    assert!(e.contains("row 1: give either stiffness and mass"), "{e}");
    let e = parse(&base.replacen("<section>", "<section convention=\"vabs\">", 1));
    assert!(e.contains("convention = \"vabs\" must be quatbeam or beamdyn"), "{e}");
    let e = parse(&base.replacen("<section>", "<section file=\"../etc/passwd\">", 1));
    assert!(e.contains("must be a plain file name next to the scene file"), "{e}");
    // material and shape
    let cantilever = std::fs::read_to_string(scenes().join("cantilever.xml")).unwrap();
    let start = cantilever.find("<section ").unwrap();
    let end = start + cantilever[start..].find("/>").unwrap() + 2;
    let with = |section: &str| format!("{}{section}{}", &cantilever[..start], &cantilever[end..]);
    let tube = r#"<section E="2.1e11" nu="0.3" rho="7850" shape="tube" diameter="0.01" thickness="0.001"/>"#;
    let s = quatbeam_scene::parse(&with(tube)).unwrap();
    for n in ["E", "nu", "rho", "diameter", "thickness"] {
        assert!(s.param(n).is_some(), "{n}");
    }
    assert!(s.param("EA").is_none());
    for (section, expect) in [
        (r#"<section E="1" G="1" nu="0.3" shape="circle" diameter="1"/>"#, "give G or nu, not both"),
        (r#"<section E="1" G="1" shape="hexagon" diameter="1"/>"#, "shape = \"hexagon\" must be circle, tube or rectangle"),
        (r#"<section E="1" G="1" shape="circle" diameter="1" width="2"/>"#, "width is not a dimension of a circle"),
        (r#"<section E="1" G="1" shape="tube" diameter="1"/>"#, "thickness is missing"),
        (r#"<section E="1" G="1" EA="1" shape="circle" diameter="1"/>"#, "mixes the attributes of several forms"),
        (r#"<section name="x"/>"#, "give the short form"),
    ] {
        let e = quatbeam_scene::parse(&with(section)).unwrap_err().to_string();
        assert!(e.contains(expect), "{section}: {e}");
    }
}

/// Line loads and stations: places and outputs checked, names unique across ports, stations
/// and line loads.
#[test]
fn line_loads_and_stations() {
    let base = blade_text();
    let csv = csv();
    let parse = |text: &str| parse_with_files(text, &|_| Ok(csv.clone()));
    let e = parse(&base.replacen("at=\"0 0.2 0.4 0.6 0.8 1\"", "at=\"0 0.4 0.2\"", 1)).unwrap_err().to_string();
    assert!(e.contains("line load aero: at = \"0 0.4 0.2\" must list at least two increasing fractions"), "{e}");
    let e = parse(&base.replacen("<station name=\"span25\"", "<station name=\"tip\"", 1)).unwrap_err().to_string();
    assert!(e.contains("\"tip\" is taken"), "{e}");
    let e = parse(&base.replacen("position orientation localForce localMoment", "position strain", 1)).unwrap_err().to_string();
    assert!(e.contains("station span25: unknown output \"strain\""), "{e}");
    let s = parse(&base.replacen("<station name=\"span25\" at=\"0.25\">", "<station name=\"span25\" s=\"15.375\">", 1)).unwrap();
    assert!(s.param("span25.s").is_some() && s.param("span25.at").is_none());
    let s = parse(&base).unwrap();
    assert_eq!(s.line_loads[0].at, vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0]);
    assert!(s.param("aero.follower").is_some());
    let e = parse(&base.replacen("mu=", "damping=\"0.01\" mu=", 1)).unwrap_err().to_string();
    assert!(e.contains("<environment>: give damping (one time constant) or mu (six), not both"), "{e}");
}
