//! Ray-cast rendering of a [`World`] through a [`Camera`]: colour, per-pixel
//! owner ids and depth from one pass, so images and ground truth agree by
//! construction. Camera effects (sensor noise, optics and motion blur, depth
//! noise and holes) are applied afterwards, seeded.

use crate::SimError;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use super::camera::{Camera, V3};
use super::geometry::Hit;
use super::rig::RgbdModel;
use super::world::{Owner, World};

/// One ray-cast view.
pub struct Raster {
    pub width: usize,
    pub height: usize,
    /// BGR, linear 0–255 (before camera effects).
    pub color: Vec<[f32; 3]>,
    /// Owner code per pixel (see [`Owner::code`]).
    pub ids: Vec<u32>,
    /// Camera z of the hit, metres (f32::INFINITY: nothing hit).
    pub z: Vec<f32>,
    /// |cos| between the ray and the surface normal (for grazing-angle holes).
    pub incidence: Vec<f32>,
}

/// Screen rectangle that can contain a primitive (culling).
fn screen_rect(cam: &Camera, corners: &[super::camera::P3; 8]) -> Option<[i64; 4]> {
    let (w, h) = (cam.intrinsics.width as i64, cam.intrinsics.height as i64);
    let mut r = [i64::MAX, i64::MAX, i64::MIN, i64::MIN];
    let mut behind = 0;
    for c in corners {
        if cam.depth_of(c) <= 1e-3 {
            behind += 1;
            continue;
        }
        let p = cam.project(c).expect("in front");
        r[0] = r[0].min(p[0].floor() as i64 - 1);
        r[1] = r[1].min(p[1].floor() as i64 - 1);
        r[2] = r[2].max(p[0].ceil() as i64 + 1);
        r[3] = r[3].max(p[1].ceil() as i64 + 1);
    }
    if behind == 8 {
        return None;
    }
    if behind > 0 {
        return Some([0, 0, w, h]); // straddles the camera plane: no bound
    }
    let r = [r[0].max(0), r[1].max(0), r[2].min(w), r[3].min(h)];
    (r[0] < r[2] && r[1] < r[3]).then_some(r)
}

/// Casts one ray per pixel centre. Uses all cores (row bands).
pub fn raycast(world: &World, cam: &Camera, shade: bool) -> Raster {
    let (w, h) = (cam.intrinsics.width as usize, cam.intrinsics.height as usize);
    let rects: Vec<Option<[i64; 4]>> = world.prims.iter().map(|p| screen_rect(cam, &p.shape.bound_corners())).collect();
    let mut out = Raster { width: w, height: h, color: vec![[0.0; 3]; if shade { w * h } else { 0 }], ids: vec![0; w * h], z: vec![f32::INFINITY; w * h], incidence: vec![0.0; w * h] };
    let origin = cam.origin();
    let (base, du, dv) = cam.ray_basis();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(8);
    let band = h.div_ceil(threads);
    std::thread::scope(|s| {
        let color_chunks: Vec<&mut [[f32; 3]]> = if shade { out.color.chunks_mut(band * w).collect() } else { Vec::new() };
        let mut color_iter = color_chunks.into_iter();
        for (((bi, ids), z), inc) in out.ids.chunks_mut(band * w).enumerate().zip(out.z.chunks_mut(band * w)).zip(out.incidence.chunks_mut(band * w)) {
            let color = color_iter.next();
            let rects = &rects;
            s.spawn(move || {
                let mut color = color;
                let y0 = bi * band;
                for (ly, row) in ids.chunks_mut(w).enumerate() {
                    let y = y0 + ly;
                    let live: Vec<usize> = (0..world.prims.len()).filter(|&i| rects[i].is_some_and(|r| (r[1]..r[3]).contains(&(y as i64)))).collect();
                    for (x, id) in row.iter_mut().enumerate() {
                        let d = base + du * (x as f64 + 0.5) + dv * (y as f64 + 0.5);
                        let mut best: Option<(usize, Hit)> = None;
                        for &i in &live {
                            let r = rects[i].expect("filtered");
                            if (x as i64) < r[0] || (x as i64) >= r[2] {
                                continue;
                            }
                            let t_max = best.map_or(f64::INFINITY, |b| b.1.t);
                            if let Some(hit) = world.prims[i].shape.intersect(&origin, &d, 1e-4, t_max) {
                                best = Some((i, hit));
                            }
                        }
                        let k = ly * w + x;
                        if let Some((i, hit)) = best {
                            let prim = &world.prims[i];
                            // A card's back is not its pictogram.
                            let back = matches!(prim.owner, Owner::Pictogram(_)) && hit.face != super::geometry::Face::Side;
                            *id = if back { 0 } else { prim.owner.code() };
                            z[k] = hit.t as f32;
                            inc[k] = (hit.normal.dot(&d) / d.norm()).abs() as f32;
                            if let Some(c) = color.as_deref_mut() {
                                c[k] = world.shade(prim, &hit);
                            }
                        }
                    }
                }
            });
        }
    });
    out
}

