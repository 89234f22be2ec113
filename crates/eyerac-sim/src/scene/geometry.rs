//! Ray intersection with the few shapes a tabletop needs: rectangles
//! (table top, walls, pictogram cards), boxes and upright cylinders. Rays are
//! `o + t·d` with `d` not normalized (see [`super::camera::Camera::ray`]).

use nalgebra as na;

use super::camera::{Iso, P3, V3};

#[derive(Debug, Clone)]
pub enum Shape {
    /// A rectangle centred at `centre`, spanned by unit axes `u` (texture
    /// left→right) and `v` (texture top→bottom), half sizes `hu`, `hv`; its
    /// front faces `normal = v × u`.
    Rect { centre: P3, u: V3, v: V3, hu: f64, hv: f64 },
    /// A box: `rot` (local → world) about `centre`, local extents ±`half`.
    /// Kept as a matrix, not an isometry: it is applied to every ray.
    Cuboid { centre: P3, rot: na::Matrix3<f64>, half: V3 },
    /// An upright cylinder standing on `base` (world z axis).
    Cylinder { base: P3, radius: f64, height: f64 },
}

/// Which part of a shape a ray hit, for texturing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Face {
    /// The textured side (rect front, box sides, cylinder wall).
    Side,
    /// Box or cylinder top, rect back.
    Top,
    Bottom,
}

#[derive(Debug, Clone, Copy)]
pub struct Hit {
    pub t: f64,
    pub normal: V3,
    pub uv: [f64; 2],
    pub face: Face,
}

const EPS: f64 = 1e-9;

impl Shape {
    /// A box posed by an isometry (local → world).
    pub fn cuboid(pose: &Iso, half: V3) -> Self {
        Shape::Cuboid { centre: P3::from(pose.translation.vector), rot: *pose.rotation.to_rotation_matrix().matrix(), half }
    }

    pub fn rect_normal(u: &V3, v: &V3) -> V3 {
        v.cross(u).normalize()
    }

    /// Nearest hit with t in (t_min, t_max).
    pub fn intersect(&self, o: &P3, d: &V3, t_min: f64, t_max: f64) -> Option<Hit> {
        match self {
            Shape::Rect { centre, u, v, hu, hv } => {
                let n = Self::rect_normal(u, v);
                let dn = d.dot(&n);
                if dn.abs() < EPS {
                    return None;
                }
                let t = (centre - o).dot(&n) / dn;
                if !(t > t_min && t < t_max) {
                    return None;
                }
                let rel = o + d * t - centre;
                let (a, b) = (rel.dot(u), rel.dot(v));
                if a.abs() > *hu || b.abs() > *hv {
                    return None;
                }
                let face = if dn < 0.0 { Face::Side } else { Face::Top };
                Some(Hit { t, normal: if dn < 0.0 { n } else { -n }, uv: [(a / hu + 1.0) / 2.0, (b / hv + 1.0) / 2.0], face })
            }
            Shape::Cuboid { centre, rot, half } => {
                let lo = P3::from(rot.tr_mul(&(o - centre)));
                let ld = rot.tr_mul(d);
                let (mut t0, mut t1) = (t_min, t_max);
                let mut axis0 = usize::MAX;
                let mut sign0 = 0.0;
                for i in 0..3 {
                    if ld[i].abs() < EPS {
                        if lo[i].abs() > half[i] {
                            return None;
                        }
                        continue;
                    }
                    let (mut a, mut b) = ((-half[i] - lo[i]) / ld[i], (half[i] - lo[i]) / ld[i]);
                    let mut s = -1.0;
                    if a > b {
                        std::mem::swap(&mut a, &mut b);
                        s = 1.0;
                    }
                    if a > t0 {
                        t0 = a;
                        axis0 = i;
                        sign0 = s;
                    }
                    t1 = t1.min(b);
                    if t0 > t1 {
                        return None;
                    }
                }
                if axis0 == usize::MAX {
                    return None; // ray starts inside the box
                }
                let p = lo + ld * t0;
                let mut ln = V3::zeros();
                ln[axis0] = sign0;
                let face = match (axis0, sign0 > 0.0) {
                    (2, true) => Face::Top,
                    (2, false) => Face::Bottom,
                    _ => Face::Side,
                };
                // Side faces: u runs around the box, v from top down.
                let (a, w) = if axis0 == 0 { (p.y, half.y) } else { (p.x, half.x) };
                let along = if (axis0 == 0) == (sign0 > 0.0) { a } else { -a };
                let uv = match face {
                    Face::Side => [(along / w + 1.0) / 2.0, (half.z - p.z) / (2.0 * half.z)],
                    _ => [(p.x / half.x + 1.0) / 2.0, (p.y / half.y + 1.0) / 2.0],
                };
                Some(Hit { t: t0, normal: rot * ln, uv, face })
            }
            Shape::Cylinder { base, radius, height } => {
                let ox = o.x - base.x;
                let oy = o.y - base.y;
                let mut best: Option<Hit> = None;
                let a = d.x * d.x + d.y * d.y;
                if a > EPS {
                    let b = 2.0 * (ox * d.x + oy * d.y);
                    let c = ox * ox + oy * oy - radius * radius;
                    let disc = b * b - 4.0 * a * c;
                    if disc >= 0.0 {
                        let sq = disc.sqrt();
                        for t in [(-b - sq) / (2.0 * a), (-b + sq) / (2.0 * a)] {
                            if t > t_min && t < t_max {
                                let z = o.z + d.z * t - base.z;
                                if (0.0..=*height).contains(&z) {
                                    let (px, py) = (ox + d.x * t, oy + d.y * t);
                                    let normal = V3::new(px, py, 0.0) / *radius;
                                    // Outside hit only: the inside wall shows through an open top.
                                    let face = if normal.dot(d) < 0.0 { Face::Side } else { Face::Bottom };
                                    let ang = py.atan2(px);
                                    let uv = [0.5 - ang / std::f64::consts::TAU, 1.0 - z / height];
                                    best = Some(Hit { t, normal: if face == Face::Side { normal } else { -normal }, uv, face });
                                    break;
                                }
                            }
                        }
                    }
                }
                if d.z.abs() > EPS {
                    let t = (base.z + height - o.z) / d.z;
                    if t > t_min && t < t_max && best.is_none_or(|h| t < h.t) {
                        let (px, py) = (ox + d.x * t, oy + d.y * t);
                        if px * px + py * py <= radius * radius {
                            let uv = [(px / radius + 1.0) / 2.0, (py / radius + 1.0) / 2.0];
                            best = Some(Hit { t, normal: V3::new(0.0, 0.0, -d.z.signum()), uv, face: Face::Top });
                        }
                    }
                }
                best
            }
        }
    }

