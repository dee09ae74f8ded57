//! Generates the GL entry points from the declarative table `gl_api.txt` (one line per GL
//! 1.0-1.5 function; columns documented in tools/gen_capi_table.py) and sets the soname.

use std::{env, fs, path::Path};

include!("codegen.rs");

fn main() {
    println!("cargo:rerun-if-changed=gl_api.txt");
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=codegen.rs");
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libOSMesa.so.8");

    let table = fs::read_to_string("gl_api.txt").expect("read gl_api.txt");
    let out = Path::new(&env::var("OUT_DIR").unwrap()).join("gl_entries.rs");
    fs::write(out, generate(&table)).unwrap();
}
