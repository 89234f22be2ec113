//! The localizer's settings.

use super::Iso;
use crate::settings::SettingError;
use crate::transforms::parse_pose6;

#[derive(Debug, Clone, PartialEq)]
pub struct LocalizerConfig {
    /// The box is shrunk by this share of its size on each side before
    /// collecting points: detector boxes carry background at their rim.
    pub box_margin: f64,
    /// Width of the ring around the box where the support plane is sought,
    /// as a share of the box's size.
    pub ring: f64,
    /// Object points needed for a result.
    pub min_points: usize,
    /// Share of the box (in the depth field of view) that must have depth.
    pub min_depth_coverage: f64,
    /// Share of the box that may lie outside the depth field of view.
    pub max_outside_fov: f64,
    /// RANSAC inlier distance for the support plane.
    pub plane_inlier_m: f64,
    /// Points closer to the support plane than this, or than 3× the plane
    /// fit's RMS residual (the depth noise), are background. Small, so that
    /// flat objects (a fork is 8 mm thick) stay.
    pub plane_clearance_m: f64,
    /// Share of the ring's points a background plane must explain to be used.
    pub min_plane_share: f64,
    /// Share of the ring's points the support (a near-horizontal plane)
    /// must explain: less than another plane's, as near a table's far edge
    /// it may show in only the ring's lower part.
    pub min_support_share: f64,
    pub ransac_iterations: usize,
    /// Neighbouring depth pixels belong to one surface when their depths
    /// differ by less than `jump_m + jump_per_m · z`.
    pub jump_m: f64,
    pub jump_per_m: f64,
    /// Depth readings outside this range are ignored (metres).
    pub min_depth_m: f64,
    pub max_depth_m: f64,
    /// A plane counts as a support (table) when its normal is within this
    /// angle of the base frame's +z (robot bases are z-up).
    pub max_support_tilt_deg: f64,
    /// The pictogram card's quad (from the matcher) is grown by this share
    /// of its size before its depth is left out: edge pixels mix card and
    /// what is behind it.
    pub card_margin: f64,
    /// Objects whose top is lower than this over their support (a fork, a
    /// spoon: 8 mm) are within the depth noise of the table: their centre
    /// is where the box's centre ray meets the support, not their points'.
    pub flat_max_height_m: f64,
    /// An upright object's surface must reach this close to the box's top
    /// (share of the box): its height is measured there.
    pub max_top_gap: f64,
    pub seed: u64,
}

impl Default for LocalizerConfig {
    fn default() -> Self {
        Self {
            box_margin: 0.0,
            ring: 0.35,
            min_points: 40,
            min_depth_coverage: 0.35,
            max_outside_fov: 0.2,
            plane_inlier_m: 0.008,
            plane_clearance_m: 0.004,
            min_plane_share: 0.3,
            min_support_share: 0.1,
            ransac_iterations: 200,
            jump_m: 0.012,
            jump_per_m: 0.015,
            min_depth_m: 0.15,
            max_depth_m: 4.0,
            max_support_tilt_deg: 25.0,
            card_margin: 0.1,
            flat_max_height_m: 0.015,
            max_top_gap: 0.15,
            seed: 0x10CA_712E,
        }
    }
}

