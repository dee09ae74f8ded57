//! Texture objects (GL 2.1 §3.8.12; Mesa main/texobj.c): their parameters and images, the
//! namespace contexts share (GLX/EGL share lists, OSMesaCreateContext's sharelist) with the
//! default objects of name 0 (Mesa keeps those in the shared state too), and
//! glGenTextures / glBindTexture / glDeleteTextures / glIsTexture / glPrioritizeTextures /
//! glAreTexturesResident.

use std::collections::BTreeMap;
use std::sync::{Arc, Mutex, MutexGuard, PoisonError};

use raster::texture::{Format, Image, Target};

use super::compressed::CompressedFormat;
use super::{max_levels, object_target, target_index, TARGETS};
use crate::api::list::record;
use crate::context::Context;
use crate::enums::*;
use crate::types::*;

/// A texture object shared by the contexts that see it.
pub type TextureRef = Arc<Mutex<TextureObject>>;

/// Locks a texture object (a panic while it was held leaves plain data behind).
pub fn lock(t: &TextureRef) -> MutexGuard<'_, TextureObject> {
    t.lock().unwrap_or_else(PoisonError::into_inner)
}

/// The texture parameters of one object (glTexParameter; table 6.20 plus GL 1.4 state), as
/// Mesa stores them: enums as given, floats unclamped (border colour too: ARB_texture_float
/// is exposed), levels as given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexParams {
    pub min_filter: GLenum,
    pub mag_filter: GLenum,
    pub wrap_s: GLenum,
    pub wrap_t: GLenum,
    pub wrap_r: GLenum,
    pub border_color: [f32; 4],
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: GLint,
    pub max_level: GLint,
    pub lod_bias: f32,
    pub compare_mode: GLenum,
    pub compare_func: GLenum,
    pub depth_texture_mode: GLenum,
    pub generate_mipmap: bool,
    pub priority: f32,
}

impl Default for TexParams {
    /// `_mesa_initialize_texture_object`'s values.
    fn default() -> Self {
        TexParams {
            min_filter: GL_NEAREST_MIPMAP_LINEAR,
            mag_filter: GL_LINEAR,
            wrap_s: GL_REPEAT,
            wrap_t: GL_REPEAT,
            wrap_r: GL_REPEAT,
            border_color: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            compare_mode: GL_NONE,
            compare_func: GL_LEQUAL,
            depth_texture_mode: GL_LUMINANCE,
            generate_mipmap: false,
            priority: 1.0,
        }
    }
}

impl TexParams {
    /// The parameters `raster::texture::Sampler::from_gl` takes, with the unit's LOD bias.
    pub fn sampler_params(&self, unit_lod_bias: f32) -> raster::texture::GlSamplerParams {
        raster::texture::GlSamplerParams {
            wrap_s: self.wrap_s,
            wrap_t: self.wrap_t,
            wrap_r: self.wrap_r,
            min_filter: self.min_filter,
            mag_filter: self.mag_filter,
            min_lod: self.min_lod,
            max_lod: self.max_lod,
            lod_bias: self.lod_bias,
            unit_lod_bias,
            border_color: self.border_color,
            compare_mode: self.compare_mode,
            compare_func: self.compare_func,
            depth_texture_mode: self.depth_texture_mode,
        }
    }
}

/// The storage format of an image (Mesa's TexFormat).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexFormat {
    Plain(Format),
    Compressed(CompressedFormat),
}

/// The texels of an image.
#[derive(Clone, Debug)]
pub enum ImageData {
    /// Uncompressed texels.
    Plain(Arc<Image>),
    /// Compressed blocks as the application gave them (glGetCompressedTexImage returns them)
    /// and their decoded texels.
    Compressed {
        blocks: Arc<Vec<u8>>,
        decoded: Arc<Image>,
    },
}

/// One image of a texture object (one level of one face), its border stripped as Mesa
/// strips it (teximage.c `strip_texture_border`: the interior is kept, BORDER reads 0).
#[derive(Clone, Debug)]
pub struct TexImage {
    pub width: u32,
    pub height: u32,
    pub depth: u32,
    /// GL_TEXTURE_BORDER: 0 for stored images (the border is stripped), as given for proxies.
    pub border: u32,
    /// The internal format as the application gave it (GL_TEXTURE_INTERNAL_FORMAT).
    pub internal_format: GLenum,
    /// The base internal format (Mesa's _BaseFormat).
    pub base_format: GLenum,
    pub format: TexFormat,
    /// The texels; None in a proxy object.
    pub data: Option<ImageData>,
}

impl TexImage {
    /// The decoded texels sampling reads.
    pub fn texels(&self) -> Option<&Arc<Image>> {
        match &self.data {
            Some(ImageData::Plain(i)) => Some(i),
            Some(ImageData::Compressed { decoded, .. }) => Some(decoded),
            None => None,
        }
    }

