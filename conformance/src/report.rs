//! The HTML report (`target/conformance/index.html`), the images it shows, and the committed summary
//! `docs/conformance.md`.

use crate::compare::ImageOutcome;
use crate::suite::{CaseResult, Mode, SuiteResult, Verdict};
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

/// Paths of the images written for one case.
#[derive(Clone, Debug, Default)]
pub struct CaseImages {
    pub reference: Option<PathBuf>,
    pub fixedgl: Option<PathBuf>,
    pub diff_fixedgl: Option<PathBuf>,
    pub softpipe: Option<PathBuf>,
    pub diff_softpipe: Option<PathBuf>,
}

impl CaseImages {
    pub fn all(&self) -> Vec<(&'static str, &PathBuf)> {
        [
            ("reference (llvmpipe)", &self.reference),
            ("fixedgl", &self.fixedgl),
            ("diff fixedgl", &self.diff_fixedgl),
            ("softpipe", &self.softpipe),
            ("diff softpipe", &self.diff_softpipe),
        ]
        .into_iter()
        .filter_map(|(k, v)| v.as_ref().map(|p| (k, p)))
        .collect()
    }
}

fn save(img: Option<&image::RgbaImage>, path: PathBuf) -> Option<PathBuf> {
    let img = img?;
    img.save(&path).ok().map(|()| path)
}

