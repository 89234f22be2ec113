//! Hand-eye calibration of the robot's eye-in-hand camera: a printed
//! ChArUco board lying still is seen from several arm poses; each view
//! gives the board's pose in the camera (OpenCV's aruco), the arm gives
//! its end effector's pose in its base, and OpenCV's hand-eye solver gives
//! end effector ← camera: the localizer's `LOCALIZER_HAND_EYE`.
//!
//! The board's pose in the base, through each view, must then be one pose:
//! how far the views disagree is the calibration's own check.

use nalgebra as na;
use opencv::core::{Mat, Ptr, Size, Vector};
use opencv::prelude::*;

use crate::schema::Intrinsics;
use crate::transforms::Iso;

/// A calibration that cannot be made, and why.
#[derive(Debug, thiserror::Error)]
pub enum HandEyeError {
    #[error("OpenCV: {0}")]
    OpenCv(#[from] opencv::Error),
    #[error("{0} views with the board found; the solver needs at least {MIN_VIEWS}")]
    TooFewViews(usize),
    #[error("the arm turned at most {0:.1}° between two views; turn it at least {MIN_TURN_DEG}° about two different axes")]
    TooLittleTurn(f64),
    #[error("the board is not the board: {0}")]
    Board(String),
    #[error("the camera's distortion model {0:?} with non-zero coefficients: OpenCV's solver takes Brown–Conrady ones (undistort the views first)")]
    Distortion(String),
}

/// Views a calibration needs at least.
pub const MIN_VIEWS: usize = 3;
/// The largest turn between two views' end-effector orientations must
/// reach this: the solver cannot recover a rotation it never saw.
pub const MIN_TURN_DEG: f64 = 10.0;

/// The printed board: squares along x and y, their side and the markers'
/// side (metres, as printed: measure the print), from one dictionary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoardSpec {
    pub squares_x: i32,
    pub squares_y: i32,
    pub square_m: f64,
    pub marker_m: f64,
}

impl Default for BoardSpec {
    /// 7 × 5 squares of 40 mm, 30 mm markers: 280 × 200 mm, on A4.
    fn default() -> Self {
        Self { squares_x: 7, squares_y: 5, square_m: 0.04, marker_m: 0.03 }
    }
}

/// The dictionary the board's markers come from (5×5 bits: robust at the
/// 20–40 px a marker takes in a 640×480 view at half a metre).
const DICTIONARY: opencv::aruco::PREDEFINED_DICTIONARY_NAME = opencv::aruco::PREDEFINED_DICTIONARY_NAME::DICT_5X5_100;

/// The board's pose in one view, from its inner corners.
#[derive(Debug, Clone, PartialEq)]
pub struct BoardView {
    pub camera_from_board: Iso,
    /// Inner corners found (of `(squares_x − 1)(squares_y − 1)`).
    pub corners: usize,
    /// RMS reprojection error of those corners, px.
    pub rms_px: f64,
}

impl BoardSpec {
    /// Board extent, metres (x, y).
    pub fn size_m(&self) -> (f64, f64) {
        (self.squares_x as f64 * self.square_m, self.squares_y as f64 * self.square_m)
    }

    /// The board, and the dictionary its markers come from.
    fn board(&self) -> Result<(Ptr<opencv::aruco::CharucoBoard>, Ptr<opencv::aruco::Dictionary>), HandEyeError> {
        if self.squares_x < 3 || self.squares_y < 3 || !(self.square_m > 0.0 && self.marker_m > 0.0 && self.marker_m < self.square_m) {
            return Err(HandEyeError::Board(format!("{self:?}: at least 3 × 3 squares, markers smaller than squares")));
        }
        let dictionary = opencv::aruco::get_predefined_dictionary(DICTIONARY)?;
        Ok((opencv::aruco::CharucoBoard::create(self.squares_x, self.squares_y, self.square_m as f32, self.marker_m as f32, &dictionary)?, dictionary))
    }

    /// The board to print, `px_per_m` pixels per metre, no margin (8-bit gray).
    pub fn image(&self, px_per_m: f64) -> Result<Mat, HandEyeError> {
        let (w, h) = self.size_m();
        let mut img = Mat::default();
        self.board()?.0.draw(Size::new((w * px_per_m).round() as i32, (h * px_per_m).round() as i32), &mut img, 0, 1)?;
        Ok(img)
    }

