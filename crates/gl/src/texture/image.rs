//! Texture images (GL 2.1 §3.8.1–3.8.3, §3.8.7): glTexImage1D/2D/3D, glTexSubImage,
//! glCopyTexImage / glCopyTexSubImage, glCompressedTexImage / SubImage, the proxy targets,
//! and GL_GENERATE_MIPMAP's trigger, with Mesa's checks in Mesa's order (main/teximage.c
//! `texture_error_check`, `texsubimage_error_check`, `copytexture_error_check`,
//! `compressed_texture_error_check`; sizes by llvmpipe's `llvmpipe_can_create_resource`).
//!
//! Images with a border are stored without it (`strip_texture_border`); proxies keep the
//! size and border as given.

use std::sync::Arc;

use raster::texture::{Format, Image};

use super::compressed::{generic_base_format, generic_choice, CompressedFormat, GenericChoice};
use super::object::{lock, ImageData, TexFormat, TexImage, TextureObject, TextureRef};
use super::upload::{texels, Client, Texels, Transfer};
use super::{image_target, max_levels, target_index, ImageTarget, Target};
use crate::api::list::record;
use crate::context::Context;
use crate::enums::*;
use crate::pixel::format::{check_format_and_type, is_integer_format, PixelStore};
use crate::types::*;

/// `_mesa_base_tex_format` for the internal formats fixedgl stores: the GL 1.5 formats,
/// 1–4, the generic compressed formats and the S3TC / LATC ones. Others (float, integer,
/// sRGB, RG, FXT1, ETC2 …, which Mesa also takes) are not implemented: None, so
/// GL_INVALID_VALUE.
pub fn base_internal_format(internal: GLint) -> Option<GLenum> {
    let f = internal as GLenum;
    Some(match f {
        GL_ALPHA | GL_ALPHA4 | GL_ALPHA8 | GL_ALPHA12 | GL_ALPHA16 => GL_ALPHA,
        1 | GL_LUMINANCE | GL_LUMINANCE4 | GL_LUMINANCE8 | GL_LUMINANCE12 | GL_LUMINANCE16 => {
            GL_LUMINANCE
        }
        2
        | GL_LUMINANCE_ALPHA
        | GL_LUMINANCE4_ALPHA4
        | GL_LUMINANCE6_ALPHA2
        | GL_LUMINANCE8_ALPHA8
        | GL_LUMINANCE12_ALPHA4
        | GL_LUMINANCE12_ALPHA12
        | GL_LUMINANCE16_ALPHA16 => GL_LUMINANCE_ALPHA,
        GL_INTENSITY | GL_INTENSITY4 | GL_INTENSITY8 | GL_INTENSITY12 | GL_INTENSITY16 => {
            GL_INTENSITY
        }
        3 | GL_RGB | GL_R3_G3_B2 | GL_RGB4 | GL_RGB5 | GL_RGB8 | GL_RGB10 | GL_RGB12 | GL_RGB16 => {
            GL_RGB
        }
        4 | GL_RGBA | GL_RGBA2 | GL_RGBA4 | GL_RGB5_A1 | GL_RGBA8 | GL_RGB10_A2 | GL_RGBA12
        | GL_RGBA16 => GL_RGBA,
        GL_DEPTH_COMPONENT | GL_DEPTH_COMPONENT16 | GL_DEPTH_COMPONENT24 | GL_DEPTH_COMPONENT32 => {
            GL_DEPTH_COMPONENT
        }
        _ => match CompressedFormat::from_enum(f) {
            Some(c) => c.base_format(),
            None => match generic_choice(f) {
                Some(_) => generic_base_format(f)?,
                None => return None,
            },
        },
    })
}

fn is_depth_internal(internal: GLenum) -> bool {
    base_internal_format(internal as GLint) == Some(GL_DEPTH_COMPONENT)
}

/// `_mesa_is_color_format` for the formats fixedgl knows (internal or client).
fn is_color(f: GLenum) -> bool {
    match base_internal_format(f as GLint) {
        Some(b) => b != GL_DEPTH_COMPONENT,
        None => {
            matches!(
                f,
                GL_RED | GL_GREEN | GL_BLUE | GL_RG | GL_BGR | GL_BGRA | GL_ABGR_EXT
            ) || is_integer_format(f)
        }
    }
}

/// `texture_formats_agree`.
fn formats_agree(internal: GLenum, format: GLenum) -> bool {
    let color_format = is_color(format);
    let index = format == GL_COLOR_INDEX;
    if is_color(internal) && !color_format && !index {
        return false;
    }
    let depth =
        |f: GLenum| f == GL_DEPTH_COMPONENT || is_depth_internal(f) || f == GL_DEPTH_STENCIL;
    depth(internal) == depth(format)
}

/// Bytes per texel (or per block) of the gallium format llvmpipe allocates.
fn block_bytes(f: TexFormat) -> u64 {
    use Format::*;
    match f {
        TexFormat::Compressed(c) => c.block_bytes() as u64,
        TexFormat::Plain(p) => match p {
            A8 | L8 | I8 | R3G3B2 | L4A4 => 1,
            A16 | L16 | I16 | L8A8 | Rgbx4 | Rgb5x1 | Rgba4 | Rgb5a1 | Rgb565 | Z16 => 2,
            L16A16 | Rgbx8 | Rgb10x2 | Rgba8 | Rgb10a2 | Z24x8 | Z32 => 4,
            Rgb16 | Rgba16 => 8,
        },
    }
}

