//! Streaming CSV for results: rows are batched and formatted and written by a writer thread
//! (reals as shortest round-trip floats with ryu, integers as integers, booleans as 0 or 1:
//! a column as its variable's type), so the stepping thread only copies numbers. Memory
//! stays bounded (a bounded channel of batches) however long the run.
//!
//! What a process killed outright (SIGKILL, an FMU that crashes, a second Ctrl-C) leaves is
//! whole rows, all but those of about the last [`FLUSH_EVERY`]: a batch holds whole rows and
//! is written with one write as it arrives, and the rows held are sent at least that often.
//! A failed write (a full disk, a file-size limit) cuts the file back to its last whole row.

use crate::error::{Error, Result};
use crate::md::Type;
use std::fs::File;
use std::io::Write;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{RecvTimeoutError, SyncSender, sync_channel};
use std::thread::JoinHandle;
use std::time::Duration;

const ROWS_PER_BATCH: usize = 1024;
/// Batches queued for the writer thread at most.
const QUEUED_BATCHES: usize = 16;
/// The longest recorded rows wait in memory (wall time, about) before they are written.
pub const FLUSH_EVERY: Duration = Duration::from_secs(1);

pub struct CsvWriter {
    tx: Option<SyncSender<Vec<f64>>>,
    batch: Vec<f64>,
    width: usize,
    /// Set by the writer thread when [`FLUSH_EVERY`] passed without a batch: the next row
    /// sends what is held.
    due: Arc<AtomicBool>,
    thread: Option<JoinHandle<std::io::Result<()>>>,
    /// The file named in errors.
    name: String,
}

impl CsvWriter {
    /// Creates `path` with the quoted `columns` as header (fmpy's format: no unit row), each
    /// a Real.
    pub fn create(path: &Path, columns: &[String]) -> Result<CsvWriter> {
        let columns: Vec<(String, Type)> =
            columns.iter().map(|c| (c.clone(), Type::Real)).collect();
        CsvWriter::create_as(path, path, &columns)
    }

    /// [`CsvWriter::create`] of a file written under the temporary name `path` and renamed
    /// `name` when complete, each column written as its type (an Integer's and a Boolean's
    /// values are exact in the f64 a row holds); errors name `name`.
    pub fn create_as(path: &Path, name: &Path, columns: &[(String, Type)]) -> Result<CsvWriter> {
        let mut file = File::create(path).map_err(Error::file("create", name))?;
        let name = name.display().to_string();
        let header: Vec<String> = columns.iter().map(|(c, _)| format!("\"{c}\"")).collect();
        let types: Vec<Type> = columns.iter().map(|&(_, t)| t).collect();
        let mut text = format!("{}\n", header.join(",")).into_bytes();
        // The length of the file's whole lines.
        let mut whole = 0;
        append(&mut file, &text, &mut whole).map_err(Error::file("write", &name))?;
        let width = columns.len();
        let (tx, rx) = sync_channel::<Vec<f64>>(QUEUED_BATCHES);
        let due = Arc::new(AtomicBool::new(false));
        let flush = due.clone();
        let thread = std::thread::Builder::new()
            .name("cosim-csv".into())
            .spawn(move || -> std::io::Result<()> {
                let mut fmt = ryu::Buffer::new();
                loop {
                    let batch = match rx.recv_timeout(FLUSH_EVERY) {
                        Ok(batch) => batch,
                        Err(RecvTimeoutError::Timeout) => {
                            flush.store(true, Ordering::Relaxed);
                            continue;
                        }
                        Err(RecvTimeoutError::Disconnected) => return Ok(()),
                    };
                    text.clear();
                    for row in batch.chunks(width) {
                        for (k, (&x, &t)) in row.iter().zip(&types).enumerate() {
                            if k > 0 {
                                text.push(b',');
                            }
                            match t {
                                Type::Real => text.extend_from_slice(fmt.format(x).as_bytes()),
                                Type::Integer => write!(text, "{}", x as i32)?,
                                Type::Boolean => text.push(if x != 0.0 { b'1' } else { b'0' }),
                            }
                        }
                        text.push(b'\n');
                    }
                    append(&mut file, &text, &mut whole)?;
                }
            })
            .map_err(|source| Error::Thread {
                what: "CSV writer",
                source,
            })?;
        Ok(CsvWriter {
            tx: Some(tx),
            batch: Vec::with_capacity(width * ROWS_PER_BATCH),
            width,
            due,
            thread: Some(thread),
            name,
        })
    }

    /// Appends one row (exactly as many values as columns).
    pub fn row(&mut self, values: impl IntoIterator<Item = f64>) -> Result<()> {
        let before = self.batch.len();
        self.batch.extend(values);
        debug_assert_eq!(self.batch.len() - before, self.width);
        if self.batch.len() >= self.width * ROWS_PER_BATCH || self.due.load(Ordering::Relaxed) {
            self.send()?;
        }
        Ok(())
    }

    fn send(&mut self) -> Result<()> {
        self.due.store(false, Ordering::Relaxed);
        let held = std::mem::replace(
            &mut self.batch,
            Vec::with_capacity(self.width * ROWS_PER_BATCH),
        );
        match &self.tx {
            Some(tx) if tx.send(held).is_ok() => Ok(()),
            _ => self.finish(),
        }
    }

    /// Writes what is buffered, closes the file and reports a write error, if any (the file
    /// then ends on its last whole row).
    pub fn finish(&mut self) -> Result<()> {
        if !self.batch.is_empty() {
            if let Some(tx) = &self.tx {
                let _ = tx.send(std::mem::take(&mut self.batch));
            }
        }
        self.tx = None;
        match self.thread.take().map(|t| t.join()) {
            Some(Ok(Err(e))) => Err(Error::file("write", &self.name)(e)),
            Some(Err(_)) => Err(Error::ThreadFailed(format!("CSV writer of {}", self.name))),
            _ => Ok(()),
        }
    }
}

/// Appends the whole lines `text` to `file`, whose first `whole` bytes are whole lines, in
/// one write; a write that fails (partly done, at a size limit) is cut back to them.
fn append(file: &mut File, text: &[u8], whole: &mut u64) -> std::io::Result<()> {
    match file.write_all(text) {
        Ok(()) => {
            *whole += text.len() as u64;
            Ok(())
        }
        Err(e) => {
            let _ = file.set_len(*whole);
            Err(e)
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

    #[test]
    fn writes_each_column_as_its_type() {
        let path = std::env::temp_dir().join(format!("cosim-csv-types-{}.csv", std::process::id()));
        let columns = [
            ("time".to_string(), Type::Real),
            ("a.n".to_string(), Type::Integer),
            ("a.b".to_string(), Type::Boolean),
        ];
        let mut w = CsvWriter::create_as(&path, &path, &columns).unwrap();
        let extremes = [f64::from(i32::MIN), f64::from(i32::MAX)];
        for (k, n) in [0.0, 3.0, -7.0].into_iter().chain(extremes).enumerate() {
            w.row([k as f64 * 0.5, n, (k % 2) as f64]).unwrap();
        }
        w.finish().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let expected = format!(
            "\"time\",\"a.n\",\"a.b\"\n0.0,0,0\n0.5,3,1\n1.0,-7,0\n1.5,{},1\n2.0,{},0\n",
            i32::MIN,
            i32::MAX
        );
        assert_eq!(text, expected);
        std::fs::remove_file(&path).ok();
    }
}
