//! Two-level voltage-source inverter: the eight switching states U0 … U7 of the paper
//! (Section 2.2.1) and the star-connected load's phase voltages.
//!
//! Switching state `(S_a, S_b, S_c)`, `S = 1` when the phase is on the positive DC rail.
//! Phase-to-neutral voltages of an isolated-neutral star load:
//! `u_a = V_dc/3·(2S_a − S_b − S_c)` and cyclically. In the power-invariant frame the six
//! active vectors have magnitude `√(2/3)·V_dc` (Eq. (8) of the paper is the
//! amplitude-invariant form with magnitude `2/3·V_dc`; the two differ by √(3/2)).

use crate::frames::clarke;
use num_complex::Complex64 as C;

/// `(S_a, S_b, S_c)` of U0 … U7: U0 (000), U1 (100), U2 (110), U3 (010), U4 (011),
/// U5 (001), U6 (101), U7 (111). U1 … U6 lie at 0°, 60°, …, 300°.
pub const SWITCHES: [[u8; 3]; 8] = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0, 1, 1],
    [0, 0, 1],
    [1, 0, 1],
    [1, 1, 1],
];

/// Phase-to-neutral voltages (V) of vector `k` at DC-link voltage `vdc`.
pub fn phase_voltages(vdc: f64, k: u8) -> [f64; 3] {
    let [a, b, c] = SWITCHES[k as usize].map(f64::from);
    [
        vdc / 3.0 * (2.0 * a - b - c),
        vdc / 3.0 * (2.0 * b - a - c),
        vdc / 3.0 * (2.0 * c - a - b),
    ]
}

/// The eight vectors in the power-invariant αβ frame (V).
pub fn vectors(vdc: f64) -> [C; 8] {
    std::array::from_fn(|k| clarke(phase_voltages(vdc, k as u8)))
}

/// Number of inverter legs that change state between two vectors.
pub const fn commutations(from: u8, to: u8) -> u32 {
    let (a, b) = (SWITCHES[from as usize], SWITCHES[to as usize]);
    (a[0] != b[0]) as u32 + (a[1] != b[1]) as u32 + (a[2] != b[2]) as u32
}

/// The zero vector (U0 or U7) reached from vector `k` with fewer commutations.
pub const ZERO_AFTER: [u8; 8] = {
    let mut t = [0u8; 8];
    let mut k = 0;
    while k < 8 {
        t[k] = if commutations(k as u8, 7) < commutations(k as u8, 0) {
            7
        } else {
            0
        };
        k += 1;
    }
    t
};
