//! Power-invariant Clarke transform, Eq. (3) of the paper: `x_αβ = √(2/3)·[1 −½ −½; 0 √3/2 −√3/2]·x_abc`.
//! With this scaling `u_a·i_a + u_b·i_b + u_c·i_c = u_α·i_α + u_β·i_β`, and a balanced set of
//! phase RMS value `X` has the αβ magnitude `√3·X`.

use num_complex::Complex64 as C;

const K: f64 = 0.816_496_580_927_726; // √(2/3)
const S3_2: f64 = 0.866_025_403_784_438_6; // √3/2

/// abc → αβ (the zero sequence is dropped; the machine is star-connected without neutral).
#[inline]
pub fn clarke([a, b, c]: [f64; 3]) -> C {
    C::new(K * (a - 0.5 * b - 0.5 * c), K * S3_2 * (b - c))
}

/// αβ → abc with zero zero-sequence component.
#[inline]
pub fn inverse_clarke(x: C) -> [f64; 3] {
    [
        K * x.re,
        K * (-0.5 * x.re + S3_2 * x.im),
        K * (-0.5 * x.re - S3_2 * x.im),
    ]
}

/// |x| by `sqrt(re² + im²)`: the flux and current magnitudes here never come near overflow,
/// so the slower overflow-safe `hypot` of `Complex::norm` is not needed.
#[inline]
pub fn magnitude(x: C) -> f64 {
    x.norm_sqr().sqrt()
}
