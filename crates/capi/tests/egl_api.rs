//! fixedgl's EGL against Mesa's: tests/egl/egl_api.c (errors, pbuffers, contexts, shared
//! display lists, surfaceless make-current, deferred destruction) prints one line per fact;
//! built against the system's EGL headers, it must print the same on Mesa's libEGL (the
//! reference) and on fixedgl's (LD_LIBRARY_PATH=drop-in). Also: eglGetProcAddress and
//! glXGetProcAddressARB resolve every GL entry point fixedgl exports.

use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::process::Command;

fn work() -> PathBuf {
    let d = xtask::target_dir().join("capi-tests/egl");
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn dropin() -> PathBuf {
    if let Some(d) = std::env::var_os("FIXEDGL_DROPIN") {
        return PathBuf::from(d);
    }
    let exe = std::env::current_exe().unwrap();
    let so = exe.parent().unwrap().join("libOSMesa.so");
    assert!(so.exists(), "{} not built", so.display());
    let out = work().join("dropin");
    xtask::layout(&so, &out).expect("lay out the drop-in");
    out
}

fn mesa_egl() -> bool {
    let ok = Path::new("/usr/include/EGL/egl.h").exists()
        && Path::new("/usr/lib/x86_64-linux-gnu/libEGL_mesa.so.0").exists();
    if !ok {
        assert!(
            std::env::var_os("CI").is_none(),
            "libegl-dev and libegl-mesa0 are required in CI"
        );
        eprintln!("SKIP: Mesa's EGL (libegl-dev, libegl-mesa0) is not installed");
    }
    ok
}

#[test]
fn egl_behaves_as_mesa_egl_on_the_surfaceless_platform() {
    if !mesa_egl() {
        return;
    }
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/egl/egl_api.c");
    let exe = work().join("egl_api");
    let st = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-Wall", "-Werror"])
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .args(["-lEGL", "-lGL"])
        .status()
        .expect("run cc");
    assert!(st.success(), "cc egl_api.c failed");
    let run = |fixedgl: bool| {
        let mut c = Command::new(&exe);
        c.env_remove("LD_LIBRARY_PATH")
            .env("MESA_SHADER_CACHE_DISABLE", "true");
        if fixedgl {
            c.env("LD_LIBRARY_PATH", dropin());
        } else {
            c.env("GALLIUM_DRIVER", "llvmpipe");
        }
        let out = c.output().expect("run egl_api");
        assert!(
            out.status.success(),
            "egl_api ({}) failed: {}",
            if fixedgl { "fixedgl" } else { "Mesa" },
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let mesa = run(false);
    let fixed = run(true);
    assert!(
        mesa.lines().count() > 60,
        "Mesa's run printed too little:\n{mesa}"
    );
    for (i, (m, f)) in mesa.lines().zip(fixed.lines()).enumerate() {
        assert_eq!(f, m, "line {}: fixedgl vs Mesa", i + 1);
    }
    assert_eq!(fixed.lines().count(), mesa.lines().count());
}

#[test]
fn every_gl_entry_point_resolves_through_egl_and_glx() {
    for name in OSMesa::GL_ENTRY_POINTS {
        let c = CString::new(*name).unwrap();
        let direct = OSMesa::gl_proc_address(name.as_bytes()).expect("in the table");
        // SAFETY: NUL-terminated names.
        let (e, g, ga) = unsafe {
            (
                OSMesa::egl::eglGetProcAddress(c.as_ptr()),
                OSMesa::glx::glXGetProcAddress(c.as_ptr() as *const u8),
                OSMesa::glx::glXGetProcAddressARB(c.as_ptr() as *const u8),
            )
        };
        assert_eq!(e, direct, "eglGetProcAddress({name})");
        assert_eq!(g, direct, "glXGetProcAddress({name})");
        assert_eq!(ga, direct, "glXGetProcAddressARB({name})");
    }
    // The window-system entry points themselves, and nothing for an unknown name.
    for name in [
        "glXSwapBuffers",
        "glXCreateContextAttribsARB",
        "glXUseXFont",
    ] {
        let c = CString::new(name).unwrap();
        // SAFETY: a NUL-terminated name.
        assert!(
            !unsafe { OSMesa::glx::glXGetProcAddressARB(c.as_ptr() as *const u8) }.is_null(),
            "{name}"
        );
    }
    for name in [
        "eglCreatePbufferSurface",
        "eglGetPlatformDisplayEXT",
        "glVertex3f",
    ] {
        let c = CString::new(name).unwrap();
        // SAFETY: a NUL-terminated name.
        assert!(
            !unsafe { OSMesa::egl::eglGetProcAddress(c.as_ptr()) }.is_null(),
            "{name}"
        );
    }
    let c = CString::new("glNotAFunction").unwrap();
    // SAFETY: NUL-terminated.
    unsafe {
        assert!(OSMesa::egl::eglGetProcAddress(c.as_ptr()).is_null());
        assert!(OSMesa::glx::glXGetProcAddressARB(c.as_ptr() as *const u8).is_null());
    }
}
