//! Fragment colours recorded from Mesa 22.3.6 llvmpipe, reproduced by
//! `raster::fragment::texenv`. The probes and their outputs are in docs/probes/texenv-fog:
//! p_values.c/.out (RGBA32F buffer, float bit patterns: the buffer holds the program's
//! output unclamped) and p_colorsum.c/.out (RGBA8). Texels are `byte * (1/255f)` expanded
//! by base format (p_texel.out); the primary and secondary colours are the per-vertex values
//! clamped to [0, 1] as the vertex stage clamps them.

use raster::fragment::fog::{Fog, FogMode};
use raster::fragment::texenv::*;

const T: Source = Source::Texture;
const P: Source = Source::Previous;
const K: Source = Source::Constant;
const PC: Source = Source::PrimaryColor;
const C: Operand = Operand::SrcColor;
const IC: Operand = Operand::OneMinusSrcColor;
const A: Operand = Operand::SrcAlpha;
const IA: Operand = Operand::OneMinusSrcAlpha;

fn args(s: [Source; 3], o: [Operand; 3]) -> [Arg; 3] {
    [0, 1, 2].map(|k| Arg {
        source: s[k],
        operand: o[k],
    })
}

/// A unit with texel `bytes` uploaded from GL_RGBA data with internal format `f`.
struct U {
    env: TexUnitEnv,
    bytes: [u8; 4],
}

fn legacy(f: BaseFormat, bytes: [u8; 4], mode: EnvMode, color: [f32; 4]) -> U {
    U {
        env: TexUnitEnv {
            enabled: true,
            base_format: f,
            mode,
            color,
            ..Default::default()
        },
        bytes,
    }
}

#[allow(clippy::too_many_arguments)]
fn combine(
    bytes: [u8; 4],
    rgb: CombineFunc,
    alpha: CombineFunc,
    rgb_args: [Arg; 3],
    alpha_args: [Arg; 3],
    rgb_shift: u8,
    alpha_shift: u8,
    color: [f32; 4],
) -> U {
    U {
        env: TexUnitEnv {
            enabled: true,
            base_format: BaseFormat::Rgba,
            mode: EnvMode::Combine,
            combine: Combine {
                rgb,
                alpha,
                rgb_args,
                alpha_args,
                rgb_shift,
                alpha_shift,
            },
            color,
        },
        bytes,
    }
}

/// The texel the sampler returns for `bytes` in base format `f` (FINDINGS §1 table; L and
/// I are the red byte when uploaded from RGBA data).
fn texel(f: BaseFormat, b: [u8; 4]) -> [f32; 4] {
    let c = b.map(|v| v as f32 * (1.0f32 / 255.0));
    match f {
        BaseFormat::Alpha => [0.0, 0.0, 0.0, c[3]],
        BaseFormat::Luminance => [c[0], c[0], c[0], 1.0],
        BaseFormat::LuminanceAlpha => [c[0], c[0], c[0], c[3]],
        BaseFormat::Intensity => [c[0]; 4],
        BaseFormat::Rgb => [c[0], c[1], c[2], 1.0],
        _ => c,
    }
}

const PRIM: [f32; 4] = [0.3, 0.55, 0.8, 0.65];
const PRIM2: [f32; 4] = [0.9, 0.6, 0.5, 0.65];
const SEC: [f32; 3] = [0.2, 0.05, 0.35];
const FOGC: f32 = 2.5;
const FOG_COLOR: [f32; 4] = [0.7, 0.4, 0.1, 1.0];

fn fog(mode: FogMode, start: f32, end: f32, density: f32, color: [f32; 4]) -> Option<Fog> {
    Some(Fog {
        mode,
        start,
        end,
        density,
        color,
    })
}

/// Runs the program of `units` (+ colour sum, fog) on one fragment.
fn eval(units: &[U], color_sum: bool, fog: Option<Fog>, prim: [f32; 4], sec: [f32; 3]) -> [f32; 4] {
    let mut st = TexEnvState {
        color_sum,
        fog,
        ..Default::default()
    };
    let mut tex = [[0.0; 4]; MAX_TEXTURE_UNITS];
    for (k, u) in units.iter().enumerate() {
        st.units[k] = u.env;
        tex[k] = texel(u.env.base_format, u.bytes);
    }
    let p = TexEnvProgram::new(&st);
    let clamp = |v: f32| v.clamp(0.0, 1.0);
    p.eval(prim.map(clamp), Some(sec.map(clamp)), &tex, FOGC)
}

