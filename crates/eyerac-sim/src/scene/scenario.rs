//! A set-up case in time: the user's head and eyes following the gaze
//! script in the user's scene, and the robot's eye-in-hand RGB-D camera in
//! the robot's scene. Everything is a deterministic function of (seed, t).

use crate::SimError;
use std::path::{Path, PathBuf};

use nalgebra as na;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use super::camera::{Camera, Iso, P3, V3, look_at, pose_from};
use super::render::{ColorEffects, Raster, depth_image, develop, raycast};
use super::rig::{self, RgbdModel};
use super::spec::{ArmSpec, ObjectLibrary, ScenarioSpec, SceneSpec};
use super::truth::{FrameTruth, GazeTruth, frame_truth, owner_name};
use super::world::{BuildOptions, Owner, World};
use arrow_buffer::Buffer;
use eyerac::catalog::Catalog;

use eyerac::schema::{CameraInfo, DepthImage, FrameRef, Image, Intrinsics, encoding};

/// Exposure of the head camera, seconds (indoor auto-exposure).
const HEAD_EXPOSURE_S: f64 = 1.0 / 60.0;
/// The head turns part of the way towards what the eyes look at.
const HEAD_FOLLOW: f64 = 0.3;
const HEAD_TURN_S: f64 = 0.35;
/// Angle of an `away` glance from the head's straight-ahead, degrees.
const AWAY_DEG: f64 = 16.0;
/// Gaze confidence while a `closed` look keeps the eyes shut: Pupil's
/// pupil detector finds no pupil and reports near 0.
pub const CLOSED_EYES_CONFIDENCE: f64 = 0.02;
/// The most frames `Prerendered` keeps: three minutes at 30 fps.
const MAX_PRERENDERED_FRAMES: u64 = 5400;

pub struct Scenario {
    pub spec: ScenarioSpec,
    pub catalog: Catalog,
    pub library: ObjectLibrary,
    pub user_world: World,
    pub robot_world: World,
    pub head: Intrinsics,
    pub rgbd: RgbdModel,
    pub base_from_ee: Iso,
    pub ee_from_camera: Iso,
    robot_raster: Raster,
    robot_depth_raster: Raster,
    /// Head-camera frames are ray-cast at this share of the resolution and
    /// scaled up (1.0 for data sets and checks; less for live simulation on
    /// two cores, where a full-resolution frame costs ~160 ms).
    pub render_scale: f64,
    /// Where a run replays pre-rendered frames (`Prerendered`): the scene's
    /// period, seconds, a whole number of gaze-script passes. Head, gaze and
    /// truth at run time `t` are those at `t` modulo it, so the frames of
    /// one period serve the whole run; None: the script runs on.
    pub loop_s: Option<f64>,
    /// Seeded phases of the head's sway (yaw, pitch).
    sway_phase: [f64; 2],
    /// The robot's view is still: its truth is computed once.
    robot_truth: FrameTruth,
}

/// One robot-camera frame.
pub struct RobotFrame {
    pub color_bgr: Vec<u8>,
    pub depth: Vec<u16>,
    pub truth: FrameTruth,
}

