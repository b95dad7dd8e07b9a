//! Importing an FMI 2.0 Co-Simulation FMU as any tool does: unzip to a temporary
//! directory, read modelDescription.xml, `dlopen` `binaries/linux64/<modelIdentifier>.so`,
//! resolve all 34 functions (a missing one fails the load), and instantiate with a logger.
//! Everything is freed on drop.

use crate::error::{Error, Result};
use crate::md::{self, ModelDescription};
use fmi2::types::*;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};

/// A temporary folder, removed on drop.
pub struct TempDir(pub PathBuf);

impl std::ops::Deref for TempDir {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The unzipped FMU: its folder (removed on drop) and model description.
pub struct Unzipped {
    pub dir: TempDir,
    pub md: ModelDescription,
}

fn fmu_err(path: &Path, message: impl Into<String>) -> Error {
    Error::Fmu {
        path: path.display().to_string(),
        message: message.into(),
    }
}

/// The most an FMU may unpack to, bytes (a compressed bomb stops here), and its entries.
pub const MAX_UNPACKED: u64 = 1 << 30;
const MAX_ENTRIES: usize = 10_000;
/// The most a modelDescription.xml may be, bytes.
const MAX_XML: u64 = 64 << 20;

/// Opens `path` as a zip archive: a regular file only (a folder or a FIFO is named, a FIFO
/// would block).
fn archive(path: &Path) -> Result<zip::ZipArchive<std::fs::File>> {
    let meta = std::fs::metadata(path).map_err(|e| fmu_err(path, format!("cannot open: {e}")))?;
    if !meta.is_file() {
        return Err(fmu_err(
            path,
            "not a regular file (an FMU is a zip archive)",
        ));
    }
    let file = std::fs::File::open(path).map_err(|e| fmu_err(path, format!("cannot open: {e}")))?;
    zip::ZipArchive::new(file).map_err(|e| fmu_err(path, format!("not a zip archive: {e}")))
}

/// A private scratch folder: a fresh random name, mode 0700 (`mkdtemp`), so that no other
/// user of the machine can plant files in it or redirect what is unpacked.
pub fn private_dir(prefix: &str) -> Result<TempDir> {
    let template = std::env::temp_dir().join(format!("{prefix}-XXXXXX"));
    let mut bytes = template.into_os_string().into_encoded_bytes();
    bytes.push(0);
    // SAFETY: a writable NUL-terminated template ending in XXXXXX.
    let p = unsafe { libc::mkdtemp(bytes.as_mut_ptr() as *mut c_char) };
    if p.is_null() {
        return Err(Error::Io(format!(
            "cannot create a private folder in {}: {}",
            std::env::temp_dir().display(),
            std::io::Error::last_os_error()
        )));
    }
    bytes.pop();
    // SAFETY: mkdtemp wrote a path of the same length into the buffer.
    let dir = unsafe { std::ffi::OsString::from_encoded_bytes_unchecked(bytes) };
    Ok(TempDir(PathBuf::from(dir)))
}

/// The model description alone, read from the archive without unpacking anything else.
pub fn read_model_description(path: &Path) -> Result<ModelDescription> {
    let mut zip = archive(path)?;
    let entry = zip
        .by_name("modelDescription.xml")
        .map_err(|e| fmu_err(path, format!("no modelDescription.xml: {e}")))?;
    if entry.size() > MAX_XML {
        return Err(fmu_err(
            path,
            format!(
                "modelDescription.xml is {} bytes, more than {MAX_XML}",
                entry.size()
            ),
        ));
    }
    let mut xml = String::new();
    std::io::Read::read_to_string(&mut std::io::Read::take(entry, MAX_XML), &mut xml)
        .map_err(|e| fmu_err(path, format!("cannot read modelDescription.xml: {e}")))?;
    let md = md::parse(&xml).map_err(|message| Error::ModelDescription {
        path: path.display().to_string(),
        message,
    })?;
    check_model_description(path, &md)?;
    Ok(md)
}

/// FMI 2.0 Co-Simulation with a model identifier that is a C identifier (so that the
/// binary it names lies inside the archive).
fn check_model_description(path: &Path, md: &ModelDescription) -> Result<()> {
    if md.fmi_version != "2.0" {
        return Err(fmu_err(
            path,
            format!(
                "fmiVersion is '{}', only FMI 2.0 is supported",
                md.fmi_version
            ),
        ));
    }
    let Some(id) = &md.cs_model_identifier else {
        return Err(fmu_err(
            path,
            "not a Co-Simulation FMU (no CoSimulation element)",
        ));
    };
    if md.needs_execution_tool {
        return Err(fmu_err(
            path,
            "needsExecutionTool=\"true\": it needs the tool it was exported from, which cosim is not",
        ));
    }
    let c_identifier = id
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !c_identifier {
        return Err(fmu_err(
            path,
            format!("modelIdentifier '{id}' is not a C identifier"),
        ));
    }
    Ok(())
}

/// What a run needs of the archive: the model description, this platform's binaries and
/// the resources. The rest (documentation, licences, the other platforms' binaries) is
/// checked like everything else but not written out.
fn needed(rel: &Path) -> bool {
    rel == Path::new("modelDescription.xml")
        || rel.starts_with("binaries/linux64")
        || rel.starts_with("resources")
}

/// Unpacks what a run needs of the archive ([`needed`]) into `dir`: regular files and
/// folders only (a symlink entry is refused: it could point outside), names that stay
/// inside, at most `max_bytes` bytes and [`MAX_ENTRIES`] entries.
fn extract(
    path: &Path,
    zip: &mut zip::ZipArchive<std::fs::File>,
    dir: &Path,
    max_bytes: u64,
) -> Result<()> {
    if zip.len() > MAX_ENTRIES {
        return Err(fmu_err(
            path,
            format!("{} entries, more than {MAX_ENTRIES}", zip.len()),
        ));
    }
    let mut total = 0u64;
    for k in 0..zip.len() {
        let mut entry = zip
            .by_index(k)
            .map_err(|e| fmu_err(path, format!("cannot unzip entry {k}: {e}")))?;
        let name = entry.name().to_string();
        let Some(rel) = entry.enclosed_name() else {
            return Err(fmu_err(
                path,
                format!("entry '{name}' points outside the archive"),
            ));
        };
        if entry.is_symlink() {
            return Err(fmu_err(path, format!("entry '{name}' is a symbolic link")));
        }
        if !needed(&rel) {
            continue;
        }
        let target = dir.join(rel);
        let io = |e: std::io::Error| {
            fmu_err(
                path,
                format!("cannot unpack '{name}' into {}: {e}", dir.display()),
            )
        };
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(io)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(io)?;
        }
        let mut out = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&target)
            .map_err(io)?;
        let left = max_bytes - total;
        let n =
            std::io::copy(&mut std::io::Read::take(&mut entry, left + 1), &mut out).map_err(io)?;
        total += n;
        if n > left {
            return Err(fmu_err(
                path,
                format!("unpacks to more than {MAX_UNPACKED} bytes"),
            ));
        }
    }
    Ok(())
}

