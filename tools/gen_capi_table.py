#!/usr/bin/env python3
"""The C ABI's declarative table of GL 1.0-1.5 entry points (crates/capi/gl_api.txt).

Modes:
  table     Parse every GL 1.0-1.3 prototype of /usr/include/GL/gl.h (up to the extension section)
            and the GL_VERSION_1_4 / GL_VERSION_1_5 blocks of GL/glext.h, and write
            crates/capi/gl_api.txt. Columns edited by hand (method, conv, status) are kept for
            entries already in the table.
  header    Write crates/capi/include/GL/gl.h: fixedgl's own gl.h (types, GL 1.0-1.5 enums,
            prototypes from the table), so the drop-in builds with no Mesa headers installed.
  coverage  Write docs/api-coverage.md from the table.
  sync      Set the status column from what the core has: every marshallable entry is tried as
            implemented and those whose core method the compiler reports absent become missing
            (runs `cargo build -p capi`).

Table columns (tab-separated): name, return type, C parameters, core method ('-' for none),
conv, status (implemented | partial | missing), note.
conv says how the C arguments reach the core method:
  -          scalars passed as they are; pointer arguments marshalled by their kind (below)
  custom     a hand-written body in crates/capi/src/custom.rs
  f32        route an integer/double form to the float method named in `method`: every numeric
             argument converted with `as f32` (positions, texture coordinates)
  unorm      as f32, integers mapped c / (2^b - 1) (unsigned colours, mesa-behaviour.md section 3)
  snorm      as f32, integers mapped (2c + 1) / (2^b - 1) (signed colours and normals)
Pointer kinds (derived by the build script from the name and the parameter): vN (a fixed array
of N values), pname (a slice of gl::pname_count(pname) values), n (a slice of the parameter n's
length), out:pname / outN / out:n (the same, written by the core), ptr (a pointer the build
script cannot marshal: the entry must be missing or custom).
"""
import os, re, sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TABLE = os.path.join(ROOT, 'crates/capi/gl_api.txt')
HEADER = os.path.join(ROOT, 'crates/capi/include/GL/gl.h')
COVERAGE = os.path.join(ROOT, 'docs/api-coverage.md')


def sources():
    gl = open('/usr/include/GL/gl.h').read()
    core = gl[:gl.index('GL_ARB_multitexture (ARB extension 1')]
    ext = open('/usr/include/GL/glext.h').read()
    blocks = []
    for ver in ('GL_VERSION_1_4', 'GL_VERSION_1_5'):
        s = ext.index('#ifndef %s\n' % ver)
        e = ext.index('#endif /* %s */' % ver, s)
        blocks.append((ver, ext[s:e]))
    return core, blocks


def prototypes(text):
    for m in re.finditer(r'GLAPI\s+([^;]*?)\s*(?:GLAPIENTRY|APIENTRY)\s*(gl\w+)\s*\(([^;]*?)\)\s*;', text, re.S):
        ret = ' '.join(m.group(1).split())
        params = ' '.join(m.group(3).split())
        params = re.sub(r'\s*\*\s*', ' *', params).replace('* const*', '*const*').replace('*const*', ' *const *')
        params = re.sub(r'(\w+)\s*\[\d+\]', r'*\1', params)  # `const GLfloat m[16]` -> `const GLfloat *m`
        params = re.sub(r'\s*\*\s*', ' *', params)
        params = ', '.join(p.strip() for p in params.split(','))
        if params in ('void', ''):
            params = 'void'
        yield m.group(2), ret.replace('GLvoid', 'void'), params.replace('GLvoid', 'void')


# Names whose last letters look like a type suffix but are words.
WHOLE = {'End', 'IsEnabled'}