    /// The board in an 8-bit gray image seen through `k`: its pose, where
    /// at least 6 inner corners are found (None where too few are).
    pub fn detect(&self, gray: &Mat, k: &Intrinsics) -> Result<Option<BoardView>, HandEyeError> {
        let (board, dictionary) = self.board()?;
        let (mut markers, mut ids) = (Vector::<Mat>::new(), Mat::default());
        opencv::aruco::detect_markers_def(gray, &dictionary, &mut markers, &mut ids)?;
        if markers.len() < 2 {
            return Ok(None);
        }
        let (camera, dist) = camera_matrices(k)?;
        let (mut corners, mut corner_ids) = (Mat::default(), Mat::default());
        let n = opencv::aruco::interpolate_corners_charuco(&markers, &ids, gray, &board, &mut corners, &mut corner_ids, &camera, &dist, 2)?;
        if n < 6 {
            return Ok(None);
        }
        let (mut rvec, mut tvec) = (Mat::default(), Mat::default());
        if !opencv::aruco::estimate_pose_charuco_board(&corners, &corner_ids, &board, &camera, &dist, &mut rvec, &mut tvec, false)? {
            return Ok(None);
        }
        let camera_from_board = iso_of(&rvec, &tvec)?;
        Ok(Some(BoardView { rms_px: reprojection_rms(&board, &corners, &corner_ids, &camera, &dist, &rvec, &tvec)?, camera_from_board, corners: n as usize }))
    }
}

/// RMS distance, px, between the board's inner corners found (`corners`,
/// `ids`) and where its pose (`rvec`, `tvec`) projects them.
fn reprojection_rms(board: &Ptr<opencv::aruco::CharucoBoard>, corners: &Mat, ids: &Mat, camera: &Mat, dist: &Mat, rvec: &Mat, tvec: &Mat) -> Result<f64, HandEyeError> {
    let all = board.chessboard_corners();
    let mut object = Vector::<opencv::core::Point3f>::new();
    for i in 0..ids.rows() {
        let id = *ids.at_2d::<i32>(i, 0)?;
        object.push(all.get(id as usize).map_err(|_| HandEyeError::Board(format!("corner id {id} not on the board")))?);
    }
    let mut projected = Vector::<opencv::core::Point2f>::new();
    opencv::calib3d::project_points_def(&object, rvec, tvec, camera, dist, &mut projected)?;
    let mut sum = 0.0;
    for (i, p) in projected.iter().enumerate() {
        let c = corners.at_2d::<opencv::core::Point2f>(i as i32, 0)?;
        sum += ((p.x - c.x) as f64).powi(2) + ((p.y - c.y) as f64).powi(2);
    }
    Ok((sum / projected.len().max(1) as f64).sqrt())
}

/// OpenCV's camera matrix and distortion vector of `k`: Brown–Conrady
/// coefficients (k1, k2, p1, p2, k3) as OpenCV takes them. librealsense's
/// inverse model maps the other way: only its zero coefficients are taken.
fn camera_matrices(k: &Intrinsics) -> Result<(Mat, Mat), HandEyeError> {
    let distorted = k.coeffs.iter().any(|&c| c != 0.0);
    if distorted && !matches!(k.model.as_str(), "brown_conrady" | "modified_brown_conrady") {
        return Err(HandEyeError::Distortion(k.model.clone()));
    }
    let camera = Mat::from_slice_2d(&[[k.fx, 0.0, k.ppx], [0.0, k.fy, k.ppy], [0.0, 0.0, 1.0]])?;
    let mut coeffs = if distorted { k.coeffs.clone() } else { Vec::new() };
    coeffs.resize(5, 0.0);
    Ok((camera, Mat::from_slice(&coeffs)?.try_clone()?))
}

fn iso_of(rvec: &Mat, tvec: &Mat) -> Result<Iso, HandEyeError> {
    let mut r = Mat::default();
    opencv::calib3d::rodrigues_def(rvec, &mut r)?;
    let m = |i: i32, j: i32| -> Result<f64, HandEyeError> { Ok(*r.at_2d::<f64>(i, j)?) };
    let rot = na::Matrix3::new(m(0, 0)?, m(0, 1)?, m(0, 2)?, m(1, 0)?, m(1, 1)?, m(1, 2)?, m(2, 0)?, m(2, 1)?, m(2, 2)?);
    let t = |i: i32| -> Result<f64, HandEyeError> { Ok(*tvec.at::<f64>(i)?) };
    let rotation = na::UnitQuaternion::from_rotation_matrix(&na::Rotation3::from_matrix(&rot));
    Ok(Iso::from_parts(na::Translation3::new(t(0)?, t(1)?, t(2)?), rotation))
}

