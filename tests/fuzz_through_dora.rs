//! Mutated messages through a running dataflow (`eyerac-eval fuzz`,
//! tests/dataflows/fuzz.yml): one peer sends 300 per output (every tenth
//! valid) to every typed input of the gaze cursor and matcher operators,
//! the localizer, the OpenArm adapter and the reference arm. No node may
//! fail or panic; each stays up to print its summary, has taken the inputs
//! and counted what it dropped.

use std::process::Command;

use eyerac_system_tests::{binary, repo_root};

#[test]
fn mutated_messages_on_every_input_crash_no_node_and_each_drop_is_counted() {
    for bin in ["eyerac-eval", "eyerac-test-fuzz-peer", "eyerac-localizer", "eyerac-openarm-adapter", "eyerac-robot-sim"] {
        binary(bin);
    }
    let out = std::env::temp_dir().join(format!("eyerac-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    let o = Command::new(binary("eyerac-eval")).current_dir(repo_root()).args(["fuzz", "--messages", "300", "--out"]).arg(&out).output().unwrap();
    let text = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    let log = std::fs::read_to_string(out.join("fuzz.log")).unwrap_or_default();
    assert!(o.status.success(), "eyerac-eval fuzz failed:\n{text}\n{log}");
    let s: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["messages"], 13 * 300, "13 outputs, 300 each: {s}");
    assert_eq!((s["panics"].as_u64(), s["dora_run_succeeded"].as_bool(), s["passed"].as_bool()), (Some(0), Some(true), Some(true)), "{s}");
    let consumers = s["consumers"].as_array().unwrap();
    assert_eq!(consumers.len(), 5, "{s}");
    for c in consumers {
        assert_eq!(c["up_at_the_end"], true, "{c}");
        assert!(c["dropped_total"].as_u64().unwrap() > 0, "{c}");
        for (input, n) in c["received"].as_object().unwrap() {
            if input != "tick" {
                assert!(n.as_u64().unwrap() >= 100, "{} took {n} {input}: {c}", c["node"]);
            }
        }
    }
    eprintln!("{text}");
    std::fs::remove_dir_all(&out).unwrap();
}
