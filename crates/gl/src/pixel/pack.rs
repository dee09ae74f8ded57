//! Writing client images (GL 2.1 §4.3.2): glReadPixels' conversions from the framebuffer's
//! values into every GL 1.5 type, as Mesa's CPU path computes them (readpix.c,
//! format_utils.h; docs/mesa-findings.md "Pixel path" §5, p_readpix).

use super::format::{type_of, Scalar, Type};
use crate::types::*;

/// Writes `v` (native-endian bytes of one element) at `off`, byte-swapped if `swap`.
fn put(out: &mut [u8], off: usize, v: &[u8], swap: bool) {
    let Some(dst) = out.get_mut(off..off + v.len()) else {
        return;
    };
    dst.copy_from_slice(v);
    if swap {
        dst.reverse();
    }
}

/// `_mesa_float_to_unorm`: 0 below 0, the maximum above 1, else round-half-even of
/// x·(2^bits − 1) computed in f32 (for 32 bits the f32 factor is 2^32, so 1.0 wraps to 0).
pub fn float_to_unorm(x: f32, bits: u32) -> u32 {
    let max = ((1u64 << bits) - 1) as u32;
    if x < 0.0 {
        0
    } else if x > 1.0 {
        max
    } else {
        (x * max as f32).round_ties_even() as i64 as u32
    }
}

/// `_mesa_float_to_snorm`: clamped at ±(2^(bits−1) − 1), else round-half-even of
/// x·(2^(bits−1) − 1) in f32 (for 32 bits 1.0 wraps to INT_MIN).
pub fn float_to_snorm(x: f32, bits: u32) -> i32 {
    let max = ((1i64 << (bits - 1)) - 1) as i32;
    if x < -1.0 {
        -max
    } else if x > 1.0 {
        max
    } else {
        (x * max as f32).round_ties_even() as i64 as i32
    }
}

/// `_mesa_unorm_to_unorm` of an 8-bit value: bit replication upwards, rounding downwards.
pub fn unorm8_to(x: u8, bits: u32) -> u32 {
    let x = x as u64;
    if bits > 8 {
        let mut r = 0u64;
        let mut have = 0;
        while have < bits {
            r = (r << 8) | x;
            have += 8;
        }
        (r >> (have - bits)) as u32
    } else if bits < 8 {
        ((x * ((1u64 << bits) - 1) + 127) / 255) as u32
    } else {
        x as u32
    }
}

/// One value to store into a client component.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    /// An RGBA8 framebuffer value converted by Mesa's integer paths (no transfer).
    Unorm8(u8),
    /// A float converted by the float paths.
    Float(f32),
    /// An index (stencil): stored as the integer, BYTE keeps the low 7 bits.
    Index(u32),
}

