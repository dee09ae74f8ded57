#!/usr/bin/env python3
"""Generates fuzz/calls.c, the differential fuzzer's call table, from crates/capi/gl_api.txt.

Every entry point whose status is `implemented` or `partial` gets one generated case: argument
generators chosen by C type and parameter name (enum pools below, bounded sizes for calls that
touch memory), printing of the call as C text, the call itself and its return value.
`gen_calls.py --check` fails if fuzz/calls.c is not what this script writes.
"""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
API = ROOT / "crates/capi/gl_api.txt"
ENUMS = ROOT / "crates/gl/src/enums.rs"
OUT = ROOT / "fuzz/calls.c"
OUT_POOLS = ROOT / "fuzz/calls_pools.h"

# Parameter-name pools (GL names without the GL_ prefix). Unknown names are skipped.
POOLS = {
    "cap": "ALPHA_TEST AUTO_NORMAL BLEND COLOR_LOGIC_OP COLOR_MATERIAL CULL_FACE DEPTH_TEST DITHER FOG "
    "LIGHT0 LIGHT1 LIGHT7 LIGHTING LINE_SMOOTH LINE_STIPPLE NORMALIZE POINT_SMOOTH POLYGON_OFFSET_FILL "
    "POLYGON_SMOOTH POLYGON_STIPPLE SCISSOR_TEST STENCIL_TEST TEXTURE_1D TEXTURE_2D TEXTURE_3D "
    "TEXTURE_CUBE_MAP TEXTURE_GEN_S TEXTURE_GEN_T TEXTURE_GEN_R TEXTURE_GEN_Q RESCALE_NORMAL CLIP_PLANE0 "
    "COLOR_SUM MULTISAMPLE MAP1_VERTEX_3 VERTEX_ARRAY NORMAL_ARRAY COLOR_ARRAY TEXTURE_COORD_ARRAY "
    "EDGE_FLAG_ARRAY INDEX_ARRAY FOG_COORD_ARRAY SECONDARY_COLOR_ARRAY POINT_SPRITE",
    "array": "VERTEX_ARRAY NORMAL_ARRAY COLOR_ARRAY TEXTURE_COORD_ARRAY EDGE_FLAG_ARRAY INDEX_ARRAY "
    "FOG_COORD_ARRAY SECONDARY_COLOR_ARRAY",
    "target": "TEXTURE_1D TEXTURE_2D TEXTURE_3D PROXY_TEXTURE_1D PROXY_TEXTURE_2D PROXY_TEXTURE_3D "
    "TEXTURE_CUBE_MAP TEXTURE_CUBE_MAP_POSITIVE_X ARRAY_BUFFER ELEMENT_ARRAY_BUFFER PIXEL_PACK_BUFFER "
    "PIXEL_UNPACK_BUFFER TEXTURE_ENV POINT_SPRITE TEXTURE_FILTER_CONTROL PERSPECTIVE_CORRECTION_HINT "
    "POINT_SMOOTH_HINT LINE_SMOOTH_HINT FOG_HINT GENERATE_MIPMAP_HINT CLAMP_READ_COLOR",
    "format": "RGBA RGB ALPHA LUMINANCE LUMINANCE_ALPHA INTENSITY RED GREEN BLUE BGR BGRA DEPTH_COMPONENT "
    "STENCIL_INDEX COLOR_INDEX DEPTH_STENCIL",
    "type": "UNSIGNED_BYTE BYTE UNSIGNED_SHORT SHORT UNSIGNED_INT INT FLOAT DOUBLE BITMAP "
    "UNSIGNED_BYTE_3_3_2 UNSIGNED_SHORT_5_6_5 UNSIGNED_SHORT_4_4_4_4 UNSIGNED_SHORT_5_5_5_1 "
    "UNSIGNED_INT_8_8_8_8 UNSIGNED_INT_8_8_8_8_REV UNSIGNED_INT_2_10_10_10_REV 2_BYTES 3_BYTES 4_BYTES "
    "COLOR DEPTH STENCIL",
    "internalformat": "RGBA RGB ALPHA LUMINANCE LUMINANCE_ALPHA INTENSITY RGBA8 RGB8 RGB5 RGBA4 RGB5_A1 "
    "ALPHA8 LUMINANCE8 INTENSITY8 R3_G3_B2 RGB10_A2 RGBA16 DEPTH_COMPONENT DEPTH_COMPONENT16 "
    "DEPTH_COMPONENT24 COMPRESSED_RGB COMPRESSED_RGBA BGRA",
    "mode": "POINTS LINES LINE_LOOP LINE_STRIP TRIANGLES TRIANGLE_STRIP TRIANGLE_FAN QUADS QUAD_STRIP "
    "POLYGON COMPILE COMPILE_AND_EXECUTE FRONT BACK FRONT_AND_BACK POINT LINE FILL FLAT SMOOTH CW CCW "
    "MODELVIEW PROJECTION TEXTURE COLOR RENDER SELECT FEEDBACK NICEST FASTEST DONT_CARE "
    "AMBIENT_AND_DIFFUSE DIFFUSE EMISSION ADD ACCUM LOAD RETURN MULT FRONT_LEFT NONE "
    "FIRST_VERTEX_CONVENTION LAST_VERTEX_CONVENTION",
    "face": "FRONT BACK FRONT_AND_BACK",
    "func": "NEVER LESS EQUAL LEQUAL GREATER NOTEQUAL GEQUAL ALWAYS",
    "sfactor": "ZERO ONE SRC_COLOR ONE_MINUS_SRC_COLOR DST_COLOR ONE_MINUS_DST_COLOR SRC_ALPHA "
    "ONE_MINUS_SRC_ALPHA DST_ALPHA ONE_MINUS_DST_ALPHA SRC_ALPHA_SATURATE CONSTANT_COLOR CONSTANT_ALPHA",
    "light": "LIGHT0 LIGHT1 LIGHT2 LIGHT7",
    "coord": "S T R Q",
    "texture": "TEXTURE0 TEXTURE1 TEXTURE2 TEXTURE3 TEXTURE7",
    "map": "PIXEL_MAP_I_TO_I PIXEL_MAP_S_TO_S PIXEL_MAP_I_TO_R PIXEL_MAP_I_TO_G PIXEL_MAP_I_TO_B "
    "PIXEL_MAP_I_TO_A PIXEL_MAP_R_TO_R PIXEL_MAP_G_TO_G PIXEL_MAP_B_TO_B PIXEL_MAP_A_TO_A",
    "name": "VENDOR RENDERER VERSION EXTENSIONS",
    "access": "READ_ONLY WRITE_ONLY READ_WRITE",
    "usage": "STATIC_DRAW DYNAMIC_DRAW STREAM_DRAW STATIC_READ STREAM_COPY",
    "op": "ACCUM LOAD RETURN MULT ADD",
    "fail": "KEEP ZERO REPLACE INCR DECR INVERT INCR_WRAP DECR_WRAP",
    "pname": "AMBIENT DIFFUSE SPECULAR POSITION SPOT_DIRECTION SPOT_EXPONENT SPOT_CUTOFF "
    "CONSTANT_ATTENUATION LINEAR_ATTENUATION QUADRATIC_ATTENUATION EMISSION SHININESS "
    "AMBIENT_AND_DIFFUSE COLOR_INDEXES LIGHT_MODEL_AMBIENT LIGHT_MODEL_LOCAL_VIEWER LIGHT_MODEL_TWO_SIDE "
    "LIGHT_MODEL_COLOR_CONTROL TEXTURE_MIN_FILTER TEXTURE_MAG_FILTER TEXTURE_WRAP_S TEXTURE_WRAP_T "
    "TEXTURE_WRAP_R TEXTURE_BORDER_COLOR TEXTURE_PRIORITY TEXTURE_MIN_LOD TEXTURE_MAX_LOD "
    "TEXTURE_BASE_LEVEL TEXTURE_MAX_LEVEL GENERATE_MIPMAP TEXTURE_COMPARE_MODE DEPTH_TEXTURE_MODE "
    "TEXTURE_LOD_BIAS TEXTURE_ENV_MODE TEXTURE_ENV_COLOR COMBINE_RGB COMBINE_ALPHA SOURCE0_RGB "
    "OPERAND0_RGB RGB_SCALE ALPHA_SCALE COORD_REPLACE TEXTURE_GEN_MODE OBJECT_PLANE EYE_PLANE FOG_MODE "
    "FOG_DENSITY FOG_START FOG_END FOG_COLOR FOG_INDEX FOG_COORD_SRC UNPACK_ROW_LENGTH UNPACK_SKIP_ROWS "
    "UNPACK_SKIP_PIXELS UNPACK_ALIGNMENT UNPACK_SWAP_BYTES UNPACK_LSB_FIRST UNPACK_IMAGE_HEIGHT "
    "UNPACK_SKIP_IMAGES PACK_ROW_LENGTH PACK_SKIP_ROWS PACK_SKIP_PIXELS PACK_ALIGNMENT PACK_SWAP_BYTES "
    "PACK_IMAGE_HEIGHT PACK_SKIP_IMAGES MAP_COLOR MAP_STENCIL INDEX_SHIFT INDEX_OFFSET RED_SCALE "
    "RED_BIAS GREEN_SCALE ALPHA_BIAS DEPTH_SCALE DEPTH_BIAS TEXTURE_WIDTH TEXTURE_HEIGHT TEXTURE_DEPTH "
    "TEXTURE_INTERNAL_FORMAT TEXTURE_BORDER TEXTURE_RED_SIZE TEXTURE_COMPRESSED "
    "TEXTURE_COMPRESSED_IMAGE_SIZE TEXTURE_RESIDENT BUFFER_SIZE BUFFER_USAGE BUFFER_ACCESS BUFFER_MAPPED "
    "BUFFER_MAP_POINTER VERTEX_ARRAY_POINTER NORMAL_ARRAY_POINTER COLOR_ARRAY_POINTER "
    "TEXTURE_COORD_ARRAY_POINTER FEEDBACK_BUFFER_POINTER SELECTION_BUFFER_POINTER POINT_SIZE_MIN "
    "POINT_SIZE_MAX POINT_DISTANCE_ATTENUATION POINT_FADE_THRESHOLD_SIZE",
}
POOLS["dfactor"] = POOLS["sfactor"]
POOLS["prim"] = "POINTS LINES LINE_LOOP LINE_STRIP TRIANGLES TRIANGLE_STRIP TRIANGLE_FAN QUADS QUAD_STRIP POLYGON"
POOLS["zfail"] = POOLS["zpass"] = POOLS["sfail"] = POOLS["dpfail"] = POOLS["dppass"] = POOLS["fail"]
POOLS["opcode"] = "CLEAR AND COPY XOR OR NOOP INVERT SET"
POOLS["plane"] = "CLIP_PLANE0 CLIP_PLANE5 S T"
POOLS["src"] = POOLS["mode"]
POOLS["buffer"] = "FRONT BACK FRONT_LEFT BACK_LEFT LEFT RIGHT FRONT_AND_BACK NONE AUX0"
# Values of enum-valued GLint/GLfloat params (glTexParameteri, glFogi, glTexEnvi, ...).
VALUE_ENUMS = (
    "NEAREST LINEAR NEAREST_MIPMAP_NEAREST LINEAR_MIPMAP_LINEAR NEAREST_MIPMAP_LINEAR REPEAT CLAMP "
    "CLAMP_TO_EDGE CLAMP_TO_BORDER MIRRORED_REPEAT MODULATE DECAL BLEND REPLACE ADD COMBINE "
    "ADD_SIGNED INTERPOLATE SUBTRACT DOT3_RGB DOT3_RGBA TEXTURE PRIMARY_COLOR PREVIOUS CONSTANT "
    "SRC_COLOR ONE_MINUS_SRC_COLOR SRC_ALPHA EXP EXP2 LINEAR OBJECT_LINEAR EYE_LINEAR SPHERE_MAP "
    "NORMAL_MAP REFLECTION_MAP SEPARATE_SPECULAR_COLOR SINGLE_COLOR FOG_COORD FRAGMENT_DEPTH "
    "COMPARE_R_TO_TEXTURE LUMINANCE INTENSITY ALPHA TRUE FALSE FIXED_ONLY"
)
# glGet pnames of the final state checksum.
STATE_PNAMES = (
    "CURRENT_COLOR CURRENT_NORMAL CURRENT_TEXTURE_COORDS CURRENT_RASTER_POSITION "
    "CURRENT_RASTER_POSITION_VALID CURRENT_RASTER_COLOR CURRENT_SECONDARY_COLOR CURRENT_FOG_COORD "
    "EDGE_FLAG MATRIX_MODE MODELVIEW_MATRIX PROJECTION_MATRIX TEXTURE_MATRIX "
    "MODELVIEW_STACK_DEPTH PROJECTION_STACK_DEPTH TEXTURE_STACK_DEPTH ATTRIB_STACK_DEPTH "
    "CLIENT_ATTRIB_STACK_DEPTH VIEWPORT DEPTH_RANGE SCISSOR_BOX SCISSOR_TEST COLOR_CLEAR_VALUE "
    "DEPTH_CLEAR_VALUE STENCIL_CLEAR_VALUE ACCUM_CLEAR_VALUE COLOR_WRITEMASK DEPTH_WRITEMASK "
    "STENCIL_WRITEMASK STENCIL_VALUE_MASK STENCIL_FUNC STENCIL_REF STENCIL_FAIL STENCIL_PASS_DEPTH_FAIL "
    "STENCIL_PASS_DEPTH_PASS STENCIL_TEST DEPTH_TEST DEPTH_FUNC BLEND BLEND_SRC BLEND_DST ALPHA_TEST "
    "ALPHA_TEST_FUNC ALPHA_TEST_REF CULL_FACE CULL_FACE_MODE FRONT_FACE POLYGON_MODE SHADE_MODEL "
    "LIGHTING LIGHT0 LIGHT_MODEL_AMBIENT LIGHT_MODEL_TWO_SIDE LIGHT_MODEL_LOCAL_VIEWER COLOR_MATERIAL "
    "COLOR_MATERIAL_FACE COLOR_MATERIAL_PARAMETER NORMALIZE RESCALE_NORMAL FOG FOG_MODE FOG_COLOR "
    "FOG_DENSITY FOG_START FOG_END TEXTURE_1D TEXTURE_2D TEXTURE_3D TEXTURE_BINDING_1D "
    "TEXTURE_BINDING_2D TEXTURE_BINDING_3D ACTIVE_TEXTURE CLIENT_ACTIVE_TEXTURE TEXTURE_GEN_S "
    "POINT_SIZE LINE_WIDTH LIST_BASE LIST_INDEX LIST_MODE MAX_LIST_NESTING RENDER_MODE "
    "SELECTION_BUFFER_SIZE FEEDBACK_BUFFER_SIZE NAME_STACK_DEPTH UNPACK_ALIGNMENT UNPACK_ROW_LENGTH "
    "UNPACK_SKIP_ROWS UNPACK_SKIP_PIXELS PACK_ALIGNMENT PACK_ROW_LENGTH ZOOM_X ZOOM_Y RED_SCALE "
    "RED_BIAS MAP_COLOR INDEX_SHIFT VERTEX_ARRAY VERTEX_ARRAY_SIZE VERTEX_ARRAY_TYPE VERTEX_ARRAY_STRIDE "
    "COLOR_ARRAY COLOR_ARRAY_SIZE NORMAL_ARRAY TEXTURE_COORD_ARRAY ARRAY_BUFFER_BINDING "
    "ELEMENT_ARRAY_BUFFER_BINDING DRAW_BUFFER READ_BUFFER PERSPECTIVE_CORRECTION_HINT FOG_HINT "
    "PROVOKING_VERTEX CLAMP_READ_COLOR COLOR_SUM LIGHT_MODEL_COLOR_CONTROL"
)