    /// (width, height, depth).
    pub fn size(&self) -> [u32; 3] {
        [self.width, self.height, self.depth]
    }
}

/// A texture object: name, target (None until first bound), parameters and images.
#[derive(Clone, Debug)]
pub struct TextureObject {
    pub name: GLuint,
    pub target: Option<Target>,
    pub params: TexParams,
    /// `images[level][face]`.
    pub images: Vec<[Option<TexImage>; 6]>,
    /// Counts changes of the images and parameters, so that derived sampling state can be
    /// cached against it.
    pub generation: u64,
    /// The gallium resource bookkeeping of the images (st_cb_texture.c).
    pub resource: raster::texture::ResourceState,
}

impl TextureObject {
    pub fn new(name: GLuint, target: Option<Target>) -> Self {
        TextureObject {
            name,
            target,
            params: TexParams::default(),
            images: (0..super::MAX_TEXTURE_LEVELS)
                .map(|_| Default::default())
                .collect(),
            generation: 0,
            resource: Default::default(),
        }
    }

    /// The image of `level` and `face`, if it was specified.
    pub fn image(&self, level: usize, face: usize) -> Option<&TexImage> {
        self.images.get(level).and_then(|l| l[face].as_ref())
    }

    /// Marks the object changed.
    pub fn touch(&mut self) {
        self.generation = self.generation.wrapping_add(1);
    }

    /// Levels this object's target may have.
    pub fn max_levels(&self) -> usize {
        self.target.map_or(super::MAX_TEXTURE_LEVELS, max_levels)
    }
}

/// The texture objects of a share group: named objects (glGenTextures reserves a name by
/// creating an object without a target) and the four default objects.
#[derive(Debug)]
pub struct SharedTextures {
    objects: BTreeMap<GLuint, TextureRef>,
    /// The largest name ever used: glGenTextures continues after it (Mesa's hash table
    /// without name reuse, `_mesa_HashFindFreeKeyBlock`).
    max_key: GLuint,
    /// Default objects, indexed as [`TARGETS`].
    pub defaults: [TextureRef; 4],
}

impl Default for SharedTextures {
    fn default() -> Self {
        SharedTextures {
            objects: BTreeMap::new(),
            max_key: 0,
            defaults: TARGETS.map(|t| Arc::new(Mutex::new(TextureObject::new(0, Some(t))))),
        }
    }
}

impl SharedTextures {
    /// The object of `name` (not the defaults).
    pub fn lookup(&self, name: GLuint) -> Option<&TextureRef> {
        self.objects.get(&name)
    }

    fn insert(&mut self, name: GLuint, t: TextureRef) {
        self.max_key = self.max_key.max(name);
        self.objects.insert(name, t);
    }

    /// `n` new names ([`free_key_block`]).
    fn free_names(&self, n: u32) -> Option<GLuint> {
        free_key_block(self.max_key, n, |k| self.objects.contains_key(&k))
    }
}

/// `n` consecutive unused names of a namespace whose largest key is `max_key`: Mesa's
/// `_mesa_HashFindFreeKeyBlock` (the block after the largest key, or the first free block
/// when the key space is exhausted).
pub(crate) fn free_key_block(
    max_key: GLuint,
    n: u32,
    used: impl Fn(GLuint) -> bool,
) -> Option<GLuint> {
    let max = u32::MAX - 1;
    if max - n > max_key {
        return Some(max_key + 1);
    }
    let (mut start, mut count) = (1u32, 0u32);
    for key in 1..max {
        if used(key) {
            count = 0;
            start = key + 1;
        } else {
            count += 1;
            if count == n {
                return Some(start);
            }
        }
    }
    None
}

/// A shared namespace handle.
pub type SharedTexturesRef = Arc<Mutex<SharedTextures>>;

