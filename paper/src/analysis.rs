//! Signal analysis for the report: means, RMS, windowed RMS, level crossings, the
//! amplitude spectrum at chosen frequencies (a DFT bin evaluated directly, with a Hann
//! window) to find the supply frequency, and Welch's averaged spectrum to test for lines at
//! the mesh frequency and the 5th and 7th harmonics against the noise around them.

use std::f64::consts::PI;

/// Indices of the samples with `t0 <= t < t1` (none if `t1 <= t0`).
pub fn window(t: &[f64], t0: f64, t1: f64) -> std::ops::Range<usize> {
    let a = t.partition_point(|&x| x < t0);
    let b = t.partition_point(|&x| x < t1).max(a);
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
/// refined by a parabola through the best three points; NaN for fewer than two samples.
pub fn dominant_frequency(x: &[f64], dt: f64, lo: f64, hi: f64, step: f64) -> f64 {
    if x.len() < 2 {
        return f64::NAN;
    }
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

/// Welch's averaged amplitude spectrum of uniformly sampled `x` (step `dt`): Hann-windowed
/// segments of `seg` samples overlapping by half, power averaged over the segments, scaled
/// so that a sinusoid of amplitude A at a bin's frequency reads A. Returns the bin spacing
/// (Hz) and the amplitudes from 0 Hz up to the Nyquist frequency.
pub fn welch(x: &[f64], dt: f64, seg: usize) -> (f64, Vec<f64>) {
    let seg = seg.clamp(2, x.len().max(2));
    let w: Vec<f64> = (0..seg)
        .map(|k| 0.5 - 0.5 * (2.0 * PI * k as f64 / seg as f64).cos())
        .collect();
    let wsum: f64 = w.iter().sum();
    let fft = rustfft::FftPlanner::new().plan_fft_forward(seg);
    let mut power = vec![0.0; seg / 2 + 1];
    let mut buf = vec![rustfft::num_complex::Complex::new(0.0, 0.0); seg];
    let mut count = 0;
    let mut start = 0;
    while start + seg <= x.len() {
        let part = &x[start..start + seg];
        let m = mean(part);
        for ((b, &v), &wk) in buf.iter_mut().zip(part).zip(&w) {
            *b = rustfft::num_complex::Complex::new(wk * (v - m), 0.0);
        }
        fft.process(&mut buf);
        for (p, b) in power.iter_mut().zip(&buf) {
            *p += b.norm_sqr();
        }
        count += 1;
        start += seg / 2;
    }
    let amps = power
        .iter()
        .map(|p| 2.0 * (p / count.max(1) as f64).sqrt() / wsum)
        .collect();
    (1.0 / (seg as f64 * dt), amps)
}

/// The Welch spectrum of 1 s segments (1 Hz bins) of `x` around a line at `f`: the bins
/// within ±`tol` Hz of `f`, and the ±`tol` windows tiling `f` ± 15 % (at least
/// ± [`MIN_AROUND`]) outside ±2·`tol`, where the noise around it is read.
struct Around {
    amps: Vec<f64>,
    at: std::ops::RangeInclusive<usize>,
    windows: Vec<std::ops::RangeInclusive<usize>>,
}

impl Around {
    /// Or why there is none: a window `f` ± `tol` that is not within the spectrum (0 to the
    /// Nyquist frequency), or no neighbourhood window that fits (`f` below about
    /// 10·(2·`tol` + 1 Hz)).
    fn new(x: &[f64], dt: f64, f: f64, tol: f64) -> Result<Around, String> {
        let around_span = (0.15 * f).max(MIN_AROUND);
        let (df, amps) = welch(x, dt, (1.0 / dt).round() as usize);
        let nyquist = df * (amps.len() - 1) as f64;
        let inside = |c: f64| c - tol >= 0.0 && c + tol <= nyquist;
        if !inside(f) {
            return Err(format!(
                "{f} ± {tol} Hz is not within the spectrum (0 … {nyquist} Hz)"
            ));
        }
        let bins = |c: f64| {
            let lo = ((c - tol) / df).ceil().max(0.0) as usize;
            let hi = (((c + tol) / df).floor() as usize).min(amps.len() - 1);
            lo..=hi.max(lo)
        };
        let step = 2.0 * tol + df;
        let mut windows = Vec::new();
        let mut k = 2.0;
        while k * step + tol <= around_span {
            for c in [f - k * step, f + k * step] {
                if inside(c) {
                    windows.push(bins(c));
                }
            }
            k += 1.0;
        }
        if windows.is_empty() {
            return Err(format!(
                "no ±{tol} Hz window for the noise around {f} Hz fits within ±{around_span:.1} Hz of it (too low a frequency)"
            ));
        }
        Ok(Around {
            at: bins(f),
            amps,
            windows,
        })
    }

    fn largest(&self, bins: &std::ops::RangeInclusive<usize>) -> f64 {
        self.amps[bins.clone()].iter().cloned().fold(0.0, f64::max)
    }
}

/// A spectral line at `f` and how far it stands above its neighbourhood, as a detector
/// that noise alone cannot pass: on the Welch spectrum of 1 s segments (1 Hz bins, averaged
/// so that the noise floor is steady), the largest amplitude within ±`tol` Hz of `f`, and
/// its ratio to the median of the same statistic (the largest in a ±`tol` window) on the
/// windows tiling `f` ± 15 % (at least ± [`MIN_AROUND`]) outside ±2·`tol`. Noise of any
/// level gives a ratio of about 1; a line gives its amplitude over the floor, which depends
/// on the noise: a recording's aliased switching noise, and so its rate, moves it (for a
/// line's size, [`line_amplitude()`]). Returns (amplitude, ratio), or why there is none
/// (see `Around::new`).
pub fn line(x: &[f64], dt: f64, f: f64, tol: f64) -> Result<(f64, f64), String> {
    let s = Around::new(x, dt, f, tol)?;
    let mut around: Vec<f64> = s.windows.iter().map(|w| s.largest(w)).collect();
    around.sort_by(f64::total_cmp);
    let floor = around[around.len() / 2];
    let top = s.largest(&s.at);
    Ok((top, top / floor.max(f64::MIN_POSITIVE)))
}

/// The power of one sinusoid summed over the bins of a Hann-windowed spectrum, in units of
/// its on-bin power (the window's equivalent noise bandwidth, bins): N Σw² / (Σw)² =
/// N (3N/8) / (N/2)² = 1.5.
const HANN_BINS: f64 = 1.5;

/// The amplitude of a sinusoid at `f` (within ±`tol` Hz, `tol` ≥ 2 bins so that the Hann
/// window's main lobe is inside), whatever the noise under it: on the Welch spectrum of
/// 1 s segments, the power in the bins within ±`tol` Hz of `f`, less the noise's share of
/// them (the median power of a bin of the windows around, as [`line()`] reads them), over
/// the `HANN_BINS` a sinusoid's power spreads over. A noise floor raised by aliasing (a
/// lower recording rate) is subtracted, not added, so the value does not depend on the
/// recording rate; noise alone reads its fluctuation, about one bin's amplitude. Or why there is none (as [`line()`]).
pub fn line_amplitude(x: &[f64], dt: f64, f: f64, tol: f64) -> Result<f64, String> {
    let s = Around::new(x, dt, f, tol)?;
    let mut noise: Vec<f64> = s
        .windows
        .iter()
        .flat_map(|w| s.amps[w.clone()].iter().map(|a| a * a))
        .collect();
    noise.sort_by(f64::total_cmp);
    let per_bin = noise[noise.len() / 2];
    let bins = s.at.clone().count() as f64;
    let power: f64 = s.amps[s.at.clone()].iter().map(|a| a * a).sum();
    Ok(((power - bins * per_bin).max(0.0) / HANN_BINS).sqrt())
}

/// The amplitude of a sinusoid at `f` that stands far above the noise (a supply frequency),
/// as [`line_amplitude()`] reads it but with nothing subtracted: the power within ±`tol` Hz
/// of `f` (`tol` ≥ 2 bins) of the Welch spectrum of 1 s segments, over `HANN_BINS`.
pub fn band_amplitude(x: &[f64], dt: f64, f: f64, tol: f64) -> f64 {
    let (df, amps) = welch(x, dt, (1.0 / dt).round() as usize);
    let power: f64 = amps
        .iter()
        .enumerate()
        .filter(|&(k, _)| (k as f64 * df - f).abs() <= tol)
        .map(|(_, a)| a * a)
        .sum();
    (power / HANN_BINS).sqrt()
}

/// The `order`-th harmonic of a supply whose frequency f₁ is the dominant one in
/// [`lo`, `hi`] Hz: its amplitude at `order`·f₁ by [`line_amplitude()`] and the
/// fundamental's by [`band_amplitude()`], both within ±`tol` Hz; (harmonic, fundamental).
pub fn harmonic(
    x: &[f64],
    dt: f64,
    order: f64,
    (lo, hi): (f64, f64),
    tol: f64,
) -> Result<(f64, f64), String> {
    let f1 = dominant_frequency(x, dt, lo, hi, 0.05);
    Ok((
        line_amplitude(x, dt, order * f1, tol)?,
        band_amplitude(x, dt, f1, tol),
    ))
}

/// The least half width of the neighbourhood [`line()`] reads the noise in, Hz: a line at
/// 10 Hz (a gear's rotation) has its noise read within ±6 Hz, not ±1.5 Hz.
pub const MIN_AROUND: f64 = 6.0;

/// The ratio of [`line()`], NaN where there is none.
pub fn peak_ratio(x: &[f64], dt: f64, f: f64, tol: f64) -> f64 {
    line(x, dt, f, tol).map_or(f64::NAN, |(_, r)| r)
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

    /// Gaussian white noise of unit variance (xorshift64 and Box–Muller: reproducible).
    fn noise(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        let mut uniform = || (cosim::rng::xorshift64(&mut s) >> 11) as f64 / (1u64 << 53) as f64;
        (0..n)
            .map(|_| {
                let (u, v) = (uniform().max(1e-300), uniform());
                (-2.0 * u.ln()).sqrt() * (2.0 * PI * v).cos()
            })
            .collect()
    }

    #[test]
    fn welch_reads_a_tone_and_the_white_noise_floor() {
        let (dt, n) = (2e-4, 50_000);
        let x: Vec<f64> = signal(&[(0.5, 700.0)], dt, n)
            .iter()
            .zip(noise(n, 7))
            .map(|(a, b)| a + b)
            .collect();
        let (df, amps) = welch(&x, dt, 5000);
        assert!((df - 1.0).abs() < 1e-12);
        assert!((amps[700] - 0.5).abs() < 0.05, "{}", amps[700]);
        // White noise of variance 1: E|X|^2 = sum w^2 = 3N/8 and sum w = N/2 give a mean
        // power 4 * (3N/8) / (N/2)^2 = 6/N per bin.
        let floor = (amps[300..600].iter().map(|a| a * a).sum::<f64>() / 300.0).sqrt();
        let expected = (6.0 / 5000.0f64).sqrt();
        assert!(
            (floor / expected - 1.0).abs() < 0.05,
            "{floor} vs {expected}"
        );
    }

    #[test]
    fn peak_ratio_finds_lines_and_not_noise() {
        let (dt, n) = (2e-4, 50_000);
        let with = |tones: &[(f64, f64)], seed| -> Vec<f64> {
            signal(tones, dt, n)
                .iter()
                .zip(noise(n, seed))
                .map(|(a, b)| a + b)
                .collect()
        };
        // Noise alone: about 1 at any frequency and for any noise level.
        for (seed, f, tol) in [
            (1, 706.0, 2.0),
            (2, 244.0, 1.0),
            (3, 342.0, 1.0),
            (4, 1100.0, 2.0),
        ] {
            let r = peak_ratio(&with(&[], seed), dt, f, tol);
            assert!((0.6..1.6).contains(&r), "noise at {f} Hz: {r}");
        }
        // A line 10x the bin's noise floor (0.035) stands out; one at the floor does not.
        let (amp, ratio) = line(&with(&[(0.35, 706.3)], 5), dt, 706.0, 2.0).unwrap();
        assert!(ratio > 5.0 && (amp - 0.35).abs() < 0.06, "{amp} {ratio}");
        let r = peak_ratio(&with(&[(0.03, 706.3)], 6), dt, 706.0, 2.0);
        assert!(r < 2.0, "{r}");
        // Beyond the Nyquist frequency (2500 Hz here) there is nothing to read.
        let e = line(&with(&[], 8), dt, 2499.0, 2.0).unwrap_err();
        assert!(e.contains("not within the spectrum"), "{e}");
        assert!(peak_ratio(&with(&[], 8), dt, 2499.0, 2.0).is_nan());
        // Near it, the neighbourhood keeps to the spectrum.
        let (a, r) = line(&with(&[(1.0, 2400.0)], 9), dt, 2400.0, 2.0).unwrap();
        assert!((a - 1.0).abs() < 0.1 && r > 10.0, "{a} {r}");
    }

    #[test]
    fn a_harmonic_reads_the_same_amplitude_at_any_recording_rate() {
        // A 100 A supply at 48.73 Hz (between bins) with a 2.0 A 5th and a 1.2 A 7th
        // harmonic, over white noise of 10 A sampled at 40 kHz; recorded by keeping every
        // 8th, 4th or 2nd sample (5, 10, 20 kHz), as a recorder samples the current: the
        // noise above each Nyquist frequency folds into the band, so its density rises as
        // the rate falls, 4× from 20 to 5 kHz.
        let (f1, rate, seconds) = (48.73, 40_000.0, 10.0);
        let n = (rate * seconds) as usize;
        let tones = [(100.0, f1), (2.0, 5.0 * f1), (1.2, 7.0 * f1)];
        let fine: Vec<f64> = signal(&tones, 1.0 / rate, n)
            .iter()
            .zip(noise(n, 11))
            .map(|(a, b)| a + 10.0 * b)
            .collect();
        let mut ratios = Vec::new();
        for keep in [8, 4, 2] {
            let dt = keep as f64 / rate;
            let x: Vec<f64> = fine.iter().step_by(keep).copied().collect();
            for (order, want) in [(5.0, 2.0), (7.0, 1.2)] {
                let (a, a1) = harmonic(&x, dt, order, (45.0, 52.0), 2.0).unwrap();
                let khz = rate / keep as f64 / 1e3;
                assert!(
                    (a / want - 1.0).abs() < 0.03,
                    "{order}th at {khz} kHz: {a} A"
                );
                assert!((a1 / 100.0 - 1.0).abs() < 0.002, "{a1} A at {khz} kHz");
                // Of a 100 A fundamental, `want` A is `want` %.
                let pct = 100.0 * a / a1;
                assert!((pct - want).abs() < 0.06, "{pct} % at {khz} kHz");
            }
            ratios.push(peak_ratio(&x, dt, 5.0 * f1, 1.0));
            // Noise alone reads about its fluctuation, not its level: within the amplitude
            // of one bin of its Welch spectrum, 10 A · √(6/N) for N samples a segment
            // (`welch_reads_a_tone_and_the_white_noise_floor`).
            let quiet: Vec<f64> = noise(x.len(), 12 + keep as u64)
                .iter()
                .map(|v| 10.0 * v)
                .collect();
            let a = line_amplitude(&quiet, dt, 5.0 * f1, 2.0).unwrap();
            let bin = 10.0 * (6.0 * dt).sqrt();
            assert!(
                a < 1.5 * bin,
                "noise alone at {keep}: {a} A against {bin} A"
            );
        }
        // The ratio over the noise around does depend on the rate: about √2 per doubling.
        assert!(ratios[2] > 1.6 * ratios[0], "{ratios:?}");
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