impl Scenario {
    pub fn load(path: &Path, repo_root: &Path) -> Result<Self, SimError> {
        let spec = ScenarioSpec::load(path)?;
        let catalog = Catalog::load(&spec.resolve(&spec.catalog))?;
        let library = ObjectLibrary::load(&spec.resolve(&spec.objects))?;
        let icons = repo_root.join("assets/icons");
        for t in spec.pictogram_tasks.values() {
            catalog.task(t).ok_or_else(|| SimError::invalid(path.display(), format!("pictogram_tasks: {t:?} is not in the catalog")))?;
        }
        let user_scene = SceneSpec::load(&spec.resolve(&spec.user.scene))?;
        let robot_scene = SceneSpec::load(&spec.resolve(&spec.robot.scene))?;
        let user_world = World::build(&user_scene, &library, &catalog, &icons, &BuildOptions { without_pictograms: false, pictogram_tasks: spec.pictogram_tasks.clone() })?;
        let robot_world = World::build(&robot_scene, &library, &catalog, &icons, &BuildOptions { without_pictograms: !spec.robot.pictograms, pictogram_tasks: spec.pictogram_tasks.clone() })?;
        for l in &spec.gaze.looks {
            resolve_target(&user_world, &l.target).map_err(|e| e.of(path.display()))?;
        }
        let head = rig::head_camera(&spec.user.camera)?;
        let rgbd = rig::d455(&spec.robot.camera)?;
        let (base_from_ee, ee_from_camera) = arm_poses(&spec);
        let color_cam = Camera::new(rgbd.color.clone(), base_from_ee * ee_from_camera);
        let depth_cam = Camera::new(rgbd.depth.clone(), color_cam.pose * rgbd.color_from_depth);
        // The robot's scene is still while it looks: cast once, develop each frame.
        let robot_raster = raycast(&robot_world, &color_cam, true);
        let robot_depth_raster = raycast(&robot_world, &depth_cam, false);
        let robot_truth = frame_truth(&robot_world, &color_cam, &robot_raster, "robot", 0, 0.0);
        let mut r = ChaCha8Rng::seed_from_u64(spec.seed ^ 0x4EAD);
        let sway_phase = [r.random_range(0.0..std::f64::consts::TAU), r.random_range(0.0..std::f64::consts::TAU)];
        Ok(Self {
            spec,
            catalog,
            library,
            user_world,
            robot_world,
            head,
            rgbd,
            base_from_ee,
            ee_from_camera,
            robot_raster,
            robot_depth_raster,
            render_scale: 1.0,
            loop_s: None,
            sway_phase,
            robot_truth,
        })
    }

    pub fn seed(&self) -> u64 {
        self.spec.seed
    }

    /// Robot colour camera (pose: colour camera → robot base).
    pub fn robot_color_camera(&self) -> Camera {
        Camera::new(self.rgbd.color.clone(), self.base_from_ee * self.ee_from_camera)
    }

    pub fn robot_depth_camera(&self) -> Camera {
        let c = self.robot_color_camera();
        Camera::new(self.rgbd.depth.clone(), c.pose * self.rgbd.color_from_depth)
    }

    /// What the RealSense node reports: intrinsics, extrinsics, depth scale
    /// and the colour camera's pose in the base frame.
    pub fn camera_info(&self, timestamp: f64) -> CameraInfo {
        self.rgbd.camera_info(Some(&self.robot_color_camera().pose), timestamp)
    }

    /// Replays the scene every `passes` passes of the gaze script, as a run
    /// at `fps` on pre-rendered frames does: the frames of one period
    /// (returned) then serve every later one. A period that is not a whole
    /// number of frames is refused: its frames would drift off the gaze.
    pub fn replay_every(&mut self, passes: u32, fps: f64) -> Result<u64, SimError> {
        let period_s = self.spec.gaze.period_s() * passes as f64;
        let frames = period_s * fps;
        if passes == 0 || !(frames >= 1.0) || (frames - frames.round()).abs() > 1e-6 {
            return Err(SimError::invalid(&self.spec.name, format!("{passes} passes of its gaze script ({period_s} s) are not a whole number of frames at {fps} fps")));
        }
        self.loop_s = Some(period_s);
        Ok(frames.round() as u64)
    }

    /// Scene time of run time `t` (see `loop_s`).
    fn scene_t(&self, t: f64) -> f64 {
        match self.loop_s {
            Some(p) if t >= 0.0 => t.rem_euclid(p),
            _ => t,
        }
    }

    /// The look active at `t` and the number of looks begun before it (visits, counting loops).
    pub fn look_at(&self, t: f64) -> Option<(usize, u64, f64)> {
        let looks = &self.spec.gaze.looks;
        let period = self.spec.gaze.period_s();
        if t < 0.0 || (!self.spec.gaze.looped && t >= period) {
            return None;
        }
        let loops = (t / period).floor();
        let mut rest = t - loops * period;
        for (i, l) in looks.iter().enumerate() {
            if rest < l.hold_s {
                return Some((i, loops as u64 * looks.len() as u64 + i as u64, t - rest));
            }
            rest -= l.hold_s;
        }
        Some((looks.len() - 1, loops as u64 * looks.len() as u64 + looks.len() as u64 - 1, t))
    }

