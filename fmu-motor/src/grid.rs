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
//! back, so braking gives `−P_B`.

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
    /// Catenary power (W) for the mechanical power `p_m` (W, positive = motoring) of one motor.
    pub fn catenary_power(&self, p_m: f64) -> f64 {
        let eta = self.eta_g * self.eta_m * self.eta_i;
        let aux = self.s_aux * self.cos_phi_aux;
        if p_m >= 0.0 {
            self.motors * p_m / eta + aux
        } else {
            self.motors * p_m * eta + aux
        }
    }
}