/// `st_TestProxyTexImage` on llvmpipe: whether a resource of this image as level 0 (with
/// one level when the minification filter does not mipmap, else a full chain) fits in
/// LP_MAX_TEXTURE_SIZE (`llvmpipe_texture_layout`).
fn fits(t: Target, level: GLint, min_filter: GLenum, f: TexFormat, size: [u32; 3]) -> bool {
    let [mut w, mut h, mut d] = size;
    if w == 0 || h == 0 || d == 0 {
        return true;
    }
    let last = if level == 0 && matches!(min_filter, GL_LINEAR | GL_NEAREST) {
        0
    } else {
        31 - w.max(h).max(d).leading_zeros()
    };
    let compressed = matches!(f, TexFormat::Compressed(_));
    let bs = block_bytes(f);
    let slices = match t {
        Target::Cube => 6u64,
        _ => 1,
    };
    let mut total = 0u64;
    for _ in 0..=last {
        let (ax, ay) = if compressed {
            (1, 1)
        } else if t == Target::D1 {
            (4, 1)
        } else {
            (4, 4)
        };
        let (wa, ha) = (w.div_ceil(ax) * ax, h.div_ceil(ay) * ay);
        let (bx, by) = if compressed {
            (wa.div_ceil(4) as u64, ha.div_ceil(4) as u64)
        } else {
            (wa as u64, ha as u64)
        };
        let row = if compressed {
            bx * bs
        } else {
            (bx * bs).div_ceil(64) * 64
        };
        let n = if t == Target::D3 { d as u64 } else { slices };
        total += (row * by * n).div_ceil(64) * 64;
        w = (w / 2).max(1);
        h = (h / 2).max(1);
        d = (d / 2).max(1);
    }
    total <= 2 * 1024 * 1024 * 1024
}

/// `_mesa_legal_texture_dimensions` (non-power-of-two sizes are legal).
fn legal_dimensions(t: Target, level: GLint, w: GLint, h: GLint, d: GLint, border: GLint) -> bool {
    let ok = |v: GLint, max: GLint| v >= 2 * border && v <= 2 * border + max;
    match t {
        Target::D1 => ok(w, (super::MAX_TEXTURE_SIZE as GLint) >> level),
        Target::D2 => {
            let m = (super::MAX_TEXTURE_SIZE as GLint) >> level;
            ok(w, m) && ok(h, m)
        }
        Target::D3 => {
            let m = (super::MAX_3D_TEXTURE_SIZE as GLint) >> level;
            ok(w, m) && ok(h, m) && ok(d, m)
        }
        Target::Cube => {
            let m = (super::MAX_TEXTURE_SIZE as GLint) >> level;
            w == h && ok(w, m) && ok(h, m)
        }
    }
}

/// The texture target and dimensions of a glTexImage / glTexSubImage target enum.
fn legal_target(dims: u32, target: GLenum, allow_proxy: bool) -> Option<ImageTarget> {
    let it = image_target(target, dims)?;
    (allow_proxy || !it.proxy).then_some(it)
}

/// A request of glTexImage*.
#[derive(Clone, Copy)]
pub(crate) struct TexImageArgs<'a> {
    pub dims: u32,
    pub target: GLenum,
    pub level: GLint,
    pub internal: GLint,
    pub width: GLsizei,
    pub height: GLsizei,
    pub depth: GLsizei,
    pub border: GLint,
    pub format: GLenum,
    pub ty: GLenum,
    pub pixels: Option<&'a [u8]>,
}

/// A request of glTexSubImage*.
#[derive(Clone, Copy)]
pub(crate) struct SubImageArgs<'a> {
    pub dims: u32,
    pub target: GLenum,
    pub level: GLint,
    pub offset: [GLint; 3],
    pub size: [GLsizei; 3],
    pub format: GLenum,
    pub ty: GLenum,
    pub pixels: Option<&'a [u8]>,
}

/// The tightly packed copy of a client image a display list keeps (Mesa's unpack_image:
/// compiled with the unpack state of the compile, replayed with the default packing).
fn pack_for_list(
    w: GLsizei,
    h: GLsizei,
    d: GLsizei,
    format: GLenum,
    ty: GLenum,
    st: &PixelStore,
    pixels: Option<&[u8]>,
) -> Option<Vec<u8>> {
    let pixels = pixels?;
    if w <= 0 || h <= 0 || d <= 0 {
        return None;
    }
    let l = crate::pixel::format::Layout::new(w, h, format, ty, st)?;
    let dst_store = PixelStore {
        alignment: 1,
        ..PixelStore::default()
    };
    let dl = crate::pixel::format::Layout::new(w, h, format, ty, &dst_store)?;
    let c = Client {
        data: pixels,
        width: w,
        height: h,
        depth: d,
        format,
        ty,
        store: *st,
    };
    let image_stride = if st.image_height > 0 {
        st.image_height as usize
    } else {
        h as usize
    } * l.stride;
    let row_bytes = dl.stride;
    let mut out = vec![0u8; row_bytes * h as usize * d as usize];
    let _ = c.bytes();
    for z in 0..d as usize {
        for r in 0..h as usize {
            let src = (st.skip_images.max(0) as usize + z) * image_stride
                + (l.skip_rows + r) * l.stride
                + l.skip_pixels * l.pixel;
            let dst = (z * h as usize + r) * row_bytes;
            for k in 0..row_bytes {
                out[dst + k] = pixels.get(src + k).copied().unwrap_or(0);
            }
            if l.swap > 1 {
                for chunk in out[dst..dst + row_bytes].chunks_exact_mut(l.swap) {
                    chunk.reverse();
                }
            }
        }
    }
    Some(out)
}

impl Context {
    /// The object an image target names: the active unit's binding or the proxy.
    fn image_object(&self, it: ImageTarget) -> TextureRef {
        if it.proxy {
            self.texture.proxies[target_index(it.target)].clone()
        } else {
            self.bound_texture(self.texture.active_unit, it.target)
        }
    }