/// Colour camera effects.
#[derive(Debug, Clone, Copy)]
pub struct ColorEffects {
    /// Gaussian optics blur, pixels (σ).
    pub optics_sigma: f64,
    /// Linear motion blur over the exposure, pixels (dx, dy).
    pub motion_px: [f64; 2],
    /// Sensor noise σ, 0–255 units.
    pub noise: f64,
}

const NOISE_TABLE: usize = 1 << 16;

/// Applies blur and noise and quantizes to 8-bit BGR.
pub fn develop(r: &Raster, fx: &ColorEffects, seed: u64) -> Result<Vec<u8>, SimError> {
    use opencv::core::{BORDER_REFLECT, CV_32FC3, Mat, Point, Size};
    use opencv::prelude::*;
    let (w, h) = (r.width as i32, r.height as i32);
    let flat: Vec<f32> = r.color.iter().flatten().copied().collect();
    let src = Mat::new_rows_cols_with_data(h, w * 3, &flat)?;
    let src = src.reshape(3, h)?.try_clone()?;
    let mut img = src;
    let len = fx.motion_px[0].hypot(fx.motion_px[1]);
    if len >= 0.75 {
        // A line kernel along the motion, normalized.
        let n = (len.ceil() as i32) | 1;
        let mut k = Mat::new_rows_cols_with_default(n, n, opencv::core::CV_32F, 0.0.into())?;
        let c = (n / 2) as f64;
        let steps = 4 * n;
        for s in 0..=steps {
            let t = s as f64 / steps as f64 - 0.5;
            let (x, y) = ((c + t * fx.motion_px[0]).round() as i32, (c + t * fx.motion_px[1]).round() as i32);
            *k.at_2d_mut::<f32>(y.clamp(0, n - 1), x.clamp(0, n - 1))? += 1.0;
        }
        let sum = opencv::core::sum_elems(&k)?[0];
        let mut kn = Mat::default();
        k.convert_to(&mut kn, opencv::core::CV_32F, 1.0 / sum, 0.0)?;
        let mut out = Mat::default();
        opencv::imgproc::filter_2d(&img, &mut out, -1, &kn, Point::new(-1, -1), 0.0, BORDER_REFLECT)?;
        img = out;
    }
    if fx.optics_sigma > 0.05 {
        let mut out = Mat::default();
        opencv::imgproc::gaussian_blur(&img, &mut out, Size::new(0, 0), fx.optics_sigma, fx.optics_sigma, BORDER_REFLECT)?;
        img = out;
    }
    debug_assert_eq!(img.typ(), CV_32FC3);
    let data: &[opencv::core::Vec3f] = img.data_typed()?;
    // Sensor noise from a seeded table of normal deviates walked with a
    // per-frame offset and odd stride: the same statistics as drawing each
    // sample, at a fraction of the cost.
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let noise = Normal::new(0.0, fx.noise.max(0.0) as f32).map_err(|e| SimError::invalid(format!("sensor noise {}", fx.noise), e))?;
    let table: Vec<f32> = (0..NOISE_TABLE).map(|_| noise.sample(&mut rng)).collect();
    let (mut k, stride) = (rand::Rng::random_range(&mut rng, 0..NOISE_TABLE), rand::Rng::random_range(&mut rng, 0..NOISE_TABLE / 2) * 2 + 1);
    Ok(data
        .iter()
        .flat_map(|p| p.0)
        .map(|v| {
            k = (k + stride) & (NOISE_TABLE - 1);
            (v + table[k]).round().clamp(0.0, 255.0) as u8
        })
        .collect())
}

