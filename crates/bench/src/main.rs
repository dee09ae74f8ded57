//! `cargo run --release -p bench`: issue 7's benchmark. Mesa's libOSMesa.so.8 and fixedgl's
//! drop-in are dlopen'ed into this process; each scene is drawn through both and through the
//! Rust API (`gl::Context`), checked image against image, then timed in alternating batches.
//! Writes docs/performance.md and docs/perf/scaling_*.svg (see crate::report).

mod api;
mod ffi;
mod report;
mod scenes;
mod stats;

use api::Gl;
use report::{MesaInfo, RunInfo, SceneResult};
use scenes::{Mesh, Scene};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};
use std::time::Instant;

const MESA_PATH: &str = "/usr/lib/x86_64-linux-gnu/libOSMesa.so.8";
/// Scenes whose ratio the history table records.
const HISTORY_IDS: [&str; 7] = ["1", "2", "3", "4", "5", "6a", "6b"];
/// Each timed batch runs at least this long (frames are repeated until it does).
const BATCH_MS: f64 = 30.0;
const MAX_BATCH_FRAMES: usize = 64;

struct Options {
    quick: bool,
    scene: Option<String>,
    /// Only the scenes this many pixels wide (`--width`).
    width: Option<usize>,
    write: bool,
    rounds: Option<usize>,
    build_dropin: bool,
    mesa: String,
    save_images: Option<PathBuf>,
}

const USAGE: &str = "usage: cargo run --release -p bench -- [--quick] [--scene ID] [--width W] [--no-write] [--rounds N] [--no-dropin-build] [--mesa PATH] [--save-images DIR]\n\
  --scene ID   1, 2, 3, 4, 5, 6 (6a+6b), 6a, 6b, 7 (both sweeps), 7t, 7r, 8 (8v+8f+8t+8q+8c: buffer objects, fog, textures), 8v, 8f, 8t, 8q or 8c; implies --no-write\n\
  --width W    only the scenes W pixels wide (e.g. --scene 7r --width 4096); implies --no-write\n\
  --mesa PATH  Mesa's libOSMesa.so.8 (default /usr/lib/x86_64-linux-gnu/libOSMesa.so.8)\n\
  --save-images DIR  write each scene's checked read-backs as PNG (scene-ID-WxH-{mesa,fixedgl,rust}.png)";

fn parse_args(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        quick: false,
        scene: None,
        width: None,
        write: true,
        rounds: None,
        build_dropin: true,
        mesa: MESA_PATH.into(),
        save_images: None,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => o.quick = true,
            "--no-write" => o.write = false,
            "--no-dropin-build" => o.build_dropin = false,
            "--scene" => {
                let id = it.next().ok_or("--scene needs an id")?;
                o.scene = Some(id.clone());
                o.write = false;
            }
            "--width" => {
                let w = it.next().and_then(|w| w.parse().ok());
                o.width = Some(w.ok_or("--width needs a number of pixels")?);
                o.write = false;
            }
            "--rounds" => {
                let n: usize = it
                    .next()
                    .and_then(|n| n.parse().ok())
                    .filter(|&n| n > 0)
                    .ok_or("--rounds needs a positive number")?;
                o.rounds = Some(n);
            }
            "--mesa" => o.mesa = it.next().ok_or("--mesa needs a path")?.clone(),
            "--save-images" => {
                o.save_images = Some(it.next().ok_or("--save-images needs a directory")?.into())
            }
            "-h" | "--help" => return Err(USAGE.into()),
            other => return Err(format!("unknown argument {other}\n{USAGE}")),
        }
    }
    Ok(o)
}

fn root() -> PathBuf {
    let r = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    r.canonicalize().unwrap_or(r)
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

fn shell(cmd: &str, args: &[&str]) -> Option<String> {
    let out = Command::new(cmd)
        .args(args)
        .current_dir(root())
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into())
}

/// Builds the drop-in with `cargo xtask dropin` (a no-op when up to date).
fn build_dropin() -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    eprintln!("building the drop-in: cargo xtask dropin");
    let st = Command::new(cargo)
        .args(["xtask", "dropin"])
        .current_dir(root())
        .status()
        .map_err(|e| format!("cannot run cargo xtask dropin: {e}"))?;
    if st.success() {
        Ok(())
    } else {
        Err(format!("cargo xtask dropin failed: {st}"))
    }
}

