//! Recorded session folders: the layout the simulator writes
//! (`eyerac-scene render`) and a real run can record, read back for replay.
//!
//! ```text
//! camera_info.json          the robot camera's model (CameraInfo fields)
//! robot/color/NNNNNN.png    colour frames (8-bit BGR)
//! robot/depth/NNNNNN.png    depth frames (16-bit, device units)
//! robot.jsonl               one JSON object per robot frame, with `t` (s)
//! world/…, world.jsonl, gaze.jsonl   the user's side
//! ```

use std::path::{Path, PathBuf};

use arrow_buffer::Buffer;
use serde_json::{Value, json};

use crate::schema::{CameraInfo, DepthImage, FrameRef, Image, Intrinsics, Pose, Quaternion, Transform, Vector3, encoding};

/// `camera_info.json` of a CameraInfo.
pub fn camera_info_json(c: &CameraInfo) -> Value {
    let k = |i: &Intrinsics| json!({"width": i.width, "height": i.height, "fx": i.fx, "fy": i.fy, "ppx": i.ppx, "ppy": i.ppy, "model": i.model, "coeffs": i.coeffs});
    let v = |v: &Vector3| [v.x, v.y, v.z];
    let q = |q: &Quaternion| [q.x, q.y, q.z, q.w];
    json!({
        "camera_id": c.camera_id,
        "color": k(&c.color),
        "depth": k(&c.depth),
        "color_from_depth": {"translation": v(&c.color_from_depth.translation), "rotation_xyzw": q(&c.color_from_depth.rotation)},
        "depth_scale": c.depth_scale,
        "base_from_camera": c.base_from_camera.as_ref().map(|p| json!({"position": v(&p.position), "orientation_xyzw": q(&p.orientation)})),
    })
}

/// A session folder that cannot be replayed: which file, where, and why.
#[derive(Debug, thiserror::Error)]
pub enum SessionError {
    #[error("{}: {source}", path.display())]
    Read { path: PathBuf, source: std::io::Error },
    #[error("{}{}: {source}", path.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
    Json { path: PathBuf, line: Option<usize>, source: serde_json::Error },
    /// A field of `camera_info.json` missing or of the wrong kind.
    #[error("camera_info.json: {0}")]
    CameraInfo(String),
    #[error("{}:{line}: {why}", path.display())]
    Log { path: PathBuf, line: usize, why: String },
    #[error("{}: no frames", .0.display())]
    NoFrames(PathBuf),
    /// A recorded frame missing, unreadable or not of the camera model.
    #[error("{0}")]
    Frame(String),
    #[error("OpenCV: {}", .0.message)]
    OpenCv(#[from] opencv::Error),
}

/// The CameraInfo of a `camera_info.json`.
pub fn camera_info_from_json(j: &Value) -> Result<CameraInfo, SessionError> {
    let bad = SessionError::CameraInfo;
    let num = |v: &Value, key: &str| v[key].as_f64().ok_or_else(|| bad(format!("{key} missing or not a number")));
    let nums = |v: &Value, key: &str, n: usize| -> Result<Vec<f64>, SessionError> {
        let a = v[key].as_array().ok_or_else(|| bad(format!("{key} missing")))?;
        let out: Vec<f64> = a.iter().filter_map(Value::as_f64).collect();
        if out.len() == n && a.len() == n { Ok(out) } else { Err(bad(format!("{key} needs {n} numbers"))) }
    };
    let k = |v: &Value, name: &str| -> Result<Intrinsics, SessionError> {
        let v = &v[name];
        let dim = |key: &str| v[key].as_u64().and_then(|x| u32::try_from(x).ok()).ok_or_else(|| bad(format!("{name}.{key} missing")));
        Ok(Intrinsics {
            width: dim("width")?,
            height: dim("height")?,
            fx: num(v, "fx")?,
            fy: num(v, "fy")?,
            ppx: num(v, "ppx")?,
            ppy: num(v, "ppy")?,
            model: v["model"].as_str().unwrap_or("none").into(),
            coeffs: v["coeffs"].as_array().map(|a| a.iter().filter_map(Value::as_f64).collect()).unwrap_or_default(),
        })
    };
    let vec3 = |v: &[f64]| Vector3 { x: v[0], y: v[1], z: v[2] };
    let quat = |q: &[f64]| Quaternion { x: q[0], y: q[1], z: q[2], w: q[3] };
    // Folders recorded before the transforms were named `a_from_b` say
    // `depth_to_color` and `base_to_camera` for the same transforms.
    let field = |new: &str, old: &str| if j[new].is_null() { &j[old] } else { &j[new] };
    let e = field("color_from_depth", "depth_to_color");
    let base_from_camera = match field("base_from_camera", "base_to_camera") {
        Value::Null => None,
        p => Some(Pose { position: vec3(&nums(p, "position", 3)?), orientation: quat(&nums(p, "orientation_xyzw", 4)?) }),
    };
    Ok(CameraInfo {
        camera_id: j["camera_id"].as_str().unwrap_or("robot").into(),
        color: k(j, "color")?,
        depth: k(j, "depth")?,
        color_from_depth: Transform { translation: vec3(&nums(e, "translation", 3)?), rotation: quat(&nums(e, "rotation_xyzw", 4)?) },
        depth_scale: num(j, "depth_scale")? as f32,
        base_from_camera,
        timestamp: 0.0,
    })
}

/// The robot camera's side of a session folder.
#[derive(Debug)]
pub struct RobotRecording {
    pub dir: PathBuf,
    pub camera: CameraInfo,
    /// Device time of each frame, seconds.
    pub times: Vec<f64>,
}

impl RobotRecording {
    pub fn open(dir: &Path) -> Result<Self, SessionError> {
        let read = |path: &Path| std::fs::read_to_string(path).map_err(|source| SessionError::Read { path: path.to_path_buf(), source });
        let info_path = dir.join("camera_info.json");
        let text = read(&info_path)?;
        let camera = camera_info_from_json(&serde_json::from_str(&text).map_err(|source| SessionError::Json { path: info_path.clone(), line: None, source })?)?;
        let mut times = Vec::new();
        let log = dir.join("robot.jsonl");
        let text = read(&log)?;
        for (i, line) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
            let v: Value = serde_json::from_str(line).map_err(|source| SessionError::Json { path: log.clone(), line: Some(i + 1), source })?;
            let bad = |why: String| SessionError::Log { path: log.clone(), line: i + 1, why };
            let t = v["t"].as_f64().ok_or_else(|| bad("no `t`".into()))?;
            if times.last().is_some_and(|&p| t <= p) {
                return Err(bad(format!("time {t} does not increase")));
            }
            times.push(t);
        }
        if times.is_empty() {
            return Err(SessionError::NoFrames(log));
        }
        Ok(Self { dir: dir.to_path_buf(), camera, times })
    }

