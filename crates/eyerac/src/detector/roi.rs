//! The region of interest around the gaze the pictogram detector runs on
//! (a native-resolution square of the world frame, its boxes mapped back),
//! and which frames a detector runs on: on demand, and only fresh ones.

use super::*;

/// The region of interest a detector runs on: a `side_px` square centred on
/// `centre_px` (a gaze point), moved to lie inside the `width`×`height`
/// frame rather than cut by its border (a square the frame cannot hold is
/// cut to it). `[x, y, w, h]`; None for a non-finite centre or empty frame.
/// Training crops (scene export) and the operator's ROI both come from here.
pub fn roi_window(centre_px: [f64; 2], side_px: u32, width: u32, height: u32) -> Option<[u32; 4]> {
    if !(centre_px[0].is_finite() && centre_px[1].is_finite()) || width == 0 || height == 0 || side_px == 0 {
        return None;
    }
    let place = |c: f64, frame: u32| {
        let side = side_px.min(frame);
        let start = (c - side as f64 / 2.0).round().clamp(0.0, (frame - side) as f64);
        (start as u32, side)
    };
    let (x, w) = place(centre_px[0], width);
    let (y, h) = place(centre_px[1], height);
    Some([x, y, w, h])
}

/// Region `roi` (`[x, y, w, h]`, inside the image) of a validated image, as
/// an image of its own (same encoding and frame).
pub fn crop_image(image: &Image, roi: [u32; 4]) -> Result<Image, DetectorError> {
    image.validate()?;
    let bpp = encoding::bytes_per_pixel(&image.encoding).ok_or_else(|| DetectorError::Encoding(image.encoding.clone()))?;
    let [x, y, w, h] = roi;
    let fits = x.checked_add(w).is_some_and(|r| r <= image.width) && y.checked_add(h).is_some_and(|b| b <= image.height);
    if w == 0 || h == 0 || !fits {
        return Err(DetectorError::RegionOutside { roi, width: image.width, height: image.height });
    }
    let stride = image.width as usize * bpp;
    let mut data = Vec::with_capacity(w as usize * h as usize * bpp);
    for row in y..y + h {
        let start = row as usize * stride + x as usize * bpp;
        data.extend_from_slice(&image.data[start..start + w as usize * bpp]);
    }
    Ok(Image { width: w, height: h, encoding: image.encoding.clone(), data: arrow_buffer::Buffer::from_vec(data), frame: image.frame.clone() })
}

/// Which frames a detector runs on when it runs on demand: every frame for
/// `hold_s` after each trigger (a dwell under way: the decision will want
/// the newest boxes), else one frame every `idle_period_s` (so whoever
/// watches the detector still hears it). Host clock, seconds.
#[derive(Debug, Clone, PartialEq)]
pub struct OnDemand {
    pub hold_s: f64,
    pub idle_period_s: f64,
    /// Every frame until then.
    until: f64,
    /// When a frame was last run on.
    last_run: Option<f64>,
}

impl OnDemand {
    /// Refuses a hold or an idle period that is not a positive finite time
    /// (the settings they come from: `YOLO_TRIGGER_HOLD_S`, `YOLO_IDLE_PERIOD_S`).
    pub fn new(hold_s: f64, idle_period_s: f64) -> Result<Self, SettingError> {
        for (key, v) in [("YOLO_TRIGGER_HOLD_S", hold_s), ("YOLO_IDLE_PERIOD_S", idle_period_s)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(SettingError::new(key, v, "a positive time, seconds"));
            }
        }
        Ok(Self { hold_s, idle_period_s, until: f64::NEG_INFINITY, last_run: None })
    }

    /// A trigger at `now` (a non-finite time is ignored: false).
    pub fn trigger(&mut self, now: f64) -> bool {
        if !now.is_finite() {
            return false;
        }
        self.until = self.until.max(now + self.hold_s);
        true
    }

    /// Whether the frame arriving at `now` is run on (and if so, counted as run).
    pub fn wants(&mut self, now: f64) -> bool {
        // A clock that went back runs too: the detector is never silent for good.
        let run = now <= self.until || self.last_run.is_none_or(|t| !(0.0..self.idle_period_s).contains(&(now - t)));
        if run {
            self.last_run = Some(now);
        }
        run
    }
}

