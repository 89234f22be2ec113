//! The YOLO detector as a dataflow component (`operators/yolo`): each
//! `image` detected — in the region around the latest `fixation` where one
//! is set, on demand where a `trigger` is wired — and answered on
//! `detections`. A model that could not be loaded (or a bad setting) is a
//! state, not a crash: every frame is then a counted `model-not-loaded`
//! drop, so the operator does not crash-loop under a restart policy and the
//! gaze cursor tells the user the detector is not answering.

use arrow_array::Array;

use super::{Detector, DetectorConfig, FreshFrames, GazeRegion, OnDemand, check_names};
use crate::component::{Component, Dropped, Reaction};
use crate::schema::{Detections, Fixation, Image, Message};
use crate::settings::{Declared, SettingError, Settings};

struct Loaded {
    detector: Detector,
    region: Option<GazeRegion>,
    on_demand: Option<OnDemand>,
    fresh: Option<FreshFrames>,
}

pub struct DetectorComponent {
    loaded: Result<Loaded, String>,
    nice: Option<i32>,
}

impl DetectorComponent {
    /// From the `YOLO_*` settings (operators/yolo/README.md): the model
    /// loaded, its classes checked against `YOLO_CATALOG`'s pictograms where
    /// set. Never fails: the line to log says what it runs, or why it
    /// cannot.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> (Self, String) {
        match load(&get) {
            Ok((l, nice)) => {
                let (d, region, on_demand, fresh) = (&l.detector, &l.region, &l.on_demand, &l.fresh);
                let line =
                    format!("{} — {} classes, input {}x{}, {:?}, region {region:?}, on demand {on_demand:?}, fresh frames {fresh:?}", d.model_name, d.names.len(), d.input_w, d.input_h, d.config());
                (Self { loaded: Ok(l), nice: (nice != 0).then_some(nice) }, line)
            }
            Err(e) => (Self { loaded: Err(e.clone()), nice: None }, format!("cannot start: {e}")),
        }
    }

    /// The settings it reads (operators/yolo's README table).
    pub fn settings() -> Vec<Declared> {
        crate::settings::declared_by(read)
    }

    /// `YOLO_NICE`, once: for the thread that delivers events (the one that
    /// runs the model), to apply on its first event.
    pub fn take_nice(&mut self) -> Option<i32> {
        self.nice.take()
    }

    pub fn is_loaded(&self) -> bool {
        self.loaded.is_ok()
    }

    fn detect(l: &mut Loaded, data: &dyn Array, now: f64, r: &mut Reaction) -> Result<(), Dropped> {
        let image = Image::from_arrow(data).map_err(|e| Dropped::bad_input("image", e))?;
        if l.fresh.as_mut().is_some_and(|f| !f.wants(image.frame.host_timestamp, now)) {
            // It waited behind the last run; a newer frame waits behind it.
            r.event("frame-stale");
            return Ok(());
        }
        if l.on_demand.as_mut().is_some_and(|d| !d.wants(now)) {
            // Nobody is about to decide: this frame is not needed.
            r.event("frame-not-needed");
            return Ok(());
        }
        let model = l.detector.model_name.clone();
        let answer = |found: Vec<_>| {
            let (boxes, class_ids) = found.into_iter().unzip();
            Detections { boxes, class_ids, frame: image.frame.clone(), image_width: image.width, image_height: image.height, model }
        };
        let roi = match &mut l.region {
            None => None,
            Some(region) => match region.region(image.width, image.height, now) {
                Some(roi) => Some(roi),
                None => {
                    // Nobody looks: nothing to select, so nothing to detect;
                    // still an answer, so the gaze cursor hears the detector.
                    r.event("no-recent-gaze");
                    r.send("detections", &answer(Vec::new()));
                    return Ok(());
                }
            },
        };
        let found = l.detector.detect_in(&image, roi).map_err(|e| Dropped { kind: "rejected-image", why: format!("frame {}: {e}", image.frame.frame_index) })?;
        r.send("detections", &answer(found));
        Ok(())
    }
}

/// What the settings ask for, read before anything is loaded (so that
/// listing them needs no model).
struct Asked {
    cfg: DetectorConfig,
    catalog: Option<String>,
    roi_px: u32,
    roi_max_age_s: f64,
    hold_s: f64,
    idle_period_s: f64,
    max_frame_wait_s: f64,
    nice: i32,
}

