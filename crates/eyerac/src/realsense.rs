//! What a live Intel RealSense camera reports, in this project's schema —
//! kept here, free of librealsense, so that it is tested everywhere; the
//! capture itself is `nodes/realsense-source` with `--features live`.
//!
//! Two conventions differ from librealsense's: pixel centres are at
//! `i + 0.5` here (librealsense: at `i`), so the principal point moves by
//! half a pixel; and librealsense's extrinsic rotation is column-major.

use nalgebra as na;

use crate::schema::{CameraInfo, DepthImage, FrameRef, Image, Intrinsics, Quaternion, Transform, Vector3, encoding};

/// A stream's intrinsics as librealsense gives them (`rs2_intrinsics`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeviceIntrinsics {
    pub width: u32,
    pub height: u32,
    pub fx: f32,
    pub fy: f32,
    pub ppx: f32,
    pub ppy: f32,
    /// librealsense's model name (`none`, `brown_conrady`, …).
    pub model: &'static str,
    pub coeffs: [f32; 5],
}

impl DeviceIntrinsics {
    pub fn to_schema(&self) -> Intrinsics {
        Intrinsics {
            width: self.width,
            height: self.height,
            fx: self.fx as f64,
            fy: self.fy as f64,
            ppx: self.ppx as f64 + 0.5,
            ppy: self.ppy as f64 + 0.5,
            model: self.model.into(),
            coeffs: self.coeffs.iter().map(|&c| c as f64).collect(),
        }
    }
}

/// What a live device gave that cannot become a message.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DeviceError {
    #[error("extrinsic rotation {0:?} is not a rotation")]
    NotARotation([f32; 9]),
    #[error("depth scale {0} is not a scale")]
    DepthScale(f32),
    #[error("stride {stride} < row of {row} bytes")]
    StrideShorterThanRow { stride: usize, row: usize },
    /// `need`: None where no buffer could hold the frame (its size overflows).
    #[error("{len} bytes for {width}x{height} with stride {stride} (need {need:?})")]
    ShortBuffer { len: usize, width: u32, height: u32, stride: usize, need: Option<usize> },
    #[error(transparent)]
    Image(#[from] crate::schema::SchemaError),
}

/// `rs2_extrinsics` (rotation column-major, translation in metres) as the
/// transform that maps points of the first stream's frame into the second's.
pub fn transform_of_extrinsics(rotation: [f32; 9], translation: [f32; 3]) -> Result<Transform, DeviceError> {
    let m = na::Matrix3::from_column_slice(&rotation.map(|v| v as f64));
    if !m.iter().all(|v| v.is_finite()) || (m.transpose() * m - na::Matrix3::identity()).norm() > 1e-3 || m.determinant() < 0.0 {
        return Err(DeviceError::NotARotation(rotation));
    }
    let q = na::UnitQuaternion::from_matrix(&m);
    let c = q.coords;
    Ok(Transform { translation: Vector3 { x: translation[0] as f64, y: translation[1] as f64, z: translation[2] as f64 }, rotation: Quaternion { x: c.x, y: c.y, z: c.z, w: c.w } })
}

/// The camera model a live device reports; `depth_scale`: metres per depth unit.
pub fn camera_info(camera_id: &str, color: &DeviceIntrinsics, depth: &DeviceIntrinsics, color_from_depth: Transform, depth_scale: f32, timestamp: f64) -> Result<CameraInfo, DeviceError> {
    if !(depth_scale > 0.0 && depth_scale.is_finite()) {
        return Err(DeviceError::DepthScale(depth_scale));
    }
    Ok(CameraInfo { camera_id: camera_id.into(), color: color.to_schema(), depth: depth.to_schema(), color_from_depth, depth_scale, base_from_camera: None, timestamp })
}

/// The rows of a frame buffer (`stride` bytes apart, possibly padded) as a
/// tightly packed image of `bytes_per_pixel`; an error for a short buffer
/// or a stride shorter than a row (sizes no buffer can hold are short).
pub fn packed_rows(data: &[u8], width: u32, height: u32, stride: usize, bytes_per_pixel: usize) -> Result<Vec<u8>, DeviceError> {
    let short = |need| DeviceError::ShortBuffer { len: data.len(), width, height, stride, need };
    let row = (width as usize).checked_mul(bytes_per_pixel).ok_or(short(None))?;
    if stride < row {
        return Err(DeviceError::StrideShorterThanRow { stride, row });
    }
    let need = if height == 0 { Some(0) } else { stride.checked_mul(height as usize - 1).and_then(|n| n.checked_add(row)) };
    if need.is_none_or(|n| data.len() < n) {
        return Err(short(need));
    }
    if stride == row {
        return Ok(data[..row * height as usize].to_vec());
    }
    Ok((0..height as usize).flat_map(|r| data[r * stride..r * stride + row].iter().copied()).collect())
}

