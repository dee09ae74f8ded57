#!/usr/bin/env bash
# Plants one plausible wrong rule at a time in raster::texture and checks that the
# differential test against the llvmpipe reference model (crates/raster/tests/texture_diff.rs)
# catches it: every line of the output must say "caught" (ONLY=text runs the mutants whose
# name contains text). Run by hand (about eight minutes on
# two cores); the results of the last run are in docs/mesa-findings.md ("Texture sampling").
# Each mutant is a unique text replacement, undone afterwards.
set -uo pipefail
cd "$(dirname "$0")/.."
status=0
try() {
    local name="$1" file="$2" from="$3" to="$4"
    if [ -n "${ONLY:-}" ] && [[ "$name" != *"$ONLY"* ]]; then return; fi
    cp "$file" "$file.mutant-backup"
    if ! python3 - "$file" "$from" "$to" <<'PY'
import sys
p, a, b = sys.argv[1:4]
s = open(p).read()
if s.count(a) != 1:
    sys.exit(f"pattern found {s.count(a)} times")
open(p, 'w').write(s.replace(a, b))
PY
    then
        echo "$name: PATTERN NOT FOUND in $file"; mv "$file.mutant-backup" "$file"; status=1; return
    fi
    out=$(cargo test --release -p raster --test texture_diff -- --nocapture 2>&1)
    mv "$file.mutant-backup" "$file"
    if echo "$out" | grep -q "test result: FAILED"; then
        echo "$name: caught ($(echo "$out" | grep -E '^total:' | sed 's/total: //'))"
    else
        echo "$name: NOT CAUGHT"; status=1
    fi
}
S=crates/raster/src/texture/sample.rs
try "AoS linear: floor instead of round-to-nearest-even of s*size*256" $S \
    "let uu = cvtr(u).wrapping_sub(128);" "let uu = cvtt(u.floor()).wrapping_sub(128);"
try "AoS lerp without rounding (packed form: red and blue)" $S \
    "let lo = (((a & M) * iw + (b & M) * w + 0x0080_0080) >> 8) & M;" \
    "let lo = (((a & M) * iw + (b & M) * w) >> 8) & M;"
try "AoS lerp without rounding (eight-lane form)" $S \
    "let half = I32x8::splat(0x0080_0080);" "let half = I32x8::splat(0);"
try "AoS linear, eight-lane form: round(x - 0.5) instead of rne(x) - 128" $S \
    "let u = (coord * F32x8::from_i32(len * I32x8::splat(256))).round_i32() - I32x8::splat(128);" \
    "let u = (coord * F32x8::from_i32(len * I32x8::splat(256)) - F32x8::splat(128.5)).round_i32();"
try "SoA lerp unfused" $S \
    "fma_f32(w, b - a, a)" "w * (b - a) + a"
try "exact log2 instead of fast_log2" $S \
    "lod = fast_log2(rho) * 0.5;" "lod = rho.log2() * 0.5;"
try "rho from |d| instead of squared sums" $S \
    "let (dx2, dy2) = (dx * dx, dy * dy);" "let (dx2, dy2) = (dx.abs(), dy.abs());"
try "no ilog2_sqrt special case (no-adjustment LOD)" $S \
    "            if !st.lod_bias_non_zero
                && !st.apply_max_lod" "            if false
                && !st.apply_max_lod"
try "no 8-wide min/mag pairing" $S \
    "if !self.aos && s.min_img_filter != s.mag_img_filter {" "if false {"
try "cube: |s| >= |t| selects X" $S \
    "let sel0 = as_ > at;" "let sel0 = as_ >= at;"
try "1D shadow reference = r instead of t" $S \
    "if self.target == Target::D1 { c[p][1] } else { c[p][2] }" "c[p][2]"
try "AoS mip weight rounded instead of truncated" $S \
    "let w = cvtt(q.fpart * 256.0);" "let w = cvtr(q.fpart * 256.0);"
try "POT flags from the base level instead of the resource's width0" $S \
    "pots: [is_pot(size0[0]), is_pot(size0[1]), is_pot(size0[2])]," \
    "pots: [is_pot(minify(size0[0], first)), is_pot(minify(size0[1], first)), is_pot(minify(size0[2], first))],"
try "AoS NPOT REPEAT nearest as floor(s*len) mod len" $S \
    "        let f = fract_safe(coord) * len as f32;
        return cvtt(f);" "        return i.rem_euclid(len);"
try "GL_CLAMP with LINEAR blends the edge texel instead of the border colour" $S \
    "                !(self.sampler.min_img_filter == Filter::Nearest" \
    "                false && !(self.sampler.min_img_filter == Filter::Nearest"
try "mirror with floor instead of round-half-even" $S \
    "let f = c.round_ties_even();" "let f = c.floor();"
try "min/mag switch at lod > 0.5 (GL 1.x c = 0.5)" $S \
    "        l.positive = lod > 0.0;" "        l.positive = lod > 0.5;"
try "cube LOD per quad instead of per pixel" $S \
    "let src = if self.mip != MipFilter::None { p } else { 0 };" "let src = 0;"
I=crates/raster/src/texture/image.rs
try "5-bit to 8-bit widening by rounding instead of bit replication" $I \
    "            Swizzle::Channel(i) => widen8(raw[i as usize], bits[i as usize].into()) as u8," \
    "            Swizzle::Channel(i) => { let n = u32::from(bits[i as usize]); ((raw[i as usize] * 255 + max_of(n) / 2) / max_of(n)) as u8 }"
try "8-bit upload to n < 8 bits by truncation" $I \
    "        (v * max_of(n) + 127) / 255" "        v >> (8 - n)"
T=crates/raster/src/texture/sampler.rs
try "border colour not translated by base format" $T \
    "    if c == [0.0; 4] {
        return c;" "    if c == [0.0; 4] || true {
        return c;"
try "LOD bias not quantized to 1/256" $T \
    "    (b * 256.0).round() / 256.0" "    b"
exit $status
