//! Differential test of `raster::fragment::{texenv, fog}` against the C reference models
//! `tests/texenv_model/ref_texenv.c` and `ref_fog.c` (verified bit-exact against Mesa 22.3.6
//! llvmpipe: docs/mesa-findings.md, "Texture environment and colour sum" and "Fog"). The
//! models are built with the system C compiler (`$CC`, default `cc`); without one the test
//! fails, it never skips. Every output is compared as an f32 bit pattern.

use raster::fragment::fog::{
    exp2, eye_mad, fog_params, vertex_fog_coord, Fog, FogCoordSource, FogMode,
};
use raster::fragment::texenv::*;
use std::io::{BufReader, BufWriter, Read, Write};
use std::path::PathBuf;
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::sync::OnceLock;

// ---------------------------------------------------------------- the C driver

fn driver_path() -> &'static PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/texenv_model/driver.c");
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
        std::fs::create_dir_all(&dir).unwrap();
        let exe = dir.join(format!("texenv_model_driver_{}", std::process::id()));
        let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
        let out = Command::new(&cc)
            .args(["-O1", "-ffp-contract=off", "-w", "-o"])
            .arg(&exe)
            .arg(&src)
            .arg("-lm")
            .output()
            .unwrap_or_else(|e| {
                panic!(
                    "this test needs a C compiler to build the reference model: running `{cc}` \
                     failed ({e}); install one or set CC"
                )
            });
        assert!(
            out.status.success(),
            "building {} with `{cc}` failed:\n{}",
            src.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        exe
    })
}

struct Driver {
    child: Child,
    tx: BufWriter<ChildStdin>,
    rx: BufReader<ChildStdout>,
}

impl Driver {
    fn start() -> Self {
        let mut child = Command::new(driver_path())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .expect("start the reference model driver");
        let tx = BufWriter::new(child.stdin.take().unwrap());
        let rx = BufReader::new(child.stdout.take().unwrap());
        Driver { child, tx, rx }
    }
    fn w(&mut self, v: u32) {
        self.tx.write_all(&v.to_le_bytes()).unwrap();
    }
    fn f(&mut self, v: f32) {
        self.w(v.to_bits());
    }
    fn flush(&mut self) {
        self.tx.flush().unwrap();
    }
    fn read_f32s(&mut self, n: usize) -> Vec<f32> {
        let mut buf = vec![0u8; 4 * n];
        self.rx.read_exact(&mut buf).unwrap_or_else(|e| {
            let status = self.child.try_wait();
            panic!("reference model driver stopped ({e}, status {status:?})")
        });
        buf.chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect()
    }
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.tx.write_all(&0u32.to_le_bytes());
        let _ = self.tx.flush();
        let _ = self.child.wait();
    }
}

// ---------------------------------------------------------------- GL enums of the model

const GL_ALPHA: u32 = 0x1906;
const GL_RGB: u32 = 0x1907;
const GL_RGBA: u32 = 0x1908;
const GL_LUMINANCE: u32 = 0x1909;
const GL_LUMINANCE_ALPHA: u32 = 0x190A;
const GL_INTENSITY: u32 = 0x8049;
const GL_REPLACE: u32 = 0x1E01;
const GL_MODULATE: u32 = 0x2100;
const GL_DECAL: u32 = 0x2101;
const GL_BLEND: u32 = 0x0BE2;
const GL_ADD: u32 = 0x0104;
const GL_COMBINE: u32 = 0x8570;
const GL_ADD_SIGNED: u32 = 0x8574;
const GL_INTERPOLATE: u32 = 0x8575;
const GL_SUBTRACT: u32 = 0x84E7;
const GL_DOT3_RGB: u32 = 0x86AE;
const GL_DOT3_RGBA: u32 = 0x86AF;
const GL_TEXTURE: u32 = 0x1702;
const GL_TEXTURE0: u32 = 0x84C0;
const GL_CONSTANT: u32 = 0x8576;
const GL_PRIMARY_COLOR: u32 = 0x8577;
const GL_PREVIOUS: u32 = 0x8578;
const GL_SRC_COLOR: u32 = 0x0300;
const GL_ONE_MINUS_SRC_COLOR: u32 = 0x0301;
const GL_SRC_ALPHA: u32 = 0x0302;
const GL_ONE_MINUS_SRC_ALPHA: u32 = 0x0303;
const GL_LINEAR: u32 = 0x2601;
const GL_EXP: u32 = 0x0800;
const GL_EXP2: u32 = 0x0801;