VERTEXISH = re.compile(
    r"^gl(Vertex[234]|Color[34]|Normal3|TexCoord[1-4]|MultiTexCoord|SecondaryColor3|FogCoord|EdgeFlag"
    r"|Material|ArrayElement|CallList|Index[a-z])"
)
# Calls that size or read memory: their integer sizes stay small (no memory or time bombs).
BOUNDED = re.compile(
    r"Tex|Pixel|Bitmap|Copy|Map|Buffer|Lists|Select|Feedback|Draw|Array|Pointer|Element|Accum|Name|Quer"
)
SCALAR = {
    "GLenum": "E", "GLint": "I", "GLsizei": "I", "GLuint": "U", "GLfloat": "F", "GLclampf": "F",
    "GLdouble": "D", "GLclampd": "D", "GLshort": "S", "GLushort": "US", "GLbyte": "B",
    "GLubyte": "UB", "GLboolean": "Z", "GLbitfield": "M", "GLsizeiptr": "P", "GLintptr": "P",
}


def load_enums():
    vals = {}
    for m in re.finditer(r"pub const GL_(\w+): \w+ = (0x[0-9A-Fa-f]+|\d+);", ENUMS.read_text()):
        vals.setdefault(m.group(1), int(m.group(2), 0))
    return vals


