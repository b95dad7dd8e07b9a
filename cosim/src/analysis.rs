//! Signal analysis for the report: means, RMS, windowed RMS, level crossings, and the
//! amplitude spectrum at chosen frequencies (a DFT bin evaluated directly, with a Hann
//! window), used to find the supply frequency and to test for peaks at the mesh frequency
//! and the 5th and 7th harmonics.

use std::f64::consts::PI;

/// Indices of the samples with `t0 <= t < t1`.
pub fn window(t: &[f64], t0: f64, t1: f64) -> std::ops::Range<usize> {
    let a = t.partition_point(|&x| x < t0);
    let b = t.partition_point(|&x| x < t1);
    a..b
}

pub fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len() as f64
}

pub fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// Largest absolute value.
pub fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// First time at which `x` reaches `level` (rising if `rising`, else falling), linearly
/// interpolated.
pub fn crossing(t: &[f64], x: &[f64], level: f64, rising: bool) -> Option<f64> {
    (1..x.len()).find_map(|k| {
        let (a, b) = (x[k - 1] - level, x[k] - level);
        let hit = if rising {
            a < 0.0 && b >= 0.0
        } else {
            a > 0.0 && b <= 0.0
        };
        hit.then(|| t[k - 1] + (t[k] - t[k - 1]) * a / (a - b))
    })
}

/// Amplitude of the component at `f` Hz in uniformly sampled `x` (step `dt`): the DFT at
/// `f` with a Hann window, scaled so that a sinusoid of amplitude A gives A.
pub fn amplitude(x: &[f64], dt: f64, f: f64) -> f64 {
    let n = x.len();
    let (mut re, mut im, mut wsum) = (0.0, 0.0, 0.0);
    let m = mean(x);
    for (k, v) in x.iter().enumerate() {
        let w = 0.5 - 0.5 * (2.0 * PI * k as f64 / (n - 1) as f64).cos();
        let ph = 2.0 * PI * f * k as f64 * dt;
        re += w * (v - m) * ph.cos();
        im += w * (v - m) * ph.sin();
        wsum += w;
    }
    2.0 * re.hypot(im) / wsum
}

/// The frequency of largest amplitude in [lo, hi] Hz, searched on a grid of `step` Hz and
/// refined by a parabola through the best three points.
pub fn dominant_frequency(x: &[f64], dt: f64, lo: f64, hi: f64, step: f64) -> f64 {
    let n = ((hi - lo) / step).round() as usize;
    let amps: Vec<f64> = (0..=n)
        .map(|k| amplitude(x, dt, lo + k as f64 * step))
        .collect();
    let k = (0..amps.len())
        .max_by(|&a, &b| amps[a].total_cmp(&amps[b]))
        .unwrap_or(0);
    if k == 0 || k == n {
        return lo + k as f64 * step;
    }
    let (a, b, c) = (amps[k - 1], amps[k], amps[k + 1]);
    let d = 0.5 * (a - c) / (a - 2.0 * b + c);
    lo + (k as f64 + d) * step
}

/// How far the spectrum at `f` stands above its neighbourhood: the largest amplitude within
/// ±`tol` Hz of `f` over the median amplitude in `f` ± 15 % (outside ±2·`tol`).
pub fn peak_ratio(x: &[f64], dt: f64, f: f64, tol: f64) -> f64 {
    let grid = |a: f64, b: f64, n: usize| (0..=n).map(move |k| a + (b - a) * k as f64 / n as f64);
    let top = grid(f - tol, f + tol, 20)
        .map(|g| amplitude(x, dt, g))
        .fold(0.0, f64::max);
    let mut around: Vec<f64> = grid(0.85 * f, 1.15 * f, 120)
        .filter(|g| (g - f).abs() > 2.0 * tol)
        .map(|g| amplitude(x, dt, g))
        .collect();
    around.sort_by(f64::total_cmp);
    top / around[around.len() / 2].max(f64::MIN_POSITIVE)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signal(f: &[(f64, f64)], dt: f64, n: usize) -> Vec<f64> {
        (0..n)
            .map(|k| {
                f.iter()
                    .map(|(a, fr)| a * (2.0 * PI * fr * k as f64 * dt + 0.3).sin())
                    .sum()
            })
            .collect()
    }

    #[test]
    fn rms_and_peak_of_a_sinusoid() {
        let x = signal(&[(100.0, 50.0)], 1e-4, 10_000);
        assert!((rms(&x) - 100.0 / 2f64.sqrt()).abs() < 1e-6);
        assert!((peak(&x) - 100.0).abs() < 0.05);
    }

    #[test]
    fn amplitude_and_dominant_frequency() {
        let dt = 2e-4;
        let x = signal(&[(70.0, 48.7), (5.0, 5.0 * 48.7), (2.0, 706.0)], dt, 50_000);
        assert!((amplitude(&x, dt, 48.7) - 70.0).abs() < 0.5);
        assert!((dominant_frequency(&x, dt, 40.0, 60.0, 0.05) - 48.7).abs() < 0.02);
        assert!(peak_ratio(&x, dt, 5.0 * 48.7, 1.0) > 10.0);
        assert!(peak_ratio(&x, dt, 706.0, 2.0) > 10.0);
        assert!(
            peak_ratio(&x, dt, 7.0 * 48.7, 1.0) < 3.0,
            "no 7th harmonic in this signal"
        );
    }

    #[test]
    fn crossings_and_windows() {
        let t: Vec<f64> = (0..101).map(|k| k as f64 * 0.1).collect();
        let x: Vec<f64> = t.iter().map(|&s| 2.0 * s).collect();
        assert!((crossing(&t, &x, 5.05, true).unwrap() - 2.525).abs() < 1e-12);
        assert!(crossing(&t, &x, 5.0, false).is_none());
        assert_eq!(window(&t, 1.0, 2.0), 10..20);
        assert!((mean(&x[window(&t, 0.0, 10.0)]) - 9.9).abs() < 1e-12);
    }
}
