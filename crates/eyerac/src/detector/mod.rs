//! Object/pictogram detection with Ultralytics-exported YOLO models
//! (YOLOv8, YOLO11, YOLO12: one head, output `[1, 4 + classes, candidates]`)
//! on ONNX Runtime. Preprocessing is Ultralytics' own: letterbox to the
//! model's input keeping the aspect ratio, grey (114) padding, RGB, /255.

use std::path::{Path, PathBuf};

use opencv::core::{BORDER_CONSTANT, Mat, Scalar, Size};
use opencv::prelude::*;

use crate::schema::{BoundingBox, Image, SchemaError, encoding};
use crate::settings::SettingError;

pub mod component;
mod decode;
mod letterbox;
mod roi;

pub use decode::{Candidate, decode, nms, parse_class_confidence};
pub use letterbox::{Letterbox, preprocess};
pub use roi::{FreshFrames, GazeRegion, OnDemand, crop_image, roi_window};

/// Why a model could not be loaded or a frame not detected on.
#[derive(Debug, thiserror::Error)]
pub enum DetectorError {
    #[error(transparent)]
    Image(#[from] SchemaError),
    #[error(transparent)]
    Pixels(#[from] crate::cvmat::MatError),
    #[error("OpenCV: {}", .0.message)]
    OpenCv(#[from] opencv::Error),
    #[error("region {roi:?} is not inside the {width}x{height} image")]
    RegionOutside { roi: [u32; 4], width: u32, height: u32 },
    #[error("cannot detect on a {0} image (bgr8 or rgb8)")]
    Encoding(String),
    /// ONNX Runtime itself: not found, or a run that failed.
    #[error("ONNX Runtime: {0}")]
    Runtime(String),
    #[error("output shape {shape:?}: {why}")]
    OutputShape { shape: Vec<i64>, why: String },
    #[error("names: {0}")]
    Names(String),
    #[error("{}: model file not found", .0.display())]
    ModelNotFound(PathBuf),
    /// A model file that is not a detector this crate can run.
    #[error("{}: {why}", model.display())]
    Model { model: PathBuf, why: String },
    #[error("{}: the model's classes [{}] are not the expected [{}] (in order)", model.display(), names.join(", "), expected.join(", "))]
    Classes { model: PathBuf, names: Vec<String>, expected: Vec<String> },
}

#[derive(Debug, Clone, PartialEq)]
pub struct DetectorConfig {
    pub model: PathBuf,
    /// Minimum class score.
    pub confidence: f32,
    /// Per class name, a minimum score in place of `confidence` for that
    /// class: the stop pictogram's lower, since a missed stop costs more
    /// than a false one (a card taken for stop halts; it sends nothing).
    pub class_confidence: Vec<(String, f32)>,
    /// IoU above which a lower-scored box of the same class is suppressed.
    pub iou: f32,
    pub max_detections: usize,
    /// ONNX Runtime intra-op threads (0: its default).
    pub threads: usize,
    /// Let those threads spin-wait for work between runs (ONNX Runtime's
    /// default). Off here: on two cores a spinning detector takes the
    /// cycles every other node of the chain needs.
    pub spinning: bool,
}

impl Default for DetectorConfig {
    fn default() -> Self {
        Self { model: PathBuf::new(), confidence: 0.5, class_confidence: Vec::new(), iou: 0.45, max_detections: 100, threads: 2, spinning: false }
    }
}

/// Class names from Ultralytics' `names` metadata, a Python dict literal
/// such as `{0: 'person', 1: 'bicycle'}`; ids must be 0..n in order.
pub fn parse_names(s: &str) -> Result<Vec<String>, DetectorError> {
    let bad = DetectorError::Names;
    let body = s.trim().strip_prefix('{').and_then(|b| b.strip_suffix('}')).ok_or_else(|| bad(format!("{s:?}: not a dict")))?;
    let mut names = Vec::new();
    let mut rest = body.trim();
    while !rest.is_empty() {
        let (id, after) = rest.split_once(':').ok_or_else(|| bad(format!("bad entry near {rest:?}")))?;
        let id: usize = id.trim().parse().map_err(|_| bad(format!("bad id {id:?}")))?;
        let after = after.trim_start();
        let q = after.chars().next().filter(|c| *c == '\'' || *c == '"').ok_or_else(|| bad(format!("unquoted name near {after:?}")))?;
        let end = after[1..].find(q).ok_or_else(|| bad(format!("unterminated name near {after:?}")))? + 1;
        if id != names.len() {
            return Err(bad(format!("id {id} out of order (expected {})", names.len())));
        }
        names.push(after[1..end].to_string());
        rest = after[end + 1..].trim_start().trim_start_matches(',').trim_start();
    }
    if names.is_empty() {
        return Err(bad("empty".into()));
    }
    Ok(names)
}

/// A model's class names must be the ones the dataflow expects, in the same
/// order (class id = position): a model trained on another catalog would
/// otherwise name the wrong task. The error names the file and both lists.
pub fn check_names(model: &Path, names: &[String], expected: &[String]) -> Result<(), DetectorError> {
    if names == expected { Ok(()) } else { Err(DetectorError::Classes { model: model.to_path_buf(), names: names.to_vec(), expected: expected.to_vec() }) }
}

/// A loaded model.
pub struct Detector {
    cfg: DetectorConfig,
    /// Each class's minimum score (`confidence`, or its own).
    thresholds: Vec<f32>,
    session: ort::session::Session,
    pub names: Vec<String>,
    pub input_w: u32,
    pub input_h: u32,
    /// `<file stem> (<description>, <version>)`, written into Detections.
    pub model_name: String,
}

fn ort_err(e: impl std::fmt::Display) -> DetectorError {
    DetectorError::Runtime(e.to_string())
}

/// ONNX Runtime, loaded once per process from `ORT_DYLIB_PATH` (it allows
/// one environment per process; every detector shares it).
fn runtime() -> Result<ort::environment::Environment, DetectorError> {
    // Kept as text: the first failure is told to every later load alike.
    static ENV: std::sync::OnceLock<Result<ort::environment::Environment, String>> = std::sync::OnceLock::new();
    ENV.get_or_init(|| {
        let dylib = std::env::var_os("ORT_DYLIB_PATH").ok_or_else(|| "ORT_DYLIB_PATH is not set (scripts/setup sets it)".to_string())?;
        let path = Path::new(&dylib);
        ort::init_from(path).map_err(|e| format!("at {}: {e}", path.display()))?.build().map_err(|e| e.to_string())
    })
    .clone()
    .map_err(DetectorError::Runtime)
}

impl Detector {
    /// Loads and checks a model; every problem is an error naming the file:
    /// no ONNX Runtime, missing or malformed file, unexpected inputs or
    /// outputs, class names missing or inconsistent with the head.
    pub fn load(cfg: DetectorConfig) -> Result<Self, DetectorError> {
        let path = cfg.model.clone();
        let ctx = |why: String| DetectorError::Model { model: path.clone(), why };
        if !path.is_file() {
            return Err(DetectorError::ModelNotFound(path));
        }
        let env = runtime()?;
        let mut b = ort::session::Session::builder(&env).map_err(ort_err)?;
        if cfg.threads > 0 {
            b = b.with_intra_threads(cfg.threads).map_err(ort_err)?;
        }
        b = b.with_intra_op_spinning(cfg.spinning).map_err(ort_err)?.with_inter_op_spinning(cfg.spinning).map_err(ort_err)?;
        let session = b.commit_from_file(&path).map_err(|e| ctx(e.to_string()))?;
        let (inputs, outputs) = (session.inputs(), session.outputs());
        if inputs.len() != 1 || outputs.len() != 1 {
            return Err(ctx(format!("{} inputs and {} outputs; a YOLO detection export has one of each", inputs.len(), outputs.len())));
        }
        let ishape: Vec<i64> = inputs[0].dtype().tensor_shape().map(|s| s.iter().copied().collect()).unwrap_or_default();
        let [_, 3, ih, iw] = ishape[..] else { return Err(ctx(format!("input shape {ishape:?}: expected [1, 3, h, w]"))) };
        if ih <= 0 || iw <= 0 {
            return Err(ctx(format!("dynamic input shape {ishape:?}: export with a fixed imgsz")));
        }
        let (names_meta, description, version) = {
            let meta = session.metadata().map_err(ort_err)?;
            (meta.custom("names"), meta.custom("description").unwrap_or_default(), meta.custom("version").unwrap_or_default())
        };
        let names = parse_names(&names_meta.ok_or_else(|| ctx("no `names` metadata (not an Ultralytics export?)".into()))?).map_err(|e| ctx(e.to_string()))?;
        let oshape: Vec<i64> = outputs[0].dtype().tensor_shape().map(|s| s.iter().copied().collect()).unwrap_or_default();
        if oshape.len() != 3 || oshape[1] != 4 + names.len() as i64 {
            return Err(ctx(format!("output shape {oshape:?} does not fit {} class names", names.len())));
        }
        let stem = path.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default();
        // The file's digest too: two exports with the same name and metadata
        // (a retrained model put in place) are told apart downstream.
        let digest = std::fs::read(&path).map(|b| crate::telemetry::fnv1a(&b)).map_err(|e| ctx(e.to_string()))?;
        let model_name = format!("{stem} ({}, {}) {} classes #{:08x}", description.trim(), version.trim(), names.len(), digest >> 32);
        let mut thresholds = vec![cfg.confidence; names.len()];
        for (name, v) in &cfg.class_confidence {
            let i = names.iter().position(|n| n == name).ok_or_else(|| ctx(format!("a threshold for {name:?}, which is none of its classes {names:?}")))?;
            thresholds[i] = *v;
        }
        Ok(Self { cfg, thresholds, session, names, input_w: iw as u32, input_h: ih as u32, model_name })
    }

    pub fn config(&self) -> &DetectorConfig {
        &self.cfg
    }

    /// [`Self::detect`] on region `roi` of `image` (None: all of it), the
    /// boxes put back in the whole image's pixels: consumers see no
    /// difference between a frame detected whole and one detected around
    /// the gaze.
    pub fn detect_in(&mut self, image: &Image, roi: Option<[u32; 4]>) -> Result<Vec<(BoundingBox, u32)>, DetectorError> {
        let Some(r) = roi else { return self.detect(image) };
        let crop = crop_image(image, r)?;
        let mut found = self.detect(&crop)?;
        for (b, _) in &mut found {
            b.x += r[0] as f32;
            b.y += r[1] as f32;
        }
        Ok(found)
    }

    /// Boxes (source pixels, clamped, label = class name) and class ids.
    pub fn detect(&mut self, image: &Image) -> Result<Vec<(BoundingBox, u32)>, DetectorError> {
        let (tensor, lb) = preprocess(image, self.input_w, self.input_h)?;
        let input = ort::value::Tensor::from_array(([1usize, 3, self.input_h as usize, self.input_w as usize], tensor)).map_err(ort_err)?;
        let outputs = self.session.run(ort::inputs![input]).map_err(ort_err)?;
        let (shape, data) = outputs[0].try_extract_tensor::<f32>().map_err(ort_err)?;
        let shape: Vec<i64> = shape.iter().copied().collect();
        let lowest = self.thresholds.iter().copied().fold(self.cfg.confidence, f32::min);
        let mut cands = decode(data, &shape, lowest)?;
        cands.retain(|c| self.thresholds.get(c.class as usize).is_some_and(|t| c.score >= *t));
        let cands = nms(cands, self.cfg.iou, self.cfg.max_detections);
        let (w, h) = (image.width as f32, image.height as f32);
        Ok(cands
            .into_iter()
            .filter_map(|c| {
                let (x0, y0) = lb.to_source(c.cx - c.w / 2.0, c.cy - c.h / 2.0);
                let (x1, y1) = lb.to_source(c.cx + c.w / 2.0, c.cy + c.h / 2.0);
                let (x0, y0, x1, y1) = (x0.clamp(0.0, w), y0.clamp(0.0, h), x1.clamp(0.0, w), y1.clamp(0.0, h));
                let label = self.names.get(c.class as usize)?.clone();
                (x1 > x0 && y1 > y0).then_some((BoundingBox { x: x0, y: y0, width: x1 - x0, height: y1 - y0, confidence: c.score, label }, c.class))
            })
            .collect())
    }
}

#[cfg(test)]
mod tests;
