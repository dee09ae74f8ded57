//! The C drop-in, end to end: lays out the drop-in from the libOSMesa.so cargo built for this
//! test run (or uses `FIXEDGL_DROPIN`, e.g. `target/dropin` from `cargo xtask dropin`), builds
//! the programs of examples/c with `cc` against it, runs them, and compares their output with
//! the same programs built and run on Mesa (libosmesa6). Reference output always comes from
//! running Mesa. Without Mesa the comparisons print SKIP; with `CI` set they fail instead.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

fn root() -> PathBuf {
    xtask::root()
}

fn work() -> PathBuf {
    let d = xtask::target_dir().join("capi-tests");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The drop-in directory (built once per test process).
fn dropin() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    D.get_or_init(|| {
        if let Some(d) = std::env::var_os("FIXEDGL_DROPIN") {
            return PathBuf::from(d);
        }
        // cargo builds the cdylib beside this test binary: target/<profile>/deps/libOSMesa.so.
        let exe = std::env::current_exe().unwrap();
        let so = exe.parent().unwrap().join("libOSMesa.so");
        assert!(so.exists(), "{} not built", so.display());
        let out = work().join("dropin");
        xtask::layout(&so, &out).expect("lay out the drop-in");
        out
    })
}

/// True when Mesa's OSMesa (headers and library) is installed.
fn mesa() -> bool {
    let ok = Path::new("/usr/include/GL/osmesa.h").exists()
        && Command::new("pkg-config")
            .args(["--exists", "osmesa"])
            .env_remove("PKG_CONFIG_PATH")
            .status()
            .is_ok_and(|s| s.success());
    if !ok {
        assert!(
            std::env::var_os("CI").is_none(),
            "Mesa's libosmesa6-dev is required in CI"
        );
        eprintln!("SKIP: Mesa's OSMesa (libosmesa6-dev) is not installed; no Mesa reference to compare with");
    }
    ok
}

fn run(cmd: &mut Command) -> std::process::Output {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{}{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn pkg_config(args: &[&str]) -> Vec<String> {
    let out = run(Command::new("pkg-config")
        .args(args)
        .env("PKG_CONFIG_PATH", dropin().join("pkgconfig"))
        .env("PKG_CONFIG_LIBDIR", dropin().join("pkgconfig")));
    String::from_utf8(out.stdout)
        .unwrap()
        .split_whitespace()
        .map(String::from)
        .collect()
}

/// How to link GLU: `-lGLU` with the development package (libglu1-mesa-dev), else the runtime
/// library itself (python3-opengl pulls in libglu1-mesa); examples/c/glu_compat.h declares
/// the functions when <GL/glu.h> is absent.
fn glu() -> &'static str {
    static G: OnceLock<&'static str> = OnceLock::new();
    G.get_or_init(|| {
        let out = Command::new("cc")
            .arg("-print-file-name=libGLU.so")
            .output()
            .expect("cc");
        if Path::new(String::from_utf8_lossy(&out.stdout).trim()).is_absolute() {
            "-lGLU"
        } else {
            "-l:libGLU.so.1"
        }
    })
}

/// Builds examples/c/<name>.c against the drop-in (pkg-config osmesa) or against Mesa.
fn build(name: &str, against_mesa: bool) -> PathBuf {
    build_as(name, against_mesa, "")
}

/// As [`build`], with a tag in the executable's name (tests run in parallel).
fn build_as(name: &str, against_mesa: bool, tag: &str) -> PathBuf {
    let src = root().join("examples/c").join(format!("{name}.c"));
    let exe = work().join(format!(
        "{name}{tag}-{}",
        if against_mesa { "mesa" } else { "fixedgl" }
    ));
    let mut cc = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()));
    cc.args(["-O2", "-Wall", "-o"]).arg(&exe).arg(&src);
    if against_mesa {
        cc.args(["-lOSMesa", glu(), "-lGL"]);
    } else {
        cc.args(pkg_config(&["--cflags", "--libs", "osmesa"]))
            .args([glu(), "-lGL"]);
        cc.arg(format!("-L{}", dropin().display()));
    }
    cc.args(["-lm", "-lpthread"]);
    run(&mut cc);
    exe
}