/// One view: where the arm held its end effector, and where the camera saw
/// the board.
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    pub base_from_ee: Iso,
    pub camera_from_board: Iso,
}

/// The calibration and its check.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    pub ee_from_camera: Iso,
    pub views: usize,
    /// The board's pose in the base through each view, against their
    /// mean: the largest distance (mm) and turn (degrees). A good
    /// calibration keeps both small (millimetres, tenths of a degree).
    pub spread_mm: f64,
    pub spread_deg: f64,
}

/// The end effector ← camera transform that makes every view see the board
/// at one pose in the base (Park's method; OpenCV's `calibrateHandEye`).
pub fn solve(views: &[View]) -> Result<Calibration, HandEyeError> {
    if views.len() < MIN_VIEWS {
        return Err(HandEyeError::TooFewViews(views.len()));
    }
    let turn = views.iter().flat_map(|a| views.iter().map(move |b| a.base_from_ee.rotation.angle_to(&b.base_from_ee.rotation).to_degrees())).fold(0.0, f64::max);
    if turn < MIN_TURN_DEG {
        return Err(HandEyeError::TooLittleTurn(turn));
    }
    let (mut r_ee, mut t_ee, mut r_board, mut t_board) = (Vector::<Mat>::new(), Vector::<Mat>::new(), Vector::<Mat>::new(), Vector::<Mat>::new());
    for v in views {
        let (r, t) = mats_of(&v.base_from_ee)?;
        r_ee.push(r);
        t_ee.push(t);
        let (r, t) = mats_of(&v.camera_from_board)?;
        r_board.push(r);
        t_board.push(t);
    }
    let (mut r, mut t) = (Mat::default(), Mat::default());
    opencv::calib3d::calibrate_hand_eye(&r_ee, &t_ee, &r_board, &t_board, &mut r, &mut t, opencv::calib3d::HandEyeCalibrationMethod::CALIB_HAND_EYE_PARK)?;
    let mut rvec = Mat::default();
    opencv::calib3d::rodrigues_def(&r, &mut rvec)?;
    let ee_from_camera = iso_of(&rvec, &t)?;
    let (spread_mm, spread_deg) = spread(views, &ee_from_camera);
    Ok(Calibration { ee_from_camera, views: views.len(), spread_mm, spread_deg })
}

/// How far the board's pose in the base, through each view, lies from
/// their mean: (mm, degrees), the largest of each.
pub fn spread(views: &[View], ee_from_camera: &Iso) -> (f64, f64) {
    let base_from_board: Vec<Iso> = views.iter().map(|v| v.base_from_ee * ee_from_camera * v.camera_from_board).collect();
    let n = base_from_board.len().max(1) as f64;
    let mean_t = base_from_board.iter().map(|p| p.translation.vector).sum::<na::Vector3<f64>>() / n;
    let reference = base_from_board.first().map(|p| p.rotation).unwrap_or_default();
    let mm = base_from_board.iter().map(|p| (p.translation.vector - mean_t).norm() * 1e3).fold(0.0, f64::max);
    // Turns against the first view's: at most twice the turn about the mean.
    let deg = base_from_board.iter().map(|p| p.rotation.angle_to(&reference).to_degrees()).fold(0.0, f64::max);
    (mm, deg)
}

/// One view of a views folder: its image (relative to the folder) and the
/// end effector's pose when it was taken.
#[derive(Debug, Clone, PartialEq)]
pub struct ViewRecord {
    pub image: String,
    pub base_from_ee: Iso,
}

