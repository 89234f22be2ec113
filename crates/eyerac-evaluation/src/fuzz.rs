//! Structure-aware mutations of every message a node or operator takes:
//! a valid message's Arrow row with one or more of its fields (at any
//! depth) dropped, nulled, given another type, or set to an extreme (NaN,
//! ±inf, the integer limits, huge sizes, truncated or empty bytes, odd
//! strings). The in-process fuzz suite (tests/fuzz.rs) feeds them to the
//! library code; the fuzz peer (eyerac-test-fuzz-peer) sends them through
//! a running dataflow.

use std::sync::Arc;

use arrow_array::{Array, ArrayRef, BooleanArray, Float64Array, LargeBinaryArray, StringArray, StructArray, UInt32Array, UInt64Array, new_null_array};
use arrow_buffer::Buffer;
use arrow_schema::{DataType, Field, Fields};
use eyerac::schema::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn frame(cam: &str, i: u64) -> FrameRef {
    FrameRef { camera_id: cam.into(), frame_index: i, timestamp: 1.0 + i as f64, host_timestamp: 1000.0 + i as f64 }
}

fn image(w: u32, h: u32) -> Image {
    Image { width: w, height: h, encoding: "bgr8".into(), data: Buffer::from_vec(vec![120u8; (w * h * 3) as usize]), frame: frame("world", 3) }
}

fn bbox() -> BoundingBox {
    BoundingBox { x: 2.0, y: 2.0, width: 8.0, height: 8.0, confidence: 0.9, label: "drink".into() }
}

/// One valid instance of each message a node takes, as Arrow.
pub fn samples() -> Vec<(&'static str, ArrayRef)> {
    let pose = Pose { position: Vector3 { x: 0.5, y: 0.0, z: 0.1 }, orientation: Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 } };
    let intr = Intrinsics { width: 4, height: 4, fx: 3.0, fy: 3.0, ppx: 2.0, ppy: 2.0, model: "none".into(), coeffs: vec![0.0; 5] };
    vec![
        ("Image", image(16, 12).to_arrow()),
        ("DepthImage", DepthImage::from_units(4, 4, &[500u16; 16], 0.001, frame("robot", 2)).to_arrow()),
        ("CameraInfo", CameraInfo { camera_id: "robot".into(), color: intr.clone(), depth: intr, depth_scale: 0.001, base_from_camera: Some(pose), timestamp: 2.0, ..Default::default() }.to_arrow()),
        ("Detections", Detections { boxes: vec![bbox()], class_ids: vec![0], frame: frame("world", 3), image_width: 16, image_height: 12, model: "m".into() }.to_arrow()),
        (
            "Fixation",
            Fixation { id: 4, timestamp: 1.0, host_timestamp: 1000.0, norm_x: 0.4, norm_y: 0.6, duration_ms: 300.0, dispersion_deg: 1.0, confidence: 0.9, method: "2d gaze".into() }.to_arrow(),
        ),
        (
            "Selection",
            Selection { selection_id: 5, task: "drink".into(), allowed_classes: vec!["cup".into()], pictogram: bbox(), cutout: image(16, 12), deadline_host: 1015.0, ..Selection::default() }
                .to_arrow(),
        ),
        (
            "MatchResult",
            MatchResult {
                selection_id: 5,
                task: "drink".into(),
                object: Ok((bbox(), 1)),
                robot_frame: frame("robot", 2),
                deadline_host: 1015.0,
                card: Some([[1.0, 1.0], [5.0, 1.0], [5.0, 5.0], [1.0, 5.0]]),
                ..MatchResult::default()
            }
            .to_arrow(),
        ),
        (
            "TaskGoal",
            TaskGoal {
                goal_id: goal_id_for(5),
                selection_id: 5,
                task: "drink".into(),
                frame_id: "base".into(),
                target: pose,
                points: PointCloud::from_points(&[[0.5, 0.0, 0.1]]),
                deadline_host: 1015.0,
                ..TaskGoal::default()
            }
            .to_arrow(),
        ),
        ("ArmState", ArmState { frame_id: "base".into(), ee_pose: pose, moving: true, goal_id: "selection-7".into(), timestamp: 1000.0 }.to_arrow()),
        ("GoalStatus", GoalStatus { goal_id: goal_id_for(5), status: GoalState::Executing, message: "m".into(), timestamp: 1000.0 }.to_arrow()),
        ("GoalCancel", GoalCancel { goal_id: goal_id_for(5), reason: "stop".into(), timestamp: 1000.0 }.to_arrow()),
        ("Heartbeat", Heartbeat { goal_id: goal_id_for(5), timestamp: 1000.0 }.to_arrow()),
        ("Gaze", Gaze { topic: "gaze.2d.01.".into(), timestamp: 1.0, host_timestamp: 1000.0, norm_x: 0.4, norm_y: 0.6, confidence: 0.9 }.to_arrow()),
    ]
}

