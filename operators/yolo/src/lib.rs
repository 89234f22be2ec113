//! dora operator: runs an Ultralytics-exported YOLO model
//! (`eyerac::detector`, its component `detector::component::DetectorComponent`)
//! on each `image` (Image, bgr8/rgb8) and sends `detections` (Detections of
//! that frame, boxes in its pixels, class names from the model).
//!
//! Settings (`env:` of its runtime node): declared in
//! `DetectorComponent::settings`, the README's table. The model is loaded
//! when the operator starts. A missing or malformed one (or a bad setting)
//! is reported then, and the operator stays alive answering nothing, every
//! frame a counted `model-not-loaded` drop: it does not crash-loop under a
//! restart policy, and the gaze cursor tells the user the detector is not
//! answering.

use dora_operator_api::{DoraOperator, DoraOutputSender, DoraStatus, Event, register_operator};
use eyerac::detector::component::DetectorComponent;
use eyerac::settings::env;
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
        let (mut component, line) = DetectorComponent::from_settings(env);
        eprintln!("yolo: {line}");
        let nice = component.take_nice();
        Self { op: Operator::built("yolo", component), nice }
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