/// The three ways a scene is drawn.
struct Targets {
    mesa: Option<ffi::OsMesaGl>,
    fixedgl: ffi::OsMesaGl,
    rust: gl::Context,
}

fn time_batch<G: Gl>(g: &mut G, s: &Scene, mesh: Option<&Mesh>, frames: usize) -> f64 {
    let t = Instant::now();
    for _ in 0..frames {
        scenes::frame(g, s, mesh);
    }
    t.elapsed().as_secs_f64() * 1000.0 / frames as f64
}

fn batch_frames(probe_ms: f64) -> usize {
    ((BATCH_MS / probe_ms.max(1e-3)).ceil() as usize).clamp(1, MAX_BATCH_FRAMES)
}

fn gl_error<G: Gl>(g: &mut G, who: &str, errors: &mut Vec<String>) {
    let e = g.error();
    if e != gl::GL_NO_ERROR {
        errors.push(format!("{who}: GL error 0x{e:04X}"));
    }
}

struct Impls {
    mesa: Option<ffi::Implementation>,
    fixedgl: ffi::Implementation,
}

/// Draws, checks and times one scene. `budget_s` caps the rounds for expensive scenes.
fn run_scene(
    s: &Scene,
    impls: &Impls,
    save: Option<&Path>,
    rounds: usize,
    budget_s: f64,
    notes: &mut Vec<String>,
) -> Result<SceneResult, String> {
    let (w, h) = (s.width, s.height);
    let mesh = s.mesh();
    let m = mesh.as_ref();
    let mut t = Targets {
        mesa: impls.mesa.as_ref().map(|i| i.context(w, h)).transpose()?,
        fixedgl: impls.fixedgl.context(w, h)?,
        rust: gl::Context::new(w, h),
    };
    let mut errors = Vec::new();
    // Set-up and the warm-up frame (llvmpipe compiles its shaders here), then the check.
    if let Some(g) = t.mesa.as_mut() {
        scenes::setup(g, s, m);
        scenes::frame(g, s, m);
        gl_error(g, "Mesa", &mut errors);
    }
    scenes::setup(&mut t.fixedgl, s, m);
    scenes::frame(&mut t.fixedgl, s, m);
    gl_error(&mut t.fixedgl, "fixedgl", &mut errors);
    scenes::setup(&mut t.rust, s, m);
    scenes::frame(&mut t.rust, s, m);
    gl_error(&mut t.rust, "Rust API", &mut errors);

    let fixed_img = t.fixedgl.read_rgba(w, h);
    let rust_img = t.rust.read_rgba(w, h);
    let mesa_img = t.mesa.as_mut().map(|g| g.read_rgba(w, h));
    if let Some(dir) = save {
        let name = |who: &str| dir.join(format!("scene-{}-{w}x{h}-{who}.png", s.id));
        save_png(&name("fixedgl"), w, h, &fixed_img)?;
        save_png(&name("rust"), w, h, &rust_img)?;
        if let Some(m) = &mesa_img {
            save_png(&name("mesa"), w, h, m)?;
        }
    }
    let (check, rust_check) = match mesa_img {
        Some(mesa_img) => (
            Some(stats::compare(&mesa_img, &fixed_img)),
            Some(stats::compare(&mesa_img, &rust_img)),
        ),
        None => (None, None),
    };
    let rust_vs_dropin = stats::compare(&fixed_img, &rust_img);
    let covered = check.map_or(rust_vs_dropin.covered_ref, |c| c.covered_ref);
    if covered == 0 {
        errors.push("empty image: the scene drew nothing".into());
    }
    drop((fixed_img, rust_img));
    for (who, c) in [("fixedgl", &check), ("Rust API", &rust_check)] {
        if let Some(d) = c {
            if !d.identical() {
                eprintln!(
                    "WARNING: scene {} ({}): {who} image differs from Mesa: {} coverage mismatches \
                     (Mesa covers {}, {who} {}), max channel diff {}, {} px > 1 LSB",
                    s.id, s.name, d.coverage_mismatch, d.covered_ref, d.covered_test, d.max_diff, d.over_1lsb
                );
            }
        }
    }
    if rust_vs_dropin.coverage_mismatch != 0 || rust_vs_dropin.max_diff != 0 {
        eprintln!(
            "WARNING: scene {}: Rust API and drop-in images are not bit-identical \
             ({} coverage mismatches, max channel diff {}): is target/dropin stale?",
            s.id, rust_vs_dropin.coverage_mismatch, rust_vs_dropin.max_diff
        );
    }
    for e in &errors {
        eprintln!("WARNING: scene {}: {e}", s.id);
    }

    // One probe frame each sets the batch sizes and the round count.
    let probe_mesa = t.mesa.as_mut().map(|g| time_batch(g, s, m, 1));
    let probe_fixed = time_batch(&mut t.fixedgl, s, m, 1);
    let probe_rust = time_batch(&mut t.rust, s, m, 1);
    let n_mesa = probe_mesa.map(batch_frames).unwrap_or(1);
    let n_fixed = batch_frames(probe_fixed);
    let n_rust = batch_frames(probe_rust);
    let round_ms = probe_mesa.map_or(0.0, |p| p * n_mesa as f64)
        + probe_fixed * n_fixed as f64
        + probe_rust * n_rust as f64;
    let fit = (budget_s * 1000.0 / round_ms).floor() as usize;
    let rounds_here = rounds.min(fit.max(3));
    if rounds_here < rounds {
        notes.push(format!(
            "scene {} ({}): {} rounds instead of {} (time cap {:.0} s a scene)",
            s.id, s.name, rounds_here, rounds, budget_s
        ));
    }
    let (mut tm, mut tf, mut tr) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..rounds_here {
        if let Some(g) = t.mesa.as_mut() {
            tm.push(time_batch(g, s, m, n_mesa));
        }
        tf.push(time_batch(&mut t.fixedgl, s, m, n_fixed));
        tr.push(time_batch(&mut t.rust, s, m, n_rust));
    }
    Ok(SceneResult {
        id: s.id.clone(),
        name: s.name.clone(),
        width: w,
        height: h,
        triangles: s.triangles(),
        mesa_ms: stats::median(&tm),
        fixedgl_ms: stats::median(&tf).unwrap_or(f64::NAN),
        rust_ms: stats::median(&tr).unwrap_or(f64::NAN),
        check,
        rust_check,
        errors,
    })
}