fn gl_format(f: BaseFormat) -> u32 {
    match f {
        BaseFormat::Alpha => GL_ALPHA,
        BaseFormat::Luminance => GL_LUMINANCE,
        BaseFormat::LuminanceAlpha => GL_LUMINANCE_ALPHA,
        BaseFormat::Intensity => GL_INTENSITY,
        // calculate_derived_texenv treats RED and RG as RGB; the model knows only RGB.
        BaseFormat::Red | BaseFormat::Rg | BaseFormat::Rgb => GL_RGB,
        BaseFormat::Rgba => GL_RGBA,
    }
}

fn gl_func(f: CombineFunc) -> u32 {
    match f {
        CombineFunc::Replace => GL_REPLACE,
        CombineFunc::Modulate => GL_MODULATE,
        CombineFunc::Add => GL_ADD,
        CombineFunc::AddSigned => GL_ADD_SIGNED,
        CombineFunc::Interpolate => GL_INTERPOLATE,
        CombineFunc::Subtract => GL_SUBTRACT,
        CombineFunc::Dot3Rgb | CombineFunc::Dot3RgbExt => GL_DOT3_RGB,
        CombineFunc::Dot3Rgba | CombineFunc::Dot3RgbaExt => GL_DOT3_RGBA,
    }
}

fn gl_source(s: Source) -> u32 {
    match s {
        Source::Texture => GL_TEXTURE,
        Source::TextureUnit(n) => GL_TEXTURE0 + n as u32,
        Source::Constant => GL_CONSTANT,
        Source::PrimaryColor => GL_PRIMARY_COLOR,
        Source::Previous => GL_PREVIOUS,
    }
}

fn gl_operand(o: Operand) -> u32 {
    match o {
        Operand::SrcColor => GL_SRC_COLOR,
        Operand::OneMinusSrcColor => GL_ONE_MINUS_SRC_COLOR,
        Operand::SrcAlpha => GL_SRC_ALPHA,
        Operand::OneMinusSrcAlpha => GL_ONE_MINUS_SRC_ALPHA,
    }
}

fn gl_mode(m: EnvMode) -> u32 {
    match m {
        EnvMode::Replace => GL_REPLACE,
        EnvMode::Modulate => GL_MODULATE,
        EnvMode::Decal => GL_DECAL,
        EnvMode::Blend => GL_BLEND,
        EnvMode::Add => GL_ADD,
        EnvMode::Combine => GL_COMBINE,
    }
}

/// One fragment's inputs.
#[derive(Clone, Copy, Debug)]
struct Input {
    prim: [f32; 4],
    sec: [f32; 3],
    fogc: f32,
    tex: [[f32; 4]; MAX_TEXTURE_UNITS],
}

