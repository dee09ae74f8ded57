//! What a draw samples: each fixed-function unit's texture as the fragment stage reads it
//! (Mesa's update_texture_state: the highest-priority enabled target whose texture is
//! complete — cube, 3D, 2D, 1D — else the unit is disabled; st's sampler view of levels
//! BASE_LEVEL..=last and the gallium sampler), and the unit's texture environment in the
//! fragment program's terms (`raster::fragment::texenv`).

use std::sync::Arc;

use raster::fragment::texenv::{
    Arg, BaseFormat, Combine, CombineFunc, EnvMode, Operand, Source, TexUnitEnv,
};
use raster::texture::{completeness, level_size, ImageDesc, Sampler, Target, Texture};

use super::object::{lock, TextureObject, TextureRef};
use super::unit::TexEnv;
use super::{target_index, MAX_TEXTURE_COORD_UNITS, TARGETS};
use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// One enabled unit with a complete texture.
#[derive(Clone, Debug)]
pub(crate) struct SamplingUnit {
    pub unit: usize,
    pub texture: Arc<Texture>,
    pub sampler: Sampler,
    /// The base internal format of the texture's base image (what the legacy environment
    /// modes read).
    pub base_format: GLenum,
}

/// A sampler view built for an object, kept while the object does not change.
#[derive(Clone, Debug)]
pub(crate) struct CachedView {
    object: TextureRef,
    generation: u64,
    view: Option<(Arc<Texture>, GLenum)>,
}

impl Context {
    /// The units a draw samples, in unit order.
    pub(crate) fn sampling_units(&self) -> Vec<SamplingUnit> {
        let mut out = Vec::new();
        for u in 0..MAX_TEXTURE_COORD_UNITS {
            let enabled = self.texture.fixed[u].enabled;
            if enabled == 0 {
                continue;
            }
            for t in TARGETS {
                if enabled & super::target_bit(t) == 0 {
                    continue;
                }
                let obj = self.texture.units[u].bound[target_index(t)].clone();
                let Some((texture, base_format)) = self.sampler_view(&obj, t) else {
                    continue;
                };
                let o = lock(&obj);
                // A depth texture's environment sees its GL_DEPTH_TEXTURE_MODE as the base
                // format (texstate.c update_tex_combine).
                let base_format = match base_format {
                    GL_DEPTH_COMPONENT | GL_DEPTH_STENCIL => o.params.depth_texture_mode,
                    f => f,
                };
                let params = o.params.sampler_params(self.texture.units[u].lod_bias);
                let sampler = Sampler::from_gl(&params, texture.format());
                out.push(SamplingUnit {
                    unit: u,

                    texture,
                    sampler,
                    base_format,
                });
                break;
            }
        }
        out
    }

    /// The sampler view of `obj` as a `t` texture (None: incomplete), cached per object
    /// generation.
    fn sampler_view(&self, obj: &TextureRef, t: Target) -> Option<(Arc<Texture>, GLenum)> {
        let generation = lock(obj).generation;
        let mut cache = self.sampler_views.borrow_mut();
        if let Some(c) = cache
            .iter()
            .find(|c| Arc::ptr_eq(&c.object, obj) && c.generation == generation)
        {
            return c.view.clone();
        }
        let view = build_view(&lock(obj), t);
        if cache.len() >= 2 * MAX_TEXTURE_COORD_UNITS {
            cache.remove(0);
        }
        cache.push(CachedView {
            object: obj.clone(),
            generation,
            view: view.clone(),
        });
        view
    }
}

