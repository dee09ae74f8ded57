//! Differential test of raster::texture against the reference model of llvmpipe's sampling
//! (tests/texture_model/ref_sample.c, verified bit-exact against Mesa 22.3.6 llvmpipe on
//! 4.7 M pixels; docs/mesa-findings.md "Texture sampling"). Random textures, samplers and quads
//! in the modes the model was validated in are fed to the C model (built with `cc`, run as a
//! child process) and to the Rust port; every output float must be bit-identical.
//!
//! The C side converts the uploads and builds the sampler itself (driver.c), so the port's
//! upload conversions and `Sampler::from_gl` are compared as well.

use raster::texture::{
    choose_format, GlSamplerParams, Image, Sampler, Source, Target, Texture, Unit,
};
use std::io::{BufReader, BufWriter, Read, Write};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::Arc;

// GL enums used by the generator.
const GL_REPEAT: u32 = 0x2901;
const GL_CLAMP: u32 = 0x2900;
const GL_CLAMP_TO_EDGE: u32 = 0x812F;
const GL_CLAMP_TO_BORDER: u32 = 0x812D;
const GL_MIRRORED_REPEAT: u32 = 0x8370;
const WRAPS: [u32; 5] = [
    GL_REPEAT,
    GL_CLAMP,
    GL_CLAMP_TO_EDGE,
    GL_CLAMP_TO_BORDER,
    GL_MIRRORED_REPEAT,
];
const GL_NEAREST: u32 = 0x2600;
const GL_LINEAR: u32 = 0x2601;
const MIN_FILTERS: [u32; 6] = [GL_NEAREST, GL_LINEAR, 0x2700, 0x2701, 0x2702, 0x2703];
const GL_RGB: u32 = 0x1907;
const GL_RGBA: u32 = 0x1908;
const GL_UNSIGNED_BYTE: u32 = 0x1401;
const GL_UNSIGNED_SHORT_5_6_5: u32 = 0x8363;
const GL_DEPTH_COMPONENT: u32 = 0x1902;
const GL_FLOAT: u32 = 0x1406;
const GL_LUMINANCE: u32 = 0x1909;
const GL_INTENSITY: u32 = 0x8049;
const GL_ALPHA: u32 = 0x1906;
const GL_COMPARE_R_TO_TEXTURE: u32 = 0x884E;
/// Pseudo internal format of the driver: unsized GL_RGB uploaded as UNSIGNED_SHORT_5_6_5.
const RGB_565: u32 = 0x1_1907;

/// The colour internal formats of val_tex.c mode 5 (8-bit RGBA uploads).
const COLOUR_FORMATS: [u32; 32] = [
    0x8058, 0x1908, 0x8051, 0x1907, 0x1906, 0x803B, 0x803D, 0x803E, 0x1909, 0x803F, 0x8041, 0x8042,
    0x190A, 0x8043, 0x8044, 0x8046, 0x8048, 0x8049, 0x804A, 0x804D, 0x2A10, 0x804F, 0x8050, 0x8052,
    0x8053, 0x8054, 0x8055, 0x8056, 0x8057, 0x8059, 0x805A, 0x805B,
];
const DEPTH_FORMATS: [u32; 4] = [0x81A5, 0x81A6, 0x81A7, 0x1902];
const SIZES: [u32; 14] = [1, 2, 3, 4, 5, 7, 8, 12, 13, 16, 17, 31, 32, 64];

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 16) as u32
    }
    fn below(&mut self, n: u32) -> u32 {
        self.next() % n
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 8) as f32 / 16_777_216.0
    }
    fn range(&mut self, a: f32, b: f32) -> f32 {
        a + (b - a) * self.unit()
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len() as u32) as usize]
    }
}

enum Upload {
    Rgba8(Vec<[u8; 4]>),
    Raw(Vec<[u32; 4]>),
    Depth(Vec<f32>),
}

/// A quad's (s, t, r, q) per pixel and, if any, its x ^ 2 partner's.
type Quad = ([[f32; 4]; 4], Option<[[f32; 4]; 4]>);

struct Case {
    target: Target,
    internal: u32,
    size0: [u32; 3],
    first: u32,
    last: u32,
    /// images[level][face]: size and data
    images: Vec<Vec<([u32; 3], Upload)>>,
    gl: GlSamplerParams,
    quads: Vec<Quad>,
}

