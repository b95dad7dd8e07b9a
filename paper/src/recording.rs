//! The files a run of the master writes, read back: a CSV of numbers under a header of names
//! (`cycle.csv`, `currents.csv`, any recording), the phases entered (`phases.csv`) and the
//! instances' parameters (`parameters.csv`).

use cosim::error::{Error, Result};
use std::collections::BTreeMap;
use std::path::Path;

/// Columns of a CSV written by the master.
pub struct Table {
    pub columns: BTreeMap<String, Vec<f64>>,
    /// The file read, for messages.
    path: String,
}

impl Table {
    /// Reads a CSV of numbers under a header of names; every row holds one value per name.
    pub fn read(path: &Path) -> Result<Table> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| Error::Io(format!("cannot read {}: {e}", path.display())))?;
        let mut lines = text.lines();
        let names: Vec<String> = lines
            .next()
            .unwrap_or("")
            .split(',')
            .map(|s| s.trim_matches('"').to_string())
            .collect();
        let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
        for (n, line) in lines.enumerate() {
            let width = line.split(',').count();
            if width != names.len() {
                return Err(Error::Io(format!(
                    "{}:{}: {width} value(s) under a header of {} columns",
                    path.display(),
                    n + 2,
                    names.len()
                )));
            }
            for (k, x) in line.split(',').enumerate() {
                let v = x.parse().map_err(|_| {
                    Error::Io(format!(
                        "{}:{}: '{x}' is not a number",
                        path.display(),
                        n + 2
                    ))
                })?;
                if let Some(c) = cols.get_mut(k) {
                    c.push(v);
                }
            }
        }
        Ok(Table {
            columns: names.into_iter().zip(cols).collect(),
            path: path.display().to_string(),
        })
    }

    /// The sampling step of the time column (from its first two rows).
    pub fn step(&self) -> Result<f64> {
        match self.col("time")? {
            [t0, t1, ..] if t1 > t0 => Ok(t1 - t0),
            [t0, t1, ..] => Err(Error::Io(format!(
                "{}: time does not increase ({t0} s, then {t1} s)",
                self.path
            ))),
            short => Err(Error::Io(format!(
                "{}: {} row(s), a sampled signal needs at least 2",
                self.path,
                short.len()
            ))),
        }
    }

    pub fn col(&self, name: &str) -> Result<&[f64]> {
        self.columns
            .get(name)
            .map(Vec::as_slice)
            .ok_or_else(|| Error::Io(format!("{}: no column '{name}'", self.path)))
    }
}

/// The phases a run entered, from `phases.csv`: name and start time, in order.
pub fn phases(dir: &Path) -> Result<Vec<(String, f64)>> {
    let path = dir.join("phases.csv");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| Error::Io(format!("cannot read {}: {e}", path.display())))?;
    text.lines()
        .enumerate()
        .skip(1)
        .map(|(n, l)| {
            let (name, start) = l.rsplit_once(',').unwrap_or((l, ""));
            let start = start.parse().map_err(|_| {
                Error::Io(format!(
                    "{}:{}: '{start}' is not a start time",
                    path.display(),
                    n + 1
                ))
            })?;
            Ok((name.trim_matches('"').to_string(), start))
        })
        .collect()
}

/// The start times of a run of four phases (the high-speed run), from `phases.csv`.
pub fn phase_starts(dir: &Path) -> Result<Vec<f64>> {
    let starts: Vec<f64> = phases(dir)?.into_iter().map(|(_, t)| t).collect();
    if starts.len() != 4 {
        return Err(Error::Io(format!(
            "expected the four phases of the scenario in phases.csv, found {} (the run ended before its last phase?)",
            starts.len()
        )));
    }
    Ok(starts)
}

/// The instances' parameter values of a run, from `parameters.csv`, by `instance.variable`.
pub fn parameters(dir: &Path) -> Result<BTreeMap<String, f64>> {
    let path = dir.join("parameters.csv");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| Error::Io(format!("cannot read {}: {e}", path.display())))?;
    text.lines()
        .enumerate()
        .skip(1)
        .map(|(n, l)| {
            let fields: Vec<&str> = l.split(',').map(|f| f.trim_matches('"')).collect();
            match fields[..] {
                [inst, var, x] => x
                    .parse()
                    .map(|x| (format!("{inst}.{var}"), x))
                    .map_err(|_| {
                        Error::Io(format!(
                            "{}:{}: '{x}' is not a number",
                            path.display(),
                            n + 1
                        ))
                    }),
                _ => Err(Error::Io(format!(
                    "{}:{}: expected instance, variable, value",
                    path.display(),
                    n + 1
                ))),
            }
        })
        .collect()
}
