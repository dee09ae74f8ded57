//! GLX under a real X server: freeglut programs of tests/glx (a lit double-buffered window, a
//! single-buffered window, a window with a subwindow, an idle animation with a resize) run
//! under an Xvfb this test starts, once on fixedgl's libGL.so.1 (LD_LIBRARY_PATH=drop-in) and
//! once on Mesa's GLX (llvmpipe through DRI swrast, the reference). Each window is grabbed
//! with xwd from outside the program and the two grabs must agree within 1 per channel.
//!
//! Bitmap text (glutBitmapCharacter) is not among the programs while glBitmap is missing
//! from the core (issue 21). Without Xvfb, xwd or freeglut the test prints SKIP; with `CI`
//! set it fails instead. FIXEDGL_TEST_DISPLAY names a running X server to use instead of
//! starting one (.ci/run starts one).

use std::io::{BufRead, BufReader, Read, Write};
use std::os::unix::net::UnixStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::{Mutex, MutexGuard, OnceLock, PoisonError};
use std::time::Duration;

fn work() -> PathBuf {
    let d = xtask::target_dir().join("capi-tests/xvfb");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The drop-in, laid out from the cdylib built for this test run (or FIXEDGL_DROPIN).
fn dropin() -> &'static Path {
    static D: OnceLock<PathBuf> = OnceLock::new();
    D.get_or_init(|| {
        if let Some(d) = std::env::var_os("FIXEDGL_DROPIN") {
            return PathBuf::from(d);
        }
        let exe = std::env::current_exe().unwrap();
        let so = exe.parent().unwrap().join("libOSMesa.so");
        assert!(so.exists(), "{} not built", so.display());
        let out = work().join("dropin");
        xtask::layout(&so, &out).expect("lay out the drop-in");
        out
    })
}

