//! Every case run against fixedgl's drop-in and checked against the committed Mesa llvmpipe references
//! (no Mesa needed at run time). Builds the drop-in with `cargo xtask dropin` when it is missing; if it
//! cannot be built the test FAILS with the reason: "fixedgl not built" is never a pass.

use conformance::exec;
use conformance::report;
use conformance::suite::{self, Mode, Options};
use std::process::Command;

fn ensure_dropin(root: &std::path::Path) -> Result<(), String> {
    if exec::dropin_status(root).is_ok() {
        return Ok(());
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    eprintln!("conformance test: target/dropin missing, running `cargo xtask dropin`");
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["xtask", "dropin"])
        .status()
        .map_err(|e| format!("cannot run `cargo xtask dropin`: {e}"))?;
    if !status.success() {
        return Err(format!("`cargo xtask dropin` failed ({status})"));
    }
    exec::dropin_status(root).map(|_| ())
}

#[test]
fn fixedgl_matches_committed_llvmpipe_references() {
    let root = conformance::repo_root();
    if let Err(e) = ensure_dropin(&root) {
        panic!(
            "\n=== CONFORMANCE NOT RUN: fixedgl's drop-in is not built ===\n{e}\n\
             Nothing was checked against the Mesa references; this is a failure, not a pass.\n"
        );
    }
    let mut opts = Options::new(&root, Mode::Committed);
    opts.out_dir = root.join("target").join("conformance-test");
    let s = suite::run(&root, &opts).expect("conformance suite runs");
    let _ = report::write_html(&opts.out_dir, "index.html", &s);
    let expected =
        conformance::expected::load(&root).expect("read conformance/expected-failures.txt");
    for r in s.results.iter().filter(|r| !r.holds()) {
        if let Some(why) = expected.get(&r.case.name) {
            eprintln!("expected failure: {}: {why}", r.case.name);
        }
    }
    let now_holding: Vec<&String> = expected
        .keys()
        .filter(|n| s.results.iter().any(|r| &r.case.name == *n && r.holds()))
        .collect();
    assert!(
        now_holding.is_empty(),
        "listed in conformance/expected-failures.txt but now holding (remove them): {now_holding:?}"
    );
    let failing: Vec<String> = s
        .results
        .iter()
        .filter(|r| !r.holds() && !expected.contains_key(&r.case.name))
        .map(|r| match &r.build_error {
            Some(e) => format!(
                "  {}: build failed: {}",
                r.case.name,
                e.lines().next().unwrap_or("")
            ),
            None => format!(
                "  {}: {}",
                r.case.name,
                report::status(&r.fixedgl, r.budget())
            ),
        })
        .collect();
    assert!(!s.results.is_empty(), "no conformance cases found");
    assert!(
        failing.is_empty() && s.errors.is_empty(),
        "{}\n{} of {} cases do not hold and are not expected failures (report: {}):\n{}\nproblems:\n{}",
        s.summary_line(),
        failing.len(),
        s.results.len(),
        opts.out_dir.join("index.html").display(),
        failing.join("\n"),
        s.errors.join("\n")
    );
}
