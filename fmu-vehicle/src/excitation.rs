//! The gear's own excitations, beside the time-varying mesh stiffness of [`crate::gear`]:
//! the unloaded static transmission error of each pair from its ISO 1328-1 accuracy grade,
//! run-out of pinion and gear, and a tooth fault. All are functions of the mesh cycles
//! turned (`turns`; a pinion revolution is `z_p` cycles, a gear revolution `z_g`), with the
//! wheels' rigid kinematics.
//!
//! - **Transmission error** e, m, along the line of action (the mesh force is
//!   k·(δ − e)): a harmonic series at the mesh frequency, amplitudes a₁ = ½·√(f_fα,1² +
//!   f_fα,2²) (the profile form deviations of the two wheels at their tolerances, added in
//!   quadrature), a₂ = a₁/2, a₃ = a₁/4, with fixed phases; and each wheel's tooth position
//!   deviations: single pitch deviations drawn uniformly within ±f_pt (seeded), their mean
//!   taken out so that they close over a revolution, the positions about their mean and
//!   scaled so that the cumulative pitch deviation stays within F_p, the position passing from tooth to tooth over a mesh cycle
//!   on a half cosine. The tolerances are ISO 1328-1:1995's formulas for grade 5 scaled
//!   by √2 per grade, with the pair's own d and m_n (the standard tabulates them at the
//!   geometric means of its ranges) and without its rounding.
//! - **Run-out**: an eccentricity of pinion or gear, projected on the line of action,
//!   e_r·sin(2π·turns/z) once per revolution of that wheel.
//! - **Tooth fault** on tooth 0 of pinion or gear, over the ε_γ mesh cycles that tooth is in
//!   contact, with a sin² window w: a crack as a loss of mesh stiffness k·(1 − loss·w), a
//!   spall as a profile deviation depth·w added to e.

use std::f64::consts::PI;

/// ISO 1328-1:1995 tolerances of one wheel, m, for accuracy grade `q` (1 to 12), reference
/// diameter `d` and normal module `m_n`, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Single pitch deviation f_pt.
    pub f_pt: f64,
    /// Cumulative pitch deviation F_p.
    pub cumulative: f64,
    /// Profile form deviation f_fα.
    pub f_fa: f64,
}

impl Tolerances {
    pub fn iso1328(q: i32, d: f64, m_n: f64) -> Tolerances {
        // The formulas take millimetres and give micrometres.
        let (d, m) = (d * 1e3, m_n * 1e3);
        let scale = 2f64.powf(0.5 * f64::from(q - 5)) * 1e-6;
        Tolerances {
            f_pt: (0.3 * (m + 0.4 * d.sqrt()) + 4.0) * scale,
            cumulative: (0.3 * m + 1.25 * d.sqrt() + 7.0) * scale,
            f_fa: (2.5 * m.sqrt() + 0.17 * d.sqrt() + 0.5) * scale,
        }
    }
}

/// Which wheel a fault is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wheel {
    Pinion,
    Gear,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Fault {
    pub wheel: Wheel,
    /// Fraction of the mesh stiffness lost at the fault's peak (a crack).
    pub stiffness_loss: f64,
    /// Profile deviation at the fault's peak, m (a spall).
    pub depth: f64,
}

/// The excitations of one pair.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Excitation {
    pub z_pinion: f64,
    pub z_gear: f64,
    /// Transmission-error amplitudes at 1, 2 and 3 times the mesh frequency, m.
    pub mesh: [f64; 3],
    /// Tooth position deviations of the pinion's and the gear's teeth, m.
    pub pitch: [Vec<f64>; 2],
    /// Eccentricities of pinion and gear on the line of action, m.
    pub runout: [f64; 2],
    pub fault: Option<Fault>,
    /// Mesh cycles a tooth is in contact (ε_γ = ε_α + ε_β).
    pub contact_cycles: f64,
}

/// Fixed phases of the mesh harmonics, rad.
const MESH_PHASES: [f64; 3] = [0.0, 1.1, 2.3];