/// A views folder that cannot be read, and where.
#[derive(Debug, thiserror::Error)]
pub enum ViewsError {
    #[error(transparent)]
    Session(#[from] crate::session::SessionError),
    #[error("{path}:{line}: {why}")]
    Line { path: String, line: usize, why: String },
    #[error("{0}: {1}")]
    Io(String, std::io::Error),
}

/// Writes a views folder: `camera_info.json` (the session layout's) and
/// `views.jsonl`, one line per view: `{"image": "views/000.png",
/// "base_from_ee": {"position": [x, y, z], "orientation_xyzw": [x, y, z, w]}}`
/// — the end effector's pose as the arm's `ArmState.ee_pose` gives it.
pub fn write_views(dir: &std::path::Path, camera: &crate::schema::CameraInfo, views: &[ViewRecord]) -> Result<(), ViewsError> {
    let io = |p: &std::path::Path| {
        let name = p.display().to_string();
        move |e| ViewsError::Io(name, e)
    };
    let info = dir.join("camera_info.json");
    std::fs::write(&info, crate::session::camera_info_json(camera).to_string()).map_err(io(&info))?;
    let lines: Vec<String> = views
        .iter()
        .map(|v| {
            let (t, q) = (v.base_from_ee.translation.vector, v.base_from_ee.rotation.coords);
            serde_json::json!({"image": v.image, "base_from_ee": {"position": [t.x, t.y, t.z], "orientation_xyzw": [q.x, q.y, q.z, q.w]}}).to_string()
        })
        .collect();
    let path = dir.join("views.jsonl");
    std::fs::write(&path, lines.join("\n") + "\n").map_err(io(&path))
}

/// Reads a views folder written as [`write_views`] says: the camera and
/// the views, every malformed line named.
pub fn read_views(dir: &std::path::Path) -> Result<(crate::schema::CameraInfo, Vec<ViewRecord>), ViewsError> {
    let info_path = dir.join("camera_info.json");
    let text = std::fs::read_to_string(&info_path).map_err(|e| ViewsError::Io(info_path.display().to_string(), e))?;
    let json = serde_json::from_str(&text).map_err(|e| ViewsError::Line { path: info_path.display().to_string(), line: 1, why: e.to_string() })?;
    let camera = crate::session::camera_info_from_json(&json)?;
    let path = dir.join("views.jsonl");
    let text = std::fs::read_to_string(&path).map_err(|e| ViewsError::Io(path.display().to_string(), e))?;
    let mut views = Vec::new();
    for (i, l) in text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let bad = |why: String| ViewsError::Line { path: path.display().to_string(), line: i + 1, why };
        let v: serde_json::Value = serde_json::from_str(l).map_err(|e| bad(e.to_string()))?;
        let numbers = |key: &str, n: usize| -> Result<Vec<f64>, ViewsError> {
            let a: Vec<f64> = v["base_from_ee"][key].as_array().map(|a| a.iter().filter_map(|x| x.as_f64()).collect()).unwrap_or_default();
            if a.len() == n && a.iter().all(|x| x.is_finite()) { Ok(a) } else { Err(bad(format!("base_from_ee.{key}: expected {n} finite numbers"))) }
        };
        let (p, q) = (numbers("position", 3)?, numbers("orientation_xyzw", 4)?);
        let q = na::Quaternion::new(q[3], q[0], q[1], q[2]);
        if (q.norm() - 1.0).abs() > 1e-3 {
            return Err(bad(format!("base_from_ee.orientation_xyzw: not a unit quaternion (norm {:.4})", q.norm())));
        }
        let image = v["image"].as_str().ok_or_else(|| bad("image: expected a file name".into()))?.to_string();
        views.push(ViewRecord { image, base_from_ee: Iso::from_parts(na::Translation3::new(p[0], p[1], p[2]), na::UnitQuaternion::from_quaternion(q)) });
    }
    Ok((camera, views))
}

