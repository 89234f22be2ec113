//! Per-frame ground truth, computed from the same ray cast as the image.

use serde::{Deserialize, Serialize};

use super::camera::Camera;
use super::render::{Raster, unoccluded_pixels, visible_box};
use super::world::{Owner, World};

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct ObjectTruth {
    pub id: String,
    pub class: String,
    pub class_id: u32,
    /// Geometric centre in the robot base frame, metres.
    pub position: [f64; 3],
    /// Camera z of the centre, metres.
    pub depth_m: f64,
    /// Visible pixels' box `[x, y, width, height]` (None: not visible).
    pub bbox: Option<[u32; 4]>,
    pub visible_px: u32,
    /// Visible share of what the object would cover unoccluded.
    pub visible_fraction: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct PictogramTruth {
    /// The object the card is attached to.
    pub object_id: String,
    pub task: String,
    pub class_id: u32,
    pub bbox: Option<[u32; 4]>,
    /// Projected 3D corners (TL, TR, BR, BL), pixels; None behind the camera.
    pub corners_px: Option<[[f64; 2]; 4]>,
    pub visible_fraction: f64,
    /// All four corners inside the image.
    pub fully_in_view: bool,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct GazeTruth {
    /// Normalized, origin bottom-left, as the tracker reports it (noise included).
    pub norm: [f64; 2],
    /// What the scenario told the eyes to look at (`pictogram:cup-1`, `away`, …).
    pub intended: String,
    /// What the noisy gaze actually lands on (`pictogram:<object id>`, `object:<id>`, None).
    pub on: Option<String>,
}

#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct FrameTruth {
    pub camera: String,
    pub frame_index: u64,
    /// Seconds since the scenario started.
    pub t: f64,
    pub width: u32,
    pub height: u32,
    pub objects: Vec<ObjectTruth>,
    pub pictograms: Vec<PictogramTruth>,
    pub gaze: Option<GazeTruth>,
}

impl FrameTruth {
    /// Re-expresses a truth computed on a downscaled render in the pixels
    /// of the full-resolution camera `full`.
    pub fn scale_to(&mut self, full: &Camera, world: &World, factor: f64) {
        let sb = |b: [u32; 4]| {
            let x0 = (b[0] as f64 * factor).floor();
            let y0 = (b[1] as f64 * factor).floor();
            let x1 = (((b[0] + b[2]) as f64) * factor).ceil().min(full.intrinsics.width as f64);
            let y1 = (((b[1] + b[3]) as f64) * factor).ceil().min(full.intrinsics.height as f64);
            [x0 as u32, y0 as u32, (x1 - x0) as u32, (y1 - y0) as u32]
        };
        self.width = full.intrinsics.width;
        self.height = full.intrinsics.height;
        for o in &mut self.objects {
            o.bbox = o.bbox.map(sb);
            o.visible_px = (o.visible_px as f64 * factor * factor).round() as u32;
        }
        for (p, info) in self.pictograms.iter_mut().zip(&world.pictograms) {
            p.bbox = p.bbox.map(sb);
            p.corners_px = info.corners.iter().map(|c| full.project(c)).collect::<Option<Vec<_>>>().map(|c| [c[0], c[1], c[2], c[3]]);
        }
    }
}

pub fn owner_name(world: &World, owner: Owner) -> Option<String> {
    match owner {
        Owner::Background => None,
        Owner::Object(i) => Some(format!("object:{}", world.objects[i].id)),
        Owner::Pictogram(j) => Some(format!("pictogram:{}", world.objects[world.pictograms[j].object].id)),
    }
}

pub fn frame_truth(world: &World, cam: &Camera, r: &Raster, camera: &str, frame_index: u64, t: f64) -> FrameTruth {
    let (w, h) = (r.width as f64, r.height as f64);
    let fraction = |prim: usize, visible: u32| {
        let full = unoccluded_pixels(world, cam, prim);
        if full == 0 { 0.0 } else { (visible as f64 / full as f64).min(1.0) }
    };
    let objects = world
        .objects
        .iter()
        .enumerate()
        .map(|(i, o)| {
            let vis = visible_box(&r.ids, r.width, Owner::Object(i));
            let visible_px = vis.map_or(0, |v| v.1);
            ObjectTruth {
                id: o.id.clone(),
                class: o.class.clone(),
                class_id: o.class_id,
                position: [o.centre.x, o.centre.y, o.centre.z],
                depth_m: cam.depth_of(&o.centre),
                bbox: vis.map(|v| v.0),
                visible_px,
                visible_fraction: fraction(o.prim, visible_px),
            }
        })
        .collect();
    let pictograms = world
        .pictograms
        .iter()
        .enumerate()
        .map(|(j, p)| {
            let vis = visible_box(&r.ids, r.width, Owner::Pictogram(j));
            let corners: Option<Vec<[f64; 2]>> = p.corners.iter().map(|c| cam.project(c)).collect();
            let corners_px = corners.map(|c| [c[0], c[1], c[2], c[3]]);
            let fully_in_view = corners_px.is_some_and(|c| c.iter().all(|q| q[0] >= 0.0 && q[1] >= 0.0 && q[0] <= w && q[1] <= h));
            PictogramTruth {
                object_id: world.objects[p.object].id.clone(),
                task: p.task.clone(),
                class_id: p.class_id,
                bbox: vis.map(|v| v.0),
                corners_px,
                visible_fraction: fraction(p.prim, vis.map_or(0, |v| v.1)),
                fully_in_view,
            }
        })
        .collect();
    FrameTruth { camera: camera.into(), frame_index, t, width: r.width as u32, height: r.height as u32, objects, pictograms, gaze: None }
}
