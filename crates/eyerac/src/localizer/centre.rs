//! The object's centre: an upright object from its top and its sides
//! (a circle fitted to its cap), a flat one from its box on the support.

use super::*;

/// Centre of an object standing on `support`: half its height up, and
/// horizontally a fitted circle's centre (cylinders) or the midpoint of the
/// outermost edges (prisms).
/// `heights`: each point's over the support; `top` their 98th percentile.
/// With the method, the top face's aspect where its middle is the centre
/// ([`Localization::top_aspect`]).
pub(super) fn upright_centre(points: &[P3], heights: &[f64], top: f64, centroid: &P3, support: &Plane, camera: &P3) -> (Iso, CentreMethod, Option<f64>) {
    let n = support.normal;
    let foot = -n * support.d;
    let along_n = n.dot(&foot) + top / 2.0;
    let to_obj = centroid - camera;
    let view = to_obj - n * n.dot(&to_obj);
    let Some(v) = view.try_normalize(1e-6) else {
        // Looking straight down: the camera sees the top face alone, whose
        // centroid is the centre's horizontally; half the height up.
        let c = centroid.coords + n * (along_n - n.dot(&centroid.coords));
        return (Iso::translation(c.x, c.y, c.z), CentreMethod::TopFace, None);
    };
    let l = n.cross(&v);
    // Horizontal coordinates in the plane: (lateral, along the view).
    let xy: Vec<[f64; 2]> = points.iter().map(|p| [l.dot(&p.coords), v.dot(&p.coords)]).collect();
    let lat: Vec<f64> = xy.iter().map(|q| q[0]).collect();
    let (s_lo, s_hi) = (percentile(&lat, 0.02), percentile(&lat, 0.98));
    let width = s_hi - s_lo;
    // Seen from above, the top face shows whole: its middle is the centre.
    let cap: Vec<[f64; 2]> = xy.iter().zip(heights).filter(|(_, h)| **h > top - CAP_BAND_M).map(|(q, _)| *q).collect();
    let cap_lat: Vec<f64> = cap.iter().map(|q| q[0]).collect();
    let cap_width = percentile(&cap_lat, 0.98) - percentile(&cap_lat, 0.02);
    let side: Vec<[f64; 2]> = xy.iter().zip(heights).filter(|(_, h)| **h <= top - CAP_BAND_M).map(|(q, _)| *q).collect();
    let (centre_xy, method, top_aspect) = if cap.len() >= 20 && cap_width >= 0.6 * width {
        // The middle of its extent, not its mean: a centrally symmetric face
        // (disc, rectangle) has its centre there whatever the pixel density,
        // and the side wall's top rim projects inside the face's outline.
        let cap_d: Vec<f64> = cap.iter().map(|q| q[1]).collect();
        let mid = |v: &[f64]| (percentile(v, 0.01) + percentile(v, 0.99)) / 2.0;
        let aspect = (percentile(&cap_d, 0.98) - percentile(&cap_d, 0.02)) / cap_width.max(1e-6);
        ([mid(&cap_lat), mid(&cap_d)], CentreMethod::TopFace, Some(aspect))
    } else {
        match fit_circle(&side) {
            // A cylinder's visible arc: radius about half the silhouette width, small residual.
            Some((c, r, rms)) if (r - width / 2.0).abs() < 0.2 * width && rms < 0.004f64.max(0.08 * r) => (c, CentreMethod::Cylinder, None),
            _ => {
                let band = 0.06 * width;
                let mean_d = |pick: &dyn Fn(f64) -> bool| {
                    let d: Vec<f64> = xy.iter().filter(|q| pick(q[0])).map(|q| q[1]).collect();
                    d.iter().sum::<f64>() / d.len().max(1) as f64
                };
                let d_lo = mean_d(&|s| s <= s_lo + band);
                let d_hi = mean_d(&|s| s >= s_hi - band);
                ([(s_lo + s_hi) / 2.0, (d_lo + d_hi) / 2.0], CentreMethod::Prism, None)
            }
        }
    };
    // Back to 3D: the plane's foot point plus the three coordinates.
    let c = l * centre_xy[0] + v * centre_xy[1] + n * along_n;
    (Iso::from_parts(na::Translation3::from(c), upright_rotation(&n, &v)), method, top_aspect)
}

