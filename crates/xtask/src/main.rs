//! `cargo xtask dropin`: see the library docs (crates/xtask/src/lib.rs).
//! `cargo xtask entry-points [FILE]`: prints (or writes to FILE) the Rust code of the C entry
//! points that crates/capi/build.rs generates from crates/capi/gl_api.txt.
//! `cargo xtask piglit [ARGS]`: builds the drop-in, installs Debian's piglit if it is missing
//! (apt-get, as root), and runs tools/piglit.py with ARGS.

use std::env;
use std::path::Path;
use std::process::{Command, ExitCode};

#[path = "../../capi/codegen.rs"]
mod codegen;

fn piglit(args: &[String]) -> Result<bool, String> {
    let out = xtask::dropin()?;
    if !Path::new("/usr/lib/x86_64-linux-gnu/piglit/bin").exists() {
        eprintln!("xtask piglit: piglit is missing; apt-get install piglit");
        for cmd in [
            &["update", "-qq"][..],
            &["install", "-y", "-qq", "piglit"][..],
        ] {
            let st = Command::new("apt-get")
                .args(cmd)
                .env("DEBIAN_FRONTEND", "noninteractive")
                .status()
                .map_err(|e| format!("cannot run apt-get: {e}"))?;
            if !st.success() {
                return Err(format!(
                    "apt-get {} failed (run as root, or install piglit)",
                    cmd.join(" ")
                ));
            }
        }
    }
    let st = Command::new("python3")
        .arg(xtask::root().join("tools/piglit.py"))
        .arg("--dropin")
        .arg(&out)
        .args(args)
        .status()
        .map_err(|e| format!("cannot run python3: {e}"))?;
    Ok(st.success())
}

fn main() -> ExitCode {
    let args: Vec<String> = env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("dropin") => match xtask::dropin() {
            Ok(out) => {
                println!("fixedgl drop-in ready in {}", out.display());
                println!("  build: PKG_CONFIG_PATH={}/pkgconfig cc x.c $(pkg-config --cflags --libs osmesa)", out.display());
                println!("  run:   LD_LIBRARY_PATH={} ./a.out", out.display());
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("xtask dropin: {e}");
                ExitCode::FAILURE
            }
        },
        Some("entry-points") => {
            let table = xtask::root().join("crates/capi/gl_api.txt");
            let code = match std::fs::read_to_string(&table) {
                Ok(t) => codegen::generate(&t),
                Err(e) => {
                    eprintln!("xtask entry-points: {}: {e}", table.display());
                    return ExitCode::FAILURE;
                }
            };
            match args.get(1) {
                Some(path) => {
                    if let Err(e) = std::fs::write(path, code) {
                        eprintln!("xtask entry-points: {path}: {e}");
                        return ExitCode::FAILURE;
                    }
                }
                None => print!("{code}"),
            }
            ExitCode::SUCCESS
        }
        Some("piglit") => match piglit(&args[1..]) {
            Ok(true) => ExitCode::SUCCESS,
            Ok(false) => ExitCode::FAILURE,
            Err(e) => {
                eprintln!("xtask piglit: {e}");
                ExitCode::FAILURE
            }
        },
        _ => {
            eprintln!("usage: cargo xtask dropin | cargo xtask entry-points [FILE] | cargo xtask piglit [tools/piglit.py options]");
            ExitCode::from(2)
        }
    }
}
