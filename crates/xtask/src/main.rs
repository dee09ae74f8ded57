//! `cargo xtask dropin`: see the library docs (crates/xtask/src/lib.rs).

use std::env;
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
        _ => {
            eprintln!("usage: cargo xtask dropin");
            ExitCode::from(2)
        }
    }
}
