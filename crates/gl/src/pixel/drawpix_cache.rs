//! The texture st_DrawPixels draws from (make_texture) and Mesa 22.3.6's cache of them
//! (st_cb_drawpixels.c: search_drawpixels_cache, cache_drawpixels_image; four entries).
//! A draw with the same pointer, size, format and type whose first width·height·bpp bytes
//! equal the cached copy reuses the cached texture, even where other state that shaped it
//! changed since: UNPACK_ALIGNMENT, LSB_FIRST, the colour-index maps, DEPTH_SCALE/BIAS.
//! GL_BITMAP images have bpp 0, so any image at the same pointer and size matches.
//! docs/mesa-findings.md "Pixel path" §3.

use std::sync::Arc;

use crate::types::*;

/// The decoded texels of one glDrawPixels image, row-major (`r · width + c`).
#[derive(Debug)]
pub enum Texels {
    /// Colours as sampled, before the fragment-shader pixel transfer.
    Color(Vec<[f32; 4]>),
    /// Colour-index images: the mapped colours, drawn without further transfer.
    Index(Vec<[f32; 4]>),
    /// Window depths (DEPTH_SCALE/BIAS applied).
    Depth(Vec<f32>),
    Stencil(Vec<u8>),
    DepthStencil(Vec<DepthStencilTexel>),
}

/// One texel of a GL_DEPTH_STENCIL image.
#[derive(Clone, Copy, Debug)]
pub struct DepthStencilTexel {
    /// The depth as the fragment shader samples it (scale and bias applied).
    pub depth: f32,
    pub stencil: Option<u8>,
}

/// What identifies an image to the cache.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Key {
    pub width: usize,
    pub height: usize,
    pub format: GLenum,
    pub ty: GLenum,
    /// The client pointer (the address of the image's first byte).
    pub pointer: usize,
}

#[derive(Debug)]
struct Entry {
    key: Key,
    /// The first width·height·bpp bytes of the image at caching time.
    image: Vec<u8>,
    texels: Arc<Texels>,
}

/// The four cache entries and their ages (an empty entry has age 0).
#[derive(Debug, Default)]
pub struct DrawPixCache {
    entries: [(Option<Entry>, u32); 4],
    age: u32,
}

impl DrawPixCache {
    /// The cached texels of `key` whose image bytes equal `bytes` (search_drawpixels_cache;
    /// the caller checks the unpack state allows a search).
    pub fn search(&mut self, key: Key, bytes: &[u8]) -> Option<Arc<Texels>> {
        for (entry, age) in self.entries.iter_mut() {
            if let Some(e) = entry {
                if e.key == key && e.image == bytes {
                    self.age += 1;
                    *age = self.age;
                    return Some(e.texels.clone());
                }
            }
        }
        None
    }

    /// Caches `texels` for `key` in the oldest entry (cache_drawpixels_image; the caller
    /// checks the unpack state allows caching).
    pub fn store(&mut self, key: Key, bytes: &[u8], texels: Arc<Texels>) {
        let mut oldest = 0;
        for (i, (_, age)) in self.entries.iter().enumerate() {
            if *age < self.entries[oldest].1 {
                oldest = i;
            }
        }
        self.age += 1;
        self.entries[oldest] = (
            Some(Entry {
                key,
                image: bytes.to_vec(),
                texels,
            }),
            self.age,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(pointer: usize) -> Key {
        Key {
            width: 2,
            height: 1,
            format: 0x1908,
            ty: 0x1401,
            pointer,
        }
    }

    #[test]
    fn the_oldest_of_four_entries_is_replaced() {
        let mut c = DrawPixCache::default();
        for p in 1..=4 {
            c.store(key(p), &[p as u8], Arc::new(Texels::Stencil(vec![p as u8])));
        }
        // Touch 1 so that 2 is the oldest.
        assert!(c.search(key(1), &[1]).is_some());
        c.store(key(5), &[5], Arc::new(Texels::Stencil(vec![5])));
        assert!(c.search(key(2), &[2]).is_none());
        assert!(c.search(key(1), &[1]).is_some());
        assert!(c.search(key(5), &[5]).is_some());
        // Different bytes at the same pointer miss.
        assert!(c.search(key(3), &[9]).is_none());
    }
}