/// Turns a depth-camera raster into the device's 16-bit depth image:
/// quantized to `depth_scale`, with disparity noise, and holes where a real
/// active-stereo camera has them — out of range, grazing surfaces, the
/// occlusion band left of foreground edges, and sparse dropouts. 0 = no depth.
pub fn depth_image(r: &Raster, model: &RgbdModel, seed: u64) -> Vec<u16> {
    let (w, h) = (r.width, r.height);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let unit = Normal::new(0.0, 1.0).expect("σ = 1");
    let fb = model.depth.fx * model.baseline_m;
    let mut out = vec![0u16; w * h];
    for y in 0..h {
        let row = &r.z[y * w..(y + 1) * w];
        // Occlusion: a pixel the left imager sees but the right one does not,
        // because a nearer surface to its right (within the disparity
        // difference) blocks it. Scan right to left keeping the best
        // "shadowing" disparity.
        let mut shadow = f64::NEG_INFINITY;
        let mut occluded = vec![false; w];
        for x in (0..w).rev() {
            let z = row[x] as f64;
            let disp = if z.is_finite() && z > 0.0 { fb / z } else { 0.0 };
            occluded[x] = shadow > disp + 0.5;
            shadow = (shadow - 1.0).max(disp);
        }
        for (x, &hidden) in occluded.iter().enumerate().take(w) {
            let k = y * w + x;
            let z = r.z[k] as f64;
            if !z.is_finite() || z < model.min_z_m || z > model.max_z_m || r.incidence[k] < 0.12 || hidden {
                continue;
            }
            if rand::Rng::random::<f64>(&mut rng) < 0.004 {
                continue;
            }
            let noisy = z + model.sigma_z(z) * unit.sample(&mut rng);
            out[k] = (noisy / model.depth_scale as f64).round().clamp(1.0, u16::MAX as f64) as u16;
        }
    }
    out
}

/// Visible pixel box `[x, y, width, height]` of an owner in a raster, and
/// its pixel count.
pub fn visible_box(ids: &[u32], width: usize, owner: Owner) -> Option<([u32; 4], u32)> {
    let code = owner.code();
    let (mut x0, mut y0, mut x1, mut y1, mut n) = (usize::MAX, usize::MAX, 0, 0, 0u32);
    for (k, &id) in ids.iter().enumerate() {
        if id == code {
            let (x, y) = (k % width, k / width);
            x0 = x0.min(x);
            y0 = y0.min(y);
            x1 = x1.max(x);
            y1 = y1.max(y);
            n += 1;
        }
    }
    (n > 0).then(|| ([x0 as u32, y0 as u32, (x1 - x0 + 1) as u32, (y1 - y0 + 1) as u32], n))
}

/// Pixels an owner would cover with nothing in front of it (for visibility).
pub fn unoccluded_pixels(world: &World, cam: &Camera, prim: usize) -> u32 {
    let Some(r) = screen_rect(cam, &world.prims[prim].shape.bound_corners()) else { return 0 };
    let origin = cam.origin();
    let mut n = 0;
    for y in r[1]..r[3] {
        for x in r[0]..r[2] {
            let d: V3 = cam.ray(x as f64 + 0.5, y as f64 + 0.5);
            if world.prims[prim].shape.intersect(&origin, &d, 1e-4, f64::INFINITY).is_some_and(|h| h.face == super::geometry::Face::Side || !matches!(world.prims[prim].owner, Owner::Pictogram(_))) {
                n += 1;
            }
        }
    }
    n
}
