//! Fuzzing in process: ten thousand mutated messages of each type a node
//! or operator takes (eyerac_evaluation::fuzz), decoded and, where they
//! decode, handed to the library code that consumes them (gaze cursor,
//! matcher service, localizer, reference arm). No input may panic; every
//! one is either accepted or an error.

use std::panic::{AssertUnwindSafe, catch_unwind};

use arrow_array::Array;
use eyerac::schema::*;
use eyerac_evaluation::fuzz::{mutated, rng, samples};

const PER_TYPE: usize = 10_000;

/// The library code that consumes each message, fed one decoded message.
struct Consumers {
    cursor: eyerac::gaze_cursor::GazeCursor,
    matcher: eyerac::matcher::service::MatcherService,
    localizer: eyerac::localizer::service::LocalizerService,
    arm: eyerac::robot::SimArm,
}

impl Consumers {
    fn new() -> Self {
        let cat = eyerac::catalog::Catalog::load(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../config/tasks.yml")).unwrap();
        Self {
            cursor: eyerac::gaze_cursor::GazeCursor::new(Default::default(), cat.clone()).unwrap(),
            matcher: eyerac::matcher::service::MatcherService::new(Default::default()),
            localizer: eyerac::localizer::service::LocalizerService::new(Default::default(), cat),
            arm: eyerac::robot::SimArm::new(Default::default()),
        }
    }

    /// Decodes `a` as `kind` and hands it on; whether it decoded.
    fn feed(&mut self, kind: &str, a: &dyn Array, now: f64) -> bool {
        macro_rules! decoded {
            ($t:ty) => {
                match <$t>::from_arrow(a) {
                    Ok(m) => m,
                    Err(_) => return false,
                }
            };
        }
        match kind {
            "Image" => {
                let m = decoded!(Image);
                let _ = m.validate();
                self.cursor.on_world_image(m.clone(), now);
                self.matcher.on_robot_image(m.clone(), now);
                let _ = self.matcher.on_cutout_ahead(m);
            }
            "DepthImage" => {
                let m = decoded!(DepthImage);
                let _ = m.validate();
                let _ = m.raw_at(1, 1);
                self.localizer.on_depth(m);
            }
            "CameraInfo" => self.localizer.on_camera_info(decoded!(CameraInfo)),
            "Detections" => {
                let m = decoded!(Detections);
                self.cursor.on_detections(m.clone(), now);
                self.matcher.on_robot_detections(m, now);
            }
            "Fixation" => {
                self.cursor.on_fixation(decoded!(Fixation), now);
            }
            "Selection" => {
                self.matcher.on_selection(decoded!(Selection), now);
            }
            "MatchResult" => {
                let m = decoded!(MatchResult);
                self.cursor.on_match_result(&m, now);
                self.localizer.on_match_result(&m, now);
            }
            "TaskGoal" => {
                let m = decoded!(TaskGoal);
                let _ = m.points.to_points();
                self.arm.on_goal(&m, now);
            }
            "ArmState" => self.localizer.on_arm_state(decoded!(ArmState)),
            "GoalStatus" => {
                let m = decoded!(GoalStatus);
                self.cursor.on_goal_status(&m, now);
                self.localizer.on_goal_status(m);
            }
            "GoalCancel" => {
                self.arm.on_cancel(&decoded!(GoalCancel), now);
            }
            "Heartbeat" => {
                self.arm.on_heartbeat(&decoded!(Heartbeat), now);
            }
            "Gaze" => {
                self.cursor.on_gaze(&decoded!(Gaze), now);
            }
            other => panic!("no consumer for {other}"),
        }
        self.cursor.tick(now);
        self.matcher.tick(now);
        self.localizer.tick(now);
        self.arm.tick(now);
        true
    }
}

#[test]
fn ten_thousand_mutated_messages_of_each_type_never_panic_a_consumer() {
    let mut rng = rng(0xF0_22);
    let mut c = Consumers::new();
    let (mut total, mut accepted, mut panics) = (0usize, 0usize, Vec::new());
    for (kind, valid) in samples() {
        assert!(c.feed(kind, valid.as_ref(), 1000.0), "the valid {kind} decodes");
        for k in 0..PER_TYPE {
            let a = mutated(&valid, k, &mut rng);
            total += 1;
            let now = 1000.0 + k as f64 * 0.01;
            match catch_unwind(AssertUnwindSafe(|| c.feed(kind, a.as_ref(), now))) {
                Ok(true) => accepted += 1,
                Ok(false) => {}
                Err(_) => {
                    panics.push(format!("{kind} #{k}: {:?}", a.data_type()));
                    c = Consumers::new();
                }
            }
        }
    }
    eprintln!("fuzz: {total} messages, {accepted} decoded and consumed, {} rejected, {} panics", total - accepted, panics.len());
    assert!(panics.is_empty(), "{} panics, first: {:?}", panics.len(), &panics[..panics.len().min(5)]);
    assert!(accepted > 0 && accepted < total, "the mutations both keep and break messages");
}
