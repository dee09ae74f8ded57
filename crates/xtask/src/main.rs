//! `cargo xtask dropin`: see the library docs (crates/xtask/src/lib.rs).
//! `cargo xtask entry-points [FILE]`: prints (or writes to FILE) the Rust code of the C entry
//! points that crates/capi/build.rs generates from crates/capi/gl_api.txt.

use std::env;

#[path = "../../capi/codegen.rs"]
mod codegen;
use std::process::ExitCode;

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
        _ => {
            eprintln!("usage: cargo xtask dropin | cargo xtask entry-points [FILE]");
            ExitCode::from(2)
        }
    }
}
