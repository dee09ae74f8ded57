//! Texture lookups of a 2×2 quad as llvmpipe's generated fragment shader does them
//! (gallivm lp_bld_sample_soa.c / lp_bld_sample_aos.c / lp_bld_sample.c), ported from the
//! verified reference model (FINDINGS §1–§6).

use super::{Sampler, Texture};

/// A texture bound with a sampler, with the per-draw decisions made once: which path samples
/// (AoS 8-bit or SoA float), the LOD shortcuts, POT flags, level sizes. Build one per draw and
/// call [`Unit::sample_quad`] per quad.
#[derive(Clone, Debug)]
pub struct Unit<'a> {
    texture: &'a Texture,
    sampler: Sampler,
}

impl<'a> Unit<'a> {
    /// Binds `sampler` to `texture`.
    pub fn new(texture: &'a Texture, sampler: &Sampler) -> Unit<'a> {
        Unit {
            texture,
            sampler: *sampler,
        }
    }

    /// Whether llvmpipe takes its AoS 8-bit fixed-point path for this pair (FINDINGS §1);
    /// otherwise the SoA float path.
    pub fn uses_aos(&self) -> bool {
        todo!("uses_aos")
    }

    /// Whether [`Unit::sample_quad`] reads its `partner` quad: only on the SoA path with
    /// MIN_FILTER ≠ MAG_FILTER (8-wide min/mag pairing, FINDINGS §3.6). When false the caller
    /// may pass None and skip interpolating the partner.
    pub fn needs_partner(&self) -> bool {
        todo!("needs_partner")
    }

    /// Samples one 2×2 quad. `tc[p]` is the interpolated (s, t, r, q) of quad pixel p in
    /// gallium's y-down order: 0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right, the quad
    /// aligned to even x and even y-down row (row 0 = the GL top row); pixels outside the
    /// primitive are evaluated on the same planes (helper pixels). `partner` is the quad at
    /// x ^ 2 on the same rows (read only when [`Unit::needs_partner`]; None = no partner quad).
    /// Returns per pixel the RGBA the fragment shader sees: `c·(1/255)` (f32) on the AoS path,
    /// the float result on the SoA path, after the view swizzle.
    pub fn sample_quad(
        &self,
        tc: &[[f32; 4]; 4],
        partner: Option<&[[f32; 4]; 4]>,
    ) -> [[f32; 4]; 4] {
        let _ = (tc, partner, self.texture, &self.sampler);
        todo!("sample_quad")
    }
}

/// [`Unit::sample_quad`] for a single call.
pub fn sample_quad(
    texture: &Texture,
    sampler: &Sampler,
    tc: &[[f32; 4]; 4],
    partner: Option<&[[f32; 4]; 4]>,
) -> [[f32; 4]; 4] {
    Unit::new(texture, sampler).sample_quad(tc, partner)
}

/// [`Unit::uses_aos`] for a single call.
pub fn uses_aos(texture: &Texture, sampler: &Sampler) -> bool {
    Unit::new(texture, sampler).uses_aos()
}