/// Unzips `path` into a private folder and reads its model description; refuses anything
/// but FMI 2.0 CS.
pub fn unzip(path: &Path) -> Result<Unzipped> {
    unzip_within(path, MAX_UNPACKED)
}

/// [`unzip`] with a limit of `max_bytes` unpacked.
pub fn unzip_within(path: &Path, max_bytes: u64) -> Result<Unzipped> {
    let mut zip = archive(path)?;
    // Owned before extracting, so that a failure anywhere below removes the folder.
    let dir = private_dir("cosim")?;
    extract(path, &mut zip, &dir, max_bytes)?;
    let md = read_model_description(path)?;
    Ok(Unzipped { dir, md })
}

macro_rules! functions {
    ($($name:ident : $ty:ty),* $(,)?) => {
        /// The FMU's functions, all resolved at load.
        #[allow(non_snake_case)]
        pub struct Functions { $(pub $name: $ty),* }
        impl Functions {
            /// # Safety
            /// `lib` must be a live handle from `dlopen`.
            unsafe fn resolve(lib: *mut c_void, path: &Path) -> Result<Functions> {
                Ok(Functions { $($name: {
                    let sym = unsafe { libc::dlsym(lib, concat!(stringify!($name), "\0").as_ptr() as *const c_char) };
                    if sym.is_null() {
                        return Err(fmu_err(path, concat!("the binary does not export ", stringify!($name))));
                    }
                    // SAFETY: the symbol has the FMI 2.0 signature of its name.
                    unsafe { std::mem::transmute::<*mut c_void, $ty>(sym) }
                }),* })
            }
        }
    };
}

