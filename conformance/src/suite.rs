//! Running the suite: build every case, run it against each implementation (2 worker threads by default),
//! compare with the reference, and collect the results for the report.

use crate::cases::{self, Case};
use crate::compare::{self, ImageOutcome};
use crate::exec::{self, Implementation, RunOutput};
use crate::references::{self, Manifest, Reference};
use image::RgbaImage;
use std::fs;
use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Where the references come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Compare fixedgl against the committed references (no Mesa needed).
    Committed,
    /// Re-render with Mesa, fail if a committed reference is stale, compare fixedgl with the live render.
    Live,
    /// Re-render with Mesa and rewrite the committed references.
    Update,
}

#[derive(Clone, Debug)]
pub struct Options {
    pub mode: Mode,
    /// Run only this case.
    pub only: Option<String>,
    pub jobs: usize,
    pub timeout: Duration,
    /// Output directory for the report and images (target/conformance).
    pub out_dir: PathBuf,
    /// Where the case binaries are built (target/conformance/bin), shared by the runner and the test.
    pub bin_dir: PathBuf,
    /// The drop-in to run fixedgl from (`None`: target/dropin, from `cargo xtask dropin`).
    pub dropin: Option<PathBuf>,
    /// `--candidate`: test this implementation instead of fixedgl's drop-in.
    pub candidate: Option<Candidate>,
}

/// An implementation under test other than fixedgl: a directory holding a libOSMesa.so.8 (put
/// first on LD_LIBRARY_PATH) and environment variables to run it with.
#[derive(Clone, Debug)]
pub struct Candidate {
    pub dir: PathBuf,
    pub env: Vec<(String, String)>,
    /// The report's name for it (the directory's name unless given).
    pub name: String,
}

impl Candidate {
    /// Checks that `dir` holds a libOSMesa.so.8.
    pub fn new(
        dir: PathBuf,
        env: Vec<(String, String)>,
        name: Option<String>,
    ) -> Result<Candidate, String> {
        if !dir.join("libOSMesa.so.8").exists() {
            return Err(format!("{}: no libOSMesa.so.8 there", dir.display()));
        }
        let dir = dir
            .canonicalize()
            .map_err(|e| format!("{}: {e}", dir.display()))?;
        let name = name.unwrap_or_else(|| {
            dir.file_name().map_or_else(
                || dir.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            )
        });
        Ok(Candidate { dir, env, name })
    }
}

impl Options {
    pub fn new(root: &Path, mode: Mode) -> Options {
        let out_dir = root.join("target").join("conformance");
        Options {
            mode,
            only: None,
            jobs: 2,
            timeout: Duration::from_secs(20),
            bin_dir: out_dir.join("bin"),
            out_dir,
            dropin: None,
            candidate: None,
        }
    }
}

/// One implementation's run compared with the reference.
#[derive(Clone, Debug)]
pub struct Verdict {
    pub run: RunOutput,
    pub image: ImageOutcome,
    pub text_equal: bool,
    pub holds: bool,
    pub heat: Option<RgbaImage>,
}

/// Everything known about one case after a run.
#[derive(Clone, Debug)]
pub struct CaseResult {
    pub case: Case,
    pub build_error: Option<String>,
    /// The reference fixedgl was compared with (live llvmpipe render, or the committed one).
    pub reference: Option<Reference>,
    pub reference_problem: Option<String>,
    /// Live modes: the committed reference differs from (or is missing for) the live llvmpipe render.
    pub stale: Option<String>,
    pub llvmpipe: Option<RunOutput>,
    pub softpipe: Option<Verdict>,
    pub fixedgl: Verdict,
}

impl CaseResult {
    pub fn holds(&self) -> bool {
        self.build_error.is_none() && self.fixedgl.holds
    }
    pub fn budget(&self) -> u64 {
        self.case.budget.as_ref().map_or(0, |b| b.pixels)
    }
}

#[derive(Clone, Debug)]
pub struct SuiteResult {
    pub mode: Mode,
    pub results: Vec<CaseResult>,
    /// Ok(dir) or the reason fixedgl was not run.
    pub dropin: Result<PathBuf, String>,
    /// Renderer/GL version of the reference (live run, else the manifest).
    pub renderer: String,
    pub gl_version: String,
    pub reference_date: String,
    pub errors: Vec<String>,
    pub elapsed: Duration,
    /// `--candidate`: the implementation tested in fixedgl's place.
    pub candidate: Option<Candidate>,
}

