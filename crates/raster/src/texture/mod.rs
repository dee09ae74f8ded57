//! llvmpipe's texture storage and sampling arithmetic (Mesa 22.3.6, gallivm
//! lp_bld_sample*.c), bit for bit: what a GL 1.x fixed-function fragment shader gets from a
//! texture lookup. No GL API state lives here: the gl crate keeps texture objects and calls
//! [`choose_format`], [`Image`], [`completeness`], [`Resource`] and [`Sampler::from_gl`]; the
//! fragment pipeline calls [`Unit::sample_quad`] (or [`sample_quad`]) per 2×2 quad.
//!
//! The rules and their evidence are in docs/mesa-findings.md ("Texture sampling") and the
//! reference model crates/raster/tests/texture_model/ref_sample.c, against which
//! tests/texture_diff.rs checks this port bit for bit.
//!
//! * [`format`]: storage formats, st_choose_format, reported sizes.
//! * [`image`]: one image in its storage format, upload and read-back conversions.
//! * [`sampler`]: gallium sampler state from GL parameters.
//! * [`sample`]: coordinates → RGBA for a quad (AoS 8-bit and SoA float paths, LOD, wraps,
//!   cube faces, shadow compare).
//! * [`mipmap`]: GL_GENERATE_MIPMAP's downsampling.

pub mod format;
mod gl;
pub mod image;
pub mod mipmap;
pub mod sample;
pub mod sampler;

use std::sync::Arc;

pub use format::{choose_format, BaseFormat, Format, Sizes, Swizzle};
pub use image::{Image, Source};
pub use mipmap::{generate_level, generation_is_verified};
pub use sample::{sample_quad, uses_aos, Unit};
pub use sampler::{CompareFunc, Filter, GlSamplerParams, MipFilter, Sampler, Wrap};

/// Levels llvmpipe allows for 1D, 2D and cube textures (LP_MAX_TEXTURE_2D_LEVELS); 3D allows
/// [`MAX_LEVELS_3D`].
pub const MAX_LEVELS: usize = 15;
/// Levels llvmpipe allows for 3D textures (LP_MAX_TEXTURE_3D_LEVELS).
pub const MAX_LEVELS_3D: usize = 12;

/// Texture target.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    D1,
    D2,
    D3,
    Cube,
}

impl Target {
    /// Number of faces per level (6 for cube maps).
    pub const fn faces(self) -> usize {
        match self {
            Target::Cube => 6,
            _ => 1,
        }
    }

    /// Texel dimensions of an image: 1, 2 or 3 (a cube face is 2D).
    pub const fn dims(self) -> usize {
        match self {
            Target::D1 => 1,
            Target::D2 | Target::Cube => 2,
            Target::D3 => 3,
        }
    }

    /// Levels llvmpipe allows for this target (`_mesa_max_texture_levels`).
    pub const fn max_levels(self) -> usize {
        match self {
            Target::D3 => MAX_LEVELS_3D,
            _ => MAX_LEVELS,
        }
    }

    /// Which of the interpolated (s, t, r, q) a lookup reads, so that the caller interpolates
    /// only those. q is always read (the fixed-function shader projects every lookup). With a
    /// depth compare the reference comes from the coordinate after the last texel coordinate:
    /// r for 2D but **t for 1D** (ff_fragment_shader.cpp; FINDINGS §1).
    pub const fn used_coords(self, compare: bool) -> [bool; 4] {
        match self {
            Target::D1 => [true, compare, false, true],
            Target::D2 => [true, true, compare, true],
            Target::D3 | Target::Cube => [true, true, true, true],
        }
    }
}

/// `max(1, size >> level)` (u_minify).
#[inline]
pub const fn minify(size: u32, level: u32) -> u32 {
    let v = if level >= 32 { 0 } else { size >> level };
    if v < 1 {
        1
    } else {
        v
    }
}

/// What the completeness test needs of one GL texture image: its size (border stripped) and
/// the internal format the application asked for (GL_TEXTURE_INTERNAL_FORMAT).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageDesc {
    pub size: [u32; 3],
    pub internal_format: u32,
}

/// Result of Mesa's completeness test (main/texobj.c _mesa_test_texobj_completeness).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Completeness {
    /// The base level is usable (exists, non-empty; cube faces consistent).
    pub base_complete: bool,
    /// Every level from BASE_LEVEL to `max_level` is present and consistent.
    pub mipmap_complete: bool,
    /// `_MaxLevel = min(MAX_LEVEL, BASE_LEVEL + log2(max base dim), max levels − 1)`
    /// (meaningful when `base_complete`).
    pub max_level: u32,
}