type C = fmi2Component;
functions! {
    fmi2GetTypesPlatform: unsafe extern "C" fn() -> *const c_char,
    fmi2GetVersion: unsafe extern "C" fn() -> *const c_char,
    fmi2SetDebugLogging: unsafe extern "C" fn(C, c_int, usize, *const fmi2String) -> c_int,
    fmi2Instantiate: unsafe extern "C" fn(fmi2String, c_int, fmi2String, fmi2String, *const fmi2CallbackFunctions, c_int, c_int) -> C,
    fmi2FreeInstance: unsafe extern "C" fn(C),
    fmi2SetupExperiment: unsafe extern "C" fn(C, c_int, f64, f64, c_int, f64) -> c_int,
    fmi2EnterInitializationMode: unsafe extern "C" fn(C) -> c_int,
    fmi2ExitInitializationMode: unsafe extern "C" fn(C) -> c_int,
    fmi2Terminate: unsafe extern "C" fn(C) -> c_int,
    fmi2Reset: unsafe extern "C" fn(C) -> c_int,
    fmi2GetReal: unsafe extern "C" fn(C, *const u32, usize, *mut f64) -> c_int,
    fmi2GetInteger: unsafe extern "C" fn(C, *const u32, usize, *mut c_int) -> c_int,
    fmi2GetBoolean: unsafe extern "C" fn(C, *const u32, usize, *mut c_int) -> c_int,
    fmi2GetString: unsafe extern "C" fn(C, *const u32, usize, *mut fmi2String) -> c_int,
    fmi2SetReal: unsafe extern "C" fn(C, *const u32, usize, *const f64) -> c_int,
    fmi2SetInteger: unsafe extern "C" fn(C, *const u32, usize, *const c_int) -> c_int,
    fmi2SetBoolean: unsafe extern "C" fn(C, *const u32, usize, *const c_int) -> c_int,
    fmi2SetString: unsafe extern "C" fn(C, *const u32, usize, *const fmi2String) -> c_int,
    fmi2GetFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> c_int,
    fmi2SetFMUstate: unsafe extern "C" fn(C, fmi2FMUstate) -> c_int,
    fmi2FreeFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> c_int,
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> c_int,
    fmi2SerializeFMUstate: unsafe extern "C" fn(C, fmi2FMUstate, *mut c_char, usize) -> c_int,
    fmi2DeSerializeFMUstate: unsafe extern "C" fn(C, *const c_char, usize, *mut fmi2FMUstate) -> c_int,
    fmi2GetDirectionalDerivative: unsafe extern "C" fn(C, *const u32, usize, *const u32, usize, *const f64, *mut f64) -> c_int,
    fmi2SetRealInputDerivatives: unsafe extern "C" fn(C, *const u32, usize, *const c_int, *const f64) -> c_int,
    fmi2GetRealOutputDerivatives: unsafe extern "C" fn(C, *const u32, usize, *const c_int, *mut f64) -> c_int,
    fmi2DoStep: unsafe extern "C" fn(C, f64, f64, c_int) -> c_int,
    fmi2CancelStep: unsafe extern "C" fn(C) -> c_int,
    fmi2GetStatus: unsafe extern "C" fn(C, c_int, *mut c_int) -> c_int,
    fmi2GetRealStatus: unsafe extern "C" fn(C, c_int, *mut f64) -> c_int,
    fmi2GetIntegerStatus: unsafe extern "C" fn(C, c_int, *mut c_int) -> c_int,
    fmi2GetBooleanStatus: unsafe extern "C" fn(C, c_int, *mut c_int) -> c_int,
    fmi2GetStringStatus: unsafe extern "C" fn(C, c_int, *mut fmi2String) -> c_int,
}