fn read(s: &Settings) -> Result<Asked, SettingError> {
    let d = DetectorConfig::default();
    let cfg = DetectorConfig {
        model: s.required("YOLO_MODEL", "the ONNX file (its model card beside it: models/README.md)")?.into(),
        confidence: s.number("YOLO_CONFIDENCE", d.confidence, "the threshold (the model card's `threshold.confidence`)")?,
        class_confidence: s
            .custom("YOLO_CLASS_CONFIDENCE", "class=threshold,…", "none", "per class, e.g. `stop=0.25` (the card's `threshold.per_class`)", super::parse_class_confidence)?
            .unwrap_or_default(),
        iou: s.number("YOLO_IOU", d.iou, "non-maximum suppression's overlap")?,
        max_detections: s.integer("YOLO_MAX_DETECTIONS", d.max_detections, "boxes per frame at most")?,
        threads: s.integer("YOLO_THREADS", d.threads, "ONNX Runtime's threads (`dataflow.yml`: 1 each; two detectors and the chain share two cores)")?,
        spinning: s.flag("YOLO_SPINNING", d.spinning, "let ONNX Runtime's threads spin between runs (its own default; here they sleep, leaving the cores to the chain)")?,
    };
    Ok(Asked {
        cfg,
        catalog: s.optional("YOLO_CATALOG", "a task catalog: the model's classes must be its pictograms, in order"),
        roi_px: s.integer("YOLO_ROI_PX", 0, "0: the whole frame; else the square of this side around the latest `fixation`")?,
        roi_max_age_s: s.number("YOLO_ROI_MAX_AGE_S", 1.0, "no fixation this recent: the model is not run and the frame is answered with no boxes")?,
        hold_s: s.number(
            "YOLO_TRIGGER_HOLD_S",
            0.0,
            "0: every frame; else every frame for this long after each `trigger`, one every `YOLO_IDLE_PERIOD_S` otherwise (skipped frames counted `frame-not-needed`, never answered with an empty list)",
        )?,
        idle_period_s: s.number("YOLO_IDLE_PERIOD_S", 0.25, "between triggers; under the gaze cursor's fault timeout, so it still hears the detector")?,
        max_frame_wait_s: s.number(
            "YOLO_MAX_FRAME_WAIT_S",
            0.0,
            "0: every frame run; else a frame whose age at its turn is this much over the least of the last 30 frames' is passed over (counted `frame-stale`, at most two in a row): it waited behind the last run, a newer one waits behind it",
        )?,
        nice: s.integer("YOLO_NICE", 0, "the thread that runs the model at this nice value (`dataflow.yml`: 10 for the object detector; never the pictogram detector, which carries the stop)")?,
    })
}

fn load(get: &impl Fn(&str) -> Option<String>) -> Result<(Loaded, i32), String> {
    let a = read(&Settings::new(get)).map_err(|e| e.to_string())?;
    let detector = Detector::load(a.cfg).map_err(|e| e.to_string())?;
    if let Some(path) = a.catalog {
        let catalog = crate::catalog::Catalog::load(std::path::Path::new(&path)).map_err(|e| e.to_string())?;
        check_names(&detector.config().model, &detector.names, &catalog.pictogram_classes()).map_err(|e| e.to_string())?;
    }
    let region = (a.roi_px > 0).then(|| GazeRegion::new(a.roi_px, a.roi_max_age_s));
    let on_demand = if a.hold_s != 0.0 { Some(OnDemand::new(a.hold_s, a.idle_period_s).map_err(|e| e.to_string())?) } else { None };
    let fresh = if a.max_frame_wait_s != 0.0 { Some(FreshFrames::new(a.max_frame_wait_s).map_err(|e| e.to_string())?) } else { None };
    Ok((Loaded { detector, region, on_demand, fresh }, a.nice))
}

/// Inputs `image` (detected), `fixation` and `trigger` (optional); output
/// `detections`.
impl Component for DetectorComponent {
    fn name(&self) -> &'static str {
        "yolo"
    }

    fn on_input(&mut self, input: &str, data: &dyn Array, now: f64) -> Result<Reaction, Dropped> {
        let mut r = Reaction::default();
        match (input, self.loaded.as_mut()) {
            ("image", Err(why)) => return Err(Dropped { kind: "model-not-loaded", why: why.clone() }),
            ("image", Ok(l)) => Self::detect(l, data, now, &mut r)?,
            ("fixation", Ok(Loaded { region: Some(region), .. })) => {
                let f = Fixation::from_arrow(data).map_err(|e| Dropped::bad_input(input, e))?;
                if !region.on_gaze([f.norm_x, f.norm_y], f.host_timestamp) {
                    return Err(Dropped { kind: "invalid-fixation", why: format!("fixation {}: position ({}, {})", f.id, f.norm_x, f.norm_y) });
                }
            }
            ("trigger", Ok(Loaded { on_demand: Some(d), .. })) => {
                if !d.trigger(now) {
                    return Err(Dropped { kind: "invalid-trigger", why: "host clock not finite".into() });
                }
            }
            // Wired but not used by these settings (or no model to use it).
            ("fixation" | "trigger", _) => {}
            (other, _) => return Err(Dropped::bad_input(other, "unexpected input")),
        }
        Ok(r)
    }
}