impl LocalizerConfig {
    /// From `LOCALIZER_*` settings (a dataflow's `env:`); missing → default.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, SettingError> {
        Self::read(&crate::settings::Settings::new(get))
    }

    pub fn read(s: &crate::settings::Settings) -> Result<Self, SettingError> {
        let d = Self::default();
        let share = |key: &'static str, default: f64, doc: &'static str| -> Result<f64, SettingError> {
            let v = s.number(key, default, doc)?;
            if (0.0..=1.0).contains(&v) { Ok(v) } else { Err(SettingError::new(key, v, "expected a share in [0, 1]")) }
        };
        let cfg = Self {
            box_margin: s.number("LOCALIZER_BOX_MARGIN", d.box_margin, "the box shrunk by this share of its size on each side before its points are taken")?,
            ring: s.number("LOCALIZER_RING", d.ring, "the ring around the box where the support plane is sought, a share of the box")?,
            min_points: s.integer("LOCALIZER_MIN_POINTS", d.min_points, "object points needed for a result")?,
            min_depth_coverage: share("LOCALIZER_MIN_DEPTH_COVERAGE", d.min_depth_coverage, "share of the box (in the depth field of view) that must have depth")?,
            max_outside_fov: share("LOCALIZER_MAX_OUTSIDE_FOV", d.max_outside_fov, "share of the box that may lie outside the depth field of view")?,
            plane_inlier_m: s.number("LOCALIZER_PLANE_INLIER_M", d.plane_inlier_m, "the support plane fit's RANSAC inlier distance")?,
            plane_clearance_m: s.number("LOCALIZER_PLANE_CLEARANCE_M", d.plane_clearance_m, "points nearer a background plane than this (or 3× its fit's residual) are background")?,
            min_plane_share: share("LOCALIZER_MIN_PLANE_SHARE", d.min_plane_share, "share of the ring's points a background plane must explain")?,
            min_support_share: share("LOCALIZER_MIN_SUPPORT_SHARE", d.min_support_share, "share of the ring's points the support (a near-horizontal plane) must explain")?,
            ransac_iterations: s.integer("LOCALIZER_RANSAC_ITERATIONS", d.ransac_iterations, "the plane fit's RANSAC iterations")?,
            jump_m: s.number("LOCALIZER_JUMP_M", d.jump_m, "neighbouring depths closer than this (+ `LOCALIZER_JUMP_PER_M` × depth) are one surface")?,
            jump_per_m: s.number("LOCALIZER_JUMP_PER_M", d.jump_per_m, "the surface step allowed per metre of depth")?,
            min_depth_m: s.number("LOCALIZER_MIN_DEPTH_M", d.min_depth_m, "depth readings nearer than this are ignored")?,
            max_depth_m: s.number("LOCALIZER_MAX_DEPTH_M", d.max_depth_m, "depth readings farther than this are ignored")?,
            max_support_tilt_deg: s.number("LOCALIZER_MAX_SUPPORT_TILT_DEG", d.max_support_tilt_deg, "a plane is a support (table) with its normal this near the base's +z")?,
            card_margin: share("LOCALIZER_CARD_MARGIN", d.card_margin, "the card's quad grown by this share of its size before its depth is left out")?,
            flat_max_height_m: s.number("LOCALIZER_FLAT_MAX_HEIGHT_M", d.flat_max_height_m, "an object lower than this (a fork) is flat: its centre on the support")?,
            max_top_gap: share("LOCALIZER_MAX_TOP_GAP", d.max_top_gap, "an upright object's surface must reach this near the box's top (share of the box)")?,
            seed: d.seed,
        };
        if !(0.0..0.5).contains(&cfg.box_margin) {
            return Err(SettingError::new("LOCALIZER_BOX_MARGIN", cfg.box_margin, "expected [0, 0.5)"));
        }
        if !(cfg.min_depth_m > 0.0 && cfg.max_depth_m > cfg.min_depth_m) {
            return Err(SettingError::new("LOCALIZER_MIN_DEPTH_M/MAX_DEPTH_M", format!("{}..{}", cfg.min_depth_m, cfg.max_depth_m), "a range above 0 m"));
        }
        let positive = [
            ("LOCALIZER_RING", cfg.ring >= 0.0, cfg.ring),
            ("LOCALIZER_PLANE_INLIER_M", cfg.plane_inlier_m > 0.0, cfg.plane_inlier_m),
            ("LOCALIZER_PLANE_CLEARANCE_M", cfg.plane_clearance_m > 0.0, cfg.plane_clearance_m),
            ("LOCALIZER_JUMP_M", cfg.jump_m > 0.0, cfg.jump_m),
            ("LOCALIZER_JUMP_PER_M", cfg.jump_per_m >= 0.0, cfg.jump_per_m),
            ("LOCALIZER_MIN_POINTS", cfg.min_points > 0, cfg.min_points as f64),
        ];
        if let Some((key, _, v)) = positive.iter().find(|(_, ok, _)| !ok) {
            return Err(SettingError::new(*key, v, "must be positive"));
        }
        Ok(cfg)
    }
}

