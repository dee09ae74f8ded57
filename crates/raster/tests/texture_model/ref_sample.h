/* ref_sample.h - C reference model of Mesa 22.3.6 llvmpipe texture sampling for the GL 1.x
 * fixed-function pipeline (gallivm lp_bld_sample*.c), see FINDINGS.md.
 * Plain C, no GL calls.  Build together with ref_sample.c. */
#ifndef REF_SAMPLE_H
#define REF_SAMPLE_H
#include <stdint.h>

/* gallium enums (values as in p_defines.h) */
enum { RS_WRAP_REPEAT = 0, RS_WRAP_CLAMP = 1, RS_WRAP_CLAMP_TO_EDGE = 2, RS_WRAP_CLAMP_TO_BORDER = 3,
       RS_WRAP_MIRROR_REPEAT = 4 };
enum { RS_FILTER_NEAREST = 0, RS_FILTER_LINEAR = 1 };
enum { RS_MIP_NEAREST = 0, RS_MIP_LINEAR = 1, RS_MIP_NONE = 2 };
enum { RS_TEX_1D = 1, RS_TEX_2D = 2, RS_TEX_3D = 3, RS_TEX_CUBE = 4 };
/* compare funcs (PIPE_FUNC_*) */
enum { RS_FUNC_NEVER, RS_FUNC_LESS, RS_FUNC_EQUAL, RS_FUNC_LEQUAL, RS_FUNC_GREATER,
       RS_FUNC_NOTEQUAL, RS_FUNC_GEQUAL, RS_FUNC_ALWAYS };
/* swizzle selectors */
enum { RS_SW_X = 0, RS_SW_Y = 1, RS_SW_Z = 2, RS_SW_W = 3, RS_SW_0 = 4, RS_SW_1 = 5 };

/* A texel format as llvmpipe stores it: up to 4 unsigned-normalized channels (bits[c] = 0 for
 * absent/void channels), values given per texel as integers in channel order x,y,z,w of the
 * pipe format, and the format swizzle mapping channels to RGBA (util_format_description).
 * depth = 1 for Z16/Z24X8/Z32 depth formats (one channel, sampled as float, swizzle X001 / see
 * FINDINGS). */
typedef struct {
    int bits[4];
    uint8_t swz[4];
    int depth;
} rs_format;

/* One mipmap level (for cube maps: one face of one level). texel(x,y,z)[c] =
 * data[((z*h + y)*w + x)*4 + c]. */
typedef struct {
    int w, h, d;
    const uint32_t *data;
} rs_image;

#define RS_MAX_LEVELS 15
typedef struct {
    int target;              /* RS_TEX_* */
    rs_format fmt;
    int width0, height0, depth0; /* size of level 0 of the gallium resource (normally GL level 0; FINDINGS §8) */
    int first_level, last_level; /* sampler view range: GL BASE_LEVEL .. effective max level */
    rs_image level[RS_MAX_LEVELS][6]; /* [level][face] (face 0 unless cube) */
    uint8_t view_swz[4];     /* sampler-view swizzle (identity XYZW except depth mode) */
} rs_texture;

/* pipe_sampler_state as st/mesa builds it (see rs_sampler_from_gl) */
typedef struct {
    int wrap_s, wrap_t, wrap_r;
    int min_img_filter, mag_img_filter, min_mip_filter;
    float min_lod, max_lod, lod_bias;
    float border[4];
    int compare;             /* 0 or 1 (COMPARE_R_TO_TEXTURE) */
    int compare_func;        /* RS_FUNC_* */
    int seamless;            /* GL_TEXTURE_CUBE_MAP_SEAMLESS */
} rs_sampler;

/* Helper: build the gallium sampler from GL state (compare, compare_func and seamless are left 0 - set them
 * yourself: compare = COMPARE_MODE == COMPARE_R_TO_TEXTURE on a depth texture): GL enum values of the wrap modes and filters
 * (glTexParameter), MIN_LOD/MAX_LOD, the object's and the unit's (glTexEnv) LOD bias, the border
 * colour as floats. */
void rs_sampler_from_gl(rs_sampler *s, unsigned gl_wrap_s, unsigned gl_wrap_t, unsigned gl_wrap_r,
                        unsigned gl_min_filter, unsigned gl_mag_filter, float gl_min_lod, float gl_max_lod,
                        float obj_bias, float unit_bias, const float border[4]);

/* Sample one 2x2 quad.  tc[p] = interpolated (s,t,r,q) of quad pixel p, p = 0 top-left, 1 top-right,
 * 2 bottom-left, 3 bottom-right in gallium's y-down space (quads are aligned to even x and even
 * y-down).  partner_tc = the same for the quad llvmpipe processes in the same 8-wide vector: the
 * quad at x ^ 2 (same y-down rows) - only used when the SoA path with MIN_FILTER != MAG_FILTER
 * is taken; may be NULL otherwise.  Returns RGBA8 in out[p] as llvmpipe writes it to an RGBA8
 * colour buffer with GL_REPLACE (texture RGBA passed through). */
void rs_sample_quad(const rs_texture *tex, const rs_sampler *samp, const float tc[4][4],
                    const float partner_tc[4][4], uint8_t out[4][4]);

/* Same, but returns the float RGBA the sampler produces (before colour-buffer conversion). */
void rs_sample_quad_f(const rs_texture *tex, const rs_sampler *samp, const float tc[4][4],
                      const float partner_tc[4][4], float out[4][4]);

/* Which path is taken (1 = AoS 8-bit fixed point, 0 = SoA float). */
int rs_uses_aos(const rs_texture *tex, const rs_sampler *samp);

/* llvmpipe float -> unorm8 colour-buffer conversion (lp_build_clamped_float_to_unsigned_norm). */
uint8_t rs_float_to_unorm8(float x);

#endif
