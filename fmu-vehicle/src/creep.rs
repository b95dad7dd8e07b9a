//! Tangential wheel–rail contact: Polach (2005, Wear 258) with falling friction for the
//! combined creepage, Kalker's linear coefficients for the initial slope.

use std::f64::consts::PI;

/// Polach's parameters of one adhesion condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polach {
    pub k_a: f64,
    pub k_s: f64,
    pub mu0: f64,
    /// Ratio of limit friction at infinite slip to μ0.
    pub a_inf: f64,
    /// Exponential friction decrease, s/m.
    pub b: f64,
}

impl Polach {
    /// Friction coefficient at slip speed `w` (m/s).
    #[inline]
    pub fn mu(&self, w: f64) -> f64 {
        self.mu0 * ((1.0 - self.a_inf) * (-self.b * w).exp() + self.a_inf)
    }

    /// Creep force magnitude over creepage, F/s, at creepage s = |ν| (s ≥ 0), for normal
    /// force `n`, the Kalker stiffness `gabc` = G·a·b·c (G shear modulus, a, b semi-axes, c
    /// Kalker coefficient, so that F → gabc·s·(k_A+k_S)/2 for small s) and friction μ.
    /// `F = 2Nμ/π [k_A ε/(1+(k_A ε)²) + atan(k_S ε)]`, `ε = π·gabc·s/(4 N μ)`.
    #[inline]
    pub fn force_per_creepage(&self, s: f64, n: f64, gabc: f64, mu: f64) -> f64 {
        if n <= 0.0 {
            return 0.0;
        }
        let kappa = PI * gabc / (4.0 * n * mu);
        let eps = kappa * s;
        let ka = self.k_a * eps;
        let ks = self.k_s * eps;
        let atan_over = if ks < 1e-8 { self.k_s } else { ks.atan() / eps };
        2.0 * n * mu / PI * kappa * (self.k_a / (1.0 + ka * ka) + atan_over)
    }
}

/// A tangential contact law: the creep force over the creepage of one contact. The wheel–rail
/// contact ([`crate::contact`]) sees only this; a new law is a new [`Creep`] variant here and
/// its parameters in [`crate::setup`].
pub trait CreepLaw {
    /// Creep force magnitude over creepage, F/s, at creepage `s` = |ν| (s ≥ 0) and slip
    /// speed `w` (m/s), for normal force `n` and the Kalker stiffness `gabc` = G·a·b·c
    /// (the initial slope: F → gabc·s for a law that follows Kalker's linear theory).
    fn force_per_creepage(&self, s: f64, w: f64, n: f64, gabc: f64) -> f64;

    /// The initial slope dF/ds at s = 0 for the Kalker stiffness `gabc`, N: the stiffness
    /// the integrator must resolve at low speed.
    fn initial_slope(&self, gabc: f64) -> f64;
}

impl CreepLaw for Polach {
    #[inline]
    fn force_per_creepage(&self, s: f64, w: f64, n: f64, gabc: f64) -> f64 {
        Polach::force_per_creepage(self, s, n, gabc, self.mu(w))
    }

    fn initial_slope(&self, gabc: f64) -> f64 {
        0.5 * (self.k_a + self.k_s) * gabc
    }
}

/// The creep laws the car can use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Creep {
    /// Polach (2005) with falling friction.
    Polach(Polach),
}

impl CreepLaw for Creep {
    #[inline]
    fn force_per_creepage(&self, s: f64, w: f64, n: f64, gabc: f64) -> f64 {
        match self {
            Creep::Polach(p) => CreepLaw::force_per_creepage(p, s, w, n, gabc),
        }
    }

    fn initial_slope(&self, gabc: f64) -> f64 {
        match self {
            Creep::Polach(p) => p.initial_slope(gabc),
        }
    }
}
