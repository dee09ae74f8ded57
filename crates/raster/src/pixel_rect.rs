//! Which window pixels a zoomed pixel rectangle covers and which image texel each shows
//! (GL 2.1 §3.6.4 glPixelZoom), as llvmpipe draws glDrawPixels / glCopyPixels: a textured
//! quad through the draw module's viewport and clipper, llvmpipe's 1/256 snapping and tie
//! rule, f32 texture-coordinate planes and nearest sampling. A port of the reference model
//! `pixel_model.h` of docs/probes/pixel-path (16000/16000 random draws and 2000/2000
//! random copies bit-exact on llvmpipe). With zoom (1, 1) the mapping is exact: pixel
//! (x + i, y + j) shows texel (i, j).

use crate::convert::fma_f32;

#[derive(Clone, Copy, Debug)]
struct Vert {
    x: f32,
    /// Window y, y down.
    yd: f32,
    s: f32,
    t: f32,
}

#[derive(Clone, Copy, Debug)]
struct Tri {
    fx: [i64; 3],
    fy: [i64; 3],
    ccw: bool,
    a0: [f32; 2],
    dadx: [f32; 2],
    dady: [f32; 2],
    valid: bool,
}

fn snap(v: f32) -> i64 {
    ((v - 0.5) * 256.0).round_ties_even() as i64
}

impl Tri {
    fn setup(a: &Vert, b: &Vert, c: &Vert, fbh: i32) -> Tri {
        let v = [a, b, c];
        let mut fx = [0i64; 3];
        let mut fy = [0i64; 3];
        for i in 0..3 {
            fx[i] = snap(v[i].x);
            fy[i] = (fbh as i64 - 1) * 256 - snap(v[i].yd);
        }
        let area = (fx[1] - fx[0]) * (fy[2] - fy[0]) - (fx[2] - fx[0]) * (fy[1] - fy[0]);
        let ccw = area > 0;
        // Plane set-up in the order llvmpipe receives the vertices.
        let (o0, o1, o2) = if ccw {
            (v[0], v[1], v[2])
        } else {
            (v[1], v[0], v[2])
        };
        let dx01 = o0.x - o1.x;
        let dy01 = o0.yd - o1.yd;
        let dx20 = o2.x - o0.x;
        let dy20 = o2.yd - o0.yd;
        let e = dx01 * dy20;
        let f = dy01 * dx20;
        let ooa = 1.0 / (e - f);
        let x0c = o0.x - 0.5;
        let y0c = o0.yd - 0.5;
        let (dy20_ooa, dy01_ooa, dx20_ooa, dx01_ooa) =
            (dy20 * ooa, dy01 * ooa, dx20 * ooa, dx01 * ooa);
        let mut t = Tri {
            fx,
            fy,
            ccw,
            a0: [0.0; 2],
            dadx: [0.0; 2],
            dady: [0.0; 2],
            valid: area != 0,
        };
        for k in 0..2 {
            let pick = |v: &Vert| if k == 1 { v.t } else { v.s };
            let (a0v, a1v, a2v) = (pick(o0), pick(o1), pick(o2));
            let da01 = a0v - a1v;
            let da20 = a2v - a0v;
            let dadx = da01 * dy20_ooa - da20 * dy01_ooa;
            let dady = da20 * dx01_ooa - da01 * dx20_ooa;
            t.dadx[k] = dadx;
            t.dady[k] = dady;
            t.a0[k] = a0v - (dadx * x0c + dady * y0c);
        }
        t
    }

    /// Whether GL pixel (i, j) (y up) is covered (left/bottom edges inclusive).
    fn covers(&self, i: i32, j: i32) -> bool {
        if !self.valid {
            return false;
        }
        let (px, py) = (i as i64 * 256, j as i64 * 256);
        let idx = if self.ccw { [0, 1, 2] } else { [0, 2, 1] };
        for k in 0..3 {
            let (a, b) = (idx[k], idx[(k + 1) % 3]);
            let dx = self.fx[b] - self.fx[a];
            let dy = self.fy[b] - self.fy[a];
            let e = dx * (py - self.fy[a]) - dy * (px - self.fx[a]);
            if e < 0 {
                return false;
            }
            if e == 0 && !(dy < 0 || (dy == 0 && dx > 0)) {
                return false;
            }
        }
        true
    }
}

/// A clip-space vertex of the quad (w = 1) with its window position and texcoords.
#[derive(Clone, Copy, Debug)]
struct ClipVert {
    c: [f32; 4],
    v: Vert,
}