    fn base_aim(&self) -> P3 {
        P3::from(self.spec.user.head.look_at)
    }

    /// The world point the eyes aim at during visit `visit` of look `i` (None: eyes on nothing in particular).
    fn eye_target(&self, i: usize, visit: u64) -> P3 {
        let target = &self.spec.gaze.looks[i].target;
        match resolve_target(&self.user_world, target).expect("checked at load") {
            Some(p) => p,
            // Shut eyes rest straight ahead; the head too.
            None if target == "closed" => self.base_aim(),
            None => {
                // Away: a seeded direction AWAY_DEG off straight ahead.
                let mut r = ChaCha8Rng::seed_from_u64(self.spec.seed ^ visit.wrapping_mul(0xA24B_AED4_963E_E407));
                let ang: f64 = r.random_range(0.0..std::f64::consts::TAU);
                let eye = P3::from(self.spec.user.head.eye);
                let fwd = self.base_aim() - eye;
                let rest = look_at(eye, self.base_aim());
                let off = rest.rotation * V3::new(ang.cos(), ang.sin(), 0.0) * (fwd.norm() * AWAY_DEG.to_radians().tan());
                self.base_aim() + off
            }
        }
    }

    /// Head pose (camera → world) at `t`: turns part way towards each new
    /// target (min-jerk), plus a slow seeded sway.
    pub fn head_pose(&self, t: f64) -> Iso {
        let t = self.scene_t(t);
        let eye = P3::from(self.spec.user.head.eye);
        let base = self.base_aim();
        let aim_for = |i: usize, visit: u64| base + (self.eye_target(i, visit) - base) * HEAD_FOLLOW;
        let aim = match self.look_at(t.max(0.0)) {
            Some((i, visit, start)) => {
                let cur = aim_for(i, visit);
                let prev = if visit == 0 {
                    base
                } else {
                    let n = self.spec.gaze.looks.len();
                    aim_for((i + n - 1) % n, visit - 1)
                };
                let s = ((t - start) / HEAD_TURN_S).clamp(0.0, 1.0);
                let e = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
                prev + (cur - prev) * e
            }
            None => base,
        };
        let h = &self.spec.user.head;
        let [p1, p2] = self.sway_phase;
        let w = std::f64::consts::TAU * h.sway_hz;
        let yaw = (h.sway_deg * (w * t + p1).sin()).to_radians();
        let pitch = (0.6 * h.sway_deg * (0.7 * w * t + p2).sin()).to_radians();
        look_at(eye, aim) * na::UnitQuaternion::from_euler_angles(pitch, yaw, 0.0)
    }

    pub fn head_camera(&self, t: f64) -> Camera {
        Camera::new(self.head.clone(), self.head_pose(t))
    }

