//! Building cases with `cc` and running one binary against one implementation, with a timeout.
//!
//! The same binary runs against every implementation; only the environment differs:
//! llvmpipe and softpipe use the system libOSMesa (`GALLIUM_DRIVER`), fixedgl uses
//! `LD_LIBRARY_PATH=<repo>/target/dropin`.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant, SystemTime};

/// The implementations a case runs against.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Implementation {
    /// Mesa llvmpipe through the system libOSMesa: the reference.
    Llvmpipe,
    /// Mesa softpipe: a second opinion, never a gate.
    Softpipe,
    /// fixedgl's drop-in libOSMesa, or the candidate directory of `--candidate`.
    Fixedgl,
}

impl Implementation {
    pub fn name(self) -> &'static str {
        match self {
            Implementation::Llvmpipe => "llvmpipe",
            Implementation::Softpipe => "softpipe",
            Implementation::Fixedgl => "fixedgl",
        }
    }
}

/// How a run ended.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RunStatus {
    Exited(i32),
    Signalled,
    TimedOut(Duration),
    /// The implementation or the binary was not available; the text says why.
    NotRun(String),
}

impl RunStatus {
    pub fn ok(&self) -> bool {
        matches!(self, RunStatus::Exited(0))
    }
    pub fn describe(&self) -> String {
        match self {
            RunStatus::Exited(c) => format!("exit {c}"),
            RunStatus::Signalled => "killed by a signal (crash)".into(),
            RunStatus::TimedOut(d) => format!("timed out after {} s", d.as_secs()),
            RunStatus::NotRun(why) => why.clone(),
        }
    }
}

/// What one run produced.
#[derive(Clone, Debug)]
pub struct RunOutput {
    pub status: RunStatus,
    pub stdout: String,
    pub stderr: String,
    /// The PAM image the case wrote to argv[1], if any (undecodable images are an error in `stderr`).
    pub image: Option<image::RgbaImage>,
    /// GL_RENDERER / GL_VERSION written by `case_info()`.
    pub renderer: Option<String>,
    pub version: Option<String>,
    pub elapsed: Duration,
}

impl RunOutput {
    pub fn not_run(why: impl Into<String>) -> RunOutput {
        RunOutput {
            status: RunStatus::NotRun(why.into()),
            stdout: String::new(),
            stderr: String::new(),
            image: None,
            renderer: None,
            version: None,
            elapsed: Duration::ZERO,
        }
    }
}

/// The drop-in directory, and whether it holds a libOSMesa (the only thing the runner knows about fixedgl).
pub fn dropin_dir(root: &Path) -> PathBuf {
    root.join("target").join("dropin")
}

/// `Ok(dir)` when the drop-in directory holds a `libOSMesa.so*`, else why it is "not built".
pub fn dropin_status(root: &Path) -> Result<PathBuf, String> {
    let dir = dropin_dir(root);
    let entries = fs::read_dir(&dir).map_err(|_| {
        format!(
            "not built ({} missing; run `cargo xtask dropin`)",
            dir.display()
        )
    })?;
    let has = entries
        .flatten()
        .any(|e| e.file_name().to_string_lossy().starts_with("libOSMesa.so"));
    if has {
        Ok(dir)
    } else {
        Err(format!(
            "not built (no libOSMesa.so* in {}; run `cargo xtask dropin`)",
            dir.display()
        ))
    }
}

/// The `#include "x.h"` files of `source` found in `cases_dir`, followed transitively.
fn local_includes(source: &Path, cases_dir: &Path) -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = Vec::new();
    let mut todo = vec![source.to_owned()];
    while let Some(file) = todo.pop() {
        let Ok(text) = fs::read_to_string(&file) else {
            continue;
        };
        for line in text.lines() {
            let Some(rest) = line.trim_start().strip_prefix("#include") else {
                continue;
            };
            let Some(name) = rest
                .trim()
                .strip_prefix('"')
                .and_then(|r| r.split('"').next())
            else {
                continue;
            };
            let path = cases_dir.join(name);
            if path.exists() && !found.contains(&path) {
                found.push(path.clone());
                todo.push(path);
            }
        }
    }
    found
}

fn mtime(p: &Path) -> Option<SystemTime> {
    fs::metadata(p).and_then(|m| m.modified()).ok()
}

