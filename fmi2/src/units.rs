//! The units a model may use, with their SI base-unit exponents and display units. The
//! modelDescription writer emits only those a model uses.

/// Exponents of kg, m, s, A, K, mol, cd, rad.
pub type BaseUnit = [i8; 8];

pub struct DisplayUnit {
    pub name: &'static str,
    /// display value = factor · SI value + offset
    pub factor: f64,
    pub offset: f64,
}

pub struct Unit {
    pub name: &'static str,
    pub base: BaseUnit,
    pub display: &'static [DisplayUnit],
}

const fn du(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

const RAD_TO_RPM: f64 = 60.0 / (2.0 * std::f64::consts::PI);
const RAD_TO_DEG: f64 = 180.0 / std::f64::consts::PI;

//                                   kg  m   s   A   K mol cd rad
pub static UNITS: &[Unit] = &[
    Unit {
        name: "1",
        base: [0, 0, 0, 0, 0, 0, 0, 0],
        display: &[du("%", 100.0)],
    },
    Unit {
        name: "s",
        base: [0, 0, 1, 0, 0, 0, 0, 0],
        display: &[du("ms", 1e3), du("us", 1e6)],
    },
    Unit {
        name: "Hz",
        base: [0, 0, -1, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "m",
        base: [0, 1, 0, 0, 0, 0, 0, 0],
        display: &[du("mm", 1e3)],
    },
    Unit {
        name: "m/s",
        base: [0, 1, -1, 0, 0, 0, 0, 0],
        display: &[du("km/h", 3.6)],
    },
    Unit {
        name: "m/s2",
        base: [0, 1, -2, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "kg",
        base: [1, 0, 0, 0, 0, 0, 0, 0],
        display: &[du("t", 1e-3)],
    },
    Unit {
        name: "kg.m2",
        base: [1, 2, 0, 0, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "N",
        base: [1, 1, -2, 0, 0, 0, 0, 0],
        display: &[du("kN", 1e-3)],
    },
    Unit {
        name: "N.m",
        base: [1, 2, -2, 0, 0, 0, 0, 0],
        display: &[du("kN.m", 1e-3)],
    },
    Unit {
        name: "N/m",
        base: [1, 0, -2, 0, 0, 0, 0, 0],
        display: &[du("MN/m", 1e-6)],
    },
    Unit {
        name: "N.s/m",
        base: [1, 0, -1, 0, 0, 0, 0, 0],
        display: &[du("kN.s/m", 1e-3)],
    },
    Unit {
        name: "N.m/rad",
        base: [1, 2, -2, 0, 0, 0, 0, -1],
        display: &[],
    },
    Unit {
        name: "N.m.s/rad",
        base: [1, 2, -1, 0, 0, 0, 0, -1],
        display: &[],
    },
    Unit {
        name: "rad",
        base: [0, 0, 0, 0, 0, 0, 0, 1],
        display: &[du("deg", RAD_TO_DEG)],
    },
    Unit {
        name: "rad/s",
        base: [0, 0, -1, 0, 0, 0, 0, 1],
        display: &[du("rpm", RAD_TO_RPM)],
    },
    Unit {
        name: "A",
        base: [0, 0, 0, 1, 0, 0, 0, 0],
        display: &[du("kA", 1e-3)],
    },
    Unit {
        name: "V",
        base: [1, 2, -3, -1, 0, 0, 0, 0],
        display: &[du("kV", 1e-3)],
    },
    Unit {
        name: "Ohm",
        base: [1, 2, -3, -2, 0, 0, 0, 0],
        display: &[du("mOhm", 1e3)],
    },
    Unit {
        name: "H",
        base: [1, 2, -2, -2, 0, 0, 0, 0],
        display: &[du("mH", 1e3)],
    },
    Unit {
        name: "Wb",
        base: [1, 2, -2, -1, 0, 0, 0, 0],
        display: &[],
    },
    Unit {
        name: "W",
        base: [1, 2, -3, 0, 0, 0, 0, 0],
        display: &[du("kW", 1e-3), du("MW", 1e-6)],
    },
    Unit {
        name: "VA",
        base: [1, 2, -3, 0, 0, 0, 0, 0],
        display: &[du("kVA", 1e-3)],
    },
];

/// Looks up a unit by name.
pub fn unit(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}