fn ilog2(v: u32) -> u32 {
    31 - v.max(1).leading_zeros()
}

/// One random case in validation mode `mode` (the modes of val_tex.c, plus 12: RGB 5_6_5).
fn gen_case(rng: &mut Rng, mode: u32, nquads: usize) -> Case {
    let depthmode = mode == 9 || mode == 10;
    let target = match mode {
        6 | 10 => Target::D1,
        7 => Target::D3,
        8 => Target::Cube,
        _ => Target::D2,
    };
    let (mut tw, mut th, mut td) = (rng.pick(&SIZES), rng.pick(&SIZES), 1);
    match target {
        Target::D1 => th = 1,
        Target::D3 => {
            tw = SIZES[rng.below(10) as usize];
            th = SIZES[rng.below(10) as usize];
            td = SIZES[rng.below(10) as usize];
        }
        Target::Cube => {
            tw = SIZES[rng.below(13) as usize];
            th = tw;
        }
        Target::D2 => {}
    }
    if mode == 11 {
        tw = rng.pick(&[17, 9, 5, 33]);
        th = rng.pick(&[17, 9, 5, 33]);
    }
    let mip = match mode {
        3 => false,
        4 | 11 => true,
        _ => rng.below(2) == 1,
    };
    let nlev = if mip {
        ilog2(tw.max(th).max(td)) + 1
    } else {
        1
    };
    let internal = if depthmode {
        rng.pick(&DEPTH_FORMATS)
    } else if mode == 5 {
        rng.pick(&COLOUR_FORMATS)
    } else if mode == 12 {
        RGB_565
    } else {
        0x8058
    };
    let pattern = rng.below(3);
    let mut images = Vec::new();
    for l in 0..nlev {
        let sz = [(tw >> l).max(1), (th >> l).max(1), (td >> l).max(1)];
        let n = (sz[0] * sz[1] * sz[2]) as usize;
        let mut faces = Vec::new();
        for _ in 0..target.faces() {
            let up = if depthmode {
                Upload::Depth(
                    (0..n)
                        .map(|_| {
                            if rng.below(8) == 0 {
                                rng.below(5) as f32 * 0.25
                            } else {
                                rng.range(-0.1, 1.1)
                            }
                        })
                        .collect(),
                )
            } else if internal == RGB_565 {
                Upload::Raw(
                    (0..n)
                        .map(|_| [rng.below(32), rng.below(64), rng.below(32), 0])
                        .collect(),
                )
            } else {
                Upload::Rgba8(
                    (0..n)
                        .map(|_| {
                            let mut t = [0u8; 4];
                            for (c, v) in t.iter_mut().enumerate() {
                                let mut x = rng.below(256) as u8;
                                if pattern == 1 {
                                    x = if x & 1 == 1 { 255 } else { 0 };
                                }
                                if pattern == 2 && c == 3 {
                                    x = 255;
                                }
                                *v = x;
                            }
                            t
                        })
                        .collect(),
                )
            };
            faces.push((sz, up));
        }
        images.push(faces);
    }

    // sampler
    let (mut ws, mut wt);
    let mut wr = rng.pick(&WRAPS);
    match mode {
        1 => {
            ws = rng.pick(&[GL_REPEAT, GL_CLAMP_TO_EDGE]);
            wt = rng.pick(&[GL_REPEAT, GL_CLAMP_TO_EDGE]);
            wr = rng.pick(&[GL_REPEAT, GL_CLAMP_TO_EDGE]);
        }
        2 => {
            ws = rng.pick(&WRAPS);
            wt = rng.pick(&[
                GL_CLAMP,
                GL_MIRRORED_REPEAT,
                GL_CLAMP_TO_BORDER,
                GL_MIRRORED_REPEAT,
            ]);
        }
        _ => {
            ws = rng.pick(&WRAPS);
            wt = rng.pick(&WRAPS);
        }
    }
    if mode == 11 {
        ws = GL_REPEAT;
        wt = rng.pick(&[GL_REPEAT, GL_MIRRORED_REPEAT]);
    }
    let min_filter = if mip {
        rng.pick(&MIN_FILTERS)
    } else {
        rng.pick(&MIN_FILTERS[..2])
    };
    let mag_filter = rng.pick(&[GL_NEAREST, GL_LINEAR]);
    let mut border = [0f32; 4];
    let zero_border = rng.below(8) == 0;
    for b in border.iter_mut() {
        *b = if zero_border {
            0.0
        } else if rng.below(4) == 0 {
            rng.range(-0.5, 1.5)
        } else {
            rng.unit()
        };
    }
    let (mut base, mut maxl) = (0u32, 1000u32);
    let (mut min_lod, mut max_lod, mut obj_bias, mut unit_bias) =
        (-1000.0f32, 1000.0f32, 0.0f32, 0.0f32);
    if mip && (rng.below(2) == 1 || mode == 11) {
        base = rng.below(nlev);
        if mode == 11 {
            base = 1 + rng.below(2);
        }
        maxl = base + rng.below(nlev - base);
        if rng.below(3) == 0 {
            maxl = 1000;
        }
    }
    if rng.below(3) == 0 {
        min_lod = rng.range(-2.0, 3.0);
        max_lod = min_lod + rng.range(0.0, 4.0);
        if rng.below(4) == 0 {
            max_lod = min_lod;
        }
        if rng.below(6) == 0 {
            min_lod = (rng.below(5) as f32) * 0.5;
            max_lod = min_lod + rng.below(4) as f32;
        }
    }
    if rng.below(3) == 0 {
        obj_bias = if rng.below(2) == 1 {
            rng.range(-3.0, 3.0)
        } else {
            (rng.below(7) as f32 - 3.0) * 0.5
        };
    }
    if rng.below(3) == 0 {
        unit_bias = if rng.below(2) == 1 {
            rng.range(-3.0, 3.0)
        } else {
            (rng.below(7) as f32 - 3.0) * 0.5
        };
    }
    if rng.below(40) == 0 {
        obj_bias = rng.range(-40.0, 40.0);
    }
    let gl = GlSamplerParams {
        wrap_s: ws,
        wrap_t: wt,
        wrap_r: wr,
        min_filter,
        mag_filter,
        min_lod,
        max_lod,
        lod_bias: obj_bias,
        unit_lod_bias: unit_bias,
        border_color: border,
        compare_mode: if depthmode && rng.below(4) != 0 {
            GL_COMPARE_R_TO_TEXTURE
        } else {
            0
        },
        compare_func: 0x0200 + rng.below(8),
        depth_texture_mode: rng.pick(&[GL_LUMINANCE, GL_INTENSITY, GL_ALPHA]),
    };

    // resource size and view levels (FINDINGS §8: mode 11 allocates from the level-1 image)
    let mut size0 = [tw, th, td];
    if mode == 11 && base > 0 {
        let (w1, h1) = ((tw >> 1).max(1), (th >> 1).max(1));
        if w1 > 1 && h1 > 1 {
            size0 = [w1 << 1, h1 << 1, 1];
        }
    }
    let bw = (tw >> base).max(1);
    let bh = (th >> base).max(1);
    let bd = (td >> base).max(1);
    let ml = base + ilog2(bw.max(bh).max(bd));
    let last = if mip { maxl.min(ml) } else { base };

    // quads
    let quads = gen_quads(rng, target, [tw, th, td], depthmode, nquads);
    Case {
        target,
        internal,
        size0,
        first: base,
        last,
        images,
        gl,
        quads,
    }
}