/// Writes a bottom-row-first RGBA8 read-back as a (top-row-first) PNG.
fn save_png(path: &Path, w: usize, h: usize, rgba: &[u8]) -> Result<(), String> {
    let mut flipped = Vec::with_capacity(rgba.len());
    for row in rgba.chunks_exact(w * 4).rev() {
        flipped.extend_from_slice(row);
    }
    let img = image::RgbaImage::from_raw(w as u32, h as u32, flipped)
        .ok_or_else(|| format!("{}: bad image size", path.display()))?;
    img.save(path)
        .map_err(|e| format!("{}: {e}", path.display()))
}

fn print_result(r: &SceneResult) {
    let mesa = r.mesa_ms.map_or("—".into(), |v| format!("{v:.2}"));
    let ratio = r.ratio().map_or("—".into(), |v| format!("{v:.2}×"));
    println!(
        "scene {:<3} {:<62} Mesa {:>9} ms  fixedgl {:>9.2} ms  Rust API {:>9.2} ms  Mesa/fixedgl {:>7}  {}",
        r.id,
        r.name,
        mesa,
        r.fixedgl_ms,
        r.rust_ms,
        ratio,
        r.check_cell()
    );
}

fn selected(id: &str, pick: &Option<String>) -> bool {
    match pick.as_deref() {
        None => true,
        Some("6") => id.starts_with('6'),
        Some("7") => id.starts_with('7'),
        Some("8") => id.starts_with('8'),
        Some(p) => p == id,
    }
}

