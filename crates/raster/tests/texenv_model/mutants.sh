#!/usr/bin/env bash
# Plants one bug at a time in crates/raster/src/fragment/{texenv,fog}.rs and checks that the
# differential test (crates/raster/tests/texenv_differential.rs) catches it. Run by hand from
# anywhere in the repository (about a minute per mutant on two cores; an argument runs only the
# mutants whose name contains it); every line of the output must say "caught" except those
# marked "(expected: not caught)", which record changes that alter no value on any tested state.
# Each mutant is a unique text replacement, undone afterwards.
set -uo pipefail
cd "$(git rev-parse --show-toplevel)"
status=0
only="${1:-}"
te=crates/raster/src/fragment/texenv.rs
fog=crates/raster/src/fragment/fog.rs
try() {
    local name="$1" file="$2" from="$3" to="$4" expect="${5:-caught}"
    case "$name" in *"$only"*) ;; *) return ;; esac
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
    out=$(cargo test --release -p raster --test texenv_differential 2>&1)
    mv "$file.mutant-backup" "$file"
    failed=$(echo "$out" | grep -E "^test .* FAILED" | grep -v "^test result" | sed 's/^test //; s/ ... FAILED//' | tr '\n' ' ')
    if echo "$out" | grep -q "test result: FAILED"; then
        echo "$name: caught by $failed"
        [ "$expect" = caught ] || status=1
    elif echo "$out" | grep -q "test result: ok"; then
        echo "$name: NOT CAUGHT$([ "$expect" = caught ] || echo ' (expected: not caught)')"
        [ "$expect" = caught ] && status=1
    else
        echo "$name: BUILD FAILED"; status=1
    fi
}
try "rule :153 skipped (a*b + a*c)" $te "            if pa == qa {" "            if pa == qa && false {"
try "rule :169 skipped (-a + a)" $te \
    "            if self.isop(s[f], NOp::Neg) && self.n[s[f]].a == s[1 - f] {" "            if false {"
# Where :173 fires, :1675 rewrites the same shape to the same value a pass later.
try "rule :173 skipped (-a + (a + b))" $te \
    "                if self.isop(a, NOp::Neg) && self.n[a].a == u {" "                if false {" not
try "rule :174 skipped (a + (-a + b))" $te \
    "                if self.isop(u, NOp::Neg) && self.n[u].a == a {" "                if false {"
try "rule :1659 (b fmul) not tried before :1660" $te "                let ok = if rule == 0 {" "                let ok = if rule == 0 && false {"
try "rule :1659/:1660 without the used-once condition" $te \
    "            if self.uses(i) != 1 {
                break;" "            if self.uses(i) > 2 {
                break;"
try "rule :1675/:1676 skipped (#a + (b + #c))" $te "            if self.konst(b).is_some() || self.konst(c).is_none() {" \
    "            if true {"
try "rule :1687 skipped ((fmul + fmul) + c)" $te "            if !self.isop(a, NOp::Mul) || !self.isop(b, NOp::Mul) {" "            if true {"
try "fsub lowered at construction (rules see through it at once)" $te \
    "    fn sub(&mut self, a: usize, b: usize) -> usize {
        self.emit(NOp::Sub, a, b, Pos::End)" "    fn sub(&mut self, a: usize, b: usize) -> usize {
        let nb = self.emit(NOp::Neg, b, 0, Pos::End);
        self.emit(NOp::Add, a, nb, Pos::End)"
try "worklist first instruction first" $te "        for &i in self.order.iter().rev() {" "        for &i in self.order.iter() {"
try "no CSE" $te "        let mut progress = false;
        for p in 0..self.order.len() {" "        let mut progress = false;
        for p in 0..0 {"
# The creation order of the two products (the model builds the second first, as the C
# compiler evaluates its arguments; Mesa's NIR has the first first) changes no value.
try "INTERPOLATE products built in source order" $te \
    "                let omc = self.d.sub(one, a[2]);
                let m1 = self.d.mul(a[1], omc);
                let m0 = self.d.mul(a[0], a[2]);" "                let m0 = self.d.mul(a[0], a[2]);
                let omc = self.d.sub(one, a[2]);
                let m1 = self.d.mul(a[1], omc);" not
try "INTERPOLATE clamped" $te "        CombineFunc::Replace | CombineFunc::Modulate | CombineFunc::Interpolate" \
    "        CombineFunc::Replace | CombineFunc::Modulate"
try "MODULATE clamped" $te "        CombineFunc::Replace | CombineFunc::Modulate | CombineFunc::Interpolate" \
    "        CombineFunc::Replace | CombineFunc::Interpolate"
try "scaled combine clamped before the scale" $te "            let rsat = rs == 0 && need_sat(u.rgb);" "            let rsat = need_sat(u.rgb);"
try "EXT DOT3 keeps GL_RGB_SCALE" $te "            C::Dot3RgbExt => rs = 0," "            C::Dot3RgbExt => {}"
try "DOT3 summed x first" $te "            let s = self.d.add(m2, m1);
            return self.d.add(s, m0);" "            let s = self.d.add(m0, m1);
            return self.d.add(s, m2);"
try "DECAL on RGB interpolates" $te "                F::Red | F::Rg | F::Rgb => mrgb = C::Replace," "                F::Red | F::Rg | F::Rgb => s_rgb[2] = S::Texture,"
try "BLEND on INTENSITY alpha modulates" $te "                    ma = C::Interpolate;
                    s_a[0] = S::Constant;" "                    s_a[0] = S::Constant;"
try "CONSTANT not clamped" $te "        Value::Env(k) => clamp01(st.units[k as usize / 4].color[k as usize % 4])," \
    "        Value::Env(k) => st.units[k as usize / 4].color[k as usize % 4],"
try "colour sum clamped" $te "                *p = self.d.add(*p, sec);" "                let s = self.d.add(*p, sec);
                *p = self.d.sat(s);"
try "fog blend as a lerp fogcolor + f*(c - fogcolor)" $te "                let mf = self.d.mul(col, omf);
                *p = self.d.add(mf, mc);" "                let _ = (mc, omf);
                let dc = self.d.sub(*p, col);
                let m = self.d.mul(f, dc);
                *p = self.d.add(col, m);"
try "fog factor not clamped" $te "            let f = self.d.sat(f);
            let one" "            let one"
try "exp2 polynomial unfused" $fog "    expip * odd.mul_add(fp, even)" "    expip * (odd * fp + even)"
try "fog parameters p2 in f32" $fog "        (density as f64 * std::f64::consts::LOG2_E) as f32," \
    "        density * std::f32::consts::LOG2_E,"
try "eye z always in DP4 form" $fog "            let ez = if eye_pos_computed {" "            let ez = if false {"
try "no denormal flush" $te "    ftz(match op {" "    (match op {"
try "fmax returns the second operand of equal ones (signed zeros)" $te \
    "    if a.is_nan() || b > a {" "    if a.is_nan() || b >= a {"
exit $status
