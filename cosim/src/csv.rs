//! Streaming CSV for results: rows are batched and formatted and written by a writer thread
//! (shortest round-trip floats with ryu), so the stepping thread only copies numbers. Memory
//! stays bounded (a bounded channel of batches) however long the run.

use crate::error::{Error, Result};
use std::io::Write;
use std::path::Path;
use std::sync::mpsc::{SyncSender, sync_channel};
use std::thread::JoinHandle;

const ROWS_PER_BATCH: usize = 1024;

pub struct CsvWriter {
    tx: Option<SyncSender<Vec<f64>>>,
    batch: Vec<f64>,
    width: usize,
    thread: Option<JoinHandle<std::io::Result<()>>>,
    path: String,
}

impl CsvWriter {
    /// Creates `path` with the quoted `columns` as header (fmpy's format: no unit row).
    pub fn create(path: &Path, columns: &[String]) -> Result<CsvWriter> {
        let f = std::fs::File::create(path)
            .map_err(|e| Error::Io(format!("cannot create {}: {e}", path.display())))?;
        let mut out = std::io::BufWriter::with_capacity(1 << 20, f);
        let header: Vec<String> = columns.iter().map(|c| format!("\"{c}\"")).collect();
        writeln!(out, "{}", header.join(","))
            .map_err(|e| Error::Io(format!("{}: {e}", path.display())))?;
        let width = columns.len();
        let (tx, rx) = sync_channel::<Vec<f64>>(64);
        let thread = std::thread::Builder::new()
            .name("cosim-csv".into())
            .spawn(move || -> std::io::Result<()> {
                let mut fmt = ryu::Buffer::new();
                for batch in rx {
                    for row in batch.chunks(width) {
                        for (k, x) in row.iter().enumerate() {
                            if k > 0 {
                                out.write_all(b",")?;
                            }
                            out.write_all(fmt.format(*x).as_bytes())?;
                        }
                        out.write_all(b"\n")?;
                    }
                }
                out.flush()
            })
            .map_err(|e| Error::Io(format!("cannot start the CSV writer: {e}")))?;
        Ok(CsvWriter {
            tx: Some(tx),
            batch: Vec::with_capacity(width * ROWS_PER_BATCH),
            width,
            thread: Some(thread),
            path: path.display().to_string(),
        })
    }

    /// Appends one row (exactly as many values as columns).
    pub fn row(&mut self, values: impl IntoIterator<Item = f64>) -> Result<()> {
        let before = self.batch.len();
        self.batch.extend(values);
        debug_assert_eq!(self.batch.len() - before, self.width);
        if self.batch.len() >= self.width * ROWS_PER_BATCH {
            self.send()?;
        }
        Ok(())
    }

    fn send(&mut self) -> Result<()> {
        let full = std::mem::replace(
            &mut self.batch,
            Vec::with_capacity(self.width * ROWS_PER_BATCH),
        );
        match &self.tx {
            Some(tx) if tx.send(full).is_ok() => Ok(()),
            _ => self.finish(),
        }
    }

    /// Writes what is buffered, closes the file and reports a write error, if any.
    pub fn finish(&mut self) -> Result<()> {
        if !self.batch.is_empty() {
            if let Some(tx) = &self.tx {
                let _ = tx.send(std::mem::take(&mut self.batch));
            }
        }
        self.tx = None;
        match self.thread.take().map(|t| t.join()) {
            Some(Ok(Err(e))) => Err(Error::Io(format!("cannot write {}: {e}", self.path))),
            Some(Err(_)) => Err(Error::Io(format!("the writer of {} failed", self.path))),
            _ => Ok(()),
        }
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        let _ = self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_all_rows_in_order_with_a_quoted_header() {
        let path = std::env::temp_dir().join(format!("cosim-csv-{}.csv", std::process::id()));
        let mut w = CsvWriter::create(&path, &["time".into(), "a.x".into()]).unwrap();
        for k in 0..5000 {
            w.row([k as f64 * 0.5, -(k as f64)]).unwrap();
        }
        w.finish().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "\"time\",\"a.x\"");
        assert_eq!(lines.len(), 5001);
        assert_eq!(lines[1], "0.0,-0.0");
        assert_eq!(lines[5000], "2499.5,-4999.0");
        std::fs::remove_file(&path).ok();
    }
}
