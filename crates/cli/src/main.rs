//! The `fixedgl` command: `fixedgl render [SCENE…] [-o OUT] [options]`.
//!
//! Exit status: 0 success; 1 an error (unreadable or invalid scene, degenerate camera, I/O);
//! 2 a usage error (clap's convention: the message, a usage line and a hint); 3 the scene
//! needs a feature fixedgl does not implement (e.g. a required KHR_draco_mesh_compression).

use clap::error::ErrorKind;
use clap::{Args, CommandFactory, Parser, Subcommand};
use fixedgl::camera::CameraRequest;
use fixedgl::light::LightSpec;
use fixedgl::load::UriPolicy;
use fixedgl::options::{self, LookAt, RenderOptions, Shade};
use fixedgl::output::{self, Target};
use fixedgl::{asset, camera::Bounds, light, render, scene, Result};
use std::path::PathBuf;

/// fixedgl: the OpenGL 1.x fixed-function pipeline in software. Renders glTF 2.0 scenes
/// with GL lights and materials into images.
#[derive(Parser)]
#[command(
    name = "fixedgl",
    version,
    after_help = "Example: fixedgl render scene.glb -o scene.png --size 1024x768"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Render glTF scenes (or the built-in default scene) to images.
    Render(RenderArgs),
}

/// A clap value parser from one of the `options` parsers (their messages start with the
/// option's name and value, which clap prints itself).
fn vp<T>(f: fn(&str) -> Result<T>) -> impl Fn(&str) -> std::result::Result<T, String> + Clone {
    move |s| {
        f(s).map_err(|e| match e.message.split_once("': ") {
            Some((head, rest)) if head.starts_with("--") => rest.to_string(),
            _ => e.message,
        })
    }
}

fn parse_light(s: &str) -> Result<LightSpec> {
    light::parse_light_spec(s, 0)
}

fn parse_ambient(s: &str) -> Result<[f32; 4]> {
    options::parse_color(s, "--ambient")
}

fn parse_background(s: &str) -> Result<[f32; 4]> {
    options::parse_color(s, "--background")
}

fn parse_time(s: &str) -> Result<f32> {
    match s.trim().parse::<f32>() {
        Ok(t) if t.is_finite() => Ok(t),
        _ => Err(fixedgl::err!("--time '{s}': expected seconds, e.g. 1.5")),
    }
}

/// `--animation N` or `none`.
#[derive(Clone, Copy, Debug, PartialEq)]
enum AnimationArg {
    None,
    Index(usize),
}

fn parse_animation(s: &str) -> Result<AnimationArg> {
    match s {
        "none" => Ok(AnimationArg::None),
        _ => s.parse().map(AnimationArg::Index).map_err(|_| {
            fixedgl::err!("--animation '{s}': expected an animation number or 'none'")
        }),
    }
}

#[derive(Args, Default)]
#[command(after_help = "\
Examples:
  fixedgl render                               the built-in scene -> fixedgl.png
  fixedgl render helmet.glb -o helmet.jpg --size 1024x1024 --ssaa 3
  fixedgl render a.glb b.gltf -o out/          writes out/a.png and out/b.png
  fixedgl render model.gltf -o - | display     PNG on stdout
  fixedgl render model.gltf --shade flat --light '0,5,5,1;color=1,0.9,0.8;att=1,0,0.05'
  fixedgl render model.gltf --turntable 36 -o spin.png   writes spin_000.png ... spin_035.png
  fixedgl render walk.glb --animation 0 --time 0.5

Exit status: 0 success, 1 error, 2 usage error, 3 the scene needs a feature fixedgl does not
implement (a required glTF extension such as KHR_draco_mesh_compression).
The glTF -> GL mapping (materials, lights, cameras, animation) is in docs/gltf-mapping.md.")]
struct RenderArgs {
    /// Scenes, .gltf or .glb (default: the built-in scene: seven lights, six materials).
    scenes: Vec<PathBuf>,

    /// Output image; the extension picks the format (png, jpg, bmp, tga, ppm); '-' writes PNG
    /// to stdout; a folder (existing, or ending in '/') gets one SCENE.png per input.
    /// With --turntable, frames are OUT_000.png, OUT_001.png, ... [default: fixedgl.png for
    /// one scene, SCENE.png for several]
    #[arg(short, long, value_name = "OUT")]
    output: Option<PathBuf>,

