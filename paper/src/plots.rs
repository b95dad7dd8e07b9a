//! The paper's Figures 8–17 from the paper-cycle recording, drawn with plotters into PNG
//! files. Labels use a font embedded from a crate, so they render on a machine without
//! system fonts. Long signals are drawn as min/max envelopes per pixel column.

use crate::analysis::{rms, window};
use crate::error::{Error, Result};
use crate::recording::Table;
use plotters::coord::Shift;
use plotters::prelude::*;
use rustfft::FftPlanner;
use rustfft::num_complex::Complex;
use std::path::{Path, PathBuf};
use std::sync::Once;

const FONT: &str = "sans-serif";
pub const PHASES: [RGBColor; 3] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
];

fn font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        let _ = plotters::style::register_font(
            FONT,
            FontStyle::Normal,
            epaint_default_fonts::UBUNTU_LIGHT,
        );
    });
}

fn perr<E: std::fmt::Display>(e: E) -> Error {
    Error::Plot(e.to_string())
}

/// A time series and its label for one panel.
pub struct Series<'a> {
    pub t: &'a [f64],
    pub y: &'a [f64],
    pub label: &'a str,
    pub color: RGBColor,
}

/// Min/max envelope of `y` over `t` in [t0, t1] on `bins` columns. Each column also takes
/// the previous column's last sample, so that a steep curve is drawn without gaps.
fn envelope(t: &[f64], y: &[f64], t0: f64, t1: f64, bins: usize) -> Vec<(f64, f64, f64)> {
    let r = window(t, t0, t1);
    let (t, y) = (&t[r.clone()], &y[r]);
    if t.len() <= 2 * bins {
        return t.iter().zip(y).map(|(&a, &b)| (a, b, b)).collect();
    }
    let per = t.len() as f64 / bins as f64;
    (0..bins)
        .filter_map(|b| {
            let (a, z) = (
                (b as f64 * per) as usize,
                (((b + 1) as f64 * per) as usize).min(t.len()),
            );
            let s = &y[a.saturating_sub(1)..z];
            (z > a).then(|| {
                (
                    t[a],
                    s.iter().cloned().fold(f64::MAX, f64::min),
                    s.iter().cloned().fold(f64::MIN, f64::max),
                )
            })
        })
        .collect()
}

/// An axis over the finite `values`, padded by 5 %: a constant gets ±1 (and 0) around it,
/// no values at all -1 … 1, so that an empty or flat window still has a range to draw.
fn axis(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo > hi {
        return (-1.0, 1.0);
    }
    if lo == hi {
        return (lo.min(0.0) - 1.0, hi.max(0.0) + 1.0);
    }
    let pad = 0.05 * (hi - lo);
    if (lo - pad).is_finite() && (hi + pad).is_finite() {
        (lo - pad, hi + pad)
    } else {
        (lo, hi)
    }
}

/// One panel of time series on `area` over the time window `range` (marked "no samples"
/// where the series have none in it).
pub fn panel(
    area: &DrawingArea<BitMapBackend, Shift>,
    title: &str,
    y_label: &str,
    range: (f64, f64),
    series: &[Series],
) -> Result<()> {
    font();
    let (t0, t1) = range;
    if !(t0 < t1 && t0.is_finite() && t1.is_finite()) {
        return Err(perr(format!("{title}: no time window {t0} … {t1} s")));
    }
    let envs: Vec<Vec<(f64, f64, f64)>> = series
        .iter()
        .map(|s| envelope(s.t, s.y, t0, t1, 1200))
        .collect();
    let (lo, hi) = axis(envs.iter().flatten().flat_map(|&(_, a, b)| [a, b]));
    let caption = if envs.iter().all(Vec::is_empty) {
        format!("{title} (no samples in {t0} … {t1} s)")
    } else {
        title.to_string()
    };
    let mut c = ChartBuilder::on(area)
        .caption(caption, (FONT, 18))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(60)
        .build_cartesian_2d(t0..t1, lo..hi)
        .map_err(perr)?;
    c.configure_mesh()
        .x_desc("time [s]")
        .y_desc(y_label)
        .label_style((FONT, 13))
        .draw()
        .map_err(perr)?;
    for (s, e) in series.iter().zip(&envs) {
        let color = s.color;
        // One path through each column's minimum and maximum: a band where the signal
        // oscillates within a column, a continuous line where it does not.
        c.draw_series(LineSeries::new(
            e.iter().flat_map(|&(t, a, b)| [(t, a), (t, b)]),
            color.stroke_width(1),
        ))
        .map_err(perr)?
        .label(s.label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
    }
    legend_at(&mut c, SeriesLabelPosition::UpperRight)
}

/// The legend box at `position`.
fn legend_at<'a, DB: DrawingBackend + 'a>(
    c: &mut ChartContext<
        'a,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    position: SeriesLabelPosition,
) -> Result<()> {
    c.configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT, 13))
        .draw()
        .map_err(perr)
}

