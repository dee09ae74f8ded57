//! `cargo run --release -p conformance -- [--live | --update] [--case NAME] [--list] [--jobs N] [--timeout S]
//!  [--dropin DIR] [--candidate DIR [--candidate-env K=V]... [--candidate-name NAME]]`
//!
//! `--candidate DIR`: test the libOSMesa.so.8 in DIR (another Mesa, softpipe with
//! `--candidate-env GALLIUM_DRIVER=softpipe`, fixedgl built another way) in fixedgl's place; the
//! report goes to target/conformance/candidate-NAME/index.html and docs/ are left alone.
//!
//! Without flags: fixedgl against the committed references. `--live`: re-render the references with Mesa
//! (fails if a committed one is stale), run softpipe as a second opinion. `--update` (`--bless`): rewrite the
//! references from Mesa llvmpipe. Writes target/conformance/index.html and, for full runs, docs/conformance.md.
//! The last line is `conformance: H/T cases hold against llvmpipe (Mesa 22.3.6)`; exit status 1 when H < T.

use conformance::suite::{self, Candidate, Mode, Options};
use conformance::{cases, repo_root, report};
use std::process::ExitCode;
use std::time::Duration;

fn usage() -> ExitCode {
    eprintln!("usage: conformance [--live | --update | --bless] [--case NAME] [--list] [--jobs N] [--timeout SECONDS] [--dropin DIR] [--no-docs] [--candidate DIR [--candidate-env KEY=VALUE]... [--candidate-name NAME]]");
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let root = repo_root();
    let mut opts = Options::new(&root, Mode::Committed);
    let mut list = false;
    let mut docs = true;
    let (mut candidate, mut candidate_env, mut candidate_name) = (None, Vec::new(), None);
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--live" => opts.mode = Mode::Live,
            "--update" | "--bless" => opts.mode = Mode::Update,
            "--list" => list = true,
            "--no-docs" => docs = false,
            "--case" => match args.next() {
                Some(n) => opts.only = Some(n),
                None => return usage(),
            },
            "--jobs" => match args.next().and_then(|n| n.parse().ok()) {
                Some(n) => opts.jobs = n,
                None => return usage(),
            },
            "--timeout" => match args.next().and_then(|n| n.parse().ok()) {
                Some(n) => opts.timeout = Duration::from_secs(n),
                None => return usage(),
            },
            "--dropin" => match args.next() {
                Some(d) => opts.dropin = Some(d.into()),
                None => return usage(),
            },
            "--candidate" => match args.next() {
                Some(d) => candidate = Some(std::path::PathBuf::from(d)),
                None => return usage(),
            },
            "--candidate-env" => match args.next().as_deref().and_then(|kv| kv.split_once('=')) {
                Some((k, v)) => candidate_env.push((k.to_owned(), v.to_owned())),
                None => return usage(),
            },
            "--candidate-name" => match args.next() {
                Some(n) => candidate_name = Some(n),
                None => return usage(),
            },
            "-h" | "--help" => {
                usage();
                return ExitCode::SUCCESS;
            }
            _ => return usage(),
        }
    }
    if let Some(dir) = candidate {
        match Candidate::new(dir, candidate_env, candidate_name) {
            Ok(c) => {
                opts.out_dir = opts.out_dir.join(format!("candidate-{}", c.name));
                opts.candidate = Some(c);
                docs = false;
            }
            Err(e) => {
                eprintln!("conformance: --candidate {e}");
                return ExitCode::from(2);
            }
        }
    } else if !candidate_env.is_empty() || candidate_name.is_some() {
        return usage();
    }
    if list {
        return match cases::discover(&cases::cases_dir(&root)) {
            Ok(all) => {
                for c in &all {
                    let budget = c
                        .budget
                        .as_ref()
                        .map(|b| format!("  [budget {} px]", b.pixels))
                        .unwrap_or_default();
                    println!("{:<40} {}{}", c.name, c.clause, budget);
                }
                println!("{} cases", all.len());
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("{e}");
                ExitCode::FAILURE
            }
        };
    }
    let s = match suite::run(&root, &opts) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("conformance: {e}");
            return ExitCode::FAILURE;
        }
    };
    for r in &s.results {
        let sp = r
            .softpipe
            .as_ref()
            .map(|v| format!("  [softpipe: {}]", report::status(v, r.budget())))
            .unwrap_or_default();
        let stale = if r.stale.is_some() {
            "  [STALE REFERENCE]"
        } else {
            ""
        };
        let status = report::case_status(r);
        println!("{:<40} {}{}{}", r.case.name, status, sp, stale);
    }
    // A single-case run keeps the full report (index.html) and writes case-<name>.html beside it.
    let html_name = match &opts.only {
        Some(n) => format!("case-{}.html", n.trim_end_matches('*')),
        None => "index.html".to_owned(),
    };
    let images = match report::write_html(&opts.out_dir, &html_name, &s) {
        Ok(i) => i,
        Err(e) => {
            eprintln!("conformance: report: {e}");
            Vec::new()
        }
    };
    if opts.only.is_some() {
        for (r, imgs) in s.results.iter().zip(&images) {
            for (label, p) in imgs.all() {
                println!("{} {}: {}", r.case.name, label, p.display());
            }
            if let Some(e) = &r.build_error {
                println!("{e}");
            }
        }
    } else if docs {
        let md = root.join("docs").join("conformance.md");
        if let Err(e) = std::fs::write(&md, report::markdown(&s)) {
            eprintln!("conformance: {}: {e}", md.display());
        }
    }
    for e in &s.errors {
        eprintln!("conformance: {e}");
    }
    if let Err(e) = &s.dropin {
        eprintln!("conformance: fixedgl {e}");
    }
    println!("report: {}", opts.out_dir.join(&html_name).display());
    println!("{}", s.summary_line());
    if s.holding() < s.results.len() || !s.errors.is_empty() {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