def method_name(name):
    """glLightfv -> light_fv, glColor4ubv -> color_4ubv, glTexImage2D -> tex_image_2d."""
    base = name[2:]
    suffix = ''
    m = re.match(r'^(.*?[a-z])([1-4]?)(ub|us|ui|b|s|i|f|d)(v?)$', base)
    if m and base not in WHOLE:
        word, digit, ty, v = m.groups()
        # byte and short forms always carry a count, except glIndexs and glRects
        if ty not in ('b', 's') or digit or word in ('Index', 'Rect'):
            base, suffix = word, digit + ty + v
    m = re.match(r'^(.*?)([1-4])$', base)  # EvalMesh1 -> eval_mesh_1
    if m and not suffix:
        base, suffix = m.group(1), m.group(2)
    s = re.sub(r'([1-4])D', r'\1d', base)
    s = re.sub(r'(?<=[a-z])([A-Z0-9])', r'_\1', s).lower()
    return s + ('_' + suffix if suffix else '')


CUSTOM = {'glGetString', 'glFlush', 'glFinish', 'glVertexPointer', 'glNormalPointer', 'glColorPointer',
          'glDrawArrays', 'glDrawElements', 'glDrawRangeElements', 'glArrayElement', 'glMultiDrawArrays',
          'glMultiDrawElements', 'glReadPixels', 'glGetPointerv', 'glGetError', 'glEnableClientState',
          'glDisableClientState', 'glSecondaryColorPointer', 'glEnable'}
FIXED = {'glClipPlane': 'v4', 'glGetClipPlane': 'out4', 'glPolygonStipple': 'v128',
         'glGetPolygonStipple': 'out128', 'glRectdv': 'v2', 'glRectfv': 'v2', 'glRectiv': 'v2',
         'glRectsv': 'v2'}


def default_conv(name, params):
    """How the build script marshals the pointer arguments of `name` (see the module doc)."""
    if name in CUSTOM:
        return 'custom'
    if name in FIXED:
        return FIXED[name]
    if '*' not in params:
        return '-'
    ptrs = [p for p in params.split(', ') if '*' in p]
    if re.search(r'(Load|Mult)(Transpose)?Matrix[fd]$', name):
        return 'v16'
    m = re.search(r'([1-4])(ub|us|ui|b|s|i|f|d)v$', name)
    if m and all(p.startswith('const ') for p in ptrs):
        return 'v' + m.group(1)
    if re.search(r'(Index|FogCoord)(ub|us|ui|b|s|i|f|d)v$|EdgeFlagv$', name):
        return 'v1'
    names = [p.split()[-1].lstrip('*') for p in params.split(', ')]
    if 'pname' in names and len(ptrs) == 1 and ptrs[0].split()[-1] == '*params' and 'void' not in ptrs[0]:
        return 'pname' if ptrs[0].startswith('const ') else 'out:pname'
    if 'n' in names and len(ptrs) == 1 and 'void' not in ptrs[0]:
        return 'n' if ptrs[0].startswith('const ') else 'out:n'
    return 'ptr'


def read_table():
    rows = {}
    if not os.path.exists(TABLE):
        return rows
    for line in open(TABLE):
        if line.startswith('#') or not line.strip():
            continue
        f = line.rstrip('\n').split('\t')
        f += [''] * (7 - len(f))
        rows[f[0]] = f
    return rows


def mode_table():
    core, blocks = sources()
    old = read_table()
    out = ['# fixedgl C ABI: every GL 1.0-1.5 entry point. Generated by tools/gen_capi_table.py table;',
           '# method, conv, status and note are edited by hand. See the script for the columns.',
           '# name\treturn\tparameters\tmethod\tconv\tstatus\tnote']
    seen = set()
    sections = [('GL 1.0-1.3 (gl.h)', core)] + [(v.replace('GL_VERSION_', 'GL ').replace('_', '.') + ' (glext.h)', t)
                                              for v, t in blocks]
    for title, text in sections:
        out.append('# ' + title)
        for name, ret, params in prototypes(text):
            if name in seen:
                continue
            seen.add(name)
            if name in old:
                o = old[name]
                out.append('\t'.join([name, ret, params, o[3], o[4], o[5], o[6]]).rstrip('\t'))
            else:
                out.append('\t'.join([name, ret, params, method_name(name), default_conv(name, params), 'missing']))
    extra = [o for n, o in old.items() if n not in seen]
    if extra:  # entries added by hand beyond GL 1.5 are kept
        out.append('# Later entry points, and aliases of the advertised extensions\' entry points, that Mesa 22.3.6 exports')
        out += ['\t'.join(o).rstrip('\t') for o in extra]
    open(TABLE, 'w').write('\n'.join(out) + '\n')
    print('%d entry points' % (len(seen) + len(extra)), file=sys.stderr)