fn dot4(a: &[f32; 4], b: &[f32; 4]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

#[derive(Clone, Copy)]
struct Viewport {
    sx: f32,
    tx: f32,
    sy: f32,
    ty: f32,
}

/// draw_pipe_clip.c interp(): dst = out + t·(in − out); window from the unfused viewport.
fn interp(t: f32, out: &ClipVert, inn: &ClipVert, vp: Viewport) -> ClipVert {
    let c: [f32; 4] = std::array::from_fn(|i| out.c[i] + t * (inn.c[i] - out.c[i]));
    let oow = 1.0 / c[3];
    ClipVert {
        c,
        v: Vert {
            x: c[0] * oow * vp.sx + vp.tx,
            yd: c[1] * oow * vp.sy + vp.ty,
            s: out.v.s + t * (inn.v.s - out.v.s),
            t: out.v.t + t * (inn.v.t - out.v.t),
        },
    }
}

fn clipmask(c: &[f32; 4]) -> u32 {
    let mut m = 0;
    if c[0] > c[3] {
        m |= 1;
    }
    if 0.0 > c[0] + c[3] {
        m |= 2;
    }
    if c[1] > c[3] {
        m |= 4;
    }
    if 0.0 > c[1] + c[3] {
        m |= 8;
    }
    m
}

/// A pixel rectangle drawn at (x, y) = (lroundf(rp.x), lroundf(rp.y)) with `width`×`height`
/// texels and zoom (zx, zy) in a framebuffer `fbw`×`fbh`.
#[derive(Clone, Debug)]
pub struct PixelRect {
    fbw: i32,
    fbh: i32,
    pub x: i32,
    pub y: i32,
    width: i32,
    height: i32,
    zoom1: bool,
    tris: Vec<Tri>,
}

impl PixelRect {
    /// The rectangle of glDrawPixels at raster position (rpx, rpy).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        fbw: i32,
        fbh: i32,
        rpx: f32,
        rpy: f32,
        width: i32,
        height: i32,
        zx: f32,
        zy: f32,
    ) -> Self {
        Self::with_t(fbw, fbh, rpx, rpy, width, height, zx, zy, false)
    }

    /// The rectangle of glCopyPixels: the same quad with t inverted (its source texture is
    /// copied top row first), so the source row is `height − 1 − row` of [`PixelRect::texel`].
    #[allow(clippy::too_many_arguments)]
    pub fn new_copy(
        fbw: i32,
        fbh: i32,
        rpx: f32,
        rpy: f32,
        width: i32,
        height: i32,
        zx: f32,
        zy: f32,
    ) -> Self {
        Self::with_t(fbw, fbh, rpx, rpy, width, height, zx, zy, true)
    }

    #[allow(clippy::too_many_arguments)]
    fn with_t(
        fbw: i32,
        fbh: i32,
        rpx: f32,
        rpy: f32,
        width: i32,
        height: i32,
        zx: f32,
        zy: f32,
        invert_t: bool,
    ) -> Self {
        let x = lround(rpx);
        let y = lround(rpy);
        let mut r = PixelRect {
            fbw,
            fbh,
            x,
            y,
            width,
            height,
            zoom1: zx == 1.0 && zy == 1.0,
            tris: Vec::new(),
        };
        if r.zoom1 || width <= 0 || height <= 0 {
            return r;
        }
        let x0 = x as f32;
        let x1 = x as f32 + width as f32 * zx;
        let y0 = y as f32;
        let y1 = y as f32 + height as f32 * zy;
        let (fw, fh) = (fbw as f32, fbh as f32);
        let cx0 = x0 / fw * 2.0 - 1.0;
        let cx1 = x1 / fw * 2.0 - 1.0;
        let cy0 = y0 / fh * 2.0 - 1.0;
        let cy1 = y1 / fh * 2.0 - 1.0;
        let vp = Viewport {
            sx: fw * 0.5,
            tx: 0.5 * fw,
            sy: fh * -0.5,
            ty: 0.5 * fh,
        };
        let cc = [[cx0, cy1], [cx1, cy1], [cx1, cy0], [cx0, cy0]];
        let mut st = [[0.0f32, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]];
        if invert_t {
            for s in st.iter_mut() {
                s[1] = 1.0 - s[1];
            }
        }
        let q: [ClipVert; 4] = std::array::from_fn(|i| ClipVert {
            c: [cc[i][0], cc[i][1], 0.0, 1.0],
            v: Vert {
                x: fma_f32(cc[i][0], vp.sx, vp.tx),
                yd: fma_f32(cc[i][1], vp.sy, vp.ty),
                s: st[i][0],
                t: st[i][1],
            },
        });
        r.clip_tri(&q[0], &q[1], &q[2], vp);
        r.clip_tri(&q[0], &q[2], &q[3], vp);
        r
    }

    /// One triangle of the quad through draw's clip stage (do_clip_tri + emit_poly).
    fn clip_tri(&mut self, a: &ClipVert, b: &ClipVert, c: &ClipVert, vp: Viewport) {
        const PLANES: [[f32; 4]; 4] = [
            [-1.0, 0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0, 1.0],
            [0.0, -1.0, 0.0, 1.0],
            [0.0, 1.0, 0.0, 1.0],
        ];
        let (ma, mb, mc) = (clipmask(&a.c), clipmask(&b.c), clipmask(&c.c));
        let mut mask = ma | mb | mc;
        if mask == 0 {
            self.tris.push(Tri::setup(&a.v, &b.v, &c.v, self.fbh));
            return;
        }
        if ma & mb & mc != 0 {
            return;
        }
        let mut poly: Vec<ClipVert> = vec![*a, *b, *c];
        while mask != 0 && poly.len() >= 3 {
            let p = mask.trailing_zeros() as usize;
            mask &= !(1 << p);
            let n = poly.len();
            let mut out = Vec::with_capacity(n + 1);
            let mut prev = poly[0];
            let mut dp_prev = dot4(&prev.c, &PLANES[p]);
            for i in 1..=n {
                let v = poly[i % n];
                let dp = dot4(&v.c, &PLANES[p]);
                let diff = if dp_prev >= 0.0 {
                    out.push(prev);
                    dp < 0.0
                } else {
                    dp >= 0.0
                };
                if diff {
                    let denom = dp - dp_prev;
                    let nv = if dp < 0.0 {
                        if -dp < dp_prev {
                            interp(dp / denom, &v, &prev, vp)
                        } else {
                            interp(-dp_prev / denom, &prev, &v, vp)
                        }
                    } else if -dp_prev < dp {
                        interp(-dp_prev / denom, &prev, &v, vp)
                    } else {
                        interp(dp / denom, &v, &prev, vp)
                    };
                    out.push(nv);
                }
                prev = v;
                dp_prev = dp;
            }
            poly = out;
        }
        for i in 2..poly.len() {
            self.tris
                .push(Tri::setup(&poly[i - 1].v, &poly[i].v, &poly[0].v, self.fbh));
        }
    }

    /// The texel (column, row) window pixel (i, j) shows, or None when it is not covered.
    pub fn texel(&self, i: i32, j: i32) -> Option<(i32, i32)> {
        if i < 0 || j < 0 || i >= self.fbw || j >= self.fbh {
            return None;
        }
        if self.zoom1 {
            let (c, r) = (i - self.x, j - self.y);
            return (c >= 0 && r >= 0 && c < self.width && r < self.height).then_some((c, r));
        }
        for t in &self.tris {
            if !t.covers(i, j) {
                continue;
            }
            let xd = i as f32;
            let yd = (self.fbh - 1 - j) as f32;
            let s = fma_f32(t.dady[0], yd, fma_f32(t.dadx[0], xd, t.a0[0]));
            let tt = fma_f32(t.dady[1], yd, fma_f32(t.dadx[1], xd, t.a0[1]));
            let c = ((s * self.width as f32).floor() as i32).clamp(0, self.width - 1);
            let r = ((tt * self.height as f32).floor() as i32).clamp(0, self.height - 1);
            return Some((c, r));
        }
        None
    }

    /// Window pixels that may be covered: (x0, y0, x1, y1), exclusive upper bounds, inside
    /// the framebuffer.
    pub fn bounds(&self) -> (i32, i32, i32, i32) {
        let (x0, y0, x1, y1) = if self.zoom1 {
            (self.x, self.y, self.x + self.width, self.y + self.height)
        } else {
            let mut b = (i32::MAX, i32::MAX, i32::MIN, i32::MIN);
            for t in &self.tris {
                for k in 0..3 {
                    let x = (t.fx[k] as f64 / 256.0).floor() as i32;
                    let y = (t.fy[k] as f64 / 256.0).floor() as i32;
                    b.0 = b.0.min(x - 1);
                    b.1 = b.1.min(y - 1);
                    b.2 = b.2.max(x + 2);
                    b.3 = b.3.max(y + 2);
                }
            }
            b
        };
        (x0.max(0), y0.max(0), x1.min(self.fbw), y1.min(self.fbh))
    }
}