/// Quads of one "primitive": per coordinate a numerator plane and a shared 1/w plane,
/// evaluated as llvmpipe's interpolation does (fma then a multiply by 1/w).
fn gen_quads(
    rng: &mut Rng,
    target: Target,
    size: [u32; 3],
    depthmode: bool,
    n: usize,
) -> Vec<Quad> {
    let gen = rng.below(5);
    let persp = rng.below(2) == 1 && gen != 1 && gen != 3;
    let proj = rng.below(3) == 0;
    // den(x, y) = 1/w plane
    let d0 = if persp { rng.range(0.4, 2.5) } else { 1.0 };
    let (ddx, ddy) = if persp {
        (rng.range(-0.012, 0.012), rng.range(-0.012, 0.012))
    } else {
        (0.0, 0.0)
    };
    let mut planes = [[0f32; 3]; 4];
    let scale_exp = rng.range(-4.5, 4.5);
    let qv = if proj { rng.range(0.4, 2.5) } else { 1.0 };
    for (k, pl) in planes.iter_mut().enumerate().take(3) {
        let len = size[k.min(2)].max(1) as f32;
        let g = 2f32.powf(scale_exp + rng.range(-0.7, 0.7)) / len;
        let ang = rng.range(0.0, std::f32::consts::TAU);
        let mut c0 = rng.range(-2.0, 2.0);
        if gen == 2 {
            c0 = rng.range(-300.0, 300.0);
        }
        *pl = [
            c0 * qv * d0,
            g * ang.cos() * qv * d0,
            g * ang.sin() * qv * d0,
        ];
    }
    planes[3] = [qv * d0, qv * ddx, qv * ddy];
    if proj && rng.below(2) == 1 {
        planes[3][1] += rng.range(-0.01, 0.01);
    }
    // exact ties: window-aligned texcoords with power-of-two texel/pixel ratios
    let tie = gen == 1 || gen == 3;
    let ss = 2f32.powi(rng.below(7) as i32 - 3) / size[0] as f32;
    let st = if rng.below(2) == 1 {
        ss * size[0] as f32 / size[1] as f32
    } else {
        2f32.powi(rng.below(7) as i32 - 3) / size[1] as f32
    };
    let (ox, oy) = (
        rng.below(9) as f32 * 0.25 - 1.0,
        rng.below(9) as f32 * 0.25 - 1.0,
    );
    let q_tie = if proj { 2.0 } else { 1.0 };
    // cube: a direction plus small planes; ties |s| = |t| and |r| = |s|
    let dir = [
        rng.range(-1.0, 1.0),
        rng.range(-1.0, 1.0),
        rng.range(-1.0, 1.0),
    ];
    let kc = if rng.below(2) == 1 {
        rng.range(0.002, 0.02)
    } else {
        rng.range(0.02, 0.1)
    };
    let cubetie = if rng.below(2) == 1 {
        0
    } else {
        1 + rng.below(3)
    };
    let cube_pl: Vec<[f32; 2]> = (0..3)
        .map(|_| [rng.range(-kc, kc), rng.range(-kc, kc)])
        .collect();
    // depth reference plane
    let ref0 = rng.range(-0.2, 1.2);
    let (refx, refy) = (rng.range(-0.02, 0.02), rng.range(-0.02, 0.02));

    let eval = |x: f32, y: f32| -> [f32; 4] {
        if target == Target::Cube {
            let mut v = [0f32; 3];
            for i in 0..3 {
                v[i] = dir[i] + cube_pl[i][0] * x + cube_pl[i][1] * y;
            }
            match cubetie {
                1 => v[1] = v[0],
                2 => {
                    v[1] = -v[0];
                    v[2] *= 0.5;
                }
                3 => v[2] = v[0],
                _ => {}
            }
            let q = if proj { 1.5f32 } else { 1.0 };
            return [v[0] * q, v[1] * q, v[2] * q, q];
        }
        let mut out = [0f32; 4];
        if tie {
            let (xs, ys) = if gen == 3 { (x + y, y - x) } else { (x, y) };
            out[0] = (xs + 0.5 + ox) * ss * q_tie;
            out[1] = (ys + 0.5 + oy) * st * q_tie;
            out[2] = (ys + 0.5) * st * q_tie;
            out[3] = q_tie;
        } else {
            let den = (ddy * y + (ddx * x + d0)).max(0.05);
            let oow = 1.0 / den;
            for k in 0..4 {
                out[k] = planes[k][2].mul_add(y, planes[k][1].mul_add(x, planes[k][0])) * oow;
            }
        }
        if depthmode {
            let r = ref0 + refx * x + refy * y;
            let i = if target == Target::D1 { 1 } else { 2 };
            out[i] = r * out[3];
        }
        out
    };
    (0..n)
        .map(|_| {
            let qx = (rng.below(32) * 2) as f32;
            let qy = (rng.below(32) * 2) as f32;
            let mut own = [[0f32; 4]; 4];
            let mut part = [[0f32; 4]; 4];
            let px = (qx as u32 ^ 2) as f32;
            for p in 0..4 {
                let (dx, dy) = ((p & 1) as f32, (p >> 1) as f32);
                own[p] = eval(qx + dx, qy + dy);
                part[p] = eval(px + dx, qy + dy);
            }
            (own, if rng.below(10) == 0 { None } else { Some(part) })
        })
        .collect()
}

