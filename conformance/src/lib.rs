//! fixedgl's conformance suite runner.
//!
//! Each case is a C program under `conformance/cases/` against plain GL 1.x + OSMesa. The runner builds
//! every case once with `cc`, runs the same binary against Mesa llvmpipe (the reference), Mesa softpipe
//! (a second opinion, never a gate) and fixedgl's drop-in (`LD_LIBRARY_PATH=target/dropin`), compares the
//! images and the stdout text, and writes an HTML report plus `docs/conformance.md`.
//! The rule for "holds" is in [`compare`]; it knows nothing about fixedgl beyond the drop-in directory.

pub mod cases;
pub mod compare;
pub mod exec;
pub mod expected;
pub mod pam;
pub mod references;
pub mod report;
pub mod suite;

use std::path::PathBuf;

/// The repository root (the parent of the `conformance` package).
pub fn repo_root() -> PathBuf {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().map(PathBuf::from).unwrap_or(manifest)
}

/// The Mesa version the references must come from.
pub const MESA_VERSION: &str = "22.3.6";
