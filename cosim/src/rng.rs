//! A reproducible pseudo-random sequence: the master's choice of timed steps, and synthetic
//! test signals.

/// The next number of Marsaglia's xorshift64 sequence from `state` (not 0).
pub fn xorshift64(state: &mut u64) -> u64 {
    let mut x = *state;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    *state = x;
    x
}
