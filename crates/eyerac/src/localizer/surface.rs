//! The object's surface in its box: how much of the box the depth camera
//! sees, the connected surface that is the object, and whether its top
//! was seen.

use super::*;

/// How far short of the box's upper side — the side the image direction of
/// `up` (colour camera frame) points to most — the object's measured
/// surface ends, as a share of the box's size across that side, where what
/// lies between is not seen past the object: depth holes (nearer than the
/// depth camera's range, a grazing face) or something nearer (hiding it).
/// Its height would come out short; so it would where that side is the
/// image's border (1: the whole box). `None`: looking straight down (no
/// such side), or the object ends there (the background beyond it has
/// depth).
pub(super) fn top_gap(geom: &RgbdGeometry, object: &[Sample], in_box: &[Sample], card_px: &[[f64; 2]], density: f64, r: &Rect, full: &Rect, up: &V3) -> Option<f64> {
    let c = object.iter().map(|s| s.p).sum::<V3>() / object.len().max(1) as f64;
    let (a, b) = (geom.color.project(&c)?, geom.color.project(&(c + up * 0.05))?);
    let d = [b[0] - a[0], b[1] - a[1]];
    if d[0].hypot(d[1]) < 1.0 {
        return None;
    }
    // The pixel coordinate across that side, and +1 where it grows towards it.
    let axis = if d[0].abs() > d[1].abs() { 0 } else { 1 };
    let sign = if d[axis] > 0.0 { 1.0 } else { -1.0 };
    let side_of = |q: &Rect| match (axis, sign > 0.0) {
        (0, true) => q.x1,
        (0, false) => q.x0,
        (_, true) => q.y1,
        (_, false) => q.y0,
    };
    let (side, size) = (side_of(r), [r.x1 - r.x0, r.y1 - r.y0][axis]);
    // The box on the image's border there (`full`: not shrunk by the
    // margin): the top may be beyond it.
    let border = if sign > 0.0 { [geom.color.intrinsics.width, geom.color.intrinsics.height][axis] as f64 } else { 0.0 };
    if (side_of(full) - border).abs() <= 1.0 {
        return Some(1.0);
    }
    let reach: Vec<f64> = object.iter().map(|s| sign * s.px[axis]).collect();
    let reach = percentile(&reach, 0.995);
    let gap = ((sign * side - reach) / size.max(1.0)).max(0.0);
    // The strip between, across the object's width: seen past the object
    // where it has depth no nearer than the object (or the card's).
    let along: Vec<f64> = object.iter().map(|s| s.px[1 - axis]).collect();
    let (lo, hi) = (percentile(&along, 0.05), percentile(&along, 0.95));
    let in_strip = |p: [f64; 2]| sign * p[axis] > reach && (lo..=hi).contains(&p[1 - axis]);
    let nearest = percentile(&object.iter().map(|s| s.p.z).collect::<Vec<_>>(), 0.05);
    let seen = in_box.iter().filter(|s| in_strip(s.px) && s.p.z >= nearest).count() + card_px.iter().filter(|p| in_strip(**p)).count();
    let expected = (sign * side - reach).max(0.0) * (hi - lo) * density;
    ((seen as f64) < 0.5 * expected).then_some(gap)
}

/// Share of `r` (colour pixels) whose ray at depth `z` falls inside the depth image.
pub(super) fn fov_share(geom: &RgbdGeometry, r: &Rect, z: f64) -> f64 {
    const N: usize = 12;
    let to_depth = geom.color_from_depth.inverse();
    let mut inside = 0;
    for i in 0..N {
        for j in 0..N {
            let u = r.x0 + (r.x1 - r.x0) * (i as f64 + 0.5) / N as f64;
            let v = r.y0 + (r.y1 - r.y0) * (j as f64 + 0.5) / N as f64;
            let p = to_depth * P3::from(geom.color.deproject(u, v, z));
            if geom.depth.project(&p.coords).is_some_and(|q| geom.depth.contains(q)) {
                inside += 1;
            }
        }
    }
    inside as f64 / (N * N) as f64
}

/// The connected surface (depth-grid neighbours without a depth jump) that
/// is the box's object: many points, many in the middle half of the box,
/// and few continuing outside it — a nearer object reaching into the box
/// (an occluder) spills over its edge, the boxed object does not. With the
/// chosen surface's spill: its points in the ring over all its points.
pub(super) fn central_component(in_box: &[Sample], around: &[Sample], inner: &Rect, cfg: &LocalizerConfig) -> (Vec<Sample>, f64) {
    if in_box.is_empty() {
        return (Vec::new(), 0.0);
    }
    let samples: Vec<Sample> = in_box.iter().chain(around).copied().collect();
    let n_in = in_box.len();
    let (c0, r0) = (samples.iter().map(|s| s.col).min().unwrap_or(0), samples.iter().map(|s| s.row).min().unwrap_or(0));
    let (c1, r1) = (samples.iter().map(|s| s.col).max().unwrap_or(0), samples.iter().map(|s| s.row).max().unwrap_or(0));
    let (gw, gh) = ((c1 - c0 + 1) as usize, (r1 - r0 + 1) as usize);
    let mut grid = vec![usize::MAX; gw * gh];
    for (i, s) in samples.iter().enumerate() {
        grid[(s.row - r0) as usize * gw + (s.col - c0) as usize] = i;
    }
    let mut label = vec![usize::MAX; samples.len()];
    let mut sizes: Vec<(usize, usize, usize)> = Vec::new(); // (in-box points, central points, points outside)
    let centre = inner.grown(-0.25, f64::INFINITY, f64::INFINITY);
    let mut stack = Vec::new();
    for seed in 0..n_in {
        if label[seed] != usize::MAX {
            continue;
        }
        let id = sizes.len();
        sizes.push((0, 0, 0));
        label[seed] = id;
        stack.push(seed);
        while let Some(i) = stack.pop() {
            let s = samples[i];
            if i >= n_in {
                sizes[id].2 += 1;
            } else {
                sizes[id].0 += 1;
            }
            if i < n_in && centre.contains(s.px) {
                sizes[id].1 += 1;
            }
            let jump = cfg.jump_m + cfg.jump_per_m * s.p.z;
            let (gc, gr) = ((s.col - c0) as i64, (s.row - r0) as i64);
            for dr in -1..=1i64 {
                for dc in -1..=1i64 {
                    let (nc, nr) = (gc + dc, gr + dr);
                    if nc < 0 || nr < 0 || nc >= gw as i64 || nr >= gh as i64 {
                        continue;
                    }
                    let j = grid[nr as usize * gw + nc as usize];
                    if j != usize::MAX && label[j] == usize::MAX && (samples[j].p.z - s.p.z).abs() <= jump {
                        label[j] = id;
                        stack.push(j);
                    }
                }
            }
        }
    }
    let score = |k: usize| {
        let (inside, central, outside) = sizes[k];
        let share = inside as f64 / (inside + outside).max(1) as f64;
        (inside + central) as f64 * share * share
    };
    let best = (0..sizes.len()).max_by(|&a, &b| score(a).total_cmp(&score(b))).expect("at least one component");
    let (inside, _, outside) = sizes[best];
    let spill = outside as f64 / (inside + outside).max(1) as f64;
    (in_box.iter().zip(&label).filter(|(_, l)| **l == best).map(|(s, _)| *s).collect(), spill)
}
