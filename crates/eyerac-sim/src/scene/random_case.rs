//! Set-up cases generated from a seed: a random table (surfaces from the
//! seed registry's pool for the seed's use, lighting from dim to bright,
//! 3–8 objects with 4–7 cm cards, some sharing a task or a class) seen by a
//! user and a robot placed at random across the rig's range, the user
//! looking at each card in turn. A case is written as scene and scenario
//! files, so a failing one can be opened, rendered and rerun like any
//! scenario.

use crate::SimError;
use std::path::{Path, PathBuf};

use rand::seq::IndexedRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::export::random_scene_with;
use super::spec::{ArmSpec, GazeSpec, HeadSpec, Look, ObjectLibrary, PoseSpec, RobotView, ScenarioSpec, SceneSpec, UserView};
use eyerac::catalog::{Action, Catalog, Task};

/// The hand-eye calibration of the rig's scenarios (SU1).
const HAND_EYE: PoseSpec = PoseSpec { translation: [0.0, 0.032, 0.058], rpy_deg: [0.0, 0.0, -90.0] };

/// A generated case before it is written.
pub struct RandomCase {
    pub scenario: ScenarioSpec,
    pub user_scene: SceneSpec,
    /// The robot's scene: the user's, or another table (`other_table`).
    pub robot_scene: Option<SceneSpec>,
}

/// The case of `seed`. `other_table`: the robot looks at another random
/// table (every send is then false: it must send nothing).
pub fn random_case(seed: u64, templates: &[SceneSpec], lib: &ObjectLibrary, catalog: &Catalog, photos: &[String], other_table: bool, selections: u32) -> RandomCase {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut scene = random_scene_with(&mut rng, templates, lib, catalog, photos, 3..=8);
    // Dim to bright: the light and the cameras' gain spread further.
    scene.lighting.gain *= rng.random_range(0.55..1.25);
    // Cards name tasks the robot does (a stop card is not a selection) on
    // one object (a task that also needs a second look is not scripted),
    // and, as a user sticks them, a task that takes its object: "drink" on
    // a cup, never "eat" on a bottle.
    let tasks: Vec<&Task> = catalog.tasks.iter().filter(|t| t.action == Action::Task && t.secondary.is_none()).collect();
    for o in &mut scene.objects {
        let class = lib.types.get(&o.kind).map(|t| t.class.as_str()).unwrap_or_default();
        let takes: Vec<&str> = tasks.iter().filter(|t| t.objects.iter().any(|c| c == class)).map(|t| t.name.as_str()).collect();
        if let Some(p) = &mut o.pictogram
            && !takes.contains(&p.task.as_str())
        {
            match takes.choose(&mut rng) {
                Some(t) => p.task = t.to_string(),
                None => o.pictogram = None,
            }
        }
    }
    // One card at least: on the first object some task takes.
    if scene.objects.iter().all(|o| o.pictogram.is_none()) {
        let first = scene.objects.iter_mut().find_map(|o| {
            let class = lib.types.get(&o.kind).map(|t| t.class.clone()).unwrap_or_default();
            tasks.iter().find(|t| t.objects.contains(&class)).map(|t| (o, t.name.clone()))
        });
        if let Some((o, task)) = first {
            o.pictogram = Some(super::spec::PictogramPlacement { task, size: 0.05, facing_deg: 180.0, height: None, tilt_deg: 0.0 });
        }
    }
    // Often two cards of one task (on objects it takes): the matcher must
    // tell their objects apart.
    let carded: Vec<usize> = (0..scene.objects.len()).filter(|&i| scene.objects[i].pictogram.is_some()).collect();
    let class_of = |i: usize| lib.types.get(&scene.objects[i].kind).map(|t| t.class.clone()).unwrap_or_default();
    let shared = carded.len() >= 2 && catalog.task(&scene.objects[carded[0]].pictogram.as_ref().expect("carded").task).is_some_and(|t| t.objects.contains(&class_of(carded[1])));
    if shared && rng.random_bool(0.4) {
        let task = scene.objects[carded[0]].pictogram.as_ref().map(|p| p.task.clone()).expect("carded");
        if let Some(p) = &mut scene.objects[carded[1]].pictogram {
            p.task = task;
        }
    }
    let (cx, cy) = (scene.table.centre[0], scene.table.centre[1]);
    let head = HeadSpec {
        eye: [rng.random_range(-0.05..0.12), rng.random_range(-0.35..0.35), rng.random_range(0.38..0.56)],
        look_at: [cx + rng.random_range(-0.08..0.08), cy + rng.random_range(-0.12..0.12), 0.02],
        sway_deg: 1.0,
        sway_hz: 0.3,
    };
    let arm = ArmSpec::CameraLookAt {
        eye: [rng.random_range(0.05..0.2), rng.random_range(-0.2..0.2), rng.random_range(0.35..0.55)],
        target: [cx + rng.random_range(-0.08..0.08), cy + rng.random_range(-0.12..0.12), 0.0],
    };
    let mut looks = Vec::new();
    for o in scene.objects.iter().filter(|o| o.pictogram.is_some()) {
        looks.push(Look { target: format!("pictogram:{}", o.id), hold_s: 2.0 });
        looks.push(Look { target: "away".into(), hold_s: 0.6 });
    }
    let robot_scene = other_table.then(|| random_scene_with(&mut rng, templates, lib, catalog, photos, 3..=8));
    let scenario = ScenarioSpec {
        name: format!("random-{seed}{}", if other_table { "-other-table" } else { "" }),
        description: format!("generated from seed {seed}{}", if other_table { "; the robot sees another table" } else { "" }),
        seed,
        catalog: PathBuf::new(),
        objects: PathBuf::new(),
        pictogram_tasks: Default::default(),
        user: UserView { scene: "user.yml".into(), head, camera: "pupil-core-world-1280x720".into() },
        robot: RobotView { scene: if other_table { "robot.yml".into() } else { "user.yml".into() }, pictograms: true, camera: "d455-640x480".into(), arm, hand_eye: HAND_EYE },
        gaze: GazeSpec { bias_deg: super::spec::default_bias(), jitter_deg: super::spec::default_jitter(), confidence: super::spec::default_confidence(), looks, looped: true },
        selections,
        dir: PathBuf::new(),
    };
    RandomCase { scenario, user_scene: scene, robot_scene }
}