/// Writes the PNGs of one case under `out_dir/cases/<name>/`.
pub fn write_case_images(out_dir: &Path, r: &CaseResult) -> CaseImages {
    let dir = out_dir.join("cases").join(&r.case.name);
    if fs::create_dir_all(&dir).is_err() {
        return CaseImages::default();
    }
    for f in [
        "reference.png",
        "fixedgl.png",
        "diff_fixedgl.png",
        "softpipe.png",
        "diff_softpipe.png",
    ] {
        let _ = fs::remove_file(dir.join(f));
    }
    CaseImages {
        reference: save(
            r.reference.as_ref().and_then(|x| x.image.as_ref()),
            dir.join("reference.png"),
        ),
        fixedgl: save(r.fixedgl.run.image.as_ref(), dir.join("fixedgl.png")),
        diff_fixedgl: save(r.fixedgl.heat.as_ref(), dir.join("diff_fixedgl.png")),
        softpipe: save(
            r.softpipe.as_ref().and_then(|v| v.run.image.as_ref()),
            dir.join("softpipe.png"),
        ),
        diff_softpipe: save(
            r.softpipe.as_ref().and_then(|v| v.heat.as_ref()),
            dir.join("diff_softpipe.png"),
        ),
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Short status of a verdict: "holds", or the first reason it does not.
pub fn status(v: &Verdict, budget: u64) -> String {
    if !v.run.status.ok() {
        return v.run.status.describe();
    }
    if v.holds {
        return "holds".into();
    }
    let mut why = Vec::new();
    if !v.text_equal {
        why.push("text differs".to_owned());
    }
    match &v.image {
        ImageOutcome::Compared(d) if d.failing > budget => {
            why.push(format!("{} px fail", d.failing))
        }
        ImageOutcome::Missing { reference, run } => why.push(if *reference && !*run {
            "no image".into()
        } else {
            "unexpected image".into()
        }),
        ImageOutcome::SizeMismatch { reference, run } => why.push(format!(
            "size {}x{} vs {}x{}",
            run.0, run.1, reference.0, reference.1
        )),
        _ => {}
    }
    if why.is_empty() {
        why.push("no reference".into());
    }
    why.join(", ")
}

/// (max diff, pixels >1 LSB, coverage mismatches, failing) as text cells.
/// Pixels differing at all (any channel, any amount), as text.
fn differing(v: &Verdict) -> String {
    match &v.image {
        ImageOutcome::Compared(d) => format!(
            "{} of {}",
            d.differing,
            u64::from(d.width) * u64::from(d.height)
        ),
        _ => "–".into(),
    }
}

fn numbers(v: &Verdict) -> [String; 4] {
    match &v.image {
        ImageOutcome::Compared(d) => [
            d.max_diff.to_string(),
            d.over_one.to_string(),
            d.coverage_mismatch.to_string(),
            d.failing.to_string(),
        ],
        ImageOutcome::NoImage => ["text".into(), "–".into(), "–".into(), "0".into()],
        _ => ["–".into(), "–".into(), "–".into(), "–".into()],
    }
}

/// Status of a case against llvmpipe, with fixedgl's first stderr line when it does not hold.
pub fn case_status(r: &CaseResult) -> String {
    if let Some(e) = &r.build_error {
        return format!("build failed: {}", e.lines().next().unwrap_or(""));
    }
    let st = status(&r.fixedgl, r.budget());
    match (r.holds(), first_stderr_line(&r.fixedgl)) {
        (false, Some(note)) => format!("{st} — stderr: {note}"),
        _ => st,
    }
}

/// The first non-empty line fixedgl printed on stderr (a hint at why a case fails), shortened.
fn first_stderr_line(v: &Verdict) -> Option<String> {
    let line = v
        .run
        .stderr
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty())?;
    let line = line.find("undefined symbol:").map_or(line, |i| &line[i..]);
    Some(if line.chars().count() > 90 {
        format!("{}…", line.chars().take(90).collect::<String>())
    } else {
        line.to_owned()
    })
}

/// Writes the report `out_dir/<html_name>` (and every case's images under `out_dir/cases/`); returns each
/// case's image paths.
pub fn write_html(
    out_dir: &Path,
    html_name: &str,
    s: &SuiteResult,
) -> Result<Vec<CaseImages>, String> {
    fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let images: Vec<CaseImages> = s
        .results
        .iter()
        .map(|r| write_case_images(out_dir, r))
        .collect();
    let subject = s.subject();
    let mut h = String::new();
    let _ = write!(
        h,
        "<!doctype html><meta charset=utf-8><title>fixedgl conformance</title><style>\
body{{font-family:sans-serif;margin:1em}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:13px}}\
.ok{{background:#cfc}}.bad{{background:#fcc}}img{{image-rendering:pixelated;width:256px;border:1px solid #888;background:#444}}\
figure{{display:inline-block;margin:4px}}pre{{background:#f4f4f4;max-height:12em;overflow:auto;font-size:12px}}</style>\
<h1>{subject} conformance</h1><p><b>{}</b></p><p>Reference: {} — {} — rendered {} — mode {:?}. {subject}: {}. Run took {:.1} s.</p>",
        esc(&s.summary_line()),
        esc(&s.renderer),
        esc(&s.gl_version),
        esc(&s.reference_date),
        s.mode,
        esc(&match (&s.dropin, &s.candidate) {
            (Ok(p), Some(c)) if !c.env.is_empty() => format!(
                "{} with {}",
                p.display(),
                c.env.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(" ")
            ),
            (Ok(p), Some(_)) => p.display().to_string(),
            (Ok(p), None) => format!("drop-in {}", p.display()),
            (Err(e), _) => e.clone(),
        }),
        s.elapsed.as_secs_f64()
    );
    let _ = write!(
        h,
        "<h2>Summary</h2><table><tr><th>case</th><th>clause</th><th>{}</th>",
        esc(&subject)
    );
    h.push_str("<th>max diff</th><th>px &gt;1 LSB</th><th>coverage</th><th>budget</th><th>softpipe (2nd opinion)</th><th>sp max diff</th><th>sp failing px</th></tr>");
    for r in &s.results {
        let n = numbers(&r.fixedgl);
        let (sp, spn) = match &r.softpipe {
            Some(v) => (status(v, r.budget()), numbers(v)),
            None => (
                "not run".into(),
                ["–".into(), "–".into(), "–".into(), "–".into()],
            ),
        };
        let _ = write!(
            h,
            "<tr><td><a href='#{0}'>{0}</a>{9}</td><td>{1}</td><td class={2}>{3}</td><td>{4}</td><td>{5}</td><td>{6}</td><td>{7}</td><td>{8}</td><td>{10}</td><td>{11}</td></tr>",
            esc(&r.case.name),
            esc(&r.case.clause),
            if r.holds() { "ok" } else { "bad" },
            esc(&case_status(r)),
            n[0],
            n[1],
            n[2],
            r.budget(),
            esc(&sp),
            if r.stale.is_some() { " <b>(stale ref)</b>" } else { "" },
            spn[0],
            spn[3],
        );
    }
    h.push_str("</table>");
    if !s.errors.is_empty() {
        h.push_str("<h2>Problems</h2><ul>");
        for e in &s.errors {
            let _ = write!(h, "<li>{}</li>", esc(e));
        }
        h.push_str("</ul>");
    }
    let budgets: Vec<&CaseResult> = s
        .results
        .iter()
        .filter(|r| r.case.budget.is_some())
        .collect();
    h.push_str("<h2>Budgets in use</h2>");
    if budgets.is_empty() {
        h.push_str("<p>none</p>");
    } else {
        h.push_str("<ul>");
        for r in budgets {
            if let Some(b) = &r.case.budget {
                let _ = write!(
                    h,
                    "<li><a href='#{0}'>{0}</a>: {1} pixels — {2}</li>",
                    esc(&r.case.name),
                    b.pixels,
                    esc(&b.reason)
                );
            }
        }
        h.push_str("</ul>");
    }
    for (r, imgs) in s.results.iter().zip(&images) {
        let n = numbers(&r.fixedgl);
        let _ = write!(
            h,
            "<h2 id='{0}'>{0}</h2><p>Clause: {1}</p><p>{10}: <b>{2}</b> — max diff {3}, pixels differing {9}, pixels &gt;1 LSB {4}, coverage mismatches {5}, failing {6}, budget {7}{8}</p>",
            esc(&r.case.name),
            esc(&r.case.clause),
            esc(&case_status(r)),
            n[0],
            n[1],
            n[2],
            n[3],
            r.budget(),
            r.case.budget.as_ref().map(|b| format!(" ({})", esc(&b.reason))).unwrap_or_default(),
            differing(&r.fixedgl),
            esc(&subject)
        );
        if let Some(v) = &r.softpipe {
            let sn = numbers(v);
            let _ = write!(h, "<p>softpipe (second opinion): {} — max diff {}, pixels differing {}, pixels &gt;1 LSB {}, coverage mismatches {}</p>", esc(&status(v, r.budget())), sn[0], differing(v), sn[1], sn[2]);
        }
        if let Some(st) = &r.stale {
            let _ = write!(h, "<p><b>Stale reference:</b> {}</p>", esc(st));
        }
        for (label, p) in imgs.all() {
            let rel = p.strip_prefix(out_dir).unwrap_or(p);
            let _ = write!(
                h,
                "<figure><img src='{}'><figcaption>{}</figcaption></figure>",
                esc(&rel.display().to_string()),
                esc(&label.replace("fixedgl", &subject))
            );
        }
        if let Some(e) = &r.build_error {
            let _ = write!(h, "<pre>{}</pre>", esc(e));
        }
        if let Some(p) = &r.reference_problem {
            let _ = write!(h, "<p>Reference problem:</p><pre>{}</pre>", esc(p));
        }
        if !r.fixedgl.text_equal && r.fixedgl.run.status.ok() {
            let reference = r.reference.as_ref().map(|x| x.text.as_str()).unwrap_or("");
            let _ = write!(
                h,
                "<p>Text, reference:</p><pre>{}</pre><p>Text, {}:</p><pre>{}</pre>",
                esc(reference),
                esc(&subject),
                esc(&r.fixedgl.run.stdout)
            );
        }
        if !r.fixedgl.run.stderr.is_empty() {
            let _ = write!(
                h,
                "<p>{} stderr:</p><pre>{}</pre>",
                esc(&subject),
                esc(&r.fixedgl.run.stderr)
            );
        }
    }
    fs::write(out_dir.join(html_name), h).map_err(|e| format!("{html_name}: {e}"))?;
    Ok(images)
}

/// The committed summary, docs/conformance.md.
pub fn markdown(s: &SuiteResult) -> String {
    let mut m = String::new();
    let _ = writeln!(m, "# Conformance summary\n");
    let _ = writeln!(
        m,
        "Generated by `cargo run --release -p conformance{}` — do not edit by hand.\n",
        if s.mode == Mode::Committed {
            ""
        } else {
            " -- --live"
        }
    );
    let _ = writeln!(m, "**{}**\n", s.summary_line());
    let _ = writeln!(
        m,
        "* Reference: `{}`, `{}`, references rendered {}.",
        s.renderer, s.gl_version, s.reference_date
    );
    let _ = writeln!(
        m,
        "* fixedgl: {}.",
        match &s.dropin {
            Ok(p) => format!(
                "drop-in `{}`",
                p.strip_prefix(crate::repo_root()).unwrap_or(p).display()
            ),
            Err(e) => e.clone(),
        }
    );
    let _ = writeln!(m, "* A case holds when it exits 0, its stdout is identical to llvmpipe's, its image has the same size and coverage, and every channel of every pixel is within 1 LSB (pixels beyond that count against the case's budget, 0 unless declared).");
    let _ = writeln!(
        m,
        "* softpipe is a second opinion, never a gate (mesa-behaviour.md §6).\n"
    );
    let budgets: Vec<&CaseResult> = s
        .results
        .iter()
        .filter(|r| r.case.budget.is_some())
        .collect();
    let _ = writeln!(m, "## Budgets in use\n");
    if budgets.is_empty() {
        let _ = writeln!(m, "None.\n");
    }
    for r in &budgets {
        if let Some(b) = &r.case.budget {
            let _ = writeln!(m, "* `{}`: {} pixels — {}", r.case.name, b.pixels, b.reason);
        }
    }
    if !budgets.is_empty() {
        m.push('\n');
    }
    let mut worst: Vec<&CaseResult> = s
        .results
        .iter()
        .filter(|r| matches!(r.fixedgl.image, ImageOutcome::Compared(ref d) if d.failing > 0))
        .collect();
    worst.sort_by_key(|r| std::cmp::Reverse(r.fixedgl.image.failing().unwrap_or(0)));
    let _ = writeln!(m, "## Worst diffs (fixedgl)\n");
    if worst.is_empty() {
        let _ = writeln!(
            m,
            "None measured{}.\n",
            if s.dropin.is_err() {
                " (fixedgl not built)"
            } else {
                ""
            }
        );
    }
    for r in worst.iter().take(10) {
        let n = numbers(&r.fixedgl);
        let _ = writeln!(
            m,
            "* `{}`: max diff {}, {} px >1 LSB, {} coverage mismatches",
            r.case.name, n[0], n[1], n[2]
        );
    }
    if !worst.is_empty() {
        m.push('\n');
    }
    let _ = writeln!(m, "## Cases\n");
    let _ = writeln!(m, "| case | clause | fixedgl | max diff | px >1 LSB | coverage | softpipe max diff / failing px |");
    let _ = writeln!(m, "|---|---|---|---|---|---|---|");
    for r in &s.results {
        let n = numbers(&r.fixedgl);
        let sp = r.softpipe.as_ref().map(|v| {
            let sn = numbers(v);
            format!(
                "{} / {}{}",
                sn[0],
                sn[3],
                if v.text_equal { "" } else { ", text differs" }
            )
        });
        let _ = writeln!(
            m,
            "| {} | {} | {} | {} | {} | {} | {} |",
            r.case.name,
            r.case.clause.replace('|', "\\|"),
            case_status(r).replace('|', "\\|"),
            n[0],
            n[1],
            n[2],
            sp.unwrap_or_else(|| "not run".into())
        );
    }
    m
}