/// The bits p_values.out printed for a case, compared with +0 == −0.
fn assert_bits(case: &str, got: [f32; 4], want: [u32; 4]) {
    let norm = |b: u32| if b == 0x8000_0000 { 0 } else { b };
    assert_eq!(
        got.map(|v| norm(v.to_bits())),
        want,
        "{case}: got {got:?}, Mesa {:?}",
        want.map(f32::from_bits)
    );
}

#[test]
fn combine_add_signed_and_subtract() {
    use CombineFunc::*;
    let u = combine(
        [200, 100, 40, 180],
        AddSigned,
        Subtract,
        args([PC, T, K], [IC, C, A]),
        args([T, PC, K], [A, A, A]),
        0,
        0,
        [0.0; 4],
    );
    let got = eval(&[u], false, None, PRIM, SEC);
    // p_values.out case 1
    assert_bits("1", got, [0x3f7bfbfd, 0x3eaf2f30, 0x00000000, 0x3d64e4f0]);
}

#[test]
fn combine_interpolate_scaled_then_colour_sum_unclamped() {
    use CombineFunc::*;
    let u = combine(
        [200, 100, 40, 180],
        Interpolate,
        Interpolate,
        args([T, K, PC], [C, C, A]),
        args([T, K, PC], [A, A, A]),
        1,
        0,
        [0.25, 0.6, 1.5, 0.9],
    );
    let got = eval(&[u], true, None, PRIM, SEC);
    // p_values.out case 2: red 1.2 and blue 1.2539 (the colour sum is not clamped)
    assert_bits("2", got, [0x3f99999a, 0x3f7ad46f, 0x3fa08081, 0x3f46194d]);
}

#[test]
fn dot3_scales_arb_and_ext() {
    use CombineFunc::*;
    let u = |f, a, rs, as_| {
        combine(
            [160, 128, 128, 60],
            f,
            a,
            args([T, PC, K], [C, C, A]),
            args([T, PC, K], [A, A, A]),
            rs,
            as_,
            [0.0; 4],
        )
    };
    let d = 0x3e519e6d; // the dot product, 0.204705909
    let d4 = 0x3f519e6d; // ×4
                         // p_values.out cases 3, 4, 5, 5b
    assert_bits(
        "3",
        eval(&[u(Dot3Rgba, Replace, 0, 2)], false, None, PRIM2, SEC),
        [d, d, d, d4],
    );
    assert_bits(
        "4",
        eval(&[u(Dot3RgbaExt, Replace, 2, 2)], false, None, PRIM2, SEC),
        [d, d, d, d],
    );
    assert_bits(
        "5",
        eval(&[u(Dot3RgbExt, Modulate, 2, 1)], false, None, PRIM2, SEC),
        [d, d, d, 0x3e9c9c9d],
    );
    assert_bits(
        "5b",
        eval(&[u(Dot3Rgb, Modulate, 2, 1)], false, None, PRIM2, SEC),
        [d4, d4, d4, 0x3e9c9c9d],
    );
}

#[test]
fn decal_then_blend_luminance_with_colour_sum_and_linear_fog() {
    let units = [
        legacy(
            BaseFormat::Rgba,
            [200, 100, 40, 180],
            EnvMode::Decal,
            [0.0; 4],
        ),
        legacy(
            BaseFormat::Luminance,
            [90, 0, 0, 0],
            EnvMode::Blend,
            [0.1, 0.9, 0.5, 0.3],
        ),
    ];
    let got = eval(
        &units,
        true,
        fog(FogMode::Linear, -1.0, 6.0, 1.0, FOG_COLOR),
        PRIM,
        SEC,
    );
    // p_values.out case 6
    assert_bits("6", got, [0x3f2ce125, 0x3f06956c, 0x3ed9b19e, 0x3f266666]);
}

