//! FMU archives as a hostile file or a shared machine would hand them over: symbolic-link
//! entries, a model identifier that leaves the archive, a compressed bomb, a folder or a
//! FIFO instead of a file, the unpack folder, a resource path that needs percent-encoding.

use cosim::fmu::{Fmu, file_uri, read_model_description, unzip, unzip_within};
use std::io::Write;
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The shipped TractionMotor FMU (built by scripts/build-fmus, which scripts/test runs).
fn motor() -> PathBuf {
    let p = root().join("target/fmu/TractionMotor.fmu");
    assert!(
        p.exists(),
        "{} missing: run scripts/build-fmus",
        p.display()
    );
    p
}

fn scratch(name: &str) -> cosim::fmu::TempDir {
    let d = std::env::temp_dir().join(format!("cosim-archives-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    cosim::fmu::TempDir(d)
}

/// A copy of the motor FMU's entries, with `edit` applied to the model description and
/// `extra` entries written after them by `add`.
fn repack(
    out: &Path,
    edit: impl Fn(String) -> String,
    add: impl Fn(&mut zip::ZipWriter<std::fs::File>),
) -> PathBuf {
    let mut src = zip::ZipArchive::new(std::fs::File::open(motor()).unwrap()).unwrap();
    let mut z = zip::ZipWriter::new(std::fs::File::create(out).unwrap());
    for k in 0..src.len() {
        let mut e = src.by_index(k).unwrap();
        let name = e.name().to_string();
        let mut data = Vec::new();
        std::io::Read::read_to_end(&mut e, &mut data).unwrap();
        if name == "modelDescription.xml" {
            data = edit(String::from_utf8(data).unwrap()).into_bytes();
        }
        z.start_file(name, SimpleFileOptions::default()).unwrap();
        z.write_all(&data).unwrap();
    }
    add(&mut z);
    z.finish().unwrap();
    out.to_path_buf()
}

fn load_error(path: &Path) -> String {
    Fmu::load(path).err().expect("refused").to_string()
}

#[test]
fn a_symbolic_link_entry_is_refused() {
    let d = scratch("symlink");
    let p = repack(
        &d.join("link.fmu"),
        |x| x,
        |z| {
            z.add_symlink(
                "resources/parameters.toml",
                "/etc/passwd",
                SimpleFileOptions::default(),
            )
            .unwrap();
        },
    );
    let e = load_error(&p);
    assert!(e.contains("symbolic link"), "{e}");
}

#[test]
fn a_model_identifier_that_is_not_a_c_identifier_is_refused() {
    let d = scratch("identifier");
    for id in ["../../tmp/evil", "/tmp/evil", "a-b"] {
        let p = repack(
            &d.join("id.fmu"),
            |x| {
                x.replace(
                    "modelIdentifier=\"TractionMotor\"",
                    &format!("modelIdentifier=\"{id}\""),
                )
            },
            |_| {},
        );
        let e = load_error(&p);
        assert!(e.contains("not a C identifier"), "{id}: {e}");
    }
}

#[test]
fn an_archive_that_unpacks_beyond_the_limit_is_refused_and_info_reads_only_the_xml() {
    let d = scratch("bomb");
    let p = repack(
        &d.join("bomb.fmu"),
        |x| x,
        |z| {
            let opts =
                SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
            z.start_file("resources/zeros.bin", opts).unwrap();
            let block = vec![0u8; 1 << 20];
            for _ in 0..64 {
                z.write_all(&block).unwrap();
            }
        },
    );
    assert!(
        std::fs::metadata(&p).unwrap().len() < 4 << 20,
        "a compressed bomb"
    );
    let e = unzip_within(&p, 32 << 20)
        .err()
        .expect("refused")
        .to_string();
    assert!(e.contains("unpacks to more than"), "{e}");
    // The model description alone comes without unpacking the rest.
    let md = read_model_description(&p).unwrap();
    assert_eq!(md.model_name, "TractionMotor");
}

#[test]
fn a_folder_or_a_fifo_given_as_the_fmu_is_named_without_blocking() {
    let d = scratch("fifo");
    let e = load_error(&d);
    assert!(e.contains("not a regular file"), "{e}");
    let fifo = d.join("pipe.fmu");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let e = load_error(&fifo);
        assert!(e.contains("not a regular file"), "{e}");
    }
}

#[test]
fn the_unpack_folder_is_private_and_unpredictable() {
    // The old predictable name, planted beforehand, is not used.
    let planted = std::env::temp_dir().join(format!("cosim-{}-0", std::process::id()));
    let _ = std::fs::create_dir_all(&planted);
    let (a, b) = (unzip(&motor()).unwrap(), unzip(&motor()).unwrap());
    assert_ne!(a.dir.0, b.dir.0);
    for u in [&a, &b] {
        assert_ne!(u.dir.0, planted);
        let mode = std::fs::metadata(&u.dir.0).unwrap().permissions().mode();
        assert_eq!(mode & 0o777, 0o700, "{}", u.dir.0.display());
    }
    let _ = std::fs::remove_dir_all(&planted);
}

#[test]
fn only_what_a_run_needs_is_unpacked_and_the_rest_is_still_checked() {
    let u = unzip(&motor()).unwrap();
    let d = &u.dir.0;
    assert!(d.join("modelDescription.xml").is_file());
    assert!(d.join("binaries/linux64/TractionMotor.so").is_file());
    assert!(d.join("resources/README.txt").is_file());
    assert!(!d.join("documentation").exists() && !d.join("binaries/win64").exists());
    // A hostile entry where nothing is unpacked is refused all the same.
    let s = scratch("skipped");
    let p = repack(
        &s.join("link.fmu"),
        |x| x,
        |z| {
            z.add_symlink(
                "documentation/evil",
                "/etc/passwd",
                SimpleFileOptions::default(),
            )
            .unwrap();
        },
    );
    assert!(
        load_error(&p).contains("symbolic link"),
        "{}",
        load_error(&p)
    );
}

#[test]
fn the_resource_uri_is_percent_encoded_and_decodes_back() {
    let path = Path::new("/tmp/a %41 b/résumé/resources");
    let uri = file_uri(path);
    assert_eq!(uri, "file:///tmp/a%20%2541%20b/r%C3%A9sum%C3%A9/resources");
    let back = fmi2::ffi::parse_resource_location(&uri).unwrap();
    assert_eq!(back, path);
}