    /// Gaze at `t`: normalized position (origin bottom-left; off-image
    /// allowed), confidence, and what the scenario meant. Accuracy offset
    /// fixed per visit, jitter per sample, both seeded.
    pub fn gaze(&self, t: f64, sample: u64) -> Option<([f64; 2], f64, String)> {
        let t = self.scene_t(t);
        let (i, visit, _) = self.look_at(t)?;
        let g = &self.spec.gaze;
        let cam = self.head_camera(t);
        let target = self.eye_target(i, visit);
        let px = cam.project(&target)?;
        let mut r = ChaCha8Rng::seed_from_u64(self.spec.seed ^ visit.wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let ang: f64 = r.random_range(0.0..std::f64::consts::TAU);
        let mag = g.bias_deg * r.random_range(0.7..1.3);
        let mut j = ChaCha8Rng::seed_from_u64(self.spec.seed ^ 0x6A2E ^ sample.wrapping_mul(0xD6E8_FEB8_6659_FD93));
        let n = Normal::new(0.0, g.jitter_deg.max(0.0)).expect("σ ≥ 0");
        let (dx, dy) = (mag * ang.cos() + n.sample(&mut j), mag * ang.sin() + n.sample(&mut j));
        let k = &cam.intrinsics;
        let x = px[0] + dx.to_radians().tan() * k.fx;
        let y = px[1] + dy.to_radians().tan() * k.fy;
        let confidence = if g.looks[i].target == "closed" { CLOSED_EYES_CONFIDENCE } else { g.confidence };
        Some(([x / k.width as f64, 1.0 - y / k.height as f64], confidence, g.looks[i].target.clone()))
    }

    /// The user's world-camera frame at `t`: BGR pixels and ground truth
    /// (boxes in full-resolution pixels whatever the render scale).
    pub fn render_user(&self, index: u64, t: f64) -> Result<(Vec<u8>, FrameTruth), SimError> {
        self.render_user_inner(index, t, true).map(|(bgr, truth)| (bgr, truth.expect("asked for")))
    }

    /// Pixels only: what a live simulation needs (the truth costs ~18 ms).
    pub fn render_user_pixels(&self, index: u64, t: f64) -> Result<Vec<u8>, SimError> {
        self.render_user_inner(index, t, false).map(|(bgr, _)| bgr)
    }

    fn render_user_inner(&self, index: u64, t: f64, with_truth: bool) -> Result<(Vec<u8>, Option<FrameTruth>), SimError> {
        let (bgr, truth) = self.cast_user(index, t, with_truth)?;
        Ok((self.full_resolution(std::borrow::Cow::Owned(bgr))?, truth))
    }

    /// Frame `index` at `t` as cast, at `render_scale` (not yet scaled up),
    /// and its truth where asked (boxes in full-resolution pixels).
    fn cast_user(&self, index: u64, t: f64, with_truth: bool) -> Result<(Vec<u8>, Option<FrameTruth>), SimError> {
        let full = self.head_camera(t);
        let k = self.render_scale.clamp(0.1, 1.0);
        let cam = if k < 1.0 { full.scaled(k) } else { full.clone() };
        let r = raycast(&self.user_world, &cam, true);
        // Motion blur: how far the aim point moves across the exposure.
        let aim = self.base_aim();
        let a = self.head_camera(t - HEAD_EXPOSURE_S / 2.0).project(&aim);
        let b = self.head_camera(t + HEAD_EXPOSURE_S / 2.0).project(&aim);
        let motion_px = match (a, b) {
            (Some(a), Some(b)) => [(b[0] - a[0]) * k, (b[1] - a[1]) * k],
            _ => [0.0, 0.0],
        };
        let fx = ColorEffects { optics_sigma: 0.7 * k, motion_px, noise: 3.0 };
        let bgr = develop(&r, &fx, self.spec.seed ^ index.wrapping_mul(31) ^ 0x05E4)?;
        if !with_truth {
            return Ok((bgr, None));
        }
        let mut truth = frame_truth(&self.user_world, &cam, &r, "world", index, t);
        if k < 1.0 {
            truth.scale_to(&full, &self.user_world, 1.0 / k);
        }
        truth.gaze = self.gaze(t, index).map(|(norm, _, intended)| {
            let (x, y) = (norm[0] * r.width as f64, (1.0 - norm[1]) * r.height as f64);
            let on = if x >= 0.0 && y >= 0.0 && x < r.width as f64 && y < r.height as f64 { owner_name(&self.user_world, Owner::from_code(r.ids[y as usize * r.width + x as usize])) } else { None };
            GazeTruth { norm, intended, on }
        });
        Ok((bgr, Some(truth)))
    }

    /// A frame cast at `render_scale`, scaled up to the head camera's
    /// resolution (copied only where it is already at full resolution and borrowed).
    pub(crate) fn full_resolution(&self, bgr: std::borrow::Cow<'_, [u8]>) -> Result<Vec<u8>, SimError> {
        let k = self.render_scale.clamp(0.1, 1.0);
        if k < 1.0 {
            let cast = Camera::new(self.head.clone(), Iso::identity()).scaled(k);
            upscale(&bgr, &cast.intrinsics, &self.head)
        } else {
            Ok(bgr.into_owned())
        }
    }

    /// Robot camera frame `index`: fresh sensor noise, same still scene.
    pub fn render_robot(&self, index: u64, t: f64) -> Result<RobotFrame, SimError> {
        let (color_bgr, depth) = self.robot_pixels(index)?;
        Ok(RobotFrame { color_bgr, depth, truth: self.robot_truth(index, t) })
    }

    /// Ground truth of robot frame `index` (the scene is still: the same
    /// boxes every frame).
    pub fn robot_truth(&self, index: u64, t: f64) -> FrameTruth {
        FrameTruth { frame_index: index, t, ..self.robot_truth.clone() }
    }

    /// Colour (bgr8) and depth (device units) of robot frame `index`.
    fn robot_pixels(&self, index: u64) -> Result<(Vec<u8>, Vec<u16>), SimError> {
        let seed = self.spec.seed ^ index.wrapping_mul(0x2545_F491_4F6C_DD1D);
        let fx = ColorEffects { optics_sigma: 0.5, motion_px: [0.0, 0.0], noise: 2.0 };
        Ok((develop(&self.robot_raster, &fx, seed)?, depth_image(&self.robot_depth_raster, &self.rgbd, seed ^ 0xDE97)))
    }

    /// Robot frame `index` as the RealSense source's messages: colour
    /// (bgr8), depth (mono16, little-endian) and the camera model, all
    /// tagged with one frame reference (device clock `t`, host clock `host_t`).
    pub fn robot_messages(&self, index: u64, t: f64, host_t: f64) -> Result<(Image, DepthImage, CameraInfo), SimError> {
        let (color_bgr, depth) = self.robot_pixels(index)?;
        let frame = FrameRef { camera_id: "robot".into(), frame_index: index, timestamp: t, host_timestamp: host_t };
        let (c, d) = (&self.rgbd.color, &self.rgbd.depth);
        let color = Image { width: c.width, height: c.height, encoding: encoding::BGR8.into(), data: Buffer::from_vec(color_bgr), frame: frame.clone() };
        let depth = DepthImage::from_units(d.width, d.height, &depth, self.rgbd.depth_scale, frame);
        Ok((color, depth, self.camera_info(t)))
    }

    /// The depth camera's noise-free z, metres (for checks).
    pub fn robot_true_depth(&self) -> &Raster {
        &self.robot_depth_raster
    }
}

pub(crate) fn upscale(bgr: &[u8], from: &Intrinsics, to: &Intrinsics) -> Result<Vec<u8>, SimError> {
    use opencv::core::{Mat, Size};
    use opencv::prelude::*;
    let src = eyerac::cvmat::view(bgr, from.width, from.height, 3)?;
    let mut dst = Mat::default();
    opencv::imgproc::resize(&src, &mut dst, Size::new(to.width as i32, to.height as i32), 0.0, 0.0, opencv::imgproc::INTER_LINEAR)?;
    Ok(dst.data_bytes()?.to_vec())
}

/// The user's side of a scenario as the Pupil Capture simulator's world:
/// frames rendered live from the head pose at the capture instant, gaze from
/// the script.
pub struct UserView(pub Scenario);

/// The user's side of a scenario pre-rendered: the frames of one replay
/// period (`Scenario::replay_every`), cast once before the run and served in
/// a loop, so that a run at camera rate measures the chain, not the ray
/// tracer. Gaze and truth follow the same period, so they stay those of the
/// frame served.
pub struct Prerendered {
    pub(crate) scenario: Scenario,
    /// Each frame of the period as cast (at `render_scale`) and its truth.
    frames: Vec<(Vec<u8>, FrameTruth)>,
}

impl Prerendered {
    /// Casts the `passes` passes of the gaze script at `fps`, on every core.
    pub fn new(mut scenario: Scenario, passes: u32, fps: f64) -> Result<Self, SimError> {
        let n = scenario.replay_every(passes, fps)?;
        if n > MAX_PRERENDERED_FRAMES {
            return Err(SimError::invalid(&scenario.spec.name, format!("{n} frames to pre-render, more than {MAX_PRERENDERED_FRAMES} (≈ 0.7 MB each): fewer passes")));
        }
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get()) as u64;
        let s = &scenario;
        let mut frames: Vec<(u64, Vec<u8>, FrameTruth)> = std::thread::scope(|scope| {
            let workers: Vec<_> = (0..threads)
                .map(|w| {
                    scope.spawn(move || {
                        (w..n).step_by(threads as usize).map(|i| s.cast_user(i, i as f64 / fps, true).map(|(bgr, truth)| (i, bgr, truth.expect("asked for")))).collect::<Result<Vec<_>, SimError>>()
                    })
                })
                .collect();
            workers
                .into_iter()
                .map(|w| w.join().map_err(|_| SimError::invalid(&scenario.spec.name, "a pre-render thread panicked"))?)
                .collect::<Result<Vec<_>, SimError>>()
                .map(|v| v.into_iter().flatten().collect())
        })?;
        frames.sort_by_key(|f| f.0);
        Ok(Self { scenario, frames: frames.into_iter().map(|(_, bgr, truth)| (bgr, truth)).collect() })
    }