#[test]
fn exp_and_exp2_fog() {
    let u = || {
        legacy(
            BaseFormat::Rgb,
            [200, 100, 40, 180],
            EnvMode::Modulate,
            [0.0; 4],
        )
    };
    // p_values.out cases 7 and 8
    let got = eval(
        &[u()],
        false,
        fog(FogMode::Exp2, 0.0, 1.0, 0.37, FOG_COLOR),
        PRIM,
        SEC,
    );
    assert_bits("7", got, [0x3f00a34f, 0x3ea4b113, 0x3de2fcd2, 0x3f266666]);
    let got = eval(
        &[u()],
        true,
        fog(FogMode::Exp, 0.0, 1.0, 0.37, FOG_COLOR),
        PRIM,
        SEC,
    );
    assert_bits("8", got, [0x3f185444, 0x3eb187f4, 0x3e7eddfc, 0x3f266666]);
}

#[test]
fn one_minus_of_one_minus_and_crossbar() {
    use CombineFunc::*;
    let units = [
        combine(
            [200, 100, 40, 180],
            Replace,
            Replace,
            args([T, P, K], [IC, C, A]),
            args([T, P, K], [IA, A, A]),
            0,
            0,
            [0.0; 4],
        ),
        combine(
            [10, 20, 30, 40],
            Modulate,
            Add,
            args([P, PC, K], [IC, C, A]),
            args([P, PC, K], [IA, A, A]),
            0,
            0,
            [0.0; 4],
        ),
    ];
    // p_values.out case 9
    assert_bits(
        "9",
        eval(&units, false, None, PRIM, SEC),
        [0x3e70f0f3, 0x3e5cdcdf, 0x3e008081, 0x3f800000],
    );
    let t = Source::TextureUnit;
    let units = [
        legacy(BaseFormat::Intensity, [77, 0, 0, 0], EnvMode::Add, [0.0; 4]),
        legacy(BaseFormat::Alpha, [0, 0, 0, 99], EnvMode::Blend, [0.5; 4]),
        combine(
            [30, 60, 90, 120],
            Interpolate,
            AddSigned,
            args([t(0), P, t(2)], [C, IC, IA]),
            args([t(1), P, K], [A, IA, A]),
            0,
            1,
            [0.2, 0.4, 0.6, 0.8],
        ),
    ];
    // p_values.out case 10
    let got = eval(
        &units,
        true,
        fog(FogMode::Linear, 0.0, 4.0, 1.0, FOG_COLOR),
        PRIM,
        SEC,
    );
    assert_bits("10", got, [0x3f24875a, 0x3eb5ab51, 0x3e81e4b8, 0x3f800000]);
}

#[test]
fn env_and_fog_colours_are_clamped_inputs_too() {
    use CombineFunc::*;
    let u = || {
        combine(
            [200, 100, 40, 180],
            Replace,
            Replace,
            args([K, P, K], [C, C, A]),
            args([K, P, K], [A, A, A]),
            0,
            0,
            [1.5, -0.5, 0.25, 2.0],
        )
    };
    // p_values.out cases 11, 12, 13
    assert_bits(
        "11",
        eval(&[u()], false, None, PRIM, SEC),
        [0x3f800000, 0, 0x3e800000, 0x3f800000],
    );
    let got = eval(
        &[u()],
        false,
        fog(FogMode::Linear, 0.0, 5.0, 1.0, [1.5, -0.25, 0.5, 1.0]),
        PRIM,
        SEC,
    );
    assert_bits("12", got, [0x3f800000, 0, 0x3ec00000, 0x3f800000]);
    let m = legacy(
        BaseFormat::Rgba,
        [200, 100, 40, 180],
        EnvMode::Modulate,
        [0.0; 4],
    );
    let got = eval(&[m], true, None, [1.25, -0.5, 0.5, 1.5], [0.5, 0.5, -0.75]);
    assert_bits("13", got, [0x3fa46465, 0x3f000000, 0x3da0a0a1, 0x3f34b4b5]);
}