/// Sends `st` (its first `nunits` units) and `inputs`; the model's colours.
fn model_eval(
    drv: &mut Driver,
    st: &TexEnvState,
    nunits: usize,
    no_rules: bool,
    inputs: &[Input],
) -> Vec<[f32; 4]> {
    drv.w(1);
    drv.w(nunits as u32);
    for u in &st.units[..nunits] {
        let c = &u.combine;
        drv.w(u.enabled as u32);
        drv.w(gl_format(u.base_format));
        drv.w(gl_mode(u.mode));
        drv.w(gl_func(c.rgb));
        drv.w(gl_func(c.alpha));
        for a in c.rgb_args {
            drv.w(gl_source(a.source));
        }
        for a in c.alpha_args {
            drv.w(gl_source(a.source));
        }
        for a in c.rgb_args {
            drv.w(gl_operand(a.operand));
        }
        for a in c.alpha_args {
            drv.w(gl_operand(a.operand));
        }
        // The EXT DOT3 functions are the ARB ones with the scales ff_fragment_shader.cpp:620
        // ignores set to 1 (the model knows only the ARB functions).
        let (rs, as_) = match c.rgb {
            CombineFunc::Dot3RgbExt => (0, c.alpha_shift),
            CombineFunc::Dot3RgbaExt => (0, 0),
            _ => (c.rgb_shift, c.alpha_shift),
        };
        drv.w(1 << rs);
        drv.w(1 << as_);
        for k in u.color {
            drv.f(k);
        }
    }
    drv.w(st.color_sum as u32);
    drv.w(st.primary_uniform as u32);
    let fog = st.fog.unwrap_or_default();
    drv.w(match st.fog.map(|f| f.mode) {
        None => 0,
        Some(FogMode::Linear) => GL_LINEAR,
        Some(FogMode::Exp) => GL_EXP,
        Some(FogMode::Exp2) => GL_EXP2,
    });
    drv.f(fog.start);
    drv.f(fog.end);
    drv.f(fog.density);
    for k in fog.color {
        drv.f(k);
    }
    drv.w(no_rules as u32);
    drv.w(inputs.len() as u32);
    for i in inputs {
        for v in i.prim {
            drv.f(v);
        }
        for v in i.sec {
            drv.f(v);
        }
        drv.f(i.fogc);
        for t in i.tex {
            for v in t {
                drv.f(v);
            }
        }
    }
    drv.flush();
    drv.read_f32s(4 * inputs.len())
        .chunks_exact(4)
        .map(|c| [c[0], c[1], c[2], c[3]])
        .collect()
}

// ---------------------------------------------------------------- random states and inputs

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        // xorshift64*
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        ((self.next() >> 32) % n as u64) as usize
    }
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn pick<T: Copy>(&mut self, v: &[T]) -> T {
        v[self.below(v.len())]
    }
    /// A colour channel: exact 0/1, 8-bit texel values, [0,1], outside [0,1], and special
    /// values (signed zero, denormals, huge, NaN when `nan`).
    fn color(&mut self, nan: bool) -> f32 {
        match self.below(12) {
            0 => 0.0,
            1 => 1.0,
            2 | 3 => self.below(256) as f32 * (1.0 / 255.0),
            4 => self.unit() * 1.6 - 0.3,
            5 => self.unit() * 8.0 - 4.0,
            6 => {
                let sp = [
                    -0.0,
                    1e-39,
                    -1e-39,
                    f32::MIN_POSITIVE,
                    0.5,
                    1e30,
                    -1e30,
                    2.0,
                    -1.0,
                    f32::INFINITY,
                ];
                if nan && self.below(4) == 0 {
                    f32::NAN
                } else {
                    self.pick(&sp)
                }
            }
            _ => self.unit(),
        }
    }
    fn fog_coord(&mut self) -> f32 {
        match self.below(10) {
            0 => -self.unit() * 6.0,
            1 => 0.0,
            2 => self.unit() * 400.0,
            3 => self.pick(&[1e-39, 1e30, -0.0, 150.0, 1.0]),
            _ => self.unit() * 8.0 - 1.0,
        }
    }
}

const FORMATS: [BaseFormat; 8] = [
    BaseFormat::Alpha,
    BaseFormat::Luminance,
    BaseFormat::LuminanceAlpha,
    BaseFormat::Intensity,
    BaseFormat::Red,
    BaseFormat::Rg,
    BaseFormat::Rgb,
    BaseFormat::Rgba,
];
const LEGACY: [EnvMode; 5] = [
    EnvMode::Replace,
    EnvMode::Modulate,
    EnvMode::Decal,
    EnvMode::Blend,
    EnvMode::Add,
];
const FUNCS: [CombineFunc; 10] = [
    CombineFunc::Replace,
    CombineFunc::Modulate,
    CombineFunc::Add,
    CombineFunc::AddSigned,
    CombineFunc::Interpolate,
    CombineFunc::Subtract,
    CombineFunc::Dot3Rgb,
    CombineFunc::Dot3Rgba,
    CombineFunc::Dot3RgbExt,
    CombineFunc::Dot3RgbaExt,
];
const OPERANDS: [Operand; 4] = [
    Operand::SrcColor,
    Operand::OneMinusSrcColor,
    Operand::SrcAlpha,
    Operand::OneMinusSrcAlpha,
];