fn build_driver() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/texture_model");
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("texture_model_driver");
    let st = Command::new("cc")
        .args(["-O1", "-ffp-contract=off", "-fwrapv", "-o"])
        .arg(&out)
        .arg(dir.join("driver.c"))
        .arg(dir.join("ref_sample.c"))
        .arg("-lm")
        .status()
        .expect("the differential test needs a C compiler `cc` on PATH (it is never skipped)");
    assert!(st.success(), "building the reference model with cc failed");
    out
}

struct Driver {
    child: Child,
    tx: BufWriter<std::process::ChildStdin>,
    rx: BufReader<std::process::ChildStdout>,
}

impl Driver {
    fn start(path: &PathBuf) -> Driver {
        let mut child = Command::new(path)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .expect("start the reference model driver");
        let tx = BufWriter::with_capacity(1 << 20, child.stdin.take().unwrap());
        let rx = BufReader::with_capacity(1 << 20, child.stdout.take().unwrap());
        Driver { child, tx, rx }
    }

    fn u32(&mut self, v: u32) {
        self.tx.write_all(&v.to_le_bytes()).unwrap();
    }
    fn f32(&mut self, v: f32) {
        self.u32(v.to_bits());
    }

    /// Sends a case; returns (uses_aos, outputs) from the model.
    fn run(&mut self, c: &Case) -> (bool, Vec<[[f32; 4]; 4]>) {
        self.u32(0x5445_5843);
        self.u32(match c.target {
            Target::D1 => 1,
            Target::D2 => 2,
            Target::D3 => 3,
            Target::Cube => 4,
        });
        self.u32(c.internal);
        self.u32(match &c.images[0][0].1 {
            Upload::Rgba8(_) => 0,
            Upload::Raw(_) => 1,
            Upload::Depth(_) => 2,
        });
        for v in c.size0 {
            self.u32(v);
        }
        self.u32(c.first);
        self.u32(c.last);
        self.u32(c.images.len() as u32);
        self.u32(c.target.faces() as u32);
        for level in &c.images {
            for (sz, up) in level {
                for v in sz {
                    self.u32(*v);
                }
                match up {
                    Upload::Rgba8(t) => {
                        for px in t {
                            self.tx.write_all(px).unwrap();
                        }
                    }
                    Upload::Raw(t) => {
                        for px in t {
                            for v in px {
                                self.u32(*v);
                            }
                        }
                    }
                    Upload::Depth(t) => {
                        for v in t {
                            self.f32(*v);
                        }
                    }
                }
            }
        }
        let g = c.gl;
        for v in [g.wrap_s, g.wrap_t, g.wrap_r, g.min_filter, g.mag_filter] {
            self.u32(v);
        }
        for v in [g.min_lod, g.max_lod, g.lod_bias, g.unit_lod_bias] {
            self.f32(v);
        }
        for v in g.border_color {
            self.f32(v);
        }
        for v in [g.compare_mode, g.compare_func, g.depth_texture_mode] {
            self.u32(v);
        }
        self.u32(c.quads.len() as u32);
        for (tc, partner) in &c.quads {
            for v in tc.iter().flatten() {
                self.f32(*v);
            }
            self.u32(partner.is_some() as u32);
            for v in partner.unwrap_or_default().iter().flatten() {
                self.f32(*v);
            }
        }
        self.tx.flush().unwrap();
        let mut b4 = [0u8; 4];
        self.rx.read_exact(&mut b4).unwrap();
        let aos = u32::from_le_bytes(b4) != 0;
        let mut out = Vec::with_capacity(c.quads.len());
        let mut buf = [0u8; 64];
        for _ in 0..c.quads.len() {
            self.rx.read_exact(&mut buf).unwrap();
            let mut q = [[0f32; 4]; 4];
            for (i, v) in q.iter_mut().flatten().enumerate() {
                *v = f32::from_le_bytes(buf[i * 4..i * 4 + 4].try_into().unwrap());
            }
            out.push(q);
        }
        (aos, out)
    }

