//! The localizer as a service: pairs each accepted match result with the
//! depth frame of the same robot frame (or the nearest in time) and the
//! camera's pose at that instant, localizes the object(s) and makes the
//! task goal. It is the client side of dora's action pattern: goals go to
//! the robot node, whose statuses it relays to the gaze cursor together
//! with its own explicit failures (an aborted status naming the reason).

use std::collections::{BTreeMap, VecDeque};

use super::{Iso, Localization, LocalizeError, RgbdGeometry, iso_of_pose, localize, pose_of_iso};
use crate::catalog::Catalog;
use crate::schema::{ArmState, CameraInfo, DepthImage, FrameRef, GoalState, GoalStatus, MatchResult, ObjectRole, PointCloud, TaskGoal, Vector3, goal_id_for};

pub use super::config::ServiceConfig;
pub use crate::transforms::parse_pose6;

#[derive(Debug, Clone, PartialEq)]
pub enum Output {
    Goal(TaskGoal),
    Status(GoalStatus),
}

struct Waiting {
    task: String,
    primary: Localization,
    frame: FrameRef,
    since: f64,
    deadline_host: f64,
}

pub struct LocalizerService {
    cfg: ServiceConfig,
    catalog: Catalog,
    depth: VecDeque<DepthImage>,
    camera: Option<(CameraInfo, RgbdGeometry)>,
    arm: VecDeque<ArmState>,
    waiting: BTreeMap<u64, Waiting>,
    /// Selections already answered (goal or failure): later results for
    /// them are duplicates.
    answered: VecDeque<u64>,
    pub drops: crate::component::Drops,
    /// The last localization, for logs and benchmarks.
    pub last: Option<Localization>,
}

const ANSWERED_KEPT: usize = 256;