#[derive(Clone, Copy)]
struct Mix {
    /// Percentage of units in GL_COMBINE.
    combine: usize,
    /// Percentage of states with fog.
    fog: usize,
    nan: bool,
    /// Few sources, mostly ONE_MINUS operands and the additive functions: the shapes the rare
    /// rewrites (:169, :173, :174, :1659) need.
    rare: bool,
}

/// A random state on 1–8 units; the number of units considered.
fn random_state(r: &mut Rng, mix: Mix) -> (TexEnvState, usize) {
    let mut st = TexEnvState::default();
    let n = if r.below(4) == 0 {
        1 + r.below(8)
    } else {
        1 + r.below(3)
    };
    for u in 0..n {
        let t = &mut st.units[u];
        t.enabled = r.below(10) != 0;
        t.base_format = r.pick(&FORMATS);
        t.mode = if r.below(100) < mix.combine {
            EnvMode::Combine
        } else {
            r.pick(&LEGACY)
        };
        let c = &mut t.combine;
        use CombineFunc as F;
        let additive = [
            F::Add,
            F::AddSigned,
            F::Subtract,
            F::Replace,
            F::Interpolate,
        ];
        c.rgb = if mix.rare {
            r.pick(&additive)
        } else {
            r.pick(&FUNCS)
        };
        c.alpha = if mix.rare {
            r.pick(&additive)
        } else {
            r.pick(&FUNCS[..6])
        };
        for i in 0..3 {
            let mut src = || match r.below(if mix.rare { 4 } else { 6 }) {
                0 | 5 => Source::Texture,
                1 if mix.rare => Source::TextureUnit(r.below(8) as u8),
                1 => Source::Constant,
                2 => Source::PrimaryColor,
                3 => Source::Previous,
                _ => Source::TextureUnit(r.below(8) as u8),
            };
            c.rgb_args[i].source = src();
            c.alpha_args[i].source = src();
            let one_minus = mix.rare && r.below(4) != 0;
            c.rgb_args[i].operand = if one_minus {
                r.pick(&[Operand::OneMinusSrcColor, Operand::OneMinusSrcAlpha])
            } else {
                r.pick(&OPERANDS)
            };
            c.alpha_args[i].operand = if one_minus {
                Operand::OneMinusSrcAlpha
            } else {
                r.pick(&OPERANDS[2..])
            };
        }
        c.rgb_shift = if r.below(2) == 0 { 0 } else { r.below(3) as u8 };
        c.alpha_shift = if r.below(2) == 0 { 0 } else { r.below(3) as u8 };
        t.color = [0; 4].map(|_| r.color(mix.nan));
    }
    st.color_sum = r.below(2) == 0;
    st.primary_uniform = r.below(4) == 0;
    if r.below(100) < mix.fog {
        let start = r.unit() * 4.0 - 1.0;
        st.fog = Some(Fog {
            mode: r.pick(&[FogMode::Linear, FogMode::Exp, FogMode::Exp2]),
            start,
            end: if r.below(8) == 0 {
                start
            } else {
                r.unit() * 8.0 - 1.0
            },
            density: if r.below(10) == 0 {
                r.unit() * 40.0 - 5.0
            } else {
                r.unit() * 2.0
            },
            color: [0; 4].map(|_| r.color(false)),
        });
    }
    (st, n)
}

fn random_input(r: &mut Rng, nan: bool) -> Input {
    Input {
        prim: [0; 4].map(|_| r.color(nan)),
        sec: [0; 3].map(|_| r.color(nan)),
        fogc: r.fog_coord(),
        tex: [[0; 4]; MAX_TEXTURE_UNITS].map(|t| t.map(|_| r.color(nan))),
    }
}

/// Bit-identical, except that any NaN equals any NaN: the sign and payload of a NaN are not
/// preserved by compilers (LLVM may commute operands), in C, in Rust or in llvmpipe, and
/// every colour buffer conversion maps NaN to one value.
fn same(a: [f32; 4], b: [f32; 4]) -> bool {
    (0..4).all(|c| a[c].to_bits() == b[c].to_bits() || (a[c].is_nan() && b[c].is_nan()))
}