    fn finish(mut self) {
        self.u32(0);
        self.tx.flush().unwrap();
        drop(self.tx);
        let st = self.child.wait().unwrap();
        assert!(st.success(), "reference model driver failed");
    }
}

/// The Rust side of a case.
fn rust_texture(c: &Case) -> (Texture, Sampler) {
    let format = match (c.internal, &c.images[0][0].1) {
        (RGB_565, _) => choose_format(GL_RGB, GL_RGB, GL_UNSIGNED_SHORT_5_6_5),
        (_, Upload::Depth(_)) => choose_format(c.internal, GL_DEPTH_COMPONENT, GL_FLOAT),
        _ => choose_format(c.internal, GL_RGBA, GL_UNSIGNED_BYTE),
    }
    .expect("format");
    let images: Vec<Vec<Arc<Image>>> = c
        .images
        .iter()
        .map(|faces| {
            faces
                .iter()
                .map(|(sz, up)| {
                    Arc::new(Image::new(
                        format,
                        *sz,
                        match up {
                            Upload::Rgba8(t) => Source::Rgba8(t),
                            Upload::Raw(t) => Source::Raw(t),
                            Upload::Depth(t) => Source::DepthF32(t),
                        },
                    ))
                })
                .collect()
        })
        .collect();
    let tex = Texture::new(c.target, c.size0, c.first, c.last, |l, f| {
        images.get(l as usize).map(|v| v[f].clone())
    })
    .expect("texture");
    let s = Sampler::from_gl(&c.gl, format);
    (tex, s)
}