/// Runs `exe` on fixedgl (LD_LIBRARY_PATH = the drop-in) or on the system's Mesa.
fn exec(exe: &Path, on_fixedgl: bool, args: &[&Path]) -> std::process::Output {
    let mut c = Command::new(exe);
    c.args(args).env("LP_NUM_THREADS", "0");
    if on_fixedgl {
        c.env("LD_LIBRARY_PATH", dropin());
    } else {
        c.env_remove("LD_LIBRARY_PATH");
    }
    run(&mut c)
}

struct Image {
    w: usize,
    h: usize,
    px: Vec<u8>,
}

fn read_pam(p: &Path) -> Image {
    let b = std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let end = b
        .windows(7)
        .position(|w| w == b"ENDHDR\n")
        .expect("PAM header")
        + 7;
    let hdr = String::from_utf8_lossy(&b[..end]).to_string();
    let field = |k: &str| -> usize {
        hdr.lines()
            .find_map(|l| l.strip_prefix(k))
            .expect("PAM field")
            .trim()
            .parse()
            .unwrap()
    };
    let (w, h) = (field("WIDTH "), field("HEIGHT "));
    assert_eq!(field("DEPTH "), 4);
    let px = b[end..].to_vec();
    assert_eq!(px.len(), w * h * 4, "{}: truncated", p.display());
    Image { w, h, px }
}

/// Within 1 LSB per channel everywhere and identical coverage (the same pixels differ from the
/// background, which is the colour of pixel (0,0) of Mesa's image).
fn assert_close(what: &str, mesa: &Image, ours: &Image) {
    assert_eq!((mesa.w, mesa.h), (ours.w, ours.h), "{what}: size");
    let bg = &mesa.px[..4];
    let (mut worst, mut over, mut coverage) = (0u8, 0usize, 0usize);
    for (a, b) in mesa.px.chunks_exact(4).zip(ours.px.chunks_exact(4)) {
        let d = a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap();
        worst = worst.max(d);
        over += (d > 1) as usize;
        coverage += ((a == bg) != (b == bg)) as usize;
    }
    let covered = mesa.px.chunks_exact(4).filter(|p| *p != bg).count();
    assert!(
        covered > mesa.w * mesa.h / 20,
        "{what}: Mesa drew almost nothing ({covered} px)"
    );
    assert!(
        over == 0 && coverage == 0,
        "{what}: {over} pixels differ by more than 1 LSB (max {worst}), {coverage} pixels differ in coverage"
    );
}

/// Builds `name` against the drop-in and against Mesa, runs both, compares the images.
fn compare_example(name: &str) {
    let ours_exe = build(name, false);
    let ours = work().join(format!("{name}-fixedgl.pam"));
    exec(&ours_exe, true, &[&ours]);
    let img = read_pam(&ours);
    if !mesa() {
        return;
    }
    let mesa_exe = build(name, true);
    let reference = work().join(format!("{name}-mesa.pam"));
    exec(&mesa_exe, false, &[&reference]);
    assert_close(name, &read_pam(&reference), &img);
}

#[test]
fn osdemo_matches_mesa() {
    compare_example("osdemo");
}

#[test]
fn glu_quadrics_match_mesa() {
    compare_example("quadrics");
}

#[test]
fn vertex_arrays_match_mesa() {
    compare_example("varrays");
}

#[test]
fn two_threads_two_contexts_match_mesa() {
    let exe = build("threads", false);
    let (a, b) = (
        work().join("threads-a-fixedgl.pam"),
        work().join("threads-b-fixedgl.pam"),
    );
    exec(&exe, true, &[&a, &b]);
    let (ia, ib) = (read_pam(&a), read_pam(&b));
    assert_ne!(ia.px, ib.px, "the two scenes differ");
    if !mesa() {
        return;
    }
    let exe = build("threads", true);
    let (ma, mb) = (
        work().join("threads-a-mesa.pam"),
        work().join("threads-b-mesa.pam"),
    );
    exec(&exe, false, &[&ma, &mb]);
    assert_close("thread A", &read_pam(&ma), &ia);
    assert_close("thread B", &read_pam(&mb), &ib);
}

