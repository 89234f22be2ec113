//! dora node: the localizer. Inputs `match_result`, `depth`, `camera_info`,
//! optional `arm_state`, `goal_status` (from the robot node), `tick`;
//! outputs `goal` (TaskGoal, to the robot) and `goal_status` (the robot's
//! statuses relayed, plus its own aborts, to the gaze cursor). All logic is
//! in `eyerac::localizer::service` (its `Component`); its settings, declared
//! there, are this node's flags and the README's table.

use eyerac::localizer::service::LocalizerService;
use eyre::eyre;

fn main() -> eyre::Result<()> {
    let about = "Locates the matched object in the robot's depth and makes the task goal";
    let given = eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &LocalizerService::settings());
    let (localizer, lines) = LocalizerService::from_settings(given).map_err(|e| eyre!(e))?;
    for line in lines {
        eprintln!("localizer: {line}");
    }
    eyerac_node::run(localizer)
}