impl Completeness {
    /// Whether sampling with this minification filter (GL enum) may use the texture
    /// (_mesa_is_texture_complete). An incomplete texture disables its unit.
    pub fn complete_for(&self, min_filter: u32) -> bool {
        if matches!(min_filter, gl::NEAREST | gl::LINEAR) {
            self.base_complete
        } else {
            self.mipmap_complete
        }
    }

    /// The sampler view's last level (st_finalize_texture's lastLevel): `max_level` when the
    /// mipmap is complete, else BASE_LEVEL.
    pub fn last_level(&self, base_level: u32) -> u32 {
        if self.mipmap_complete {
            self.max_level
        } else {
            base_level
        }
    }
}

/// Mesa's completeness test over the images `image(level, face)` of a texture object with
/// GL_TEXTURE_BASE_LEVEL `base_level` and GL_TEXTURE_MAX_LEVEL `max_level`.
pub fn completeness(
    target: Target,
    base_level: i32,
    max_level: i32,
    image: impl Fn(u32, usize) -> Option<ImageDesc>,
) -> Completeness {
    let mut c = Completeness {
        base_complete: true,
        mipmap_complete: true,
        max_level: 0,
    };
    let base_incomplete = Completeness {
        base_complete: false,
        mipmap_complete: false,
        max_level: 0,
    };
    // MAX_TEXTURE_LEVELS (main/config.h) bounds BASE_LEVEL for every target.
    if base_level < 0 || base_level >= MAX_LEVELS as i32 {
        return base_incomplete;
    }
    if max_level < base_level {
        c.mipmap_complete = false;
        return c;
    }
    let base = base_level as u32;
    let Some(bimg) = image(base, 0) else {
        return base_incomplete;
    };
    if bimg.size.contains(&0) {
        return base_incomplete;
    }
    let max_levels = target.max_levels() as i32;
    let [w0, h0, d0] = bimg.size;
    let top = match target {
        Target::D1 | Target::Cube => w0,
        Target::D2 => w0.max(h0),
        Target::D3 => w0.max(h0).max(d0),
    };
    // _mesa_get_tex_max_num_levels
    let num_levels = 31 - top.leading_zeros() as i32 + 1;
    let max = max_level
        .min(base_level + num_levels - 1)
        .min(max_levels - 1);
    c.max_level = max.max(0) as u32;
    if target == Target::Cube {
        for face in 1..6 {
            match image(base, face) {
                Some(f) if f.size[0] == w0 && f.internal_format == bimg.internal_format => {}
                _ => return base_incomplete,
            }
        }
    }
    if base_level > max {
        c.mipmap_complete = false;
        return c;
    }
    let (mut w, mut h, mut d) = (w0, h0, d0);
    for i in base_level + 1..max_levels {
        w = if w > 1 { w / 2 } else { w };
        h = if h > 1 { h / 2 } else { h };
        d = if d > 1 { d / 2 } else { d };
        if i <= max {
            for face in 0..target.faces() {
                match image(i as u32, face) {
                    Some(img)
                        if img.internal_format == bimg.internal_format && img.size == [w, h, d] => {
                    }
                    _ => {
                        c.mipmap_complete = false;
                        return c;
                    }
                }
            }
        }
        if w == 1 && h == 1 && d == 1 {
            break;
        }
    }
    c
}

/// The part of a gallium resource that sampling depends on: its level-0 size (POT tests and
/// LOD use it, FINDINGS §8), its last level and format. `id` tells resources apart, as Mesa's
/// pointers do.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Resource {
    pub id: u32,
    pub size0: [u32; 3],
    pub last_level: u32,
    pub format: Format,
}

/// Texture-object state st/mesa consults when it allocates resources.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AllocParams {
    pub target: Target,
    pub base_level: i32,
    pub max_level: i32,
    pub generate_mipmap: bool,
    /// GL minification filter enum.
    pub min_filter: u32,
}

/// A texture object's resource bookkeeping (st_texture_object's `pt` and the images'
/// `pt`), ported from st_cb_texture.c so that width0/height0/depth0 come out as Mesa's: an
/// image upload may keep, replace or sidestep the object's resource, and validation may
/// reallocate it from the base level (`size << BASE_LEVEL`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ResourceState {
    /// The object's resource (stObj->pt), if any.
    pub object: Option<Resource>,
    next_id: u32,
}

