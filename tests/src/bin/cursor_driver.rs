//! Test peer for the gaze-cursor operator under dora: plays a 30 Hz world
//! camera with one `drink` pictogram (detections two frames late, as a real
//! detector lags), fixations that look at it, away, and at it again, and
//! answers selections as a robot would (accepted, then succeeded). It prints
//! each selection with its host time, the cues it got in order and its
//! EYERAC_SUMMARY. With DRIVER_REPEAT_S the script repeats with that period
//! (new fixation ids each time), for runs that outlast it (hot swap).
//! With DRIVER_SILENT=1 it answers no selection (a matcher or robot that
//! never replies), reports at 0.5 s a goal the cursor never started as
//! executing (`selection-999`: another sender's), and prints the cursor's
//! cancels and heartbeats.

use arrow_buffer::Buffer;
use dora_node_api::dora_core::config::DataId;
use dora_node_api::{DoraNode, Event, MetadataParameters};
use eyerac::clock::host_now;
use eyerac::schema::{BoundingBox, Cue, Detections, Fixation, FrameRef, GoalState, GoalStatus, Image, Message, Selection, goal_id_for};
use eyerac::telemetry::Counters;

const W: u32 = 640;
const H: u32 = 480;
const BOX: [f32; 4] = [300.0, 200.0, 40.0, 40.0];
/// Pupil clock = host clock − this.
const PUPIL_OFFSET: f64 = 1000.0;

/// (fixation id, normalized x, y) at `t` seconds into the script,
/// repeated every `period` seconds if given.
fn script(t: f64, period: Option<f64>) -> Option<(u64, f64, f64)> {
    let on = ((BOX[0] + BOX[2] / 2.0) as f64 / W as f64, 1.0 - (BOX[1] + BOX[3] / 2.0) as f64 / H as f64);
    let (lap, t) = match period {
        Some(p) => ((t / p).floor() as u64, t % p),
        None => (0, t),
    };
    let id = |i: u64| i + 10 * lap;
    match t {
        t if t < 1.6 => Some((id(1), on.0, on.1)),
        t if t < 2.2 => Some((id(2), 0.1, 0.1)),
        t if t < 3.8 => Some((id(3), on.0, on.1)),
        _ if period.is_some() => Some((id(4), 0.1, 0.1)),
        _ => None,
    }
}

