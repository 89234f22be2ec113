//! Test peer for the YOLO operator under dora: sends a 96×64 frame per tick
//! and checks nothing itself; it prints what came back (labels and boxes of
//! the last detections, and their frame index) for tests/operators.rs —
//! and, for the model swap, each model it heard from (with the host time
//! of its first detections) and the longest silence between detections.

use arrow_buffer::Buffer;
use dora_node_api::dora_core::config::DataId;
use dora_node_api::{DoraNode, Event, MetadataParameters};
use eyerac::clock::host_now;
use eyerac::schema::{Detections, FrameRef, Image, Message};
use eyerac::telemetry::Counters;

fn main() -> eyre::Result<()> {
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("yolo-driver");
    let mut frame = 0u64;
    let mut last: Option<Detections> = None;
    let mut mismatched = 0;
    let mut model = String::new();
    let mut last_at: Option<f64> = None;
    let mut gaps: Vec<f64> = Vec::new();
    while let Some(event) = events.recv() {
        if let Event::Input { id, data, .. } = event {
            counters.received(id.as_str());
            match id.as_str() {
                "tick" => {
                    let now = host_now();
                    // Every tenth frame is truncated: the operator must drop it, not fail.
                    let n = if frame % 10 == 9 { 100 } else { 96 * 64 * 3 };
                    let img = Image {
                        width: 96,
                        height: 64,
                        encoding: "bgr8".into(),
                        data: Buffer::from_vec(vec![80u8; n]),
                        frame: FrameRef { camera_id: "robot".into(), frame_index: frame, timestamp: now, host_timestamp: now },
                    };
                    node.send_output(DataId::from("image".to_string()), MetadataParameters::default(), img.to_arrow())?;
                    counters.sent("image");
                    frame += 1;
                }
                "detections" => {
                    let d = Detections::from_arrow(data.as_array().as_ref())?;
                    let now = host_now();
                    if d.model != model {
                        model = d.model.clone();
                        println!("YOLO_DRIVER_MODEL {now:.3} {model}");
                    }
                    if let Some(t) = last_at.replace(now) {
                        gaps.push(now - t);
                    }
                    if d.image_width != 96 || d.frame.camera_id != "robot" {
                        mismatched += 1;
                    }
                    last = Some(d);
                }
                _ => {}
            }
        }
        // Stop too: inputs queued before it still come, then the stream ends.
    }
    if let Some(d) = last {
        let boxes: Vec<String> = d.boxes.iter().map(|b| format!("{}@{:.1},{:.1},{:.1},{:.1}", b.label, b.x, b.y, b.width, b.height)).collect();
        println!("YOLO_DRIVER_LAST {} model={} mismatched={mismatched}", boxes.join(";"), d.model);
    }
    gaps.sort_by(f64::total_cmp);
    let long: Vec<String> = gaps.iter().filter(|g| **g > 0.5).map(|g| format!("{g:.2}")).collect();
    println!("YOLO_DRIVER_SILENCES {}", if long.is_empty() { "none".to_string() } else { long.join(",") });
    println!("{}", counters.summary_line());
    Ok(())
}
