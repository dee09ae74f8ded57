//! Case discovery: every `conformance/cases/*.c`, its clause line and its optional pixel budget.

use std::fs;
use std::path::{Path, PathBuf};

/// A pixel budget declared by a case: up to `pixels` pixels may be off by more than 1 LSB or differ in
/// coverage, for the reason given (which must cite mesa-behaviour.md).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Budget {
    pub pixels: u64,
    pub reason: String,
}

/// One conformance case: a C program and what its comments declare.
#[derive(Clone, Debug)]
pub struct Case {
    pub name: String,
    pub source: PathBuf,
    pub clause: String,
    pub budget: Option<Budget>,
}

/// The directory holding the case sources and `case.h`.
pub fn cases_dir(root: &Path) -> PathBuf {
    root.join("conformance").join("cases")
}

/// Reads every case in `dir`, sorted by name. A case without a clause line, or with a malformed budget, is
/// an error: the suite refuses to run it rather than guessing.
pub fn discover(dir: &Path) -> Result<Vec<Case>, String> {
    let entries = fs::read_dir(dir).map_err(|e| format!("cannot read {}: {e}", dir.display()))?;
    let mut cases = Vec::new();
    let mut problems = Vec::new();
    for entry in entries.flatten() {
        let path = entry.path();
        if path.extension().and_then(|e| e.to_str()) != Some("c") {
            continue;
        }
        let Some(name) = path.file_stem().and_then(|s| s.to_str()).map(str::to_owned) else {
            continue;
        };
        let text = match fs::read_to_string(&path) {
            Ok(t) => t,
            Err(e) => {
                problems.push(format!("{}: {e}", path.display()));
                continue;
            }
        };
        match parse(&name, &path, &text) {
            Ok(case) => cases.push(case),
            Err(e) => problems.push(e),
        }
    }
    if !problems.is_empty() {
        return Err(problems.join("\n"));
    }
    cases.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(cases)
}

/// Parses the first-line clause comment and any budget comment of one case.
pub fn parse(name: &str, path: &Path, text: &str) -> Result<Case, String> {
    let first = text.lines().next().unwrap_or("").trim();
    let clause = comment_body(first)
        .and_then(|b| b.strip_prefix("clause:"))
        .map(|c| c.trim().to_owned())
        .filter(|c| !c.is_empty())
        .ok_or_else(|| {
            format!(
                "{}: first line must be a `/* clause: ... */` comment",
                path.display()
            )
        })?;
    let mut budget = None;
    for line in text.lines() {
        let Some(body) = comment_body(line.trim()).and_then(|b| b.strip_prefix("budget:")) else {
            continue;
        };
        let body = body.trim();
        let (count, rest) = body.split_once("pixels:").ok_or_else(|| {
            format!(
                "{}: budget must read `budget: N pixels: <reason>`",
                path.display()
            )
        })?;
        let pixels: u64 = count.trim().parse().map_err(|_| {
            format!(
                "{}: budget count `{}` is not a number",
                path.display(),
                count.trim()
            )
        })?;
        let reason = rest.trim().to_owned();
        if !reason.contains("mesa-behaviour.md") {
            return Err(format!(
                "{}: a budget's reason must cite mesa-behaviour.md",
                path.display()
            ));
        }
        if budget.is_some() {
            return Err(format!("{}: more than one budget line", path.display()));
        }
        budget = Some(Budget { pixels, reason });
    }
    Ok(Case {
        name: name.to_owned(),
        source: path.to_owned(),
        clause,
        budget,
    })
}

fn comment_body(line: &str) -> Option<&str> {
    line.strip_prefix("/*")?.strip_suffix("*/").map(str::trim)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_clause_and_budget() {
        let text = "/* clause: GL 2.1 §3.5.1 facing */\n/* budget: 3 pixels: clipped ties, mesa-behaviour.md §4.1 */\nint main(){}\n";
        let c = parse("x", Path::new("x.c"), text).unwrap();
        assert_eq!(c.clause, "GL 2.1 §3.5.1 facing");
        assert_eq!(c.budget.unwrap().pixels, 3);
    }

    #[test]
    fn rejects_missing_clause_and_uncited_budget() {
        assert!(parse("x", Path::new("x.c"), "int main(){}\n").is_err());
        let text = "/* clause: a */\n/* budget: 3 pixels: because */\n";
        assert!(parse("x", Path::new("x.c"), text).is_err());
    }
}