def mode_header():
    core, blocks = sources()
    seen = {}
    for text in [core] + [t for _, t in blocks]:
        for m in re.finditer(r'^#define\s+(GL_[A-Z0-9_]+)\s+(0x[0-9A-Fa-f]+|\d+)\s*$', text, re.M):
            if not re.match(r'GL_VERSION_\d', m.group(1)) and m.group(1) not in seen:
                seen[m.group(1)] = m.group(2)
    rows = read_table()
    h = ['/* fixedgl: GL/gl.h for OpenGL 1.0-1.5 (the API fixedgl\'s libGL/libOSMesa export).',
         ' * Generated by tools/gen_capi_table.py header from the enum values and prototypes of the',
         ' * GL 1.5 API; do not edit by hand. */',
         '#ifndef __gl_h_', '#define __gl_h_', '#define __GL_H__', '', '#include <stddef.h>', '',
         '#ifndef GLAPI', '#define GLAPI extern', '#endif', '#ifndef GLAPIENTRY', '#define GLAPIENTRY', '#endif',
         '#ifndef APIENTRY', '#define APIENTRY GLAPIENTRY', '#endif', '#ifndef APIENTRYP',
         '#define APIENTRYP APIENTRY *', '#endif', '#ifndef GLAPIENTRYP', '#define GLAPIENTRYP GLAPIENTRY *',
         '#endif', '', '#ifdef __cplusplus', 'extern "C" {', '#endif', '',
         '#define GL_VERSION_1_1 1', '#define GL_VERSION_1_2 1', '#define GL_VERSION_1_3 1',
         '#define GL_VERSION_1_4 1', '#define GL_VERSION_1_5 1', '#define GL_ARB_imaging 1', '',
         'typedef unsigned int GLenum;', 'typedef unsigned char GLboolean;', 'typedef unsigned int GLbitfield;',
         'typedef void GLvoid;', 'typedef signed char GLbyte;', 'typedef short GLshort;', 'typedef int GLint;',
         'typedef unsigned char GLubyte;', 'typedef unsigned short GLushort;', 'typedef unsigned int GLuint;',
         'typedef int GLsizei;', 'typedef float GLfloat;', 'typedef float GLclampf;', 'typedef double GLdouble;',
         'typedef double GLclampd;', 'typedef ptrdiff_t GLintptr;',
         'typedef ptrdiff_t GLsizeiptr;', '']
    for n, v in seen.items():
        h.append('#define %s %s' % (n, v))
    h.append('')
    for name, f in rows.items():
        h.append('GLAPI %s GLAPIENTRY %s(%s);' % (f[1], name, f[2]))
    h += ['', '#ifdef __cplusplus', '}', '#endif', '', '#endif /* __gl_h_ */', '']
    os.makedirs(os.path.dirname(HEADER), exist_ok=True)
    open(HEADER, 'w').write('\n'.join(h))