/// Compares the Rust program with the model on `states` random states of 64 inputs each;
/// panics with the first mismatches.
fn compare(seed: u64, states: usize, mix: Mix, no_rules: bool) {
    compare_with(seed, states, mix.nan, no_rules, |r| random_state(r, mix));
}

/// As [`compare`], with states from `state`.
fn compare_with(
    seed: u64,
    states: usize,
    nan: bool,
    no_rules: bool,
    mut state: impl FnMut(&mut Rng) -> (TexEnvState, usize),
) {
    let mut drv = Driver::start();
    let mut r = Rng(seed);
    let mut bad = 0usize;
    let mut report = String::new();
    let mut outputs = 0usize;
    for case in 0..states {
        let (st, n) = state(&mut r);
        let inputs: Vec<Input> = (0..64).map(|_| random_input(&mut r, nan)).collect();
        let want = model_eval(&mut drv, &st, n, no_rules, &inputs);
        let prog = if no_rules {
            TexEnvProgram::new_without_rewrites(&st)
        } else {
            TexEnvProgram::new(&st)
        };
        for (i, w) in inputs.iter().zip(&want) {
            let got = prog.eval(i.prim, Some(i.sec), &i.tex, i.fogc);
            outputs += 4;
            if !same(got, *w) {
                bad += 1;
                if bad <= 3 {
                    report += &format!(
                        "case {case}: {n} units, state {st:?}\nprogram:\n{prog}input {i:?}\n\
                         rust  {got:?}\nmodel {w:?}\n\n"
                    );
                }
            }
        }
    }
    assert!(outputs == states * 64 * 4);
    assert_eq!(
        bad,
        0,
        "{bad} of {} fragments differ from the C model\n{report}",
        states * 64
    );
}

#[test]
fn random_states_match_the_c_model() {
    compare(
        0x7e57_0001,
        12_000,
        Mix {
            combine: 50,
            fog: 50,
            nan: false,
            rare: false,
        },
        false,
    );
}

#[test]
fn random_states_biased_to_the_rare_rewrites_match_the_c_model() {
    compare(
        0x7e57_0009,
        4_000,
        Mix {
            combine: 90,
            fog: 20,
            nan: false,
            rare: true,
        },
        false,
    );
}

#[test]
fn random_combine_states_with_fog_match_the_c_model() {
    compare(
        0x7e57_0002,
        6_000,
        Mix {
            combine: 85,
            fog: 90,
            nan: false,
            rare: false,
        },
        false,
    );
}

#[test]
fn random_legacy_states_match_the_c_model() {
    compare(
        0x7e57_0003,
        4_000,
        Mix {
            combine: 0,
            fog: 30,
            nan: false,
            rare: false,
        },
        false,
    );
}

#[test]
fn random_states_with_nan_inputs_match_the_c_model() {
    compare(
        0x7e57_0004,
        1_000,
        Mix {
            combine: 50,
            fog: 50,
            nan: true,
            rare: false,
        },
        false,
    );
}

/// Rule :173 (`-a + (a + b) -> b`) fires where a constant 0 meets a ONE_MINUS operand and a
/// subtraction: the 0 comes from GL_TEXTUREn naming a disabled unit (undefined in Mesa, 0 in
/// the model), e.g. SUBTRACT(1 - x, 1 - TEXTURE7) = (1 + -x) + -(1) -> -x. (Without :173,
/// :1675 gives the same -x a pass later, so no value depends on :173 alone.)
#[test]
fn rule_173_shapes_match_the_c_model() {
    compare_with(0x7e57_000a, 1_000, false, false, |r| {
        let mut st = TexEnvState::default();
        let n = 1 + r.below(3);
        for u in 0..n {
            let t = &mut st.units[u];
            t.enabled = true;
            t.mode = EnvMode::Combine;
            let x = r.pick(&[Source::PrimaryColor, Source::Texture, Source::Previous]);
            let dummy = Source::TextureUnit(7);
            let (om, oma) = (Operand::OneMinusSrcColor, Operand::OneMinusSrcAlpha);
            let c = &mut t.combine;
            c.rgb = CombineFunc::Subtract;
            c.alpha = r.pick(&[CombineFunc::Subtract, CombineFunc::Add]);
            c.rgb_args[0] = Arg {
                source: x,
                operand: r.pick(&[om, oma]),
            };
            c.rgb_args[1] = Arg {
                source: dummy,
                operand: om,
            };
            c.alpha_args[0] = Arg {
                source: x,
                operand: oma,
            };
            c.alpha_args[1] = Arg {
                source: dummy,
                operand: oma,
            };
            c.rgb_shift = r.below(3) as u8;
            c.alpha_shift = r.below(3) as u8;
        }
        st.color_sum = r.below(2) == 0;
        (st, n)
    });
}