    /// Frames in one period.
    pub fn len(&self) -> usize {
        self.frames.len()
    }

    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }

    pub(crate) fn at(&self, index: u64) -> &(Vec<u8>, FrameTruth) {
        &self.frames[(index % self.frames.len() as u64) as usize]
    }
}

/// The robot's arm pose (base → end effector) and hand-eye calibration
/// (end effector → colour camera) of a scenario, without building its scenes.
pub fn arm_poses(spec: &ScenarioSpec) -> (Iso, Iso) {
    let he = &spec.robot.hand_eye;
    let ee_from_camera = pose_from(he.translation, he.rpy_deg);
    let base_from_ee = match &spec.robot.arm {
        ArmSpec::BaseToEe(p) => pose_from(p.translation, p.rpy_deg),
        ArmSpec::CameraLookAt { eye, target } => look_at(P3::from(*eye), P3::from(*target)) * ee_from_camera.inverse(),
    };
    (base_from_ee, ee_from_camera)
}

/// A look target's world point: `pictogram:<id>` (card centre),
/// `object:<id>` (its centre), `point:x,y,z`; `away` and `closed` (eyes
/// shut) → None.
pub fn resolve_target(world: &World, target: &str) -> Result<Option<P3>, SimError> {
    if target == "away" || target == "closed" {
        return Ok(None);
    }
    let bad = |why: String| SimError::invalid(format!("look target {target:?}"), why);
    let (kind, arg) = target.split_once(':').ok_or_else(|| bad("expected kind:argument".into()))?;
    match kind {
        "pictogram" => {
            let o = world.object_by_id(arg).ok_or_else(|| bad(format!("no object {arg:?}")))?;
            let p = world.pictogram_of(o).ok_or_else(|| bad("object has no pictogram".into()))?;
            Ok(Some(world.pictograms[p].centre))
        }
        "object" => {
            let o = world.object_by_id(arg).ok_or_else(|| bad(format!("no object {arg:?}")))?;
            Ok(Some(world.objects[o].centre))
        }
        "point" => {
            let v: Vec<f64> = arg.split(',').map(|s| s.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|e| bad(e.to_string()))?;
            match v.as_slice() {
                [x, y, z] => Ok(Some(P3::new(*x, *y, *z))),
                _ => Err(bad("needs x,y,z".into())),
            }
        }
        _ => Err(bad("kind must be pictogram, object, point, away or closed".into())),
    }
}

/// The repository root as seen from a scenario path (for assets/icons).
pub fn repo_root_of(path: &Path) -> PathBuf {
    path.canonicalize().ok().and_then(|p| p.ancestors().find(|a| a.join("config/tasks.yml").is_file() && a.join("assets/icons").is_dir()).map(Path::to_path_buf)).unwrap_or_else(|| PathBuf::from("."))
}
