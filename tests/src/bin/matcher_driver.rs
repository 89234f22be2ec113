//! Test peer for the matcher operator under dora: a robot camera showing
//! opencv-doc's box_in_scene with its four objects boxed (frame index
//! counting up), and after one second a selection whose cutout is box.png
//! (with DRIVER_REPEAT_S, a new one every that many seconds). Prints each
//! match result it gets back, with its host arrival time.

use arrow_buffer::Buffer;
use dora_node_api::dora_core::config::DataId;
use dora_node_api::{DoraNode, Event, MetadataParameters};
use eyerac::clock::host_now;
use eyerac::schema::{BoundingBox, Detections, FrameRef, Image, MatchResult, Message, Selection};
use eyerac::telemetry::Counters;
use opencv::prelude::*;

fn read(name: &str) -> eyre::Result<(u32, u32, Vec<u8>)> {
    let m = opencv::imgcodecs::imread(format!("{}/{name}", eyerac_sim::scene::texture::OPENCV_DATA), opencv::imgcodecs::IMREAD_COLOR)?;
    Ok((m.cols() as u32, m.rows() as u32, m.data_bytes()?.to_vec()))
}

fn main() -> eyre::Result<()> {
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("matcher-driver");
    let scene = read("box_in_scene.png")?;
    let object = read("box.png")?;
    let t0 = host_now();
    let (mut frame, mut selections) = (0u64, 0u64);
    let repeat: Option<f64> = std::env::var("DRIVER_REPEAT_S").ok().and_then(|s| s.parse().ok()).filter(|p: &f64| *p > 0.0);
    let b = |x, y, w, h| BoundingBox { x, y, width: w, height: h, confidence: 0.9, label: "box".into() };
    while let Some(event) = events.recv() {
        if let Event::Input { id, data, .. } = event {
            counters.received(id.as_str());
            let now = host_now();
            match id.as_str() {
                "tick" => {
                    let f = FrameRef { camera_id: "robot".into(), frame_index: frame, timestamp: now, host_timestamp: now };
                    let img = Image { width: scene.0, height: scene.1, encoding: "bgr8".into(), data: Buffer::from_vec(scene.2.clone()), frame: f.clone() };
                    node.send_output(DataId::from("color".to_string()), MetadataParameters::default(), img.to_arrow())?;
                    let dets = Detections {
                        boxes: vec![b(95.0, 160.0, 175.0, 145.0), b(235.0, 155.0, 150.0, 190.0), b(145.0, 5.0, 255.0, 185.0), b(60.0, 260.0, 240.0, 124.0)],
                        class_ids: vec![7; 4],
                        frame: f,
                        image_width: scene.0,
                        image_height: scene.1,
                        model: "driver".into(),
                    };
                    node.send_output(DataId::from("detections".to_string()), MetadataParameters::default(), dets.to_arrow())?;
                    frame += 1;
                    let due = match repeat {
                        Some(p) => now - t0 > 1.0 + selections as f64 * p,
                        None => selections == 0 && now - t0 > 1.0,
                    };
                    if due {
                        let cutout = Image { width: object.0, height: object.1, encoding: "bgr8".into(), data: Buffer::from_vec(object.2.clone()), ..Image::default() };
                        let s = Selection {
                            selection_id: 42 + selections,
                            task: "pick".into(),
                            allowed_classes: vec!["box".into()],
                            // A "card" in the middle of the object: the matches must place it on the box they choose.
                            pictogram: BoundingBox { x: object.0 as f32 / 2.0 - 20.0, y: object.1 as f32 / 2.0 - 20.0, width: 40.0, height: 40.0, confidence: 0.9, label: "pick".into() },
                            cutout,
                            ..Selection::default()
                        };
                        node.send_output(DataId::from("selection".to_string()), MetadataParameters::default(), s.to_arrow())?;
                        selections += 1;
                    }
                }
                "match_result" => {
                    let r = MatchResult::from_arrow(data.as_array().as_ref())?;
                    let what = match &r.object {
                        Ok((b, c)) => format!("ok {}@{:.0},{:.0} class {c}", b.label, b.x, b.y),
                        Err(e) => format!("rejected {e}"),
                    };
                    println!("MATCHER_DRIVER_RESULT {} {} {} {:?} {what}", r.selection_id, r.task, r.role.as_str(), r.method.map(|m| m.as_str()));
                    println!("MATCHER_DRIVER_AT {now:.3} {} {} {}", r.selection_id, r.object.is_ok(), r.producer);
                }
                _ => {}
            }
        }
        // Stop too: inputs queued before it still come, then the stream ends.
    }
    println!("{}", counters.summary_line());
    Ok(())
}
