//! `--candidate`: the suite runs another libOSMesa.so.8 in fixedgl's place. With Mesa's own
//! library as the candidate (llvmpipe) every case of a few must hold against the committed
//! llvmpipe references, and with softpipe the known-different case must not; a directory
//! without the library is refused. Needs Mesa's libosmesa6 (present in CI).

use conformance::suite::{self, Candidate, Mode, Options};
use std::path::PathBuf;

const MESA_DIR: &str = "/usr/lib/x86_64-linux-gnu";

fn run(case: &str, env: &[(&str, &str)], name: &str) -> suite::SuiteResult {
    let root = conformance::repo_root();
    let mut opts = Options::new(&root, Mode::Committed);
    opts.out_dir = root
        .join("target")
        .join(format!("conformance-candidate-test-{name}"));
    opts.only = Some(case.into());
    let env = env
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    opts.candidate = Some(Candidate::new(PathBuf::from(MESA_DIR), env, Some(name.into())).unwrap());
    suite::run(&root, &opts).expect("suite runs")
}

#[test]
fn mesa_llvmpipe_as_the_candidate_holds_and_is_named_in_the_summary() {
    if !std::path::Path::new(MESA_DIR)
        .join("libOSMesa.so.8")
        .exists()
    {
        assert!(
            std::env::var_os("CI").is_none(),
            "libosmesa6 is required in CI"
        );
        eprintln!("SKIP: Mesa's libOSMesa.so.8 is not installed");
        return;
    }
    for case in ["prim_quads_flat", "clear_buffers"] {
        let s = run(case, &[("GALLIUM_DRIVER", "llvmpipe")], "llvmpipe");
        assert_eq!(s.results.len(), 1, "{case}");
        assert!(
            s.results[0].holds(),
            "{case}: llvmpipe as the candidate must hold"
        );
        assert_eq!(
            s.summary_line(),
            format!(
                "conformance: candidate llvmpipe: 1/1 cases hold against llvmpipe (Mesa {})",
                conformance::MESA_VERSION
            )
        );
    }
    // The candidate's environment is applied: softpipe rasterizes these quads differently.
    let s = run(
        "prim_quads_flat",
        &[("GALLIUM_DRIVER", "softpipe")],
        "softpipe",
    );
    assert!(
        !s.results[0].holds(),
        "softpipe as the candidate differs from llvmpipe here"
    );
}

#[test]
fn a_directory_without_libosmesa_is_refused() {
    let e = Candidate::new(std::env::temp_dir(), Vec::new(), None).unwrap_err();
    assert!(e.contains("no libOSMesa.so.8"), "{e}");
}
