//! Test peer for the YOLO operator under dora: sends a 96×64 frame per tick
//! and checks nothing itself; it prints what came back (labels and boxes of
//! the last detections, and their frame index) for tests/operators.rs.

use arrow_buffer::Buffer;
use dora_node_api::dora_core::config::DataId;
use dora_node_api::{DoraNode, Event, MetadataParameters};
use eyerac::pupil::clock::host_now;
use eyerac::schema::{Detections, FrameRef, Image, Message};
use eyerac::telemetry::Counters;

fn main() -> eyre::Result<()> {
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("yolo-driver");
    let mut frame = 0u64;
    let mut last: Option<Detections> = None;
    let mut mismatched = 0;
    while let Some(event) = events.recv() {
        match event {
            Event::Input { id, data, .. } => {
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
                        if d.image_width != 96 || d.frame.camera_id != "robot" {
                            mismatched += 1;
                        }
                        last = Some(d);
                    }
                    _ => {}
                }
            }
            Event::Stop(_) => break,
            _ => {}
        }
    }
    if let Some(d) = last {
        let boxes: Vec<String> = d.boxes.iter().map(|b| format!("{}@{:.1},{:.1},{:.1},{:.1}", b.label, b.x, b.y, b.width, b.height)).collect();
        println!("YOLO_DRIVER_LAST {} model={} mismatched={mismatched}", boxes.join(";"), d.model);
    }
    println!("{}", counters.summary_line());
    Ok(())
}
