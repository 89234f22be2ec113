//! The scene model's data files (YAML): the object library, scenes and the
//! set-up-case scenarios. New scenes and scenarios are new files. Enums are
//! written as one-key maps (`{ cylinder: {...} }`), not YAML tags.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::texture::TextureSpec;
use crate::SimError;

fn load_yaml<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, SimError> {
    let text = std::fs::read_to_string(path).map_err(SimError::io(path))?;
    serde_yaml::from_str(&text).map_err(SimError::yaml(path))
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(rename_all = "lowercase", deny_unknown_fields)]
pub enum ShapeSpec {
    Cylinder {
        radius: f64,
        height: f64,
    },
    /// Extents along the object's x (depth), y (width), z (height), metres.
    Box {
        size: [f64; 3],
    },
}

impl ShapeSpec {
    pub fn height(&self) -> f64 {
        match self {
            Self::Cylinder { height, .. } => *height,
            Self::Box { size } => size[2],
        }
    }
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObjectType {
    pub class: String,
    #[serde(with = "serde_yaml::with::singleton_map")]
    pub shape: ShapeSpec,
    /// Sides (wall of a cylinder, four sides of a box).
    #[serde(with = "serde_yaml::with::singleton_map")]
    pub side: TextureSpec,
    /// Top face (a cup's top shows its contents).
    #[serde(with = "serde_yaml::with::singleton_map")]
    pub top: TextureSpec,
    /// Where the appearance comes from, for the record.
    #[serde(default)]
    pub source: Option<String>,
}

/// `scenes/objects.yml`: object detector classes (in class-id order) and
/// the object types scenes place.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObjectLibrary {
    pub classes: Vec<String>,
    pub types: BTreeMap<String, ObjectType>,
    #[serde(skip)]
    pub dir: PathBuf,
}

impl ObjectLibrary {
    pub fn load(path: &Path) -> Result<Self, SimError> {
        let mut lib: Self = load_yaml(path)?;
        lib.dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
        for (name, t) in &lib.types {
            if !lib.classes.contains(&t.class) {
                return Err(SimError::invalid(path.display(), format!("type {name}: class {:?} is not in classes", t.class)));
            }
        }
        Ok(lib)
    }

