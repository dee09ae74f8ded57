//! The Rust twin of `conformance/cases/case.h`: a context of the case's size, the text the case prints, and
//! `finish`, which checks the image and the text against the committed Mesa llvmpipe references with the
//! runner's own rule (`conformance::compare`) and the budget the C case declares.

use conformance::{cases, compare, references};
use gl::*;
use std::fmt::Write as _;
use std::ops::{Deref, DerefMut};
use std::path::PathBuf;

/// One ported case: the context plus the stdout text the C program would print.
pub struct Case {
    pub name: &'static str,
    pub ctx: Context,
    pub out: String,
    pub w: i32,
    pub h: i32,
}

impl Deref for Case {
    type Target = Context;
    fn deref(&self) -> &Context {
        &self.ctx
    }
}

impl DerefMut for Case {
    fn deref_mut(&mut self) -> &mut Context {
        &mut self.ctx
    }
}

/// case_begin: RGBA8, depth 24, stencil 8, viewport w×h.
pub fn begin(name: &'static str, w: i32, h: i32) -> Case {
    Case {
        name,
        ctx: Context::new(w as usize, h as usize),
        out: String::new(),
        w,
        h,
    }
}

impl Case {
    /// printf into the case's stdout.
    pub fn print(&mut self, s: impl AsRef<str>) {
        self.out.push_str(s.as_ref());
    }

    /// case_errors: every pending error as `error after <where>: 0x%04x`.
    pub fn errors(&mut self, at: &str) {
        loop {
            let e = self.ctx.get_error();
            if e == GL_NO_ERROR {
                break;
            }
            let _ = writeln!(self.out, "error after {at}: 0x{e:04x}");
        }
    }

    /// case_window_ortho: glOrtho(0,w,0,h,-1,1), identity modelview.
    pub fn window_ortho(&mut self) {
        let (w, h) = (f64::from(self.w), f64::from(self.h));
        self.matrix_mode(GL_PROJECTION);
        self.load_identity();
        self.ortho(0.0, w, 0.0, h, -1.0, 1.0);
        self.matrix_mode(GL_MODELVIEW);
        self.load_identity();
    }

    /// case_print4f: `%s: %.6g %.6g %.6g %.6g`.
    pub fn print4f(&mut self, what: &str, v: &[f32]) {
        let s = format!(
            "{what}: {} {} {} {}\n",
            g6(v[0]),
            g6(v[1]),
            g6(v[2]),
            g6(v[3])
        );
        self.out.push_str(&s);
    }

    /// case_print4i.
    pub fn print4i(&mut self, what: &str, v: &[i32]) {
        let s = format!("{what}: {} {} {} {}\n", v[0], v[1], v[2], v[3]);
        self.out.push_str(&s);
    }

    /// case_print_pixel: glReadPixels of one RGBA8 pixel.
    pub fn print_pixel(&mut self, x: i32, y: i32) {
        let mut p = [0u8; 4];
        self.read_pixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, &mut p);
        let s = format!("pixel {x},{y}: {} {} {} {}\n", p[0], p[1], p[2], p[3]);
        self.out.push_str(&s);
    }

    /// case_print_matrix: the matrix one column per line.
    pub fn print_matrix(&mut self, what: &str, name: GLenum) {
        let mut m = [0f32; 16];
        self.get_floatv(name, &mut m);
        for c in 0..4 {
            self.print4f(&format!("{what} col{c}"), &m[4 * c..4 * c + 4]);
        }
    }

    /// case_finish: glFinish, pending errors, then the comparison against the Mesa references.
    pub fn finish(mut self) {
        self.ctx.finish();
        self.errors("finish");
        check(self.name, &self.ctx.to_image(), &self.out);
    }
}

/// Compares an image and a text with the committed llvmpipe reference of `name`, the runner's way.
pub fn check(name: &str, image: &image::RgbaImage, text: &str) {
    let root = conformance::repo_root();
    let source = cases::cases_dir(&root).join(format!("{name}.c"));
    let source_text = std::fs::read_to_string(&source)
        .unwrap_or_else(|e| panic!("{name}: no C case {}: {e}", source.display()));
    let case = cases::parse(name, &source, &source_text).unwrap_or_else(|e| panic!("{e}"));
    check_port_is_current(&root, name);
    let budget = case.budget.as_ref().map_or(0, |b| b.pixels);
    let reference = references::load(&references::references_dir(&root), name)
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .unwrap_or_else(|| panic!("{name}: no committed Mesa reference"));

    let out_dir: PathBuf = root.join("target").join("conformance").join("rust");
    std::fs::create_dir_all(&out_dir).expect("create target/conformance/rust");
    let png = out_dir.join(format!("{name}.png"));
    image.save(&png).expect("write fixedgl image");

    let (outcome, heat) = compare::compare_images(reference.image.as_ref(), Some(image));
    if let Some(heat) = &heat {
        let _ = heat.save(out_dir.join(format!("{name}.diff.png")));
    }
    let text_equal = reference.text == text;
    let mut problems = Vec::new();
    if !text_equal {
        problems.push(text_diff(&reference.text, text));
    }
    match &outcome {
        compare::ImageOutcome::Compared(d) => {
            if d.failing > budget {
                problems.push(format!(
                    "image: {} failing pixels (budget {budget}): {} over 1 LSB, {} coverage mismatches, max diff {}, {} differing at all",
                    d.failing, d.over_one, d.coverage_mismatch, d.max_diff, d.differing
                ));
            }
        }
        other => {
            if other.failing().is_none() {
                problems.push(format!("image: {other:?}"));
            }
        }
    }
    let ok = compare::holds(true, text_equal, &outcome, budget);
    assert_eq!(
        ok,
        problems.is_empty(),
        "{name}: verdict and problems disagree"
    );
    assert!(
        ok,
        "{name} does not hold against Mesa llvmpipe (fixedgl image: {}):\n{}",
        png.display(),
        problems.join("\n")
    );
}