/// The binary built against Mesa's headers and libraries, run unchanged on fixedgl.
#[test]
fn mesa_built_binary_runs_on_dropin() {
    if !mesa() {
        return;
    }
    let exe = build_as("quadrics", true, "-abi");
    let (reference, ours) = (
        work().join("quadrics-mesa-bin-on-mesa.pam"),
        work().join("quadrics-mesa-bin-on-fixedgl.pam"),
    );
    exec(&exe, false, &[&reference]);
    exec(&exe, true, &[&ours]);
    assert_close(
        "Mesa-built quadrics on fixedgl",
        &read_pam(&reference),
        &read_pam(&ours),
    );
    // Linked with --no-as-needed the binary also records Mesa's (glvnd's) libGL.so.1; the
    // drop-in's libGL.so.1 takes its place and everything still reaches one state.
    let both = work().join("quadrics-mesa-both-names");
    run(Command::new("cc")
        .arg("-o")
        .arg(&both)
        .arg(root().join("examples/c/quadrics.c"))
        .args(["-Wl,--no-as-needed", "-lOSMesa", glu(), "-lGL", "-lm"]));
    let needed =
        String::from_utf8(run(Command::new("readelf").arg("-d").arg(&both)).stdout).unwrap();
    assert!(
        needed.contains("[libGL.so.1]") && needed.contains("[libOSMesa.so.8]"),
        "{needed}"
    );
    let ours_both = work().join("quadrics-mesa-both-names-on-fixedgl.pam");
    exec(&both, true, &[&ours_both]);
    assert_close(
        "Mesa-built quadrics (libGL.so.1 + libOSMesa.so.8) on fixedgl",
        &read_pam(&reference),
        &read_pam(&ours_both),
    );
    // The same binary really ran on fixedgl: api.c built against Mesa reports fixedgl's vendor.
    let api = build_as("api", true, "-abi");
    let out = String::from_utf8(exec(&api, true, &[]).stdout).unwrap();
    assert!(out.contains("!vendor: fixedgl"), "{out}");
}

/// OSMesa plumbing (format/type acceptance and the bytes written, Y_UP, ROW_LENGTH, when the
/// buffer is written, GetIntegerv, GetDepthBuffer/GetColorBuffer, resize, errors): every line
/// of examples/c/api.c's output equals Mesa's, except the implementation-specific '!' lines.
#[test]
fn osmesa_api_facts_match_mesa() {
    let exe = build("api", false);
    let ours = String::from_utf8(exec(&exe, true, &[]).stdout).unwrap();
    assert!(
        ours.contains("!getprocaddress glBogusFunctionXYZ: 0"),
        "unknown names give NULL:\n{ours}"
    );
    assert!(ours.contains("!vendor: fixedgl"), "{ours}");
    if !mesa() {
        return;
    }
    let mesa_exe = build("api", true);
    let theirs = String::from_utf8(exec(&mesa_exe, false, &[]).stdout).unwrap();
    let keep = |s: &str| {
        s.lines()
            .filter(|l| !l.starts_with('!'))
            .map(String::from)
            .collect::<Vec<_>>()
    };
    let (a, b) = (keep(&theirs), keep(&ours));
    assert_eq!(a.len(), b.len(), "line count");
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x, y, "Mesa vs fixedgl");
    }
}

