//! A scene built for rendering: shapes with their textures, and the facts
//! the ground truth needs (object identities, classes, pictogram corners).

use crate::SimError;
use std::path::Path;

use nalgebra as na;

use super::camera::{Iso, P3, V3};
use super::geometry::{Face, Hit, Shape};
use super::pictogram;
use super::spec::{Lighting, ObjectLibrary, SceneSpec, ShapeSpec};
use super::texture::{self, Texture};
use eyerac::catalog::Catalog;

/// Who a pixel belongs to. Encoded in id buffers as 0 (background),
/// `OBJECT_BASE + i`, `PICTOGRAM_BASE + j`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Owner {
    Background,
    Object(usize),
    Pictogram(usize),
}

pub const OBJECT_BASE: u32 = 1;
pub const PICTOGRAM_BASE: u32 = 10_000;

impl Owner {
    pub fn code(self) -> u32 {
        match self {
            Owner::Background => 0,
            Owner::Object(i) => OBJECT_BASE + i as u32,
            Owner::Pictogram(j) => PICTOGRAM_BASE + j as u32,
        }
    }
    pub fn from_code(c: u32) -> Self {
        match c {
            0 => Owner::Background,
            c if c >= PICTOGRAM_BASE => Owner::Pictogram((c - PICTOGRAM_BASE) as usize),
            c => Owner::Object((c - OBJECT_BASE) as usize),
        }
    }
}

pub struct Prim {
    pub shape: Shape,
    pub owner: Owner,
    pub side: usize,
    pub top: usize,
}

#[derive(Debug, Clone)]
pub struct ObjectInfo {
    pub id: String,
    pub class: String,
    pub class_id: u32,
    /// Geometric centre, robot base frame.
    pub centre: P3,
    pub prim: usize,
}

#[derive(Debug, Clone)]
pub struct PictogramInfo {
    /// Index into `objects` of the object the card is attached to.
    pub object: usize,
    pub task: String,
    pub class_id: u32,
    /// Corners: top-left, top-right, bottom-right, bottom-left as seen from the front.
    pub corners: [P3; 4],
    pub centre: P3,
    pub prim: usize,
}

pub struct World {
    pub prims: Vec<Prim>,
    pub textures: Vec<Texture>,
    pub objects: Vec<ObjectInfo>,
    pub pictograms: Vec<PictogramInfo>,
    pub lighting: Lighting,
    light_dir: V3,
}

/// What to take from a scene file for one view.
#[derive(Debug, Clone, Default)]
pub struct BuildOptions {
    /// Leave the pictogram cards out (SU3.2's robot scene).
    pub without_pictograms: bool,
    /// Cards showing another task: object id → task, `"*"` for all (SU2).
    pub pictogram_tasks: std::collections::BTreeMap<String, String>,
}

/// Gap between a card and its object's surface, metres.
const CARD_GAP: f64 = 0.002;

impl World {
    pub fn build(scene: &SceneSpec, lib: &ObjectLibrary, catalog: &Catalog, icons_dir: &Path, opts: &BuildOptions) -> Result<Self, SimError> {
        let mut w = World {
            prims: Vec::new(),
            textures: Vec::new(),
            objects: Vec::new(),
            pictograms: Vec::new(),
            lighting: scene.lighting,
            light_dir: V3::from(scene.lighting.direction).try_normalize(1e-9).ok_or_else(|| SimError::invalid("lighting.direction", "is zero"))?,
        };
        let tex = |w: &mut World, spec: &texture::TextureSpec, dir: &Path, repeat: [f64; 2]| -> Result<usize, SimError> {
            w.textures.push(texture::load(spec, dir)?.with_repeat(repeat));
            Ok(w.textures.len() - 1)
        };
        // Table top at z = 0, a slab 3 cm thick; floor and back wall.
        let t = &scene.table;
        let table_tex = tex(&mut w, &t.texture, &scene.dir, t.repeat)?;
        w.prims.push(Prim {
            shape: Shape::cuboid(&Iso::translation(t.centre[0], t.centre[1], -0.015), V3::new(t.size[0] / 2.0, t.size[1] / 2.0, 0.015)),
            owner: Owner::Background,
            side: table_tex,
            top: table_tex,
        });
        let r = &scene.room;
        let floor = tex(&mut w, &r.floor, &scene.dir, r.floor_repeat)?;
        w.prims.push(Prim { shape: Shape::Rect { centre: P3::new(0.0, 0.0, r.floor_z), u: V3::x(), v: V3::y(), hu: 20.0, hv: 20.0 }, owner: Owner::Background, side: floor, top: floor });
        let wall = tex(&mut w, &r.wall, &scene.dir, r.wall_repeat)?;
        let wall_rect = |centre: P3, hu: f64, hv: f64| Shape::Rect { centre, u: -V3::y(), v: -V3::z(), hu, hv };
        w.prims.push(Prim { shape: wall_rect(P3::new(r.wall_x, 0.0, r.floor_z + 10.0), 20.0, 10.0), owner: Owner::Background, side: wall, top: wall });
        for p in &r.posters {
            let pt = tex(&mut w, &p.texture, &scene.dir, [1.0, 1.0])?;
            w.prims.push(Prim { shape: wall_rect(P3::new(r.wall_x - 0.003, p.centre[0], p.centre[1]), p.size[0] / 2.0, p.size[1] / 2.0), owner: Owner::Background, side: pt, top: pt });
        }
        for o in &scene.objects {
            let ty = lib.types.get(&o.kind).ok_or_else(|| SimError::invalid(format!("object {}", o.id), format!("unknown type {:?}", o.kind)))?;
            let side = tex(&mut w, &ty.side, &lib.dir, [1.0, 1.0])?;
            let top = tex(&mut w, &ty.top, &lib.dir, [1.0, 1.0])?;
            let yaw = o.yaw_deg.to_radians();
            let (shape, centre) = match &ty.shape {
                ShapeSpec::Cylinder { radius, height } => (Shape::Cylinder { base: P3::new(o.at[0], o.at[1], 0.0), radius: *radius, height: *height }, P3::new(o.at[0], o.at[1], height / 2.0)),
                ShapeSpec::Box { size } => {
                    let c = P3::new(o.at[0], o.at[1], size[2] / 2.0);
                    let pose = Iso::from_parts(na::Translation3::from(c.coords), na::UnitQuaternion::from_euler_angles(0.0, 0.0, yaw));
                    (Shape::cuboid(&pose, V3::new(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0)), c)
                }
            };
            let class_id = lib.class_id(&ty.class).expect("checked at load");
            w.prims.push(Prim { shape, owner: Owner::Object(w.objects.len()), side, top });
            w.objects.push(ObjectInfo { id: o.id.clone(), class: ty.class.clone(), class_id, centre, prim: w.prims.len() - 1 });
            let Some(card) = &o.pictogram else { continue };
            if opts.without_pictograms {
                continue;
            }
            let task_name = opts.pictogram_tasks.get(&o.id).or_else(|| opts.pictogram_tasks.get("*")).unwrap_or(&card.task).as_str();
            let class_id = catalog.tasks.iter().position(|t| t.name == task_name).ok_or_else(|| SimError::invalid(format!("object {}", o.id), format!("task {task_name:?} is not in the catalog")))?;
            let object = w.objects.len() - 1;
            w.add_card(object, &ty.shape, o, card, task_name, class_id as u32, catalog, icons_dir)?;
        }
        Ok(w)
    }