/// C's lroundf: round half away from zero (saturating outside i32).
pub fn lround(v: f32) -> i32 {
    let r = v.round();
    if r.is_nan() {
        0
    } else {
        r.clamp(i32::MIN as f32, i32::MAX as f32) as i32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zoom_one_is_texel_exact() {
        let r = PixelRect::new(16, 16, 3.4, 5.5, 4, 2, 1.0, 1.0);
        assert_eq!((r.x, r.y), (3, 6));
        assert_eq!(r.texel(3, 6), Some((0, 0)));
        assert_eq!(r.texel(6, 7), Some((3, 1)));
        assert_eq!(r.texel(7, 7), None);
    }

    #[test]
    fn zoom_two_doubles_each_texel() {
        let r = PixelRect::new(64, 64, 10.0, 10.0, 3, 2, 2.0, 2.0);
        for j in 10..14 {
            for i in 10..16 {
                assert_eq!(
                    r.texel(i, j),
                    Some(((i - 10) / 2, (j - 10) / 2)),
                    "({i},{j})"
                );
            }
        }
        assert_eq!(r.texel(16, 10), None);
        assert_eq!(r.texel(10, 14), None);
        let (x0, y0, x1, y1) = r.bounds();
        assert!(x0 <= 10 && y0 <= 10 && x1 >= 16 && y1 >= 14);
    }

    #[test]
    fn negative_zoom_mirrors() {
        let r = PixelRect::new(64, 64, 20.0, 10.0, 4, 1, -1.0, 1.0);
        // x runs from 20 down to 16: pixel 19 shows texel 0.
        assert_eq!(r.texel(19, 10), Some((0, 0)));
        assert_eq!(r.texel(16, 10), Some((3, 0)));
        assert_eq!(r.texel(20, 10), None);
    }
}
