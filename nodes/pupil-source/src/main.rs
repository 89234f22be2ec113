//! dora node: Pupil Capture → `world_image`, `fixation` (and `gaze` when
//! `PUPIL_GAZE=1`). All protocol work is in `eyerac::pupil::source`, the
//! component and its settings (declared there: this node's flags and the
//! README's table) in `eyerac::pupil::source_component`.

use std::time::Duration;

use eyerac::pupil::source::{PupilSource, SourceConfig};
use eyerac::pupil::source_component::PupilSourceComponent;

fn main() -> eyre::Result<()> {
    let about = "Pupil Capture's world frames, fixations and gaze as dora outputs";
    let given = eyerac_node::args::from_process(env!("CARGO_PKG_NAME"), about, &SourceConfig::settings());
    let cfg = SourceConfig::from_settings(given)?;
    eprintln!("pupil-source: Pupil Remote at {}:{}, asking for {} frames", cfg.host, cfg.port, cfg.format.as_str());
    // Each poll waits up to 20 ms for the bus, so a stop is seen within that.
    eyerac_node::run_source(PupilSourceComponent::new(PupilSource::new(cfg)), Duration::from_millis(20))
}