fn run_mode(
    driver: &mut Driver,
    mode: u32,
    seed: u64,
    cases: usize,
    nquads: usize,
) -> (usize, usize) {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let mut bad_quads = 0;
    let mut total = 0;
    for i in 0..cases {
        let c = gen_case(&mut rng, mode, nquads);
        let (aos_c, want) = driver.run(&c);
        let (tex, s) = rust_texture(&c);
        let unit = Unit::new(&tex, &s);
        let reference = Unit::reference(&tex, &s);
        assert_eq!(
            unit.uses_aos(),
            aos_c,
            "mode {mode} case {i}: uses_aos differs (format {:?}, sampler {s:?})",
            tex.format()
        );
        for (k, ((tc, partner), w)) in c.quads.iter().zip(&want).enumerate() {
            let got = unit.sample_quad(tc, partner.as_ref());
            let got_ref = reference.sample_quad(tc, partner.as_ref());
            total += 1;
            let bits =
                |q: &[[f32; 4]; 4]| q.iter().flatten().map(|v| v.to_bits()).collect::<Vec<_>>();
            let same = bits(&got) == bits(w) && bits(&got_ref) == bits(w);
            if !same {
                bad_quads += 1;
                if bad_quads <= 5 {
                    eprintln!(
                        "mode {mode} case {i} quad {k}: {:?} {:?} format {:?} size0 {:?} levels {}..{} aos {}\n  sampler {s:?}\n  tc {tc:?}\n  partner {partner:?}\n  model {w:?}\n  port  {got:?}\n  port (reference form) {got_ref:?}",
                        c.target, c.internal, tex.format(), c.size0, c.first, c.last, aos_c
                    );
                }
            }
        }
    }
    (bad_quads, total)
}

#[test]
fn sampling_matches_reference_model() {
    let path = build_driver();
    let mut driver = Driver::start(&path);
    let scale: usize = std::env::var("TEXTURE_DIFF_SCALE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1);
    let mut all_bad = 0;
    let mut all = 0;
    // (mode, cases, quads per case): about 1.2 M quads
    let plan: [(u32, usize, usize); 13] = [
        (0, 500, 200),
        (1, 400, 200),
        (2, 400, 200),
        (3, 400, 200),
        (4, 500, 200),
        (5, 800, 200),
        (6, 400, 200),
        (7, 400, 150),
        (8, 500, 200),
        (9, 400, 200),
        (10, 300, 200),
        (11, 300, 200),
        (12, 200, 200),
    ];
    for (mode, cases, nq) in plan {
        let (bad, total) = run_mode(&mut driver, mode, 1000 + mode as u64, cases * scale, nq);
        eprintln!("mode {mode:2}: {bad} of {total} quads differ");
        all_bad += bad;
        all += total;
    }
    driver.finish();
    eprintln!("total: {all_bad} of {all} quads differ");
    assert!(all >= 1_000_000 || scale == 0);
    assert_eq!(
        all_bad, 0,
        "{all_bad} of {all} quads differ from the reference model"
    );
}