/// The localizer service's settings: the localizer's own, and how its
/// inputs are paired and its goals made.
#[derive(Debug, Clone, PartialEq)]
pub struct ServiceConfig {
    pub localizer: LocalizerConfig,
    /// Depth frames kept to pair with (a match result lags its frame by the
    /// detector and matcher: ~0.3 s at 15 fps is 5 frames).
    pub depth_buffer: usize,
    /// A depth frame further than this from the colour frame (device clock)
    /// does not show the same scene.
    pub max_depth_skew_s: f64,
    /// The colour camera's pose on the end effector (`LOCALIZER_HAND_EYE`).
    /// When set, the camera pose comes from the `arm_state` closest in
    /// time; else from the camera's own `base_from_camera` (the
    /// simulator's camera reports it).
    pub ee_from_camera: Option<Iso>,
    pub arm_buffer: usize,
    pub max_arm_skew_s: f64,
    /// The base frame's name in goals (and the arm state's, when given).
    pub frame_id: String,
    /// How long a two-object task's primary waits for its secondary.
    pub secondary_wait_s: f64,
    /// Two targets closer than this are one object, not two.
    pub min_secondary_distance_m: f64,
    /// Points sent with a goal at most (evenly thinned beyond).
    pub max_cloud_points: usize,
    /// No goal is made for a target outside it (`EYERAC_WORKSPACE_M`).
    pub workspace: crate::workspace::Workspace,
}

impl Default for ServiceConfig {
    fn default() -> Self {
        Self {
            localizer: LocalizerConfig::default(),
            depth_buffer: 30,
            max_depth_skew_s: 0.04,
            ee_from_camera: None,
            arm_buffer: 200,
            max_arm_skew_s: 0.1,
            frame_id: "base".into(),
            secondary_wait_s: 3.0,
            min_secondary_distance_m: 0.04,
            max_cloud_points: 20_000,
            workspace: crate::workspace::Workspace::default(),
        }
    }
}

impl ServiceConfig {
    /// From `LOCALIZER_*` settings (and `EYERAC_WORKSPACE_M`), any missing
    /// one at its default; a malformed one is an error naming it.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, SettingError> {
        Self::read(&crate::settings::Settings::new(get))
    }

    pub fn read(s: &crate::settings::Settings) -> Result<Self, SettingError> {
        let d = Self::default();
        let pose = |v: &str| parse_pose6(v).map_err(|e| SettingError::new("LOCALIZER_HAND_EYE", v, e.to_string()));
        let ee_from_camera = s.custom(
            "LOCALIZER_HAND_EYE",
            "x,y,z,roll,pitch,yaw",
            "none",
            "the colour camera's pose on the end effector (m, degrees about x, y, z), for a camera on the arm: the camera pose then comes from `arm_state` (`eyerac-localize hand-eye` measures it)",
            pose,
        )?;
        let cfg = Self {
            localizer: LocalizerConfig::read(s)?,
            depth_buffer: s.integer("LOCALIZER_DEPTH_BUFFER", d.depth_buffer, "depth frames kept to pair with")?,
            max_depth_skew_s: s.number("LOCALIZER_MAX_DEPTH_SKEW_S", d.max_depth_skew_s, "depth frame ↔ colour frame, device clock")?,
            ee_from_camera,
            arm_buffer: s.integer("LOCALIZER_ARM_BUFFER", d.arm_buffer, "arm states kept to pair with")?,
            max_arm_skew_s: s.number("LOCALIZER_MAX_ARM_SKEW_S", d.max_arm_skew_s, "arm state ↔ colour frame, host clock")?,
            frame_id: s.text("LOCALIZER_FRAME_ID", &d.frame_id, "the base frame's name in goals (arm states in another frame are dropped)"),
            secondary_wait_s: s.number("LOCALIZER_SECONDARY_WAIT_S", d.secondary_wait_s, "how long a two-object task's first target waits for its second")?,
            min_secondary_distance_m: s.number("LOCALIZER_MIN_SECONDARY_DISTANCE_M", d.min_secondary_distance_m, "two targets closer than this are one object")?,
            max_cloud_points: s.integer("LOCALIZER_MAX_CLOUD_POINTS", d.max_cloud_points, "points sent with a goal at most (evenly thinned beyond)")?,
            workspace: crate::workspace::Workspace::read(s)?,
        };
        for (key, n) in [("LOCALIZER_DEPTH_BUFFER", cfg.depth_buffer), ("LOCALIZER_ARM_BUFFER", cfg.arm_buffer), ("LOCALIZER_MAX_CLOUD_POINTS", cfg.max_cloud_points)] {
            if n == 0 {
                return Err(SettingError::new(key, n, "must be at least 1"));
            }
        }
        Ok(cfg)
    }
}