impl LocalizerService {
    /// From its settings (`EYERAC_CATALOG`, `EYERAC_WORKSPACE_M`,
    /// `LOCALIZER_*`: nodes/localizer's README table), with the lines that
    /// say what it runs by.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<(Self, Vec<String>), crate::component::StartError> {
        let s = crate::settings::Settings::new(get);
        let (path, warning) = crate::catalog::path_from(&s);
        let cfg = ServiceConfig::read(&s)?;
        let catalog = Catalog::load(std::path::Path::new(&path))?;
        let pose_from = if cfg.ee_from_camera.is_some() { "arm_state × LOCALIZER_HAND_EYE" } else { "camera_info.base_from_camera" };
        let mut lines: Vec<String> = warning.into_iter().collect();
        lines.push(format!("catalog {path}, frame {:?}, camera pose from {pose_from}", cfg.frame_id));
        Ok((Self::new(cfg, catalog), lines))
    }

    /// The settings it reads.
    pub fn settings() -> Vec<crate::settings::Declared> {
        crate::settings::declared_by(|s| (crate::catalog::path_from(s), ServiceConfig::read(s)))
    }

    pub fn new(cfg: ServiceConfig, catalog: Catalog) -> Self {
        Self { cfg, catalog, depth: VecDeque::new(), camera: None, arm: VecDeque::new(), waiting: BTreeMap::new(), answered: VecDeque::new(), drops: Default::default(), last: None }
    }

    pub fn config(&self) -> &ServiceConfig {
        &self.cfg
    }

    fn drop(&mut self, kind: &'static str, detail: String) {
        self.drops.record(kind, detail);
    }

    pub fn on_camera_info(&mut self, c: CameraInfo) {
        // Sent every frame; the geometry is rebuilt only when the model changes.
        if self.camera.as_ref().is_some_and(|(old, _)| CameraInfo { timestamp: c.timestamp, ..old.clone() } == c) {
            return;
        }
        match RgbdGeometry::from_camera_info(&c) {
            Ok(g) => self.camera = Some((c, g)),
            Err(e) => self.drop("bad-camera-info", e.to_string()),
        }
    }

    pub fn on_depth(&mut self, d: DepthImage) {
        if let Err(e) = d.validate() {
            return self.drop("bad-depth", e.to_string());
        }
        self.depth.push_back(d);
        while self.depth.len() > self.cfg.depth_buffer {
            self.depth.pop_front();
        }
    }

    pub fn on_arm_state(&mut self, a: ArmState) {
        if a.frame_id != self.cfg.frame_id {
            return self.drop("arm-frame", format!("arm state in frame {:?}, goals are in {:?}", a.frame_id, self.cfg.frame_id));
        }
        if let Err(e) = iso_of_pose(&a.ee_pose) {
            return self.drop("bad-arm-state", e.to_string());
        }
        self.arm.push_back(a);
        while self.arm.len() > self.cfg.arm_buffer {
            self.arm.pop_front();
        }
    }

    /// The robot's report on a goal, relayed to the gaze cursor.
    pub fn on_goal_status(&mut self, g: GoalStatus) -> Vec<Output> {
        vec![Output::Status(g)]
    }

    fn abort(&mut self, selection_id: u64, reason: String, now: f64) -> Vec<Output> {
        self.answer(selection_id);
        self.waiting.remove(&selection_id);
        self.drop("localization-failed", format!("selection {selection_id}: {reason}"));
        vec![Output::Status(GoalStatus { goal_id: goal_id_for(selection_id), status: GoalState::Aborted, message: format!("localizer: {reason}"), timestamp: now })]
    }

    fn answer(&mut self, selection_id: u64) {
        self.answered.push_back(selection_id);
        while self.answered.len() > ANSWERED_KEPT {
            self.answered.pop_front();
        }
    }

    /// The depth frame of `frame`: same camera and index, else the nearest
    /// in device time within the skew bound.
    fn depth_for(&self, frame: &FrameRef) -> Option<&DepthImage> {
        let same = |d: &&DepthImage| d.frame.camera_id == frame.camera_id;
        self.depth.iter().filter(same).find(|d| d.frame.frame_index == frame.frame_index).or_else(|| {
            self.depth
                .iter()
                .filter(same)
                .map(|d| ((d.frame.timestamp - frame.timestamp).abs(), d))
                .filter(|(dt, _)| *dt <= self.cfg.max_depth_skew_s)
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|(_, d)| d)
        })
    }

    /// `base_from_camera` (the colour camera's) at the instant of `frame`.
    fn camera_pose(&self, frame: &FrameRef) -> Result<Iso, String> {
        match (&self.cfg.ee_from_camera, &self.camera) {
            (Some(ee_from_camera), _) => {
                let (dt, a) =
                    self.arm.iter().map(|a| ((a.timestamp - frame.host_timestamp).abs(), a)).min_by(|a, b| a.0.total_cmp(&b.0)).ok_or("no arm state received (needed with LOCALIZER_HAND_EYE)")?;
                if dt > self.cfg.max_arm_skew_s {
                    return Err(format!("no arm state within {:.0} ms of the robot frame (nearest {:.0} ms)", self.cfg.max_arm_skew_s * 1e3, dt * 1e3));
                }
                let base_from_ee = iso_of_pose(&a.ee_pose).map_err(|e| e.to_string())?;
                Ok(base_from_ee * ee_from_camera)
            }
            (None, Some((info, _))) => match &info.base_from_camera {
                Some(p) => iso_of_pose(p).map_err(|e| format!("camera_info base_from_camera: {e}")),
                None => Err("no camera pose: the camera reports none and LOCALIZER_HAND_EYE is not set".into()),
            },
            (None, None) => Err("no camera_info received".into()),
        }
    }

    fn locate(&self, m: &MatchResult) -> Result<Localization, String> {
        let (bbox, _) = m.object.as_ref().map_err(|e| format!("rejected by the matcher: {e}"))?;
        let (_, geom) = self.camera.as_ref().ok_or("no camera_info received")?;
        let depth = self.depth_for(&m.robot_frame).ok_or_else(|| format!("no depth frame for robot frame {} (within {:.0} ms)", m.robot_frame.frame_index, self.cfg.max_depth_skew_s * 1e3))?;
        let pose = self.camera_pose(&m.robot_frame)?;
        if bbox.label.is_empty() {
            return Err("matched box has no class label".into());
        }
        localize(geom, depth, bbox, m.card.as_ref(), &pose, &self.cfg.localizer).map_err(|e: LocalizeError| format!("{} {}: {e}", m.role.as_str(), bbox.label))
    }

    pub fn on_match_result(&mut self, m: &MatchResult, now: f64) -> Vec<Output> {
        let id = m.selection_id;
        if self.answered.contains(&id) {
            self.drop("duplicate-result", format!("selection {id}: already answered"));
            return Vec::new();
        }
        if m.object.is_err() {
            // The matcher's rejection reaches the gaze cursor directly; a
            // two-object task without its second object sends nothing.
            if self.waiting.remove(&id).is_some() {
                self.answer(id);
                self.drop("secondary-rejected", format!("selection {id}: second object not matched"));
            }
            return Vec::new();
        }
        if !(now <= m.deadline_host) {
            // The user has been told this selection is over (or it never had a deadline).
            return self.abort(id, format!("expired {:.1} s before it could be located", now - m.deadline_host), now);
        }
        let Some(task) = self.catalog.task(&m.task).cloned() else {
            return self.abort(id, format!("task {:?} is not in the catalog", m.task), now);
        };
        let loc = match self.locate(m) {
            Ok(l) => l,
            Err(e) => return self.abort(id, e, now),
        };
        let t = loc.target.translation.vector;
        if let Some(why) = self.cfg.workspace.outside([t.x, t.y, t.z]) {
            self.drop("outside-workspace", format!("selection {id}: {why}"));
            return self.abort(id, why, now);
        }
        let class = m.object.as_ref().map(|(b, _)| b.label.as_str()).unwrap_or_default();
        if let Some(why) = self.catalog.implausible(class, &loc.measured()) {
            self.drop("implausible-size", format!("selection {id}: {why}"));
            return self.abort(id, format!("{why}: the wrong thing was measured"), now);
        }
        self.last = Some(loc.clone());
        match (m.role, task.secondary.is_some()) {
            (ObjectRole::Primary, false) => {
                self.answer(id);
                vec![Output::Goal(self.goal(id, &m.task, &loc, None, &m.robot_frame, m.deadline_host))]
            }
            (ObjectRole::Primary, true) => {
                self.waiting.insert(id, Waiting { task: m.task.clone(), primary: loc, frame: m.robot_frame.clone(), since: now, deadline_host: m.deadline_host });
                Vec::new()
            }
            (ObjectRole::Secondary, _) => {
                let Some(w) = self.waiting.remove(&id) else {
                    self.drop("secondary-without-primary", format!("selection {id}: secondary result without a located primary"));
                    return Vec::new();
                };
                let gap = (w.primary.target.translation.vector - loc.target.translation.vector).norm();
                if gap < self.cfg.min_secondary_distance_m {
                    return self.abort(id, format!("the second object is the first one ({:.0} mm apart)", gap * 1e3), now);
                }
                self.answer(id);
                vec![Output::Goal(self.goal(id, &w.task, &w.primary, Some(&loc), &w.frame, w.deadline_host.min(m.deadline_host)))]
            }
        }
    }

    /// Two-object tasks whose second result never came.
    pub fn tick(&mut self, now: f64) -> Vec<Output> {
        let late: Vec<u64> = self.waiting.iter().filter(|(_, w)| now - w.since > self.cfg.secondary_wait_s).map(|(k, _)| *k).collect();
        late.into_iter().flat_map(|id| self.abort(id, "no result for the second object".into(), now)).collect()
    }

    fn goal(&self, id: u64, task: &str, primary: &Localization, secondary: Option<&Localization>, frame: &FrameRef, deadline_host: f64) -> TaskGoal {
        let stride = primary.points.len().div_ceil(self.cfg.max_cloud_points).max(1);
        let pts: Vec<[f32; 3]> = primary.points.iter().step_by(stride).map(|p| [p.x as f32, p.y as f32, p.z as f32]).collect();
        TaskGoal {
            goal_id: goal_id_for(id),
            selection_id: id,
            task: task.into(),
            frame_id: self.cfg.frame_id.clone(),
            target: pose_of_iso(&primary.target),
            extent: Vector3 { x: primary.extent.x, y: primary.extent.y, z: primary.extent.z },
            points: PointCloud::from_points(&pts),
            secondary_target: secondary.map(|s| pose_of_iso(&s.target)),
            timestamp: frame.host_timestamp,
            deadline_host,
        }
    }
}