/// Stores component `k` of the pixel at byte `off` of `out` (non-packed type `s`).
pub fn store_scalar(out: &mut [u8], off: usize, k: usize, s: Scalar, v: Value, swap: bool) {
    let at = off + k * s.bytes();
    match (s, v) {
        (Scalar::U8, Value::Unorm8(x)) => put(out, at, &[x], false),
        (Scalar::I8, Value::Unorm8(x)) => put(out, at, &[unorm8_to(x, 7) as u8], false),
        (Scalar::U16, Value::Unorm8(x)) => {
            put(out, at, &(unorm8_to(x, 16) as u16).to_ne_bytes(), swap)
        }
        (Scalar::I16, Value::Unorm8(x)) => {
            put(out, at, &(unorm8_to(x, 15) as u16).to_ne_bytes(), swap)
        }
        (Scalar::U32, Value::Unorm8(x)) => put(out, at, &unorm8_to(x, 32).to_ne_bytes(), swap),
        (Scalar::I32, Value::Unorm8(x)) => put(out, at, &unorm8_to(x, 31).to_ne_bytes(), swap),
        (Scalar::F32, Value::Unorm8(x)) => {
            put(out, at, &(x as f32 * (1.0 / 255.0)).to_ne_bytes(), swap)
        }
        (Scalar::F16, Value::Unorm8(x)) => put(
            out,
            at,
            &float_to_half(x as f32 * (1.0 / 255.0)).to_ne_bytes(),
            swap,
        ),
        (Scalar::U8, Value::Float(f)) => put(out, at, &[float_to_unorm(f, 8) as u8], false),
        (Scalar::I8, Value::Float(f)) => put(out, at, &[float_to_snorm(f, 8) as u8], false),
        (Scalar::U16, Value::Float(f)) => {
            put(out, at, &(float_to_unorm(f, 16) as u16).to_ne_bytes(), swap)
        }
        (Scalar::I16, Value::Float(f)) => {
            put(out, at, &(float_to_snorm(f, 16) as i16).to_ne_bytes(), swap)
        }
        (Scalar::U32, Value::Float(f)) => put(out, at, &float_to_unorm(f, 32).to_ne_bytes(), swap),
        (Scalar::I32, Value::Float(f)) => put(out, at, &float_to_snorm(f, 32).to_ne_bytes(), swap),
        (Scalar::F32, Value::Float(f)) => put(out, at, &f.to_ne_bytes(), swap),
        (Scalar::F16, Value::Float(f)) => put(out, at, &float_to_half(f).to_ne_bytes(), swap),
        (Scalar::I8, Value::Index(i)) => put(out, at, &[(i & 0x7f) as u8], false),
        (Scalar::U8, Value::Index(i)) => put(out, at, &[i as u8], false),
        (Scalar::U16 | Scalar::I16, Value::Index(i)) => {
            put(out, at, &(i as u16).to_ne_bytes(), swap)
        }
        (Scalar::U32 | Scalar::I32, Value::Index(i)) => put(out, at, &i.to_ne_bytes(), swap),
        (Scalar::F32, Value::Index(i)) => put(out, at, &(i as f32).to_ne_bytes(), swap),
        (Scalar::F16, Value::Index(i)) => {
            put(out, at, &float_to_half(i as f32).to_ne_bytes(), swap)
        }
    }
}

/// Stores a packed pixel of components `v` (client order) at `off`.
pub fn store_packed(out: &mut [u8], off: usize, ty: GLenum, v: &[Value], swap: bool) {
    let Some(Type::Packed(p)) = type_of(ty) else {
        return;
    };
    let mut f = [0u32; 4];
    for (k, &b) in p.bits.iter().enumerate() {
        f[k] = match v[k] {
            Value::Unorm8(x) => unorm8_to(x, b),
            Value::Float(x) => float_to_unorm(x, b),
            Value::Index(i) => i,
        };
    }
    let w = p.pack(&f[..p.bits.len()]);
    match p.bytes {
        1 => put(out, off, &[w as u8], false),
        2 => put(out, off, &(w as u16).to_ne_bytes(), swap),
        _ => put(out, off, &w.to_ne_bytes(), swap),
    }
}

/// Single → unsigned float of 5 exponent and `mbits` (6 or 5) mantissa bits, as Mesa's
/// f32_to_uf11 / f32_to_uf10 (truncating, denormals flushed, clamped at the maximum).
pub fn float_to_ufloat(val: f32, mbits: u32) -> u32 {
    let u = val.to_bits();
    let sign = (u >> 16) & 0x8000;
    let exponent = ((u >> 23) & 0xff) as i32 - 127;
    let mantissa = u & 0x7f_ffff;
    let max = if mbits == 6 { 65024.0 } else { 64512.0 };
    if exponent == 128 {
        if mantissa != 0 {
            (31 << mbits) | 1
        } else if sign != 0 {
            0
        } else {
            31 << mbits
        }
    } else if sign != 0 {
        0
    } else if val > max {
        (30 << mbits) | ((1 << mbits) - 1)
    } else if exponent > -15 {
        (((exponent + 15) as u32) << mbits) | (mantissa >> (23 - mbits))
    } else {
        0
    }
}

