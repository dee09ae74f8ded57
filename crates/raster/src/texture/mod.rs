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
pub use mipmap::generate_level;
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
    let _ = (target, base_level, max_level, &image);
    todo!("texture completeness")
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
        let _ = (p, base_image, level, size, format);
        todo!("st_AllocTextureImageBuffer")
    }

    /// st_finalize_texture for a base-complete texture: `base` is the base image's
    /// (level, size, format, resource it lives in); `last_level` is
    /// [`Completeness::last_level`]. Returns the resource sampling uses (its `size0` is the
    /// [`Texture`]'s `size0`).
    pub fn finalize(
        &mut self,
        p: &AllocParams,
        base: (u32, [u32; 3], Format, Resource),
        last_level: u32,
    ) -> Resource {
        let _ = (p, base, last_level);
        todo!("st_finalize_texture")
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
