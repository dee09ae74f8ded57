#!/usr/bin/env bash
# Plants one bug in each fast path (and in the lighting lanes) and checks that the
# equivalence tests catch it: every line of the output must say "caught". Run by hand
# (about ten minutes on two cores); the results of the last run are in
# docs/performance-log.md. Each mutant is a unique text replacement, undone afterwards.
set -uo pipefail
cd "$(dirname "$0")/.."
status=0
try() {
    local name="$1" file="$2" from="$3" to="$4" test="$5"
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
    out=$(cargo test --release $test 2>&1)
    mv "$file.mutant-backup" "$file"
    failed=$(echo "$out" | grep -E "^test .* FAILED" | grep -v "^test result" | sed 's/^test //; s/ ... FAILED//' | tr '\n' ' ')
    if echo "$out" | grep -q "test result: FAILED"; then
        echo "$name: caught by $failed"
    else
        echo "$name: NOT CAUGHT"; status=1
    fi
}
eq="-p raster --lib equivalence"
try "span kernel (span_row: one pixel past the span)" crates/raster/src/kernels/span.rs \
    "let live = if xs >= x && xs + 7 <= hi {" "let live = if xs >= x && xs + 7 <= hi + 1 {" "$eq"
try "pair kernel (plain_pair: one pixel before the first row's span)" crates/raster/src/kernels/span.rs \
    "two(live[0].0, live[1].0)," "two(live[0].0 - 1, live[1].0)," "$eq"
try "box kernel rows (box_rows: row skip one too many)" crates/raster/src/kernels/boxes.rs \
    "skip = skip.max((st - 1 - greatest) / st);" "skip = skip.max((st - greatest) / st);" "$eq"
try "box kernel masks (box_masks: an odd box's last pair row)" crates/raster/src/kernels/boxes.rs \
    "let last_mask = if l.pairs && n & 1 == 1 { 0x0F } else { 0xFF };" "let last_mask = 0xFF;" "$eq"
try "box kernel colour (x terms of the 1/w plane)" crates/raster/src/kernels/boxes.rs \
    "x_terms(w)," "x_terms(zplane)," "$eq"
try "pixel kernel (draw_pixels: depth written where it fails)" crates/raster/src/rast/small.rs \
    "            if !ds.func.test(z, d[o]) {
                continue;
            }" "            if !ds.func.test(z, d[o]) {
                d[o] = z;
                continue;
            }" "$eq"
try "batch test (reject8: a box counted tiny by one side)" crates/raster/src/setup/batch.rs \
    "let tiny = kb.gt(bw) & kb.gt(bh);" "let tiny = kb.gt(bw) | kb.gt(bh);" "$eq"
try "batch test (reject8: rows off by one)" crates/raster/src/setup/batch.rs \
    "nothing = nothing | s(lo).gt(y1) | y0.gt(s(hi));" "nothing = nothing | s(lo).gt(y1 - s(1)) | y0.gt(s(hi));" "$eq"
try "early depth (only the first 16 columns tested)" crates/raster/src/rast/small.rs \
    "            if c1 == x1 {
                return true;" "            if c1 == x1 || c == x0 {
                return true;" "$eq"
try "early depth (no rounding margin)" crates/raster/src/rast/small.rs \
    "let l = lo - size * (1.0 / (1u32 << 20) as f32);" "let l = lo + size * (1.0 / (1u32 << 20) as f32);" "$eq"
try "coverage masks (mask_spans: one lane too many)" crates/raster/src/setup/edge.rs \
    "let width_mask = 0xFFu32 >> (8 - (x1 - x0)) as u32;" "let width_mask = 0xFFu32 >> (7 - (x1 - x0)).max(0) as u32;" "$eq"
try "span path colour (secondary plane)" crates/raster/src/rast/spans.rs \
    ".map(|k| <&[[f32; 3]; 3]>::try_from(&s.vplanes[k..k + 3]).expect(\"three\"))," \
    ".map(|k| <&[[f32; 3]; 3]>::try_from(&s.vplanes[k - 1..k + 2]).expect(\"three\"))," "$eq"
try "shaded spans (draw_shaded: one pixel past the span)" crates/raster/src/rast/spans.rs \
    "let live = crate::kernels::in_range(xi, I32x8::splat(lo), I32x8::splat(hi));" \
    "let live = crate::kernels::in_range(xi, I32x8::splat(lo), I32x8::splat(hi + 1));" "$eq"
try "small path flat colour (secondary dropped)" crates/raster/src/rast/small.rs \
    "            Some(q) => [p[0] + q[0], p[1] + q[1], p[2] + q[2], p[3]],
            None => p,
        };
        return PixelPlanes::Flat {" "            Some(_) => p,
            None => p,
        };
        return PixelPlanes::Flat {" "$eq"
try "hand-off (rows handed over without the triangle being drawn)" crates/raster/src/schedule/walk.rs \
    "    if !h.offer(start, || band.split_off(cut as usize, r)) {" \
    "    if !h.offer(start + 1, || band.split_off(cut as usize, r)) {" "$eq"
try "lighting lanes (pow of the exponent, not the base, in the lane list)" crates/gl/src/tnl/lighting/lane.rs \
    "x.permute(idx).store(xs.try_into().expect(\"8\"));" "y.permute(idx).store(xs.try_into().expect(\"8\"));" "-p gl --lib lighting"
exit $status
