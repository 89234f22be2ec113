//! Test peer for an arm node under dora: plays the localizer and the gaze
//! cursor. From SU1's ground truth it sends, one after the other (each
//! after the previous goal ended): drink at the cup, pick at the bottle,
//! place at the fork (each must be reached), drink at the book (out of
//! the arm's reach: must be refused), pick at the bottle again, cancelled
//! 0.4 s into its motion, then drink at the cup whose heartbeat stops
//! after 0.5 s (must halt). Heartbeats every tick while a goal may run,
//! as the gaze cursor does.
//!
//! Prints what it sees, judged against the truth and the arm's own
//! reports: `ARM_DRIVER_STATUS <goal> <status> <message>`;
//! `ARM_DRIVER_REACHED <goal> <error cm>` (the last arm state's hand
//! against the goal's target, when the goal succeeded);
//! `ARM_DRIVER_STILL <goal> <ms>` (cancel message → the first arm state
//! that is not moving).

use std::path::Path;

use dora_node_api::dora_core::config::DataId;
use dora_node_api::{DoraNode, Event, MetadataParameters};
use eyerac::clock::host_now;
use eyerac::schema::{ArmState, GoalCancel, GoalState, GoalStatus, Heartbeat, Message, Pose, Quaternion, TaskGoal, Vector3};
use eyerac_sim::scene::scenario::Scenario;

/// (task, object, what must come of it)
const STEPS: [(&str, &str, &str); 6] =
    [("drink", "cup-1", "reach"), ("pick", "bottle-1", "reach"), ("place", "fork-1", "reach"), ("drink", "book-1", "refuse"), ("pick", "bottle-1", "cancel"), ("drink", "cup-1", "silence")];

fn main() -> eyre::Result<()> {
    let scenario = std::env::var("DRIVER_SCENARIO")?;
    let root = eyerac_sim::scene::scenario::repo_root_of(Path::new(&scenario));
    let s = Scenario::load(Path::new(&scenario), &root).map_err(|e| eyre::eyre!(e))?;
    let truth = s.render_robot(0, 0.0).map_err(|e| eyre::eyre!(e))?.truth;
    let centre = |id: &str| truth.objects.iter().find(|o| o.id == id).map(|o| o.position).ok_or_else(|| eyre::eyre!("{id} not in SU1"));
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let send = |node: &mut DoraNode, id: &str, array| node.send_output(DataId::from(id.to_string()), MetadataParameters::default(), array);
    let mut step = 0usize;
    // The goal now running (its id, target, start), if any.
    let mut current: Option<(String, [f64; 3], f64)> = None;
    let mut judge: Option<(String, [f64; 3], f64)> = None;
    let mut cancel_sent: Option<(String, f64)> = None;
    let mut cancel_at: Option<f64> = None;
    let mut hand_seen_at: Option<f64> = None;
    while let Some(event) = events.recv() {
        let Event::Input { id, data, .. } = event else { continue };
        let array = data.as_array();
        let now = host_now();
        match id.as_str() {
            "arm_state" => {
                let st = ArmState::from_arrow(array.as_ref())?;
                hand_seen_at.get_or_insert(now);
                if let Some((goal, sent)) = &cancel_sent
                    && !st.moving
                {
                    println!("ARM_DRIVER_STILL {goal} {:.0}", (now - sent) * 1e3);
                    cancel_sent = None;
                }
                // The first state after a success: where the hand ended.
                if let Some((goal, target, took_s)) = judge.take_if(|_| st.goal_id.is_empty()) {
                    let p = st.ee_pose.position;
                    let err = ((p.x - target[0]).powi(2) + (p.y - target[1]).powi(2) + (p.z - target[2]).powi(2)).sqrt();
                    println!("ARM_DRIVER_REACHED {goal} {:.2} after {took_s:.1} s", err * 100.0);
                }
            }
            "goal_status" => {
                let st = GoalStatus::from_arrow(array.as_ref())?;
                println!("ARM_DRIVER_STATUS {} {} {}", st.goal_id, st.status.as_str(), st.message);
                let Some((goal_id, target, started)) = current.clone() else { continue };
                if st.goal_id != goal_id {
                    continue;
                }
                if st.status == GoalState::Executing && STEPS[step - 1].2 == "cancel" {
                    // Into its motion, as a user's stop look comes.
                    cancel_at = Some(now + 0.4);
                }
                if st.status == GoalState::Succeeded {
                    judge = Some((goal_id.clone(), target, now - started));
                }
                if st.status.is_terminal() {
                    current = None;
                }
            }
            "tick" => {
                if let (Some(at), Some((goal_id, _, _))) = (cancel_at, &current)
                    && now >= at
                {
                    let c = GoalCancel { goal_id: goal_id.clone(), reason: "stop pictogram".into(), timestamp: now };
                    cancel_sent = Some((goal_id.clone(), c.timestamp));
                    cancel_at = None;
                    send(&mut node, "cancel", c.to_arrow())?;
                }
                if let Some((goal_id, _, started)) = &current {
                    // The gaze cursor beats while its goal may run; the
                    // last step's stops after 0.5 s (its stop path lost).
                    if !(STEPS[step - 1].2 == "silence" && now - started > 0.5) {
                        send(&mut node, "heartbeat", Heartbeat { goal_id: goal_id.clone(), timestamp: now }.to_arrow())?;
                    }
                    continue;
                }
                // The first goal once the arm has shown its hand for half a
                // second (MuJoCo and the IK start in seconds, longer on a
                // cold start); the next once the last one is judged (its hand still, or where it ended).
                if !hand_seen_at.is_some_and(|t| now - t > 0.5) || step >= STEPS.len() || cancel_sent.is_some() || judge.is_some() {
                    continue;
                }
                let (task, object, _) = STEPS[step];
                let c = centre(object)?;
                let goal_id = format!("selection-{}", step + 1);
                let g = TaskGoal {
                    goal_id: goal_id.clone(),
                    task: task.into(),
                    frame_id: "base".into(),
                    target: Pose { position: Vector3 { x: c[0], y: c[1], z: c[2] }, orientation: Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 } },
                    deadline_host: now + 5.0,
                    ..Default::default()
                };
                send(&mut node, "heartbeat", Heartbeat { goal_id: goal_id.clone(), timestamp: now }.to_arrow())?;
                send(&mut node, "goal", g.to_arrow())?;
                current = Some((goal_id, c, now));
                step += 1;
            }
            _ => {}
        }
    }
    Ok(())
}