impl ResourceState {
    /// st_AllocTextureImageBuffer for an image of `size`/`format` uploaded to `level`, with
    /// `base_image` the (level, size) of the image at BASE_LEVEL of face 0 after this upload
    /// (if any). Returns the resource the image now lives in; the caller keeps it with the
    /// image for [`ResourceState::finalize`].
    pub fn alloc_image(
        &mut self,
        p: &AllocParams,
        base_image: Option<(u32, [u32; 3])>,
        level: u32,
        size: [u32; 3],
        format: Format,
    ) -> Resource {
        let allow = match self.object {
            None => true,
            Some(pt) => pt.last_level == 0 || level == 0,
        };
        if allow {
            if let Some(pt) = self.object {
                if match_image(p.target, &pt, level, size, format) {
                    return pt;
                }
            }
            self.object = None;
            self.object = self.guess_and_alloc(p, base_image, level, size, format);
        }
        match self.object {
            Some(pt) if match_image(p.target, &pt, level, size, format) => pt,
            // A resource of its own, with the image as its level 0.
            _ => self.create(size, 0, format),
        }
    }

    fn create(&mut self, size0: [u32; 3], last_level: u32, format: Format) -> Resource {
        self.next_id += 1;
        Resource {
            id: self.next_id,
            size0,
            last_level,
            format,
        }
    }

    /// guess_and_alloc_texture.
    fn guess_and_alloc(
        &mut self,
        p: &AllocParams,
        base_image: Option<(u32, [u32; 3])>,
        level: u32,
        size: [u32; 3],
        format: Format,
    ) -> Option<Resource> {
        let from_base = base_image
            .and_then(|(bl, bs)| guess_base_level_size(p.target, bs, bl))
            .filter(|&s0| level_size(p.target, s0, level) == size);
        let size0 = from_base.or_else(|| guess_base_level_size(p.target, size, level))?;
        let last_level = if allocate_full_mipmap(p, level, format) {
            max_num_levels(p.target, size0) - 1
        } else {
            0
        };
        Some(self.create(size0, last_level, format))
    }

    /// st_finalize_texture for a base-complete texture: `base` is the base image's
    /// (level, size, format, resource it lives in); `last_level` is
    /// [`Completeness::last_level`]. Returns the resource sampling uses (its `size0` is the
    /// [`Texture`]'s `size0`); afterwards the images of levels BASE_LEVEL..=`last_level` of
    /// every face live in it (st copies them in), which the caller records.
    pub fn finalize(
        &mut self,
        p: &AllocParams,
        base: (u32, [u32; 3], Format, Resource),
        last_level: u32,
    ) -> Resource {
        let (level, size, format, resident) = base;
        if Some(resident) != self.object
            && !matches!(self.object, Some(pt) if resident.last_level < pt.last_level)
        {
            self.object = Some(resident);
        }
        let size0 = match self.object {
            Some(pt) if level_size(p.target, pt.size0, level) == size => pt.size0,
            _ => {
                let grow = |v: u32| if v > 1 { v << level } else { 1 };
                let mut s0 = [grow(size[0]), grow(size[1]), grow(size[2])];
                if s0 == [1, 1, 1] {
                    s0[0] <<= level;
                    if p.target == Target::Cube {
                        s0[1] = s0[0];
                    }
                }
                s0
            }
        };
        if let Some(pt) = self.object {
            if pt.format != format || pt.last_level < last_level || pt.size0 != size0 {
                self.object = None;
            }
        }
        match self.object {
            Some(pt) => pt,
            None => {
                let pt = self.create(size0, last_level, format);
                self.object = Some(pt);
                pt
            }
        }
    }
}

/// Why a [`Texture`] could not be built.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TextureError {
    /// An image between first and last level is missing.
    MissingImage { level: u32, face: usize },
    /// An image's size is not `minify(size0, level)`.
    WrongSize { level: u32, face: usize },
    /// Images of different storage formats (Mesa would copy them into one resource; not
    /// modelled).
    MixedFormats,
    /// `first_level > last_level` or a level beyond the target's limit.
    BadLevels,
}

/// A complete texture as a sampler view sees it: target, storage format, the resource's
/// level-0 size, the view's first/last level and the images of those levels.
#[derive(Clone, Debug)]
pub struct Texture {
    target: Target,
    format: Format,
    size0: [u32; 3],
    first_level: u32,
    last_level: u32,
    /// `levels[l][face]` for l in 0..=last_level (entries below first_level may be None).
    levels: Vec<[Option<Arc<Image>>; 6]>,
}