    /// The storage an uncompressed upload of `internal` gets (st_ChooseTextureFormat; a
    /// level above 0 takes the previous level's when that has the same internal format).
    fn choose(
        &self,
        obj: &TextureObject,
        it: ImageTarget,
        level: GLint,
        internal: GLenum,
        format: GLenum,
        ty: GLenum,
    ) -> Option<TexFormat> {
        if level > 0 {
            if let Some(prev) = obj.image(level as usize - 1, it.face) {
                if prev.width > 0 && prev.internal_format == internal {
                    return Some(prev.format);
                }
            }
        }
        if let Some(c) = CompressedFormat::from_enum(internal) {
            return Some(TexFormat::Compressed(c));
        }
        if let Some(g) = generic_choice(internal) {
            // No compression for 1D textures: the generic format's base format instead.
            let plain = |f: GLenum| raster::texture::choose_format(f, format, ty);
            return match g {
                _ if it.target == Target::D1 => {
                    plain(generic_base_format(internal)?).map(TexFormat::Plain)
                }
                GenericChoice::Plain(f) => plain(f).map(TexFormat::Plain),
                GenericChoice::Compressed(c) => Some(TexFormat::Compressed(c)),
            };
        }
        raster::texture::choose_format(internal, format, ty).map(TexFormat::Plain)
    }