/// The localizer node's inputs: `match_result`, `depth`, `camera_info`,
/// `arm_state`, `goal_status` (the robot's, relayed), `tick`; outputs
/// `goal` and `goal_status`.
impl crate::component::Component for LocalizerService {
    fn name(&self) -> &'static str {
        "localizer"
    }

    fn on_input(&mut self, input: &str, data: &dyn arrow_array::Array, now: f64) -> Result<crate::component::Reaction, crate::component::Dropped> {
        use crate::component::{Dropped, Reaction};
        use crate::schema::Message;
        let bad = |e: crate::schema::SchemaError| Dropped::bad_input(input, e);
        let outputs = match input {
            "match_result" => self.on_match_result(&MatchResult::from_arrow(data).map_err(bad)?, now),
            "depth" => {
                self.on_depth(DepthImage::from_arrow(data).map_err(bad)?);
                Vec::new()
            }
            "camera_info" => {
                self.on_camera_info(CameraInfo::from_arrow(data).map_err(bad)?);
                Vec::new()
            }
            "arm_state" => {
                self.on_arm_state(ArmState::from_arrow(data).map_err(bad)?);
                Vec::new()
            }
            "goal_status" => self.on_goal_status(GoalStatus::from_arrow(data).map_err(bad)?),
            "tick" => self.tick(now),
            other => return Err(Dropped::bad_input(other, "unexpected input")),
        };
        let mut r = Reaction::default();
        for o in outputs {
            match &o {
                Output::Goal(g) => {
                    let p = &g.target.position;
                    r.log.push(format!("goal {} {} at [{:.3}, {:.3}, {:.3}] ({} points)", g.goal_id, g.task, p.x, p.y, p.z, g.points.width));
                    r.send("goal", g);
                }
                Output::Status(s) => r.send("goal_status", s),
            }
        }
        self.drops.take_into(&mut r);
        Ok(r)
    }
}
