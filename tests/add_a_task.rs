//! The path to add a task (docs/adding-a-task.md), end to end under dora:
//! the hand-over task (a catalog entry) on the hand-over scenario, its
//! example task operator on the goal path between the localizer and the
//! reference arm.

use std::time::Duration;

use eyerac_system_tests::{repo_root, run_dataflow};

fn xyz(s: &str) -> Vec<f64> {
    s.split(',').map(|v| v.parse().unwrap()).collect()
}

#[test]
fn the_added_task_gets_its_own_plan_and_every_other_task_passes_unchanged() {
    for bin in ["eyerac-test-hand-over-driver", "eyerac-localizer", "eyerac-robot-sim", "eyerac-robot-camera-sim"] {
        eyerac_system_tests::binary(bin);
    }
    let run = run_dataflow("tests/dataflows/hand-over.yml", Duration::from_secs(14), &[]);
    assert!(run.success, "dora run failed:\n{}", run.output);
    let root = repo_root();
    let s = eyerac_sim::scene::scenario::Scenario::load(&root.join("scenarios/hand-over.yml"), &root).unwrap();
    let truth = s.robot_truth(0, 0.0);
    let book = truth.objects.iter().find(|o| o.id == "book-1").unwrap().position;
    // "<goal id> <task> x,y,z qx,qy,qz,qw <secondary x,y,z | ->"
    let goals: Vec<Vec<&str>> = run.tagged("HANDOVER_DRIVER_GOAL ").iter().map(|l| l.split_whitespace().collect()).collect();
    assert_eq!(goals.len(), 2, "one goal per look:\n{}", run.output);
    let (hand_over, pick) = (&goals[0], &goals[1]);
    assert_eq!((hand_over[0], hand_over[1]), ("selection-1", "hand-over"));
    // Grasped from above at the top of the book (standing on the table: top = 2 × centre height).
    let t = xyz(hand_over[2]);
    assert!((t[0] - book[0]).hypot(t[1] - book[1]) < 0.03, "grasp {t:?} vs book {book:?}");
    assert!((t[2] - 2.0 * book[2]).abs() < 0.03, "grasp height {:.3} vs the book's top {:.3}", t[2], 2.0 * book[2]);
    assert_eq!(xyz(hand_over[3]), [1.0, 0.0, 0.0, 0.0], "top-down grasp");
    assert_eq!(xyz(hand_over[4]), [0.30, 0.25, 0.30], "then to the hand-over pose from the dataflow's settings");
    // Another task: exactly what the localizer sent.
    assert_eq!((pick[0], pick[1], pick[4]), ("selection-2", "pick", "-"));
    let sent = *run.tagged("localizer: goal selection-2 pick at [").first().expect("the localizer's pick goal");
    assert_eq!(xyz(pick[2]), xyz(&sent.split(']').next().unwrap().replace(' ', "")), "passed unchanged");
    // The arm's reports came back through the task operator and the localizer.
    let statuses: Vec<&str> = run.tagged("HANDOVER_DRIVER_STATUS ").iter().map(|l| l.trim()).collect();
    for id in ["selection-1", "selection-2"] {
        assert!(statuses.iter().any(|s| s.starts_with(&format!("{id} succeeded"))), "{id}: {statuses:?}");
    }
    let op = &run.summaries["hand-over"];
    assert_eq!((op["events"]["planned"].as_u64(), op["sent"]["goal"].as_u64()), (Some(1), Some(2)), "{op}");
    assert_eq!(op["dropped"], serde_json::json!({}), "{op}");
}
