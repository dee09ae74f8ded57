//! GL_GENERATE_MIPMAP (GL 1.4): st/mesa generates level l+1 from level l with a LINEAR blit
//! (util_gen_mipmap), which llvmpipe samples through the AoS 8-bit path at each destination
//! texel centre and converts to the destination format (FINDINGS §5, probe_mipgen.out).

use super::{Image, Target};

/// The image of the next level generated from `src` (one level of one face of a `target`
/// texture): size `max(1, size/2)` per used dimension, same format.
pub fn generate_level(target: Target, src: &Image) -> Image {
    let _ = (target, src);
    todo!("mipmap generation")
}
