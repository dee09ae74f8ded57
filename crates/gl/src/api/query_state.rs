//! glGet pnames of the pixel path, selection and feedback, and of GL 1.5 state fixedgl does
//! not render yet, answered with Mesa 22.3.6's values on an OSMesa llvmpipe context
//! (docs/mesa-findings.md "Queries": the full GL 1.5 pname list probed with all four
//! getters). State whose setters fixedgl lacks reports Mesa's defaults.

use super::query::Value;
use crate::context::Context;
use crate::enums::*;
use crate::pixel::transfer::map_size_index;
use crate::types::*;

impl Context {
    /// The value of a pname of this module, None when it is not one.
    pub(crate) fn state_value(&self, pname: GLenum) -> Option<Value> {
        use Value::*;
        let i = |v: &[i64]| Some(Int(v.to_vec()));
        let e = |v: GLenum| Some(Int(vec![v as i64]));
        let f = |v: &[f32]| Some(Float(v.iter().map(|&x| x as f64).collect()));
        let n4 = |v: glam::Vec4| Some(Norm(v.to_array().iter().map(|&x| x as f64).collect()));
        let b = |v: bool| Some(Bool(vec![v]));
        let rp = &self.raster_pos;
        let t = &self.pixel.transfer;
        let store = |pack: bool| {
            if pack {
                &self.pixel.pack
            } else {
                &self.pixel.unpack
            }
        };
        let r = &self.raster;
        let a = &self.arrays;
        match pname {
            GL_CURRENT_RASTER_COLOR => n4(rp.color),
            GL_CURRENT_RASTER_SECONDARY_COLOR => n4(rp.secondary_color),
            GL_CURRENT_RASTER_INDEX => i(&[1]),
            GL_CURRENT_RASTER_POSITION => f(&rp.position.to_array()),
            GL_CURRENT_RASTER_POSITION_VALID => b(rp.valid),
            GL_CURRENT_RASTER_DISTANCE => f(&[rp.distance]),
            GL_PACK_SWAP_BYTES | GL_UNPACK_SWAP_BYTES => {
                b(store(pname == GL_PACK_SWAP_BYTES).swap_bytes)
            }
            GL_PACK_LSB_FIRST | GL_UNPACK_LSB_FIRST => {
                b(store(pname == GL_PACK_LSB_FIRST).lsb_first)
            }
            GL_PACK_ROW_LENGTH | GL_UNPACK_ROW_LENGTH => {
                i(&[store(pname == GL_PACK_ROW_LENGTH).row_length as i64])
            }
            GL_PACK_IMAGE_HEIGHT | GL_UNPACK_IMAGE_HEIGHT => {
                i(&[store(pname == GL_PACK_IMAGE_HEIGHT).image_height as i64])
            }
            GL_PACK_SKIP_ROWS | GL_UNPACK_SKIP_ROWS => {
                i(&[store(pname == GL_PACK_SKIP_ROWS).skip_rows as i64])
            }
            GL_PACK_SKIP_PIXELS | GL_UNPACK_SKIP_PIXELS => {
                i(&[store(pname == GL_PACK_SKIP_PIXELS).skip_pixels as i64])
            }
            GL_PACK_SKIP_IMAGES | GL_UNPACK_SKIP_IMAGES => {
                i(&[store(pname == GL_PACK_SKIP_IMAGES).skip_images as i64])
            }
            GL_PACK_ALIGNMENT | GL_UNPACK_ALIGNMENT => {
                i(&[store(pname == GL_PACK_ALIGNMENT).alignment as i64])
            }
            GL_MAP_COLOR => b(t.map_color),
            GL_MAP_STENCIL => b(t.map_stencil),
            GL_INDEX_SHIFT => i(&[t.index_shift as i64]),
            GL_INDEX_OFFSET => i(&[t.index_offset as i64]),
            GL_RED_SCALE => f(&[t.scale[0]]),
            GL_GREEN_SCALE => f(&[t.scale[1]]),
            GL_BLUE_SCALE => f(&[t.scale[2]]),
            GL_ALPHA_SCALE => f(&[t.scale[3]]),
            GL_RED_BIAS => f(&[t.bias[0]]),
            GL_GREEN_BIAS => f(&[t.bias[1]]),
            GL_BLUE_BIAS => f(&[t.bias[2]]),
            GL_ALPHA_BIAS => f(&[t.bias[3]]),
            GL_DEPTH_SCALE => f(&[t.depth_scale]),
            GL_DEPTH_BIAS => f(&[t.depth_bias]),
            GL_ZOOM_X => f(&[t.zoom[0]]),
            GL_ZOOM_Y => f(&[t.zoom[1]]),
            p if map_size_index(p).is_some() => {
                let slot = map_size_index(p).unwrap_or(0);
                i(&[self.pixel.maps.maps[slot].len() as i64])
            }
            GL_MAX_PIXEL_MAP_TABLE => i(&[crate::pixel::transfer::MAX_PIXEL_MAP_TABLE as i64]),
            GL_DRAW_BUFFER => e(self.buffers.draw),
            GL_READ_BUFFER => e(self.buffers.read),
            GL_ACCUM_RED_BITS | GL_ACCUM_GREEN_BITS | GL_ACCUM_BLUE_BITS | GL_ACCUM_ALPHA_BITS => {
                i(&[self.accum_bits() as i64])
            }
            GL_ACCUM_CLEAR_VALUE => Some(Norm(
                self.accum.clear_value.iter().map(|&x| x as f64).collect(),
            )),
            GL_RENDER_MODE => e(self.render.mode),
            GL_FEEDBACK_BUFFER_SIZE => i(&[self.render.feedback_size as i64]),
            GL_FEEDBACK_BUFFER_TYPE => e(self.render.feedback_type),
            GL_SELECTION_BUFFER_SIZE => i(&[self.render.select_size as i64]),
            GL_NAME_STACK_DEPTH => i(&[self.render.names.len() as i64]),
            GL_MAX_NAME_STACK_DEPTH => i(&[crate::api::select::MAX_NAME_STACK_DEPTH as i64]),
            GL_STENCIL_VALUE_MASK => Some(UInt(vec![r.stencil_value_mask])),
            GL_STENCIL_WRITEMASK => Some(UInt(vec![r.stencil_write_mask])),
            GL_STENCIL_REF => Some(UInt(vec![r.stencil_ref.clamp(0, 255) as u32])),
            GL_BLEND_SRC_RGB | GL_BLEND_SRC_ALPHA => e(r.blend_src),
            GL_BLEND_DST_RGB | GL_BLEND_DST_ALPHA => e(r.blend_dst),
            // State whose setters are not implemented: Mesa's defaults.
            GL_LINE_STIPPLE_PATTERN => i(&[65535]),
            GL_LINE_STIPPLE_REPEAT => i(&[1]),
            GL_FOG_INDEX | GL_FOG_START => f(&[0.0]),
            GL_FOG_DENSITY | GL_FOG_END => f(&[1.0]),
            GL_FOG_MODE => e(GL_EXP),
            GL_FOG_COLOR | GL_BLEND_COLOR => Some(Norm(vec![0.0; 4])),
            GL_FOG_COORDINATE_SOURCE => e(GL_FRAGMENT_DEPTH),
            GL_CURRENT_FOG_COORDINATE => f(&[self.current.fog_coord]),
            GL_LOGIC_OP_MODE => e(GL_COPY),
            GL_INDEX_CLEAR_VALUE => i(&[0]),
            GL_INDEX_WRITEMASK => i(&[-1]),
            GL_BLEND_EQUATION => e(GL_FUNC_ADD),
            GL_POLYGON_OFFSET_FACTOR | GL_POLYGON_OFFSET_UNITS => f(&[0.0]),
            GL_SAMPLE_COVERAGE_VALUE => f(&[1.0]),
            GL_SAMPLE_COVERAGE_INVERT => b(false),
            GL_POINT_SIZE_MIN => f(&[0.0]),
            GL_POINT_SIZE_MAX => f(&[255.0]),
            GL_POINT_FADE_THRESHOLD_SIZE => f(&[1.0]),
            GL_POINT_DISTANCE_ATTENUATION => f(&[1.0, 0.0, 0.0]),
            GL_GENERATE_MIPMAP_HINT => e(r.hints[5]),
            GL_TEXTURE_COMPRESSION_HINT => e(r.hints[6]),
            GL_MAX_EVAL_ORDER => i(&[30]),
            GL_MAP1_GRID_DOMAIN => f(&[0.0, 1.0]),
            GL_MAP1_GRID_SEGMENTS => i(&[1]),
            GL_MAP2_GRID_DOMAIN => f(&[0.0, 1.0, 0.0, 1.0]),
            GL_MAP2_GRID_SEGMENTS => i(&[1, 1]),
            GL_INDEX_ARRAY_TYPE => e(a.index.ty),
            GL_INDEX_ARRAY_STRIDE => i(&[a.index.stride as i64]),
            GL_EDGE_FLAG_ARRAY_STRIDE => i(&[a.edge_flag.stride as i64]),
            GL_FOG_COORDINATE_ARRAY_TYPE => e(a.fog_coord.ty),
            GL_FOG_COORDINATE_ARRAY_STRIDE => i(&[a.fog_coord.stride as i64]),
            p if self.buffer_binding_value(p).is_some() => {
                i(&[self.buffer_binding_value(p).unwrap_or(0) as i64])
            }
            _ => None,
        }
    }
}

/// Values returned by the pnames of this module that return more than one.
pub(crate) fn state_pname_count(pname: GLenum) -> Option<usize> {
    Some(match pname {
        GL_CURRENT_RASTER_COLOR
        | GL_CURRENT_RASTER_SECONDARY_COLOR
        | GL_CURRENT_RASTER_TEXTURE_COORDS
        | GL_CURRENT_RASTER_POSITION
        | GL_ACCUM_CLEAR_VALUE
        | GL_FOG_COLOR
        | GL_BLEND_COLOR
        | GL_MAP2_GRID_DOMAIN => 4,
        GL_POINT_DISTANCE_ATTENUATION => 3,
        GL_MAP1_GRID_DOMAIN | GL_MAP2_GRID_SEGMENTS => 2,
        _ => return None,
    })
}