/// A flat object's centre from its box alone (its surface is within the
/// depth noise of the table): the rays through the middles of the box's
/// four edges meet the object's near extreme on the support, its far one at
/// its top and its sides half-way up; the centre is midway between each
/// pair — not the box centre's ray, which perspective pulls towards the
/// camera.
pub(super) fn flat_centre(geom: &RgbdGeometry, b: &Rect, base_from_camera: &Iso, support: &Plane, height: f64) -> Option<Iso> {
    let origin = base_from_camera.translation.vector;
    let n = support.normal;
    let hit = |u: f64, v: f64, up: f64| -> Option<V3> {
        let dir = base_from_camera.rotation * geom.color.deproject(u, v, 1.0);
        let denom = n.dot(&dir);
        let t = -(n.dot(&origin) + support.d - up) / denom;
        (denom.abs() > 1e-6 && t > 0.0).then(|| origin + dir * t)
    };
    let (cx, cy) = ((b.x0 + b.x1) / 2.0, (b.y0 + b.y1) / 2.0);
    let h2 = height / 2.0;
    let [near, far, left, right] = [hit(cx, b.y1, 0.0)?, hit(cx, b.y0, height)?, hit(b.x0, cy, h2)?, hit(b.x1, cy, h2)?];
    let mid = hit(cx, cy, h2)?;
    let view = ((mid - origin) - n * n.dot(&(mid - origin))).try_normalize(1e-6)?;
    let lat = n.cross(&view);
    let c = mid + view * ((view.dot(&near) + view.dot(&far)) / 2.0 - view.dot(&mid)) + lat * ((lat.dot(&left) + lat.dot(&right)) / 2.0 - lat.dot(&mid));
    Some(Iso::from_parts(na::Translation3::from(c), upright_rotation(&n, &view)))
}

/// The upright target frame: x the horizontal viewing direction `v`, z the
/// support's normal `n`.
pub(super) fn upright_rotation(n: &V3, v: &V3) -> na::UnitQuaternion<f64> {
    let l = n.cross(v);
    na::UnitQuaternion::from_rotation_matrix(&na::Rotation3::from_matrix_unchecked(na::Matrix3::from_columns(&[*v, l, *n])))
}

/// Points this close to an object's top height are its top face.
pub(super) const CAP_BAND_M: f64 = 0.008;

/// Least-squares circle (Kåsa, then Gauss–Newton on the geometric error):
/// centre, radius, RMS residual.
pub(super) fn fit_circle(xy: &[[f64; 2]]) -> Option<([f64; 2], f64, f64)> {
    if xy.len() < 10 {
        return None;
    }
    let m = xy.len() as f64;
    let (mx, my) = (xy.iter().map(|q| q[0]).sum::<f64>() / m, xy.iter().map(|q| q[1]).sum::<f64>() / m);
    // Kåsa: x² + y² + D x + E y + F = 0, centred for conditioning.
    let mut a = na::Matrix3::zeros();
    let mut b = na::Vector3::zeros();
    for q in xy {
        let (x, y) = (q[0] - mx, q[1] - my);
        let row = na::Vector3::new(x, y, 1.0);
        a += row * row.transpose();
        b += row * -(x * x + y * y);
    }
    let s = a.lu().solve(&b)?;
    let (mut cx, mut cy) = (-s[0] / 2.0, -s[1] / 2.0);
    let mut r = (cx * cx + cy * cy - s[2]).max(0.0).sqrt();
    for _ in 0..10 {
        let mut jtj = na::Matrix3::zeros();
        let mut jtr = na::Vector3::zeros();
        for q in xy {
            let (dx, dy) = (q[0] - mx - cx, q[1] - my - cy);
            let d = (dx * dx + dy * dy).sqrt().max(1e-12);
            let j = na::Vector3::new(-dx / d, -dy / d, -1.0);
            let res = d - r;
            jtj += j * j.transpose();
            jtr += j * res;
        }
        let step = jtj.lu().solve(&jtr)?;
        cx -= step[0];
        cy -= step[1];
        r -= step[2];
    }
    let rms = (xy.iter().map(|q| (((q[0] - mx - cx).powi(2) + (q[1] - my - cy).powi(2)).sqrt() - r).powi(2)).sum::<f64>() / m).sqrt();
    (r.is_finite() && r > 0.0).then_some(([cx + mx, cy + my], r, rms))
}
