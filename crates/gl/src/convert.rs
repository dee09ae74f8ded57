//! Number conversions (GL 2.1 §2.1.2, table 2.9; mesa-behaviour.md §3).
//!
//! Signed integers use the old GL formula (2c + 1) / (2^b − 1), which Mesa 22.3.6 applies to
//! glColor*, glNormal* and the integer glLight/glMaterial/glLightModel forms.

/// Unsigned byte c → c / 255.
pub fn ubyte_to_float(c: u8) -> f32 {
    c as f32 / 255.0
}
/// Unsigned short c → c · (1/65535), as Mesa's USHORT_TO_FLOAT (257 → 0.003921568).
pub fn ushort_to_float(c: u16) -> f32 {
    c as f32 * (1.0 / 65535.0)
}
/// Unsigned int c → c / (2^32 − 1).
pub fn uint_to_float(c: u32) -> f32 {
    (c as f64 / 4294967295.0) as f32
}
/// Signed byte c → (2c + 1) · (1/255), as Mesa's BYTE_TO_FLOAT (100 → 0.7882354).
pub fn byte_to_float(c: i8) -> f32 {
    (2.0 * c as f32 + 1.0) * (1.0 / 255.0)
}
/// Signed short c → (2c + 1) · (1/65535), as Mesa's SHORT_TO_FLOAT.
pub fn short_to_float(c: i16) -> f32 {
    (2.0 * c as f32 + 1.0) * (1.0 / 65535.0)
}
/// Unorm8 colour-buffer value → float for glReadPixels: c · (1/255), as gallium's unpack
/// (204 → 0.8000001).
pub fn unorm8_to_float(c: u8) -> f32 {
    c as f32 * (1.0 / 255.0)
}
/// Signed int c → (2c + 1) / (2^32 − 1).
pub fn int_to_float(c: i32) -> f32 {
    ((2.0 * c as f64 + 1.0) / 4294967295.0) as f32
}
/// Float → signed int for glGet*iv of colours and other normalized values: Mesa's
/// FLOAT_TO_INT, (GLint)(2147483647.0 · f), truncating (−1 → −2147483647, 0.5 → 1073741823).
/// Values outside [−1, 1] overflow as on x86 (1.5 → INT_MIN, p_rastpos).
pub fn float_to_int(f: f32) -> i32 {
    c_to_i32(2147483647.0 * f as f64)
}

/// C's `(int)` of a double as x86-64 computes it (cvttsd2si): truncation, and INT_MIN for
/// NaN and values outside the int range.
pub fn c_to_i32(v: f64) -> i32 {
    if v.is_nan() || v >= 2147483648.0 || v <= -2147483649.0 {
        i32::MIN
    } else {
        v as i32
    }
}

/// C's `(unsigned)` of a double as gcc compiles it for x86-64 (a 64-bit truncating
/// conversion whose low 32 bits are kept): values of 2^32 and above wrap, and NaN or values
/// beyond the 64-bit range give 0.
pub fn c_to_u32(v: f64) -> u32 {
    const TWO_63: f64 = 9_223_372_036_854_775_808.0;
    if v.is_nan() || !(-TWO_63..TWO_63).contains(&v) {
        0
    } else {
        v as i64 as u32
    }
}
/// Float colour → unorm8 at the colour-buffer write: lrintf(clamp01(c) · 255).
pub fn float_to_ubyte(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
}
/// Float → unorm16: lrintf(clamp01(c) · 65535) (0.5 → 32768).
pub fn float_to_ushort(c: f32) -> u16 {
    (c.clamp(0.0, 1.0) * 65535.0).round_ties_even() as u16
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signed_conversions_follow_the_old_formula() {
        // mesa-behaviour.md §3: glNormal3b(0) gives 1/255; glColor4b(64) gives 0.50588.
        assert_eq!(byte_to_float(0), 1.0 / 255.0);
        assert!((byte_to_float(64) - 0.50588).abs() < 1e-5);
        assert_eq!(byte_to_float(127), 1.0);
        assert_eq!(byte_to_float(-128), -1.0);
        // §2: INT_MAX → 1, 2^30 → 0.5, 0 → 2.33e-10, −INT_MAX → −1.
        assert_eq!(int_to_float(i32::MAX), 1.0);
        assert!((int_to_float(1 << 30) - 0.5).abs() < 1e-7);
        assert!((int_to_float(0) - 2.33e-10).abs() < 1e-12);
        assert_eq!(int_to_float(-i32::MAX), -1.0);
    }

    #[test]
    fn unorm_writes_round_half_to_even() {
        // mesa-behaviour.md §3: lrintf(clamp01(c)·255f); 16-bit 0.5 → 32768.
        assert_eq!(float_to_ubyte(0.5), 128); // 127.5 → 128 (even)
        assert_eq!(float_to_ubyte(1.5 / 255.0), 2);
        assert_eq!(float_to_ubyte(2.5 / 255.0), 2);
        assert_eq!(float_to_ubyte(-0.3), 0);
        assert_eq!(float_to_ubyte(1.7), 255);
        assert_eq!(float_to_ushort(0.5), 32768);
        for c in 0..=255u8 {
            assert_eq!(float_to_ubyte(ubyte_to_float(c)), c);
        }
    }
}
