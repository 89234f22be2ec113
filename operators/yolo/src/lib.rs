//! dora operator: runs an Ultralytics-exported YOLO model (`eyerac::detector`)
//! on each `image` (Image, bgr8/rgb8) and sends `detections` (Detections of
//! that frame, boxes in its pixels, class names from the model).
//!
//! Settings (`env:` of its runtime node): `YOLO_MODEL` (path, required),
//! `YOLO_CONFIDENCE` (0.5), `YOLO_CLASS_CONFIDENCE` (per class, e.g.
//! `stop=0.4`: the model card's per-class thresholds), `YOLO_IOU` (0.45), `YOLO_MAX_DETECTIONS` (100),
//! `YOLO_THREADS` (2), `YOLO_SPINNING` (false: ONNX Runtime's threads
//! sleep between runs rather than spin, leaving the cores to the chain),
//! `YOLO_TRIGGER_HOLD_S` (0: off; with the optional `trigger` input wired
//! — any message, e.g. the gaze cursor's `cutout_ahead`, sent while a dwell
//! runs — every frame is detected for this long after each trigger, and
//! otherwise one frame every `YOLO_IDLE_PERIOD_S`, 0.25, so that the gaze
//! cursor still hears the detector; the frames skipped are counted
//! `frame-not-needed` and answered with nothing, never with an empty list),
//! `YOLO_NICE` (0: the thread that runs the model at this nice value, so
//! that on a loaded host the decision's nodes come first; never on the
//! pictogram detector, which carries the stop), `YOLO_CATALOG` (a task catalog: the model's classes
//! must be its pictograms, in order), `YOLO_ROI_PX` (0: the whole frame;
//! else detect on a square of this side around the latest `fixation`, an
//! optional input; while none is younger than `YOLO_ROI_MAX_AGE_S`, 1.0,
//! the model is not run and the frame is answered with no boxes — nobody
//! looks, so nothing can be selected, and the gaze cursor still sees the
//! detector answer: a silent detector is a lost stop path). Boxes are in
//! the whole frame's pixels either way. The model is loaded when the
//! operator starts. A missing or malformed one (or a bad setting) is
//! reported then, and the operator stays alive answering nothing, every
//! frame a counted `model-not-loaded` drop: it does not crash-loop under a
//! restart policy, and the gaze cursor tells the user the detector is not
//! answering.

use arrow_array::Array;
use dora_operator_api::{DoraOperator, DoraOutputSender, DoraStatus, Event, register_operator};
use eyerac::detector::{Detector, DetectorConfig, GazeRegion, OnDemand, check_names};
use eyerac::pupil::clock::host_now;
use eyerac::schema::{Detections, Fixation, Image, Message};
use eyerac::settings::{env, number, parse};
use eyerac::telemetry::Counters;

register_operator!(YoloOperator);

pub struct YoloOperator {
    detector: Result<(Detector, Option<GazeRegion>, Option<OnDemand>), String>,
    counters: Counters,
    /// `YOLO_NICE`, applied on the first event (the thread that runs the
    /// model is the one that delivers events).
    nice: Option<i32>,
}

/// The calling thread at nice value `n` (Linux: nice is per thread).
fn set_thread_nice(n: i32) -> Result<(), String> {
    // SAFETY: setpriority takes plain integers and touches no memory of ours.
    let rc = unsafe { libc::setpriority(libc::PRIO_PROCESS, 0, n) };
    if rc == 0 { Ok(()) } else { Err(format!("setpriority({n}): {}", std::io::Error::last_os_error())) }
}

fn load() -> eyre::Result<(Detector, Option<GazeRegion>, Option<OnDemand>)> {
    let d = DetectorConfig::default();
    let model = std::env::var("YOLO_MODEL").map_err(|_| eyre::eyre!("YOLO_MODEL is not set"))?;
    let cfg = DetectorConfig {
        model: model.into(),
        confidence: number(&env, "YOLO_CONFIDENCE", d.confidence)?,
        class_confidence: match env("YOLO_CLASS_CONFIDENCE") {
            Some(s) => eyerac::detector::parse_class_confidence(&s)?,
            None => Vec::new(),
        },
        iou: number(&env, "YOLO_IOU", d.iou)?,
        max_detections: parse(&env, "YOLO_MAX_DETECTIONS", d.max_detections)?,
        threads: parse(&env, "YOLO_THREADS", d.threads)?,
        spinning: parse(&env, "YOLO_SPINNING", d.spinning)?,
    };
    let det = Detector::load(cfg)?;
    if let Ok(path) = std::env::var("YOLO_CATALOG") {
        let catalog = eyerac::catalog::Catalog::load(std::path::Path::new(&path))?;
        check_names(&det.config().model, &det.names, &catalog.pictogram_classes())?;
    }
    let roi_px: u32 = parse(&env, "YOLO_ROI_PX", 0)?;
    let region = (roi_px > 0).then(|| number(&env, "YOLO_ROI_MAX_AGE_S", 1.0f64).map(|age| GazeRegion::new(roi_px, age))).transpose()?;
    let hold_s = number(&env, "YOLO_TRIGGER_HOLD_S", 0.0f64)?;
    let on_demand = (hold_s != 0.0).then(|| OnDemand::new(hold_s, number(&env, "YOLO_IDLE_PERIOD_S", 0.25f64)?)).transpose()?;
    eprintln!("yolo: {} — {} classes, input {}x{}, {:?}, region {region:?}, on demand {on_demand:?}", det.model_name, det.names.len(), det.input_w, det.input_h, det.config());
    Ok((det, region, on_demand))
}