def mode_coverage():
    rows = read_table()
    counts = {}
    for f in rows.values():
        counts[f[5]] = counts.get(f[5], 0) + 1
    d = ['# GL 1.0-1.5 entry points in fixedgl\'s C ABI', '',
         'Generated from `crates/capi/gl_api.txt` by `python3 tools/gen_capi_table.py coverage`; do not edit.', '',
         'Every entry point below is exported by `libOSMesa.so.8` (and reached through `libGL.so.1`) with its',
         'C signature. *implemented*: forwarded to the core. *partial*: forwarded, with the limits in the note.',
         '*missing*: the call records GL_INVALID_OPERATION and prints one line on stderr the first time',
         '(silenced by `FIXEDGL_QUIET=1`).', '',
         '## Using the drop-in', '',
         '`cargo xtask dropin` lays out `target/dropin/`: `libOSMesa.so.8` (+ `libOSMesa.so`), `libGL.so.1`',
         '(a shim whose only content is DT_NEEDED libOSMesa.so.8, so both names reach one GL state; `libGL.so`',
         'is a linker script), `include/GL/{gl.h,osmesa.h}` and `pkgconfig/{osmesa,gl}.pc`.', '',
         '```sh',
         'PKG_CONFIG_PATH=target/dropin/pkgconfig cc x.c $(pkg-config --cflags --libs osmesa) -lGLU',
         'LD_LIBRARY_PATH=target/dropin ./a.out          # also works for binaries built against Mesa',
         'PYOPENGL_PLATFORM=osmesa LD_LIBRARY_PATH=target/dropin /usr/bin/python3 script.py',
         '```', '',
         'OSMesa behaviour follows Mesa 22.3.6 (shared/reference/mesa-behaviour.md section 5) with these',
         'differences: OSMesaGetProcAddress returns NULL for names fixedgl does not export (Mesa returns a',
         'stub); OSMesaPostprocess filters are not implemented (noted on stderr); OSMESA_CORE_PROFILE and',
         'versions above 1.5 are refused; re-binding a context to a buffer of another type keeps the first',
         'binding\'s colour precision. Mesa\'s quirks that are matched:',
         '16-bit and float BGRA/ARGB buffers receive RGBA order, an RGB/GL_UNSIGNED_SHORT buffer receives',
         'zeros. Rendered images match Mesa within 1 LSB of the buffer\'s own precision in every format',
         '(crates/capi/tests/dropin.rs); Mesa 22.3.6 corrupts drawn pixels of RGB/GL_UNSIGNED_BYTE buffers',
         '(stray 255 bytes), which fixedgl does not reproduce: its RGB buffers equal Mesa\'s RGBA rendering.', '',
         'Totals: ' + ', '.join('%s %d' % (k, counts.get(k, 0)) for k in ('implemented', 'partial', 'missing')) +
         ' (of %d).' % len(rows), '',
         '| entry point | status | core method | note |', '|---|---|---|---|']
    for name, f in rows.items():
        d.append('| `%s` | %s | %s | %s |' % (name, f[5], '`%s`' % f[3] if f[3] != '-' else '-', f[6]))
    open(COVERAGE, 'w').write('\n'.join(d) + '\n')


def write_rows(rows):
    lines = open(TABLE).readlines()
    out = []
    for line in lines:
        name = line.split('\t', 1)[0]
        out.append(line if line.startswith('#') or name not in rows else '\t'.join(rows[name]).rstrip('\t') + '\n')
    open(TABLE, 'w').writelines(out)


def mode_sync():
    """Marks every marshallable entry implemented, then builds crates/capi and marks missing
    each entry whose core method the compiler reports absent (`no method named`), until the
    crate builds. Entries marked partial keep their status."""
    import subprocess
    saved = open(TABLE).read()
    rows = read_table()
    for f in rows.values():
        if f[5] == 'missing' and f[4] not in ('ptr',):
            f[5] = 'implemented'
    write_rows(rows)
    while True:
        r = subprocess.run(['cargo', 'build', '-p', 'capi', '--message-format=short'], cwd=ROOT,
                           capture_output=True, text=True)
        absent = set(re.findall(r"no method named `(\w+)` found for mutable reference `&mut gl::Context`", r.stderr))
        if r.returncode == 0 or not absent:
            break
        for f in rows.values():
            if f[3] in absent and f[4] != 'custom':
                f[5] = 'missing'
        write_rows(rows)
    if r.returncode != 0:
        open(TABLE, 'w').write(saved)  # the core does not build right now: keep the old table
        sys.exit(r.stderr)
    counts = {}
    for f in rows.values():
        counts[f[5]] = counts.get(f[5], 0) + 1
    print(counts, file=sys.stderr)


if __name__ == '__main__':
    {'table': mode_table, 'header': mode_header, 'coverage': mode_coverage, 'sync': mode_sync}[sys.argv[1]]()