fn have(tool: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {tool}")])
        .stdout(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

fn tools_present() -> bool {
    let ok = have("Xvfb") && have("xwd") && Path::new("/usr/include/GL/freeglut.h").exists();
    if !ok {
        assert!(
            std::env::var_os("CI").is_none(),
            "Xvfb, xwd (x11-apps) and freeglut3-dev are required in CI"
        );
        eprintln!("SKIP: Xvfb, xwd or freeglut3-dev missing (apt-get install xvfb x11-apps freeglut3-dev)");
    }
    ok
}

/// The X server of one test: an Xvfb started for it, or the one `.ci/run` started
/// (FIXEDGL_TEST_DISPLAY), left running.
///
/// The programs' windows all sit at (0, 0) (there is no window manager), and what GetImage
/// (XGetImage in glx_api.c, xwd) returns for the part of a window that another window covers
/// is undefined (X11 protocol, GetImage); Xvfb returns the covering window's pixels. So no two
/// tests use one server at the same time: each starts its own, or they take turns on the
/// shared one ([`SHARED`]).
///
/// An X server resets when its last client disconnects, and a client connecting meanwhile
/// fails ("failed to open display"); between two programs of a test the server has no other
/// client. The Xvfb started here runs with -noreset; on the shared server a connection held
/// open by this process ([`SHARED`]) prevents the reset.
struct Xvfb {
    child: Option<Child>,
    display: String,
    _turn: Option<MutexGuard<'static, Option<UnixStream>>>,
}

/// The turn on the shared server and the connection this process holds open to it.
static SHARED: Mutex<Option<UnixStream>> = Mutex::new(None);

/// Opens an X connection to the local display `display` (":N" or ":N.S") and completes the
/// connection setup (X11 protocol, Connection Setup) without authorization. Retried while the
/// server may be resetting (the last client of an earlier process having just left).
fn hold_connection(display: &str) -> UnixStream {
    let n = display
        .strip_prefix(':')
        .and_then(|d| d.split('.').next())
        .filter(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
        .unwrap_or_else(|| panic!("FIXEDGL_TEST_DISPLAY={display}: a local display :N is needed"));
    let socket = format!("/tmp/.X11-unix/X{n}");
    let setup = || -> std::io::Result<UnixStream> {
        let mut s = UnixStream::connect(&socket)?;
        s.set_read_timeout(Some(Duration::from_secs(10)))?;
        // Byte order 'l' (LSB first), protocol 11.0, no authorization name or data.
        s.write_all(&[b'l', 0, 11, 0, 0, 0, 0, 0, 0, 0, 0, 0])?;
        let mut head = [0u8; 8];
        s.read_exact(&mut head)?;
        let mut rest = vec![0u8; 4 * u16::from_le_bytes([head[6], head[7]]) as usize];
        s.read_exact(&mut rest)?;
        assert_eq!(
            head[0],
            1,
            "the X server {display} refused the connection: {}",
            String::from_utf8_lossy(&rest[..(head[1] as usize).min(rest.len())])
        );
        Ok(s)
    };
    let mut last = None;
    for _ in 0..50 {
        match setup() {
            Ok(s) => return s,
            Err(e) => last = Some(e),
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    panic!(
        "cannot connect to the X server {display}: {}",
        last.unwrap()
    );
}

impl Xvfb {
    fn start() -> Xvfb {
        if let Ok(display) = std::env::var("FIXEDGL_TEST_DISPLAY") {
            let mut turn = SHARED.lock().unwrap_or_else(PoisonError::into_inner);
            if turn.is_none() {
                *turn = Some(hold_connection(&display));
            }
            return Xvfb {
                child: None,
                display,
                _turn: Some(turn),
            };
        }
        // Xvfb picks a free display number and writes it once it accepts connections.
        let mut child = Command::new("Xvfb")
            .args(["-displayfd", "1", "-noreset", "-nolisten", "tcp"])
            .args(["-screen", "0", "640x480x24"])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("start Xvfb");
        let stdout = child.stdout.take().unwrap();
        let (tx, rx) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let mut line = String::new();
            let _ = BufReader::new(stdout).read_line(&mut line);
            let _ = tx.send(line);
        });
        let line = rx.recv_timeout(Duration::from_secs(30)).unwrap_or_default();
        let n = line.trim();
        if n.is_empty() || !n.bytes().all(|b| b.is_ascii_digit()) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("Xvfb did not start (it wrote {line:?})");
        }
        Xvfb {
            display: format!(":{n}"),
            child: Some(child),
            _turn: None,
        }
    }
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        if let Some(c) = self.child.as_mut() {
            // SIGTERM: Xvfb removes its socket and lock file before exiting.
            let term = Command::new("kill").arg(c.id().to_string()).status();
            if !term.is_ok_and(|s| s.success()) {
                let _ = c.kill();
            }
            let _ = c.wait();
        }
    }
}

/// A grabbed window: RGB rows, top row first.
#[derive(Debug, PartialEq)]
struct Grab {
    width: usize,
    height: usize,
    rgb: Vec<[u8; 3]>,
}

/// Decodes xwd's output (XWDFileHeader, big-endian, then the colour map, then ZPixmap rows
/// in the image's byte order), for TrueColor visuals of 24 or 32 bits per pixel.
fn parse_xwd(b: &[u8]) -> Grab {
    let h = |i: usize| u32::from_be_bytes(b[i * 4..i * 4 + 4].try_into().unwrap()) as usize;
    let (header_size, format, width, height) = (h(0), h(2), h(4), h(5));
    let (byte_order, bpp, bytes_per_line) = (h(7), h(11), h(12));
    let masks = [h(14) as u32, h(15) as u32, h(16) as u32];
    let ncolors = h(19);
    assert_eq!(format, 2, "ZPixmap");
    assert!(bpp == 32 || bpp == 24, "{bpp} bits per pixel");
    let data = &b[header_size + 12 * ncolors..];
    let mut rgb = Vec::with_capacity(width * height);
    for y in 0..height {
        for x in 0..width {
            let o = y * bytes_per_line + x * bpp / 8;
            let mut px = [0u8; 4];
            px[..bpp / 8].copy_from_slice(&data[o..o + bpp / 8]);
            let v = if byte_order == 0 {
                u32::from_le_bytes(px)
            } else {
                u32::from_be_bytes(px) >> (32 - bpp)
            };
            let ch = |m: u32| {
                let bits = m.count_ones();
                let c = (v & m) >> m.trailing_zeros();
                (c << (8 - bits)) as u8
            };
            rgb.push([ch(masks[0]), ch(masks[1]), ch(masks[2])]);
        }
    }
    Grab { width, height, rgb }
}

fn save_png(g: &Grab, path: &Path) {
    let img = image::RgbImage::from_raw(
        g.width as u32,
        g.height as u32,
        g.rgb.iter().flatten().copied().collect(),
    )
    .unwrap();
    img.save(path).unwrap();
}

/// Builds a program of tests/glx against the system's headers and libGL.
fn build(name: &str) -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/glx");
    let exe = work().join(name);
    let st = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .arg("-O1")
        .arg("-Wall")
        .arg("-Werror")
        .arg(src.join(format!("{name}.c")))
        .arg("-o")
        .arg(&exe)
        .args(["-lglut", "-lGL", "-lm"])
        .status()
        .expect("run cc");
    assert!(st.success(), "cc {name}.c failed");
    exe
}