def parse_params(s):
    s = s.strip()
    if s == "void":
        return []
    out = []
    for p in s.split(","):
        p = p.strip()
        m = re.match(r"^(.*?)(\w+)$", p)
        ctype, name = m.group(1).strip(), m.group(2)
        out.append((ctype, name))
    return out


def main():
    check = "--check" in sys.argv
    enums = load_enums()
    funcs = []
    for line in API.read_text().splitlines():
        if not line or line.startswith("#"):
            continue
        cols = line.split("\t")
        if len(cols) < 6 or cols[5] not in ("implemented", "partial"):
            continue
        if cols[0] == "glGetError":
            continue  # the runner calls it after every call
        funcs.append((cols[0], cols[1].strip(), parse_params(cols[2])))

    o = []
    w = o.append
    w("/* Generated by fuzz/gen_calls.py from crates/capi/gl_api.txt; do not edit. */")
    w("")

    def pool_array(cname, names):
        vs = []
        for n in names.split():
            if n in enums:
                vs.append(enums[n])
        vs = sorted(set(vs))
        w(f"static const GLenum {cname}[] = {{{', '.join(hex(v) for v in vs)}}};")
        return cname

    pool_of = {}
    for k, v in sorted(POOLS.items()):
        pool_of[k] = pool_array(f"pool_{k}", v)
    pool_array("pool_values", VALUE_ENUMS)
    pool_array("pool_getpname", STATE_PNAMES + " " + POOLS["pname"])
    allv = sorted(set(enums.values()))
    w(f"static const GLenum pool_all[] = {{{', '.join(hex(v) for v in allv)}}};")
    bits = sorted(set(v for n, v in enums.items() if n.endswith("_BIT") and v))
    w(f"static const GLbitfield pool_bits[] = {{{', '.join(hex(v) for v in bits)}}};")
    w("#define NPOOL(p) (sizeof(p) / sizeof((p)[0]))")
    st = [(n, enums[n]) for n in STATE_PNAMES.split() if n in enums]
    w("static const struct { const char *name; GLenum e; } state_pnames[] = {")
    for n, v in st:
        w(f'    {{"GL_{n}", {hex(v)}}},')
    w("};")
    w(f"#define NSTATE {len(st)}")
    pools_text = "\n".join(o) + "\n"
    o.clear()
    w("/* Generated by fuzz/gen_calls.py from crates/capi/gl_api.txt; do not edit. */")
    w(f"#define NFUNCS {len(funcs)}")
    w("static const char *const func_names[NFUNCS] = {")
    for n, _, _ in funcs:
        w(f'    "{n}",')
    w("};")
    w("static const unsigned char func_vertexish[NFUNCS] = {")
    w("    " + ", ".join("1" if VERTEXISH.match(n) else "0" for n, _, _ in funcs))
    w("};")
    w("")
    w("/* Generates, prints and (if exec) runs call `f` of the table. */")
    w("static void fuzz_call(int f, int exec)")
    w("{")
    w("    switch (f) {")
    for fi, (name, ret, params) in enumerate(funcs):
        bounded = 1 if BOUNDED.search(name) else 0
        w(f"    case {fi}: {{ /* {name} */")
        prints_at = {}
        # Element count of per-call arrays: the n/mapsize/drawcount parameter if any.
        count_param = None
        for ctype, pn in params:
            if pn in ("n", "mapsize", "drawcount", "primcount") and "*" not in ctype:
                count_param = pn
        args = [f"a{i}" for i in range(len(params))]
        count_var = None
        for i, (ctype, pn) in enumerate(params):
            if pn == count_param and "*" not in ctype:
                count_var = f"a{i}"
        # Scalars first, so that per-call arrays can be sized by them.
        order = [i for i, (c, _) in enumerate(params) if "*" not in c]
        order += [i for i, (c, _) in enumerate(params) if "*" in c]
        for i in order:
            ctype, pn = params[i]
            v = f"a{i}"
            base = ctype.replace("const", "").strip()
            if "*" not in ctype:
                k = SCALAR[ctype]
                if k == "E":
                    pool = pool_of.get(pn.lower(), "pool_all")
                    if re.match(r"glGet(Boolean|Integer|Float|Double)v$", name):
                        pool = "pool_getpname"
                    if pn == "mode" and re.search(r"Begin|Draw(Arrays|Elements|RangeElements)", name):
                        pool = "pool_prim"
                    if pn == "type" and name == "glCallLists":
                        pool = "pool_type"
                    w(f"        GLenum {v} = g_enum({pool}, NPOOL({pool}));")
                    prints_at[i] = (f'pr_hex({v});')
                elif k in ("I", "U"):
                    ct = "GLint" if ctype in ("GLint", "GLsizei") else "GLuint"
                    enumish = {"param": 1, "internalformat": 2, "components": 2}.get(pn.lower(), 0)
                    if name.startswith("glPixelStore"):
                        enumish = 0  # pixel-store values are sizes that scale image addresses
                    if pn in ("list", "range") or pn.endswith("list"):
                        # glDeleteLists' range reaches 2^20 (Mesa's time grows with the range:
                        # INT_MAX takes seconds); glGenLists' range creates that many lists.
                        rng = "g_del_range()" if name == "glDeleteLists" else f"g_int({bounded}, 0)"
                        w(f"        {ctype} {v} = ({ctype})g_listname();" if pn != "range" else f"        {ctype} {v} = ({ctype}){rng};")
                    elif ctype == "GLuint" and pn in ("texture", "buffer", "name", "base"):
                        w(f"        {ctype} {v} = ({ctype})g_name();")
                    else:
                        w(f"        {ctype} {v} = ({ctype})g_int({bounded}, {enumish});")
                    prints_at[i] = (f'pr_int((long long){v});' if ct == "GLint" else f'pr_uint({v});')
                elif k == "F":
                    paramish = 1 if pn.lower().startswith("param") and not name.startswith("glPixelStore") else 0
                    w(f"        {ctype} {v} = ({ctype})g_double({bounded}, {paramish});")
                    prints_at[i] = (f"pr_float({v});")
                elif k == "D":
                    w(f"        {ctype} {v} = g_double({bounded}, {1 if pn.lower().startswith('param') else 0});")
                    prints_at[i] = (f"pr_double({v});")
                elif k in ("S", "US", "B", "UB"):
                    w(f"        {ctype} {v} = ({ctype})g_small_int({ {'S': 16, 'US': 16, 'B': 8, 'UB': 8}[k]}, {1 if k in ('S', 'B') else 0});")
                    prints_at[i] = (f'pr_int((long long){v});')
                elif k == "Z":
                    w(f"        GLboolean {v} = g_bool();")
                    prints_at[i] = (f'pr_int((long long){v});')
                elif k == "M":
                    w(f"        GLbitfield {v} = g_mask();")
                    prints_at[i] = (f'pr_hex({v});')
                elif k == "P":
                    w(f"        {ctype} {v} = ({ctype})g_int(1, 0) * (g_below(4) == 0 ? 64 : 1);")
                    prints_at[i] = (f'pr_int((long long){v});')
                continue
            is_const = ctype.startswith("const")
            if "* *" in ctype or "**" in ctype:
                # glGetPointerv / glGetBufferPointerv output.
                w(f"        void **{v} = (void **)out_ptr();")
                prints_at[i] = ('pr_str("(void **)OUT");')
                continue
            if "*const *" in ctype:
                w(f"        const void *const *{v} = g_index_ptrs({count_var});")
                prints_at[i] = (f"pr_index_ptrs({count_var});")
                continue
            if not is_const:
                if pn == "buffer" and name in ("glFeedbackBuffer", "glSelectBuffer"):
                    w(f"        {base} {v} = ({base})out_ptr_keep();")
                    prints_at[i] = (f'pr_str("({base})OUTK");')
                else:
                    w(f"        {base} {v} = ({base})out_ptr();")
                    prints_at[i] = (f'pr_str("({base})OUT");')
                continue
            if base == "void *":
                if pn in ("pointer", "ptr"):
                    w(f"        const void *{v} = g_array_ptr();")
                    prints_at[i] = (f"pr_in_ptr({v});")
                elif pn == "indices" or (pn == "data" and "Buffer" in name):
                    w(f"        const void *{v} = g_zero_ptr();")
                    prints_at[i] = (f"pr_in_ptr({v});")
                elif pn == "lists":
                    w(f"        const void *{v} = g_lists(a0, a1);")
                    prints_at[i] = ("pr_lists(a0, a1);")
                else:
                    nullable = 1 if name.startswith("glTexImage") else 0
                    w(f"        const void *{v} = g_pixels_ptr({nullable});")
                    prints_at[i] = (f"pr_in_ptr({v});")
                continue
            # const T *: per-call array.
            et = base.rstrip("*").strip()
            cnt = count_var if count_var and pn not in ("v", "m", "params", "equation") else "16"
            kind = {"GLfloat": "F", "GLclampf": "F", "GLdouble": "D", "GLint": "I", "GLsizei": "I",
                    "GLuint": "U", "GLshort": "S", "GLushort": "US", "GLbyte": "B", "GLubyte": "UB",
                    "GLboolean": "Z"}[et]
            names = 1 if pn in ("textures", "buffers") else 0
            w(f"        const {et} *{v} = (const {et} *)g_array(ARR_{kind}, {cnt}, {bounded}, {names}, "
              f"{1 if pn.lower().startswith('param') else 0});")
            prints_at[i] = (f'pr_array(ARR_{kind}, "{et}", {v}, {cnt});')
        prints = [prints_at[i] for i in range(len(params))]
        pre = ""
        if name in ("glCallList", "glCallLists"):
            pre = f"list_guard({'1' if name == 'glCallList' else 'a0'}); "
        w(f"        {pre}pr_begin(\"{name}\");")
        for j, p in enumerate(prints):
            if j:
                w('        pr_str(", ");')
            w(f"        {p}")
        w("        pr_call_end();")
        need_out = any("*" in c and not c.startswith("const") for c, _ in params)
        call = f"{name}({', '.join(args)})"
        w("        if (exec) {")
        if need_out:
            w("            out_prefill();")
        if ret == "void":
            w(f"            {call};")
            w("            pr_ret_none();")
        elif ret in ("GLboolean", "GLint", "GLuint", "GLenum"):
            w(f"            long long r = (long long){call};")
            w("            pr_ret_int(r);")
        else:
            w(f"            const void *r = (const void *){call};")
            w("            pr_ret_ptr(r);")
        if any("* *" in c for c, _ in params):
            w("            fix_ptr_out();")
        w(f"            pr_outhash({1 if need_out or name == 'glRenderMode' else 0});")
        w("        } else {")
        w("            pr_skipped();")
        w("        }")
        if name == "glBegin":
            w("        st_in_begin = 1;")
        elif name == "glEnd":
            w("        st_in_begin = 0;")
        elif name == "glNewList":
            w("        if (!st_compiling) { st_compiling = 1; st_list_entries = 0; }")
        elif name == "glEndList":
            w("        st_compiling = 0;")
        elif name in ("glCallList", "glCallLists"):
            w(f"        if (st_compiling) st_list_entries += {'1' if name == 'glCallList' else '(a0 > 0 ? a0 : 0)'};")
        w("        break;")
        w("    }")
    w("    }")
    w("}")
    text = "\n".join(o) + "\n"
    if check:
        for path, t in ((OUT, text), (OUT_POOLS, pools_text)):
            if not path.exists() or path.read_text() != t:
                print(f"{path.relative_to(ROOT)} is stale: run fuzz/gen_calls.py", file=sys.stderr)
                sys.exit(1)
        return
    OUT.write_text(text)
    OUT_POOLS.write_text(pools_text)
    print(f"wrote {OUT} ({len(funcs)} entry points)")


if __name__ == "__main__":
    main()
