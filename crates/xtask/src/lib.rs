//! `cargo xtask dropin`: builds the C ABI crate (crates/capi) in release mode and lays out
//! `target/dropin/` so unmodified OSMesa/GL programs can build and run against fixedgl:
//!
//! * `libOSMesa.so.8` (soname libOSMesa.so.8: OSMesa and every GL 1.0–1.5 entry point) and the
//!   dev link `libOSMesa.so`;
//! * `libGL.so.1` (GL and GLX 1.4) and `libEGL.so.1` (headless EGL 1.5), shims whose only
//!   content is a DT_NEEDED on libOSMesa.so.8, which holds every entry point, so all names
//!   reach one GL state; `libGL.so` and `libEGL.so` are linker scripts naming the shim and
//!   libOSMesa.so.8, so `-lGL` / `-lEGL` resolve the symbols;
//! * `include/GL/gl.h` and `include/GL/osmesa.h` (fixedgl's own headers);
//! * `pkgconfig/osmesa.pc` and `pkgconfig/gl.pc`, relocatable through `${pcfiledir}`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::{env, fs};

/// The workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("workspace root")
}

/// The cargo target directory.
pub fn target_dir() -> PathBuf {
    env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

fn run(cmd: &mut Command) -> Result<(), String> {
    let st = cmd
        .status()
        .map_err(|e| format!("cannot run {cmd:?}: {e}"))?;
    if st.success() {
        Ok(())
    } else {
        Err(format!("{cmd:?} failed: {st}"))
    }
}

fn symlink(target: &str, link: &Path) -> Result<(), String> {
    let _ = fs::remove_file(link);
    std::os::unix::fs::symlink(target, link).map_err(|e| format!("symlink {}: {e}", link.display()))
}

fn pc(name: &str, desc: &str, lib: &str) -> String {
    format!(
        "prefix=${{pcfiledir}}/..\nlibdir=${{prefix}}\nincludedir=${{prefix}}/include\n\n\
         Name: {name}\nDescription: {desc}\nVersion: {}\nLibs: -L${{libdir}} -l{lib}\nLibs.private: -lpthread -lm -ldl\n\
         Cflags: -I${{includedir}}\n",
        if name == "osmesa" { "8.0.0" } else { "1.2" }
    )
}

/// Builds crates/capi in release mode and lays out `target/dropin`; returns its path.
pub fn dropin() -> Result<PathBuf, String> {
    let root = root();
    let cargo = env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    run(Command::new(cargo)
        .current_dir(&root)
        .args(["build", "--release", "-p", "capi"]))?;
    let target = target_dir();
    let out = target.join("dropin");
    layout(&target.join("release/libOSMesa.so"), &out)?;
    Ok(out)
}

/// Lays out the drop-in in `out` from the built cdylib `so` (crates/capi's libOSMesa.so).
pub fn layout(so_built: &Path, out: &Path) -> Result<(), String> {
    let root = root();
    let inc = out.join("include/GL");
    let pkg = out.join("pkgconfig");
    for d in [out, &inc, &pkg] {
        fs::create_dir_all(d).map_err(|e| format!("mkdir {}: {e}", d.display()))?;
    }
    let so = out.join("libOSMesa.so.8");
    let _ = fs::remove_file(&so);
    fs::copy(so_built, &so).map_err(|e| format!("copy {}: {e}", so_built.display()))?;
    symlink("libOSMesa.so.8", &out.join("libOSMesa.so"))?;

    // libGL.so.1 and libEGL.so.1: no code of their own, only DT_NEEDED libOSMesa.so.8 (found
    // beside them by $ORIGIN), which holds the GL, GLX and EGL entry points, so every name
    // reaches one GL state. dlsym on either library's handle searches its dependency too.
    for (lib, what) in [("libGL.so.1", "gl* and glX*"), ("libEGL.so.1", "egl*")] {
        let shim_c = out.join("shim.c");
        fs::write(
            &shim_c,
            format!("/* fixedgl {lib}: every {what} symbol comes from libOSMesa.so.8. */\n"),
        )
        .map_err(|e| e.to_string())?;
        let _ = fs::remove_file(out.join(lib));
        run(Command::new(env::var("CC").unwrap_or_else(|_| "cc".into()))
            .current_dir(out)
            .args(["-shared", "-fPIC", "-o", lib])
            .arg(format!("-Wl,-soname,{lib}"))
            .arg("-Wl,--no-as-needed")
            .arg("-Wl,-rpath,$ORIGIN")
            .args(["shim.c", "-L.", "-l:libOSMesa.so.8"]))?;
        fs::remove_file(&shim_c).map_err(|e| e.to_string())?;
    }
    let _ = fs::remove_file(out.join("libGL.so"));
    fs::write(out.join("libGL.so"), "/* GNU ld script: fixedgl's libGL (the gl* and glX* symbols live in libOSMesa.so.8) */\nINPUT(libGL.so.1 libOSMesa.so.8)\n")
        .map_err(|e| e.to_string())?;
    let _ = fs::remove_file(out.join("libEGL.so"));
    fs::write(out.join("libEGL.so"), "/* GNU ld script: fixedgl's libEGL (the egl* symbols live in libOSMesa.so.8) */\nINPUT(libEGL.so.1 libOSMesa.so.8)\n")
        .map_err(|e| e.to_string())?;

    let src_inc = root.join("crates/capi/include/GL");
    for h in ["gl.h", "osmesa.h"] {
        fs::copy(src_inc.join(h), inc.join(h)).map_err(|e| format!("copy {h}: {e}"))?;
    }
    fs::write(
        pkg.join("osmesa.pc"),
        pc(
            "osmesa",
            "fixedgl Off-screen Rendering Library (OSMesa API)",
            "OSMesa",
        ),
    )
    .map_err(|e| e.to_string())?;
    fs::write(
        pkg.join("gl.pc"),
        pc("gl", "fixedgl OpenGL 1.5 library", "GL"),
    )
    .map_err(|e| e.to_string())?;
    Ok(())
}