/// Layout of target/dropin: sonames, the libGL shim's dependency, exports, headers, pkg-config.
#[test]
fn dropin_layout_sonames_exports_pkg_config() {
    let d = dropin();
    let readelf = |f: &str| {
        String::from_utf8(run(Command::new("readelf").arg("-d").arg(d.join(f))).stdout).unwrap()
    };
    let osm = readelf("libOSMesa.so.8");
    assert!(osm.contains("Library soname: [libOSMesa.so.8]"), "{osm}");
    let gl = readelf("libGL.so.1");
    assert!(gl.contains("Library soname: [libGL.so.1]"), "{gl}");
    assert!(gl.contains("Shared library: [libOSMesa.so.8]"), "{gl}");
    assert_eq!(
        std::fs::read_link(d.join("libOSMesa.so")).unwrap(),
        Path::new("libOSMesa.so.8")
    );
    // One GL state: the shim defines no gl* symbol of its own.
    let nm = |f: &str| {
        String::from_utf8(
            run(Command::new("nm")
                .args(["-D", "--defined-only"])
                .arg(d.join(f)))
            .stdout,
        )
        .unwrap()
    };
    let shim = nm("libGL.so.1");
    assert!(
        !shim.lines().any(|l| l
            .split_whitespace()
            .last()
            .is_some_and(|s| s.starts_with("gl"))),
        "{shim}"
    );
    let syms: std::collections::HashSet<String> = nm("libOSMesa.so.8")
        .lines()
        .filter_map(|l| l.split_whitespace().last().map(String::from))
        .collect();
    for name in OSMesa::GL_ENTRY_POINTS.iter().chain(&[
        "OSMesaCreateContext",
        "OSMesaMakeCurrent",
        "OSMesaPostprocess",
    ]) {
        assert!(syms.contains(*name), "{name} not exported");
    }
    assert!(OSMesa::GL_ENTRY_POINTS.len() > 450);
    // pkg-config names only the drop-in, and the headers come from it.
    let flags = pkg_config(&["--cflags", "--libs", "osmesa"]);
    assert!(flags.iter().any(|f| f == "-lOSMesa"), "{flags:?}");
    let src = work().join("hdr.c");
    std::fs::write(&src, "#include <GL/osmesa.h>\n#ifndef FIXEDGL_OSMESA\n#error not fixedgl's osmesa.h\n#endif\nint main(void){return glGetError();}\n").unwrap();
    let deps = run(Command::new("cc")
        .arg("-M")
        .args(pkg_config(&["--cflags", "osmesa"]))
        .arg(&src));
    let deps = String::from_utf8(deps.stdout).unwrap();
    let inc = d.join("include/GL").canonicalize().unwrap();
    let from_dropin = |h: &str| {
        deps.split_whitespace()
            .filter(|t| t.ends_with(&format!("/GL/{h}")))
            .all(|t| Path::new(t).canonicalize().unwrap() == inc.join(h))
            && deps.contains(&format!("/GL/{h}"))
    };
    assert!(
        from_dropin("gl.h") && from_dropin("osmesa.h"),
        "GL headers from the drop-in: {deps}"
    );
    let exe = work().join("hdr");
    run(Command::new("cc")
        .arg("-o")
        .arg(&exe)
        .arg(&src)
        .args(pkg_config(&["--cflags", "--libs", "gl"])));
    exec(&exe, true, &[]);
}

/// A program linked -lGL only (through the libGL.so linker script) still gets every gl*.
#[test]
fn link_with_lgl_and_no_as_needed_reaches_one_state() {
    let exe = work().join("quadrics-both-names");
    let src = root().join("examples/c/quadrics.c");
    let mut cc = Command::new("cc");
    cc.arg("-o").arg(&exe).arg(&src).arg("-Wl,--no-as-needed");
    cc.args(pkg_config(&["--cflags", "osmesa"]))
        .arg(format!("-L{}", dropin().display()));
    cc.args(["-lGL", "-lOSMesa", glu(), "-lm"]);
    run(&mut cc);
    let needed =
        String::from_utf8(run(Command::new("readelf").arg("-d").arg(&exe)).stdout).unwrap();
    assert!(
        needed.contains("[libGL.so.1]") && needed.contains("[libOSMesa.so.8]"),
        "{needed}"
    );
    let out = work().join("quadrics-both-names.pam");
    exec(&exe, true, &[&out]);
    let img = read_pam(&out);
    assert!(
        img.px.chunks_exact(4).filter(|p| p[0] > 100).count() > 1000,
        "GLU's calls drew into the context"
    );
}

