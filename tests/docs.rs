//! The docs cannot go stale silently: every repository path, `eyerac-*`
//! program or crate and every setting (`GAZE_DWELL_S`, …) that README.md,
//! ARCHITECTURE.md, TESTING.md, docs/, models/ and the packages' READMEs
//! name in backticks exists: the path in the repository, the program
//! built, the setting read somewhere in the code, a dataflow or a script.
//! And each package a shipped dataflow runs has a README whose tables name
//! every input, output and setting the dataflows give it.
//! No doc cites a tracker's issue number: its readers have no such tracker.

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
    for dir in ["nodes", "operators"] {
        let mut more: Vec<String> =
            std::fs::read_dir(root.join(dir)).unwrap().filter_map(|e| Some(format!("{dir}/{}/README.md", e.ok()?.file_name().into_string().ok()?))).filter(|f| root.join(f).exists()).collect();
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

/// Where `text` names a tracker's issue ("issue 25", "issues 24, 29",
/// "issue #5"): a reader of the docs has no such tracker.
fn issue_references(text: &str) -> Vec<String> {
    let lower = text.to_lowercase();
    let mut found = Vec::new();
    for (at, _) in lower.match_indices("issue") {
        let rest = lower[at + "issue".len()..].trim_start_matches('s').trim_start_matches([' ', '#']);
        if rest.starts_with(|c: char| c.is_ascii_digit()) && !lower[..at].ends_with(|c: char| c.is_alphanumeric()) {
            found.push(lower[at..].chars().take(12).collect());
        }
    }
    found
}

#[test]
fn no_doc_refers_to_an_issue_number() {
    assert_eq!(issue_references("as issue 24 asks; issues 25, 29 and Issue #5"), ["issue 24 ask", "issues 25, 2", "issue #5"]);
    assert!(issue_references("an issue in the tissue, issue-free, 2 issues").is_empty());
    let cited: Vec<String> = docs(&repo_root()).into_iter().flat_map(|(file, text)| issue_references(&text).into_iter().map(move |r| format!("{file}: {r}…"))).collect();
    assert!(cited.is_empty(), "the docs cite issue numbers (say what the work is instead):\n{}", cited.join("\n"));
}

/// The package folder of a dataflow node or operator of this repository
/// (`target/release/eyerac-localizer` → `nodes/localizer`,
/// `target/release/eyerac_matcher` → `operators/matcher`), if it is one.
fn package_of(root: &Path, program: &str) -> Option<String> {
    let name = program.rsplit('/').next()?;
    if let Some(node) = name.strip_prefix("eyerac-") {
        return Some(format!("nodes/{node}")).filter(|d| root.join(d).is_dir());
    }
    if let Some(op) = name.strip_prefix("eyerac_") {
        return Some(format!("operators/{}", op.replace('_', "-"))).filter(|d| root.join(d).is_dir());
    }
    program.strip_prefix("nodes/").map(|p| format!("nodes/{}", p.split('/').next().unwrap_or(p)))
}

#[test]
fn every_package_a_shipped_dataflow_runs_documents_its_inputs_outputs_and_settings() {
    let root = repo_root();
    let mut missing = Vec::new();
    for file in ["dataflow.yml", "dataflow.embedded.yml"] {
        let yaml: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(root.join(file)).unwrap()).unwrap();
        for node in yaml["nodes"].as_sequence().unwrap() {
            let ops = node["operators"].as_sequence().cloned().unwrap_or_else(|| vec![node.clone()]);
            for op in &ops {
                let program = op["path"].as_str().or(op["shared-library"].as_str()).unwrap_or_default();
                let Some(package) = package_of(&root, program) else { continue };
                let readme = std::fs::read_to_string(root.join(&package).join("README.md")).unwrap_or_default();
                if readme.is_empty() {
                    missing.push(format!("{file}: {package}/README.md is missing"));
                    continue;
                }
                let named: Vec<&str> = spans(&readme);
                let ids = op["inputs"].as_mapping().into_iter().flatten().filter_map(|(k, _)| k.as_str());
                let outputs = op["outputs"].as_sequence().into_iter().flatten().filter_map(|o| o.as_str());
                let env = [&node["env"], &op["env"]].into_iter().filter_map(|e| e.as_mapping()).flatten().filter_map(|(k, _)| k.as_str()).collect::<Vec<_>>();
                for id in ids.chain(outputs).chain(env) {
                    if !named.contains(&id) {
                        missing.push(format!("{file}: {package}/README.md does not name `{id}`"));
                    }
                }
            }
        }
    }
    missing.dedup();
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}

