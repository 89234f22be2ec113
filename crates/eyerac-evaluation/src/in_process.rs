//! The chain without dora: the library code the nodes and operators run —
//! the Capture simulator's gaze script and fixation detector, the Pupil
//! source's fixation and gaze messages, the simulated detectors, gaze cursor,
//! matcher, localizer, reference arm — stepped on a simulated clock, one
//! world frame at a time, every message handed on at once. It records the
//! decision messages as the dataflow's recorder does, so [`super::score`]
//! scores both modes alike. No transport and no waiting: its figures are
//! decisions, not latency (every `rx` is simulated time).

use crate::EvalError;
use eyerac::catalog::Catalog;
use eyerac::detector::Detector;
use eyerac::gaze_cursor::{CursorConfig, GazeCursor, Output as CursorOutput};
use eyerac::localizer::service::{LocalizerService, Output as LocalizerOutput, ServiceConfig};
use eyerac::matcher::service::MatcherService;
use eyerac::pupil::source::fixation_message;
use eyerac::robot::{ArmConfig, SimArm};
use eyerac::schema::{Detections, FrameRef, Gaze, GoalStatus, Image, MatchResult, encoding};
use eyerac_sim::capture::{FixationParams, OnlineFixationDetector, WorldCamera};
use eyerac_sim::scene::detector::SimulatedDetector;
use eyerac_sim::scene::scenario::Scenario;

use super::{Record, answered};

/// Every component's configuration, as the dataflow gives it.
pub struct Chain {
    pub cursor: CursorConfig,
    pub cursor_catalog: Catalog,
    pub matcher: MatcherService,
    pub localizer: ServiceConfig,
    pub localizer_catalog: Catalog,
    pub arm: ArmConfig,
    /// World (user) and robot frame rates, Hz.
    pub fps: f64,
    pub robot_fps: f64,
    pub gaze_hz: f64,
    pub fixation: FixationParams,
    pub pictograms: SimulatedDetector,
    pub objects: SimulatedDetector,
    /// A trained object model run on every robot frame, as the YOLO
    /// operator runs it, in place of `objects`' scene truth.
    pub object_model: Option<Detector>,
    /// World frames' camera id (the Pupil source's `PUPIL_CAMERA_ID`).
    pub world_camera_id: String,
}

/// What a run made: the records, in the order the messages were made, and
/// the selections themselves (cutouts included: a sweep matches them again).
pub struct Run {
    pub records: Vec<Record>,
    pub selections: Vec<eyerac::schema::Selection>,
    /// Host time the matcher spent deciding each selection it answered on
    /// arrival, ms, by selection id (its only cost here: no transport).
    pub matcher_wall_ms: Vec<(u64, f64)>,
}

