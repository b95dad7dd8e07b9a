//! The output folder of a run, held for the run alone: an exclusive lock (`flock` on
//! [`LOCK`], removed at the end) refuses a concurrent run into the same folder, and every
//! file is written under a temporary name and renamed into place when complete, so that a
//! file of an earlier run is replaced only by a whole one.

use crate::error::{Error, Result};
use std::fs::File;
use std::os::unix::fs::MetadataExt;
use std::os::unix::io::AsRawFd;
use std::path::{Path, PathBuf};

/// The lock file in the output folder while a run holds it.
pub const LOCK: &str = ".cosim.lock";
/// The start time of each phase entered, written by the master.
pub const PHASES: &str = "phases.csv";
/// The run's simulated and wall time, written by the master.
pub const RUN: &str = "run.csv";
/// Every instance's parameter values after initialisation, written by the master.
pub const PARAMETERS: &str = "parameters.csv";
/// The FMUs' messages of the run (warnings and errors where they declare categories for
/// them), one line each, prefixed by the instance.
pub const LOG: &str = "fmu.log";
/// File names the master writes itself: no recording may take them.
pub const RESERVED: [&str; 4] = [PHASES, RUN, PARAMETERS, LOG];

/// How often a lock is taken again when the file it locked was removed meanwhile (by a
/// run that ended between our open and our lock).
const LOCK_ATTEMPTS: usize = 100;

/// An output folder locked for one run; unlocked (and the lock file removed) on drop.
pub struct OutputDir {
    dir: PathBuf,
    /// Held open for the lock; closed (unlocking) after `drop` removed the file.
    _lock: File,
}

impl OutputDir {
    /// Creates `dir` if need be and locks it, or fails naming it if another run holds it.
    pub fn lock(dir: &Path) -> Result<OutputDir> {
        let io = |what: &'static str, e: std::io::Error| Error::file(what, dir)(e);
        std::fs::create_dir_all(dir).map_err(|e| io("create", e))?;
        let path = dir.join(LOCK);
        for _ in 0..LOCK_ATTEMPTS {
            let lock = File::options()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path)
                .map_err(|e| io("lock", e))?;
            // SAFETY: flock on a file descriptor this process owns.
            if unsafe { libc::flock(lock.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } != 0 {
                let e = std::io::Error::last_os_error();
                if e.kind() == std::io::ErrorKind::WouldBlock {
                    return Err(Error::Busy {
                        dir: dir.to_path_buf(),
                        lock: LOCK,
                    });
                }
                return Err(io("lock", e));
            }
            // The lock holds only if the file we locked is still the one at `path`.
            let ours = lock.metadata().map_err(|e| io("lock", e))?;
            if let Ok(now) = std::fs::metadata(&path) {
                if (now.dev(), now.ino()) == (ours.dev(), ours.ino()) {
                    return Ok(OutputDir {
                        dir: dir.to_path_buf(),
                        _lock: lock,
                    });
                }
            }
        }
        Err(io(
            "lock",
            std::io::Error::other(format!("{LOCK} keeps being replaced")),
        ))
    }

    /// Where `name` goes when complete.
    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// The temporary name `name` is written under until [`OutputDir::commit`].
    pub fn partial(&self, name: &str) -> PathBuf {
        self.dir.join(format!(".{name}.partial"))
    }

    /// Renames the complete file `name` into place (replacing an earlier run's).
    pub fn commit(&self, name: &str) -> Result<PathBuf> {
        let path = self.path(name);
        std::fs::rename(self.partial(name), &path).map_err(Error::file("write", &path))?;
        Ok(path)
    }

    /// Drops the incomplete file `name`, leaving an earlier run's in place.
    pub fn discard(&self, name: &str) {
        let _ = std::fs::remove_file(self.partial(name));
    }

    /// Writes `name` whole: to its temporary name, then renamed into place.
    pub fn write(&self, name: &str, text: &str) -> Result<PathBuf> {
        let partial = self.partial(name);
        std::fs::write(&partial, text).map_err(Error::file("write", &partial))?;
        self.commit(name)
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        // Removed while still locked; closing the file then releases the lock.
        let _ = std::fs::remove_file(self.dir.join(LOCK));
    }
}
