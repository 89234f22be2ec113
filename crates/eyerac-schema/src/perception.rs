//! What the eyes and the detectors report, and the selection the gaze
//! cursor makes of them.

use super::*;

/// `std/vision/v1/BoundingBox`: top-left corner and size in pixels.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BoundingBox {
    pub x: f32,
    pub y: f32,
    pub width: f32,
    pub height: f32,
    pub confidence: f32,
    pub label: String,
}

impl BoundingBox {
    /// `[x, y, width, height]`, the order [`iou_xywh`] and the evaluation's records take.
    pub fn xywh(&self) -> [f32; 4] {
        [self.x, self.y, self.width, self.height]
    }

    pub fn iou(&self, other: &BoundingBox) -> f32 {
        iou_xywh(self.xywh().map(f64::from), other.xywh().map(f64::from)) as f32
    }
}

/// Intersection over union of two `[x, y, width, height]` boxes (top-left
/// corner and size); 0 where neither has an area. The one IoU of the
/// project: the detector's NMS, the matcher's frame-to-frame agreement and
/// the evaluation's scoring all use it.
pub fn iou_xywh(a: [f64; 4], b: [f64; 4]) -> f64 {
    let ix = ((a[0] + a[2]).min(b[0] + b[2]) - a[0].max(b[0])).max(0.0);
    let iy = ((a[1] + a[3]).min(b[1] + b[3]) - a[1].max(b[1])).max(0.0);
    let inter = ix * iy;
    let union = a[2] * a[3] + b[2] * b[3] - inter;
    if union > 0.0 { inter / union } else { 0.0 }
}

impl Nested for BoundingBox {
    fn to_row(&self) -> Row {
        Row::new().f32("x", self.x).f32("y", self.y).f32("width", self.width).f32("height", self.height).f32("confidence", self.confidence).str("label", &self.label)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self { x: r.f32("x")?, y: r.f32("y")?, width: r.f32("width")?, height: r.f32("height")?, confidence: r.f32("confidence")?, label: r.str("label")? })
    }
}

/// Detections on one frame (superset of `std/vision/v1/Detection`);
/// `class_ids[i]` is the model's class index of `boxes[i]`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Detections {
    pub boxes: Vec<BoundingBox>,
    pub class_ids: Vec<u32>,
    /// The frame the detector ran on; boxes are in its pixels.
    pub frame: FrameRef,
    pub image_width: u32,
    pub image_height: u32,
    /// Model name and version, so consumers can tell a swapped model.
    pub model: String,
}

impl Nested for Detections {
    fn to_row(&self) -> Row {
        Row::new()
            .children("boxes", &self.boxes)
            .u32s("class_ids", &self.class_ids)
            .child("frame", &self.frame)
            .u32("image_width", self.image_width)
            .u32("image_height", self.image_height)
            .str("model", &self.model)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        let d = Self {
            boxes: r.children("boxes")?,
            class_ids: r.u32s("class_ids")?,
            frame: r.child("frame")?,
            image_width: r.u32("image_width")?,
            image_height: r.u32("image_height")?,
            model: r.str("model")?,
        };
        if d.boxes.len() != d.class_ids.len() {
            return Err(SchemaError::Invalid { field: "class_ids".into(), reason: format!("{} class ids for {} boxes", d.class_ids.len(), d.boxes.len()) });
        }
        Ok(d)
    }
}

impl Message for Detections {
    const URN: &'static str = "eyerac/v1/Detections";
}

/// One datum of Pupil's online fixation detector, kept whole: the consumer
/// computes dwell over a run of one `id`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Fixation {
    pub id: u64,
    /// Window start, seconds, Pupil clock.
    pub timestamp: f64,
    pub host_timestamp: f64,
    /// Normalized position, origin bottom-left; may lie outside [0, 1].
    pub norm_x: f64,
    pub norm_y: f64,
    pub duration_ms: f64,
    pub dispersion_deg: f64,
    pub confidence: f64,
    pub method: String,
}

impl Nested for Fixation {
    fn to_row(&self) -> Row {
        Row::new()
            .u64("id", self.id)
            .f64("timestamp", self.timestamp)
            .f64("host_timestamp", self.host_timestamp)
            .f64("norm_x", self.norm_x)
            .f64("norm_y", self.norm_y)
            .f64("duration_ms", self.duration_ms)
            .f64("dispersion_deg", self.dispersion_deg)
            .f64("confidence", self.confidence)
            .str("method", &self.method)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self {
            id: r.u64("id")?,
            timestamp: r.f64("timestamp")?,
            host_timestamp: r.f64("host_timestamp")?,
            norm_x: r.f64("norm_x")?,
            norm_y: r.f64("norm_y")?,
            duration_ms: r.f64("duration_ms")?,
            dispersion_deg: r.f64("dispersion_deg")?,
            confidence: r.f64("confidence")?,
            method: r.str("method")?,
        })
    }
}

