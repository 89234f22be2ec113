//! Every dataflow in the repository declares its decision edges lossless:
//! an input carrying one of `eyerac::schema::DECISION_URNS` (a selection,
//! match, goal, status, cancel or cue) has `queue_policy: backpressure`.
//! dora 1.1 sends other edges over direct zenoh, which drops messages when
//! the machine is loaded (seen: a recording's camera_info lost 1 run in 3
//! on a 2-core machine); a lost cancel or goal status is not acceptable.

use std::collections::BTreeMap;
use std::path::PathBuf;

use eyerac::schema::DECISION_URNS;
use eyerac_system_tests::repo_root;

fn dataflows() -> Vec<PathBuf> {
    let root = repo_root();
    let mut files = Vec::new();
    for dir in [root.clone(), root.join("tests/dataflows")] {
        for e in std::fs::read_dir(&dir).unwrap().flatten() {
            let name = e.file_name().to_string_lossy().to_string();
            let top = dir == root && name.starts_with("dataflow") && name.ends_with(".yml");
            // Test copies (`.test-*`) are written and removed by running tests.
            let test = dir != root && name.ends_with(".yml") && !name.starts_with('.');
            if top || test {
                files.push(e.path());
            }
        }
    }
    files.sort();
    files
}

/// Output type of every `node/output` and `node/operator/output`.
fn output_types(yaml: &serde_yaml::Value) -> BTreeMap<String, String> {
    let mut out = BTreeMap::new();
    let mut add = |prefix: &str, types: &serde_yaml::Value| {
        for (k, v) in types.as_mapping().cloned().unwrap_or_default() {
            out.insert(format!("{prefix}/{}", k.as_str().unwrap_or_default()), v.as_str().unwrap_or_default().to_string());
        }
    };
    for node in yaml["nodes"].as_sequence().into_iter().flatten() {
        let id = node["id"].as_str().unwrap_or_default();
        add(id, &node["output_types"]);
        for op in node["operators"].as_sequence().into_iter().flatten() {
            add(&format!("{id}/{}", op["id"].as_str().unwrap_or_default()), &op["output_types"]);
        }
    }
    out
}

/// `(consumer/input, source, type, queue_policy)` of every input.
fn inputs(file: &PathBuf) -> Vec<(String, String, String, Option<String>)> {
    let yaml: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(file).unwrap()).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    let types = output_types(&yaml);
    eyerac_system_tests::inputs(&yaml)
        .into_iter()
        .map(|(consumer, input, source, spec)| {
            let ty = types.get(&source).cloned().unwrap_or_default();
            (format!("{consumer}/{input}"), source, ty, spec["queue_policy"].as_str().map(str::to_string))
        })
        .collect()
}

#[test]
fn every_decision_edge_in_every_dataflow_is_lossless() {
    let files = dataflows();
    assert!(files.len() >= 10, "found only {files:?}");
    let mut wrong = Vec::new();
    let mut decision_edges = 0;
    for file in &files {
        for (input, source, ty, policy) in inputs(file) {
            if DECISION_URNS.contains(&ty.as_str()) {
                decision_edges += 1;
                if policy.as_deref() != Some("backpressure") {
                    wrong.push(format!("{}: {input} ← {source} ({ty}): queue_policy {policy:?}", file.file_name().unwrap().to_string_lossy()));
                }
            }
        }
    }
    // The embedded default alone has more than twenty: the check saw them.
    assert!(decision_edges > 40, "only {decision_edges} decision edges found: types not resolved?");
    assert!(wrong.is_empty(), "decision edges that may drop messages (declare `queue_policy: backpressure`):\n{}", wrong.join("\n"));
}

/// Every node of the shipped dataflows comes back alone when it crashes
/// (`restart_policy: on-failure`); a node that cannot work (a missing
/// model, a bad setting) stays up and says why instead of crash-looping.
/// Operator runtime nodes are the exception dora 1.1 makes (it refuses
/// the field there): a dead gaze cursor halts the arm by the dead-man
/// rule, a dead matcher ends its selection by the answer timeout, and
/// `dora node restart` brings either back (docs/hot-swap.md).
#[test]
fn every_node_of_the_shipped_dataflows_restarts_on_failure() {
    // Not the benchmarks: a restart there would hide in the figures.
    let shipped = |f: &PathBuf| f.parent() == Some(repo_root().as_path()) && !f.to_string_lossy().contains(".bench-");
    for file in dataflows().into_iter().filter(shipped) {
        let yaml: serde_yaml::Value = serde_yaml::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
        for node in yaml["nodes"].as_sequence().into_iter().flatten() {
            let expected = if node.get("operators").is_some() { None } else { Some("on-failure") };
            assert_eq!(node["restart_policy"].as_str(), expected, "{}: node {:?}", file.display(), node["id"]);
        }
    }
}