    /// glTexImage*'s work: Mesa's `teximage` for uncompressed images.
    pub(crate) fn tex_image(&mut self, a: TexImageArgs<'_>, store: PixelStore) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(it) = legal_target(a.dims, a.target, true) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        // texture_error_check.
        if a.level < 0 || a.level as usize >= max_levels(it.target) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !(0..=1).contains(&a.border) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if a.width < 0 || a.height < 0 || a.depth < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let e = check_format_and_type(a.format, a.ty);
        if e != GL_NO_ERROR {
            return self.set_error(e);
        }
        let Some(base) = base_internal_format(a.internal) else {
            return self.set_error(GL_INVALID_VALUE);
        };
        let internal = a.internal as GLenum;
        if !formats_agree(internal, a.format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if base == GL_DEPTH_COMPONENT && it.target == Target::D3 {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if CompressedFormat::from_enum(internal).is_some() {
            if !matches!(it.target, Target::D2 | Target::Cube) {
                return self.set_error(GL_INVALID_ENUM);
            }
            if a.border != 0 {
                return self.set_error(GL_INVALID_OPERATION);
            }
        }
        if is_integer_format(a.format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let obj = self.image_object(it);
        let (tf, min_filter) = {
            let o = lock(&obj);
            (
                self.choose(&o, it, a.level, internal, a.format, a.ty),
                o.params.min_filter,
            )
        };
        let Some(tf) = tf else {
            return self.set_error(GL_INVALID_VALUE);
        };
        let (w, h, d) = (a.width, a.height, a.depth);
        let dims_ok = legal_dimensions(it.target, a.level, w, h, d, a.border);
        let size_ok = fits(
            it.target,
            a.level,
            min_filter,
            tf,
            [w as u32, h as u32, d as u32],
        );
        if it.proxy {
            let mut o = lock(&obj);
            o.images[a.level as usize][it.face] = (dims_ok && size_ok).then_some(TexImage {
                width: w as u32,
                height: h as u32,
                depth: d as u32,
                border: a.border as u32,
                internal_format: internal,
                base_format: base,
                format: tf,
                data: None,
            });
            return;
        }
        if !dims_ok {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !size_ok {
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        let (mut w, mut h, mut d) = (w, h, d);
        let mut st = store;
        if a.border > 0 {
            if st.row_length == 0 {
                st.row_length = w;
            }
            if st.image_height == 0 {
                st.image_height = h;
            }
            st.skip_pixels += 1;
            w -= 2;
            if h >= 3 {
                st.skip_rows += 1;
                h -= 2;
            }
            if d >= 3 {
                st.skip_images += 1;
                d -= 2;
            }
        }
        let size = [w as u32, h as u32, d as u32];
        let data = if w > 0 && h > 0 && d > 0 {
            let client = a.pixels.map(|p| Client {
                data: p,
                width: w,
                height: h,
                depth: d,
                format: a.format,
                ty: a.ty,
                store: st,
            });
            Some(self.make_image(tf, size, client.as_ref()))
        } else {
            None
        };
        let mut o = lock(&obj);
        o.images[a.level as usize][it.face] = Some(TexImage {
            width: size[0],
            height: size[1],
            depth: size[2],
            border: 0,
            internal_format: internal,
            base_format: base,
            format: tf,
            data,
        });
        o.touch();
        let gen = w > 0 && h > 0 && d > 0;
        drop(o);
        if gen {
            self.check_gen_mipmap(&obj, it, a.level);
        }
    }

    /// The texels of a new image of `size` in `tf` from `client` (zeroed without one).
    fn make_image(&self, tf: TexFormat, size: [u32; 3], client: Option<&Client<'_>>) -> ImageData {
        let t = Transfer {
            transfer: &self.pixel.transfer,
            maps: &self.pixel.maps,
        };
        match tf {
            TexFormat::Plain(f) => ImageData::Plain(Arc::new(match client {
                Some(c) => Image::new(f, size, texels(c, f, &t).source()),
                None => Image::zeroed(f, size),
            })),
            TexFormat::Compressed(c) => {
                let n = (size[0] * size[1] * size[2]) as usize;
                let rgba: Vec<[u8; 4]> = match client {
                    Some(cl) => rgba8_of(texels(cl, Format::Rgba8, &t), n),
                    None => vec![[0; 4]; n],
                };
                let blocks = super::compressed::encode(c, &rgba, size);
                compressed_data(c, blocks, size)
            }
        }
    }

    /// glTexImage1D (`pixels` None: an image of undefined contents, zero here as in Mesa).
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_1d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal: GLint,
        width: GLsizei,
        border: GLint,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        self.tex_image_dims(TexImageArgs {
            dims: 1,
            target,
            level,
            internal,
            width,
            height: 1,
            depth: 1,
            border,
            format,
            ty,
            pixels,
        });
    }

    /// glTexImage2D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal: GLint,
        width: GLsizei,
        height: GLsizei,
        border: GLint,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        self.tex_image_dims(TexImageArgs {
            dims: 2,
            target,
            level,
            internal,
            width,
            height,
            depth: 1,
            border,
            format,
            ty,
            pixels,
        });
    }

    /// glTexImage3D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_3d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal: GLint,
        width: GLsizei,
        height: GLsizei,
        depth: GLsizei,
        border: GLint,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        self.tex_image_dims(TexImageArgs {
            dims: 3,
            target,
            level,
            internal,
            width,
            height,
            depth,
            border,
            format,
            ty,
            pixels,
        });
    }

    /// Records glTexImage in a display list as Mesa does (proxy targets of its own
    /// dimension execute at once; the image is packed at compile time) or executes it.
    fn tex_image_dims(&mut self, a: TexImageArgs<'_>) {
        let proxy_now = matches!(
            (a.dims, a.target),
            (1, GL_PROXY_TEXTURE_1D) | (2, GL_PROXY_TEXTURE_2D) | (3, GL_PROXY_TEXTURE_3D)
        );
        if self.lists.recording() && !proxy_now {
            let store = self.pixel.unpack;
            let packed =
                pack_for_list(a.width, a.height, a.depth, a.format, a.ty, &store, a.pixels);
            let TexImageArgs {
                dims,
                target,
                level,
                internal,
                width,
                height,
                depth,
                border,
                format,
                ty,
                ..
            } = a;
            let cmd = move |c: &mut Context| {
                let st = PixelStore {
                    alignment: 1,
                    ..PixelStore::default()
                };
                c.tex_image(
                    TexImageArgs {
                        dims,
                        target,
                        level,
                        internal,
                        width,
                        height,
                        depth,
                        border,
                        format,
                        ty,
                        pixels: packed.as_deref(),
                    },
                    st,
                );
            };
            if self.lists.record_cold(cmd) {
                return;
            }
        }
        let store = self.pixel.unpack;
        self.tex_image(a, store);
    }

    /// glTexSubImage*'s work (texsubimage_error_check, texture_sub_image).
    pub(crate) fn tex_sub_image(&mut self, a: SubImageArgs<'_>, store: PixelStore) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(it) = legal_target(a.dims, a.target, false) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if a.level < 0 || a.level as usize >= max_levels(it.target) {
            return self.set_error(GL_INVALID_VALUE);
        }
        let [w, h, d] = a.size;
        if w < 0 || (a.dims > 1 && h < 0) || (a.dims > 2 && d < 0) {
            return self.set_error(GL_INVALID_VALUE);
        }
        let obj = self.image_object(it);
        let Some(img) = lock(&obj).image(a.level as usize, it.face).cloned() else {
            return self.set_error(GL_INVALID_OPERATION);
        };
        let e = check_format_and_type(a.format, a.ty);
        if e != GL_NO_ERROR {
            return self.set_error(e);
        }
        if !formats_agree(img.internal_format, a.format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if let Err(e) = check_sub_region(a.dims, &img, a.offset, a.size) {
            return self.set_error(e);
        }
        if is_integer_format(a.format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let Some(pixels) = a.pixels else {
            return;
        };
        if w <= 0 || h <= 0 || d <= 0 {
            return;
        }
        let client = Client {
            data: pixels,
            width: w,
            height: h,
            depth: d,
            format: a.format,
            ty: a.ty,
            store,
        };
        let off = [a.offset[0] as u32, a.offset[1] as u32, a.offset[2] as u32];
        self.store_sub_image(
            &obj,
            it,
            a.level,
            off,
            [w as u32, h as u32, d as u32],
            |c, f| {
                let t = Transfer {
                    transfer: &c.pixel.transfer,
                    maps: &c.pixel.maps,
                };
                texels(&client, f, &t)
            },
        );
        self.check_gen_mipmap(&obj, it, a.level);
    }

    /// Stores texels into a box of an existing image: plain images in place, compressed
    /// ones re-encoded from their decoded texels.
    fn store_sub_image(
        &self,
        obj: &TextureRef,
        it: ImageTarget,
        level: GLint,
        off: [u32; 3],
        size: [u32; 3],
        src: impl FnOnce(&Context, Format) -> Texels,
    ) {
        let mut o = lock(obj);
        let Some(img) = o.images[level as usize][it.face].as_mut() else {
            return;
        };
        let full = img.size();
        match (&mut img.data, img.format) {
            (Some(ImageData::Plain(i)), TexFormat::Plain(f)) => {
                let t = src(self, f);
                Arc::make_mut(i).store(off, size, t.source());
            }
            (Some(ImageData::Compressed { blocks, .. }), TexFormat::Compressed(c)) => {
                // The sub-image is block aligned (checked): its blocks are compressed anew.
                let n = (size[0] * size[1] * size[2]) as usize;
                let rgba = rgba8_of(src(self, Format::Rgba8), n);
                let mut b = (**blocks).clone();
                let bw = full[0].div_ceil(4) as usize;
                super::compressed::encode_region(
                    c,
                    &rgba,
                    size[0] as usize,
                    size[1] as usize,
                    &mut b,
                    bw,
                    off[0] as usize / 4,
                    off[1] as usize / 4,
                );
                img.data = Some(compressed_data(c, b, full));
            }
            _ => {}
        }
        o.touch();
    }

    /// glTexSubImage1D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_1d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        width: GLsizei,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        self.tex_sub_image_dims(SubImageArgs {
            dims: 1,
            target,
            level,
            offset: [xoffset, 0, 0],
            size: [width, 1, 1],
            format,
            ty,
            pixels,
        });
    }