/// A loaded FMU: unzipped folder, model description, library handle and functions.
pub struct Fmu {
    pub path: PathBuf,
    pub unzipped: Unzipped,
    lib: *mut c_void,
    pub f: Functions,
}

// SAFETY: the library handle is only used to close the library on drop; FMI functions of
// an FMU with canBeInstantiatedOnlyOncePerProcess=false may be called from any thread for
// distinct instances.
unsafe impl Send for Fmu {}
unsafe impl Sync for Fmu {}

impl Fmu {
    pub fn load(path: &Path) -> Result<Fmu> {
        if !path.exists() {
            return Err(fmu_err(path, "no such file"));
        }
        let unzipped = unzip(path)?;
        let id = unzipped
            .md
            .cs_model_identifier
            .clone()
            .expect("checked by unzip");
        let so = unzipped
            .dir
            .0
            .join("binaries")
            .join("linux64")
            .join(format!("{id}.so"));
        if !so.exists() {
            return Err(fmu_err(
                path,
                format!("no binary binaries/linux64/{id}.so for this platform"),
            ));
        }
        let c = CString::new(so.to_string_lossy().into_owned())
            .map_err(|_| fmu_err(path, "bad binary path"))?;
        // SAFETY: dlopen with a valid C string.
        let lib = unsafe { libc::dlopen(c.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if lib.is_null() {
            // SAFETY: dlerror returns a C string or null.
            let why = unsafe { libc::dlerror() };
            let why = if why.is_null() {
                "unknown".into()
            } else {
                unsafe { CStr::from_ptr(why) }
                    .to_string_lossy()
                    .into_owned()
            };
            return Err(fmu_err(
                path,
                format!("cannot load {}: {why}", so.display()),
            ));
        }
        // SAFETY: lib is a live handle.
        let f = match unsafe { Functions::resolve(lib, path) } {
            Ok(f) => f,
            Err(e) => {
                // SAFETY: lib is a live handle, closed once.
                unsafe { libc::dlclose(lib) };
                return Err(e);
            }
        };
        Ok(Fmu {
            path: path.to_path_buf(),
            unzipped,
            lib,
            f,
        })
    }

    pub fn md(&self) -> &ModelDescription {
        &self.unzipped.md
    }

    /// `file:///…/resources` of the unzipped FMU, percent-encoded as RFC 3986 and FMPy do
    /// (a `%` or a space in the temporary folder's path survives the importer's decoding).
    pub fn resource_uri(&self) -> String {
        file_uri(&self.unzipped.dir.0.join("resources"))
    }
}

/// `file://` URI of an absolute path, every byte outside RFC 3986's unreserved set and `/`
/// percent-encoded.
pub fn file_uri(path: &Path) -> String {
    format!(
        "file://{}",
        percent_encode(path.as_os_str().as_encoded_bytes(), b"/")
    )
}

/// `bytes` percent-encoded (RFC 3986): unreserved characters and those in `keep` as they
/// are, every other byte as `%XX`.
pub fn percent_encode(bytes: &[u8], keep: &[u8]) -> String {
    let mut out = String::with_capacity(bytes.len());
    for &b in bytes {
        if b.is_ascii_alphanumeric() || b"-._~".contains(&b) || keep.contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: all instances borrow the Fmu and are dropped first; the handle is live.
        unsafe { libc::dlclose(self.lib) };
    }
}
