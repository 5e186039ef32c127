//! Links the cdylib (the FMU's binary) against a GLIBC_2.28 floor: every reference to the
//! symbols src/fmi/glibc.rs lists goes to its `__wrap_` function there (see that file).
//!
//! And computes the model description's GUID at build time (issue 14), `RB_GUID`: FNV-1a
//! hashes of every Rust source under src/ (relative path with `/` separators and contents
//! with line endings normalised, in sorted order), this build script, Cargo.lock (the
//! serialisation crates' versions) and the package version. The model description is a
//! function of those alone, so the GUID changes whenever the description can (and, being
//! conservative, on edits that do not change it); an fmi2Instantiate after a library load no
//! longer renders the description to hash it (about 8 ms).
use std::path::{Path, PathBuf};

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src");
    println!("cargo:rerun-if-changed=Cargo.lock");
    println!("cargo:rustc-env=RB_GUID={}", source_guid());
    let target_os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    let target_env = std::env::var("CARGO_CFG_TARGET_ENV").unwrap_or_default();
    let arch = std::env::var("CARGO_CFG_TARGET_ARCH").unwrap_or_default();
    if target_os == "linux" && target_env == "gnu" && arch == "x86_64" {
        // One `__wrap_NAME` in src/fmi/glibc.rs for each.
        for name in WRAPPED {
            println!("cargo:rustc-cdylib-link-arg=-Wl,--wrap={name}");
        }
    }
}

const WRAPPED: [&str; 11] = [
    "exp",
    "pow",
    "log2",
    "exp2",
    "hypot",
    "pthread_key_create",
    "pthread_key_delete",
    "pthread_setspecific",
    "stat64",
    "fstat64",
    "gettid",
];

/// The crate's FNV-1a (standalone), for the GUID.
#[allow(dead_code)]
#[path = "src/numeric/fnv.rs"]
mod fnv;
use fnv::fnv1a;

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// `bytes` with CRLF line endings as LF (a CRLF checkout hashes as an LF one).
fn lf(bytes: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(bytes.len());
    for (i, &b) in bytes.iter().enumerate() {
        if !(b == b'\r' && bytes.get(i + 1) == Some(&b'\n')) {
            out.push(b);
        }
    }
    out
}

/// The GUID of the sources, `{8-4-4-4-12}` hexadecimal.
fn source_guid() -> String {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let mut files = Vec::new();
    sources(&root.join("src"), &mut files);
    files.push(root.join("build.rs"));
    files.push(root.join("Cargo.lock"));
    let mut named: Vec<(String, PathBuf)> = files
        .into_iter()
        .map(|f| {
            let rel = f.strip_prefix(&root).unwrap_or(&f);
            (rel.to_string_lossy().replace('\\', "/"), f)
        })
        .collect();
    named.sort();
    let mut text = std::env::var("CARGO_PKG_VERSION")
        .unwrap_or_default()
        .into_bytes();
    for (rel, f) in &named {
        text.extend_from_slice(rel.as_bytes());
        text.push(0);
        text.extend_from_slice(&lf(&std::fs::read(f).unwrap_or_default()));
        text.push(0);
    }
    let a = fnv1a(&text, 0);
    let b = fnv1a(&text, 0x9e37_79b9_7f4a_7c15);
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}