    pub fn len(&self) -> usize {
        self.times.len()
    }

    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Frame `i`'s colour and depth, checked against the camera model, tagged with `frame`.
    pub fn frame(&self, i: usize, frame: FrameRef) -> Result<(Image, DepthImage), SessionError> {
        use opencv::prelude::*;
        let read = |sub: &str, flags: i32| -> Result<opencv::core::Mat, SessionError> {
            let p = self.dir.join(format!("robot/{sub}/{i:06}.png"));
            let m = opencv::imgcodecs::imread(p.to_str().ok_or_else(|| SessionError::Frame(format!("{}: path not UTF-8", p.display())))?, flags)?;
            if m.empty() { Err(SessionError::Frame(format!("{}: missing or unreadable", p.display()))) } else { Ok(m) }
        };
        let c = read("color", opencv::imgcodecs::IMREAD_COLOR)?;
        let d = read("depth", opencv::imgcodecs::IMREAD_UNCHANGED)?;
        let (ck, dk) = (&self.camera.color, &self.camera.depth);
        if (c.cols() as u32, c.rows() as u32) != (ck.width, ck.height) {
            return Err(SessionError::Frame(format!("colour frame {i} is {}x{}, the camera model {}x{}", c.cols(), c.rows(), ck.width, ck.height)));
        }
        if (d.cols() as u32, d.rows() as u32) != (dk.width, dk.height) || d.typ() != opencv::core::CV_16UC1 {
            return Err(SessionError::Frame(format!("depth frame {i} is {}x{} type {}, expected {}x{} 16-bit", d.cols(), d.rows(), d.typ(), dk.width, dk.height)));
        }
        let color = Image { width: ck.width, height: ck.height, encoding: encoding::BGR8.into(), data: Buffer::from_vec(c.data_bytes()?.to_vec()), frame: frame.clone() };
        let depth = DepthImage::from_units(dk.width, dk.height, d.data_typed::<u16>()?, self.camera.depth_scale, frame);
        Ok((color, depth))
    }
}
