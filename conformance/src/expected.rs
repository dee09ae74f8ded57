//! Known failures: `conformance/expected-failures.txt` lists, one per line, a case fixedgl does
//! not yet hold and why (`name  reason`; `#` starts a comment). The suite still counts them as
//! not holding (the summary line and exit status say so); CI and `cargo test` fail only on a
//! failure the list does not name, or on a listed case that now holds, so the list stays true.

use std::collections::BTreeMap;
use std::path::Path;

/// Case name → reason, from `conformance/expected-failures.txt` under `root`.
pub fn load(root: &Path) -> Result<BTreeMap<String, String>, String> {
    let path = root.join("conformance").join("expected-failures.txt");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    parse(&text)
}

/// Parses the list's text.
pub fn parse(text: &str) -> Result<BTreeMap<String, String>, String> {
    let mut out = BTreeMap::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let (name, reason) = line.split_once(char::is_whitespace).unwrap_or((line, ""));
        if reason.trim().is_empty() {
            return Err(format!(
                "expected-failures.txt:{}: `{name}` has no reason",
                i + 1
            ));
        }
        out.insert(name.to_string(), reason.trim().to_string());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_names_and_reasons_and_rejects_bare_names() {
        let m = parse("# comment\nstencil_ops  stencil test not implemented\n\n").unwrap();
        assert_eq!(m["stencil_ops"], "stencil test not implemented");
        assert!(parse("stencil_ops\n").is_err());
    }
}