/// PyOpenGL (Debian's python3-opengl, a client nobody here wrote) on fixedgl vs on Mesa.
#[test]
fn pyopengl_lit_sphere_matches_mesa() {
    let py = Path::new("/usr/bin/python3");
    let have = py.exists()
        && Command::new(py)
            .args(["-c", "import OpenGL.osmesa"])
            .env("PYOPENGL_PLATFORM", "osmesa")
            .status()
            .is_ok_and(|s| s.success());
    if !have {
        assert!(
            std::env::var_os("CI").is_none(),
            "python3-opengl is required in CI"
        );
        eprintln!("SKIP: /usr/bin/python3 with python3-opengl is not installed");
        return;
    }
    let script = root().join("crates/capi/tests/pyopengl_sphere.py");
    let go = |fixedgl: bool, out: &Path| {
        let mut c = Command::new(py);
        c.arg(&script).arg(out).env("PYOPENGL_PLATFORM", "osmesa");
        if fixedgl {
            c.env("LD_LIBRARY_PATH", dropin());
        } else {
            c.env_remove("LD_LIBRARY_PATH");
        }
        String::from_utf8(run(&mut c).stdout).unwrap()
    };
    let ours = work().join("pyopengl-fixedgl.pam");
    assert!(
        go(true, &ours).contains("vendor: fixedgl"),
        "PyOpenGL loaded fixedgl"
    );
    if !mesa() {
        return;
    }
    let reference = work().join("pyopengl-mesa.pam");
    assert!(go(false, &reference).contains("vendor: Mesa"));
    assert_close("PyOpenGL sphere", &read_pam(&reference), &read_pam(&ours));
}

/// Unimplemented entry points: GL_INVALID_OPERATION, and one stderr line per function naming
/// it (none with FIXEDGL_QUIET=1).
#[test]
fn missing_entry_points_are_named_once_on_stderr() {
    let exe = work().join("missing-fixedgl");
    run(Command::new("cc")
        .arg("-o")
        .arg(&exe)
        .arg(root().join("crates/capi/tests/c/missing.c"))
        .args(pkg_config(&["--cflags", "--libs", "osmesa"])));
    let out = exec(&exe, true, &[]);
    let stdout = String::from_utf8(out.stdout).unwrap();
    assert_eq!(
        stdout,
        "glClearIndex: 0x502\nglClearIndex again: 0x502\nglLogicOp: 0x502\nafter: 0x0\n"
    );
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        stderr
            .lines()
            .filter(|l| l.contains("glClearIndex"))
            .count(),
        1,
        "{stderr}"
    );
    assert_eq!(
        stderr.lines().filter(|l| l.contains("glLogicOp")).count(),
        1,
        "{stderr}"
    );
    let quiet = run(Command::new(&exe)
        .env("LD_LIBRARY_PATH", dropin())
        .env("FIXEDGL_QUIET", "1"));
    assert!(
        quiet.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&quiet.stderr)
    );
}

/// gluBuild{1,2}DMipmaps (issue 21 §7): they return what they return on Mesa (0) without
/// crashing or hanging; the error left is none or, while texturing is missing, the
/// GL_INVALID_OPERATION of a missing entry point.
#[test]
fn glu_build_mipmaps_return_without_crashing() {
    let exe = work().join("glu-mipmaps-fixedgl");
    run(Command::new("cc")
        .arg("-o")
        .arg(&exe)
        .arg(root().join("crates/capi/tests/c/glu_mipmaps.c"))
        .args(pkg_config(&["--cflags", "--libs", "osmesa"]))
        .arg(format!("-L{}", dropin().display()))
        .args([glu(), "-lGL"]));
    let out = run(Command::new("timeout")
        .arg("20")
        .arg(&exe)
        .env("LD_LIBRARY_PATH", dropin())
        .env("FIXEDGL_QUIET", "1"));
    let stdout = String::from_utf8(out.stdout).unwrap();
    let mut lines = stdout.lines();
    assert_eq!(lines.next(), Some("0 0 0"), "{stdout}");
    assert!(matches!(lines.next(), Some("0x0" | "0x502")), "{stdout}");
    if mesa() {
        let mesa_exe = work().join("glu-mipmaps-mesa");
        run(Command::new("cc")
            .arg("-o")
            .arg(&mesa_exe)
            .arg(root().join("crates/capi/tests/c/glu_mipmaps.c"))
            .args(["-lOSMesa", glu(), "-lGL"]));
        let m = exec(&mesa_exe, false, &[]);
        assert_eq!(String::from_utf8(m.stdout).unwrap(), "0 0 0\n0x0\n");
    }
}