fn mats_of(p: &Iso) -> Result<(Mat, Mat), HandEyeError> {
    let r = p.rotation.to_rotation_matrix();
    let m = r.matrix();
    let rot = Mat::from_slice_2d(&[[m[(0, 0)], m[(0, 1)], m[(0, 2)]], [m[(1, 0)], m[(1, 1)], m[(1, 2)]], [m[(2, 0)], m[(2, 1)], m[(2, 2)]]])?;
    let t = p.translation.vector;
    // Translations as 3 × 1 columns: the solver reads no others.
    Ok((rot, Mat::from_slice_2d(&[[t.x], [t.y], [t.z]])?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::transforms::pose_from;

    /// Views of a board at `base_from_board` from arm poses turned about
    /// several axes, through camera `ee_from_camera`: exact board poses.
    fn exact_views(ee_from_camera: &Iso, base_from_board: &Iso) -> Vec<View> {
        let poses = [[0.0, 0.0, 0.0], [20.0, 0.0, 10.0], [0.0, -25.0, -15.0], [-15.0, 15.0, 30.0], [10.0, 20.0, -30.0], [-20.0, -10.0, 5.0]];
        poses
            .iter()
            .enumerate()
            .map(|(i, rpy)| {
                let base_from_ee = pose_from([0.3 + 0.02 * i as f64, -0.05 * i as f64, 0.45], [180.0 + rpy[0], rpy[1], rpy[2]]);
                View { camera_from_board: (base_from_ee * ee_from_camera).inverse() * base_from_board, base_from_ee }
            })
            .collect()
    }

    #[test]
    fn exact_views_give_back_the_camera_mount() {
        let truth = pose_from([0.0, 0.032, 0.058], [0.0, 0.0, -90.0]);
        let c = solve(&exact_views(&truth, &pose_from([0.6, 0.0, 0.0], [0.0, 0.0, 15.0]))).unwrap();
        let d = c.ee_from_camera.inverse() * truth;
        assert!(d.translation.vector.norm() < 1e-6 && d.rotation.angle() < 1e-6, "{:?}", c.ee_from_camera);
        assert!(c.spread_mm < 1e-3 && c.spread_deg < 1e-4, "{c:?}");
    }

    #[test]
    fn a_wrong_mount_spreads_the_board_over_the_base() {
        // The check a user reads: the board's pose through each view agrees
        // only with the true mount.
        let truth = pose_from([0.0, 0.032, 0.058], [0.0, 0.0, -90.0]);
        let views = exact_views(&truth, &pose_from([0.6, 0.0, 0.0], [0.0, 0.0, 15.0]));
        let (mm, deg) = spread(&views, &pose_from([0.0, 0.032, 0.068], [0.0, 2.0, -90.0]));
        assert!(mm > 5.0 && deg > 1.0, "{mm} mm, {deg}°");
    }

    #[test]
    fn too_few_views_or_too_little_turn_is_an_error_not_a_mount() {
        let truth = pose_from([0.0, 0.032, 0.058], [0.0, 0.0, -90.0]);
        let board = pose_from([0.6, 0.0, 0.0], [0.0, 0.0, 0.0]);
        let views = exact_views(&truth, &board);
        assert!(matches!(solve(&views[..2]), Err(HandEyeError::TooFewViews(2))));
        // Only moved, never turned.
        let moved: Vec<View> = (0..5)
            .map(|i| {
                let base_from_ee = pose_from([0.3 + 0.03 * i as f64, 0.0, 0.45], [180.0, 0.0, 0.0]);
                View { camera_from_board: (base_from_ee * truth).inverse() * board, base_from_ee }
            })
            .collect();
        assert!(matches!(solve(&moved), Err(HandEyeError::TooLittleTurn(_))));
    }

    #[test]
    fn a_board_that_cannot_exist_is_refused() {
        let bad = BoardSpec { marker_m: 0.05, ..BoardSpec::default() };
        assert!(matches!(bad.image(1000.0), Err(HandEyeError::Board(_))));
    }

    #[test]
    fn the_printed_board_is_found_and_placed_face_on() {
        // The board's own image seen face-on by a pinhole camera whose
        // focal length maps its pixels to metres at 1 m: found, at 1 m.
        let b = BoardSpec::default();
        let px_per_m = 2000.0;
        let img = b.image(px_per_m).unwrap();
        let mut framed = Mat::default();
        opencv::core::copy_make_border(&img, &mut framed, 40, 40, 40, 40, opencv::core::BORDER_CONSTANT, opencv::core::Scalar::all(255.0)).unwrap();
        let k = Intrinsics {
            width: framed.cols() as u32,
            height: framed.rows() as u32,
            fx: px_per_m,
            fy: px_per_m,
            ppx: framed.cols() as f64 / 2.0,
            ppy: framed.rows() as f64 / 2.0,
            model: "none".into(),
            coeffs: vec![],
        };
        let v = b.detect(&framed, &k).unwrap().expect("found");
        assert_eq!(v.corners, ((b.squares_x - 1) * (b.squares_y - 1)) as usize);
        assert!((v.camera_from_board.translation.z - 1.0).abs() < 0.01 && v.rms_px < 0.5, "{v:?}");
        // The board's origin is its top-left corner: 40 px in from the image's.
        let (x, y) = (v.camera_from_board.translation.x, v.camera_from_board.translation.y);
        assert!((x - (40.0 - k.ppx) / px_per_m).abs() < 0.002 && (y - (40.0 - k.ppy) / px_per_m).abs() < 0.002, "{x} {y}");
    }
}