/// Without the rewrites the port still matches the model's plain evaluation order
/// (TE_NORULES), and that order differs from the optimised one on some fragments: the
/// comparisons above are sensitive to the rewrites.
#[test]
fn rewrites_matter_and_the_plain_order_matches_too() {
    let mix = Mix {
        combine: 50,
        fog: 50,
        nan: false,
        rare: false,
    };
    compare(0x7e57_0005, 1_500, mix, true);
    let mut r = Rng(0x7e57_0006);
    let mut differ = 0;
    for _ in 0..1_500 {
        let (st, _) = random_state(&mut r, mix);
        let (a, b) = (
            TexEnvProgram::new(&st),
            TexEnvProgram::new_without_rewrites(&st),
        );
        for _ in 0..64 {
            let i = random_input(&mut r, false);
            let x = a.eval(i.prim, Some(i.sec), &i.tex, i.fogc);
            let y = b.eval(i.prim, Some(i.sec), &i.tex, i.fogc);
            differ += !same(x, y) as usize;
        }
    }
    assert!(
        differ > 100,
        "only {differ} fragments change without the rewrites"
    );
}

// ---------------------------------------------------------------- fog

#[test]
fn vertex_fog_coordinate_matches_the_c_model() {
    let mut drv = Driver::start();
    let mut r = Rng(0x7e57_0007);
    let srcs = [
        FogCoordSource::FogCoord,
        FogCoordSource::DepthAbs,
        FogCoordSource::DepthSigned,
        FogCoordSource::DepthRadial,
    ];
    let n = 20_000;
    let mut cases = Vec::with_capacity(n);
    let mut want = Vec::with_capacity(n);
    // In requests of 500: a reply larger than the pipe would block both sides.
    for _ in 0..n / 500 {
        drv.w(2);
        drv.w(500);
        for _ in 0..500 {
            let src = r.below(4);
            let eye = r.below(2) == 1;
            let mv: [f32; 16] = [0; 16].map(|_| r.unit() * 4.0 - 2.0);
            let obj: [f32; 4] = [
                r.unit() * 20.0 - 10.0,
                r.unit() * 20.0 - 10.0,
                r.unit() * 20.0 - 10.0,
                if r.below(3) == 0 { r.unit() + 0.5 } else { 1.0 },
            ];
            let attr = r.unit() * 24.0 - 8.0;
            // ref_fog.c's source numbering: FOG_COORD, DEPTH_ABS, DEPTH_SIGNED, DEPTH_RADIAL.
            drv.w(src as u32);
            drv.w(eye as u32);
            for v in mv {
                drv.f(v);
            }
            for v in obj {
                drv.f(v);
            }
            drv.f(attr);
            cases.push((srcs[src], eye, mv, obj, attr));
        }
        drv.flush();
        want.extend(drv.read_f32s(500));
    }
    let mut bad = Vec::new();
    for (k, &(src, eye, mv, obj, attr)) in cases.iter().enumerate() {
        let got = vertex_fog_coord(src, &mv, obj, eye, attr);
        if got.to_bits() != want[k].to_bits() {
            bad.push((src, eye, got, want[k]));
        }
    }
    assert!(
        bad.is_empty(),
        "{} of {n} differ: {:?}",
        bad.len(),
        &bad[..bad.len().min(5)]
    );
    // The two forms of eye z differ in rounding: the choice is visible.
    let mut r = Rng(9);
    let differ = (0..2000)
        .filter(|_| {
            let mv: [f32; 16] = [0; 16].map(|_| r.unit() * 4.0 - 2.0);
            let obj = [0; 4].map(|_| r.unit() * 20.0 - 10.0);
            raster::fragment::fog::eye_z_dp4(&mv, obj).to_bits() != eye_mad(&mv, obj, 2).to_bits()
        })
        .count();
    assert!(differ > 100, "{differ}");
}

