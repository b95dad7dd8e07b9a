//! Hertz contact of two bodies with principal curvature sums A (rolling direction) and
//! B (lateral), after Johnson, *Contact Mechanics* (1985), §4.2, with the complete elliptic
//! integrals computed by the arithmetic–geometric mean.

use std::f64::consts::PI;

/// K(e) and E(e) for modulus e (e² = 1 − b²/a²).
pub fn elliptic_ke(e: f64) -> (f64, f64) {
    let k = (1.0 - e * e).sqrt();
    let (mut a, mut g) = (1.0, k);
    let mut sum = 0.5 * e * e;
    let mut pow = 0.5;
    for _ in 0..40 {
        let an = 0.5 * (a + g);
        let gn = (a * g).sqrt();
        let cn = 0.5 * (a - g);
        pow *= 2.0;
        sum += pow * cn * cn;
        a = an;
        g = gn;
        if cn.abs() < 1e-17 {
            break;
        }
    }
    let kk = PI / (2.0 * a);
    (kk, kk * (1.0 - sum))
}

/// The result of a Hertz contact at normal load N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hertz {
    /// Semi-axis along the curvature sum A (rolling direction), m.
    pub a: f64,
    /// Semi-axis along B, m.
    pub b: f64,
    /// Approach of distant points, m.
    pub delta: f64,
    /// Peak pressure, Pa.
    pub p0: f64,
}

/// Hertz contact for curvature sums `big_a ≤ big_b` (1/m, each half the sum of principal
/// curvatures), equal elastic materials (E, ν) and load N.
pub fn hertz(big_a: f64, big_b: f64, young: f64, poisson: f64, n: f64) -> Hertz {
    let e_star = young / (2.0 * (1.0 - poisson * poisson));
    let ratio = big_b / big_a;
    // Solve B/A = [(a/b)² E − K]/[K − E] for the eccentricity by bisection on e².
    let f = |e2: f64| {
        let e = e2.sqrt();
        let (k, ee) = elliptic_ke(e);
        ((ee / (1.0 - e2)) - k) / (k - ee) - ratio
    };
    let (mut lo, mut hi) = (1e-12, 1.0 - 1e-15);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 { hi = mid } else { lo = mid }
    }
    let e2 = 0.5 * (lo + hi);
    let (k, ee) = elliptic_ke(e2.sqrt());
    let a = (3.0 * n * (k - ee) / (2.0 * PI * big_a * e_star * e2)).cbrt();
    let b = a * (1.0 - e2).sqrt();
    let delta = 3.0 * n * k / (2.0 * PI * a * e_star);
    let p0 = 3.0 * n / (2.0 * PI * a * b);
    Hertz { a, b, delta, p0 }
}
