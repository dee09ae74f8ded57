#!/usr/bin/env python3
"""mutate.py - sensitivity check: applies one deliberate change to ref_sample.c, rebuilds val_tex and
shows that the validation then fails (so the 100% figures are not vacuous).
run: python3 mutate.py > mut_results.txt   (~2 min)"""
import subprocess, os
M = '../../../crates/raster/tests/texture_model'  # the reference model
src = open(M + '/ref_sample.c').read()
muts = [
 ("lerp8 without rounding (w*d)>>8", "    int r = (w * d * 128 + 0x4000) >> 15;", "    int r = (w * d) >> 8;", "0", ""),
 ("AoS linear: floor instead of round-to-nearest for s*size*256", "    int U = cvtr(u) - 128;\n    int c0 = U >> 8;", "    int U = (int)floorf(u) - 128;\n    int c0 = U >> 8;", "1", ""),
 ("no ilog2_sqrt special case (always 0.5*fast_log2 + iround)", "        if (!st.lod_bias_non_zero && !st.apply_max_lod", "        if (0 && !st.lod_bias_non_zero && !st.apply_max_lod", "4", ""),
 ("SoA lerp unfused", "static inline float lerpf(float w, float a, float b) { return fmaf(w, b - a, a); }", "static inline float lerpf(float w, float a, float b) { return w * (b - a) + a; }", "2", "FLOATBUF=1"),
 ("exact log2 instead of fast_log2", "        lod = fast_log2(rho);", "        lod = log2f(rho);", "4", ""),
 ("rho = max(|d|) instead of squared sums", "        float dx2 = dx * dx, dy2 = dy * dy;", "        float dx2 = fabsf(dx), dy2 = fabsf(dy);", "4", ""),
 ("no 8-wide min/mag pairing", "    if (!aos && s.min_img_filter != s.mag_img_filter) {", "    if (0) {", "3", ""),
 ("1D shadow reference = r instead of t", "ps[p].ref = t->target == RS_TEX_1D ? c[p][1] : c[p][2];", "ps[p].ref = c[p][2];", "10", ""),
 ("cube: |s| >= |t| selects X (instead of >)", "int sel0 = as > at; ", "int sel0 = as >= at; ", "8", ""),
 ("AoS mip weight rounded instead of truncated", "int w = cvtt(q->fpart * 256.0f);", "int w = cvtr(q->fpart * 256.0f);", "4", ""),
 ("8-bit -> 5-bit widening by rounding instead of bit replication", "    if (bits == 1) return v ? 255 : 0;\n    unsigned r = v << (8 - bits);", "    if (bits == 1) return v ? 255 : 0;\n    return (v * 255 + ((1u << bits) - 1) / 2) / ((1u << bits) - 1);\n    unsigned r = v << (8 - bits);", "5", ""),
]
for name, a, b, mode, env in muts:
    assert a in src, name
    open('/tmp/ref_mut.c', 'w').write(src.replace(a, b))
    subprocess.run(f"gcc -O1 -ffp-contract=off -I{M} -o /tmp/val_mut val_tex.c /tmp/ref_mut.c -lOSMesa -lGL -lm", shell=True, check=True)
    r = subprocess.run(f"MESA_SHADER_CACHE_DISABLE=true LP_NUM_THREADS=0 {env} /tmp/val_mut 300 11 {mode} | tail -1", shell=True, capture_output=True, text=True).stdout.strip()
    print(f"{name:62s} -> {r}")