/// A uniform number in [-1, 1) from xorshift64.
fn symmetric(state: &mut u64) -> f64 {
    let mut x = *state;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    *state = x;
    (x >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// Tooth position deviations of `z` teeth with single pitch deviations within ±`f_pt` and
/// a cumulative deviation within `cumulative`.
pub fn tooth_positions(z: usize, t: &Tolerances, seed: u64) -> Vec<f64> {
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut steps: Vec<f64> = (0..z).map(|_| t.f_pt * symmetric(&mut state)).collect();
    let mean = steps.iter().sum::<f64>() / z as f64;
    // Closing the revolution moves each step by the mean: scaled back within ±f_pt.
    let largest = steps.iter().map(|s| (s - mean).abs()).fold(0.0, f64::max);
    let shrink = if largest > t.f_pt {
        t.f_pt / largest
    } else {
        1.0
    };
    for s in &mut steps {
        *s = (*s - mean) * shrink;
    }
    let mut p = Vec::with_capacity(z);
    let mut at = 0.0;
    for s in steps {
        p.push(at);
        at += s;
    }
    // About their mean: a constant offset would only shift the mesh deflection (and, with
    // the stiffness variation, leak into the mesh line).
    let centre = p.iter().sum::<f64>() / z as f64;
    let (lo, hi) = p
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
    let k = if hi - lo > t.cumulative {
        t.cumulative / (hi - lo)
    } else {
        1.0
    };
    p.iter_mut().for_each(|x| *x = (*x - centre) * k);
    p
}

/// The position deviation between the teeth of `p` at `u` mesh cycles into a revolution
/// (half-cosine from tooth to tooth) and its derivative in cycles.
fn between_teeth(p: &[f64], u: f64) -> (f64, f64) {
    let z = p.len();
    let i = (u.floor() as usize).min(z - 1);
    let s = u - i as f64;
    let (a, b) = (p[i], p[(i + 1) % z]);
    let w = 0.5 * (1.0 - (PI * s).cos());
    (a + (b - a) * w, (b - a) * 0.5 * PI * (PI * s).sin())
}

impl Excitation {
    /// Whether it excites anything (the ideal gears of the default leave the mesh as it was).
    pub fn is_active(&self) -> bool {
        self.mesh.iter().any(|&a| a != 0.0)
            || self.runout.iter().any(|&e| e != 0.0)
            || self.pitch.iter().any(|p| p.iter().any(|&x| x != 0.0))
            || self.fault.is_some()
    }

    /// The fault window w and its derivative in cycles at `turns`.
    fn window(&self, turns: f64) -> (f64, f64) {
        let Some(f) = &self.fault else {
            return (0.0, 0.0);
        };
        let z = match f.wheel {
            Wheel::Pinion => self.z_pinion,
            Wheel::Gear => self.z_gear,
        };
        let u = turns.rem_euclid(z);
        let span = self.contact_cycles;
        if u >= span {
            return (0.0, 0.0);
        }
        let x = PI * u / span;
        (x.sin().powi(2), PI / span * (2.0 * x).sin())
    }

    /// Transmission error e, m, and de/dturns at `turns`.
    pub fn error(&self, turns: f64) -> (f64, f64) {
        let (mut e, mut de) = (0.0, 0.0);
        for (h, (&a, &phi)) in self.mesh.iter().zip(&MESH_PHASES).enumerate() {
            let w = 2.0 * PI * (h + 1) as f64;
            let (s, c) = (w * turns + phi).sin_cos();
            e += a * s;
            de += a * w * c;
        }
        for (k, z) in [self.z_pinion, self.z_gear].into_iter().enumerate() {
            let (s, c) = (2.0 * PI * turns / z).sin_cos();
            e += self.runout[k] * s;
            de += self.runout[k] * 2.0 * PI / z * c;
            if !self.pitch[k].is_empty() {
                let (x, dx) = between_teeth(&self.pitch[k], turns.rem_euclid(z));
                e += x;
                de += dx;
            }
        }
        if let Some(f) = &self.fault {
            let (w, dw) = self.window(turns);
            e += f.depth * w;
            de += f.depth * dw;
        }
        (e, de)
    }

    /// The factor on the mesh stiffness (a crack) and its derivative in cycles.
    pub fn stiffness(&self, turns: f64) -> (f64, f64) {
        match &self.fault {
            Some(f) if f.stiffness_loss != 0.0 => {
                let (w, dw) = self.window(turns);
                (1.0 - f.stiffness_loss * w, -f.stiffness_loss * dw)
            }
            _ => (1.0, 0.0),
        }
    }
}