/// Each package and the settings its library declares (the node's
/// `main.rs` / the operator's `lib.rs` reads exactly these).
fn declared_settings() -> Vec<(&'static str, Vec<eyerac::settings::Declared>)> {
    vec![
        ("operators/gaze-cursor", eyerac::gaze_cursor::component::CursorComponent::settings()),
        ("operators/matcher", eyerac::matcher::service::MatcherService::settings()),
        ("operators/yolo", eyerac::detector::component::DetectorComponent::settings()),
        ("operators/hand-over", eyerac::hand_over::HandOver::settings()),
        ("nodes/localizer", eyerac::localizer::service::LocalizerService::settings()),
        ("nodes/pupil-source", eyerac::pupil::source::SourceConfig::settings()),
        ("nodes/openarm-adapter", eyerac::robot::openarm::OpenArmConfig::settings()),
        ("nodes/feedback", eyerac::feedback::Feedback::settings()),
        ("nodes/realsense-source", eyerac::realsense::SourceMode::settings()),
        ("nodes/monitor", eyerac::monitor::ReportPaths::settings()),
        ("nodes/robot-camera-sim", eyerac_sim::scene::robot_camera::RobotCameraSettings::settings()),
        ("nodes/pupil-capture-sim", eyerac_sim::capture_node::CaptureSettings::settings()),
    ]
}

const TABLE_START: &str =
    "<!-- settings: the table below is generated from the settings the code declares; `EYERAC_BLESS=1 cargo test --release --locked -p eyerac-system-tests --test docs` rewrites it -->\n";
const TABLE_END: &str = "<!-- /settings -->";

/// The one list of a package's settings is the one its code reads: each
/// production package's README holds the table generated from its
/// declarations, word for word (`EYERAC_BLESS=1` rewrites the tables).
#[test]
fn each_package_readme_holds_the_settings_table_its_code_declares() {
    let root = repo_root();
    let bless = std::env::var_os("EYERAC_BLESS").is_some();
    let mut stale = Vec::new();
    for (package, declared) in declared_settings() {
        assert!(!declared.is_empty(), "{package} declares no settings");
        let mut names: Vec<&str> = declared.iter().map(|s| s.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), declared.len(), "{package}: a setting declared twice");
        let mut flags: Vec<String> = declared.iter().map(|s| eyerac_node::args::flag_of(s.name)).collect();
        flags.sort();
        flags.dedup();
        assert_eq!(flags.len(), declared.len(), "{package}: two settings make the same flag");
        for s in &declared {
            assert!(!s.doc.trim().is_empty(), "{package}: {} has no doc", s.name);
        }
        let path = root.join(package).join("README.md");
        let readme = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let block = format!("{TABLE_START}\n{}{TABLE_END}", eyerac::settings::markdown_table(&declared));
        let (Some(start), Some(end)) = (readme.find(TABLE_START), readme.find(TABLE_END)) else {
            stale.push(format!("{package}/README.md has no generated settings table (its markers)"));
            continue;
        };
        let current = &readme[start..end + TABLE_END.len()];
        if current != block {
            if bless {
                std::fs::write(&path, readme.replacen(current, &block, 1)).unwrap();
            } else {
                stale.push(format!("{package}/README.md: its settings table is not the one its code declares; expected:\n{block}"));
            }
        }
    }
    assert!(stale.is_empty(), "{}", stale.join("\n\n"));
}

/// A node's `--help` lists every setting it reads, each as a flag and a
/// variable.
#[test]
fn each_nodes_help_lists_its_settings() {
    for (package, declared) in declared_settings() {
        let Some(node) = package.strip_prefix("nodes/") else { continue };
        let out = std::process::Command::new(eyerac_system_tests::binary(&format!("eyerac-{node}"))).arg("--help").output().unwrap();
        let help = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{node} --help: {}", String::from_utf8_lossy(&out.stderr));
        for s in &declared {
            let flag = format!("--{}", eyerac_node::args::flag_of(s.name));
            assert!(help.contains(s.name) && help.contains(&flag), "{node} --help does not list {} ({flag}):\n{help}", s.name);
        }
    }
}