/// Frames that waited behind the model's last run are passed over: the
/// newest frame dora kept is behind them, and boxes of an old frame only
/// age the decision (a slow machine then detected every frame twice as old
/// as its run: the matcher found no fresh frame with boxes). A frame waited
/// where its age at its turn exceeds the least age of the last `WINDOW`
/// frames (the way from the camera, whatever it is: Capture's own
/// pipeline, another machine's clock) by more than `max_wait_s`. At most
/// `MAX_IN_ROW` are passed over in a row, so a camera whose frames come
/// late in bursts is still detected, one frame in three.
#[derive(Debug, Clone, PartialEq)]
pub struct FreshFrames {
    /// Waited longer than this beyond the recent least age: passed over.
    pub max_wait_s: f64,
    ages: std::collections::VecDeque<f64>,
    passed_in_row: u32,
}

impl FreshFrames {
    pub const MAX_IN_ROW: u32 = 2;
    /// Frames the least age is taken over (a second at 30 fps).
    pub const WINDOW: usize = 30;

    /// Refuses a wait that is not a positive finite time (the setting it
    /// comes from: `YOLO_MAX_FRAME_WAIT_S`).
    pub fn new(max_wait_s: f64) -> Result<Self, SettingError> {
        if !(max_wait_s > 0.0 && max_wait_s.is_finite()) {
            return Err(SettingError::new("YOLO_MAX_FRAME_WAIT_S", max_wait_s, "a positive time, seconds"));
        }
        Ok(Self { max_wait_s, ages: std::collections::VecDeque::with_capacity(Self::WINDOW), passed_in_row: 0 })
    }

    /// Whether the frame taken at `taken_s` is run on at `now` (both host
    /// clock); false: pass it over. A time that cannot be compared runs.
    pub fn wants(&mut self, taken_s: f64, now: f64) -> bool {
        let age = now - taken_s;
        if !age.is_finite() {
            return true;
        }
        if self.ages.len() == Self::WINDOW {
            self.ages.pop_front();
        }
        self.ages.push_back(age);
        let least = self.ages.iter().copied().fold(f64::INFINITY, f64::min);
        if age - least > self.max_wait_s && self.passed_in_row < Self::MAX_IN_ROW {
            self.passed_in_row += 1;
            return false;
        }
        self.passed_in_row = 0;
        true
    }
}

/// Where the pictogram detector looks: the region of interest around the
/// latest gaze point, while it is recent. The user selects by looking, so
/// a card far from the gaze needs no detecting; a native-resolution region
/// shows a 5 cm card at 0.8 m with ~50 px, a whole frame letterboxed to the
/// model's input with ~8.
#[derive(Debug, Clone, PartialEq)]
pub struct GazeRegion {
    pub side_px: u32,
    /// A gaze point older than this (host clock) places no region.
    pub max_age_s: f64,
    /// Latest point: normalized (origin bottom-left) and its host time.
    last: Option<([f64; 2], f64)>,
}

impl GazeRegion {
    pub fn new(side_px: u32, max_age_s: f64) -> Self {
        Self { side_px, max_age_s, last: None }
    }

    /// A gaze or fixation position; a non-finite one is ignored (false).
    pub fn on_gaze(&mut self, norm: [f64; 2], host_s: f64) -> bool {
        if !(norm[0].is_finite() && norm[1].is_finite() && host_s.is_finite()) {
            return false;
        }
        if self.last.is_none_or(|(_, t)| host_s >= t) {
            self.last = Some((norm, host_s));
        }
        true
    }

    /// The region for a `width`×`height` frame at host time `now`: None
    /// while no recent gaze point is known.
    pub fn region(&self, width: u32, height: u32, now: f64) -> Option<[u32; 4]> {
        let (norm, t) = self.last?;
        if now - t > self.max_age_s {
            return None;
        }
        roi_window([norm[0] * width as f64, (1.0 - norm[1]) * height as f64], self.side_px, width, height)
    }
}