/// A bgr8 colour frame.
pub fn color_image(data: &[u8], width: u32, height: u32, stride: usize, frame: FrameRef) -> Result<Image, DeviceError> {
    let data = packed_rows(data, width, height, stride, 3)?;
    Ok(Image { width, height, encoding: encoding::BGR8.into(), data: arrow_buffer::Buffer::from_vec(data), frame })
}

/// A z16 depth frame (little-endian units of `depth_scale` metres).
pub fn depth_image(data: &[u8], width: u32, height: u32, stride: usize, depth_scale: f32, frame: FrameRef) -> Result<DepthImage, DeviceError> {
    let data = packed_rows(data, width, height, stride, 2)?;
    let d = DepthImage { width, height, encoding: encoding::MONO16.into(), data: arrow_buffer::Buffer::from_vec(data), depth_scale, frame };
    d.validate()?;
    Ok(d)
}

/// Device timestamps come in milliseconds; the schema's are seconds.
pub fn device_seconds(ms: f64) -> f64 {
    ms / 1e3
}

/// The live camera's connection: when to give a silent or failing device
/// up and open it again, with a growing pause between tries. Pure (the
/// caller passes the clock) so that a USB drop is tested without a camera;
/// `nodes/realsense-source` drives the SDK by it.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// No frame for this long: the device is gone (a USB drop stalls the
    /// pipeline's waits rather than failing them at once).
    pub silent_s: f64,
    pub first_backoff_s: f64,
    pub max_backoff_s: f64,
    open: bool,
    last_frame: f64,
    next_try: f64,
    backoff_s: f64,
    /// Opens after the first: the reconnections.
    pub reconnects: u64,
}

/// What the node does next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LinkStep {
    /// Wait for frames on the open device.
    Wait,
    /// Close it (if open) and try to open it now.
    Open,
    /// Nothing to do before the next try.
    Pause,
}

impl Link {
    pub fn new(silent_s: f64, first_backoff_s: f64, max_backoff_s: f64) -> Self {
        Self { silent_s, first_backoff_s, max_backoff_s, open: false, last_frame: f64::NEG_INFINITY, next_try: f64::NEG_INFINITY, backoff_s: first_backoff_s, reconnects: 0 }
    }

    pub fn is_open(&self) -> bool {
        self.open
    }

    /// What to do at `now`.
    pub fn step(&mut self, now: f64) -> LinkStep {
        if self.open && now - self.last_frame > self.silent_s {
            // Gone: closed, and tried again at once.
            self.open = false;
            self.next_try = now;
        }
        match (self.open, now >= self.next_try) {
            (true, _) => LinkStep::Wait,
            (false, true) => LinkStep::Open,
            (false, false) => LinkStep::Pause,
        }
    }

    /// The device opened (a first open, or a reconnection).
    pub fn opened(&mut self, now: f64) {
        if self.last_frame.is_finite() {
            self.reconnects += 1;
        }
        self.open = true;
        self.last_frame = now;
        self.backoff_s = self.first_backoff_s;
    }

    /// Opening failed (no device yet): the next try after a longer pause.
    pub fn open_failed(&mut self, now: f64) {
        self.open = false;
        self.next_try = now + self.backoff_s;
        self.backoff_s = (self.backoff_s * 2.0).min(self.max_backoff_s);
    }

    pub fn frame(&mut self, now: f64) {
        self.last_frame = now;
    }
}

impl Default for Link {
    /// 2 s of silence, tries 0.5 s apart doubling to 8 s.
    fn default() -> Self {
        Self::new(2.0, 0.5, 8.0)
    }
}

/// What the RealSense source node is asked to do (`REALSENSE_*`,
/// nodes/realsense-source's README table).
#[derive(Debug, Clone, PartialEq)]
pub enum SourceMode {
    /// Capture from a device.
    Live(LiveSettings),
    /// Play a recorded session folder at its recorded pace × `speed`,
    /// again from the start at its end where `looped`.
    Replay { dir: std::path::PathBuf, speed: f64, looped: bool },
}

/// A live capture's settings.
#[derive(Debug, Clone, PartialEq)]
pub struct LiveSettings {
    /// The device to open (None: the first found).
    pub serial: Option<String>,
    pub camera_id: String,
    pub color: (usize, usize),
    pub depth: (usize, usize),
    pub fps: usize,
}

/// Both streams' resolution unless set.
const DEFAULT_RESOLUTION: (usize, usize) = (640, 480);