/// Mesa's float3_to_rgb9e5.
pub fn float3_to_rgb9e5(rgb: [f32; 3]) -> u32 {
    let max_rgb9e5 = (511.0f32 / 512.0) * (1u32 << 16) as f32;
    let clamp = |x: f32| {
        let u = x.to_bits();
        if u > 0x7f80_0000 {
            0
        } else if u >= max_rgb9e5.to_bits() {
            max_rgb9e5.to_bits()
        } else {
            u
        }
    };
    let (rc, gc, bc) = (clamp(rgb[0]), clamp(rgb[1]), clamp(rgb[2]));
    let mut maxrgb = rc.max(gc).max(bc);
    maxrgb += maxrgb & (1 << (23 - 9));
    let exp_shared = ((maxrgb >> 23) as i32).max(-15 - 1 + 127) + 1 + 15 - 127;
    let revdenom = f32::from_bits(((127 - (exp_shared - 15 - 9) + 1) as u32) << 23);
    let m = |c: u32| {
        let v = (f32::from_bits(c) * revdenom) as i32;
        ((v & 1) + (v >> 1)) as u32
    };
    ((exp_shared as u32) << 27) | (m(bc) << 18) | (m(gc) << 9) | m(rc)
}

/// IEEE single → half, rounding to nearest even.
pub fn float_to_half(f: f32) -> u16 {
    let b = f.to_bits();
    let s = ((b >> 16) & 0x8000) as u16;
    let e = ((b >> 23) & 0xff) as i32;
    let m = b & 0x7f_ffff;
    if e == 255 {
        return s | 0x7c00 | if m != 0 { 0x200 } else { 0 };
    }
    let e2 = e - 127 + 15;
    if e2 >= 31 {
        return s | 0x7c00;
    }
    if e2 <= 0 {
        if e2 < -10 {
            return s;
        }
        let m = m | 0x80_0000;
        let shift = (14 - e2) as u32;
        let half = 1u32 << (shift - 1);
        let mut r = m >> shift;
        let rem = m & ((1 << shift) - 1);
        if rem > half || (rem == half && r & 1 == 1) {
            r += 1;
        }
        return s | r as u16;
    }
    let mut r = ((e2 as u32) << 10) | (m >> 13);
    let rem = m & 0x1fff;
    if rem > 0x1000 || (rem == 0x1000 && r & 1 == 1) {
        r += 1;
    }
    s | r as u16
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readback_conversions_match_the_probe_table() {
        // p_readpix A: BYTE (x·127+127)/255, USHORT x·257, SHORT 15-bit replication,
        // UINT x·0x01010101, INT 31-bit replication.
        assert_eq!(unorm8_to(255, 7), 127);
        assert_eq!(unorm8_to(1, 7), 0);
        assert_eq!(unorm8_to(0x80, 16), 0x8080);
        assert_eq!(unorm8_to(0x80, 15), 0x4040);
        assert_eq!(unorm8_to(0xff, 32), 0xffff_ffff);
        assert_eq!(unorm8_to(0x80, 31), 0x4040_4040);
        // Luminance 1.0 read as UINT wraps to 0 and as INT to INT_MIN.
        assert_eq!(float_to_unorm(1.0, 32), 0);
        assert_eq!(float_to_snorm(1.0, 32), i32::MIN);
        assert_eq!(float_to_unorm(1.0, 16), 65535);
    }

    #[test]
    fn halves_round_to_nearest_even() {
        assert_eq!(float_to_half(1.0), 0x3c00);
        assert_eq!(float_to_half(65504.0), 0x7bff);
        assert_eq!(float_to_half(1e6), 0x7c00);
        assert_eq!(float_to_half(2f32.powi(-24)), 0x0001);
        assert_eq!(float_to_half(-2.0), 0xc000);
    }
}
