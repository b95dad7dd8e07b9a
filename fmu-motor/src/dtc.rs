//! Direct torque control, Section 2.2.2 and Fig. 6 of the paper, sampled every `T_s`:
//!
//! 1. stator flux estimate, Eq. (13): `ψ̂ += T_s·(u − R_s·(i_k + i_{k−1})/2)` from the
//!    applied voltage and the sampled currents (trapezoidal);
//! 2. torque estimate, Eq. (14): `T̂ = n_p (ψ̂_α i_β − ψ̂_β i_α)`;
//! 3. speed PI with clamp and anti-windup (conditional integration) → `T_ref`, or `T_ref`
//!    given directly in torque-control mode;
//! 4. two-level flux and three-level torque hysteresis comparators;
//! 5. the sector of ψ̂ (six 60° sectors, sector 1 = [−30°, 30°));
//! 6. the switching table of Takahashi & Noguchi (1986): flux up → U(k+1)/U(k−1), flux down
//!    → U(k+2)/U(k−2), torque hold → the zero vector U0 or U7 that needs fewer commutations;
//!    torque hold with the flux below its band → U(k) (magnetising). Until the flux first
//!    reaches its band the torque demand is held (pre-magnetisation, about ψ*/|U| ≈ 2 ms).

use crate::frames::magnitude;
use crate::inverter::ZERO_AFTER;
use num_complex::Complex64 as C;

const SQRT3: f64 = 1.732_050_807_568_877_2;

/// Controller constants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DtcParams {
    pub psi_ref: f64,
    pub psi_band: f64,
    pub torque_band: f64,
    pub ts: f64,
    pub rs: f64,
    pub pole_pairs: f64,
    pub kp: f64,
    pub ki: f64,
    pub torque_max: f64,
}

/// Sector 1 … 6 of a flux vector; sector k spans [(k−1)·60° − 30°, (k−1)·60° + 30°).
/// Computed with comparisons against the boundary lines (no trigonometry).
#[inline]
pub fn sector(psi: C) -> u8 {
    let (x, y) = (psi.re, psi.im);
    let s1 = SQRT3 * y - x; // ≥ 0: angle in [30°, 210°]
    let s2 = SQRT3 * y + x; // ≥ 0: angle in [−30°, 150°]
    if s2 >= 0.0 && s1 < 0.0 {
        1
    } else if s1 >= 0.0 && x > 0.0 {
        2
    } else if x <= 0.0 && s2 > 0.0 {
        3
    } else if s2 <= 0.0 && s1 > 0.0 {
        4
    } else if s1 <= 0.0 && x < 0.0 {
        5
    } else {
        6
    }
}

/// Two-level flux comparator: `true` = increase the flux.
#[inline]
pub fn flux_comparator(increasing: bool, psi: f64, psi_ref: f64, band: f64) -> bool {
    if psi < psi_ref - band {
        true
    } else if psi > psi_ref + band {
        false
    } else {
        increasing
    }
}

/// Three-level torque comparator on `error = T_ref − T̂`: +1 (increase) when the error
/// exceeds the band, −1 (decrease) below minus the band, back to 0 (hold) when the error
/// crosses zero.
#[inline]
pub fn torque_comparator(state: i8, error: f64, band: f64) -> i8 {
    if error > band {
        1
    } else if error < -band {
        -1
    } else if (state == 1 && error <= 0.0) || (state == -1 && error >= 0.0) {
        0
    } else {
        state
    }
}

