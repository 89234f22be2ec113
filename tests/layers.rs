//! The layers hold: no production package reaches a simulator or the
//! evaluation, through any chain of normal (non-dev) dependencies. The
//! picture reads top-down: tools, simulator nodes and tests → simulators
//! and evaluation (`eyerac-sim`, `eyerac-evaluation`) → production
//! libraries, nodes and operators (`eyerac`, `eyerac-node`, …).

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

use eyerac_system_tests::repo_root;

/// The simulation and evaluation layer.
const SIMULATION: [&str; 2] = ["eyerac-sim", "eyerac-evaluation"];

/// Workspace packages allowed above it: the simulators' nodes, the
/// evaluation's recorder, the tools and the system tests. Every other
/// workspace package is production, a new one included.
const ABOVE: [&str; 10] = [
    "eyerac-pupil-capture-sim",
    "eyerac-robot-camera-sim",
    "eyerac-robot-sim",
    "eyerac-eval-recorder",
    "eyerac-eval",
    "eyerac-scene",
    "eyerac-detect",
    "eyerac-match",
    "eyerac-localize",
    "eyerac-system-tests",
];

#[test]
fn no_production_package_depends_on_a_simulator_or_the_evaluation() {
    // This machine's packages only: the others (other platforms') are not downloaded.
    let rustc = String::from_utf8(Command::new("rustc").arg("-vV").output().expect("rustc runs").stdout).unwrap();
    let host = rustc.lines().find_map(|l| l.strip_prefix("host: ")).expect("rustc -vV names the host");
    let out = Command::new("cargo").current_dir(repo_root()).args(["metadata", "--format-version", "1", "--offline", "--locked", "--filter-platform", host]).output().expect("cargo runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let name_of: BTreeMap<&str, &str> = meta["packages"].as_array().unwrap().iter().map(|p| (p["id"].as_str().unwrap(), p["name"].as_str().unwrap())).collect();
    // Each package's normal dependencies (dev and build ones left out).
    let mut deps: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for node in meta["resolve"]["nodes"].as_array().unwrap() {
        let normal = node["deps"].as_array().unwrap().iter().filter(|d| d["dep_kinds"].as_array().unwrap().iter().any(|k| k["kind"].is_null()));
        deps.insert(node["id"].as_str().unwrap(), normal.map(|d| d["pkg"].as_str().unwrap()).collect());
    }
    let members: Vec<&str> = meta["workspace_members"].as_array().unwrap().iter().map(|m| m.as_str().unwrap()).collect();
    for name in SIMULATION.iter().chain(&ABOVE) {
        assert!(members.iter().any(|m| name_of[m] == *name), "{name} is no workspace package any more: update this test");
    }
    let mut production = 0;
    for member in members.iter().filter(|m| !SIMULATION.contains(&name_of[*m]) && !ABOVE.contains(&name_of[*m])) {
        production += 1;
        // Every package it reaches, with the chain that reaches it.
        let mut seen = BTreeSet::new();
        let mut stack = vec![(*member, vec![name_of[member]])];
        while let Some((id, chain)) = stack.pop() {
            if !seen.insert(id) {
                continue;
            }
            for dep in deps.get(id).into_iter().flatten() {
                let mut next = chain.clone();
                next.push(name_of[dep]);
                assert!(!SIMULATION.contains(&name_of[dep]), "a production package reaches the simulation layer: {}", next.join(" → "));
                stack.push((dep, next));
            }
        }
    }
    assert!(production >= 10, "{production} production packages: the classification is off");
}

/// Production sources (the library crates, the production nodes and the
/// operators; tests beside them left out) split at their seams: no file
/// over 400 lines, each a job a reader takes in at once.
#[test]
fn no_production_source_file_is_over_400_lines() {
    let root = repo_root();
    let simulators = ["pupil-capture-sim", "robot-camera-sim", "robot-sim", "eval-recorder"];
    let mut dirs = vec![root.join("crates/eyerac-schema/src"), root.join("crates/eyerac/src"), root.join("crates/eyerac-node/src"), root.join("crates/eyerac-operator/src")];
    for parent in ["nodes", "operators"] {
        for e in std::fs::read_dir(root.join(parent)).unwrap().flatten() {
            if e.path().is_dir() && !simulators.contains(&e.file_name().to_str().unwrap_or("")) {
                dirs.push(e.path().join("src"));
            }
        }
    }
    let mut long = Vec::new();
    while let Some(dir) = dirs.pop() {
        for e in std::fs::read_dir(&dir).into_iter().flatten().flatten() {
            let (path, name) = (e.path(), e.file_name().to_string_lossy().into_owned());
            if path.is_dir() {
                dirs.push(path);
            } else if name.ends_with(".rs") && name != "tests.rs" && !name.ends_with("_tests.rs") {
                let lines = std::fs::read_to_string(&path).unwrap().lines().count();
                if lines > 400 {
                    long.push(format!("{} ({lines} lines)", path.strip_prefix(&root).unwrap().display()));
                }
            }
        }
    }
    assert!(long.is_empty(), "split at its seams: {long:?}");
}

/// Every node's `main.rs` and every operator's `lib.rs` is a thin adapter
/// (its settings, its component, the runtime around it) over a library
/// that holds the logic and its tests: 60 lines at most.
#[test]
fn every_node_and_operator_is_a_thin_adapter_over_its_library() {
    let root = repo_root();
    let mut thick = Vec::new();
    let mut seen = 0;
    for (parent, file) in [("nodes", "src/main.rs"), ("operators", "src/lib.rs")] {
        for e in std::fs::read_dir(root.join(parent)).unwrap().flatten() {
            let path = e.path().join(file);
            let Ok(text) = std::fs::read_to_string(&path) else { continue };
            seen += 1;
            let lines = text.lines().count();
            if lines > 60 {
                thick.push(format!("{} ({lines} lines)", path.strip_prefix(&root).unwrap().display()));
            }
        }
    }
    assert!(seen >= 14, "{seen} adapters found: the layout changed");
    assert!(thick.is_empty(), "move the logic into its library: {thick:?}");
}

/// The schema is the bottom layer: it depends on arrow (and thiserror)
/// only, never on another workspace crate, so any node in any language's
/// dataflow can take it.
#[test]
fn the_schema_crate_depends_on_arrow_only() {
    let text = std::fs::read_to_string(repo_root().join("crates/eyerac-schema/Cargo.toml")).unwrap();
    let manifest: toml_like::Deps = toml_like::dependencies(&text);
    for dep in &manifest {
        assert!(dep.starts_with("arrow-") || dep == "thiserror", "eyerac-schema depends on {dep}");
    }
    assert!(manifest.iter().any(|d| d == "arrow-array"), "{manifest:?}");
}

/// The `[dependencies]` names of a Cargo manifest (no TOML parser in the
/// tests' dependencies; the manifest is ours and plain).
mod toml_like {
    pub type Deps = Vec<String>;
    pub fn dependencies(text: &str) -> Deps {
        let mut inside = false;
        let mut deps = Vec::new();
        for line in text.lines().map(str::trim) {
            if line.starts_with('[') {
                inside = line == "[dependencies]";
            } else if inside && !line.is_empty() && !line.starts_with('#') {
                deps.push(line.split(['.', '=', ' ']).next().unwrap_or("").to_string());
            }
        }
        deps
    }
}

/// The top-level modules of `src` and, for each, the others it names as
/// `crate::<module>` outside its tests.
fn module_imports(src: &std::path::Path) -> BTreeMap<String, BTreeSet<String>> {
    fn sources(p: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
        if p.is_dir() {
            for e in std::fs::read_dir(p).unwrap().flatten() {
                sources(&e.path(), out);
            }
        } else if p.extension().is_some_and(|x| x == "rs") {
            let name = p.file_name().unwrap().to_string_lossy();
            if name != "tests.rs" && !name.ends_with("_tests.rs") {
                out.push(p.to_path_buf());
            }
        }
    }
    let mut modules: BTreeMap<String, Vec<std::path::PathBuf>> = BTreeMap::new();
    for e in std::fs::read_dir(src).unwrap().flatten() {
        let name = e.file_name().to_string_lossy().trim_end_matches(".rs").to_string();
        if name != "lib" && name != "main" {
            let mut files = Vec::new();
            sources(&e.path(), &mut files);
            modules.insert(name, files);
        }
    }
    let mut imports = BTreeMap::new();
    for (name, files) in &modules {
        let mut named = BTreeSet::new();
        for f in files {
            let text = std::fs::read_to_string(f).unwrap();
            let code = text.split("#[cfg(test)]").next().unwrap_or("");
            for part in code.split("crate::").skip(1) {
                let m: String = part.chars().take_while(|c| c.is_ascii_lowercase() || *c == '_' || c.is_ascii_digit()).collect();
                if m != *name && modules.contains_key(&m) {
                    named.insert(m);
                }
            }
        }
        imports.insert(name.clone(), named);
    }
    imports
}

/// No two modules of a library import each other, directly or through
/// others: each crate's modules read top-down too.
#[test]
fn no_two_modules_of_a_library_import_each_other() {
    for krate in ["crates/eyerac/src", "crates/eyerac-sim/src", "crates/eyerac-evaluation/src"] {
        let imports = module_imports(&repo_root().join(krate));
        assert!(imports.len() >= 3, "{krate}: {imports:?}");
        // Depth-first: a module met again while still on the path closes a loop.
        fn visit<'a>(m: &'a str, imports: &'a BTreeMap<String, BTreeSet<String>>, path: &mut Vec<&'a str>, done: &mut BTreeSet<&'a str>) -> Option<Vec<&'a str>> {
            if let Some(i) = path.iter().position(|p| *p == m) {
                return Some(path[i..].iter().copied().chain([m]).collect());
            }
            if !done.insert(m) {
                return None;
            }
            path.push(m);
            for next in imports.get(m).into_iter().flatten() {
                if let Some(cycle) = visit(next, imports, path, done) {
                    return Some(cycle);
                }
            }
            path.pop();
            None
        }
        let mut done = BTreeSet::new();
        for m in imports.keys() {
            if let Some(cycle) = visit(m, &imports, &mut Vec::new(), &mut done) {
                panic!("{krate}: modules import each other: {}", cycle.join(" → "));
            }
        }
    }
}