/// Runs `exe` on `display` until it prints "ready <window>", grabs that window with xwd and
/// kills the program.
fn run_and_grab(exe: &Path, display: &str, fixedgl: bool) -> Grab {
    let mut cmd = Command::new(exe);
    cmd.env("DISPLAY", display)
        .env_remove("LD_LIBRARY_PATH")
        .env("MESA_SHADER_CACHE_DISABLE", "true")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    if fixedgl {
        cmd.env("LD_LIBRARY_PATH", dropin());
    } else {
        cmd.env("LIBGL_ALWAYS_SOFTWARE", "1")
            .env("GALLIUM_DRIVER", "llvmpipe");
    }
    let mut child = cmd.spawn().expect("run the program");
    let stdout = child.stdout.take().unwrap();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if let Some(id) = line.strip_prefix("ready ") {
                let _ = tx.send(id.to_string());
                return;
            }
        }
    });
    let id = match rx.recv_timeout(Duration::from_secs(60)) {
        Ok(id) => id,
        Err(_) => {
            let _ = child.kill();
            let out = child.wait_with_output().unwrap();
            panic!(
                "{} ({}) never became ready: {}",
                exe.display(),
                if fixedgl { "fixedgl" } else { "Mesa" },
                String::from_utf8_lossy(&out.stderr)
            );
        }
    };
    let out = Command::new("xwd")
        .args(["-silent", "-id", &id, "-display", display])
        .output()
        .expect("run xwd");
    let _ = child.kill();
    let done = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "xwd failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    if fixedgl {
        // freeglut calls glDrawBuffer/glReadBuffer(GL_FRONT) for single-buffered windows;
        // both are missing from the core until issue 21 (the call records an error and
        // changes nothing, the single colour buffer being the one drawn and read).
        let err = String::from_utf8_lossy(&done.stderr);
        let other: Vec<&str> = err
            .lines()
            .filter(|l| l.contains("not implemented"))
            .filter(|l| !l.contains("glDrawBuffer ") && !l.contains("glReadBuffer "))
            .collect();
        assert!(
            other.is_empty(),
            "{}: fixedgl reported missing pieces:\n{err}",
            exe.display()
        );
    }
    parse_xwd(&out.stdout)
}

#[test]
fn freeglut_programs_under_xvfb_match_mesa_glx_within_one() {
    if !tools_present() {
        return;
    }
    let x = Xvfb::start();
    for name in ["lit", "single", "subwindow", "idle"] {
        let exe = build(name);
        let mesa = run_and_grab(&exe, &x.display, false);
        let fixed = run_and_grab(&exe, &x.display, true);
        save_png(&mesa, &work().join(format!("{name}-mesa.png")));
        save_png(&fixed, &work().join(format!("{name}-fixedgl.png")));
        assert_eq!(
            (fixed.width, fixed.height),
            (mesa.width, mesa.height),
            "{name}: window size"
        );
        let mut worst = 0;
        let mut off = 0;
        for (a, b) in mesa.rgb.iter().zip(&fixed.rgb) {
            let d = (0..3).map(|k| a[k].abs_diff(b[k])).max().unwrap();
            worst = worst.max(d);
            off += (d > 1) as usize;
        }
        // The reference must show something: not one flat colour.
        let first = mesa.rgb[0];
        assert!(
            mesa.rgb.iter().any(|p| *p != first),
            "{name}: Mesa's window is one colour"
        );
        assert!(
            worst <= 1,
            "{name}: {off} pixels differ by more than 1 (worst {worst}); grabs in {}",
            work().display()
        );
        eprintln!(
            "{name}: {}×{} grabbed, worst difference {worst}",
            mesa.width, mesa.height
        );
    }
}