/// A figure of `panels` rows written to `path`.
pub fn figure(
    path: &Path,
    rows: usize,
    cols: usize,
    draw: impl FnOnce(&[DrawingArea<BitMapBackend, Shift>]) -> Result<()>,
) -> Result<()> {
    let root = BitMapBackend::new(
        path,
        (1100 * cols as u32 / cols.max(1) as u32, 330 * rows as u32),
    )
    .into_drawing_area();
    root.fill(&WHITE).map_err(perr)?;
    let areas = root.split_evenly((rows, cols));
    draw(&areas)?;
    root.present().map_err(perr)?;
    Ok(())
}

/// Short-time Fourier transform magnitudes: Hann window of `n` samples, hop `hop`;
/// returns frame centre times and, per frame, amplitudes up to `f_max`.
pub fn stft(
    t: &[f64],
    x: &[f64],
    n: usize,
    hop: usize,
    dt: f64,
    f_max: f64,
) -> (Vec<f64>, Vec<Vec<f64>>) {
    let mut planner = FftPlanner::new();
    let fft = planner.plan_fft_forward(n);
    let bins = ((f_max * n as f64 * dt) as usize).min(n / 2);
    let win: Vec<f64> = (0..n)
        .map(|k| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / (n - 1) as f64).cos())
        .collect();
    let norm = 2.0 / win.iter().sum::<f64>();
    let (mut times, mut frames) = (Vec::new(), Vec::new());
    let mut start = 0;
    let mut buf = vec![Complex::new(0.0, 0.0); n];
    while start + n <= x.len() {
        let m = x[start..start + n].iter().sum::<f64>() / n as f64;
        for k in 0..n {
            buf[k] = Complex::new((x[start + k] - m) * win[k], 0.0);
        }
        fft.process(&mut buf);
        frames.push(buf[..bins].iter().map(|c| c.norm() * norm).collect());
        times.push(t[start + n / 2]);
        start += hop;
    }
    (times, frames)
}

/// A spectrogram (log amplitude) with marker lines `(label, times, frequencies)`.
fn spectrogram(
    path: &Path,
    title: &str,
    times: &[f64],
    frames: &[Vec<f64>],
    df: f64,
    lines: &[(&str, &[f64], Vec<f64>, RGBColor)],
) -> Result<()> {
    font();
    let (&[t0, t_next, ..], Some(&t1), Some(first)) = (times, times.last(), frames.first()) else {
        return Err(perr(format!(
            "{title}: the recording holds fewer than two windows"
        )));
    };
    let root = BitMapBackend::new(path, (1100, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(perr)?;
    let f_max = df * first.len() as f64;
    let mut c = ChartBuilder::on(&root)
        .caption(title, (FONT, 18))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(60)
        .build_cartesian_2d(t0..t1, 0.0..f_max)
        .map_err(perr)?;
    c.configure_mesh()
        .x_desc("time [s]")
        .y_desc("frequency [Hz]")
        .label_style((FONT, 13))
        .disable_mesh()
        .draw()
        .map_err(perr)?;
    let max = frames.iter().flatten().cloned().fold(1e-12, f64::max);
    let dt = t_next - t0;
    for (k, f) in frames.iter().enumerate() {
        let t = times[k];
        c.draw_series(f.iter().enumerate().map(|(b, &a)| {
            let level = ((a / max).max(1e-4).log10() / 4.0 + 1.0).clamp(0.0, 1.0);
            let color = HSLColor(0.7 - 0.7 * level, 0.9, 0.15 + 0.5 * level);
            Rectangle::new(
                [
                    (t - dt / 2.0, b as f64 * df),
                    (t + dt / 2.0, (b + 1) as f64 * df),
                ],
                color.filled(),
            )
        }))
        .map_err(perr)?;
    }
    // Dashed and thin, so that the spectrum's own line shows between the dashes.
    for (label, ts, fs, color) in lines {
        let color = *color;
        c.draw_series(DashedLineSeries::new(
            ts.iter()
                .zip(fs)
                .filter(|(_, f)| **f < f_max)
                .map(|(&t, &f)| (t, f)),
            6,
            6,
            color.stroke_width(1),
        ))
        .map_err(perr)?
        .label(*label)
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2)));
    }
    legend_at(&mut c, SeriesLabelPosition::UpperRight)?;
    root.present().map_err(perr)?;
    Ok(())
}

