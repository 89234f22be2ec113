//! Hand-eye calibration views, rendered: a scenario's robot camera on its
//! arm, the printed ChArUco board lying on the table instead of the
//! objects, seen from arm poses around the board. Written as the folder the
//! calibration command reads (`eyerac::hand_eye::read_views`), with the
//! scenario's true camera mount beside it to check the result against.

use crate::SimError;
use std::path::Path;

use eyerac::hand_eye::{BoardSpec, ViewRecord, write_views};
use eyerac::transforms::format_pose6;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::camera::{Camera, Iso, P3, V3, look_at};
use super::render::{ColorEffects, develop, raycast};
use super::scenario::Scenario;
use super::spec::{SceneSpec, TableSpec};
use super::texture::TextureSpec;
use super::world::{BuildOptions, World};

/// White paper around the printed board, metres.
const PAPER_MARGIN_M: f64 = 0.02;
/// Texture resolution of the board, pixels per metre (a 4 cm square: 160 px).
const BOARD_PX_PER_M: f64 = 4000.0;

/// Renders `views` views of `board` lying where the scenario's robot
/// camera looks, into `out` (`camera_info.json`, `views.jsonl`,
/// `views/NNN.png`, and `truth.json` with the true `ee_from_camera`).
/// The arm stands 0.35–0.55 m from the board, 15–40° off its normal, the
/// camera turned about its axis by up to ±40°: the turns a calibration
/// needs. Returns the true end effector ← camera.
pub fn render_hand_eye_views(s: &Scenario, board: &BoardSpec, views: usize, out: &Path) -> Result<Iso, SimError> {
    std::fs::create_dir_all(out.join("views")).map_err(SimError::io(out))?;
    let centre = table_point_looked_at(s.base_from_ee * s.ee_from_camera).ok_or_else(|| SimError::invalid("the scenario's robot camera", "does not look down at the table"))?;
    let paper = paper_texture(board)?;
    let texture_file = out.join("board-texture.png");
    if !opencv::imgcodecs::imwrite_def(&texture_file, &paper)? {
        return Err(SimError::invalid(texture_file.display(), "not written"));
    }
    let mut scene = SceneSpec::load(&s.spec.resolve(&s.spec.robot.scene))?;
    let (w, h) = board.size_m();
    scene.table = TableSpec {
        size: [w + 2.0 * PAPER_MARGIN_M, h + 2.0 * PAPER_MARGIN_M],
        centre: [centre.x, centre.y],
        texture: TextureSpec::Photo { file: "board-texture.png".into(), crop: None },
        repeat: [1.0, 1.0],
    };
    scene.objects.clear();
    scene.dir = out.to_path_buf();
    let icons = s.spec.resolve(Path::new("assets/icons"));
    let world = World::build(&scene, &s.library, &s.catalog, &icons, &BuildOptions { without_pictograms: true, pictogram_tasks: Default::default() })?;
    let mut rng = ChaCha8Rng::seed_from_u64(s.spec.seed ^ 0xCA11B);
    let mut records = Vec::new();
    for i in 0..views {
        let (azimuth, tilt) = (rng.random_range(0.0..360.0_f64).to_radians(), rng.random_range(15.0..40.0_f64).to_radians());
        let distance = rng.random_range(0.35..0.55);
        let eye = centre + distance * V3::new(tilt.sin() * azimuth.cos(), tilt.sin() * azimuth.sin(), tilt.cos());
        let aim = centre + V3::new(rng.random_range(-0.03..0.03), rng.random_range(-0.03..0.03), 0.0);
        let roll = eyerac::transforms::pose_from([0.0; 3], [0.0, 0.0, rng.random_range(-40.0..40.0)]);
        let base_from_camera = look_at(eye, aim) * roll;
        let r = raycast(&world, &Camera::new(s.rgbd.color.clone(), base_from_camera), true);
        let bgr = develop(&r, &ColorEffects { optics_sigma: 0.5, motion_px: [0.0, 0.0], noise: 2.0 }, s.spec.seed ^ i as u64)?;
        let image = format!("views/{i:03}.png");
        let m = eyerac::cvmat::view(&bgr, s.rgbd.color.width, s.rgbd.color.height, 3)?;
        if !opencv::imgcodecs::imwrite_def(out.join(&image), &m)? {
            return Err(SimError::invalid(image, "not written"));
        }
        records.push(ViewRecord { image, base_from_ee: base_from_camera * s.ee_from_camera.inverse() });
    }
    write_views(out, &s.rgbd.camera_info(None, 0.0), &records)?;
    let truth = serde_json::json!({ "ee_from_camera": format_pose6(&s.ee_from_camera), "board": format!("{board:?}") });
    let truth_file = out.join("truth.json");
    std::fs::write(&truth_file, serde_json::to_string_pretty(&truth).map_err(SimError::serialise("truth.json"))?).map_err(SimError::io(&truth_file))?;
    Ok(s.ee_from_camera)
}

/// Where a camera's optical axis meets the table top (z = 0).
fn table_point_looked_at(base_from_camera: Iso) -> Option<P3> {
    let eye = base_from_camera * P3::origin();
    let axis = base_from_camera * V3::z();
    (axis.z < -1e-6).then(|| eye + axis * (-eye.z / axis.z))
}

/// The board on white paper, as the texture of the table top.
fn paper_texture(board: &BoardSpec) -> Result<opencv::core::Mat, SimError> {
    let img = board.image(BOARD_PX_PER_M)?;
    let m = (PAPER_MARGIN_M * BOARD_PX_PER_M).round() as i32;
    let mut paper = opencv::core::Mat::default();
    opencv::core::copy_make_border(&img, &mut paper, m, m, m, m, opencv::core::BORDER_CONSTANT, opencv::core::Scalar::all(255.0))?;
    // A table top shows its texture mirrored, seen from above: mirrored
    // again, the board lies printed side up (its markers read).
    let mut flipped = opencv::core::Mat::default();
    opencv::core::flip(&paper, &mut flipped, 1)?;
    Ok(flipped)
}