/// The digests of the C sources each port was written from (`rust_api/ported.txt`).
const PORTED: &str = include_str!("ported.txt");

/// FNV-1a 64 over the case's `.c` and every local header it includes (recursively, each once, in
/// include order), so that a change to a C case or its helpers is caught instead of silently diverging.
pub fn source_digest(root: &std::path::Path, name: &str) -> u64 {
    fn visit(dir: &std::path::Path, file: &str, seen: &mut Vec<String>, h: &mut u64) {
        if seen.iter().any(|s| s == file) {
            return;
        }
        seen.push(file.to_owned());
        let path = dir.join(file);
        let text = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        for b in file.bytes().chain([0]).chain(text.iter().copied()) {
            *h ^= u64::from(b);
            *h = h.wrapping_mul(0x0100_0000_01b3);
        }
        for line in String::from_utf8_lossy(&text).lines() {
            if let Some(inc) = line
                .trim()
                .strip_prefix("#include \"")
                .and_then(|r| r.split('"').next())
            {
                visit(dir, inc, seen, h);
            }
        }
    }
    let mut h = 0xcbf2_9ce4_8422_2325u64;
    visit(
        &cases::cases_dir(root),
        &format!("{name}.c"),
        &mut Vec::new(),
        &mut h,
    );
    h
}

fn check_port_is_current(root: &std::path::Path, name: &str) {
    let now = source_digest(root, name);
    let recorded = PORTED
        .lines()
        .filter_map(|l| l.split_once(' '))
        .find(|(n, _)| *n == name)
        .map(|(_, d)| d.trim().to_owned());
    let now_hex = format!("{now:016x}");
    match recorded {
        Some(d) if d == now_hex => {}
        Some(d) => panic!(
            "{name}: conformance/cases/{name}.c or a header it includes changed since this port was written \
             (digest {d}, now {now_hex}). Re-check the Rust port against the C case, then set its line in \
             conformance/tests/rust_api/ported.txt to `{name} {now_hex}`."
        ),
        None => panic!(
            "{name}: no line in conformance/tests/rust_api/ported.txt; after checking the port against the C \
             case add `{name} {now_hex}`"
        ),
    }
}

fn text_diff(want: &str, got: &str) -> String {
    let (w, g): (Vec<&str>, Vec<&str>) = (want.lines().collect(), got.lines().collect());
    let mut s = format!(
        "text differs ({} reference lines, {} fixedgl lines):",
        w.len(),
        g.len()
    );
    for i in 0..w.len().max(g.len()) {
        let (a, b) = (w.get(i).copied(), g.get(i).copied());
        if a != b {
            let _ = write!(
                s,
                "\n  line {}: Mesa {:?}\n  line {}: Rust {:?}",
                i + 1,
                a.unwrap_or("<none>"),
                i + 1,
                b.unwrap_or("<none>")
            );
        }
    }
    if want.ends_with('\n') != got.ends_with('\n') {
        s.push_str("\n  (final newline differs)");
    }
    s
}

/// printf("%.6g") of a float (promoted to double, as varargs do).
pub fn g6(x: f32) -> String {
    g(f64::from(x), 6)
}

/// printf("%.<p>g").
pub fn g(x: f64, p: usize) -> String {
    if x.is_nan() {
        return if x.is_sign_negative() { "-nan" } else { "nan" }.into();
    }
    if x.is_infinite() {
        return if x < 0.0 { "-inf" } else { "inf" }.into();
    }
    let p = p.max(1);
    if x == 0.0 {
        return if x.is_sign_negative() { "-0" } else { "0" }.into();
    }
    // The exponent X of %e at precision p-1 (after rounding).
    let e = format!("{:.*e}", p - 1, x);
    let (mant, exp) = e.split_once('e').expect("exponent");
    let exp: i32 = exp.parse().expect("exponent digits");
    let body = if exp < -4 || exp >= p as i32 {
        let m = strip_zeros(mant);
        let sign = if exp < 0 { '-' } else { '+' };
        format!("{m}e{sign}{:02}", exp.abs())
    } else {
        let prec = (p as i32 - 1 - exp) as usize;
        strip_zeros(&format!("{x:.prec$}"))
    };
    body
}

fn strip_zeros(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s.to_owned()
    }
}

#[test]
fn printf_g_matches_c() {
    // Values and their glibc printf("%.6g") output.
    let cases: [(f64, &str); 12] = [
        (0.666_666_686_534_881_6, "0.666667"),
        (1.0, "1"),
        (-1.2, "-1.2"),
        (2.5, "2.5"),
        (100000.0, "100000"),
        (1000000.0, "1e+06"),
        (0.0001, "0.0001"),
        (0.00001, "1e-05"),
        (123456.5, "123456"),
        (-0.0, "-0"),
        (1.609_475_8, "1.60948"),
        (999999.5, "1e+06"),
    ];
    for (v, want) in cases {
        assert_eq!(g(v, 6), want, "{v}");
    }
    assert_eq!(g(0.100_000_001_490_116_12, 9), "0.100000001");
}