/// A card a person can mean by looking at it: wholly in the head camera's
/// view, at least 90 % unoccluded and 24 px across. Looking at the middle
/// of a card hidden behind another object lands on that object.
pub fn lookable(t: &super::truth::PictogramTruth) -> bool {
    t.fully_in_view && t.visible_fraction >= 0.9 && t.bbox.is_some_and(|b| b[2] >= 24 && b[3] >= 24)
}

impl RandomCase {
    /// Keeps the looks at the cards of `objects` (those the user can see,
    /// [`lookable`]); false when none is left.
    pub fn look_only_at(&mut self, objects: &[String]) -> bool {
        let mut looks = Vec::new();
        for o in objects {
            looks.push(Look { target: format!("pictogram:{o}"), hold_s: 2.0 });
            looks.push(Look { target: "away".into(), hold_s: 0.6 });
        }
        self.scenario.gaze.looks = looks;
        !self.scenario.gaze.looks.is_empty()
    }

    /// Writes `dir/scenario.yml`, `dir/user.yml` (and `dir/robot.yml`),
    /// naming the catalog and object library by absolute path; returns the
    /// scenario file.
    pub fn write(&mut self, dir: &Path, catalog: &Path, objects: &Path) -> Result<PathBuf, SimError> {
        std::fs::create_dir_all(dir).map_err(SimError::io(dir))?;
        let abs = |p: &Path| p.canonicalize().map_err(SimError::io(p));
        self.scenario.catalog = abs(catalog)?;
        self.scenario.objects = abs(objects)?;
        let write = |name: &str, text: String| std::fs::write(dir.join(name), text).map_err(SimError::io(&dir.join(name)));
        write("user.yml", to_yaml(&self.user_scene)?)?;
        if let Some(r) = &self.robot_scene {
            write("robot.yml", to_yaml(r)?)?;
        }
        write("scenario.yml", format!("# {}\n{}", self.scenario.description, to_yaml(&self.scenario)?))?;
        Ok(dir.join("scenario.yml"))
    }
}

/// A spec as YAML (enums as one-key maps, as the files are read).
fn to_yaml<T: serde::Serialize>(v: &T) -> Result<String, SimError> {
    serde_yaml::to_string(v).map_err(SimError::serialise("a generated case"))
}
