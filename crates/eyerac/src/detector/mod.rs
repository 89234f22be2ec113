//! Object/pictogram detection with Ultralytics-exported YOLO models
//! (YOLOv8, YOLO11, YOLO12: one head, output `[1, 4 + classes, candidates]`)
//! on ONNX Runtime. Preprocessing is Ultralytics' own: letterbox to the
//! model's input keeping the aspect ratio, grey (114) padding, RGB, /255.

use std::path::{Path, PathBuf};

use opencv::core::{BORDER_CONSTANT, Mat, Scalar, Size};
use opencv::prelude::*;

use crate::schema::{BoundingBox, Image, SchemaError, encoding};
use crate::settings::SettingError;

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

/// How an image was fitted into the model's input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Letterbox {
    pub scale: f32,
    pub pad_x: f32,
    pub pad_y: f32,
}

impl Letterbox {
    /// Ultralytics' letterbox: scale to fit, centre, pad.
    pub fn fit(src_w: u32, src_h: u32, dst_w: u32, dst_h: u32) -> (Self, u32, u32) {
        let scale = (dst_w as f32 / src_w as f32).min(dst_h as f32 / src_h as f32);
        let (nw, nh) = ((src_w as f32 * scale).round() as u32, (src_h as f32 * scale).round() as u32);
        let (dw, dh) = ((dst_w - nw.min(dst_w)) as f32 / 2.0, (dst_h - nh.min(dst_h)) as f32 / 2.0);
        (Self { scale, pad_x: (dw - 0.1).round(), pad_y: (dh - 0.1).round() }, nw, nh)
    }
    /// Model-input pixels → source pixels.
    pub fn to_source(&self, x: f32, y: f32) -> (f32, f32) {
        ((x - self.pad_x) / self.scale, (y - self.pad_y) / self.scale)
    }
    pub fn to_input(&self, x: f32, y: f32) -> (f32, f32) {
        (x * self.scale + self.pad_x, y * self.scale + self.pad_y)
    }
}

/// The region of interest a detector runs on: a `side_px` square centred on
/// `centre_px` (a gaze point), moved to lie inside the `width`×`height`
/// frame rather than cut by its border (a square the frame cannot hold is
/// cut to it). `[x, y, w, h]`; None for a non-finite centre or empty frame.
/// Training crops (scene export) and the operator's ROI both come from here.
pub fn roi_window(centre_px: [f64; 2], side_px: u32, width: u32, height: u32) -> Option<[u32; 4]> {
    if !(centre_px[0].is_finite() && centre_px[1].is_finite()) || width == 0 || height == 0 || side_px == 0 {
        return None;
    }
    let place = |c: f64, frame: u32| {
        let side = side_px.min(frame);
        let start = (c - side as f64 / 2.0).round().clamp(0.0, (frame - side) as f64);
        (start as u32, side)
    };
    let (x, w) = place(centre_px[0], width);
    let (y, h) = place(centre_px[1], height);
    Some([x, y, w, h])
}

/// Region `roi` (`[x, y, w, h]`, inside the image) of a validated image, as
/// an image of its own (same encoding and frame).
pub fn crop_image(image: &Image, roi: [u32; 4]) -> Result<Image, DetectorError> {
    image.validate()?;
    let bpp = encoding::bytes_per_pixel(&image.encoding).ok_or_else(|| DetectorError::Encoding(image.encoding.clone()))?;
    let [x, y, w, h] = roi;
    let fits = x.checked_add(w).is_some_and(|r| r <= image.width) && y.checked_add(h).is_some_and(|b| b <= image.height);
    if w == 0 || h == 0 || !fits {
        return Err(DetectorError::RegionOutside { roi, width: image.width, height: image.height });
    }
    let stride = image.width as usize * bpp;
    let mut data = Vec::with_capacity(w as usize * h as usize * bpp);
    for row in y..y + h {
        let start = row as usize * stride + x as usize * bpp;
        data.extend_from_slice(&image.data[start..start + w as usize * bpp]);
    }
    Ok(Image { width: w, height: h, encoding: image.encoding.clone(), data: arrow_buffer::Buffer::from_vec(data), frame: image.frame.clone() })
}