impl Default for YoloOperator {
    fn default() -> Self {
        let detector = load().map_err(|e| e.to_string());
        if let Err(e) = &detector {
            eprintln!("yolo: cannot start: {e}");
        }
        let nice = match parse(&env, "YOLO_NICE", 0i32) {
            Ok(0) => None,
            Ok(n) => Some(n),
            Err(e) => {
                eprintln!("yolo: {e}; the model runs at its default priority");
                None
            }
        };
        Self { detector, counters: Counters::new("yolo"), nice }
    }
}

impl YoloOperator {
    fn on_fixation(&mut self, array: &dyn Array) {
        let Ok((_, Some(region), _)) = self.detector.as_mut() else { return };
        match Fixation::from_arrow(array) {
            Ok(f) if region.on_gaze([f.norm_x, f.norm_y], f.host_timestamp) => {}
            Ok(f) => self.counters.dropped("invalid-fixation", &format!("fixation {}: position ({}, {})", f.id, f.norm_x, f.norm_y)),
            Err(e) => self.counters.dropped("malformed-fixation", &e),
        }
    }

    fn detect(&mut self, array: &dyn Array) -> Result<Option<Detections>, String> {
        let (det, region, on_demand) = self.detector.as_mut().map_err(|e| e.clone())?;
        if on_demand.as_mut().is_some_and(|d| !d.wants(host_now())) {
            // Nobody is about to decide: this frame is not needed.
            self.counters.event("frame-not-needed");
            return Ok(None);
        }
        let image = match Image::from_arrow(array) {
            Ok(i) => i,
            Err(e) => {
                self.counters.dropped("malformed-image", &e);
                return Ok(None);
            }
        };
        let model = det.model_name.clone();
        let answer = |found: Vec<_>| {
            let (boxes, class_ids) = found.into_iter().unzip();
            Detections { boxes, class_ids, frame: image.frame.clone(), image_width: image.width, image_height: image.height, model: model.clone() }
        };
        let roi = match region {
            None => None,
            Some(r) => match r.region(image.width, image.height, host_now()) {
                Some(roi) => Some(roi),
                None => {
                    // Nobody looks: nothing to select, so nothing to detect.
                    self.counters.event("no-recent-gaze");
                    return Ok(Some(answer(Vec::new())));
                }
            },
        };
        match det.detect_in(&image, roi) {
            Ok(found) => Ok(Some(answer(found))),
            Err(e) => {
                self.counters.dropped("rejected-image", &format!("frame {}: {e}", image.frame.frame_index));
                Ok(None)
            }
        }
    }
}

impl DoraOperator for YoloOperator {
    fn on_event(&mut self, event: &Event, sender: &mut DoraOutputSender) -> Result<DoraStatus, String> {
        if let Some(n) = self.nice.take() {
            match set_thread_nice(n) {
                Ok(()) => eprintln!("yolo: the model runs at nice {n}"),
                Err(e) => self.counters.dropped("nice-not-set", &e),
            }
        }
        match event {
            Event::Input { id, .. } if self.detector.is_err() && !matches!(*id, "fixation" | "trigger") => {
                self.counters.received(id);
                let why = self.detector.as_ref().err().cloned().unwrap_or_default();
                self.counters.dropped("model-not-loaded", &why);
            }
            Event::Input { id, .. } if *id == "trigger" => {
                self.counters.received(id);
                if let Ok((_, _, Some(d))) = self.detector.as_mut()
                    && !d.trigger(host_now())
                {
                    self.counters.dropped("invalid-trigger", &"host clock not finite");
                }
            }
            Event::Input { id, data, .. } if *id == "fixation" => {
                self.counters.received(id);
                self.on_fixation(data.as_array().as_ref());
            }
            Event::Input { id, data, .. } => {
                self.counters.received(id);
                if let Some(d) = self.detect(data.as_array().as_ref())? {
                    sender.send("detections", d.to_arrow())?;
                    self.counters.sent("detections");
                }
            }
            Event::InputParseError { id, error } => self.counters.dropped("unparsable-input", &format!("{id}: {error}")),
            Event::Stop => {
                println!("{}", self.counters.summary_line());
                return Ok(DoraStatus::Stop);
            }
            _ => {}
        }
        if let Some(line) = self.counters.progress() {
            eprintln!("{line}");
        }
        Ok(DoraStatus::Continue)
    }
}