/// The sampler view of a complete texture object (None when it is not complete for its
/// minification filter): levels BASE_LEVEL..=last of every face. The resource's level-0 size
/// is the level-0 image's when it matches, else the base image's scaled up to level 0 (st
/// allocating from the base level, mesa-findings "Texture sampling" §8).
fn build_view(o: &TextureObject, t: Target) -> Option<(Arc<Texture>, GLenum)> {
    let p = &o.params;
    let desc = |level: u32, face: usize| {
        o.image(level as usize, face)
            .filter(|i| i.texels().is_some())
            .map(|i| ImageDesc {
                size: i.size(),
                internal_format: i.internal_format,
            })
    };
    let c = completeness(t, p.base_level, p.max_level, desc);
    if !c.complete_for(p.min_filter) {
        return None;
    }
    let base = p.base_level as u32;
    let last = c.last_level(base);
    let bimg = o.image(base as usize, 0)?;
    let bsize = bimg.size();
    let size0 = match o.image(0, 0) {
        Some(i0) if level_size(t, i0.size(), base) == bsize => i0.size(),
        _ => {
            let grow = |v: u32| if v > 1 { v << base } else { 1 };
            match t {
                Target::D1 => [grow(bsize[0]), 1, 1],
                Target::D3 => bsize.map(grow),
                _ => [grow(bsize[0]), grow(bsize[1]), 1],
            }
        }
    };
    let texture = Texture::new(t, size0, base, last, |level, face| {
        o.image(level as usize, face)
            .and_then(|i| i.texels().cloned())
    })
    .ok()?;
    Some((Arc::new(texture), bimg.base_format))
}

/// The environment of a unit sampling a texture of `base_format` in the fragment program's
/// terms.
pub(crate) fn unit_env(env: &TexEnv, base_format: GLenum) -> TexUnitEnv {
    TexUnitEnv {
        enabled: true,
        base_format: match base_format {
            GL_ALPHA => BaseFormat::Alpha,
            GL_LUMINANCE => BaseFormat::Luminance,
            GL_LUMINANCE_ALPHA => BaseFormat::LuminanceAlpha,
            GL_INTENSITY => BaseFormat::Intensity,
            GL_RGB => BaseFormat::Rgb,
            GL_RED => BaseFormat::Red,
            _ => BaseFormat::Rgba,
        },
        mode: match env.mode {
            GL_REPLACE => EnvMode::Replace,
            GL_DECAL => EnvMode::Decal,
            GL_BLEND => EnvMode::Blend,
            GL_ADD => EnvMode::Add,
            GL_COMBINE => EnvMode::Combine,
            _ => EnvMode::Modulate,
        },
        combine: combine(env),
        color: env.color.to_array(),
    }
}

fn combine(env: &TexEnv) -> Combine {
    let func = |f: GLenum| match f {
        GL_REPLACE => CombineFunc::Replace,
        GL_ADD => CombineFunc::Add,
        GL_ADD_SIGNED => CombineFunc::AddSigned,
        GL_INTERPOLATE => CombineFunc::Interpolate,
        GL_SUBTRACT => CombineFunc::Subtract,
        GL_DOT3_RGB => CombineFunc::Dot3Rgb,
        GL_DOT3_RGBA => CombineFunc::Dot3Rgba,
        0x8740 => CombineFunc::Dot3RgbExt,
        0x8741 => CombineFunc::Dot3RgbaExt,
        _ => CombineFunc::Modulate,
    };
    let source = |s: GLenum| match s {
        GL_TEXTURE => Source::Texture,
        GL_CONSTANT => Source::Constant,
        GL_PRIMARY_COLOR => Source::PrimaryColor,
        GL_PREVIOUS => Source::Previous,
        s if (GL_TEXTURE0..GL_TEXTURE0 + 32).contains(&s) => {
            Source::TextureUnit((s - GL_TEXTURE0) as u8)
        }
        _ => Source::Previous,
    };
    let operand = |o: GLenum| match o {
        GL_ONE_MINUS_SRC_COLOR => Operand::OneMinusSrcColor,
        GL_SRC_ALPHA => Operand::SrcAlpha,
        GL_ONE_MINUS_SRC_ALPHA => Operand::OneMinusSrcAlpha,
        _ => Operand::SrcColor,
    };
    let args = |s: &[GLenum; 3], o: &[GLenum; 3]| -> [Arg; 3] {
        std::array::from_fn(|k| Arg {
            source: source(s[k]),
            operand: operand(o[k]),
        })
    };
    Combine {
        rgb: func(env.combine_rgb),
        alpha: func(env.combine_alpha),
        rgb_args: args(&env.source_rgb, &env.operand_rgb),
        alpha_args: args(&env.source_alpha, &env.operand_alpha),
        rgb_shift: env.rgb_shift as u8,
        alpha_shift: env.alpha_shift as u8,
    }
}
