//! The module ladders written at the top of the host's crates (host/src/lib.rs, host/src/main.rs,
//! host/engine/src/lib.rs, host/stats/src/lib.rs, host/fmi-api/src/lib.rs) hold: no module uses
//! one on its own rung or below it. The ladder is read from the crate root's doc comment — the
//! paragraph that starts "Modules form a ladder": its intra-doc links [`name`] in order, a `→`
//! between two of them starting a lower rung, `·` keeping them on one — and every module the
//! root declares must be on it exactly once. A use is `crate::name` or `crate::{name, ..}`
//! anywhere in a module's files (comments apart), and `super::name` in a file directly below
//! `src/`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Module name → rung (0 at the top: used by everything below).
type Ladder = BTreeMap<String, usize>;

/// The ladder of a crate root's doc comment.
fn written_ladder(root: &str) -> Result<Ladder, String> {
    let doc: Vec<&str> = root
        .lines()
        .take_while(|l| l.starts_with("//!") || l.trim().is_empty())
        .map(|l| l.trim_start_matches("//!").trim())
        .collect();
    let start = doc
        .iter()
        .position(|l| l.starts_with("Modules form a ladder"))
        .ok_or("no paragraph \"Modules form a ladder\" in the crate root's doc comment")?;
    let paragraph = doc[start..]
        .iter()
        .take_while(|l| !l.is_empty())
        .copied()
        .collect::<Vec<_>>()
        .join(" ");
    let mut ladder = Ladder::new();
    let mut rung = 0;
    let mut rest = paragraph.as_str();
    let mut seen_link = false;
    while let Some(open) = rest.find("[`") {
        if seen_link && rest[..open].contains('→') {
            rung += 1;
        }
        let after = &rest[open + 2..];
        let close = after.find("`]").ok_or("unclosed [`...`] link")?;
        let name = &after[..close];
        if ladder.insert(name.to_string(), rung).is_some() {
            return Err(format!("`{name}` is on the ladder twice"));
        }
        seen_link = true;
        rest = &after[close + 2..];
    }
    Ok(ladder)
}

/// The modules a crate root declares (`mod name;`, `pub mod name;`, `pub use other as name;`),
/// test modules apart.
fn declared_modules(root: &str) -> Vec<String> {
    let mut modules = Vec::new();
    let mut cfg_test = false;
    for line in root.lines().map(str::trim) {
        if line == "#[cfg(test)]" {
            cfg_test = true;
            continue;
        }
        let declared = line
            .strip_prefix("pub mod ")
            .or_else(|| line.strip_prefix("pub(crate) mod "))
            .or_else(|| line.strip_prefix("mod "))
            .and_then(|l| l.strip_suffix(';'))
            .or_else(|| {
                line.strip_prefix("pub use ")
                    .and_then(|l| l.strip_suffix(';'))
                    .and_then(|l| l.split_once(" as "))
                    .map(|(_, name)| name)
            });
        if let Some(name) = declared
            && !cfg_test
        {
            modules.push(name.trim().to_string());
        }
        cfg_test = false;
    }
    modules
}