#[test]
fn display_lists_and_attrib_stack_match_mesa() {
    compare_example("lists");
}

/// One buffer of examples/c/formats.c's output: name, width, height, bytes per pixel, bytes.
fn read_formats(p: &Path) -> Vec<(String, usize, usize, usize, Vec<u8>)> {
    let b = std::fs::read(p).unwrap();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let nl = i + b[i..].iter().position(|&c| c == b'\n').unwrap();
        let hdr = String::from_utf8(b[i..nl].to_vec()).unwrap();
        let f: Vec<&str> = hdr.split_whitespace().collect();
        let (w, h, bpp): (usize, usize, usize) = (
            f[1].parse().unwrap(),
            f[2].parse().unwrap(),
            f[3].parse().unwrap(),
        );
        let n = w * h * bpp;
        out.push((f[0].to_string(), w, h, bpp, b[nl + 1..nl + 1 + n].to_vec()));
        i = nl + 1 + n;
    }
    out
}

/// The channel values of a buffer, scaled so that 1.0 is one LSB of its own precision.
fn channels(name: &str, bytes: &[u8]) -> Vec<f64> {
    if name.ends_with("/FLOAT") {
        // One LSB of a float buffer taken as 2^-16.
        bytes
            .chunks_exact(4)
            .map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]]) as f64 * 65536.0)
            .collect()
    } else if name.ends_with("5_6_5") {
        bytes
            .chunks_exact(2)
            .flat_map(|c| {
                let p = u16::from_ne_bytes([c[0], c[1]]);
                [(p >> 11) as f64, ((p >> 5) & 63) as f64, (p & 31) as f64]
            })
            .collect()
    } else if name.ends_with("/UNSIGNED_SHORT") {
        bytes
            .chunks_exact(2)
            .map(|c| u16::from_ne_bytes([c[0], c[1]]) as f64)
            .collect()
    } else {
        bytes.iter().map(|&c| c as f64).collect()
    }
}

/// A lit smooth scene rendered into every buffer format/type pair Mesa accepts (8-bit RGBA,
/// BGRA, ARGB, RGB; 16-bit; float RGBA and RGB; RGB 565): within 1 LSB of Mesa's buffer.
/// Mesa 22.3.6 corrupts drawn pixels of RGB/GL_UNSIGNED_BYTE buffers (stray 255 bytes), so
/// that buffer is compared with Mesa's RGBA/GL_UNSIGNED_BYTE rendering without alpha.
#[test]
fn every_buffer_format_renders_like_mesa() {
    let exe = build("formats", false);
    let ours_path = work().join("formats-fixedgl.bin");
    exec(&exe, true, &[&ours_path]);
    let ours = read_formats(&ours_path);
    assert_eq!(ours.len(), 8);
    if !mesa() {
        return;
    }
    let mexe = build("formats", true);
    let mesa_path = work().join("formats-mesa.bin");
    exec(&mexe, false, &[&mesa_path]);
    let theirs = read_formats(&mesa_path);
    let mesa_rgba8 = &theirs
        .iter()
        .find(|t| t.0 == "RGBA/UNSIGNED_BYTE")
        .unwrap()
        .4;
    for ((name, w, h, _, a), (_, _, _, _, b)) in theirs.iter().zip(&ours) {
        let reference: Vec<f64> = if name == "RGB/UNSIGNED_BYTE" {
            let corrupt = a
                .chunks_exact(3)
                .zip(mesa_rgba8.chunks_exact(4))
                .filter(|(p, q)| p[..] != q[..3])
                .count();
            eprintln!("Mesa's RGB/UNSIGNED_BYTE buffer: {corrupt} of {} pixels differ from its RGBA rendering", w * h);
            mesa_rgba8
                .chunks_exact(4)
                .flat_map(|p| p[..3].iter().map(|&c| c as f64))
                .collect()
        } else {
            channels(name, a)
        };
        let mine = channels(name, b);
        assert_eq!(reference.len(), mine.len(), "{name}");
        let worst = reference
            .iter()
            .zip(&mine)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(worst <= 1.0, "{name}: differs from Mesa by {worst} LSB");
    }
}