/// Which frames a detector runs on when it runs on demand: every frame for
/// `hold_s` after each trigger (a dwell under way: the decision will want
/// the newest boxes), else one frame every `idle_period_s` (so whoever
/// watches the detector still hears it). Host clock, seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct OnDemand {
    pub hold_s: f64,
    pub idle_period_s: f64,
    /// Every frame until then.
    until: f64,
    /// When a frame was last run on.
    last_run: Option<f64>,
}

impl OnDemand {
    /// Refuses a hold or an idle period that is not a positive finite time
    /// (the settings they come from: `YOLO_TRIGGER_HOLD_S`, `YOLO_IDLE_PERIOD_S`).
    pub fn new(hold_s: f64, idle_period_s: f64) -> Result<Self, SettingError> {
        for (key, v) in [("YOLO_TRIGGER_HOLD_S", hold_s), ("YOLO_IDLE_PERIOD_S", idle_period_s)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(SettingError::new(key, v, "a positive time, seconds"));
            }
        }
        Ok(Self { hold_s, idle_period_s, until: f64::NEG_INFINITY, last_run: None })
    }

    /// A trigger at `now` (a non-finite time is ignored: false).
    pub fn trigger(&mut self, now: f64) -> bool {
        if !now.is_finite() {
            return false;
        }
        self.until = self.until.max(now + self.hold_s);
        true
    }

    /// Whether the frame arriving at `now` is run on (and if so, counted as run).
    pub fn wants(&mut self, now: f64) -> bool {
        // A clock that went back runs too: the detector is never silent for good.
        let run = now <= self.until || self.last_run.is_none_or(|t| !(0.0..self.idle_period_s).contains(&(now - t)));
        if run {
            self.last_run = Some(now);
        }
        run
    }
}

/// Where the pictogram detector looks: the region of interest around the
/// latest gaze point, while it is recent. The user selects by looking, so
/// a card far from the gaze needs no detecting; a native-resolution region
/// shows a 5 cm card at 0.8 m with ~50 px, a whole frame letterboxed to the
/// model's input with ~8.
#[derive(Debug, Clone, PartialEq)]
pub struct GazeRegion {
    pub side_px: u32,
    /// A gaze point older than this (host clock) places no region.
    pub max_age_s: f64,
    /// Latest point: normalized (origin bottom-left) and its host time.
    last: Option<([f64; 2], f64)>,
}

impl GazeRegion {
    pub fn new(side_px: u32, max_age_s: f64) -> Self {
        Self { side_px, max_age_s, last: None }
    }

    /// A gaze or fixation position; a non-finite one is ignored (false).
    pub fn on_gaze(&mut self, norm: [f64; 2], host_s: f64) -> bool {
        if !(norm[0].is_finite() && norm[1].is_finite() && host_s.is_finite()) {
            return false;
        }
        if self.last.is_none_or(|(_, t)| host_s >= t) {
            self.last = Some((norm, host_s));
        }
        true
    }

    /// The region for a `width`×`height` frame at host time `now`: None
    /// while no recent gaze point is known.
    pub fn region(&self, width: u32, height: u32, now: f64) -> Option<[u32; 4]> {
        let (norm, t) = self.last?;
        if now - t > self.max_age_s {
            return None;
        }
        roi_window([norm[0] * width as f64, (1.0 - norm[1]) * height as f64], self.side_px, width, height)
    }
}

/// One decoded candidate, in model-input pixels (centre, size).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Candidate {
    pub cx: f32,
    pub cy: f32,
    pub w: f32,
    pub h: f32,
    pub score: f32,
    pub class: u32,
}

impl Candidate {
    fn iou(&self, o: &Candidate) -> f32 {
        let ix = ((self.cx + self.w / 2.0).min(o.cx + o.w / 2.0) - (self.cx - self.w / 2.0).max(o.cx - o.w / 2.0)).max(0.0);
        let iy = ((self.cy + self.h / 2.0).min(o.cy + o.h / 2.0) - (self.cy - self.h / 2.0).max(o.cy - o.h / 2.0)).max(0.0);
        let inter = ix * iy;
        let union = self.w * self.h + o.w * o.h - inter;
        if union > 0.0 { inter / union } else { 0.0 }
    }
}

