//! The `fixedgl` command: `fixedgl render [SCENE] [-o OUT.png] [options]`.

use clap::{Args, Parser, Subcommand};
use fixedgl::options::{self, RenderOptions};
use fixedgl::{err, light, render, scene, Result};
use std::path::{Path, PathBuf};

/// fixedgl: the OpenGL 1.x fixed-function pipeline in software. Renders glTF 2.0 scenes
/// with GL lights and materials into PNG files.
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
    /// Render a glTF scene (or the built-in default scene) to a PNG.
    Render(RenderArgs),
}

#[derive(Args, Default)]
#[command(after_help = "\
Examples:
  fixedgl render                               the built-in scene -> fixedgl.png
  fixedgl render helmet.glb -o helmet.png --size 1024x1024
  fixedgl render model.gltf --shade flat --light '0,5,5,1;color=1,0.9,0.8;att=1,0,0.05'
  fixedgl render model.gltf --turntable 36 -o spin.png   writes spin_000.png ... spin_035.png

The glTF -> GL mapping (materials, KHR_lights_punctual, cameras) is in docs/gltf-mapping.md.")]
struct RenderArgs {
    /// The scene, .gltf or .glb (default: the built-in scene: seven lights, six materials).
    scene: Option<PathBuf>,

    /// Output PNG [default: fixedgl.png]. With --turntable, frames are OUT_000.png, OUT_001.png, ...
    /// Example: -o render.png
    #[arg(short, long, value_name = "OUT.png")]
    output: Option<PathBuf>,

    /// Shading: flat (GL_FLAT; meshes without normals get face normals), smooth (GL_SMOOTH,
    /// Gouraud; missing normals are averaged from the adjacent faces) or phong (per-pixel,
    /// GL_PHONG_WIN). Example: --shade flat [default: smooth]
    #[arg(long, value_name = "MODE")]
    shade: Option<String>,

    /// Image size in pixels. Example: --size 1920x1080 [default: 800x600, or 800 wide at the
    /// aspect ratio of the scene's camera]
    #[arg(long, value_name = "WxH")]
    size: Option<String>,

    /// Add a light, or override the scene's light N with 'N@...'. Position x,y,z[,w] in world
    /// coordinates (w=0 directional, default 1), then ';key=value' pairs: color, diffuse,
    /// specular, ambient (r,g,b[,a]), att=kc,kl,kq, spot=dx,dy,dz, exponent=E (0-128),
    /// cutoff=C (0-90, spot default 45), and 'eye' for eye coordinates. Repeatable; GL keeps 8.
    /// Example: --light '-2,2,2,1;color=1,1,1;spot=0.55,-0.62,-0.66;exponent=107;cutoff=12'
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    light: Vec<String>,

    /// Global ambient light, GL_LIGHT_MODEL_AMBIENT (r,g,b[,a] or one grey value;
    /// GL's default is 0.2). Example: --ambient 0.05,0.05,0.1
    #[arg(long, value_name = "RGB")]
    ambient: Option<String>,

    /// Camera: eye, target and optional up (default 0,1,0), replacing the scene's camera (40°
    /// vertical field of view). Example: --camera 0,2,6,0,0,0,0,1,0
    #[arg(long, value_name = "EYE,TARGET[,UP]", allow_hyphen_values = true)]
    camera: Option<String>,

    /// Background (glClearColor), r,g,b[,a] in 0-1. Example: --background 1,1,1
    #[arg(long, value_name = "RGB")]
    background: Option<String>,

    /// Write N frames orbiting the camera once around the vertical axis through the scene's
    /// centre (scene lights stay with the scene). Example: --turntable 24
    #[arg(long, value_name = "N")]
    turntable: Option<u32>,

    /// Two-sided lighting (GL_LIGHT_MODEL_TWO_SIDE): back faces lit with flipped normals.
    /// Example: fixedgl render open_box.glb --two-side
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
}