    pub fn class_id(&self, class: &str) -> Option<u32> {
        self.classes.iter().position(|c| c == class).map(|i| i as u32)
    }
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PictogramPlacement {
    pub task: String,
    /// Card side, metres (the printable sheet's size by default).
    #[serde(default = "default_pictogram_size")]
    pub size: f64,
    /// Direction the card faces, degrees about world z (180: towards the user and the robot).
    #[serde(default = "default_facing")]
    pub facing_deg: f64,
    /// Height of the card's centre above the table; default: half the object's height, at least half the card.
    #[serde(default)]
    pub height: Option<f64>,
    /// Backwards tilt, degrees (a card leaning on its object).
    #[serde(default)]
    pub tilt_deg: f64,
}

fn default_pictogram_size() -> f64 {
    0.05
}
fn default_facing() -> f64 {
    180.0
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Placement {
    /// Identity across views: the same physical object has the same id in
    /// the user's and the robot's scene.
    pub id: String,
    #[serde(rename = "type")]
    pub kind: String,
    /// Position on the table top (x, y), metres, robot base frame.
    pub at: [f64; 2],
    #[serde(default)]
    pub yaw_deg: f64,
    #[serde(default)]
    pub pictogram: Option<PictogramPlacement>,
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TableSpec {
    /// Extent along x and y, metres; the top is at z = 0 (the robot base is
    /// mounted at table height).
    pub size: [f64; 2],
    pub centre: [f64; 2],
    #[serde(with = "serde_yaml::with::singleton_map")]
    pub texture: TextureSpec,
    #[serde(default = "one_one")]
    pub repeat: [f64; 2],
}

fn one_one() -> [f64; 2] {
    [1.0, 1.0]
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PosterSpec {
    #[serde(with = "serde_yaml::with::singleton_map")]
    pub texture: TextureSpec,
    /// Centre on the wall (y, z) and size (width, height), metres.
    pub centre: [f64; 2],
    pub size: [f64; 2],
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RoomSpec {
    /// The wall behind the table is the plane x = wall_x.
    pub wall_x: f64,
    pub floor_z: f64,
    #[serde(with = "serde_yaml::with::singleton_map")]
    pub wall: TextureSpec,
    #[serde(default = "one_one")]
    pub wall_repeat: [f64; 2],
    #[serde(with = "serde_yaml::with::singleton_map")]
    pub floor: TextureSpec,
    #[serde(default = "one_one")]
    pub floor_repeat: [f64; 2],
    #[serde(default)]
    pub posters: Vec<PosterSpec>,
}

#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Lighting {
    pub ambient: f64,
    pub diffuse: f64,
    /// Direction light travels (from the lamp into the scene).
    pub direction: [f64; 3],
    /// Exposure gain of the cameras.
    #[serde(default = "unit")]
    pub gain: f64,
}

fn unit() -> f64 {
    1.0
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SceneSpec {
    pub table: TableSpec,
    pub room: RoomSpec,
    pub lighting: Lighting,
    pub objects: Vec<Placement>,
    #[serde(skip)]
    pub dir: PathBuf,
}

impl SceneSpec {
    pub fn load(path: &Path) -> Result<Self, SimError> {
        let mut s: Self = load_yaml(path)?;
        s.dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
        for (i, o) in s.objects.iter().enumerate() {
            if s.objects[..i].iter().any(|p| p.id == o.id) {
                return Err(SimError::invalid(path.display(), format!("object id {:?} appears twice", o.id)));
            }
        }
        Ok(s)
    }
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct HeadSpec {
    pub eye: [f64; 3],
    pub look_at: [f64; 3],
    /// Head sway amplitude (degrees) and frequency (Hz): the small,
    /// continuous motion of a seated person's head.
    #[serde(default = "default_sway")]
    pub sway_deg: f64,
    #[serde(default = "default_sway_hz")]
    pub sway_hz: f64,
}

fn default_sway() -> f64 {
    1.0
}
fn default_sway_hz() -> f64 {
    0.3
}

#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PoseSpec {
    pub translation: [f64; 3],
    #[serde(default)]
    pub rpy_deg: [f64; 3],
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ArmSpec {
    /// The end-effector pose in the robot base frame (from the arm's state).
    BaseToEe(PoseSpec),
    /// Convenience for scenario authors: where the camera should look; the
    /// end-effector pose follows through the hand-eye calibration.
    CameraLookAt { eye: [f64; 3], target: [f64; 3] },
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct UserView {
    pub scene: PathBuf,
    pub head: HeadSpec,
    #[serde(default = "pupil_camera")]
    pub camera: String,
}

fn pupil_camera() -> String {
    "pupil-core-world-1280x720".into()
}
fn d455_camera() -> String {
    "d455-640x480".into()
}
fn yes() -> bool {
    true
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RobotView {
    pub scene: PathBuf,
    /// False: the robot's scene has no pictograms (SU3.2).
    #[serde(default = "yes")]
    pub pictograms: bool,
    #[serde(default = "d455_camera")]
    pub camera: String,
    #[serde(with = "serde_yaml::with::singleton_map")]
    pub arm: ArmSpec,
    /// End-effector → colour camera (hand-eye calibration).
    pub hand_eye: PoseSpec,
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Look {
    /// `pictogram:<object id>`, `object:<object id>`, `point:x,y,z`, `away`
    /// or `closed` (eyes shut: gaze confidence near 0).
    pub target: String,
    pub hold_s: f64,
}

#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GazeSpec {
    #[serde(default = "default_bias")]
    pub bias_deg: f64,
    #[serde(default = "default_jitter")]
    pub jitter_deg: f64,
    #[serde(default = "default_confidence")]
    pub confidence: f64,
    pub looks: Vec<Look>,
    #[serde(default = "yes")]
    pub looped: bool,
}

impl GazeSpec {
    /// One pass through the looks, seconds.
    pub fn period_s(&self) -> f64 {
        self.looks.iter().map(|l| l.hold_s).sum()
    }
}

/// A set-up case: both views, the gaze behaviour and the catalog in force.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    pub name: String,
    pub description: String,
    #[serde(default)]
    pub seed: u64,
    pub catalog: PathBuf,
    pub objects: PathBuf,
    /// Cards that show another task than the scene file says, in both
    /// views: object id → task, `"*"` for every card (SU2: `{"*": place}`).
    #[serde(default)]
    pub pictogram_tasks: BTreeMap<String, String>,
    pub user: UserView,
    pub robot: RobotView,
    pub gaze: GazeSpec,
    /// Selections an evaluation should collect (the paper: 74–102 per case).
    #[serde(default = "default_selections")]
    pub selections: u32,
    #[serde(skip)]
    pub dir: PathBuf,
}

fn default_selections() -> u32 {
    100
}

impl ScenarioSpec {
    pub fn load(path: &Path) -> Result<Self, SimError> {
        let mut s: Self = load_yaml(path)?;
        s.dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
        if s.gaze.looks.is_empty() {
            return Err(SimError::invalid(path.display(), "gaze.looks is empty"));
        }
        for l in &s.gaze.looks {
            if !(l.hold_s.is_finite() && l.hold_s > 0.0) {
                return Err(SimError::invalid(path.display(), format!("look at {}: hold_s must be > 0", l.target)));
            }
        }
        Ok(s)
    }

    pub fn resolve(&self, p: &Path) -> PathBuf {
        self.dir.join(p)
    }
}

// The simulated tracker's noise, for the scenarios' gaze and the Capture
// simulator's scripts alike: precision (jitter) and accuracy (bias) of
// Pupil Core, degrees.
pub fn default_jitter() -> f64 {
    0.1
}
pub fn default_bias() -> f64 {
    0.55
}
pub fn default_confidence() -> f64 {
    0.95
}