/// `text` without `//` comments (to the end of the line).
fn without_comments(text: &str) -> String {
    text.lines()
        .map(|l| l.find("//").map_or(l, |at| &l[..at]))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The first path segments after `prefix` (`prefix::name` or `prefix::{a, b::c}`).
fn used_after(code: &str, prefix: &str) -> Vec<String> {
    let mut used = Vec::new();
    let pattern = format!("{prefix}::");
    let mut rest = code;
    while let Some(at) = rest.find(&pattern) {
        // A longer path ending in the prefix (e.g. `self::super::`) is not a root path.
        let before = rest[..at].chars().next_back();
        rest = &rest[at + pattern.len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == ':') {
            continue;
        }
        if let Some(group) = rest.strip_prefix('{') {
            let mut depth = 1;
            let mut item_start = true;
            let mut name = String::new();
            for c in group.chars() {
                match c {
                    '{' => depth += 1,
                    '}' => depth -= 1,
                    ',' if depth == 1 => item_start = true,
                    c if depth == 1 && item_start && (c.is_alphanumeric() || c == '_') => {
                        name.push(c)
                    }
                    _ if depth == 1 && !name.is_empty() => {
                        used.push(std::mem::take(&mut name));
                        item_start = false;
                    }
                    _ => {}
                }
                if depth == 0 {
                    break;
                }
            }
            if !name.is_empty() {
                used.push(name);
            }
        } else {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            used.push(name);
        }
    }
    used
}

/// Every `.rs` file of module `name` below `src`: `name.rs` and what is under `name/`.
fn module_files(src: &Path, name: &str) -> Vec<PathBuf> {
    fn walk(dir: &Path, files: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for entry in entries.map(|e| e.unwrap().path()) {
            if entry.is_dir() {
                walk(&entry, files);
            } else if entry.extension().is_some_and(|e| e == "rs") {
                files.push(entry);
            }
        }
    }
    let mut files = Vec::new();
    let file = src.join(format!("{name}.rs"));
    if file.is_file() {
        files.push(file);
    }
    walk(&src.join(name), &mut files);
    files.sort();
    files
}

/// Uses against the ladder: one line per module that uses one not above it.
fn violations(ladder: &Ladder, sources: &[(String, String, bool)]) -> Vec<String> {
    let mut found = Vec::new();
    for (module, code, top_level_file) in sources {
        let code = without_comments(code);
        let mut used = used_after(&code, "crate");
        if *top_level_file {
            used.extend(used_after(&code, "super"));
        }
        let rung = ladder[module];
        for target in used {
            if target == *module {
                continue;
            }
            if let Some(&target_rung) = ladder.get(&target)
                && target_rung >= rung
            {
                found.push(format!(
                    "`{module}` (rung {rung}) uses `{target}` (rung {target_rung}), which is \
                     not above it"
                ));
            }
        }
    }
    found.sort();
    found.dedup();
    found
}

/// Checks the crate whose root is `root` (a lib.rs or main.rs) below `src`.
fn check_crate(src: &Path, root: &str) -> Vec<String> {
    let root_path = src.join(root);
    let root_text = std::fs::read_to_string(&root_path).unwrap();
    let ladder = match written_ladder(&root_text) {
        Ok(ladder) => ladder,
        Err(problem) => return vec![format!("{}: {problem}", root_path.display())],
    };
    let mut problems = Vec::new();
    let declared = declared_modules(&root_text);
    for name in &declared {
        if !ladder.contains_key(name) {
            problems.push(format!("module `{name}` is declared but not on the ladder"));
        }
    }
    for name in ladder.keys() {
        if !declared.contains(name) {
            problems.push(format!("`{name}` is on the ladder but not a module"));
        }
    }
    let mut sources = Vec::new();
    for name in &declared {
        for file in module_files(src, name) {
            let top_level = file.parent() == Some(src);
            let text = std::fs::read_to_string(&file).unwrap();
            sources.push((name.clone(), text, top_level));
        }
    }
    problems.extend(violations(&ladder, &sources));
    problems
        .into_iter()
        .map(|p| format!("{}: {p}", root_path.display()))
        .collect()
}

fn host() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn every_host_crate_keeps_its_written_module_ladder() {
    let mut problems = Vec::new();
    for (src, root) in [
        (host().join("src"), "lib.rs"),
        (host().join("src"), "main.rs"),
        (host().join("engine/src"), "lib.rs"),
        (host().join("stats/src"), "lib.rs"),
        (host().join("fmi-api/src"), "lib.rs"),
    ] {
        problems.extend(check_crate(&src, root));
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn a_module_using_one_on_its_rung_or_below_is_reported() {
    let ladder = written_ladder(
        "//! Modules form a ladder, each using only those above it: [`low`] (the base) · \
         [`side`] → [`mid`] → [`high`].\n\nmod low;\n",
    )
    .unwrap();
    assert_eq!(
        ladder.into_iter().collect::<Vec<_>>(),
        [
            ("high".to_string(), 2),
            ("low".to_string(), 0),
            ("mid".to_string(), 1),
            ("side".to_string(), 0)
        ]
    );
    let ladder =
        written_ladder("//! Modules form a ladder: [`low`] · [`side`] → [`mid`] → [`high`].\n")
            .unwrap();
    let sources = [
        // Upward and sideways uses, one in a group, one through `super` in a top-level file.
        (
            "low".to_string(),
            "use crate::{side::X, high};\n".to_string(),
            false,
        ),
        ("mid".to_string(), "use super::high::Y;\n".to_string(), true),
        // Downward uses, a use inside a comment and `super` below the top level are fine.
        (
            "high".to_string(),
            "use crate::mid::{self, Z};\n// crate::high\nfn f() { crate::low::g() }\n".to_string(),
            false,
        ),
        ("low".to_string(), "use super::high;\n".to_string(), false),
    ];
    assert_eq!(
        violations(&ladder, &sources),
        [
            "`low` (rung 0) uses `high` (rung 2), which is not above it",
            "`low` (rung 0) uses `side` (rung 0), which is not above it",
            "`mid` (rung 1) uses `high` (rung 2), which is not above it",
        ]
    );
}

#[test]
fn declared_modules_include_re_exported_crates_but_not_tests() {
    let root = "pub mod a;\nmod b;\npub(crate) mod c;\npub use other_crate as d;\n\
                #[cfg(test)]\nmod tests;\n";
    assert_eq!(declared_modules(root), ["a", "b", "c", "d"]);
}