    /// Shading: flat (GL_FLAT; meshes without normals get face normals), smooth (GL_SMOOTH,
    /// Gouraud; missing normals are averaged from the adjacent faces) or phong (per-pixel,
    /// GL_PHONG_WIN). Example: --shade flat [default: smooth]
    #[arg(long, value_name = "MODE", value_parser = vp(options::parse_shade))]
    shade: Option<Shade>,

    /// Image size in pixels. Example: --size 1920x1080 [default: 800x600, or 800 wide at the
    /// aspect ratio of the scene's camera]
    #[arg(long, value_name = "WxH", value_parser = vp(options::parse_size))]
    size: Option<(u32, u32)>,

    /// Add a light, or override the scene's light N with 'N@...'. Position x,y,z[,w] in world
    /// coordinates (w=0 directional, default 1), then ';key=value' pairs: color, diffuse,
    /// specular, ambient (r,g,b[,a]), att=kc,kl,kq, spot=dx,dy,dz, exponent=E (0-128),
    /// cutoff=C (0-90, spot default 45), and 'eye' for eye coordinates. Repeatable; GL keeps 8.
    /// Example: --light '-2,2,2,1;color=1,1,1;spot=0.55,-0.62,-0.66;exponent=107;cutoff=12'
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true, value_parser = vp(parse_light))]
    light: Vec<LightSpec>,

    /// Global ambient light, GL_LIGHT_MODEL_AMBIENT (r,g,b[,a] or one grey value;
    /// GL's default is 0.2). Example: --ambient 0.05,0.05,0.1
    #[arg(long, value_name = "RGB", value_parser = vp(parse_ambient))]
    ambient: Option<[f32; 4]>,

    /// Camera: eye, target and optional up (default 0,1,0), replacing the scene's cameras
    /// (40° vertical field of view unless --fov). Example: --camera 0,2,6,0,0,0,0,1,0
    #[arg(long, value_name = "EYE,TARGET[,UP]", allow_hyphen_values = true,
          value_parser = vp(options::parse_camera), conflicts_with_all = ["camera_index", "auto_frame"])]
    camera: Option<LookAt>,

    /// Use the scene's camera N (camera nodes counted in scene order from 0; --verbose lists
    /// them) [default: 0 when the scene has cameras]
    #[arg(long, value_name = "N", conflicts_with = "auto_frame")]
    camera_index: Option<usize>,

    /// Ignore the scene's cameras and frame its bounds (the default when it has none), with
    /// near and far planes fitted to the bounds.
    #[arg(long)]
    auto_frame: bool,

    /// Vertical field of view in degrees for --auto-frame and --camera, and replacing a
    /// perspective scene camera's. Example: --fov 30 [default: 40, or the camera's]
    #[arg(long, value_name = "DEG", value_parser = vp(options::parse_fov))]
    fov: Option<f32>,

    /// Background (glClearColor), r,g,b[,a] in 0-1. Example: --background 1,1,1
    #[arg(long, value_name = "RGB", value_parser = vp(parse_background))]
    background: Option<[f32; 4]>,

    /// Write N frames orbiting the camera once around the vertical axis through the scene's
    /// centre; the animation (--animation, default 0 if the file has one) plays over them.
    /// Example: --turntable 24
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=100_000))]
    turntable: Option<u32>,

    /// The animation to pose (number, or 'none' for the bind pose). Example: --animation 1
    /// [default: none, or 0 with --time or --turntable]
    #[arg(long, value_name = "N|none", value_parser = vp(parse_animation))]
    animation: Option<AnimationArg>,

    /// Pose the animation at T seconds (clamped to its keyframes). Example: --time 0.75
    #[arg(long, value_name = "T", allow_hyphen_values = true, value_parser = vp(parse_time),
          conflicts_with = "turntable")]
    time: Option<f32>,

    /// Draw every material as doubleSided: no back-face culling, two-sided lighting
    /// (GL_LIGHT_MODEL_TWO_SIDE). Example: fixedgl render open_box.glb --two-side
    #[arg(long)]
    two_side: bool,

    /// Local viewer (GL_LIGHT_MODEL_LOCAL_VIEWER): specular highlights use the true direction
    /// to the eye instead of (0,0,1). Example: fixedgl render --local-viewer
    #[arg(long)]
    local_viewer: bool,

    /// Separate specular colour (GL_SEPARATE_SPECULAR_COLOR): specular is added after
    /// the primary colour is interpolated. Example: fixedgl render --separate-specular
    #[arg(long)]
    separate_specular: bool,

    /// Antialiasing by supersampling: render N×N times the pixels and average each N×N block
    /// (costs about N² the time and memory). Example: --ssaa 3
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=options::MAX_SSAA as i64))]
    ssaa: Option<u32>,

    /// Antialiasing with N jittered frames summed in the accumulation buffer (glAccum, as the
    /// Red Book's accanti): N times the rendering work. Example: --accum 8
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=64))]
    accum: Option<u32>,

    /// Let buffer URIs reach files outside the glTF file's folder (absolute paths, '..').
    #[arg(long)]
    allow_outside_paths: bool,

    /// Print errors only (no warnings, progress or "wrote" lines).
    #[arg(short, long, conflicts_with = "verbose")]
    quiet: bool,

    /// Also print the camera chosen, the cameras and lights of each scene, and timings.
    #[arg(short, long)]
    verbose: bool,
}