impl Context {
    /// The share group's texture objects, locked.
    pub(crate) fn shared_textures(&self) -> MutexGuard<'_, SharedTextures> {
        self.lists.texture_objects()
    }

    /// glGenTextures: `n` new names into `textures`, each an object without a target.
    pub fn gen_textures(&mut self, n: GLsizei, textures: &mut [GLuint]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if n < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        if n == 0 {
            return;
        }
        if textures.len() < n as usize {
            return self.set_error(GL_INVALID_VALUE);
        }
        let mut ns = self.shared_textures();
        let Some(first) = ns.free_names(n as u32) else {
            drop(ns);
            return self.set_error(GL_OUT_OF_MEMORY);
        };
        for (k, out) in textures.iter_mut().take(n as usize).enumerate() {
            let name = first + k as u32;
            ns.insert(name, Arc::new(Mutex::new(TextureObject::new(name, None))));
            *out = name;
        }
    }

    /// glDeleteTextures: names of `textures` freed; objects bound to this context's units
    /// are unbound (the default object takes their place). Other contexts keep objects they
    /// have bound (Mesa's reference counting).
    pub fn delete_textures(&mut self, n: GLsizei, textures: &[GLuint]) {
        if self.inside_begin_end_else_flush() {
            return;
        }
        if n < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let n = (n as usize).min(textures.len());
        for &name in &textures[..n] {
            if name == 0 {
                continue;
            }
            let Some(obj) = self.shared_textures().objects.remove(&name) else {
                continue;
            };
            let target = lock(&obj).target;
            if let Some(t) = target {
                let default = self.shared_textures().defaults[target_index(t)].clone();
                let i = target_index(t);
                for u in self.texture.units.iter_mut() {
                    if Arc::ptr_eq(&u.bound[i], &obj) {
                        u.bound[i] = default.clone();
                    }
                }
            }
        }
    }

    /// glBindTexture: binds the object of `name` (created on first use; 0 is the default
    /// object) to `target` of the active unit.
    pub fn bind_texture(&mut self, target: GLenum, name: GLuint) {
        record!(self, move |c: &mut Context| c.bind_texture(target, name));
        if self.inside_begin_end_else_flush() {
            return;
        }
        let Some(t) = object_target(target) else {
            return self.set_error(GL_INVALID_ENUM);
        };
        let obj = {
            let mut ns = self.shared_textures();
            if name == 0 {
                ns.defaults[target_index(t)].clone()
            } else if let Some(o) = ns.lookup(name).cloned() {
                let mut g = lock(&o);
                match g.target {
                    Some(have) if have != t => {
                        drop(g);
                        drop(ns);
                        return self.set_error(GL_INVALID_OPERATION);
                    }
                    Some(_) => {}
                    None => g.target = Some(t),
                }
                drop(g);
                o
            } else {
                let o = Arc::new(Mutex::new(TextureObject::new(name, Some(t))));
                ns.insert(name, o.clone());
                o
            }
        };
        let unit = self.texture.active_unit;
        self.texture.units[unit].bound[target_index(t)] = obj;
        self.texture.num_used = self.texture.num_used.max(unit + 1);
    }

    /// glIsTexture: true for a name whose object has been bound.
    pub fn is_texture(&mut self, name: GLuint) -> GLboolean {
        if self.inside_begin_end_else_flush() {
            return GL_FALSE;
        }
        if name == 0 {
            return GL_FALSE;
        }
        let ns = self.shared_textures();
        let bound = ns.lookup(name).is_some_and(|o| lock(o).target.is_some());
        bound as GLboolean
    }

    /// glPrioritizeTextures: each named object's priority, clamped to [0, 1].
    pub fn prioritize_textures(&mut self, n: GLsizei, textures: &[GLuint], priorities: &[f32]) {
        record!(self, {
            let (t, p) = (textures.to_vec(), priorities.to_vec());
            move |c: &mut Context| c.prioritize_textures(n, &t, &p)
        });
        if self.inside_begin_end_else_flush() {
            return;
        }
        if n < 0 {
            return self.set_error(GL_INVALID_VALUE);
        }
        let n = (n as usize).min(textures.len()).min(priorities.len());
        let ns = self.shared_textures();
        for (&name, &p) in textures[..n].iter().zip(priorities) {
            if name == 0 {
                continue;
            }
            if let Some(o) = ns.lookup(name) {
                let mut g = lock(o);
                g.params.priority = p.clamp(0.0, 1.0);
                g.touch();
            }
        }
    }

    /// glAreTexturesResident: every texture is resident (GL_TRUE, `residences` untouched);
    /// GL_INVALID_VALUE for name 0 or a name without an object.
    pub fn are_textures_resident(
        &mut self,
        n: GLsizei,
        textures: &[GLuint],
        _residences: &mut [GLboolean],
    ) -> GLboolean {
        if self.inside_begin_end_else_flush() {
            return GL_FALSE;
        }
        if n < 0 {
            self.set_error(GL_INVALID_VALUE);
            return GL_FALSE;
        }
        let n = (n as usize).min(textures.len());
        let bad = {
            let ns = self.shared_textures();
            textures[..n]
                .iter()
                .any(|&name| name == 0 || ns.lookup(name).is_none())
        };
        if bad {
            self.set_error(GL_INVALID_VALUE);
            return GL_FALSE;
        }
        GL_TRUE
    }

    /// The object bound to `t` on `unit`.
    pub(crate) fn bound_texture(&self, unit: usize, t: Target) -> TextureRef {
        self.texture.units[unit].bound[target_index(t)].clone()
    }

    /// Rebinds every unit to the current share group's default objects (after the context
    /// switched to another group's objects).
    pub(crate) fn rebind_default_textures(&mut self) {
        let defaults = self.shared_textures().defaults.clone();
        for u in self.texture.units.iter_mut() {
            u.bound = defaults.clone();
        }
    }
}