/// Builds `source` into `bin_dir/<name>` with `cc -O1 -I <cases> … -lOSMesa -lGLU -lGL -lm`, unless the
/// binary is newer than the source and the local headers it includes. If linking against the system
/// libraries fails and a drop-in exists, retries linking against the drop-in (a machine without Mesa).
pub fn build_case(
    name: &str,
    source: &Path,
    cases_dir: &Path,
    bin_dir: &Path,
    dropin: Option<&Path>,
) -> Result<PathBuf, String> {
    fs::create_dir_all(bin_dir).map_err(|e| format!("cannot create {}: {e}", bin_dir.display()))?;
    let bin = bin_dir.join(name);
    // The local headers the case includes (transitively): newest modification time.
    let newest_header = local_includes(source, cases_dir)
        .iter()
        .filter_map(|h| mtime(h))
        .max();
    if let (Some(b), Some(s)) = (mtime(&bin), mtime(source)) {
        if b >= s && !matches!(newest_header, Some(h) if h > b) {
            return Ok(bin);
        }
    }
    // Build under a temporary name and rename, so an interrupted build never leaves a binary that looks
    // up to date.
    let tmp = bin_dir.join(format!(".{name}.{}.tmp", std::process::id()));
    let attempt = |extra: &[String]| -> Result<(), String> {
        let mut cmd = Command::new("cc");
        cmd.arg("-O1").arg("-I").arg(cases_dir);
        cmd.args(extra);
        cmd.arg(source).arg("-o").arg(&tmp);
        cmd.args(["-lOSMesa", "-lGLU", "-lGL", "-lm"]);
        let out = cmd.output().map_err(|e| format!("cannot run cc: {e}"))?;
        if out.status.success() {
            fs::rename(&tmp, &bin).map_err(|e| format!("cannot rename {}: {e}", tmp.display()))
        } else {
            let _ = fs::remove_file(&tmp);
            Err(String::from_utf8_lossy(&out.stderr).into_owned())
        }
    };
    match attempt(&[]) {
        Ok(()) => Ok(bin),
        Err(system_err) => match dropin {
            Some(d) => {
                let extra = vec![
                    format!("-I{}", d.join("include").display()),
                    format!("-L{}", d.display()),
                ];
                attempt(&extra)
                    .map(|()| bin)
                    .map_err(|e| format!("cc failed:\n{system_err}\nwith the drop-in:\n{e}"))
            }
            None => Err(format!("cc failed:\n{system_err}")),
        },
    }
}

/// Runs `bin` against `imp` in `work_dir`, writing its image to `work_dir/image.pam`. `env` is set
/// on top for the tested implementation (a candidate's variables, e.g. GALLIUM_DRIVER=softpipe).
pub fn run_case(
    bin: &Path,
    imp: Implementation,
    dropin: Option<&Path>,
    env: &[(String, String)],
    work_dir: &Path,
    timeout: Duration,
) -> RunOutput {
    if let Err(e) = fs::create_dir_all(work_dir) {
        return RunOutput::not_run(format!("cannot create {}: {e}", work_dir.display()));
    }
    let image_path = work_dir.join("image.pam");
    let info_path = work_dir.join("info.txt");
    let out_path = work_dir.join("stdout.txt");
    let err_path = work_dir.join("stderr.txt");
    for p in [&image_path, &info_path] {
        let _ = fs::remove_file(p);
    }
    let (Ok(out_f), Ok(err_f)) = (fs::File::create(&out_path), fs::File::create(&err_path)) else {
        return RunOutput::not_run(format!("cannot write in {}", work_dir.display()));
    };
    let mut cmd = Command::new(bin);
    cmd.arg(&image_path)
        .current_dir(work_dir)
        .stdin(Stdio::null())
        .stdout(out_f)
        .stderr(err_f)
        .env("CASE_INFO_FILE", &info_path)
        .env_remove("LD_LIBRARY_PATH")
        .env_remove("LD_PRELOAD")
        .env_remove("GALLIUM_DRIVER");
    match imp {
        // mesa-behaviour.md §4.2: results do not depend on LP_NUM_THREADS; 0 avoids thread start-up.
        Implementation::Llvmpipe => cmd
            .env("GALLIUM_DRIVER", "llvmpipe")
            .env("LP_NUM_THREADS", "0"),
        Implementation::Softpipe => cmd.env("GALLIUM_DRIVER", "softpipe"),
        Implementation::Fixedgl => match dropin {
            Some(d) => cmd
                .env("LD_LIBRARY_PATH", d)
                .envs(env.iter().map(|(k, v)| (k, v))),
            None => return RunOutput::not_run("not built"),
        },
    };
    let start = Instant::now();
    let mut child = match cmd.spawn() {
        Ok(c) => c,
        Err(e) => return RunOutput::not_run(format!("cannot start {}: {e}", bin.display())),
    };
    let status = loop {
        match child.try_wait() {
            Ok(Some(s)) => break s.code().map_or(RunStatus::Signalled, RunStatus::Exited),
            Ok(None) if start.elapsed() > timeout => {
                let _ = child.kill();
                let _ = child.wait();
                break RunStatus::TimedOut(timeout);
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => break RunStatus::NotRun(format!("wait failed: {e}")),
        }
    };
    let elapsed = start.elapsed();
    let stdout = fs::read(&out_path)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    let mut stderr = fs::read(&err_path)
        .map(|b| String::from_utf8_lossy(&b).into_owned())
        .unwrap_or_default();
    let image = match fs::read(&image_path) {
        Ok(bytes) => match crate::pam::decode(&bytes) {
            Ok(img) => Some(img),
            Err(e) => {
                stderr.push_str(&format!("\n[runner] {}: {e}\n", image_path.display()));
                None
            }
        },
        Err(_) => None,
    };
    let info = fs::read_to_string(&info_path).unwrap_or_default();
    let field = |k: &str| {
        info.lines()
            .find_map(|l| l.strip_prefix(k))
            .map(str::to_owned)
    };
    RunOutput {
        status,
        stdout,
        stderr,
        image,
        renderer: field("renderer="),
        version: field("version="),
        elapsed,
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn finds_transitive_local_includes() {
        let dir = crate::cases::cases_dir(&crate::repo_root());
        let inc = super::local_includes(&dir.join("prim_quads_flat.c"), &dir);
        assert!(inc.contains(&dir.join("prim.h")), "{inc:?}");
        assert!(inc.contains(&dir.join("case.h")), "{inc:?}");
        assert!(!inc.contains(&dir.join("clip.h")), "{inc:?}");
    }
}