/// RGBA8 conversion (mesa-behaviour §3): `lrintf(clamp01(c) * 255)`, NaN to 0.
fn unorm8(c: [f32; 4]) -> [u8; 4] {
    c.map(|v| {
        if v > 0.0 {
            (v.min(1.0) * 255.0).round_ties_even() as u8
        } else {
            0
        }
    })
}

#[test]
fn colour_sum_cases_of_p_colorsum() {
    let m = || {
        legacy(
            BaseFormat::Rgba,
            [200, 150, 100, 250],
            EnvMode::Modulate,
            [0.0; 4],
        )
    };
    // p_colorsum.out: "two-side, SEPARATE_SPECULAR, back : tex*emB + specB"
    let got = eval(&[m()], true, None, [0.6, 0.2, 0.4, 0.8], [0.1, 0.3, 0.2]);
    assert_eq!(unorm8(got), [146, 106, 91, 200]);
    // "two-side, SEPARATE_SPECULAR, front: tex*emF (no spec)": the secondary colour is 0
    let got = eval(&[m()], true, None, [0.3, 0.5, 0.7, 0.9], [0.0; 3]);
    assert_eq!(unorm8(got), [60, 75, 70, 225]);
    // "lighting off, COLOR_SUM: tex*prim + sec (alpha untouched)"
    let got = eval(&[m()], true, None, [0.2, 0.4, 0.6, 0.5], [0.3, 0.1, 0.7]);
    assert_eq!(unorm8(got), [117, 86, 239, 125]);
    // "GL_FLAT: tex*prim[v2] + sec[v2]"
    let got = eval(
        &[m()],
        true,
        None,
        [0.25, 0.5, 0.75, 0.5],
        [0.125, 0.0625, 0.25],
    );
    assert_eq!(unorm8(got), [82, 91, 139, 125]);
    // "SINGLE_COLOR + GL_COLOR_SUM, back (expect +0)": lit colour emB + specB, no secondary
    let lit = [0.6f32 + 0.1, 0.2 + 0.3, 0.4 + 0.2, 0.8].map(|v| v.min(1.0));
    let st = TexEnvState {
        color_sum: true,
        units: [m().env; MAX_TEXTURE_UNITS].map(|mut u| {
            u.enabled = false;
            u
        }),
        ..Default::default()
    };
    let mut st = st;
    st.units[0] = m().env;
    let mut tex = [[0.0; 4]; MAX_TEXTURE_UNITS];
    tex[0] = texel(BaseFormat::Rgba, [200, 150, 100, 250]);
    let got = TexEnvProgram::new(&st).eval(lit, None, &tex, 0.0);
    assert_eq!(unorm8(got), [140, 75, 60, 200]);
}

#[test]
fn program_reads_only_what_it_uses() {
    let mut st = TexEnvState::default();
    st.units[2] = legacy(BaseFormat::Rgba, [0; 4], EnvMode::Replace, [0.0; 4]).env;
    st.units[5] = legacy(BaseFormat::Alpha, [0; 4], EnvMode::Modulate, [0.0; 4]).env;
    let p = TexEnvProgram::new(&st);
    assert_eq!(p.units_read(), 0b10_0100);
    assert!(!p.reads_secondary() && !p.reads_fog_coord());
    // REPLACE with a PREVIOUS-only combine samples nothing.
    st.units[2].mode = EnvMode::Combine;
    st.units[2].combine.rgb = CombineFunc::Replace;
    st.units[2].combine.alpha = CombineFunc::Replace;
    st.units[2].combine.rgb_args[0].source = P;
    st.units[2].combine.alpha_args[0].source = P;
    st.color_sum = true;
    st.fog = fog(FogMode::Exp, 0.0, 1.0, 1.0, FOG_COLOR);
    let p = TexEnvProgram::new(&st);
    assert_eq!(p.units_read(), 0b10_0000);
    assert!(p.reads_secondary() && p.reads_fog_coord());
    // No unit, no colour sum, no fog: the primary colour passes.
    let p = TexEnvProgram::new(&TexEnvState::default());
    assert!(p.is_empty());
    let c = [0.25, -1.0, 2.0, 0.5];
    assert_eq!(p.eval(c, None, &[[0.0; 4]; MAX_TEXTURE_UNITS], 0.0), c);
}
