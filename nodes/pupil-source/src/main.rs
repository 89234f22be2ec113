//! dora node: Pupil Capture → `world_image`, `fixation` (and `gaze` when
//! `PUPIL_GAZE=1`). All protocol work is in `eyerac::pupil::source`, the
//! component and its settings in `eyerac::pupil::source_component`
//! (`PUPIL_HOST`, `PUPIL_PORT`, `PUPIL_FRAME_FORMAT`, `PUPIL_GAZE`,
//! `PUPIL_CAMERA_ID`, `PUPIL_REQUEST_TIMEOUT_MS`: the README's table).

use std::time::Duration;

use eyerac::pupil::source::{PupilSource, SourceConfig};
use eyerac::pupil::source_component::PupilSourceComponent;

fn main() -> eyre::Result<()> {
    let cfg = SourceConfig::from_settings(eyerac::settings::env)?;
    eprintln!("pupil-source: Pupil Remote at {}:{}, asking for {} frames", cfg.host, cfg.port, cfg.format.as_str());
    // Each poll waits up to 20 ms for the bus, so a stop is seen within that.
    eyerac_node::run_source(PupilSourceComponent::new(PupilSource::new(cfg)), Duration::from_millis(20))
}