#[test]
fn exp2_and_fog_parameters_match_the_c_model() {
    let mut drv = Driver::start();
    let mut r = Rng(0x7e57_0008);
    let mut xs: Vec<f32> = vec![
        0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 127.0, 128.0, 129.0, 1e9, -126.0, -126.99999, -127.0,
        -150.0, -1e9, 1e-39, -1e-39,
    ];
    xs.extend((0..20_000).map(|k| match k % 4 {
        0 => r.unit() * 2.0 - 1.0,
        1 => r.unit() * 300.0 - 150.0,
        2 => -(r.unit() * 30.0),
        _ => (r.below(512) as f32 - 256.0) * 0.25,
    }));
    let mut want = Vec::new();
    for chunk in xs.chunks(1000) {
        drv.w(3);
        drv.w(chunk.len() as u32);
        for &x in chunk {
            drv.f(x);
        }
        drv.flush();
        want.extend(drv.read_f32s(2 * chunk.len()));
    }
    for (k, &x) in xs.iter().enumerate() {
        let got = exp2(x).to_bits();
        assert_eq!(
            got,
            want[2 * k].to_bits(),
            "exp2({x:e}) vs ref_texenv.c lp_exp2"
        );
        assert_eq!(
            got,
            want[2 * k + 1].to_bits(),
            "exp2({x:e}) vs ref_fog.c fog_exp2"
        );
    }
    for k in 0..5_000 {
        let start = r.unit() * 20.0 - 10.0;
        let end = if k % 9 == 0 {
            start
        } else {
            r.unit() * 40.0 - 10.0
        };
        let density = r.unit() * 10.0 - 2.0;
        drv.w(4);
        drv.f(start);
        drv.f(end);
        drv.f(density);
        drv.flush();
        let want = drv.read_f32s(4);
        let got = fog_params(start, end, density);
        assert_eq!(
            got.map(f32::to_bits),
            [want[0], want[1], want[2], want[3]].map(f32::to_bits),
            "fog_params({start}, {end}, {density})"
        );
    }
}

/// The models here are the ones docs/probes/texenv-fog holds (and cites as the evidence).
#[test]
fn models_are_the_documented_probes() {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    for f in ["ref_texenv.c", "ref_fog.c"] {
        let a = std::fs::read(here.join("tests/texenv_model").join(f)).unwrap();
        let b = std::fs::read(here.join("../../docs/probes/texenv-fog").join(f)).unwrap();
        assert!(
            a == b,
            "tests/texenv_model/{f} differs from docs/probes/texenv-fog/{f}"
        );
    }
}

/// Env colours and fog values are uniforms: updating them gives the program a rebuild gives.
#[test]
fn update_values_equals_rebuilding() {
    let mut r = Rng(0x7e57_000b);
    let mix = Mix {
        combine: 50,
        fog: 80,
        nan: false,
        rare: false,
    };
    for _ in 0..2_000 {
        let (a, n) = random_state(&mut r, mix);
        let (b, _) = random_state(&mut r, mix);
        let mut c = a;
        for u in 0..n {
            c.units[u].color = b.units[u].color;
        }
        if let (Some(f), Some(g)) = (&mut c.fog, b.fog) {
            (f.start, f.end, f.density, f.color) = (g.start, g.end, g.density, g.color);
        }
        assert!(same_structure(&a, &c));
        let mut p = TexEnvProgram::new(&a);
        p.update_values(&c);
        let q = TexEnvProgram::new(&c);
        for _ in 0..16 {
            let i = random_input(&mut r, false);
            let x = p.eval(i.prim, Some(i.sec), &i.tex, i.fogc);
            let y = q.eval(i.prim, Some(i.sec), &i.tex, i.fogc);
            assert!(same(x, y), "{x:?} {y:?}\n{q}");
        }
        let mut d = c;
        d.color_sum = !d.color_sum;
        assert!(!same_structure(&a, &d));
    }
}