impl Message for Fixation {
    const URN: &'static str = "eyerac/v1/Fixation";
}

/// One gaze datum (only when the source is asked to subscribe to `gaze.`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Gaze {
    pub topic: String,
    pub timestamp: f64,
    pub host_timestamp: f64,
    pub norm_x: f64,
    pub norm_y: f64,
    pub confidence: f64,
}

impl Nested for Gaze {
    fn to_row(&self) -> Row {
        Row::new()
            .str("topic", &self.topic)
            .f64("timestamp", self.timestamp)
            .f64("host_timestamp", self.host_timestamp)
            .f64("norm_x", self.norm_x)
            .f64("norm_y", self.norm_y)
            .f64("confidence", self.confidence)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self {
            topic: r.str("topic")?,
            timestamp: r.f64("timestamp")?,
            host_timestamp: r.f64("host_timestamp")?,
            norm_x: r.f64("norm_x")?,
            norm_y: r.f64("norm_y")?,
            confidence: r.f64("confidence")?,
        })
    }
}

impl Message for Gaze {
    const URN: &'static str = "eyerac/v1/Gaze";
}

/// A task selected by gaze: what to do, on which kind of object, and the
/// cutout of the user's view that shows the object.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Selection {
    pub selection_id: u64,
    pub task: String,
    /// Object class names the task accepts (from the task catalog).
    pub allowed_classes: Vec<String>,
    /// The pictogram's box in the source frame.
    pub pictogram: BoundingBox,
    /// The grown, clamped cutout; its `frame` is the source frame.
    pub cutout: Image,
    /// Top-left of the cutout in the source frame's pixels.
    pub cutout_x: u32,
    pub cutout_y: u32,
    pub fixation_id: u64,
    pub dwell_ms: f64,
    /// When the dwell was complete, host clock (Unix s): the end of the
    /// fixation run on the eye tracker's clock, moved to the host's with the
    /// fixation's own offset — where the user's wait for the robot starts.
    pub dwell_end_host: f64,
    /// Host clock (Unix s) after which no goal of this selection may start:
    /// when the gaze cursor gives up waiting and tells the user so.
    pub deadline_host: f64,
    /// Class names for the secondary object; empty when the task needs none.
    pub secondary_classes: Vec<String>,
    pub secondary_cutout: Option<Image>,
    /// Which build of the gaze cursor, loaded when, made it
    /// (`telemetry::producer`; empty in-process): a hot swap is visible
    /// in the data.
    pub producer: String,
}

impl Nested for Selection {
    fn to_row(&self) -> Row {
        Row::new()
            .u64("selection_id", self.selection_id)
            .str("task", &self.task)
            .strs("allowed_classes", &self.allowed_classes)
            .child("pictogram", &self.pictogram)
            .child("cutout", &self.cutout)
            .u32("cutout_x", self.cutout_x)
            .u32("cutout_y", self.cutout_y)
            .u64("fixation_id", self.fixation_id)
            .f64("dwell_ms", self.dwell_ms)
            .f64("dwell_end_host", self.dwell_end_host)
            .f64("deadline_host", self.deadline_host)
            .strs("secondary_classes", &self.secondary_classes)
            .opt_child("secondary_cutout", self.secondary_cutout.as_ref())
            .str("producer", &self.producer)
    }
    fn from_reader(r: &Reader<'_>) -> Result<Self, SchemaError> {
        Ok(Self {
            selection_id: r.u64("selection_id")?,
            task: r.str("task")?,
            allowed_classes: r.strs("allowed_classes")?,
            pictogram: r.child("pictogram")?,
            cutout: r.child("cutout")?,
            cutout_x: r.u32("cutout_x")?,
            cutout_y: r.u32("cutout_y")?,
            fixation_id: r.u64("fixation_id")?,
            dwell_ms: r.f64("dwell_ms")?,
            dwell_end_host: r.f64("dwell_end_host")?,
            deadline_host: r.f64("deadline_host")?,
            secondary_classes: r.strs("secondary_classes")?,
            secondary_cutout: r.opt_child("secondary_cutout")?,
            producer: r.str("producer")?,
        })
    }
}

impl Message for Selection {
    const URN: &'static str = "eyerac/v1/Selection";
}