    /// The 8 corners of the shape's world-space bounding box (for culling).
    pub fn bound_corners(&self) -> [P3; 8] {
        let (lo, hi) = match self {
            Shape::Rect { centre, u, v, hu, hv } => {
                let e = u.abs() * *hu + v.abs() * *hv;
                (centre - e, centre + e)
            }
            Shape::Cuboid { centre, rot, half } => {
                let e = rot.abs() * half;
                (centre - e, centre + e)
            }
            Shape::Cylinder { base, radius, height } => (P3::new(base.x - radius, base.y - radius, base.z), P3::new(base.x + radius, base.y + radius, base.z + height)),
        };
        let mut out = [lo; 8];
        for (i, c) in out.iter_mut().enumerate() {
            *c = P3::new(if i & 1 == 0 { lo.x } else { hi.x }, if i & 2 == 0 { lo.y } else { hi.y }, if i & 4 == 0 { lo.z } else { hi.z });
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rect_hit_front_and_back() {
        let r = Shape::Rect { centre: P3::new(1.0, 0.0, 0.0), u: -V3::y(), v: -V3::z(), hu: 0.5, hv: 0.5 };
        // Normal of a card facing -x: v × u = (-z) × (-y) = -x.
        let h = r.intersect(&P3::origin(), &V3::new(1.0, 0.0, 0.0), 0.0, 10.0).unwrap();
        assert!((h.t - 1.0).abs() < 1e-12 && h.face == Face::Side);
        assert!((h.uv[0] - 0.5).abs() < 1e-12 && (h.uv[1] - 0.5).abs() < 1e-12);
        let back = r.intersect(&P3::new(2.0, 0.0, 0.0), &V3::new(-1.0, 0.0, 0.0), 0.0, 10.0).unwrap();
        assert_eq!(back.face, Face::Top);
        // Texture u runs left→right for a viewer in front (world -y is their right).
        let right = r.intersect(&P3::new(0.0, -0.4, 0.0), &V3::new(1.0, 0.0, 0.0), 0.0, 10.0).unwrap();
        assert!(right.uv[0] > 0.8);
        assert!(r.intersect(&P3::origin(), &V3::new(1.0, 0.0, 0.6), 0.0, 10.0).is_none());
    }

    #[test]
    fn cylinder_side_and_top() {
        let c = Shape::Cylinder { base: P3::new(1.0, 0.0, 0.0), radius: 0.1, height: 0.2 };
        let h = c.intersect(&P3::new(0.0, 0.0, 0.1), &V3::new(1.0, 0.0, 0.0), 0.0, 10.0).unwrap();
        assert!((h.t - 0.9).abs() < 1e-9 && h.face == Face::Side);
        assert!((h.normal - V3::new(-1.0, 0.0, 0.0)).norm() < 1e-9);
        let top = c.intersect(&P3::new(1.0, 0.0, 1.0), &V3::new(0.0, 0.0, -1.0), 0.0, 10.0).unwrap();
        assert!((top.t - 0.8).abs() < 1e-9 && top.face == Face::Top);
        assert!(c.intersect(&P3::new(0.0, 0.0, 0.3), &V3::new(1.0, 0.0, 0.0), 0.0, 10.0).is_none());
    }

    #[test]
    fn cuboid_hits_the_near_face() {
        let b = Shape::cuboid(&Iso::translation(1.0, 0.0, 0.0), V3::new(0.1, 0.2, 0.3));
        let h = b.intersect(&P3::origin(), &V3::new(1.0, 0.0, 0.0), 0.0, 10.0).unwrap();
        assert!((h.t - 0.9).abs() < 1e-9 && h.face == Face::Side);
        assert!((h.normal - V3::new(-1.0, 0.0, 0.0)).norm() < 1e-9);
        let top = b.intersect(&P3::new(1.0, 0.0, 1.0), &V3::new(0.0, 0.0, -1.0), 0.0, 10.0).unwrap();
        assert!((top.t - 0.7).abs() < 1e-9 && top.face == Face::Top);
        for c in b.bound_corners() {
            assert!((c.x - 1.0).abs() <= 0.1 + 1e-12 && c.y.abs() <= 0.2 + 1e-12);
        }
    }
}
