//! dora node: the localizer. Inputs `match_result`, `depth`, `camera_info`,
//! optional `arm_state`, `goal_status` (from the robot node), `tick`;
//! outputs `goal` (TaskGoal, to the robot) and `goal_status` (the robot's
//! statuses relayed, plus its own aborts, to the gaze cursor). All logic is
//! in `eyerac::localizer::service`; settings `LOCALIZER_*` (docs/localizer.md).

use dora_node_api::DoraNode;
use eyerac::catalog::Catalog;
use eyerac::localizer::service::{LocalizerService, Output, ServiceConfig};
use eyerac::pupil::clock::host_now;
use eyerac::schema::{ArmState, CameraInfo, DepthImage, GoalStatus, MatchResult, Message};
use eyerac::telemetry::Counters;
use eyerac_node::{next_input, send};
use eyre::eyre;

fn main() -> eyre::Result<()> {
    let cfg = ServiceConfig::from_settings(eyerac::settings::env).map_err(|e| eyre!(e))?;
    let (catalog_path, warning) = eyerac::catalog::path_from_settings(eyerac::settings::env);
    if let Some(w) = warning {
        eprintln!("localizer: {w}");
    }
    let catalog = Catalog::load(std::path::Path::new(&catalog_path)).map_err(|e| eyre!(e))?;
    let (mut node, mut events) = DoraNode::init_from_env()?;
    eprintln!(
        "localizer: catalog {catalog_path}, frame {:?}, camera pose from {}",
        cfg.frame_id,
        if cfg.hand_eye.is_some() { "arm_state × LOCALIZER_HAND_EYE" } else { "camera_info.base_from_camera" }
    );
    let mut svc = LocalizerService::new(cfg, catalog);
    let mut counters = Counters::new("localizer");
    while let Some((id, array)) = next_input(&mut events, &mut counters) {
        let now = host_now();
        let a = array.as_ref();
        let outputs: Result<Vec<Output>, String> = match id.as_str() {
            "match_result" => MatchResult::from_arrow(a).map(|m| svc.on_match_result(&m, now)).map_err(|e| e.to_string()),
            "depth" => DepthImage::from_arrow(a)
                .map(|d| {
                    svc.on_depth(d);
                    Vec::new()
                })
                .map_err(|e| e.to_string()),
            "camera_info" => CameraInfo::from_arrow(a)
                .map(|c| {
                    svc.on_camera_info(c);
                    Vec::new()
                })
                .map_err(|e| e.to_string()),
            "arm_state" => ArmState::from_arrow(a)
                .map(|s| {
                    svc.on_arm_state(s);
                    Vec::new()
                })
                .map_err(|e| e.to_string()),
            "goal_status" => GoalStatus::from_arrow(a).map(|g| svc.on_goal_status(g)).map_err(|e| e.to_string()),
            "tick" => Ok(svc.tick(now)),
            other => Err(format!("unexpected input {other}")),
        };
        match outputs {
            Err(e) => counters.dropped("bad-input", &format!("{id}: {e}")),
            Ok(outs) => {
                for o in outs {
                    match &o {
                        Output::Goal(g) => {
                            eprintln!("localizer: goal {} {} at [{:.3}, {:.3}, {:.3}] ({} points)", g.goal_id, g.task, g.target.position.x, g.target.position.y, g.target.position.z, g.points.width);
                            send(&mut node, &mut counters, "goal", g)?;
                        }
                        Output::Status(s) => send(&mut node, &mut counters, "goal_status", s)?,
                    }
                }
            }
        }
        for (kind, n) in std::mem::take(&mut svc.drops) {
            for _ in 0..n {
                counters.dropped(kind, &svc.last_drop);
            }
        }
        if let Some(line) = counters.progress() {
            eprintln!("{line}");
        }
    }
    println!("{}", counters.summary_line());
    Ok(())
}