/// Runs tests/glx/glx_api.c to completion on `display`; its stdout.
fn run_api(exe: &Path, display: &str, fixedgl: bool) -> String {
    let mut cmd = Command::new(exe);
    cmd.env("DISPLAY", display)
        .env_remove("LD_LIBRARY_PATH")
        .env("MESA_SHADER_CACHE_DISABLE", "true");
    if fixedgl {
        cmd.env("LD_LIBRARY_PATH", dropin());
    } else {
        cmd.env("LIBGL_ALWAYS_SOFTWARE", "1")
            .env("GALLIUM_DRIVER", "llvmpipe");
    }
    let out = cmd.output().expect("run glx_api");
    assert!(
        out.status.success(),
        "glx_api ({}) failed: {}",
        if fixedgl { "fixedgl" } else { "Mesa" },
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn glx_behaves_as_mesa_glx_under_xvfb() {
    if !tools_present() {
        return;
    }
    let x = Xvfb::start();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/glx/glx_api.c");
    let exe = work().join("glx_api");
    let st = Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-Wall", "-Werror"])
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .args(["-lGL", "-lX11"])
        .status()
        .expect("run cc");
    assert!(st.success(), "cc glx_api.c failed");
    let mesa = run_api(&exe, &x.display, false);
    let fixed = run_api(&exe, &x.display, true);
    let marker = "--- fixedgl only";
    let (m_common, _) = mesa.split_once(marker).expect("Mesa's run reached the end");
    let (f_common, f_only) = fixed
        .split_once(marker)
        .expect("fixedgl's run reached the end");
    assert!(
        m_common.lines().count() > 40,
        "Mesa's run printed too little:\n{mesa}"
    );
    for (i, (m, f)) in m_common.lines().zip(f_common.lines()).enumerate() {
        assert_eq!(f, m, "line {}: fixedgl vs Mesa GLX", i + 1);
    }
    assert_eq!(f_common.lines().count(), m_common.lines().count());
    // What Mesa's direct contexts do not do, checked against GLX 1.4 §3.3.7 (glXCopyContext
    // copies the glPushAttrib groups of the mask; BadAccess when the destination is current)
    // and GLX_ARB_create_context (BadMatch for a version the implementation lacks).
    let expected =
        "\ncopy context colour-buffer bit: clear colour 0.25 0.50 0.75 1.00 cull face 0\n\
                    copy to the current context: X error 10\n\
                    create context attribs 1.5: 1\n\
                    create context attribs 3.2: 0\n  error: X error 8\n";
    assert_eq!(f_only, expected);
}

#[test]
fn xwd_headers_decode() {
    // A 2×1 LSB-first 32-bpp image with masks 0xff0000/0xff00/0xff and no colours.
    let mut b = Vec::new();
    let fields: [u32; 25] = [
        100, 7, 2, 24, 2, 1, 0, 0, 32, 0, 32, 32, 8, 4, 0xff0000, 0xff00, 0xff, 8, 0, 0, 2, 1, 0,
        0, 0,
    ];
    for f in fields {
        b.extend_from_slice(&f.to_be_bytes());
    }
    b.extend_from_slice(&0x0011_2233u32.to_le_bytes());
    b.extend_from_slice(&0x00ff_8001u32.to_le_bytes());
    let g = parse_xwd(&b);
    assert_eq!(g.rgb, vec![[0x11, 0x22, 0x33], [0xff, 0x80, 0x01]]);
}
