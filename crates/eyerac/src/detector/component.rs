//! The YOLO detector as a dataflow component (`operators/yolo`): each
//! `image` detected — in the region around the latest `fixation` where one
//! is set, on demand where a `trigger` is wired — and answered on
//! `detections`. A model that could not be loaded (or a bad setting) is a
//! state, not a crash: every frame is then a counted `model-not-loaded`
//! drop, so the operator does not crash-loop under a restart policy and the
//! gaze cursor tells the user the detector is not answering.

use arrow_array::Array;

use super::{Detector, DetectorConfig, GazeRegion, OnDemand, check_names};
use crate::component::{Component, Dropped, Reaction};
use crate::schema::{Detections, Fixation, Image, Message};
use crate::settings::{flag, number, parse};

struct Loaded {
    detector: Detector,
    region: Option<GazeRegion>,
    on_demand: Option<OnDemand>,
}

pub struct DetectorComponent {
    loaded: Result<Loaded, String>,
}

impl DetectorComponent {
    /// From the `YOLO_*` settings (operators/yolo/README.md): the model
    /// loaded, its classes checked against `YOLO_CATALOG`'s pictograms where
    /// set. Never fails: the line to log says what it runs, or why it
    /// cannot.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> (Self, String) {
        match load(&get) {
            Ok(l) => {
                let (d, region, on_demand) = (&l.detector, &l.region, &l.on_demand);
                let line = format!("{} — {} classes, input {}x{}, {:?}, region {region:?}, on demand {on_demand:?}", d.model_name, d.names.len(), d.input_w, d.input_h, d.config());
                (Self { loaded: Ok(l) }, line)
            }
            Err(e) => (Self { loaded: Err(e.clone()) }, format!("cannot start: {e}")),
        }
    }

    pub fn is_loaded(&self) -> bool {
        self.loaded.is_ok()
    }

    fn detect(l: &mut Loaded, data: &dyn Array, now: f64, r: &mut Reaction) -> Result<(), Dropped> {
        if l.on_demand.as_mut().is_some_and(|d| !d.wants(now)) {
            // Nobody is about to decide: this frame is not needed.
            r.event("frame-not-needed");
            return Ok(());
        }
        let image = Image::from_arrow(data).map_err(|e| Dropped::bad_input("image", e))?;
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

fn load(get: &impl Fn(&str) -> Option<String>) -> Result<Loaded, String> {
    let d = DetectorConfig::default();
    let s = |e: crate::settings::SettingError| e.to_string();
    let cfg = DetectorConfig {
        model: get("YOLO_MODEL").ok_or("YOLO_MODEL is not set")?.into(),
        confidence: number(get, "YOLO_CONFIDENCE", d.confidence).map_err(s)?,
        class_confidence: match get("YOLO_CLASS_CONFIDENCE") {
            Some(v) => super::parse_class_confidence(&v).map_err(s)?,
            None => Vec::new(),
        },
        iou: number(get, "YOLO_IOU", d.iou).map_err(s)?,
        max_detections: parse(get, "YOLO_MAX_DETECTIONS", d.max_detections).map_err(s)?,
        threads: parse(get, "YOLO_THREADS", d.threads).map_err(s)?,
        spinning: flag(get, "YOLO_SPINNING", d.spinning).map_err(s)?,
    };
    let detector = Detector::load(cfg).map_err(|e| e.to_string())?;
    if let Some(path) = get("YOLO_CATALOG") {
        let catalog = crate::catalog::Catalog::load(std::path::Path::new(&path)).map_err(|e| e.to_string())?;
        check_names(&detector.config().model, &detector.names, &catalog.pictogram_classes()).map_err(|e| e.to_string())?;
    }
    let roi_px: u32 = parse(get, "YOLO_ROI_PX", 0).map_err(s)?;
    let region = if roi_px > 0 { Some(GazeRegion::new(roi_px, number(get, "YOLO_ROI_MAX_AGE_S", 1.0f64).map_err(s)?)) } else { None };
    let hold_s = number(get, "YOLO_TRIGGER_HOLD_S", 0.0f64).map_err(s)?;
    let on_demand = if hold_s != 0.0 { Some(OnDemand::new(hold_s, number(get, "YOLO_IDLE_PERIOD_S", 0.25f64).map_err(s)?).map_err(s)?) } else { None };
    Ok(Loaded { detector, region, on_demand })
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
