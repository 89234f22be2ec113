//! Test peer for the localizer and robot nodes under dora: plays the
//! matcher and the gaze cursor. It watches the simulated robot camera's
//! frames and, from the scenario's ground truth, sends match results for
//! SU1's robot view: drink on the cup, a 1-px box (must fail), fill-cup
//! bottle → cup (then cancels it), drink on the cup again past its
//! deadline (must be refused as expired). Each step waits for the previous goal
//! to end (a terminal status), as a user's next look would — a fixed
//! schedule raced the robot's execution time on a loaded machine. Prints
//! every goal (with its error against the truth) and every status it gets
//! back.

use std::path::Path;

use dora_node_api::dora_core::config::DataId;
use dora_node_api::{DoraNode, Event, MetadataParameters};
use eyerac::clock::host_now;
use eyerac::schema::{BoundingBox, FrameRef, GoalCancel, GoalStatus, Image, MatchMethod, MatchResult, Message, ObjectRole, TaskGoal};
use eyerac_sim::scene::scenario::Scenario;

fn main() -> eyre::Result<()> {
    let scenario = std::env::var("DRIVER_SCENARIO")?;
    let root = eyerac_sim::scene::scenario::repo_root_of(Path::new(&scenario));
    let s = Scenario::load(Path::new(&scenario), &root).map_err(|e| eyre::eyre!(e))?;
    let truth = s.render_robot(0, 0.0).map_err(|e| eyre::eyre!(e))?.truth;
    let object = |id: &str| truth.objects.iter().find(|o| o.id == id).expect("object in SU1");
    let bbox = |id: &str| {
        let o = object(id);
        let b = o.bbox.expect("visible");
        (BoundingBox { x: b[0] as f32, y: b[1] as f32, width: b[2] as f32, height: b[3] as f32, confidence: 0.9, label: o.class.clone() }, o.class_id)
    };
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let mut last_frame: Option<FrameRef> = None;
    // The step to send next, and whether the goal before it has ended.
    let mut step = 0;
    let mut previous_ended = true;
    let mut frames_seen = 0u32;
    // Match results sent, printed at the end: across two daemons dora may
    // lose a message under load, and the test must tell that from a decision.
    let mut sent_results = 0u32;
    let send = |node: &mut DoraNode, id: &str, array| node.send_output(DataId::from(id.to_string()), MetadataParameters::default(), array);
    let result = |sel: u64, task: &str, role: ObjectRole, b: (BoundingBox, u32), f: &FrameRef| MatchResult {
        selection_id: sel,
        task: task.into(),
        role,
        method: Some(MatchMethod::Comparative),
        object: Ok(b),
        good_matches: 20,
        inliers: 12,
        score: 12.0,
        robot_frame: f.clone(),
        deadline_host: eyerac::clock::host_now() + 15.0,
        // As an in-the-wild match: no homography, so no card placement.
        card: None,
        producer: "localizer-driver".into(),
    };
    while let Some(event) = events.recv() {
        // Not ended at Stop: inputs queued before it still come (dora
        // delivers Stop first), then the stream ends.
        let Event::Input { id, data, .. } = event else {
            continue;
        };
        let array = data.as_array();
        match id.as_str() {
            "color" => {
                last_frame = Some(Image::from_arrow(array.as_ref())?.frame);
                frames_seen += 1;
            }
            "goal" => {
                let g = TaskGoal::from_arrow(array.as_ref())?;
                let p = nalgebra::Vector3::new(g.target.position.x, g.target.position.y, g.target.position.z);
                let primary = if g.task == "fill-cup" { "bottle-1" } else { "cup-1" };
                let err = (p - nalgebra::Vector3::from(object(primary).position)).norm();
                let err2 = g.secondary_target.map(|t| (nalgebra::Vector3::new(t.position.x, t.position.y, t.position.z) - nalgebra::Vector3::from(object("cup-1").position)).norm());
                println!("LOCALIZER_DRIVER_GOAL {} {} {:.0} {:?} points {}", g.goal_id, g.task, err * 1e3, err2.map(|e| (e * 1e3).round()), g.points.width);
            }
            "goal_status" => {
                let st = GoalStatus::from_arrow(array.as_ref())?;
                println!("LOCALIZER_DRIVER_STATUS {} {} {}", st.goal_id, st.status.as_str(), st.message);
                if st.goal_id == format!("selection-{step}") && st.status.is_terminal() {
                    previous_ended = true;
                }
                if st.goal_id == "selection-3" && st.status == eyerac::schema::GoalState::Executing {
                    let c = GoalCancel { goal_id: st.goal_id.clone(), reason: "stop pictogram".into(), timestamp: host_now() };
                    send(&mut node, "cancel", c.to_arrow())?;
                }
            }
            "tick" => {
                // As a user's first look comes well after start: the first
                // second of frames lets every node (on every daemon) start
                // and the localizer get its camera model.
                let Some(f) = last_frame.as_ref().filter(|_| frames_seen >= 10) else { continue };
                if !previous_ended || step > 3 {
                    continue;
                }
                previous_ended = false;
                match step {
                    0 => send(&mut node, "match_result", result(1, "drink", ObjectRole::Primary, bbox("cup-1"), f).to_arrow())?,
                    1 => {
                        let (mut b, c) = bbox("bottle-1");
                        b.width = 1.0;
                        send(&mut node, "match_result", result(2, "pick", ObjectRole::Primary, (b, c), f).to_arrow())?
                    }
                    2 => {
                        send(&mut node, "match_result", result(3, "fill-cup", ObjectRole::Primary, bbox("bottle-1"), f).to_arrow())?;
                        send(&mut node, "match_result", result(3, "fill-cup", ObjectRole::Secondary, bbox("cup-1"), f).to_arrow())?;
                    }
                    3 => {
                        // The user was told this selection is over a second ago.
                        let late = MatchResult { deadline_host: host_now() - 1.0, ..result(4, "drink", ObjectRole::Primary, bbox("cup-1"), f) };
                        send(&mut node, "match_result", late.to_arrow())?
                    }
                    _ => {}
                }
                sent_results += if step == 2 { 2 } else { 1 };
                step += 1;
            }
            _ => {}
        }
    }
    println!("LOCALIZER_DRIVER_SENT {sent_results}");
    Ok(())
}
