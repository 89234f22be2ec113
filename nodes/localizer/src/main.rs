//! dora node: the localizer. Inputs `match_result`, `depth`, `camera_info`,
//! optional `arm_state`, `goal_status` (from the robot node), `tick`;
//! outputs `goal` (TaskGoal, to the robot) and `goal_status` (the robot's
//! statuses relayed, plus its own aborts, to the gaze cursor). All logic is
//! in `eyerac::localizer::service` (its `Component`); settings `LOCALIZER_*`
//! (docs/localizer.md).

use eyerac::catalog::Catalog;
use eyerac::localizer::service::{LocalizerService, ServiceConfig};
use eyre::eyre;

fn main() -> eyre::Result<()> {
    let cfg = ServiceConfig::from_settings(eyerac::settings::env).map_err(|e| eyre!(e))?;
    let (catalog_path, warning) = eyerac::catalog::path_from_settings(eyerac::settings::env);
    if let Some(w) = warning {
        eprintln!("localizer: {w}");
    }
    let catalog = Catalog::load(std::path::Path::new(&catalog_path)).map_err(|e| eyre!(e))?;
    eprintln!(
        "localizer: catalog {catalog_path}, frame {:?}, camera pose from {}",
        cfg.frame_id,
        if cfg.hand_eye.is_some() { "arm_state × LOCALIZER_HAND_EYE" } else { "camera_info.base_from_camera" }
    );
    eyerac_node::run(LocalizerService::new(cfg, catalog))
}