/// A usage error (exit status 2, with the usage line) for `fixedgl render`.
fn usage_error(msg: impl std::fmt::Display) -> ! {
    let mut cmd = Cli::command();
    cmd.build();
    let sub = cmd
        .find_subcommand_mut("render")
        .expect("the render subcommand exists");
    sub.error(ErrorKind::ArgumentConflict, msg).exit()
}

/// One input and where its images go.
struct Job {
    scene: Option<PathBuf>,
    /// The image, or (with --turntable) the pattern of the frames.
    out: Target,
    /// The name shown in messages.
    shown: String,
}

fn stem_of(scene: &Option<PathBuf>) -> String {
    scene
        .as_ref()
        .and_then(|p| p.file_stem())
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "fixedgl".into())
}

/// Decides every input's output; usage errors exit here.
fn plan_jobs(a: &RenderArgs) -> Vec<Job> {
    let scenes: Vec<Option<PathBuf>> = if a.scenes.is_empty() {
        vec![None]
    } else {
        a.scenes.iter().cloned().map(Some).collect()
    };
    let shown = |s: &Option<PathBuf>| {
        s.as_ref()
            .map_or("the built-in scene".into(), |p| p.display().to_string())
    };
    let is_dir = a.output.as_ref().is_some_and(|o| {
        o.is_dir()
            || o.as_os_str()
                .to_string_lossy()
                .ends_with(std::path::MAIN_SEPARATOR)
    });
    let file = |p: PathBuf| -> Target {
        match output::target(&p) {
            Ok(t) => t,
            Err(e) => usage_error(format!("-o {}", e.message)),
        }
    };
    match &a.output {
        Some(o) if o.as_os_str() == "-" => {
            if scenes.len() > 1 || a.turntable.is_some() {
                usage_error("-o - writes one PNG to stdout: give one scene and no --turntable");
            }
            vec![Job {
                shown: shown(&scenes[0]),
                scene: scenes[0].clone(),
                out: Target::Stdout,
            }]
        }
        Some(o) if !is_dir && scenes.len() > 1 => usage_error(format!(
            "{} scenes need a folder for -o (e.g. -o {}/), not the file '{}'",
            scenes.len(),
            o.with_extension("").display(),
            o.display()
        )),
        Some(o) if !is_dir => vec![Job {
            shown: shown(&scenes[0]),
            scene: scenes[0].clone(),
            out: file(o.clone()),
        }],
        _ => {
            let dir = a.output.clone().unwrap_or_default();
            if !dir.as_os_str().is_empty() && !dir.is_dir() {
                if let Err(e) = std::fs::create_dir_all(&dir) {
                    usage_error(format!(
                        "-o {}: cannot create the folder: {e}",
                        dir.display()
                    ));
                }
            }
            let mut seen = std::collections::BTreeMap::new();
            scenes
                .iter()
                .map(|s| {
                    let name = if scenes.len() == 1 && a.output.is_none() {
                        "fixedgl.png".to_string()
                    } else {
                        format!("{}.png", stem_of(s))
                    };
                    if let Some(prev) = seen.insert(name.clone(), shown(s)) {
                        usage_error(format!(
                            "{} and {} would both write {name}; render them in separate runs",
                            prev,
                            shown(s)
                        ));
                    }
                    Job {
                        shown: shown(s),
                        scene: s.clone(),
                        out: file(dir.join(name)),
                    }
                })
                .collect()
        }
    }
}

