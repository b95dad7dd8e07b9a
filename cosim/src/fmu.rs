//! Importing an FMI 2.0 Co-Simulation FMU as any tool does: unzip to a temporary
//! directory, read modelDescription.xml, `dlopen` `binaries/linux64/<modelIdentifier>.so`,
//! resolve all 34 functions (a missing one fails the load), and instantiate with a logger.
//! Everything is freed on drop.

use crate::error::{Error, Result};
use crate::md::{self, ModelDescription};
use fmi2::types::*;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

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

static COUNTER: AtomicUsize = AtomicUsize::new(0);

fn fmu_err(path: &Path, message: impl Into<String>) -> Error {
    Error::Fmu {
        path: path.display().to_string(),
        message: message.into(),
    }
}

/// Unzips `path` and reads its model description; refuses anything but FMI 2.0 CS.
pub fn unzip(path: &Path) -> Result<Unzipped> {
    let file = std::fs::File::open(path).map_err(|e| fmu_err(path, format!("cannot open: {e}")))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| fmu_err(path, format!("not a zip archive: {e}")))?;
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    // Owned before extracting, so that a failure anywhere below removes the folder.
    let dir = TempDir(std::env::temp_dir().join(format!("cosim-{}-{n}", std::process::id())));
    zip.extract(&dir.0)
        .map_err(|e| fmu_err(path, format!("cannot unzip: {e}")))?;
    let xml = std::fs::read_to_string(dir.0.join("modelDescription.xml"))
        .map_err(|e| fmu_err(path, format!("no modelDescription.xml: {e}")))?;
    let md = md::parse(&xml).map_err(|message| Error::ModelDescription {
        path: path.display().to_string(),
        message,
    })?;
    if md.fmi_version != "2.0" {
        return Err(fmu_err(
            path,
            format!(
                "fmiVersion is '{}', only FMI 2.0 is supported",
                md.fmi_version
            ),
        ));
    }
    if md.cs_model_identifier.is_none() {
        return Err(fmu_err(
            path,
            "not a Co-Simulation FMU (no CoSimulation element)",
        ));
    }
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

    /// `file:///…/resources` of the unzipped FMU.
    pub fn resource_uri(&self) -> String {
        format!("file://{}", self.unzipped.dir.0.join("resources").display())
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: all instances borrow the Fmu and are dropped first; the handle is live.
        unsafe { libc::dlclose(self.lib) };
    }
}
