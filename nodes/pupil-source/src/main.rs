//! dora node: Pupil Capture → `world_image`, `fixation` (and `gaze` when
//! `PUPIL_GAZE=1`). All protocol work is in `eyerac::pupil::source`.
//!
//! Environment: `PUPIL_HOST` (127.0.0.1), `PUPIL_PORT` (50020),
//! `PUPIL_FRAME_FORMAT` (bgr | jpeg | gray | yuv), `PUPIL_GAZE` (0),
//! `PUPIL_CAMERA_ID` (world), `PUPIL_REQUEST_TIMEOUT_MS` (500).

use std::time::Duration;

use dora_node_api::dora_core::config::DataId;
use dora_node_api::{DoraNode, MetadataParameters};
use eyerac::pupil::frames::FrameFormat;
use eyerac::pupil::source::{PupilSource, SourceConfig, SourceEvent};
use eyerac::schema::Message;
use eyerac::telemetry::Counters;
use eyre::{Context, bail};

fn env_or(key: &str, default: &str) -> String {
    std::env::var(key).unwrap_or_else(|_| default.to_string())
}

fn config() -> eyre::Result<SourceConfig> {
    let d = SourceConfig::default();
    let format = env_or("PUPIL_FRAME_FORMAT", d.format.as_str());
    Ok(SourceConfig {
        host: env_or("PUPIL_HOST", &d.host),
        port: env_or("PUPIL_PORT", &d.port.to_string()).parse().wrap_err("PUPIL_PORT")?,
        format: match FrameFormat::parse(&format) {
            Some(f) => f,
            None => bail!("PUPIL_FRAME_FORMAT `{format}`: expected jpeg, bgr, gray or yuv"),
        },
        gaze: matches!(env_or("PUPIL_GAZE", "0").as_str(), "1" | "true" | "yes"),
        camera_id: env_or("PUPIL_CAMERA_ID", &d.camera_id),
        request_timeout: Duration::from_millis(env_or("PUPIL_REQUEST_TIMEOUT_MS", "500").parse().wrap_err("PUPIL_REQUEST_TIMEOUT_MS")?),
        ..d
    })
}

fn main() -> eyre::Result<()> {
    let cfg = config()?;
    let (mut node, mut events) = DoraNode::init_from_env()?;
    eprintln!("pupil-source: Pupil Remote at {}:{}, asking for {} frames", cfg.host, cfg.port, cfg.format.as_str());
    let mut source = PupilSource::new(cfg);
    let mut counters = Counters::new("pupil-source");
    let mut batch = Vec::new();
    let mut was_connected = false;
    let mut down_logged = false;
    loop {
        if eyerac_node::stop_requested(&mut events, Duration::ZERO) {
            break;
        }
        source.poll(Duration::from_millis(20), &mut batch);
        for event in batch.drain(..) {
            let (output, array) = match event {
                SourceEvent::World(img) => ("world_image", img.to_arrow()),
                SourceEvent::Fixation(f) => ("fixation", f.to_arrow()),
                SourceEvent::Gaze(g) => ("gaze", g.to_arrow()),
                SourceEvent::Connected { version, sub_port } => {
                    eprintln!("pupil-source: connected to Pupil Capture {version} (bus port {sub_port})");
                    counters.event("connected");
                    was_connected = true;
                    down_logged = false;
                    continue;
                }
                SourceEvent::Disconnected(why) => {
                    // Log once per outage (also when Capture was never up);
                    // retries while it stays down are quiet.
                    if !down_logged {
                        let state = if was_connected { "disconnected" } else { "cannot reach Pupil Capture" };
                        eprintln!("pupil-source: {state}: {why}; retrying with backoff");
                        down_logged = true;
                    }
                    counters.event("disconnected");
                    was_connected = false;
                    continue;
                }
                SourceEvent::Dropped { kind, detail } => {
                    counters.dropped(kind, &detail);
                    continue;
                }
            };
            node.send_output(DataId::from(output.to_string()), MetadataParameters::default(), array).wrap_err_with(|| format!("send {output}"))?;
            counters.sent(output);
        }
        if let Some(line) = counters.progress() {
            eprintln!("{line}");
        }
    }
    println!("{}", counters.summary_line());
    Ok(())
}