impl SuiteResult {
    /// The tested implementation's name in the report ("fixedgl" or the candidate's).
    pub fn subject(&self) -> String {
        match &self.candidate {
            Some(c) => format!("candidate {}", c.name),
            None => "fixedgl".into(),
        }
    }

    pub fn holding(&self) -> usize {
        self.results.iter().filter(|r| r.holds()).count()
    }
    pub fn stale(&self) -> usize {
        self.results.iter().filter(|r| r.stale.is_some()).count()
    }
    /// The exact last line the runner prints.
    pub fn summary_line(&self) -> String {
        let who = match &self.candidate {
            Some(c) => format!("candidate {}: ", c.name),
            None => String::new(),
        };
        format!(
            "conformance: {who}{}/{} cases hold against llvmpipe (Mesa {})",
            self.holding(),
            self.results.len(),
            crate::MESA_VERSION
        )
    }
}

/// Checks that `bin` run with `LD_LIBRARY_PATH=dropin` really loads the drop-in's libOSMesa (ldd), so a
/// drop-in that lacks a library can never pass by silently falling back to Mesa.
fn dropin_resolves(bin: &Path, dropin: &Path) -> Result<(), String> {
    let out = Command::new("ldd")
        .arg(bin)
        .env("LD_LIBRARY_PATH", dropin)
        .output()
        .map_err(|e| format!("cannot run ldd to check the drop-in: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("libOSMesa.so"))
        .ok_or_else(|| format!("ldd shows no libOSMesa for {}", bin.display()))?;
    let dir = dropin.canonicalize().unwrap_or_else(|_| dropin.to_owned());
    let target = line
        .split("=>")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .unwrap_or("");
    let resolved = Path::new(target)
        .canonicalize()
        .unwrap_or_else(|_| PathBuf::from(target));
    if resolved.starts_with(&dir) {
        Ok(())
    } else {
        Err(format!(
            "drop-in not used: with LD_LIBRARY_PATH={} libOSMesa resolves to `{}`",
            dropin.display(),
            target
        ))
    }
}

fn verdict(reference: Option<&Reference>, run: RunOutput, budget: u64) -> Verdict {
    let (image, heat) = match reference {
        Some(r) => compare::compare_images(r.image.as_ref(), run.image.as_ref()),
        None => (
            ImageOutcome::Missing {
                reference: false,
                run: run.image.is_some(),
            },
            None,
        ),
    };
    let text_equal = reference.is_some_and(|r| r.text == run.stdout);
    let holds = reference.is_some() && compare::holds(run.status.ok(), text_equal, &image, budget);
    Verdict {
        run,
        image,
        text_equal,
        holds,
        heat,
    }
}

fn run_one(
    case: &Case,
    opts: &Options,
    root: &Path,
    dropin: Result<&Path, &str>,
    dropin_check: &Mutex<Option<Result<(), String>>>,
) -> CaseResult {
    let cases_dir = cases::cases_dir(root);
    let refs_dir = references::references_dir(root);
    let bin_dir = &opts.bin_dir;
    let work = opts.out_dir.join("run").join(&case.name);
    let budget = case.budget.as_ref().map_or(0, |b| b.pixels);
    let not_run = |why: &str| Verdict {
        run: RunOutput::not_run(why),
        image: ImageOutcome::NoImage,
        text_equal: false,
        holds: false,
        heat: None,
    };
    let committed = references::load(&refs_dir, &case.name);
    let bin = match exec::build_case(&case.name, &case.source, &cases_dir, bin_dir, dropin.ok()) {
        Ok(b) => b,
        Err(e) => {
            return CaseResult {
                case: case.clone(),
                build_error: Some(e),
                reference: committed.clone().ok().flatten(),
                reference_problem: None,
                stale: None,
                llvmpipe: None,
                softpipe: None,
                fixedgl: not_run("case did not build"),
            };
        }
    };
    let mut reference_problem = None;
    let mut stale = None;
    let mut llvmpipe = None;
    let mut softpipe_run = None;
    let committed = match committed {
        Ok(c) => c,
        Err(e) => {
            reference_problem = Some(e);
            None
        }
    };
    let mut reference = committed.clone();
    if opts.mode != Mode::Committed {
        let lp = exec::run_case(
            &bin,
            Implementation::Llvmpipe,
            None,
            &[],
            &work.join("llvmpipe"),
            opts.timeout,
        );
        if lp.status.ok() {
            let live = Reference {
                image: lp.image.clone(),
                text: lp.stdout.clone(),
            };
            match &committed {
                Some(c) if references::matches(c, live.image.as_ref(), &live.text) => {}
                Some(_) => {
                    stale = Some("committed reference differs from the live llvmpipe render".into())
                }
                None => stale = Some("no committed reference".into()),
            }
            if opts.mode == Mode::Update {
                match references::store(&refs_dir, &case.name, live.image.as_ref(), &live.text) {
                    Ok(()) => stale = None,
                    Err(e) => reference_problem = Some(e),
                }
            }
            reference = Some(live);
        } else {
            reference_problem = Some(format!(
                "llvmpipe run failed: {}\n{}",
                lp.status.describe(),
                lp.stderr
            ));
            reference = None;
        }
        llvmpipe = Some(lp);
        softpipe_run = Some(exec::run_case(
            &bin,
            Implementation::Softpipe,
            None,
            &[],
            &work.join("softpipe"),
            opts.timeout,
        ));
    } else if reference.is_none() && reference_problem.is_none() {
        reference_problem =
            Some("no committed reference (run with --update where Mesa is installed)".into());
    }
    let fixedgl = match dropin {
        Ok(d) => {
            let check = {
                let mut g = dropin_check.lock().unwrap_or_else(|e| e.into_inner());
                g.get_or_insert_with(|| dropin_resolves(&bin, d)).clone()
            };
            match check {
                Ok(()) => verdict(
                    reference.as_ref(),
                    exec::run_case(
                        &bin,
                        Implementation::Fixedgl,
                        Some(d),
                        opts.candidate.as_ref().map_or(&[][..], |c| &c.env[..]),
                        &work.join("fixedgl"),
                        opts.timeout,
                    ),
                    budget,
                ),
                Err(e) => not_run(&e),
            }
        }
        Err(_) => not_run("fixedgl not built"),
    };
    let softpipe = softpipe_run.map(|run| verdict(reference.as_ref(), run, budget));
    CaseResult {
        case: case.clone(),
        build_error: None,
        reference,
        reference_problem,
        stale,
        llvmpipe,
        softpipe,
        fixedgl,
    }
}

/// An exclusive lock on the build directory (`bin_dir/.lock`, holding the owner's pid), so two runs by
/// different people in one working tree do not rebuild or rerun the same binaries at the same time. A lock
/// whose owner no longer exists is taken over; otherwise this waits up to 10 minutes.
struct RunLock(PathBuf);

impl RunLock {
    fn acquire(bin_dir: &Path) -> Result<RunLock, String> {
        fs::create_dir_all(bin_dir)
            .map_err(|e| format!("cannot create {}: {e}", bin_dir.display()))?;
        let path = bin_dir.join(".lock");
        let start = Instant::now();
        let mut told = false;
        loop {
            match fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&path)
            {
                Ok(mut f) => {
                    let _ = write!(f, "{}", std::process::id());
                    return Ok(RunLock(path));
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let owner = fs::read_to_string(&path).unwrap_or_default();
                    let alive = owner
                        .trim()
                        .parse::<u32>()
                        .is_ok_and(|pid| Path::new(&format!("/proc/{pid}")).exists());
                    if !alive && start.elapsed() > Duration::from_secs(1) {
                        let _ = fs::remove_file(&path);
                        continue;
                    }
                    if start.elapsed() > Duration::from_secs(600) {
                        return Err(format!(
                            "{} held by pid {} for 10 minutes",
                            path.display(),
                            owner.trim()
                        ));
                    }
                    if !told {
                        eprintln!(
                            "conformance: waiting for another run (pid {}) to finish",
                            owner.trim()
                        );
                        told = true;
                    }
                    std::thread::sleep(Duration::from_millis(200));
                }
                Err(e) => return Err(format!("cannot create {}: {e}", path.display())),
            }
        }
    }
}

impl Drop for RunLock {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.0);
    }
}