fn build_options(a: &RenderArgs) -> Result<RenderOptions> {
    let mut o = RenderOptions::default();
    if let Some(s) = &a.shade {
        o.shade = options::parse_shade(s)?;
    }
    if let Some(s) = &a.size {
        (o.width, o.height) = options::parse_size(s)?;
    }
    for (i, l) in a.light.iter().enumerate() {
        o.lights.push(light::parse_light_spec(l, i)?);
    }
    if let Some(s) = &a.ambient {
        o.ambient = Some(options::parse_color(s, "--ambient")?);
    }
    if let Some(s) = &a.camera {
        o.camera = Some(options::parse_camera(s)?);
    }
    if let Some(s) = &a.background {
        o.background = options::parse_color(s, "--background")?;
    }
    o.two_side = a.two_side;
    o.local_viewer = a.local_viewer;
    o.separate_specular = a.separate_specular;
    Ok(o)
}

/// Writes the image to a temporary file beside `path`, then renames it, so that a failure
/// leaves no partial PNG.
fn save_atomically(img: &image::RgbaImage, path: &Path) -> Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| err!("{}: not a file name", path.display()))?;
    let tmp = path.with_file_name(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let res = img
        .save_with_format(&tmp, image::ImageFormat::Png)
        .map_err(|e| err!("cannot write {}: {e}", path.display()))
        .and_then(|_| {
            std::fs::rename(&tmp, path).map_err(|e| err!("cannot write {}: {e}", path.display()))
        });
    if res.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    res
}

fn frame_path(out: &Path, i: u32, n: u32) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "frame".into());
    let digits = (n.max(2) - 1).to_string().len().max(3);
    out.with_file_name(format!("{stem}_{i:0digits$}.png"))
}

fn run_render(a: RenderArgs) -> Result<()> {
    let mut opts = build_options(&a)?;
    let scene = match &a.scene {
        Some(p) => scene::load_path(p)?,
        None => scene::load_bytes(fixedgl::DEFAULT_SCENE, None)
            .map_err(|e| err!("built-in scene: {e}"))?,
    };
    if scene.meshes.is_empty() {
        eprintln!("warning: the scene has no meshes; the image will be empty");
    }
    if let (None, None, Some(r)) = (&a.size, &opts.camera, scene.camera_aspect) {
        // No --size: 800 pixels wide at the scene camera's aspect ratio.
        if r.is_finite() && (0.05..=20.0).contains(&r) {
            opts.height = ((opts.width as f32 / r).round() as u32).clamp(1, options::MAX_SIZE);
        }
    }
    let plan = render::prepare(&scene, &opts)?;
    if let Some(w) = &plan.warning {
        eprintln!("{w}");
    }
    let out = a
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from("fixedgl.png"));
    match a.turntable {
        None => {
            let img = render::draw(&plan, &opts, 0.0)?;
            save_atomically(&img, &out)?;
            eprintln!("wrote {} ({}x{})", out.display(), opts.width, opts.height);
        }
        Some(0) => return Err(err!("--turntable 0: need at least one frame")),
        Some(n) => {
            let bar = indicatif::ProgressBar::new(n as u64);
            bar.set_style(
                indicatif::ProgressStyle::with_template(
                    "{bar:40} {pos}/{len} frames, {elapsed} ({eta} left)",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            for i in 0..n {
                let angle = std::f32::consts::TAU * i as f32 / n as f32;
                let img = render::draw(&plan, &opts, angle)?;
                save_atomically(&img, &frame_path(&out, i, n))?;
                bar.inc(1);
            }
            bar.finish();
            eprintln!(
                "wrote {} .. {}",
                frame_path(&out, 0, n).display(),
                frame_path(&out, n - 1, n).display()
            );
        }
    }
    Ok(())
}

fn main() {
    // Usage errors: clap's first line only, exit code 1 like every other bad input.
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) if !e.use_stderr() => e.exit(),
        Err(e) => {
            let text = e.render().to_string();
            eprintln!("{}", text.lines().next().unwrap_or("error: bad arguments"));
            std::process::exit(1);
        }
    };
    let args = match cli.command {
        Some(Command::Render(a)) => a,
        None => RenderArgs::default(),
    };
    // Library code reports errors as values; a panic would be a bug, so it too becomes a
    // one-line message and exit code 1.
    std::panic::set_hook(Box::new(|_| {}));
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run_render(args)));
    let code = match r {
        Ok(Ok(())) => 0,
        Ok(Err(e)) => {
            eprintln!("error: {e}");
            1
        }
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