    /// glTexSubImage2D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        yoffset: GLint,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        self.tex_sub_image_dims(SubImageArgs {
            dims: 2,
            target,
            level,
            offset: [xoffset, yoffset, 0],
            size: [width, height, 1],
            format,
            ty,
            pixels,
        });
    }

    /// glTexSubImage3D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        yoffset: GLint,
        zoffset: GLint,
        width: GLsizei,
        height: GLsizei,
        depth: GLsizei,
        format: GLenum,
        ty: GLenum,
        pixels: Option<&[u8]>,
    ) {
        self.tex_sub_image_dims(SubImageArgs {
            dims: 3,
            target,
            level,
            offset: [xoffset, yoffset, zoffset],
            size: [width, height, depth],
            format,
            ty,
            pixels,
        });
    }

    fn tex_sub_image_dims(&mut self, a: SubImageArgs<'_>) {
        if self.lists.recording() {
            let store = self.pixel.unpack;
            let [w, h, d] = a.size;
            let packed = pack_for_list(w, h, d, a.format, a.ty, &store, a.pixels);
            let SubImageArgs {
                dims,
                target,
                level,
                offset,
                size,
                format,
                ty,
                ..
            } = a;
            let cmd = move |c: &mut Context| {
                let st = PixelStore {
                    alignment: 1,
                    ..PixelStore::default()
                };
                c.tex_sub_image(
                    SubImageArgs {
                        dims,
                        target,
                        level,
                        offset,
                        size,
                        format,
                        ty,
                        pixels: packed.as_deref(),
                    },
                    st,
                );
            };
            if self.lists.record_cold(cmd) {
                return;
            }
        }
        let store = self.pixel.unpack;
        self.tex_sub_image(a, store);
    }

    /// GL_GENERATE_MIPMAP: after a change to the base level below MAX_LEVEL, levels
    /// base+1 … are regenerated (check_gen_mipmap, st_generate_mipmap; compressed images
    /// are not regenerated).
    fn check_gen_mipmap(&self, obj: &TextureRef, it: ImageTarget, level: GLint) {
        let mut o = lock(obj);
        let p = o.params;
        if !p.generate_mipmap || level != p.base_level || level >= p.max_level {
            return;
        }
        let Some(base) = o.image(level as usize, it.face).cloned() else {
            return;
        };
        let (TexFormat::Plain(_), Some(ImageData::Plain(mut src))) =
            (base.format, base.data.clone())
        else {
            return;
        };
        let max_dim = match it.target {
            Target::D3 => base.width.max(base.height).max(base.depth),
            _ => base.width.max(base.height),
        };
        let num = (p.base_level as u32 + 32 - max_dim.leading_zeros())
            .min((p.max_level as u32).saturating_add(1))
            .min(max_levels(it.target) as u32);
        for l in (level as u32 + 1)..num {
            let next = Arc::new(raster::texture::generate_level(it.target, &src));
            let [w, h, d] = next.size();
            o.images[l as usize][it.face] = Some(TexImage {
                width: w,
                height: h,
                depth: d,
                border: 0,
                internal_format: base.internal_format,
                base_format: base.base_format,
                format: base.format,
                data: Some(ImageData::Plain(next.clone())),
            });
            src = next;
        }
        o.touch();
    }

    /// glCopyTexImage*'s work: the image from the read buffer (copyteximage).
    #[allow(clippy::too_many_arguments)]
    fn copy_tex_image(
        &mut self,
        dims: u32,
        target: GLenum,
        level: GLint,
        internal: GLenum,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        border: GLint,
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(it) = legal_target(dims, target, false) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if level < 0 || level as usize >= max_levels(it.target) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if !(0..=1).contains(&border) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if (1..=4).contains(&internal) {
            return self.set_error(GL_INVALID_ENUM);
        }
        let Some(base) = base_internal_format(internal as GLint) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        let depth = base == GL_DEPTH_COMPONENT;
        let read_format = if depth { GL_DEPTH_COMPONENT } else { GL_RGBA };
        if !self.source_exists(read_format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if CompressedFormat::from_enum(internal).is_some() {
            if !matches!(it.target, Target::D2 | Target::Cube) {
                return self.set_error(GL_INVALID_ENUM);
            }
            if border != 0 {
                return self.set_error(GL_INVALID_OPERATION);
            }
        }
        if !legal_dimensions(it.target, level, width, height, 1, border) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if depth && it.target == Target::D3 {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let obj = self.image_object(it);
        let (tf, min_filter) = {
            let o = lock(&obj);
            (
                self.choose(&o, it, level, internal, 0, 0),
                o.params.min_filter,
            )
        };
        let Some(tf) = tf else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if !fits(
            it.target,
            level,
            min_filter,
            tf,
            [width as u32, height as u32, 1],
        ) {
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        let (mut x, mut y, mut w, mut h) = (x, y, width, height);
        if border > 0 {
            x += border;
            w -= 2 * border;
            if dims == 2 {
                y += border;
                h -= 2 * border;
            }
        }
        let size = [w as u32, h as u32, 1];
        let data = (w > 0 && h > 0).then(|| self.make_image(tf, size, None));
        {
            let mut o = lock(&obj);
            o.images[level as usize][it.face] = Some(TexImage {
                width: size[0],
                height: size[1],
                depth: 1,
                border: 0,
                internal_format: internal,
                base_format: base,
                format: tf,
                data,
            });
            o.touch();
        }
        if w > 0 && h > 0 {
            self.copy_from_read_buffer(&obj, it, level, [0, 0, 0], x, y, w, h);
            self.check_gen_mipmap(&obj, it, level);
        }
    }

    /// Copies the read-buffer rectangle (x, y, w, h), clipped to the buffer, into the image
    /// at `dst` (the destination moves with the clipping, `_mesa_clip_copytexsubimage`).
    #[allow(clippy::too_many_arguments)]
    fn copy_from_read_buffer(
        &mut self,
        obj: &TextureRef,
        it: ImageTarget,
        level: GLint,
        dst: [GLint; 3],
        x: GLint,
        y: GLint,
        w: GLsizei,
        h: GLsizei,
    ) {
        let (fw, fh) = {
            let i = self.fb.info();
            (i.width as GLint, i.height as GLint)
        };
        let (mut sx, mut sy, mut w, mut h) = (x, y, w, h);
        let (mut dx, mut dy) = (dst[0], dst[1]);
        if sx < 0 {
            w += sx;
            dx -= sx;
            sx = 0;
        }
        if sx + w > fw {
            w = fw - sx;
        }
        if sy < 0 {
            h += sy;
            dy -= sy;
            sy = 0;
        }
        if sy + h > fh {
            h = fh - sy;
        }
        if w <= 0 || h <= 0 {
            return;
        }
        let depth_image = matches!(
            lock(obj)
                .image(level as usize, it.face)
                .map(|i| i.base_format),
            Some(GL_DEPTH_COMPONENT)
        );
        let fb = self.framebuffer();
        let n = (w * h) as usize;
        let src = if depth_image {
            let mut v = Vec::with_capacity(n);
            for r in 0..h {
                for c in 0..w {
                    v.push(
                        fb.depth_at((sx + c) as usize, (sy + r) as usize)
                            .unwrap_or(0.0),
                    );
                }
            }
            Texels::DepthF32(v)
        } else {
            let mut v = Vec::with_capacity(n);
            for r in 0..h {
                for c in 0..w {
                    v.push(fb.rgba8_at((sx + c) as usize, (sy + r) as usize));
                }
            }
            Texels::Rgba8(v)
        };
        let off = [dx as u32, dy as u32, dst[2] as u32];
        self.store_sub_image(obj, it, level, off, [w as u32, h as u32, 1], move |_, _| {
            src
        });
    }

    /// glCopyTexImage1D.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image_1d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal: GLenum,
        x: GLint,
        y: GLint,
        width: GLsizei,
        border: GLint,
    ) {
        record!(self, move |c: &mut Context| c
            .copy_tex_image_1d(target, level, internal, x, y, width, border));
        self.copy_tex_image(1, target, level, internal, x, y, width, 1, border);
    }

    /// glCopyTexImage2D.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal: GLenum,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
        border: GLint,
    ) {
        record!(self, move |c: &mut Context| c.copy_tex_image_2d(
            target, level, internal, x, y, width, height, border
        ));
        self.copy_tex_image(2, target, level, internal, x, y, width, height, border);
    }

    /// glCopyTexSubImage*'s work (copytexsubimage_error_check, copy_texture_sub_image).
    #[allow(clippy::too_many_arguments)]
    fn copy_tex_sub_image(
        &mut self,
        dims: u32,
        target: GLenum,
        level: GLint,
        offset: [GLint; 3],
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(it) = legal_target(dims, target, false) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if level < 0 || level as usize >= max_levels(it.target) {
            return self.set_error(GL_INVALID_VALUE);
        }
        let obj = self.image_object(it);
        let Some(img) = lock(&obj).image(level as usize, it.face).cloned() else {
            return self.set_error(GL_INVALID_OPERATION);
        };
        if width < 0 || (dims > 1 && height < 0) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if let Err(e) = check_sub_region(dims, &img, offset, [width, height, 1]) {
            return self.set_error(e);
        }
        let read_format = if img.base_format == GL_DEPTH_COMPONENT {
            GL_DEPTH_COMPONENT
        } else {
            GL_RGBA
        };
        if !self.source_exists(read_format) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        self.copy_from_read_buffer(&obj, it, level, offset, x, y, width, height);
        self.check_gen_mipmap(&obj, it, level);
    }

    /// glCopyTexSubImage1D.
    pub fn copy_tex_sub_image_1d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        x: GLint,
        y: GLint,
        width: GLsizei,
    ) {
        record!(self, move |c: &mut Context| c
            .copy_tex_sub_image_1d(target, level, xoffset, x, y, width));
        self.copy_tex_sub_image(1, target, level, [xoffset, 0, 0], x, y, width, 1);
    }

    /// glCopyTexSubImage2D.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        yoffset: GLint,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
    ) {
        record!(self, move |c: &mut Context| c.copy_tex_sub_image_2d(
            target, level, xoffset, yoffset, x, y, width, height
        ));
        self.copy_tex_sub_image(2, target, level, [xoffset, yoffset, 0], x, y, width, height);
    }

    /// glCopyTexSubImage3D: into slice `zoffset`.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        yoffset: GLint,
        zoffset: GLint,
        x: GLint,
        y: GLint,
        width: GLsizei,
        height: GLsizei,
    ) {
        record!(self, move |c: &mut Context| c.copy_tex_sub_image_3d(
            target, level, xoffset, yoffset, zoffset, x, y, width, height
        ));
        self.copy_tex_sub_image(
            3,
            target,
            level,
            [xoffset, yoffset, zoffset],
            x,
            y,
            width,
            height,
        );
    }

    /// glCompressedTexImage*'s work (compressed_texture_error_check, then teximage).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn compressed_tex_image(
        &mut self,
        dims: u32,
        target: GLenum,
        level: GLint,
        internal: GLenum,
        size: [GLsizei; 3],
        border: GLint,
        image_size: GLsizei,
        data: Option<&[u8]>,
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(it) = legal_target(dims, target, true) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        let [w, h, d] = size;
        // compressed_texture_error_check.
        let Some(cf) = CompressedFormat::from_enum(internal) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if !matches!(it.target, Target::D2 | Target::Cube) {
            return self.set_error(GL_INVALID_ENUM);
        }
        if level < 0 || level as usize >= max_levels(it.target) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if w < 0 || h < 0 || d < 0 || border != 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let expected = cf.image_size(w.max(0) as u32, h.max(0) as u32, d.max(0) as u32);
        if !legal_dimensions(it.target, level, w, h, d, 0) {
            return self.set_error(GL_INVALID_VALUE);
        }
        if image_size < 0 || image_size as usize != expected {
            return self.set_error(GL_INVALID_VALUE);
        }
        let tf = TexFormat::Compressed(cf);
        let obj = self.image_object(it);
        let min_filter = lock(&obj).params.min_filter;
        let size_ok = fits(
            it.target,
            level,
            min_filter,
            tf,
            [w as u32, h as u32, d as u32],
        );
        if it.proxy {
            lock(&obj).images[level as usize][it.face] = size_ok.then(|| TexImage {
                width: w as u32,
                height: h as u32,
                depth: d as u32,
                border: 0,
                internal_format: internal,
                base_format: cf.base_format(),
                format: tf,
                data: None,
            });
            return;
        }
        if !size_ok {
            return self.set_error(GL_OUT_OF_MEMORY);
        }
        let s = [w as u32, h as u32, d as u32];
        let data = (w > 0 && h > 0 && d > 0).then(|| {
            let mut blocks = vec![0u8; expected];
            if let Some(src) = data {
                let n = src.len().min(expected);
                blocks[..n].copy_from_slice(&src[..n]);
            }
            compressed_data(cf, blocks, s)
        });
        let mut o = lock(&obj);
        o.images[level as usize][it.face] = Some(TexImage {
            width: s[0],
            height: s[1],
            depth: s[2],
            border: 0,
            internal_format: internal,
            base_format: cf.base_format(),
            format: tf,
            data,
        });
        o.touch();
    }

    /// glCompressedTexImage1D: no compressed format of Mesa's takes 1D images
    /// (GL_INVALID_ENUM).
    #[allow(clippy::too_many_arguments)]
    pub fn compressed_tex_image_1d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal: GLenum,
        width: GLsizei,
        border: GLint,
        image_size: GLsizei,
        data: Option<&[u8]>,
    ) {
        let d = data.map(|d| d.to_vec());
        record!(self, move |c: &mut Context| c.compressed_tex_image_1d(
            target,
            level,
            internal,
            width,
            border,
            image_size,
            d.as_deref()
        ));
        self.compressed_tex_image(
            1,
            target,
            level,
            internal,
            [width, 1, 1],
            border,
            image_size,
            data,
        );
    }

    /// glCompressedTexImage2D.
    #[allow(clippy::too_many_arguments)]
    pub fn compressed_tex_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal: GLenum,
        width: GLsizei,
        height: GLsizei,
        border: GLint,
        image_size: GLsizei,
        data: Option<&[u8]>,
    ) {
        if target != GL_PROXY_TEXTURE_2D {
            let d = data.map(|d| d.to_vec());
            record!(self, move |c: &mut Context| c.compressed_tex_image_2d(
                target,
                level,
                internal,
                width,
                height,
                border,
                image_size,
                d.as_deref()
            ));
        }
        self.compressed_tex_image(
            2,
            target,
            level,
            internal,
            [width, height, 1],
            border,
            image_size,
            data,
        );
    }

    /// glCompressedTexImage3D: no compressed format of Mesa's takes 3D images here.
    #[allow(clippy::too_many_arguments)]
    pub fn compressed_tex_image_3d(
        &mut self,
        target: GLenum,
        level: GLint,
        internal: GLenum,
        width: GLsizei,
        height: GLsizei,
        depth: GLsizei,
        border: GLint,
        image_size: GLsizei,
        data: Option<&[u8]>,
    ) {
        if target != GL_PROXY_TEXTURE_3D {
            let d = data.map(|d| d.to_vec());
            record!(self, move |c: &mut Context| c.compressed_tex_image_3d(
                target,
                level,
                internal,
                width,
                height,
                depth,
                border,
                image_size,
                d.as_deref()
            ));
        }
        self.compressed_tex_image(
            3,
            target,
            level,
            internal,
            [width, height, depth],
            border,
            image_size,
            data,
        );
    }

    /// glCompressedTexSubImage*'s work: whole blocks replaced in the stored data.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn compressed_tex_sub_image(
        &mut self,
        dims: u32,
        target: GLenum,
        level: GLint,
        offset: [GLint; 3],
        size: [GLsizei; 3],
        format: GLenum,
        image_size: GLsizei,
        data: Option<&[u8]>,
    ) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(it) = legal_target(dims, target, false) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if level < 0 || level as usize >= max_levels(it.target) {
            return self.set_error(GL_INVALID_VALUE);
        }
        let Some(cf) = CompressedFormat::from_enum(format) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        if !matches!(it.target, Target::D2 | Target::Cube) {
            return self.set_error(GL_INVALID_OPERATION);
        }
        let [w, h, d] = size;
        if w < 0 || h < 0 || d < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let expected = cf.image_size(w as u32, h as u32, d as u32);
        if image_size < 0 || image_size as usize != expected {
            return self.set_error(GL_INVALID_VALUE);
        }
        let obj = self.image_object(it);
        let Some(img) = lock(&obj).image(level as usize, it.face).cloned() else {
            return self.set_error(GL_INVALID_OPERATION);
        };
        if img.internal_format != format {
            return self.set_error(GL_INVALID_OPERATION);
        }
        if let Err(e) = check_sub_region(dims, &img, offset, size) {
            return self.set_error(e);
        }
        let (Some(src), true) = (data, w > 0 && h > 0 && d > 0) else {
            return;
        };
        let mut o = lock(&obj);
        let Some(img) = o.images[level as usize][it.face].as_mut() else {
            return;
        };
        if let Some(ImageData::Compressed { blocks, .. }) = &img.data {
            let mut b = (**blocks).clone();
            let bw = img.width.div_ceil(4) as usize;
            let (bx0, by0) = (offset[0] as usize / 4, offset[1] as usize / 4);
            let (nbx, nby) = ((w as usize).div_ceil(4), (h as usize).div_ceil(4));
            let bb = cf.block_bytes();
            for j in 0..nby {
                for i in 0..nbx {
                    let s = (j * nbx + i) * bb;
                    let dpos = ((by0 + j) * bw + bx0 + i) * bb;
                    for k in 0..bb {
                        if let (Some(&v), Some(slot)) = (src.get(s + k), b.get_mut(dpos + k)) {
                            *slot = v;
                        }
                    }
                }
            }
            let s = img.size();
            img.data = Some(compressed_data(cf, b, s));
        }
        o.touch();
    }

    /// glCompressedTexSubImage1D.
    #[allow(clippy::too_many_arguments)]
    pub fn compressed_tex_sub_image_1d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        width: GLsizei,
        format: GLenum,
        image_size: GLsizei,
        data: Option<&[u8]>,
    ) {
        let d = data.map(|d| d.to_vec());
        record!(self, move |c: &mut Context| c.compressed_tex_sub_image_1d(
            target,
            level,
            xoffset,
            width,
            format,
            image_size,
            d.as_deref()
        ));
        self.compressed_tex_sub_image(
            1,
            target,
            level,
            [xoffset, 0, 0],
            [width, 1, 1],
            format,
            image_size,
            data,
        );
    }

    /// glCompressedTexSubImage2D.
    #[allow(clippy::too_many_arguments)]
    pub fn compressed_tex_sub_image_2d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        yoffset: GLint,
        width: GLsizei,
        height: GLsizei,
        format: GLenum,
        image_size: GLsizei,
        data: Option<&[u8]>,
    ) {
        let d = data.map(|d| d.to_vec());
        record!(self, move |c: &mut Context| c.compressed_tex_sub_image_2d(
            target,
            level,
            xoffset,
            yoffset,
            width,
            height,
            format,
            image_size,
            d.as_deref()
        ));
        self.compressed_tex_sub_image(
            2,
            target,
            level,
            [xoffset, yoffset, 0],
            [width, height, 1],
            format,
            image_size,
            data,
        );
    }

    /// glCompressedTexSubImage3D.
    #[allow(clippy::too_many_arguments)]
    pub fn compressed_tex_sub_image_3d(
        &mut self,
        target: GLenum,
        level: GLint,
        xoffset: GLint,
        yoffset: GLint,
        zoffset: GLint,
        width: GLsizei,
        height: GLsizei,
        depth: GLsizei,
        format: GLenum,
        image_size: GLsizei,
        data: Option<&[u8]>,
    ) {
        let d = data.map(|d| d.to_vec());
        record!(self, move |c: &mut Context| c.compressed_tex_sub_image_3d(
            target,
            level,
            xoffset,
            yoffset,
            zoffset,
            width,
            height,
            depth,
            format,
            image_size,
            d.as_deref()
        ));
        self.compressed_tex_sub_image(
            3,
            target,
            level,
            [xoffset, yoffset, zoffset],
            [width, height, depth],
            format,
            image_size,
            data,
        );
    }

    /// Uploads an [`image::RgbaImage`] (top row first) as level `level` of the 2D texture
    /// bound to the active unit, in `internal` format: glTexImage2D with the rows in GL's
    /// bottom-first order, GL_RGBA / GL_UNSIGNED_BYTE, tightly packed. A safe form for Rust
    /// callers; the current unpack state does not apply.
    pub fn tex_image_2d_rgba(&mut self, level: GLint, internal: GLint, img: &image::RgbaImage) {
        let (w, h) = img.dimensions();
        let row = w as usize * 4;
        let raw = img.as_raw();
        let mut flipped = Vec::with_capacity(raw.len());
        for r in (0..h as usize).rev() {
            flipped.extend_from_slice(&raw[r * row..(r + 1) * row]);
        }
        let st = PixelStore {
            alignment: 1,
            ..PixelStore::default()
        };
        let saved = std::mem::replace(&mut self.pixel.unpack, st);
        self.tex_image_2d(
            GL_TEXTURE_2D,
            level,
            internal,
            w as GLsizei,
            h as GLsizei,
            0,
            GL_RGBA,
            GL_UNSIGNED_BYTE,
            Some(&flipped),
        );
        self.pixel.unpack = saved;
    }
}

