//! The docs cannot go stale silently: every repository path, `eyerac-*`
//! program or crate and every setting (`GAZE_DWELL_S`, …) that README.md,
//! ARCHITECTURE.md, TESTING.md, docs/ and models/ name in backticks exists:
//! the path in the repository, the program built, the setting read
//! somewhere in the code, a dataflow or a script.

use std::path::Path;

use eyerac_system_tests::repo_root;

/// The text of each backticked span of `text`.
fn spans(text: &str) -> Vec<&str> {
    text.split('`').skip(1).step_by(2).collect()
}

fn docs(root: &Path) -> Vec<(String, String)> {
    let mut files = vec!["README.md".to_string(), "ARCHITECTURE.md".into(), "TESTING.md".into()];
    for dir in ["docs", "models", "models/checkpoints"] {
        let mut more: Vec<String> =
            std::fs::read_dir(root.join(dir)).unwrap().filter_map(|e| e.ok()?.file_name().into_string().ok()).filter(|n| n.ends_with(".md")).map(|n| format!("{dir}/{n}")).collect();
        more.sort();
        files.extend(more);
    }
    files.into_iter().map(|f| (std::fs::read_to_string(root.join(&f)).unwrap_or_else(|e| panic!("{f}: {e}")), f)).map(|(t, f)| (f, t)).collect()
}

/// Every file of the code, dataflows and scripts, concatenated: where a
/// setting must be read.
fn code(root: &Path) -> String {
    let out = std::process::Command::new("git").current_dir(root).args(["ls-files", "*.rs", "*.yml", "*.py", "scripts/*", ".ci/*"]).output().expect("git runs");
    String::from_utf8(out.stdout).unwrap().lines().filter_map(|f| std::fs::read_to_string(root.join(f)).ok()).collect::<Vec<_>>().join("\n")
}

const TOP: [&str; 15] = ["crates/", "nodes/", "operators/", "tools/", "tests/", "scripts/", "config/", "scenes/", "scenarios/", "assets/", "docs/", "types/", "models/", "reports/", "dataflow"];

fn is_setting(w: &str) -> bool {
    let name = w.split('=').next().unwrap_or(w);
    name.len() > 3 && name.contains('_') && name.starts_with(|c: char| c.is_ascii_uppercase()) && name.chars().all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_')
}

#[test]
fn every_path_program_and_setting_the_docs_name_exists() {
    let root = repo_root();
    let code = code(&root);
    let mut stale = Vec::new();
    for (file, text) in docs(&root) {
        for span in spans(&text) {
            let word = span.split_whitespace().next().unwrap_or("").trim_end_matches(['.', ',', ':', ';', ')']);
            if TOP.iter().any(|t| word.starts_with(t)) {
                let path = word.split([':', '#']).next().unwrap();
                if !path.contains(['*', '<', '>', '{', '$']) && !root.join(path).exists() {
                    stale.push(format!("{file}: path {path}"));
                }
            } else if word.starts_with("eyerac-") && word.chars().all(|c| c.is_ascii_lowercase() || c == '-') {
                let built = root.join("target/release").join(word).exists();
                // An operator: the shared library its package builds.
                let operator = root.join("target/release").join(format!("lib{}.so", word.replace('-', "_"))).exists();
                let krate = root.join("crates").join(word).exists();
                if !built && !operator && !krate {
                    stale.push(format!("{file}: program or crate {word}"));
                }
            } else if is_setting(span) {
                let name = span.split('=').next().unwrap();
                if !code.contains(name) {
                    stale.push(format!("{file}: setting {name}"));
                }
            }
        }
    }
    assert!(stale.is_empty(), "the docs name what does not exist:\n{}", stale.join("\n"));
}