impl Texture {
    /// Builds the sampler-view texture: levels `first_level..=last_level` of every face taken
    /// from `image(level, face)`. `size0` is the resource's level-0 size
    /// ([`ResourceState::finalize`]; normally the GL level-0 size); each image must be
    /// `minify(size0, level)` (height 1 for 1D, depth 1 unless 3D).
    pub fn new(
        target: Target,
        size0: [u32; 3],
        first_level: u32,
        last_level: u32,
        image: impl Fn(u32, usize) -> Option<Arc<Image>>,
    ) -> Result<Texture, TextureError> {
        if first_level > last_level || last_level as usize >= target.max_levels() {
            return Err(TextureError::BadLevels);
        }
        let mut levels: Vec<[Option<Arc<Image>>; 6]> = Vec::with_capacity(last_level as usize + 1);
        let mut format = None;
        for l in 0..=last_level {
            let mut faces: [Option<Arc<Image>>; 6] = Default::default();
            if l >= first_level {
                for (f, slot) in faces.iter_mut().enumerate().take(target.faces()) {
                    let img =
                        image(l, f).ok_or(TextureError::MissingImage { level: l, face: f })?;
                    if img.size() != level_size(target, size0, l) {
                        return Err(TextureError::WrongSize { level: l, face: f });
                    }
                    match format {
                        None => format = Some(img.format()),
                        Some(fm) if fm != img.format() => return Err(TextureError::MixedFormats),
                        _ => {}
                    }
                    *slot = Some(img);
                }
            }
            levels.push(faces);
        }
        Ok(Texture {
            target,
            format: format.expect("at least one level"),
            size0,
            first_level,
            last_level,
            levels,
        })
    }

    pub fn target(&self) -> Target {
        self.target
    }

    pub fn format(&self) -> Format {
        self.format
    }

    /// The resource's level-0 size (width0, height0, depth0).
    pub fn size0(&self) -> [u32; 3] {
        self.size0
    }

    pub fn first_level(&self) -> u32 {
        self.first_level
    }

    pub fn last_level(&self) -> u32 {
        self.last_level
    }

    /// The image of `level` (first..=last) and `face`.
    pub fn image(&self, level: u32, face: usize) -> &Image {
        self.levels[level as usize][face]
            .as_deref()
            .expect("level within the view")
    }
}

/// st_texture_match_image: whether an image fits `pt` at `level`.
fn match_image(target: Target, pt: &Resource, level: u32, size: [u32; 3], format: Format) -> bool {
    pt.format == format && level <= pt.last_level && level_size(target, pt.size0, level) == size
}

/// guess_base_level_size: the level-0 size implied by an image of `size` at `level`, when
/// it can be guessed.
fn guess_base_level_size(target: Target, size: [u32; 3], level: u32) -> Option<[u32; 3]> {
    let [w, h, d] = size;
    if level == 0 {
        return Some(size);
    }
    match target {
        Target::D1 => Some([w << level, h, d]),
        Target::D2 if w == 1 || h == 1 => None,
        Target::D2 | Target::Cube => Some([w << level, h << level, d]),
        Target::D3 if w == 1 || h == 1 || d == 1 => None,
        Target::D3 => Some([w << level, h << level, d << level]),
    }
}

/// allocate_full_mipmap: whether the first resource gets a full chain of levels.
fn allocate_full_mipmap(p: &AllocParams, level: u32, format: Format) -> bool {
    if level > 0 || p.generate_mipmap {
        return true;
    }
    if p.max_level < MAX_LEVELS as i32 && p.max_level - p.base_level > 0 {
        return true;
    }
    if format.is_depth() || (p.base_level == 0 && p.max_level == 0) {
        return false;
    }
    if matches!(
        p.min_filter,
        gl::NEAREST | gl::LINEAR | gl::NEAREST_MIPMAP_LINEAR
    ) {
        return false;
    }
    p.target != Target::D3
}

/// _mesa_get_tex_max_num_levels.
fn max_num_levels(target: Target, size: [u32; 3]) -> u32 {
    let top = match target {
        Target::D1 | Target::Cube => size[0],
        Target::D2 => size[0].max(size[1]),
        Target::D3 => size[0].max(size[1]).max(size[2]),
    };
    32 - top.max(1).leading_zeros()
}

/// Size of `level` of a resource of level-0 size `size0`.
pub fn level_size(target: Target, size0: [u32; 3], level: u32) -> [u32; 3] {
    [
        minify(size0[0], level),
        if target == Target::D1 {
            1
        } else {
            minify(size0[1], level)
        },
        if target == Target::D3 {
            minify(size0[2], level)
        } else {
            1
        },
    ]
}
