//! Texturing's API state (GL 2.1 §3.8, §2.11.4, §3.8.13–14): texture objects and their
//! images and parameters, texture units (bindings, enables, environment, coordinate
//! generation), and the entry points that set and query them, with Mesa 22.3.6's errors
//! (main/teximage.c, texobj.c, texparam.c, texgetimage.c, texstate.c, texenv.c, texgen.c;
//! docs/mesa-findings.md "Texture API").
//!
//! Texel storage and its conversions are `raster::texture`'s; this module decides which
//! conversion each upload takes (texstore's dispatch, [`upload`]) and keeps the images.
//!
//! * [`object`]: texture objects, the shared namespace, glGen/Bind/Delete/IsTexture.
//! * [`unit`]: texture units, glActiveTexture, glTexEnv, glTexGen.
//! * [`params`]: glTexParameter, glGetTexParameter, glGetTexLevelParameter.
//! * [`image`]: glTexImage, glTexSubImage, glCopyTexImage, proxies, compressed images.
//! * [`upload`]: client image → texel source (texstore.c, format_utils.c).
//! * [`getimage`]: glGetTexImage, glGetCompressedTexImage.
//! * [`compressed`]: the compressed formats Mesa exposes (sizes, block codecs).
//! * [`coords`]: glMultiTexCoord, glTexCoordPointer, glClientActiveTexture.

pub mod attrib;
pub mod compressed;
pub mod coords;
pub mod getimage;
pub mod image;
pub mod object;
pub mod params;
pub mod query;
pub mod sampling;
pub mod unit;
pub mod upload;

pub use object::{SharedTextures, TexImage, TexParams, TextureObject, TextureRef};
pub use raster::texture::Target;
pub use unit::{TexEnv, TexGen, TextureState};

use crate::enums::*;
use crate::types::*;

/// GL_MAX_TEXTURE_UNITS and GL_MAX_TEXTURE_COORDS on llvmpipe: the fixed-function units
/// (environment, coordinate generation, texture matrices used, coordinate arrays).
pub const MAX_TEXTURE_COORD_UNITS: usize = 8;

/// GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS on llvmpipe: glActiveTexture accepts units up to this;
/// units from [`MAX_TEXTURE_COORD_UNITS`] on have bindings and a LOD bias only.
pub const MAX_COMBINED_TEXTURE_IMAGE_UNITS: usize = 192;

/// Mip levels of 1D, 2D and cube textures (`ffs(MAX_TEXTURE_SIZE)` for 16384).
pub const MAX_TEXTURE_LEVELS: usize = 15;

/// GL_MAX_TEXTURE_SIZE, GL_MAX_CUBE_MAP_TEXTURE_SIZE.
pub const MAX_TEXTURE_SIZE: u32 = 16384;

/// GL_MAX_3D_TEXTURE_SIZE.
pub const MAX_3D_TEXTURE_SIZE: u32 = 2048;

/// GL_MAX_TEXTURE_LOD_BIAS.
pub const MAX_TEXTURE_LOD_BIAS: f32 = 16.0;

/// The four texture targets in Mesa's index order, highest sampling priority first
/// (TEXTURE_CUBE_INDEX … TEXTURE_1D_INDEX): cube, 3D, 2D, 1D.
pub const TARGETS: [Target; 4] = [Target::Cube, Target::D3, Target::D2, Target::D1];

/// The slot of `t` in per-target arrays.
pub const fn target_index(t: Target) -> usize {
    match t {
        Target::Cube => 0,
        Target::D3 => 1,
        Target::D2 => 2,
        Target::D1 => 3,
    }
}

/// The enable bit of `t` in a unit's enabled targets.
pub const fn target_bit(t: Target) -> u8 {
    1 << target_index(t)
}

/// The object target GL names for `t`.
pub const fn target_enum(t: Target) -> GLenum {
    match t {
        Target::D1 => GL_TEXTURE_1D,
        Target::D2 => GL_TEXTURE_2D,
        Target::D3 => GL_TEXTURE_3D,
        Target::Cube => GL_TEXTURE_CUBE_MAP,
    }
}

/// The texture target of a glBindTexture / glTexParameter target enum.
pub const fn object_target(target: GLenum) -> Option<Target> {
    Some(match target {
        GL_TEXTURE_1D => Target::D1,
        GL_TEXTURE_2D => Target::D2,
        GL_TEXTURE_3D => Target::D3,
        GL_TEXTURE_CUBE_MAP => Target::Cube,
        _ => return None,
    })
}

/// The proxy target enum of `t`.
pub const fn proxy_enum(t: Target) -> GLenum {
    match t {
        Target::D1 => GL_PROXY_TEXTURE_1D,
        Target::D2 => GL_PROXY_TEXTURE_2D,
        Target::D3 => GL_PROXY_TEXTURE_3D,
        Target::Cube => GL_PROXY_TEXTURE_CUBE_MAP,
    }
}

/// An image target (glTexImage, glGetTexLevelParameter): the object target, whether it
/// names the proxy, and the cube face (0 for other targets).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageTarget {
    pub target: Target,
    pub proxy: bool,
    pub face: usize,
}

/// The image target named by `target`, for images of `dims` dimensions (None: not one).
/// GL_TEXTURE_CUBE_MAP itself names no image.
pub fn image_target(target: GLenum, dims: u32) -> Option<ImageTarget> {
    let t = |target, proxy, face| {
        Some(ImageTarget {
            target,
            proxy,
            face,
        })
    };
    match (dims, target) {
        (1, GL_TEXTURE_1D) => t(Target::D1, false, 0),
        (1, GL_PROXY_TEXTURE_1D) => t(Target::D1, true, 0),
        (2, GL_TEXTURE_2D) => t(Target::D2, false, 0),
        (2, GL_PROXY_TEXTURE_2D) => t(Target::D2, true, 0),
        (2, GL_PROXY_TEXTURE_CUBE_MAP) => t(Target::Cube, true, 0),
        (2, GL_TEXTURE_CUBE_MAP_POSITIVE_X..=GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) => t(
            Target::Cube,
            false,
            (target - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize,
        ),
        (3, GL_TEXTURE_3D) => t(Target::D3, false, 0),
        (3, GL_PROXY_TEXTURE_3D) => t(Target::D3, true, 0),
        _ => None,
    }
}

/// Levels `target` may have (`_mesa_max_texture_levels`).
pub const fn max_levels(t: Target) -> usize {
    match t {
        Target::D3 => 12,
        _ => MAX_TEXTURE_LEVELS,
    }
}

/// Mesa's INT_TO_FLOAT for glTexEnviv / glTexParameteriv colours:
/// `(2i + 1) · (1 / 4294967294)` with the sum in float and the product in double.
pub fn int_to_float(i: GLint) -> f32 {
    ((2.0f32 * i as f32 + 1.0f32) as f64 * (1.0 / 4294967294.0)) as f32
}

/// C's lroundf, saturated to the int range (Mesa's LCLAMPF for glGetTexParameteriv).
pub fn lclampf(v: f32) -> GLint {
    if v > i32::MIN as f32 {
        if v >= i32::MAX as f32 {
            i32::MAX
        } else {
            v.round() as i32
        }
    } else {
        i32::MIN
    }
}
