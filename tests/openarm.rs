//! Arm nodes under dora against a scripted localizer + gaze cursor
//! (tests/src/bin/arm_driver.rs): the OpenArm adapter driving dora-hub's
//! real OpenArm stack (IK → MuJoCo headless → FK, installed by
//! scripts/setup in .deps/arm), and the example arm node in Python. Each
//! must reach SU1's objects within 2 cm, refuse an out-of-reach one, stop
//! the hand on cancel and halt on a lost heartbeat.

use std::time::Duration;

#[test]
fn the_openarm_stack_reaches_su1s_objects_refuses_the_unreachable_and_stops_on_cancel() {
    eyerac_system_tests::binary("eyerac-test-arm-driver");
    eyerac_system_tests::binary("eyerac-openarm-adapter");
    let ik = eyerac_system_tests::repo_root().join(".deps/arm/bin/dora-openarm-ik");
    assert!(ik.exists(), "{} missing: run `. scripts/setup` (it installs the OpenArm stack)", ik.display());
    let run = eyerac_system_tests::run_dataflow("tests/dataflows/openarm.yml", Duration::from_secs(35), &[]);
    check_arm_run(&run);
}

#[test]
fn the_python_example_arm_keeps_the_same_contract() {
    eyerac_system_tests::binary("eyerac-test-arm-driver");
    let run = eyerac_system_tests::run_dataflow("tests/dataflows/python-arm.yml", Duration::from_secs(25), &[]);
    check_arm_run(&run);
}

/// What the arm driver's script must show of any arm.
fn check_arm_run(run: &eyerac_system_tests::DataflowRun) {
    let statuses = run.tagged("ARM_DRIVER_STATUS ");
    let reached = run.tagged("ARM_DRIVER_REACHED ");
    let report = || format!("statuses {statuses:#?}\nreached {reached:#?}\n{}", run.output.lines().filter(|l| l.contains("arm")).collect::<Vec<_>>().join("\n"));
    for goal in ["selection-1", "selection-2", "selection-3"] {
        assert!(statuses.iter().any(|s| s.starts_with(&format!("{goal} succeeded reached: hand"))), "{goal} not reached: {}", report());
        // The driver's own judgement: the arm's last state against the target.
        let err_cm: f64 = reached.iter().find(|r| r.starts_with(goal)).and_then(|r| r.split(' ').nth(1)?.parse().ok()).unwrap_or_else(|| panic!("{goal}: {}", report()));
        assert!(err_cm < 2.0, "{goal}: hand {err_cm} cm from the target: {}", report());
    }
    assert!(statuses.iter().any(|s| s.starts_with("selection-4 aborted target: unreachable")), "the book must be refused: {}", report());
    assert!(!statuses.iter().any(|s| s.starts_with("selection-4 accepted")), "{}", report());
    assert!(statuses.iter().any(|s| s.starts_with("selection-5 canceled cancelled: stop pictogram")), "{}", report());
    let still_ms: f64 = run.tagged("ARM_DRIVER_STILL selection-5 ").first().and_then(|s| s.trim().parse().ok()).unwrap_or_else(|| panic!("no still hand after the cancel: {}", report()));
    // The bar is 200 ms; the driver's view adds a 20 ms arm-state tick and transport.
    assert!(still_ms <= 300.0, "hand still {still_ms} ms after the cancel: {}", report());
    assert!(statuses.iter().any(|s| s.starts_with("selection-6 aborted halted: no heartbeat")), "{}", report());
    assert!(run.success, "{}", run.output);
}