/// Windowed RMS of each sample block of `w` seconds.
fn windowed_rms(t: &[f64], x: &[f64], w: f64) -> (Vec<f64>, Vec<f64>) {
    let n = ((w / (t[1] - t[0])).round() as usize).max(1);
    x.chunks(n)
        .zip(t.chunks(n))
        .map(|(c, tc)| (tc[tc.len() / 2], rms(c)))
        .unzip()
}

/// All figures; returns the files written.
pub fn paper_cycle(dir: &Path) -> Result<Vec<PathBuf>> {
    let cyc = Table::read(&dir.join("cycle.csv"))?;
    let cur = Table::read(&dir.join("currents.csv"))?;
    let phases = crate::recording::phases(dir)?;
    let start_of = |name: &str| phases.iter().find(|(n, _)| n == name).map(|p| p.1);
    let (t, tc) = (cyc.col("time")?, cur.col("time")?);
    let end = *t.last().unwrap_or(&0.0);
    let dt = cur.step()?;
    let mut out = Vec::new();
    let kmh: Vec<f64> = cyc.col("car.v")?.iter().map(|v| v * 3.6).collect();
    let p = dir.join("fig08_torque_speed.png");
    figure(&p, 2, 1, |a| {
        panel(
            &a[0],
            "Fig. 8: motor torque",
            "torque [N·m]",
            (0.0, end),
            &[
                Series {
                    t,
                    y: cyc.col("motor1.T_e")?,
                    label: "T_e motor 1",
                    color: PHASES[0],
                },
                Series {
                    t,
                    y: cyc.col("motor1.T_ref")?,
                    label: "T_ref",
                    color: PHASES[1],
                },
            ],
        )?;
        panel(
            &a[1],
            "Fig. 8: vehicle speed",
            "speed [km/h]",
            (0.0, end),
            &[Series {
                t,
                y: &kmh,
                label: "car v",
                color: PHASES[2],
            }],
        )
    })?;
    out.push(p);
    for (who, fig, zoom_fig, rms_fig, spec) in [
        ("s", "09", "10", "11", true),
        // Rotor currents in rotor coordinates (at the slip frequency), as the paper's.
        ("rr", "15", "16", "17", false),
    ] {
        let cols: Vec<&[f64]> = ["a", "b", "c"]
            .iter()
            .map(|ph| cur.col(&format!("motor1.i_{who}_{ph}")))
            .collect::<Result<_>>()?;
        let labels = ["phase a", "phase b", "phase c"];
        let series = |i: usize| Series {
            t: tc,
            y: cols[i],
            label: labels[i],
            color: PHASES[i],
        };
        let name = if who == "s" { "stator" } else { "rotor" };
        let p = dir.join(format!("fig{fig}_{name}_currents.png"));
        figure(&p, 1, 1, |a| {
            panel(
                &a[0],
                &format!(
                    "Fig. {}: three-phase {name} currents",
                    fig.trim_start_matches('0')
                ),
                "current [A]",
                (0.0, end),
                &[series(0), series(1), series(2)],
            )
        })?;
        out.push(p);
        // The paper's zooms, in the phases of the paper cycle the run has.
        let zooms: Vec<(&str, f64, f64)> = [
            ("traction start", "traction", 0.0, 1.0),
            ("100 km/h", "constant 100 km/h", 10.0, 10.2),
            ("braking start", "braking", 0.0, 1.0),
            ("40 km/h", "constant 40 km/h", 10.0, 10.3),
        ]
        .into_iter()
        .filter_map(|(what, phase, a, b)| start_of(phase).map(|t| (what, t + a, t + b)))
        .collect();
        let p = dir.join(format!("fig{zoom_fig}_{name}_zoom.png"));
        figure(&p, zooms.len().max(1), 1, |a| {
            for (k, (what, z0, z1)) in zooms.iter().enumerate() {
                panel(
                    &a[k],
                    &format!(
                        "Fig. {}: {name} currents, {what}",
                        zoom_fig.trim_start_matches('0')
                    ),
                    "current [A]",
                    (*z0, *z1),
                    &[series(0), series(1), series(2)],
                )?;
            }
            Ok(())
        })?;
        out.push(p);
        let rmss: Vec<(Vec<f64>, Vec<f64>)> =
            cols.iter().map(|c| windowed_rms(tc, c, 0.5)).collect();
        let p = dir.join(format!("fig{rms_fig}_{name}_rms.png"));
        figure(&p, 1, 1, |a| {
            let s: Vec<Series> = (0..3)
                .map(|i| Series {
                    t: &rmss[i].0,
                    y: &rmss[i].1,
                    label: labels[i],
                    color: PHASES[i],
                })
                .collect();
            panel(
                &a[0],
                &format!(
                    "Fig. {}: RMS of the {name} currents (0.5 s windows)",
                    rms_fig
                ),
                "RMS current [A]",
                (0.0, end),
                &s,
            )
        })?;
        out.push(p);
        if spec {
            let omega = cyc.col("motor1.omega_rotor")?;
            let f_s = cyc.col("motor1.f_s")?;
            let n = (0.4 / dt) as usize;
            if !(2..=tc.len()).contains(&n) {
                return Err(Error::Data(format!(
                    "{}: {} rows every {dt} s hold no 0.4 s STFT window of at least 2 samples",
                    dir.join("currents.csv").display(),
                    tc.len()
                )));
            }
            let step = t.len() / 400;
            // Marker lines from block means (f_s is a per-step average of the flux rotation,
            // jittery where zero vectors stop the flux).
            let ts: Vec<f64> = t.chunks(step.max(1)).map(|c| c[c.len() / 2]).collect();
            let pick = |x: &[f64], k: f64| {
                x.chunks(step.max(1))
                    .map(|c| k * c.iter().sum::<f64>() / c.len() as f64)
                    .collect::<Vec<f64>>()
            };
            let tau = std::f64::consts::TAU;
            // The supply frequency and its harmonics smoothed over five blocks (≈ 2.5 s).
            let smooth = |x: Vec<f64>| -> Vec<f64> {
                (0..x.len())
                    .map(|k| {
                        let r = &x[k.saturating_sub(2)..(k + 3).min(x.len())];
                        r.iter().sum::<f64>() / r.len() as f64
                    })
                    .collect()
            };
            let f1 = smooth(pick(f_s, 1.0));
            let harmonic = |n: f64| f1.iter().map(|f| n * f).collect::<Vec<f64>>();
            for (i, ph) in ["a", "b", "c"].iter().enumerate() {
                let (times, frames) = stft(tc, cols[i], n, n / 2, dt, 800.0);
                let p = dir.join(format!("fig{}_stator_{ph}_stft.png", 12 + i));
                let lines = [
                    ("supply f1", &ts[..], f1.clone(), RGBColor(255, 255, 255)),
                    (
                        "pinion rotation fr",
                        &ts[..],
                        pick(omega, 1.0 / tau),
                        RGBColor(255, 0, 255),
                    ),
                    (
                        "mesh fc = 29 fr",
                        &ts[..],
                        pick(omega, 29.0 / tau),
                        RGBColor(255, 0, 0),
                    ),
                    ("5 f1", &ts[..], harmonic(5.0), RGBColor(0, 255, 255)),
                    ("7 f1", &ts[..], harmonic(7.0), RGBColor(255, 255, 0)),
                ];
                spectrogram(
                    &p,
                    &format!(
                        "Fig. {}: STFT of stator phase {ph} (0.4 s Hann windows)",
                        12 + i
                    ),
                    &times,
                    &frames,
                    1.0 / (n as f64 * dt),
                    &lines,
                )?;
                out.push(p);
            }
        }
    }
    Ok(out)
}