/// Runs the suite (or one case) and returns the results; writes no report.
pub fn run(root: &Path, opts: &Options) -> Result<SuiteResult, String> {
    let _lock = RunLock::acquire(&opts.bin_dir)?;
    let start = Instant::now();
    let mut all = cases::discover(&cases::cases_dir(root))?;
    if let Some(only) = &opts.only {
        // `NAME*` selects every case whose name starts with NAME.
        match only.strip_suffix('*') {
            Some(prefix) => all.retain(|c| c.name.starts_with(prefix)),
            None => all.retain(|c| &c.name == only),
        }
        if all.is_empty() {
            return Err(format!("no case named `{only}` (see --list)"));
        }
    }
    let dropin = match (&opts.candidate, &opts.dropin) {
        (Some(c), _) => Ok(c.dir.clone()),
        (None, Some(d)) => exec::dropin_status_in(d),
        (None, None) => exec::dropin_status(root),
    };
    let dropin_ref: Result<&Path, &str> = match &dropin {
        Ok(p) => Ok(p.as_path()),
        Err(e) => Err(e.as_str()),
    };
    let next = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<CaseResult>>> = Mutex::new(vec![None; all.len()]);
    let dropin_check = Mutex::new(None);
    std::thread::scope(|s| {
        for _ in 0..opts.jobs.max(1) {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                let Some(case) = all.get(i) else { break };
                let r = run_one(case, opts, root, dropin_ref, &dropin_check);
                slots.lock().unwrap_or_else(|e| e.into_inner())[i] = Some(r);
            });
        }
    });
    let results: Vec<CaseResult> = slots
        .into_inner()
        .unwrap_or_else(|e| e.into_inner())
        .into_iter()
        .flatten()
        .collect();
    let mut errors = Vec::new();
    let refs_dir = references::references_dir(root);
    let committed_manifest = Manifest::load(&refs_dir);
    let live_info = results
        .iter()
        .filter_map(|r| r.llvmpipe.as_ref())
        .find_map(|lp| Some((lp.renderer.clone()?, lp.version.clone()?)));
    let (renderer, gl_version, date) = match (&live_info, &committed_manifest) {
        (Some((r, v)), _) => {
            // The date is when the committed references were rendered; only --update renders new ones.
            let date = match (&committed_manifest, opts.mode) {
                (Some(m), Mode::Live) => m.generated_utc.clone(),
                _ => references::utc_now(),
            };
            (r.clone(), v.clone(), date)
        }
        (None, Some(m)) => (
            m.renderer.clone(),
            m.gl_version.clone(),
            m.generated_utc.clone(),
        ),
        (None, None) => (String::new(), String::new(), String::new()),
    };
    if opts.mode != Mode::Committed {
        for r in &results {
            if let Some(lp) = &r.llvmpipe {
                if let Some(rr) = &lp.renderer {
                    if !rr.starts_with("llvmpipe") {
                        errors.push(format!(
                            "{}: reference renderer is `{rr}`, not llvmpipe",
                            r.case.name
                        ));
                    }
                }
            }
        }
        let version = references::mesa_version_of(&gl_version);
        if version.as_deref() != Some(crate::MESA_VERSION) {
            errors.push(format!(
                "live Mesa is `{gl_version}`, the references must come from Mesa {}",
                crate::MESA_VERSION
            ));
        }
    }
    if opts.mode == Mode::Update && errors.is_empty() {
        let mut names: Vec<String> = cases::discover(&cases::cases_dir(root))?
            .into_iter()
            .map(|c| c.name)
            .filter(|n| refs_dir.join(format!("{n}.txt")).exists())
            .collect();
        names.sort();
        let m = Manifest {
            renderer: renderer.clone(),
            gl_version: gl_version.clone(),
            mesa_version: references::mesa_version_of(&gl_version).unwrap_or_default(),
            generated_utc: date.clone(),
            cases: names,
        };
        m.store(&refs_dir)?;
    }
    for r in &results {
        if let Some(p) = &r.reference_problem {
            errors.push(format!(
                "{}: {}",
                r.case.name,
                p.lines().next().unwrap_or("")
            ));
        }
        if let Some(s) = &r.stale {
            errors.push(format!(
                "{}: stale reference: {s} (rerun with --update)",
                r.case.name
            ));
        }
    }
    Ok(SuiteResult {
        mode: opts.mode,
        results,
        dropin,
        renderer,
        gl_version,
        reference_date: date,
        errors,
        elapsed: start.elapsed(),
        candidate: opts.candidate.clone(),
    })
}