fn run(o: Options) -> Result<(), String> {
    let start = Instant::now();
    let dropin = target_dir().join("dropin/libOSMesa.so.8");
    if o.build_dropin || !dropin.exists() {
        if let Err(e) = build_dropin() {
            if !dropin.exists() {
                return Err(e);
            }
            eprintln!("WARNING: {e}; using the existing {}", dropin.display());
        }
    }
    let fixedgl = ffi::Implementation::open(&dropin.to_string_lossy())?;
    let mesa = if Path::new(&o.mesa).exists() {
        Some(ffi::Implementation::open(&o.mesa)?)
    } else {
        eprintln!(
            "WARNING: {} not found: reporting fixedgl alone, no image checks",
            o.mesa
        );
        None
    };
    let impls = Impls { mesa, fixedgl };

    let mut info = RunInfo {
        date: shell("date", &["-u", "+%Y-%m-%d %H:%M UTC"]).unwrap_or_default(),
        command: {
            let a: Vec<String> = std::env::args().skip(1).collect();
            if a.is_empty() {
                "cargo run --release -p bench".into()
            } else {
                format!("cargo run --release -p bench -- {}", a.join(" "))
            }
        },
        commit: shell("git", &["describe", "--always", "--dirty"])
            .unwrap_or_else(|| "unknown".into()),
        nproc: shell("nproc", &[]).unwrap_or_else(|| "?".into()),
        cpu: cpu_model(),
        quick: o.quick,
        lp_num_threads: std::env::var("LP_NUM_THREADS").ok(),
        ..Default::default()
    };
    let load = || std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    let load_start = load();
    if info.commit.ends_with("-dirty") {
        info.notes.push(
            "the working tree had uncommitted changes (several engineers share it): the commit is approximate".into(),
        );
    }
    {
        let mut f = impls.fixedgl.context(16, 16)?;
        info.fixedgl_renderer = f.string(gl::GL_RENDERER);
        if let Some(m) = &impls.mesa {
            let mut g = m.context(16, 16)?;
            info.mesa = Some(MesaInfo {
                version: g.string(gl::GL_VERSION),
                renderer: g.string(gl::GL_RENDERER),
            });
        }
    }
    info.rounds = o.rounds.unwrap_or(if o.quick { 3 } else { 7 });
    let budget_s = if o.quick { 12.0 } else { 45.0 };
    println!(
        "fixedgl: {}   Mesa: {}   nproc {}   {}",
        info.fixedgl_renderer,
        info.mesa.as_ref().map_or("not found".into(), |m| format!(
            "{} / {}",
            m.version, m.renderer
        )),
        info.nproc,
        info.cpu
    );
    if !o.quick {
        info.notes.push(
            "sweep caps: triangles up to 4.19M (sphere 1448×1448), resolution up to 4096²; a scene whose rounds would pass the time cap runs fewer (each such scene is listed below)".into(),
        );
    } else {
        info.notes
            .push("quick sweep: triangles up to 524k, resolution up to 2048²".into());
    }

    let run_list = |list: Vec<Scene>,
                    notes: &mut Vec<String>|
     -> Result<Vec<SceneResult>, String> {
        let mut out = Vec::new();
        let picked = |s: &&Scene| selected(&s.id, &o.scene) && o.width.is_none_or(|w| w == s.width);
        for s in list.iter().filter(picked) {
            let r = run_scene(
                s,
                &impls,
                o.save_images.as_deref(),
                info.rounds,
                budget_s,
                notes,
            )?;
            print_result(&r);
            out.push(r);
        }
        Ok(out)
    };
    let mut notes = Vec::new();
    let main = run_list(scenes::main_scenes(), &mut notes)?;
    let tris = run_list(scenes::triangle_sweep(o.quick), &mut notes)?;
    let res = run_list(scenes::resolution_sweep(o.quick), &mut notes)?;
    if notes.is_empty() {
        notes.push(format!(
            "every scene ran all {} rounds (no time cap hit)",
            info.rounds
        ));
    }
    info.notes.extend(notes);
    let first3 = |s: &str| s.split_whitespace().take(3).collect::<Vec<_>>().join(" ");
    info.notes.push(format!(
        "load average (1/5/15 min) at start {}, at end {}: other work on this shared machine shows up as noise",
        first3(&load_start),
        first3(&load())
    ));
    info.total_secs = start.elapsed().as_secs_f64();
    if main.is_empty() && tris.is_empty() && res.is_empty() {
        return Err(format!(
            "no scene has id {:?}\n{USAGE}",
            o.scene.unwrap_or_default()
        ));
    }
    for r in main.iter().chain(&tris).chain(&res) {
        if r.check.is_some_and(|c| !c.identical()) {
            eprintln!(
                "WARNING: scene {} ({}) does not match Mesa's image: {}",
                r.id,
                r.name,
                r.check_cell()
            );
        }
    }
    println!("total {:.0} s", info.total_secs);
    if !o.write {
        println!("--no-write (or --scene, --width): docs/ left unchanged");
        return Ok(());
    }

    let docs = root().join("docs");
    let md_path = docs.join("performance.md");
    let old = std::fs::read_to_string(&md_path).unwrap_or_default();
    let (intro, mut history) = report::split_existing(&old);
    if !o.quick {
        history.push(report::history_row(&info, &main, &HISTORY_IDS));
    }
    let md = report::markdown(&intro, &history, &info, &main, &tris, &res, &HISTORY_IDS);
    std::fs::create_dir_all(docs.join("perf")).map_err(|e| format!("mkdir docs/perf: {e}"))?;
    std::fs::write(&md_path, md).map_err(|e| format!("write {}: {e}", md_path.display()))?;
    let svg_t = docs.join("perf/scaling_triangles.svg");
    report::plot(
        &svg_t.to_string_lossy(),
        "Triangle count at 1024×1024 (sphere, glBegin/glEnd, 8 lights)",
        "triangles",
        &report::curves(&tris, |r| r.triangles as f64),
        &|x| report::count(x.round() as usize),
    )?;
    let svg_r = docs.join("perf/scaling_resolution.svg");
    report::plot(
        &svg_r.to_string_lossy(),
        "Resolution with the scene-1 mesh (131k triangles, 8 lights)",
        "pixels (width × height)",
        &report::curves(&res, |r| (r.width * r.height) as f64),
        &|x| format!("{}²", x.sqrt().round()),
    )?;
    println!(
        "wrote {}, {}, {}",
        md_path.display(),
        svg_t.display(),
        svg_r.display()
    );
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let o = match parse_args(&args) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    match run(o) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(a: &[&str]) -> Vec<String> {
        a.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn options() {
        let o = parse_args(&args(&["--quick", "--scene", "6a"])).unwrap();
        assert!(o.quick && !o.write);
        assert_eq!(o.scene.as_deref(), Some("6a"));
        let o = parse_args(&args(&["--no-write", "--rounds", "5"])).unwrap();
        assert!(!o.write && o.rounds == Some(5) && o.build_dropin);
        assert_eq!(o.mesa, MESA_PATH);
        let o = parse_args(&args(&["--mesa", "/x/libOSMesa.so.8"])).unwrap();
        assert_eq!(o.mesa, "/x/libOSMesa.so.8");
        assert!(parse_args(&args(&["--rounds", "0"])).is_err());
        assert!(parse_args(&args(&["--bogus"])).is_err());
        assert!(parse_args(&args(&["--scene"])).is_err());
        let o = parse_args(&args(&["--width", "4096"])).unwrap();
        assert!(o.width == Some(4096) && !o.write);
        assert!(parse_args(&args(&["--width", "wide"])).is_err());
    }

    #[test]
    fn scene_selection() {
        let none = None;
        assert!(selected("7t", &none));
        let six = Some("6".to_string());
        assert!(selected("6a", &six) && selected("6b", &six) && !selected("1", &six));
        let one = Some("1".to_string());
        assert!(selected("1", &one) && !selected("7t", &one));
    }

    #[test]
    fn batch_sizes() {
        assert_eq!(batch_frames(100.0), 1);
        assert_eq!(batch_frames(10.0), 3);
        assert_eq!(batch_frames(0.001), MAX_BATCH_FRAMES);
    }
}
