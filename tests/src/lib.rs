//! Helpers for the system tests: where the repository and its binaries are,
//! the edges a dataflow declares, and running one with `dora run`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("tests/ is in the repo").to_path_buf()
}

/// A release binary of the workspace (built by `cargo build --release --workspace`).
pub fn binary(name: &str) -> PathBuf {
    let p = repo_root().join("target/release").join(name);
    assert!(p.exists(), "{} missing: run `scripts/test` (it builds the workspace first)", p.display());
    p
}

/// `(target node, input id, source node, source output)` for every input.
pub fn edges(dataflow: &serde_yaml::Value) -> Vec<(String, String, String, String)> {
    let mut out = Vec::new();
    for node in dataflow["nodes"].as_sequence().into_iter().flatten() {
        let id = node["id"].as_str().unwrap_or_default().to_string();
        let inputs = node["inputs"].as_mapping().cloned().unwrap_or_default();
        for (input, spec) in inputs {
            let source = spec.as_str().or_else(|| spec["source"].as_str()).unwrap_or_default();
            if source.starts_with("dora/") {
                continue; // timers are not edges between components
            }
            let (src_node, src_out) = source.rsplit_once('/').unwrap_or((source, ""));
            out.push((id.clone(), input.as_str().unwrap_or_default().to_string(), src_node.into(), src_out.into()));
        }
    }
    out
}

pub struct DataflowRun {
    pub output: String,
    pub success: bool,
    /// `EYERAC_SUMMARY` of each node that printed one, by node id.
    pub summaries: BTreeMap<String, serde_json::Value>,
}

/// Runs `dataflow` (a path relative to the repo root) without its `build:`
/// steps — the test command builds first — for `duration`, with extra `env`.
pub fn run_dataflow(dataflow: &str, duration: Duration, env: &[(&str, &str)]) -> DataflowRun {
    let root = repo_root();
    let text = std::fs::read_to_string(root.join(dataflow)).unwrap_or_else(|e| panic!("{dataflow}: {e}"));
    let mut yaml: serde_yaml::Value = serde_yaml::from_str(&text).expect("dataflow YAML");
    for node in yaml["nodes"].as_sequence_mut().into_iter().flatten() {
        if let Some(m) = node.as_mapping_mut() {
            m.remove("build");
        }
    }
    // Next to the original, so relative paths and types/ resolve the same.
    let original = root.join(dataflow);
    let name = original.file_name().expect("a file").to_string_lossy().to_string();
    let copy = original.with_file_name(format!(".test-{}-{name}", std::process::id()));
    std::fs::write(&copy, serde_yaml::to_string(&yaml).unwrap()).unwrap();
    let mut cmd = Command::new("dora");
    cmd.current_dir(&root)
        .arg("run")
        .arg(&copy)
        .arg("--stop-after")
        .arg(format!("{}s", duration.as_secs()))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    for (k, v) in env {
        cmd.env(k, v);
    }
    let child = cmd.spawn().expect("`dora` on PATH (scripts/setup puts it there)");
    let pid = child.id();
    let deadline = duration + Duration::from_secs(60);
    let watchdog = std::thread::spawn(move || {
        let start = Instant::now();
        while start.elapsed() < deadline {
            std::thread::sleep(Duration::from_millis(200));
            if !Path::new(&format!("/proc/{pid}")).exists() {
                return;
            }
        }
        let _ = Command::new("kill").arg("-9").arg(pid.to_string()).status();
    });
    let out = child.wait_with_output().expect("dora run");
    let _ = watchdog.join();
    let _ = std::fs::remove_file(&copy);
    let output = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    let mut summaries = BTreeMap::new();
    for line in output.lines() {
        if let Some(v) = eyerac::telemetry::parse_summary(line)
            && let Some(node) = v["node"].as_str()
        {
            summaries.insert(node.to_string(), v.clone());
        }
    }
    DataflowRun { output, success: out.status.success(), summaries }
}
