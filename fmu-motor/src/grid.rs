//! Grid side, Eq. (12) and Table 3 of the paper:
//!
//! ```text
//! P_F = n·P_M / (η_g η_M η_i) + S_aux cos φ_aux        (traction, drawn from the catenary)
//! P_B = n·|P_M|·η_g η_M η_i − S_aux cos φ_aux          (braking, fed back)
//! ```
//!
//! The paper's "16" is read as `n` = 4 motor cars × 4 motors of an 8-car train; the braking
//! line of the paper omits it, which we take for a typo and apply `n` to both lines. `P_M` is
//! this motor's mechanical power. Sign of the output: positive = drawn, negative = fed
//! back, so braking gives `−P_B`. Eq. (12) takes the sign of `P_M` for the direction of the
//! flow; the DC link's is that of the motor's electrical power, which differs where the
//! losses outweigh the braking power (at low speed): there the electrical power is used
//! ([`Grid::catenary_power`]).

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub eta_g: f64,
    pub eta_m: f64,
    pub eta_i: f64,
    pub s_aux: f64,
    pub cos_phi_aux: f64,
    pub motors: f64,
}

impl Grid {
    /// Catenary power (W) for the mechanical power `p_m` and the electrical power `p_e` (W,
    /// positive = motoring, drawn) of one motor, both averages over a time that the DC link
    /// would average over (longer than the switching ripple of the field energy the machine
    /// exchanges with its DC link): Eq. (12) while the two have one sign; where they differ
    /// (the drive brakes but draws: plugging; or it motors while the field gives energy back)
    /// the electrical power through the drive and converter, `n p_e/(η_g η_i)` drawn or
    /// `n p_e η_g η_i` fed back: drawn exactly when the DC link draws.
    pub fn catenary_power(&self, p_m: f64, p_e: f64) -> f64 {
        let eta = self.eta_g * self.eta_m * self.eta_i;
        let eta_gi = self.eta_g * self.eta_i;
        let aux = self.s_aux * self.cos_phi_aux;
        let n = self.motors;
        match (p_m >= 0.0, p_e >= 0.0) {
            (true, true) => n * p_m / eta + aux,
            (false, false) => n * p_m * eta + aux,
            (false, true) => n * p_e / eta_gi + aux,
            (true, false) => n * p_e * eta_gi + aux,
        }
    }
}