    #[allow(clippy::too_many_arguments)]
    fn add_card(
        &mut self,
        object: usize,
        shape: &ShapeSpec,
        o: &super::spec::Placement,
        card: &super::spec::PictogramPlacement,
        task: &str,
        class_id: u32,
        catalog: &Catalog,
        icons_dir: &Path,
    ) -> Result<(), SimError> {
        let face = card.facing_deg.to_radians();
        let n_flat = V3::new(face.cos(), face.sin(), 0.0);
        // Distance from the object's axis to its surface along the card normal.
        let reach = match shape {
            ShapeSpec::Cylinder { radius, .. } => *radius,
            ShapeSpec::Box { size } => {
                let rel = face - o.yaw_deg.to_radians();
                (rel.cos().abs() * size[0] / 2.0).max(rel.sin().abs() * size[1] / 2.0)
            }
        };
        let half = card.size / 2.0;
        let tilt = card.tilt_deg.to_radians();
        let height = card.height.unwrap_or(shape.height() / 2.0).max(half * tilt.cos() + 0.001);
        let centre = P3::new(o.at[0], o.at[1], height) + n_flat * (reach + CARD_GAP + half * tilt.sin());
        // Texture axes: u to the viewer's right, v down the card (leaning back by tilt).
        let u = (-n_flat).cross(&V3::z()).normalize();
        let v = (-V3::z() * tilt.cos() + n_flat * tilt.sin()).normalize();
        let task_def = catalog.task(task).expect("resolved above");
        self.textures.push(pictogram::texture(task_def, icons_dir)?);
        let front = self.textures.len() - 1;
        self.textures.push(Texture::solid([245, 245, 245]));
        let back = self.textures.len() - 1;
        self.prims.push(Prim { shape: Shape::Rect { centre, u, v, hu: half, hv: half }, owner: Owner::Pictogram(self.pictograms.len()), side: front, top: back });
        let corners = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)].map(|(a, b)| centre + u * (a * half) + v * (b * half));
        self.pictograms.push(PictogramInfo { object, task: task.into(), class_id, corners, centre, prim: self.prims.len() - 1 });
        Ok(())
    }

    /// Shaded colour (BGR, 0–255 before exposure clipping) of a hit.
    pub fn shade(&self, prim: &Prim, hit: &Hit) -> [f32; 3] {
        let tex = &self.textures[if hit.face == Face::Side { prim.side } else { prim.top }];
        let c = tex.sample(hit.uv);
        let lambert = (-hit.normal.dot(&self.light_dir)).max(0.0);
        let k = ((self.lighting.ambient + self.lighting.diffuse * lambert) * self.lighting.gain) as f32;
        [c[0] * k, c[1] * k, c[2] * k]
    }

    pub fn object_by_id(&self, id: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.id == id)
    }

    pub fn pictogram_of(&self, object: usize) -> Option<usize> {
        self.pictograms.iter().position(|p| p.object == object)
    }
}