fn main() -> eyre::Result<()> {
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("cursor-driver");
    let mut frame: u64 = 0;
    let mut start_of: Option<(u64, f64)> = None;
    let mut lagged: std::collections::VecDeque<Detections> = Default::default();
    let mut pending_done: Vec<(u64, f64)> = Vec::new();
    let mut cues: Vec<String> = Vec::new();
    // The cutout sent ahead of the next selection, which must carry it.
    let mut ahead: Option<Image> = None;
    let t0 = host_now();
    let period: Option<f64> = std::env::var("DRIVER_REPEAT_S").ok().and_then(|s| s.parse().ok()).filter(|p: &f64| *p >= 4.0);
    let silent = std::env::var("DRIVER_SILENT").is_ok_and(|v| v == "1");
    let mut foreign_sent = false;
    let send = |node: &mut DoraNode, counters: &mut Counters, id: &str, a| -> eyre::Result<()> {
        node.send_output(DataId::from(id.to_string()), MetadataParameters::default(), a)?;
        counters.sent(id);
        Ok(())
    };
    while let Some(event) = events.recv() {
        if let Event::Input { id, data, .. } = event {
            counters.received(id.as_str());
            let now = host_now();
            match id.as_str() {
                "tick" => {
                    let t = now - t0;
                    if silent && !foreign_sent && t >= 0.5 {
                        let g = GoalStatus { goal_id: "selection-999".into(), status: GoalState::Executing, message: "someone else's".into(), timestamp: now };
                        send(&mut node, &mut counters, "goal_status", g.to_arrow())?;
                        foreign_sent = true;
                    }
                    let f = FrameRef { camera_id: "world".into(), frame_index: frame, timestamp: now - PUPIL_OFFSET, host_timestamp: now };
                    let pixels: Vec<u8> = (0..(W * H * 3) as usize).map(|i| (i % 253) as u8).collect();
                    let img = Image { width: W, height: H, encoding: "bgr8".into(), data: Buffer::from_vec(pixels), frame: f.clone() };
                    send(&mut node, &mut counters, "world_image", img.to_arrow())?;
                    let b = BoundingBox { x: BOX[0], y: BOX[1], width: BOX[2], height: BOX[3], confidence: 0.9, label: "drink".into() };
                    lagged.push_back(Detections { boxes: vec![b], class_ids: vec![0], frame: f, image_width: W, image_height: H, model: "driver".into() });
                    if lagged.len() > 2 {
                        let d = lagged.pop_front().expect("len > 2");
                        send(&mut node, &mut counters, "pictograms", d.to_arrow())?;
                    }
                    if let Some((fid, x, y)) = script(t, period) {
                        let start = match start_of {
                            Some((id, s)) if id == fid => s,
                            _ => {
                                start_of = Some((fid, now));
                                now
                            }
                        };
                        let ts = (now - 0.3).max(start);
                        let fx = Fixation {
                            id: fid,
                            timestamp: ts - PUPIL_OFFSET,
                            host_timestamp: ts,
                            norm_x: x,
                            norm_y: y,
                            duration_ms: 300.0,
                            dispersion_deg: 0.7,
                            confidence: 0.95,
                            method: "2d gaze".into(),
                        };
                        send(&mut node, &mut counters, "fixation", fx.to_arrow())?;
                    }
                    for (sel, at) in std::mem::take(&mut pending_done) {
                        if now >= at {
                            let g = GoalStatus { goal_id: goal_id_for(sel), status: GoalState::Succeeded, message: "done".into(), timestamp: now };
                            send(&mut node, &mut counters, "goal_status", g.to_arrow())?;
                        } else {
                            pending_done.push((sel, at));
                        }
                    }
                    frame += 1;
                }
                "selection" => {
                    let s = Selection::from_arrow(data.as_array().as_ref())?;
                    eprintln!("cursor-driver: selection {} {} cutout {}x{}", s.selection_id, s.task, s.cutout.width, s.cutout.height);
                    println!("CURSOR_DRIVER_SELECTION {now:.3} {} {}", s.selection_id, s.producer);
                    if ahead.take().is_some_and(|a| a == s.cutout) {
                        counters.event("selection-cutout-came-ahead");
                    }
                    if !silent {
                        let g = GoalStatus { goal_id: goal_id_for(s.selection_id), status: GoalState::Accepted, message: String::new(), timestamp: now };
                        send(&mut node, &mut counters, "goal_status", g.to_arrow())?;
                        pending_done.push((s.selection_id, now + 0.3));
                    }
                }
                "cancel" => {
                    let c = eyerac::schema::GoalCancel::from_arrow(data.as_array().as_ref())?;
                    println!("CURSOR_DRIVER_CANCEL {now:.3} {} {}", c.goal_id, c.reason);
                }
                "heartbeat" => {
                    let h = eyerac::schema::Heartbeat::from_arrow(data.as_array().as_ref())?;
                    println!("CURSOR_DRIVER_HEARTBEAT {now:.3} {}", h.goal_id);
                }
                "cutout_ahead" => ahead = Some(Image::from_arrow(data.as_array().as_ref())?),
                "cue" => cues.push(Cue::from_arrow(data.as_array().as_ref())?.kind.as_str().to_string()),
                _ => {}
            }
        }
        // Stop too: inputs queued before it still come, then the stream ends.
    }
    println!("CURSOR_DRIVER_CUES {}", cues.join(","));
    println!("{}", counters.summary_line());
    Ok(())
}