/// The switching table: the inverter vector (0 … 7) for sector, flux and torque demand;
/// `previous` decides the zero vector. `flux_low` (flux below its band) with a torque hold
/// selects the radial vector U(k) instead of a zero vector, so that a machine at rest or
/// under zero torque demand is magnetised (Takahashi's table alone would apply zero vectors
/// to an unmagnetised machine forever).
#[inline]
pub fn select_vector(sector: u8, flux_up: bool, torque: i8, previous: u8, flux_low: bool) -> u8 {
    let offset: i32 = match (flux_up, torque) {
        (_, 0) if flux_low => 0,
        (_, 0) => return ZERO_AFTER[previous as usize],
        (true, 1) => 1,
        (true, _) => -1,
        (false, 1) => 2,
        (false, _) => -2,
    };
    ((i32::from(sector) - 1 + offset).rem_euclid(6) + 1) as u8
}

/// Controller state (everything needed to continue bit-identically).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dtc {
    pub psi_est: C,
    pub i_prev: C,
    pub flux_up: bool,
    pub torque_state: i8,
    pub vector: u8,
    pub sector: u8,
    pub integral: f64,
    pub torque_est: f64,
    pub torque_ref: f64,
    pub samples: u64,
    /// False until the flux estimate first reaches its band: until then the torque demand
    /// is held at 0 and the machine is magnetised by radial vectors (pre-magnetisation).
    pub magnetised: bool,
}

impl Default for Dtc {
    fn default() -> Self {
        Dtc {
            psi_est: C::new(0.0, 0.0),
            i_prev: C::new(0.0, 0.0),
            flux_up: true,
            torque_state: 0,
            vector: 0,
            sector: 1,
            integral: 0.0,
            torque_est: 0.0,
            torque_ref: 0.0,
            samples: 0,
            magnetised: false,
        }
    }
}

/// What the torque reference comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reference {
    /// Speed PI on `omega_ref − omega_m` (rad/s).
    Speed { omega_ref: f64, omega_m: f64 },
    /// Torque reference given directly (N·m), clamped to ±T_max.
    Torque(f64),
}

impl Dtc {
    /// One controller sample: `i_s` is the sampled stator current, `u_applied` the vector
    /// voltage applied since the previous sample. Returns the vector for the next interval.
    #[inline]
    pub fn sample(&mut self, p: &DtcParams, i_s: C, u_applied: C, reference: Reference) -> u8 {
        if self.samples > 0 {
            self.psi_est += (u_applied - (i_s + self.i_prev) * (0.5 * p.rs)) * p.ts;
        }
        self.samples += 1;
        self.i_prev = i_s;
        self.torque_est = p.pole_pairs * (self.psi_est.re * i_s.im - self.psi_est.im * i_s.re);
        self.torque_ref = match reference {
            Reference::Torque(t) => t.clamp(-p.torque_max, p.torque_max),
            Reference::Speed { omega_ref, omega_m } => self.speed_pi(p, omega_ref - omega_m),
        };
        let mag = magnitude(self.psi_est);
        self.flux_up = flux_comparator(self.flux_up, mag, p.psi_ref, p.psi_band);
        self.magnetised |= mag >= p.psi_ref - p.psi_band;
        self.torque_state = if self.magnetised {
            torque_comparator(
                self.torque_state,
                self.torque_ref - self.torque_est,
                p.torque_band,
            )
        } else {
            0
        };
        self.sector = sector(self.psi_est);
        let flux_low = mag < p.psi_ref - p.psi_band;
        self.vector = select_vector(
            self.sector,
            self.flux_up,
            self.torque_state,
            self.vector,
            flux_low,
        );
        self.vector
    }

    /// Speed PI: `T = clamp(K_p e + I)`, the integral frozen while the output saturates in
    /// the direction of the error (conditional-integration anti-windup).
    fn speed_pi(&mut self, p: &DtcParams, e: f64) -> f64 {
        let unsat = p.kp * e + self.integral;
        let t = unsat.clamp(-p.torque_max, p.torque_max);
        let winding_up = (unsat > p.torque_max && e > 0.0) || (unsat < -p.torque_max && e < 0.0);
        if !winding_up {
            self.integral = (self.integral + p.ki * p.ts * e).clamp(-p.torque_max, p.torque_max);
        }
        t
    }
}