/// Runs `s` until the first `selections` are answered or `max_seconds` of
/// scenario time have passed; `progress(selections so far, t)` after each
/// world frame.
pub fn run(s: &Scenario, chain: Chain, selections: usize, max_seconds: f64, mut progress: impl FnMut(usize, f64)) -> Result<Run, EvalError> {
    if !(chain.fps > 0.0 && chain.robot_fps > 0.0 && chain.gaze_hz > 0.0) {
        return Err(EvalError::invalid("the in-process run", "frame and gaze rates must be positive"));
    }
    let mut cursor = GazeCursor::new(chain.cursor, chain.cursor_catalog)?;
    let mut matcher = chain.matcher;
    let mut localizer = LocalizerService::new(chain.localizer, chain.localizer_catalog);
    let mut arm = SimArm::new(chain.arm);
    let mut object_model = chain.object_model;
    let mut fixations = OnlineFixationDetector::new(chain.fixation, WorldCamera::from_intrinsics(&s.head));
    let mut records = Vec::new();
    let mut made = Vec::new();
    let mut matcher_wall_ms = Vec::new();
    let (mut gaze_t, mut gaze_k) = (0.0, 0u64);
    let (mut robot_t, mut robot_index) = (0.0, 0u64);
    for index in 0u64.. {
        let t = index as f64 / chain.fps;
        if t > max_seconds {
            break;
        }
        // What each component has to hand on, routed until all is quiet.
        let (mut to_cursor, mut to_route, mut to_localizer, mut statuses): (Vec<CursorOutput>, Vec<MatchResult>, Vec<LocalizerOutput>, Vec<GoalStatus>) = Default::default();
        while gaze_t <= t {
            gaze_k += 1;
            if let Some((pos, confidence, _)) = s.gaze(gaze_t, gaze_k) {
                fixations.push_gaze(gaze_t, pos, confidence);
                // The Pupil source's gaze output, as the dataflow wires it.
                let g = Gaze { topic: "gaze.2d.01.".into(), timestamp: gaze_t, host_timestamp: gaze_t, norm_x: pos[0], norm_y: pos[1], confidence };
                to_cursor.extend(cursor.on_gaze(&g, gaze_t));
            }
            gaze_t += 1.0 / chain.gaze_hz;
        }
        // One clock for eye tracker and host here: host = Pupil time.
        if let Some(f) = fixations.on_world_frame(t) {
            let host = f.timestamp;
            to_cursor.extend(cursor.on_fixation(fixation_message(f, host), t));
        }
        let (pixels, truth) = s.render_user(index, t)?;
        let frame = FrameRef { camera_id: chain.world_camera_id.clone(), frame_index: index, timestamp: t, host_timestamp: t };
        let image = Image { width: s.head.width, height: s.head.height, encoding: encoding::BGR8.into(), data: arrow_buffer::Buffer::from_vec(pixels), frame: frame.clone() };
        to_cursor.extend(cursor.on_world_image(image, t));
        to_cursor.extend(cursor.on_detections(chain.pictograms.detect(&truth, frame), t));
        while robot_t <= t {
            let (color, depth, info) = s.robot_messages(robot_index, robot_t, robot_t)?;
            let detections = match object_model.as_mut() {
                Some(model) => trained_detections(model, &color)?,
                None => chain.objects.detect(&s.robot_truth(robot_index, robot_t), color.frame.clone()),
            };
            to_route.extend(matcher.on_robot_image(color, t));
            to_route.extend(matcher.on_robot_detections(detections, t));
            localizer.on_depth(depth);
            localizer.on_camera_info(info);
            robot_index += 1;
            robot_t = robot_index as f64 / chain.robot_fps;
        }
        let arm_state = arm.state(t);
        to_cursor.extend(cursor.on_arm_state(&arm_state, t));
        localizer.on_arm_state(arm_state);
        to_cursor.extend(cursor.tick(t));
        to_route.extend(matcher.tick(t));
        to_localizer.extend(localizer.tick(t));
        statuses.extend(arm.tick(t));
        while !(to_cursor.is_empty() && to_route.is_empty() && to_localizer.is_empty() && statuses.is_empty()) {
            for o in std::mem::take(&mut to_cursor) {
                match o {
                    CursorOutput::Selection(sel) => {
                        records.push(Record::selection(&sel, t));
                        made.push(sel.clone());
                        let (id, t0) = (sel.selection_id, std::time::Instant::now());
                        to_route.extend(matcher.on_selection(sel, t));
                        matcher_wall_ms.push((id, t0.elapsed().as_secs_f64() * 1e3));
                    }
                    CursorOutput::CutoutAhead(c) => {
                        if let Err(e) = matcher.on_cutout_ahead(c) {
                            eprintln!("in-process: a cutout ahead not described: {e}");
                        }
                    }
                    CursorOutput::Cancel(c) => statuses.extend(arm.on_cancel(&c, t)),
                    CursorOutput::Heartbeat(h) => arm.on_heartbeat(&h, t),
                    CursorOutput::Cue(c) => records.push(Record::Cue { rx: t, cue: c.kind.as_str().into(), task: c.task, text: c.text, selection_id: c.selection_id }),
                }
            }
            for m in std::mem::take(&mut to_route) {
                records.push(Record::match_result(&m, t));
                to_cursor.extend(cursor.on_match_result(&m, t));
                to_localizer.extend(localizer.on_match_result(&m, t));
            }
            for o in std::mem::take(&mut to_localizer) {
                match o {
                    LocalizerOutput::Goal(g) => {
                        records.push(Record::goal(&g, t));
                        statuses.extend(arm.on_goal(&g, t));
                    }
                    LocalizerOutput::Status(st) => {
                        records.push(Record::status(&st, t));
                        to_cursor.extend(cursor.on_goal_status(&st, t));
                    }
                }
            }
            for st in std::mem::take(&mut statuses) {
                to_localizer.extend(localizer.on_goal_status(st));
            }
        }
        let (so_far, done) = answered(&records, selections);
        progress(so_far, t);
        if done >= selections {
            break;
        }
    }
    Ok(Run { records, selections: made, matcher_wall_ms })
}

/// A trained model's boxes on `image`, as the YOLO operator sends them.
pub fn trained_detections(model: &mut Detector, image: &Image) -> Result<Detections, EvalError> {
    let (boxes, class_ids) = model.detect(image)?.into_iter().unzip();
    let name = model.config().model.display().to_string();
    Ok(Detections { boxes, class_ids, frame: image.frame.clone(), image_width: image.width, image_height: image.height, model: name })
}