/// error_check_subtexture_dimensions for an image stored without border (block-aligned
/// offsets and sizes for compressed images).
fn check_sub_region(
    dims: u32,
    img: &TexImage,
    offset: [GLint; 3],
    size: [GLsizei; 3],
) -> Result<(), GLenum> {
    let b = img.border as GLint;
    let [x, y, z] = offset;
    let [w, h, d] = size;
    if x < -b || x as i64 + w as i64 > img.width as i64 {
        return Err(GL_INVALID_VALUE);
    }
    if dims > 1 && (y < -b || y as i64 + h as i64 > img.height as i64) {
        return Err(GL_INVALID_VALUE);
    }
    if dims > 2 && (z < -b || z as i64 + d as i64 > img.depth as i64) {
        return Err(GL_INVALID_VALUE);
    }
    if let TexFormat::Compressed(_) = img.format {
        if x % 4 != 0 || (dims > 1 && y % 4 != 0) {
            return Err(GL_INVALID_OPERATION);
        }
        if w % 4 != 0 && x + w != img.width as GLint {
            return Err(GL_INVALID_OPERATION);
        }
        if dims > 1 && h % 4 != 0 && y + h != img.height as GLint {
            return Err(GL_INVALID_OPERATION);
        }
    }
    Ok(())
}

/// The stored and decoded forms of compressed blocks.
fn compressed_data(c: CompressedFormat, blocks: Vec<u8>, size: [u32; 3]) -> ImageData {
    let rgba = c.decode(&blocks, size[0], size[1], size[2]);
    let decoded = Image::new(
        c.decoded_format(),
        size,
        raster::texture::Source::Rgba8(&rgba),
    );
    ImageData::Compressed {
        blocks: Arc::new(blocks),
        decoded: Arc::new(decoded),
    }
}

/// 8-bit RGBA texels of `t` (the encoder's input).
fn rgba8_of(t: Texels, n: usize) -> Vec<[u8; 4]> {
    match t {
        Texels::Rgba8(v) => v,
        Texels::RgbaF32(v) => v
            .iter()
            .map(|p| p.map(crate::convert::float_to_ubyte))
            .collect(),
        Texels::Rgba16(v) => v.iter().map(|p| p.map(|c| (c >> 8) as u8)).collect(),
        Texels::Raw(v) => v.iter().map(|p| p.map(|c| c as u8)).collect(),
        Texels::DepthF32(_) => vec![[0; 4]; n],
    }
}