/// `name=score,name=score` (e.g. `stop=0.4`) as per-class thresholds; each
/// score in (0, 1]. The setting: `YOLO_CLASS_CONFIDENCE`.
pub fn parse_class_confidence(s: &str) -> Result<Vec<(String, f32)>, SettingError> {
    let bad = |p: &str| SettingError::new("YOLO_CLASS_CONFIDENCE", p, "class=score, each score in (0, 1]");
    s.split(',')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (name, v) = p.split_once('=').ok_or_else(|| bad(p))?;
            let v: f32 = v.trim().parse().map_err(|_| bad(p))?;
            if !(v > 0.0 && v <= 1.0) {
                return Err(bad(p));
            }
            Ok((name.trim().to_string(), v))
        })
        .collect()
}

/// Decodes a `[1, 4 + nc, n]` head output (row-major) into candidates whose
/// best class score reaches `confidence`.
pub fn decode(output: &[f32], shape: &[i64], confidence: f32) -> Result<Vec<Candidate>, DetectorError> {
    let bad = |why: String| DetectorError::OutputShape { shape: shape.to_vec(), why };
    let [1, rows, n] = shape else { return Err(bad("expected [1, 4 + classes, candidates]".into())) };
    let (rows, n) = (usize::try_from(*rows).unwrap_or(0), usize::try_from(*n).unwrap_or(0));
    if rows < 5 || rows.checked_mul(n) != Some(output.len()) {
        return Err(bad(format!("{} values", output.len())));
    }
    let at = |r: usize, i: usize| output[r * n + i];
    let mut out = Vec::new();
    for i in 0..n {
        let (mut best, mut class) = (f32::NEG_INFINITY, 0);
        for c in 0..rows - 4 {
            let s = at(4 + c, i);
            if s > best {
                best = s;
                class = c;
            }
        }
        if best >= confidence && best.is_finite() {
            let cand = Candidate { cx: at(0, i), cy: at(1, i), w: at(2, i), h: at(3, i), score: best, class: class as u32 };
            if [cand.cx, cand.cy, cand.w, cand.h].iter().all(|v| v.is_finite()) && cand.w > 0.0 && cand.h > 0.0 {
                out.push(cand);
            }
        }
    }
    Ok(out)
}

/// Class-aware non-maximum suppression: highest score first; a box is
/// dropped when it overlaps a kept box of the same class by more than `iou`.
pub fn nms(mut c: Vec<Candidate>, iou: f32, max: usize) -> Vec<Candidate> {
    c.sort_by(|a, b| b.score.total_cmp(&a.score).then(a.class.cmp(&b.class)));
    let mut keep: Vec<Candidate> = Vec::new();
    for cand in c {
        if keep.len() >= max {
            break;
        }
        if keep.iter().all(|k| k.class != cand.class || k.iou(&cand) <= iou) {
            keep.push(cand);
        }
    }
    keep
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

/// Letterboxes a bgr8/rgb8 image into a CHW RGB f32 tensor of `w`×`h`.
pub fn preprocess(image: &Image, w: u32, h: u32) -> Result<(Vec<f32>, Letterbox), DetectorError> {
    image.validate()?;
    let code = match image.encoding.as_str() {
        encoding::BGR8 => opencv::imgproc::COLOR_BGR2RGB,
        encoding::RGB8 => -1,
        other => return Err(DetectorError::Encoding(other.to_string())),
    };
    let src = crate::cvmat::image_view(image)?;
    let (lb, nw, nh) = Letterbox::fit(image.width, image.height, w, h);
    let mut resized = Mat::default();
    opencv::imgproc::resize(&src, &mut resized, Size::new(nw as i32, nh as i32), 0.0, 0.0, opencv::imgproc::INTER_LINEAR)?;
    let (top, left) = (lb.pad_y as i32, lb.pad_x as i32);
    let mut padded = Mat::default();
    opencv::core::copy_make_border(&resized, &mut padded, top, h as i32 - nh as i32 - top, left, w as i32 - nw as i32 - left, BORDER_CONSTANT, Scalar::all(114.0))?;
    let rgb = if code >= 0 {
        let mut m = Mat::default();
        opencv::imgproc::cvt_color_def(&padded, &mut m, code)?;
        m
    } else {
        padded
    };
    let px = rgb.data_bytes()?;
    let plane = (w * h) as usize;
    let mut t = vec![0f32; 3 * plane];
    for (i, p) in px.chunks_exact(3).enumerate() {
        for c in 0..3 {
            t[c * plane + i] = p[c] as f32 / 255.0;
        }
    }
    Ok((t, lb))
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
