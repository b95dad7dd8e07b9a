//! The helical gear pair of Table 1: geometry after ISO 21771, mean mesh stiffness after
//! ISO 6336-1 method B, and the time variation of the mesh stiffness from the total length
//! of the contact lines. Everything is computed from the table, nothing is typed in.

use std::f64::consts::PI;

/// Table 1 of the paper, SI (m, rad, Pa), plus the standard basic rack (α_n = 20°,
/// h_aP = 1.0 m_n, h_fP = 1.25 m_n), which the paper does not state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearTable {
    pub z_pinion: f64,
    pub z_gear: f64,
    pub x_pinion: f64,
    pub x_gear: f64,
    pub module: f64,
    pub width: f64,
    pub helix: f64,
    pub pressure_angle: f64,
    pub young: f64,
    /// ISO 6336-1 C_M, read as the paper's "teeth stiffness ratio".
    pub c_m: f64,
    /// Basic-rack dedendum h_fP / m_n.
    pub dedendum: f64,
}

/// Derived geometry and stiffness.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gear {
    pub ratio: f64,
    pub alpha_t: f64,
    pub alpha_wt: f64,
    pub beta_b: f64,
    pub d1: f64,
    pub d2: f64,
    pub rb1: f64,
    pub rb2: f64,
    pub centre_distance: f64,
    pub eps_alpha: f64,
    pub eps_beta: f64,
    /// Single stiffness c′, N/(mm·µm).
    pub c_single: f64,
    /// Mesh stiffness c_γα, N/(mm·µm).
    pub c_gamma_alpha: f64,
    /// Mean mesh stiffness along the line of action, N/m.
    pub k_mean: f64,
}

fn involute(a: f64) -> f64 {
    a.tan() - a
}

impl Gear {
    pub fn new(t: &GearTable) -> Gear {
        let (z1, z2, mn, beta, an) = (t.z_pinion, t.z_gear, t.module, t.helix, t.pressure_angle);
        let alpha_t = (an.tan() / beta.cos()).atan();
        let beta_b = (beta.sin() * an.cos()).asin();
        let d1 = z1 * mn / beta.cos();
        let d2 = z2 * mn / beta.cos();
        let (rb1, rb2) = (0.5 * d1 * alpha_t.cos(), 0.5 * d2 * alpha_t.cos());
        // Working transverse pressure angle: inv α_wt = inv α_t + 2 tan α_n (x1+x2)/(z1+z2).
        let target = involute(alpha_t) + 2.0 * an.tan() * (t.x_pinion + t.x_gear) / (z1 + z2);
        let mut a = alpha_t;
        for _ in 0..50 {
            a -= (involute(a) - target) / a.tan().powi(2);
        }
        let alpha_wt = a;
        let centre_distance = 0.5 * (d1 + d2) * alpha_t.cos() / alpha_wt.cos();
        let ra1 = 0.5 * d1 + mn * (1.0 + t.x_pinion);
        let ra2 = 0.5 * d2 + mn * (1.0 + t.x_gear);
        let p_bt = PI * mn * alpha_t.cos() / beta.cos();
        let g_alpha = (ra1 * ra1 - rb1 * rb1).sqrt() + (ra2 * ra2 - rb2 * rb2).sqrt()
            - centre_distance * alpha_wt.sin();
        let eps_alpha = g_alpha / p_bt;
        let eps_beta = t.width * beta.sin() / (PI * mn);
        // ISO 6336-1 method B: q′ from the virtual numbers of teeth and profile shifts.
        let zn = |z: f64| z / (beta_b.cos().powi(2) * beta.cos());
        let (zn1, zn2) = (zn(z1), zn(z2));
        let (x1, x2) = (t.x_pinion, t.x_gear);
        let c = [
            0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182,
        ];
        let q = c[0]
            + c[1] / zn1
            + c[2] / zn2
            + c[3] * x1
            + c[4] * x1 / zn1
            + c[5] * x2
            + c[6] * x2 / zn2
            + c[7] * x1 * x1
            + c[8] * x2 * x2;
        let c_b = (1.0 + 0.5 * (1.2 - t.dedendum)) * (1.0 - 0.02 * (20.0 - an.to_degrees()));
        let c_single = (1.0 / q) * t.c_m * c_b * beta.cos() * (t.young / 206e9);
        let c_gamma_alpha = c_single * (0.75 * eps_alpha + 0.25);
        // N/(mm·µm) × width in mm = N/µm.
        let k_mean = c_gamma_alpha * (t.width * 1e3) * 1e6;
        Gear {
            ratio: z2 / z1,
            alpha_t,
            alpha_wt,
            beta_b,
            d1,
            d2,
            rb1,
            rb2,
            centre_distance,
            eps_alpha,
            eps_beta,
            c_single,
            c_gamma_alpha,
            k_mean,
        }
    }

    /// Stiffness shape L̂(φ): total contact-line length at mesh phase φ (in base pitches),
    /// over its mean ε_α·ε_β, so that the mean over a mesh period is 1.
    pub fn shape(&self, phase: f64) -> f64 {
        self.shape_and_slope(phase).0
    }

    /// L̂(φ) and its slope dL̂/dφ (for the parametric power ½ k̇ f²). Tooth pair n
    /// contributes the part of [φ+n−ε_β, φ+n] inside [0, ε_α]; with φ ∈ [0, 1) only
    /// n = 0 … ⌊ε_α + ε_β⌋ can.
    #[inline]
    pub fn shape_and_slope(&self, phase: f64) -> (f64, f64) {
        let (ea, eb) = (self.eps_alpha, self.eps_beta);
        let phi = phase - phase.floor();
        let (mut total, mut slope) = (0.0, 0.0);
        let n_max = (ea + eb).floor() as i32;
        for n in 0..=n_max {
            let top = phi + f64::from(n);
            let bottom = top - eb;
            let (hi, lo) = (top.min(ea), bottom.max(0.0));
            if hi > lo {
                total += hi - lo;
                if top < ea {
                    slope += 1.0;
                }
                if bottom > 0.0 {
                    slope -= 1.0;
                }
            }
        }
        let norm = 1.0 / (ea * eb);
        (total * norm, slope * norm)
    }
}