/// One curve of an x–y panel: a line, or markers for measured points.
pub struct Xy<'a> {
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub label: &'a str,
    pub color: RGBColor,
    pub markers: bool,
}

/// One panel of x–y curves on `area`.
pub fn xy_panel(
    area: &DrawingArea<BitMapBackend, Shift>,
    title: &str,
    labels: (&str, &str),
    curves: &[Xy],
) -> Result<()> {
    font();
    let (x0, x1) = axis(curves.iter().flat_map(|c| c.x.iter().copied()));
    let (y0, y1) = axis(curves.iter().flat_map(|c| c.y.iter().copied()));
    let mut c = ChartBuilder::on(area)
        .caption(title, (FONT, 18))
        .margin(8)
        .x_label_area_size(32)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(perr)?;
    c.configure_mesh()
        .x_desc(labels.0)
        .y_desc(labels.1)
        .label_style((FONT, 13))
        .draw()
        .map_err(perr)?;
    for curve in curves {
        let color = curve.color;
        let points = curve
            .x
            .iter()
            .zip(curve.y)
            .filter(|(a, b)| a.is_finite() && b.is_finite())
            .map(|(&a, &b)| (a, b));
        let drawn = if curve.markers {
            c.draw_series(points.map(|p| Circle::new(p, 2, color.filled())))
                .map_err(perr)?
        } else {
            c.draw_series(LineSeries::new(points, color.stroke_width(2)))
                .map_err(perr)?
        };
        drawn
            .label(curve.label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
    }
    legend_at(&mut c, SeriesLabelPosition::MiddleRight)
}

/// `envelope.png`: torque, power, stator current and flux over the rotor speed, measured
/// motoring and braking against the FMU's own limits.
pub fn envelope_figure(path: &Path, rows: &[[f64; 13]], i_max: f64) -> Result<()> {
    let col = |k: usize, dir: f64| -> Vec<f64> {
        rows.iter().filter(|r| r[1] == dir).map(|r| r[k]).collect()
    };
    let (w, w_b) = (col(0, 1.0), col(0, -1.0));
    let limit = col(3, 1.0);
    let neg: Vec<f64> = limit.iter().map(|t| -t).collect();
    let p_lim: Vec<f64> = limit.iter().zip(&w).map(|(t, w)| t * w / 1e3).collect();
    let p_neg: Vec<f64> = p_lim.iter().map(|p| -p).collect();
    let kw = |v: Vec<f64>| -> Vec<f64> { v.iter().map(|p| p / 1e3).collect() };
    let (p_m, p_b) = (kw(col(4, 1.0)), kw(col(4, -1.0)));
    let i_line = vec![i_max; w.len()];
    let (t_m, t_b) = (col(2, 1.0), col(2, -1.0));
    let (i_m, i_b, peak) = (col(6, 1.0), col(6, -1.0), col(7, 1.0));
    let (psi_ref, psi_m, psi_b) = (col(9, 1.0), col(8, 1.0), col(8, -1.0));
    let (red, blue, grey) = (PHASES[1], PHASES[0], RGBColor(120, 120, 120));
    let speed = "rotor speed [rad/s]";
    let xy = |x, y, label, color, markers| Xy {
        x,
        y,
        label,
        color,
        markers,
    };
    figure(path, 2, 2, |a| {
        xy_panel(
            &a[0],
            "Torque: measured (mean of T_e_avg) and the envelope T_limit",
            (speed, "torque [N·m]"),
            &[
                xy(&w, &limit, "T_limit", grey, false),
                xy(&w, &neg, "-T_limit", grey, false),
                xy(&w, &t_m, "motoring", blue, true),
                xy(&w_b, &t_b, "braking", red, true),
            ],
        )?;
        xy_panel(
            &a[1],
            "Mechanical power",
            (speed, "power [kW]"),
            &[
                xy(&w, &p_lim, "T_limit·ω", grey, false),
                xy(&w, &p_neg, "-T_limit·ω", grey, false),
                xy(&w, &p_m, "motoring", blue, true),
                xy(&w_b, &p_b, "braking", red, true),
            ],
        )?;
        xy_panel(
            &a[2],
            "Stator current",
            (speed, "current [A]"),
            &[
                xy(&w, &i_line, "I_max (amplitude)", grey, false),
                xy(&w, &i_m, "RMS, motoring", blue, true),
                xy(&w_b, &i_b, "RMS, braking", red, true),
                xy(
                    &w,
                    &peak,
                    "peak amplitude, motoring (steady)",
                    PHASES[2],
                    true,
                ),
            ],
        )?;
        xy_panel(
            &a[3],
            "Stator flux",
            (speed, "flux [Wb]"),
            &[
                xy(&w, &psi_ref, "reference psi_ref_fw", grey, false),
                xy(&w, &psi_m, "|psi_s|, motoring", blue, true),
                xy(&w_b, &psi_b, "|psi_s|, braking", red, true),
            ],
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_a_labelled_panel_to_png() {
        let t: Vec<f64> = (0..5000).map(|k| k as f64 * 1e-3).collect();
        let y: Vec<f64> = t
            .iter()
            .map(|s| (2.0 * std::f64::consts::PI * s).sin())
            .collect();
        // In memory: the axis-label band below the plot must hold glyph pixels.
        let (w, h) = (600u32, 300u32);
        let series = [Series {
            t: &t,
            y: &y,
            label: "sine",
            color: PHASES[0],
        }];
        let draw = |area: &DrawingArea<BitMapBackend, Shift>| {
            panel(area, "test", "y [1]", (0.0, 5.0), &series)
        };
        let mut buf = vec![255u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            draw(&root).unwrap();
            root.present().unwrap();
        }
        let dark_in_rows = |r0: u32, r1: u32| {
            (r0..r1)
                .flat_map(|r| (0..w).map(move |c| (r, c)))
                .filter(|(r, c)| buf[((r * w + c) * 3) as usize] < 100)
                .count()
        };
        assert!(dark_in_rows(h - 20, h) > 50, "x-axis label text rendered");
        assert!(dark_in_rows(0, 25) > 30, "caption rendered");
        // To a file: a PNG.
        let path = std::env::temp_dir().join(format!("cosim-plot-{}.png", std::process::id()));
        figure(&path, 1, 1, |a| draw(&a[0])).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        std::fs::remove_file(&path).ok();
    }

    #[test]
    fn envelope_of_a_steep_ramp_has_no_gaps() {
        let t: Vec<f64> = (0..100_000).map(|k| k as f64 * 1e-3).collect();
        let y: Vec<f64> = t.iter().map(|&s| 3.0 * s).collect();
        let e = envelope(&t, &y, 0.0, 100.0, 1000);
        assert_eq!(e.len(), 1000);
        for w in e.windows(2) {
            assert!(
                w[1].1 <= w[0].2,
                "column starts above the previous one's top: {w:?}"
            );
        }
        assert_eq!((e[0].1, e[999].2), (0.0, y[99_999]));
    }

    #[test]
    fn stft_finds_a_tone_in_its_bin() {
        let dt = 2e-4;
        let t: Vec<f64> = (0..20_000).map(|k| k as f64 * dt).collect();
        let x: Vec<f64> = t
            .iter()
            .map(|s| 3.0 * (2.0 * std::f64::consts::PI * 100.0 * s).sin())
            .collect();
        let (times, frames) = stft(&t, &x, 2000, 1000, dt, 400.0);
        assert_eq!(times.len(), 19);
        let df = 1.0 / (2000.0 * dt);
        let k = (0..frames[0].len())
            .max_by(|&a, &b| frames[3][a].total_cmp(&frames[3][b]))
            .unwrap();
        assert!((k as f64 * df - 100.0).abs() < df, "peak bin {k}");
        assert!(
            (frames[3][k] - 3.0).abs() < 0.05,
            "amplitude {}",
            frames[3][k]
        );
    }
}