fn build_options(a: &RenderArgs) -> RenderOptions {
    let mut o = RenderOptions::default();
    if let Some(s) = a.shade {
        o.shade = s;
    }
    if let Some(s) = a.size {
        (o.width, o.height) = s;
    }
    o.lights = a.light.clone();
    for (i, l) in o.lights.iter_mut().enumerate() {
        l.light.name = format!("--light {i}");
    }
    o.ambient = a.ambient;
    o.camera = CameraRequest {
        look_at: a.camera,
        index: a.camera_index,
        auto_frame: a.auto_frame,
        yfov: a.fov,
    };
    if let Some(b) = a.background {
        o.background = b;
    }
    o.two_side = a.two_side;
    o.local_viewer = a.local_viewer;
    o.separate_specular = a.separate_specular;
    o.ssaa = a.ssaa.unwrap_or(1);
    o.accum = a.accum.unwrap_or(1);
    o
}

/// Messages to stderr that do not tear the progress bar.
struct Log {
    bar: indicatif::ProgressBar,
    quiet: bool,
    verbose: bool,
}

impl Log {
    fn say(&self, s: &str) {
        if !self.quiet {
            self.bar.suspend(|| eprintln!("{s}"));
        }
    }
    fn detail(&self, s: &str) {
        if self.verbose {
            self.say(s);
        }
    }
    fn error(&self, s: &str) {
        self.bar.suspend(|| eprintln!("error: {s}"));
    }
}

