//! Every case run against fixedgl's drop-in and checked against the committed Mesa llvmpipe references
//! (no Mesa needed at run time). The drop-in is `FIXEDGL_DROPIN` if set, else crates/capi built in this
//! test's own profile and laid out in `target/<profile>/conformance-dropin`. It is built with
//! `cargo build --workspace --lib`, which selects the packages (and so unifies the features) as
//! `cargo test --workspace` does: within that run every library is already built and this costs
//! nothing, where `-p capi` would rebuild image, gl and capi with capi's own features. The images
//! do not depend on the optimisation level. If it cannot be built the test FAILS with the reason:
//! "fixedgl not built" is never a pass.

use conformance::report;
use conformance::suite::{self, Mode, Options};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The drop-in to test: `FIXEDGL_DROPIN`, or crates/capi built in this test's profile and laid out.
fn dropin(root: &Path) -> Result<PathBuf, String> {
    if let Some(d) = std::env::var_os("FIXEDGL_DROPIN") {
        return Ok(PathBuf::from(d));
    }
    // This test runs from <target>/<profile dir>/deps/.
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .ok_or("cannot tell the profile directory of the test binary")?;
    let profile = profile_dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut args = vec!["build".to_string(), "--workspace".into(), "--lib".into()];
    match profile.as_str() {
        "debug" => {}
        "release" => args.push("--release".into()),
        p => args.extend(["--profile".to_string(), p.to_string()]),
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(&cargo)
        .current_dir(root)
        .args(&args)
        .status()
        .map_err(|e| format!("cannot run `cargo {}`: {e}", args.join(" ")))?;
    if !status.success() {
        return Err(format!("`cargo {}` failed ({status})", args.join(" ")));
    }
    let out = profile_dir.join("conformance-dropin");
    xtask::layout(&profile_dir.join("libOSMesa.so"), &out)?;
    Ok(out)
}

#[test]
fn fixedgl_matches_committed_llvmpipe_references() {
    let root = conformance::repo_root();
    let dropin = dropin(&root).unwrap_or_else(|e| {
        panic!(
            "\n=== CONFORMANCE NOT RUN: fixedgl's drop-in is not built ===\n{e}\n\
             Nothing was checked against the Mesa references; this is a failure, not a pass.\n"
        )
    });
    let mut opts = Options::new(&root, Mode::Committed);
    opts.out_dir = root.join("target").join("conformance-test");
    opts.dropin = Some(dropin);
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