fn resolution(name: &'static str, v: &str) -> Result<(usize, usize), crate::settings::SettingError> {
    let bad = || crate::settings::SettingError::new(name, v, "expected WIDTHxHEIGHT, both above 0");
    let (w, h) = v.trim().split_once('x').ok_or_else(bad)?;
    match (w.parse::<usize>(), h.parse::<usize>()) {
        (Ok(w), Ok(h)) if w > 0 && h > 0 => Ok((w, h)),
        _ => Err(bad()),
    }
}

impl SourceMode {
    /// The settings it reads.
    pub fn settings() -> Vec<crate::settings::Declared> {
        crate::settings::declared_by(Self::read)
    }

    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, crate::settings::SettingError> {
        Self::read(&crate::settings::Settings::new(get))
    }

    /// Every setting is read (and checked) in either mode, so that a
    /// configuration error is found before the device or the folder is.
    fn read(s: &crate::settings::Settings) -> Result<Self, crate::settings::SettingError> {
        use crate::settings::SettingError;
        let live = s.flag("REALSENSE_LIVE", false, "capture from a RealSense device (a build with `--features live`)")?;
        let (w, h) = DEFAULT_RESOLUTION;
        let shown = format!("{w}x{h}");
        let settings = LiveSettings {
            serial: s.optional("REALSENSE_SERIAL", "the serial number of the device to open (unset: the first found)"),
            camera_id: s.text("REALSENSE_CAMERA_ID", "robot", "`camera_id` of every frame"),
            color: s.custom("REALSENSE_COLOR", "WIDTHxHEIGHT", &shown, "the colour stream's resolution", |v| resolution("REALSENSE_COLOR", v))?.unwrap_or(DEFAULT_RESOLUTION),
            depth: s.custom("REALSENSE_DEPTH", "WIDTHxHEIGHT", &shown, "the depth stream's resolution", |v| resolution("REALSENSE_DEPTH", v))?.unwrap_or(DEFAULT_RESOLUTION),
            fps: s.integer("REALSENSE_FPS", 30usize, "both streams' rate (Hz)")?,
        };
        let replay = s.optional("REALSENSE_REPLAY", "a session folder to play (camera_info.json, robot/color, robot/depth, robot.jsonl)");
        let looped = s.flag("REALSENSE_LOOP", false, "replay: start again at the end (device time and frame index keep increasing)")?;
        let speed = s.number("REALSENSE_SPEED", 1.0, "replay: playback speed against the recording")?;
        match (live, replay) {
            (true, Some(_)) => Err(SettingError::new("REALSENSE_LIVE/REALSENSE_REPLAY", "both", "choose one")),
            (true, None) => Ok(Self::Live(settings)),
            (false, Some(dir)) => Ok(Self::Replay { dir: dir.into(), speed, looped }),
            (false, None) => Err(SettingError::new("REALSENSE_LIVE/REALSENSE_REPLAY", "neither", "give --live (a RealSense device) or --replay DIR (a recorded session folder)")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d435_color() -> DeviceIntrinsics {
        DeviceIntrinsics { width: 640, height: 480, fx: 615.0, fy: 615.5, ppx: 319.5, ppy: 239.5, model: "inverse_brown_conrady", coeffs: [0.0; 5] }
    }

    #[test]
    fn principal_point_moves_to_pixel_centres() {
        let i = d435_color().to_schema();
        assert_eq!((i.ppx, i.ppy), (320.0, 240.0));
        assert_eq!(i.model, "inverse_brown_conrady");
        assert_eq!(i.coeffs.len(), 5);
        // The lens accepts what the device reports.
        crate::localizer::lens::Lens::new(&i).unwrap();
    }

    #[test]
    fn extrinsics_are_read_column_major() {
        // 90° about z: column-major [c, s, 0, -s, c, 0, 0, 0, 1].
        let t = transform_of_extrinsics([0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.015, 0.0, 0.0]).unwrap();
        let q = na::UnitQuaternion::from_quaternion(na::Quaternion::new(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z));
        let x = q * na::Vector3::x();
        assert!((x - na::Vector3::y()).norm() < 1e-6, "x maps to {x}");
        assert_eq!(t.translation.x, 0.015f32 as f64);
        assert!(transform_of_extrinsics([2.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], [0.0; 3]).is_err());
        assert!(transform_of_extrinsics([-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], [0.0; 3]).is_err(), "a mirror is no rotation");
    }

    #[test]
    fn padded_rows_are_packed_and_short_buffers_refused() {
        let data: Vec<u8> = (0..2 * 8).map(|i| i as u8).collect();
        assert_eq!(packed_rows(&data, 2, 2, 8, 3).unwrap(), vec![0, 1, 2, 3, 4, 5, 8, 9, 10, 11, 12, 13]);
        assert!(packed_rows(&data[..10], 2, 2, 8, 3).is_err());
        assert_eq!(packed_rows(&data, 3, 2, 8, 3), Err(DeviceError::StrideShorterThanRow { stride: 8, row: 9 }));
        // Sizes no buffer holds are a short buffer, not an overflow.
        assert!(matches!(packed_rows(&data, u32::MAX, u32::MAX, usize::MAX, 3), Err(DeviceError::ShortBuffer { need: None, .. })));
        assert!(matches!(packed_rows(&data, 2, u32::MAX, usize::MAX / 2, 3), Err(DeviceError::ShortBuffer { need: None, .. })));
        let img = color_image(&data[..12], 2, 2, 6, FrameRef::default()).unwrap();
        img.validate().unwrap();
        let d = depth_image(&[1, 0, 2, 0, 9, 9, 3, 0, 4, 0, 9, 9], 2, 2, 6, 0.001, FrameRef::default()).unwrap();
        assert_eq!((d.raw_at(0, 0), d.raw_at(1, 0), d.raw_at(0, 1), d.raw_at(1, 1)), (Some(1), Some(2), Some(3), Some(4)));
        assert!(camera_info("robot", &d435_color(), &d435_color(), transform_of_extrinsics([1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0], [0.0; 3]).unwrap(), 0.0, 0.0).is_err());
    }

    #[test]
    fn a_dropped_camera_is_closed_after_its_silence_and_reopened_with_a_growing_pause() {
        let mut l = Link::default();
        // No device at start: tries 0.5, 1, 2, 4, 8, 8 s apart.
        let mut t = 0.0;
        let mut pauses = Vec::new();
        for _ in 0..6 {
            assert_eq!(l.step(t), LinkStep::Open);
            l.open_failed(t);
            let next = (0..2000).map(|k| t + k as f64 * 0.01).find(|&u| l.clone().step(u) == LinkStep::Open).unwrap();
            pauses.push(((next - t) * 100.0).round() / 100.0);
            t = next;
        }
        assert_eq!(pauses, [0.5, 1.0, 2.0, 4.0, 8.0, 8.0]);
        // Plugged in: open, frames keep it so.
        assert_eq!(l.step(t), LinkStep::Open);
        l.opened(t);
        for k in 1..=30 {
            l.frame(t + k as f64 / 30.0);
            assert_eq!(l.step(t + k as f64 / 30.0), LinkStep::Wait);
        }
        assert_eq!(l.reconnects, 0, "the first open is no reconnection");
        // USB drop: frames stop; 2 s later it is given up and tried at once.
        let last = t + 1.0;
        assert_eq!(l.step(last + 1.9), LinkStep::Wait);
        assert_eq!(l.step(last + 2.1), LinkStep::Open);
        assert!(!l.is_open());
        l.open_failed(last + 2.1);
        assert_eq!(l.step(last + 2.3), LinkStep::Pause, "the pause starts short again after a good connection");
        assert_eq!(l.step(last + 2.7), LinkStep::Open);
        l.opened(last + 2.7);
        assert_eq!(l.reconnects, 1);
        assert_eq!(l.step(last + 2.8), LinkStep::Wait);
    }

    #[test]
    fn the_source_is_asked_for_one_mode_and_a_bad_resolution_is_named() {
        let from = |given: &'static [(&'static str, &'static str)]| SourceMode::from_settings(move |k| given.iter().find(|g| g.0 == k).map(|g| g.1.to_string()));
        let live = from(&[("REALSENSE_LIVE", "yes"), ("REALSENSE_COLOR", "1280x720"), ("REALSENSE_SERIAL", " ")]).unwrap();
        assert_eq!(live, SourceMode::Live(LiveSettings { serial: None, camera_id: "robot".into(), color: (1280, 720), depth: (640, 480), fps: 30 }));
        assert_eq!(from(&[("REALSENSE_REPLAY", "/s"), ("REALSENSE_LOOP", "1")]).unwrap(), SourceMode::Replay { dir: "/s".into(), speed: 1.0, looped: true });
        assert!(from(&[]).unwrap_err().expected.contains("--replay"));
        assert!(from(&[("REALSENSE_LIVE", "1"), ("REALSENSE_REPLAY", "/s")]).is_err());
        for bad in ["640", "0x480", "axb"] {
            let e = SourceMode::from_settings(|k| match k {
                "REALSENSE_REPLAY" => Some("/s".into()),
                "REALSENSE_DEPTH" => Some(bad.into()),
                _ => None,
            })
            .unwrap_err();
            assert_eq!(e.key, "REALSENSE_DEPTH", "{bad}: checked in replay too");
        }
    }
}