/// Renders one input; every frame advances the bar.
fn run_job(job: &Job, a: &RenderArgs, base: &RenderOptions, log: &Log) -> Result<()> {
    let t0 = std::time::Instant::now();
    let policy = UriPolicy {
        allow_outside: a.allow_outside_paths,
    };
    let asset = match &job.scene {
        Some(p) => asset::load_path(p, policy)?,
        None => asset::load_bytes(fixedgl::DEFAULT_SCENE, None, policy)
            .map_err(|e| e.context("built-in scene"))?,
    };
    for w in &asset.warnings {
        log.say(w);
    }
    for n in &asset.notes {
        log.detail(&format!("{}: {n}", job.shown));
    }
    // Which animation, if any, and the frames: (spin, time).
    let n_anim = asset.animations.len();
    let anim = match a.animation {
        Some(AnimationArg::None) => None,
        Some(AnimationArg::Index(i)) if i >= n_anim => {
            return Err(fixedgl::err!(
                "--animation {i}: the scene has {n_anim} animation{}",
                if n_anim == 1 { "" } else { "s" }
            ))
        }
        Some(AnimationArg::Index(i)) => Some(i),
        None if (a.time.is_some() || a.turntable.is_some()) && n_anim > 0 => Some(0),
        None => None,
    };
    if a.time.is_some() && n_anim == 0 {
        log.say("warning: --time: the scene has no animations; rendering its nodes as they are");
    }
    let frames: Vec<(f32, Option<f32>)> = match a.turntable {
        Some(n) => (0..n)
            .map(|i| {
                let f = i as f32 / n as f32;
                let t = anim.map(|ai| {
                    let an = &asset.animations[ai];
                    an.start + (an.end - an.start) * f
                });
                (std::f32::consts::TAU * f, t)
            })
            .collect(),
        None => vec![(
            0.0,
            anim.map(|ai| a.time.unwrap_or(asset.animations[ai].start)),
        )],
    };
    if let Some(ai) = anim {
        log.detail(&format!(
            "{}: posing {} at {}",
            job.shown,
            asset.animations[ai].label,
            match (a.turntable, frames[0].1) {
                (Some(_), _) => "times spread over the turntable frames".to_string(),
                (None, Some(t)) => format!("{t} s"),
                _ => String::new(),
            }
        ));
    }
    let pose_at = |t: Option<f32>| scene::pose(&asset, anim.zip(t));
    // The camera frames (and fits its planes to) the union of every frame's bounds.
    let first = pose_at(frames[0].1)?;
    let mut framing = first.bounds;
    if anim.is_some() && frames.len() > 1 {
        for f in &frames[1..] {
            let b: Bounds = pose_at(f.1)?.bounds;
            if !b.is_empty() {
                framing.add(b.min);
                framing.add(b.max);
            }
        }
    }
    if first.meshes.is_empty() {
        log.say(&format!(
            "warning: {}: the scene has no meshes; the image will be empty",
            job.shown
        ));
    }
    let mut opts = base.clone();
    let camera_from_file = opts.camera.look_at.is_none() && !opts.camera.auto_frame;
    if let (None, true, Some(r)) = (
        a.size,
        camera_from_file,
        first.camera_aspect(opts.camera.index.unwrap_or(0)),
    ) {
        // No --size: 800 pixels wide at the scene camera's aspect ratio.
        if r.is_finite() && (0.05..=20.0).contains(&r) {
            opts.height = ((opts.width as f32 / r).round() as u32).clamp(1, options::MAX_SIZE);
        }
    }
    options::check_ssaa(opts.ssaa, opts.width, opts.height)?;
    if log.verbose {
        for (i, c) in first.cameras.iter().enumerate() {
            log.detail(&format!("{}: camera {i}: {}", job.shown, c.label));
        }
    }
    let mut plan = render::prepare(&first, &opts, &framing)?;
    for w in &plan.warnings {
        log.say(w);
    }
    log.detail(&format!("{}: {}", job.shown, plan.camera_description));
    log.detail(&format!(
        "{}: lights: {}",
        job.shown,
        plan.lights
            .iter()
            .map(|l| l.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    ));
    let n = frames.len() as u32;
    let mut written = Vec::new();
    for (i, &(spin, t)) in frames.iter().enumerate() {
        if i > 0 && anim.is_some() {
            plan = render::prepare(&pose_at(t)?, &opts, &framing)?;
        }
        let img = render::draw(&plan, &opts, spin)?;
        let target = match (&job.out, a.turntable) {
            (Target::File(p, f), Some(_)) => Target::File(output::frame_path(p, i as u32, n), *f),
            (t, _) => t.clone(),
        };
        output::write(&img, &target)?;
        if let Target::File(p, _) = &target {
            written.push(p.display().to_string());
        }
        log.bar.inc(1);
    }
    let size = format!("{}x{}", opts.width, opts.height);
    match written.len() {
        0 => log.detail(&format!("{}: wrote PNG to stdout ({size})", job.shown)),
        1 => log.say(&format!("wrote {} ({size})", written[0])),
        k => log.say(&format!(
            "wrote {} .. {} ({k} frames, {size})",
            written[0],
            written[k - 1]
        )),
    }
    log.detail(&format!(
        "{}: {:.1} ms{}",
        job.shown,
        t0.elapsed().as_secs_f64() * 1e3,
        if opts.ssaa > 1 {
            format!(" (--ssaa {})", opts.ssaa)
        } else {
            String::new()
        }
    ));
    Ok(())
}

fn run(a: RenderArgs) -> i32 {
    let jobs = plan_jobs(&a);
    let opts = build_options(&a);
    let frames_each = a.turntable.unwrap_or(1) as u64;
    let total = frames_each * jobs.len() as u64;
    let bar = if a.quiet || total < 2 {
        indicatif::ProgressBar::hidden()
    } else {
        let b = indicatif::ProgressBar::new(total);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{bar:40} {pos}/{len} images, {elapsed} ({eta} left)",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    };
    let log = Log {
        bar,
        quiet: a.quiet,
        verbose: a.verbose,
    };
    let mut code = 0;
    for job in &jobs {
        let start = log.bar.position();
        if let Err(e) = run_job(job, &a, &opts, &log) {
            // With several inputs, name the one that failed (load errors already do).
            let msg = match &job.scene {
                Some(p) if jobs.len() > 1 && !e.message.contains(&p.display().to_string()) => {
                    format!("{}: {}", job.shown, e.message)
                }
                _ => e.message.clone(),
            };
            log.error(&msg);
            code = code.max(e.code);
            // Skip the failed input's remaining frames on the bar.
            log.bar.set_position(start + frames_each);
        }
    }
    log.bar.finish_and_clear();
    code
}

/// The render subcommand's usage line ("Usage: fixedgl render [OPTIONS] [SCENES]...").
fn render_usage() -> String {
    let mut cmd = Cli::command();
    cmd.build();
    cmd.find_subcommand_mut("render")
        .map(|s| s.render_usage().to_string())
        .unwrap_or_default()
}

fn main() {
    // Usage errors: clap's message, a usage line (clap leaves it out of invalid-value
    // errors) and exit status 2.
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) if !e.use_stderr() => e.exit(),
        Err(e) => {
            let text = e.render().to_string();
            let text = if text.contains("Usage:") {
                text
            } else {
                text.replacen(
                    "\n\nFor more information",
                    &format!("\n\n{}\n\nFor more information", render_usage()),
                    1,
                )
            };
            eprint!("{text}");
            std::process::exit(2);
        }
    };
    let args = match cli.command {
        Some(Command::Render(a)) => a,
        None => RenderArgs::default(),
    };
    // Library code reports errors as values; a panic would be a bug, so it too becomes a
    // one-line message and exit status 1.
    std::panic::set_hook(Box::new(|_| {}));
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run(args)));
    let code = match r {
        Ok(c) => c,
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            eprintln!(
                "error: internal error: {}",
                msg.lines().next().unwrap_or("")
            );
            1
        }
    };
    std::process::exit(code);
}
