//! dora operator: runs an Ultralytics-exported YOLO model
//! (`eyerac::detector`, its component `detector::component::DetectorComponent`)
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

use dora_operator_api::{DoraOperator, DoraOutputSender, DoraStatus, Event, register_operator};
use eyerac::detector::component::DetectorComponent;
use eyerac::settings::{env, parse};
use eyerac_operator::Operator;

register_operator!(YoloOperator);

pub struct YoloOperator {
    op: Operator<DetectorComponent>,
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

impl Default for YoloOperator {
    fn default() -> Self {
        // Built even without a model: it then answers nothing, each frame a counted drop.
        let (component, line) = DetectorComponent::from_settings(env);
        eprintln!("yolo: {line}");
        let nice = match parse(&env, "YOLO_NICE", 0i32) {
            Ok(0) => None,
            Ok(n) => Some(n),
            Err(e) => {
                eprintln!("yolo: {e}; the model runs at its default priority");
                None
            }
        };
        Self { op: Operator::new("yolo", Ok(component)), nice }
    }
}

impl DoraOperator for YoloOperator {
    fn on_event(&mut self, event: &Event, sender: &mut DoraOutputSender) -> Result<DoraStatus, String> {
        if let Some(n) = self.nice.take() {
            match set_thread_nice(n) {
                Ok(()) => eprintln!("yolo: the model runs at nice {n}"),
                Err(e) => self.op.counters().dropped("nice-not-set", &e),
            }
        }
        self.op.on_event(event, sender)
    }
}
