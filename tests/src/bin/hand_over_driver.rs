//! Test peer for the example task operator (operators/hand-over) under
//! dora: plays the matcher and the gaze cursor on the hand-over scenario.
//! From the ground truth it sends a hand-over match on the book, then a
//! pick match on the bottle (each after the previous goal ended), and
//! prints every goal the arm gets and every status that comes back.

use std::path::Path;

use dora_node_api::DoraNode;
use eyerac::schema::{BoundingBox, FrameRef, GoalStatus, Image, MatchMethod, MatchResult, Message, ObjectRole, TaskGoal};
use eyerac::telemetry::Counters;
use eyerac_node::{next_input, send};
use eyerac_sim::scene::scenario::Scenario;

fn main() -> eyre::Result<()> {
    let scenario = std::env::var("DRIVER_SCENARIO")?;
    let root = eyerac_sim::scene::scenario::repo_root_of(Path::new(&scenario));
    let s = Scenario::load(Path::new(&scenario), &root).map_err(|e| eyre::eyre!(e))?;
    let truth = s.robot_truth(0, 0.0);
    let bbox = |id: &str| {
        let o = truth.objects.iter().find(|o| o.id == id).expect("object in the scenario");
        let b = o.bbox.expect("visible");
        (BoundingBox { x: b[0] as f32, y: b[1] as f32, width: b[2] as f32, height: b[3] as f32, confidence: 0.9, label: o.class.clone() }, o.class_id)
    };
    let steps = [("hand-over", "book-1"), ("pick", "bottle-1")];
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let (mut last_frame, mut frames_seen): (Option<FrameRef>, u32) = (None, 0);
    let (mut step, mut previous_ended) = (0usize, true);
    let mut counters = Counters::new("hand-over-driver");
    while let Some((id, array)) = next_input(&mut events, &mut counters) {
        match id.as_str() {
            "color" => {
                last_frame = Some(Image::from_arrow(array.as_ref())?.frame);
                frames_seen += 1;
            }
            "goal" => {
                let g = TaskGoal::from_arrow(array.as_ref())?;
                let (t, o) = (&g.target.position, &g.target.orientation);
                let second = g.secondary_target.map_or("-".to_string(), |p| format!("{:.3},{:.3},{:.3}", p.position.x, p.position.y, p.position.z));
                println!("HANDOVER_DRIVER_GOAL {} {} {:.3},{:.3},{:.3} {:.3},{:.3},{:.3},{:.3} {second}", g.goal_id, g.task, t.x, t.y, t.z, o.x, o.y, o.z, o.w);
            }
            "goal_status" => {
                let st = GoalStatus::from_arrow(array.as_ref())?;
                println!("HANDOVER_DRIVER_STATUS {} {} {}", st.goal_id, st.status.as_str(), st.message);
                if st.goal_id == format!("selection-{step}") && st.status.is_terminal() {
                    previous_ended = true;
                }
            }
            "tick" => {
                // A second of frames first: every node up, the localizer has its camera model.
                let Some(f) = last_frame.as_ref().filter(|_| frames_seen >= 10) else { continue };
                if !previous_ended || step >= steps.len() {
                    continue;
                }
                let (task, object) = steps[step];
                step += 1;
                previous_ended = false;
                let m = MatchResult {
                    selection_id: step as u64,
                    task: task.into(),
                    role: ObjectRole::Primary,
                    method: Some(MatchMethod::Comparative),
                    object: Ok(bbox(object)),
                    good_matches: 20,
                    inliers: 12,
                    score: 12.0,
                    robot_frame: f.clone(),
                    producer: "hand-over-driver".into(),
                    deadline_host: eyerac::clock::host_now() + 15.0,
                    ..MatchResult::default()
                };
                send(&mut node, &mut counters, "match_result", &m)?;
            }
            _ => {}
        }
    }
    println!("{}", counters.summary_line());
    Ok(())
}