/// A one-row leaf of `dt` holding an extreme value, or None for a type
/// this fuzzer does not make values of (it nulls or retypes those).
fn extreme(dt: &DataType, rng: &mut ChaCha8Rng) -> Option<ArrayRef> {
    Some(match dt {
        DataType::Float64 => Arc::new(Float64Array::from(vec![[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e308, -1e308, -0.0, 0.0][rng.random_range(0..7)]])),
        DataType::UInt32 => Arc::new(UInt32Array::from(vec![[0, 1, u32::MAX, u32::MAX - 1, 65_535][rng.random_range(0..5)]])),
        DataType::UInt64 => Arc::new(UInt64Array::from(vec![[0, 1, u64::MAX, u64::MAX - 1][rng.random_range(0..4)]])),
        DataType::Boolean => Arc::new(BooleanArray::from(vec![rng.random_bool(0.5)])),
        DataType::Utf8 => {
            Arc::new(StringArray::from(vec![["", "\u{0}", "*", "selection-18446744073709551615", "selection--1", "bgr8", "mono16", "x".repeat(10_000).as_str()][rng.random_range(0..8)].to_string()]))
        }
        DataType::LargeBinary => {
            let n = [0usize, 1, 7, 100, 3000][rng.random_range(0..5)];
            Arc::new(LargeBinaryArray::from_vec(vec![vec![rng.random::<u8>(); n].as_slice()]))
        }
        _ => return None,
    })
}

/// Another type's one-row array: what a peer with another schema sends.
fn wrong_type(rng: &mut ChaCha8Rng) -> ArrayRef {
    match rng.random_range(0..4) {
        0 => Arc::new(StringArray::from(vec!["7"])),
        1 => Arc::new(Float64Array::from(vec![7.5])),
        2 => Arc::new(UInt32Array::from(vec![7u32])),
        _ => Arc::new(BooleanArray::from(vec![true])),
    }
}

/// `a` (a one-row struct) with one field, at some depth, mutated.
pub fn mutate(a: &ArrayRef, rng: &mut ChaCha8Rng) -> ArrayRef {
    let Some(s) = a.as_any().downcast_ref::<StructArray>() else {
        let dt = a.data_type().clone();
        return match rng.random_range(0..3) {
            0 => new_null_array(&dt, a.len()),
            1 => wrong_type(rng),
            _ => extreme(&dt, rng).filter(|v| v.len() == a.len()).unwrap_or_else(|| new_null_array(&dt, a.len())),
        };
    };
    if s.num_columns() == 0 {
        return a.clone();
    }
    let i = rng.random_range(0..s.num_columns());
    let (mut fields, mut columns): (Vec<Field>, Vec<ArrayRef>) = s.fields().iter().map(|f| f.as_ref().clone()).zip(s.columns().iter().cloned()).unzip();
    match rng.random_range(0..6) {
        0 => {
            fields.remove(i);
            columns.remove(i);
        }
        _ => {
            let child = mutate(&columns[i], rng);
            fields[i] = Field::new(fields[i].name(), child.data_type().clone(), true);
            columns[i] = child;
        }
    }
    match StructArray::try_new(Fields::from(fields), columns, None) {
        Ok(m) => Arc::new(m),
        Err(_) => a.clone(),
    }
}

/// The `k`-th mutated message of a stream of `valid`'s kind: one to three
/// mutations; every 50th also empty (no row) or doubled (two rows).
pub fn mutated(valid: &ArrayRef, k: usize, rng: &mut ChaCha8Rng) -> ArrayRef {
    let mut a = valid.clone();
    for _ in 0..rng.random_range(1..=3) {
        a = mutate(&a, rng);
    }
    if k.is_multiple_of(50) {
        a = if k.is_multiple_of(100) {
            a.slice(0, 0)
        } else {
            match arrow_select::concat::concat(&[a.as_ref(), a.as_ref()]) {
                Ok(two) => two,
                Err(_) => a,
            }
        };
    }
    a
}

/// The generator of one seed.
pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}
