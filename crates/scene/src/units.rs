//! The units a scene interface may use: base-unit exponents and display units.

/// A unit of the interface: its base-unit exponents and display units (name, factor).
pub struct UnitDef {
    pub name: &'static str,
    pub base: &'static [(&'static str, i32)],
    pub display: &'static [(&'static str, &'static str)],
}

/// Every unit a scene interface may use, in the order `<UnitDefinitions>` lists them.
pub const UNITS: &[UnitDef] = &[
    UnitDef { name: "m", base: &[("m", 1)], display: &[("mm", "1000")] },
    UnitDef { name: "s", base: &[("s", 1)], display: &[("ms", "1000")] },
    UnitDef { name: "m/s", base: &[("m", 1), ("s", -1)], display: &[("mm/s", "1000")] },
    UnitDef { name: "m/s2", base: &[("m", 1), ("s", -2)], display: &[] },
    UnitDef { name: "rad/s", base: &[("s", -1), ("rad", 1)], display: &[("deg/s", "57.295779513082323")] },
    UnitDef { name: "N", base: &[("kg", 1), ("m", 1), ("s", -2)], display: &[("kN", "0.001"), ("MN", "1e-6")] },
    UnitDef { name: "N.m", base: &[("kg", 1), ("m", 2), ("s", -2)], display: &[("kN.m", "0.001")] },
    UnitDef { name: "N.m2", base: &[("kg", 1), ("m", 3), ("s", -2)], display: &[("kN.m2", "0.001")] },
    UnitDef { name: "kg/m", base: &[("kg", 1), ("m", -1)], display: &[] },
    UnitDef { name: "kg.m", base: &[("kg", 1), ("m", 1)], display: &[] },
    UnitDef { name: "J", base: &[("kg", 1), ("m", 2), ("s", -2)], display: &[("mJ", "1000")] },
    UnitDef { name: "rad", base: &[("rad", 1)], display: &[("deg", "57.295779513082323")] },
    UnitDef { name: "rad/m", base: &[("m", -1), ("rad", 1)], display: &[("deg/m", "57.295779513082323")] },
    UnitDef { name: "rad/s2", base: &[("s", -2), ("rad", 1)], display: &[("deg/s2", "57.295779513082323")] },
    UnitDef { name: "N.s", base: &[("kg", 1), ("m", 1), ("s", -1)], display: &[] },
    UnitDef { name: "N.m.s", base: &[("kg", 1), ("m", 2), ("s", -1)], display: &[] },
    UnitDef { name: "Pa", base: &[("kg", 1), ("m", -1), ("s", -2)], display: &[("MPa", "1e-6"), ("GPa", "1e-9")] },
    UnitDef { name: "kg/m3", base: &[("kg", 1), ("m", -3)], display: &[] },
    UnitDef { name: "N/m", base: &[("kg", 1), ("s", -2)], display: &[("kN/m", "0.001")] },
    UnitDef { name: "N.m/m", base: &[("kg", 1), ("m", 1), ("s", -2)], display: &[] },
];
