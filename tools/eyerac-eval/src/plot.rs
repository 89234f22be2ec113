//! The report's PNG plots, drawn with OpenCV (already a dependency): a
//! histogram of one latency, one colour per case.

use std::path::Path;

use eyre::eyre;
use opencv::core::{Mat, Point, Scalar, Vector};
use opencv::imgproc;

const W: i32 = 900;
const H: i32 = 520;
const LEFT: i32 = 70;
const RIGHT: i32 = 30;
const TOP: i32 = 50;
const BOTTOM: i32 = 60;

/// Ten distinguishable colours (BGR), then they repeat.
fn colour(i: usize) -> Scalar {
    const P: [(f64, f64, f64); 10] = [
        (180.0, 119.0, 31.0),
        (14.0, 127.0, 255.0),
        (44.0, 160.0, 44.0),
        (40.0, 39.0, 214.0),
        (189.0, 103.0, 148.0),
        (75.0, 86.0, 140.0),
        (194.0, 119.0, 227.0),
        (127.0, 127.0, 127.0),
        (34.0, 189.0, 188.0),
        (207.0, 190.0, 23.0),
    ];
    let c = P[i % P.len()];
    Scalar::new(c.0, c.1, c.2, 0.0)
}

fn text(img: &mut Mat, s: &str, x: i32, y: i32, scale: f64, c: Scalar) -> opencv::Result<()> {
    imgproc::put_text(img, s, Point::new(x, y), imgproc::FONT_HERSHEY_SIMPLEX, scale, c, 1, imgproc::LINE_AA, false)
}

/// Histogram of `series` (name, values in ms), 20 bins over their range,
/// bars of the cases side by side within a bin.
pub fn latency_histogram(path: &Path, series: &[(String, Vec<f64>)]) -> eyre::Result<()> {
    let black = Scalar::new(0.0, 0.0, 0.0, 0.0);
    // Room on the right for the legend.
    let (w, right) = (W + 220, RIGHT + 220);
    let mut img = Mat::new_rows_cols_with_default(H, w, opencv::core::CV_8UC3, Scalar::all(255.0))?;
    text(&mut img, "dwell complete -> goal at the robot (ms), sent selections", LEFT, 30, 0.6, black)?;
    let all: Vec<f64> = series.iter().flat_map(|(_, v)| v.iter().copied()).filter(|v| v.is_finite()).collect();
    let (plot_w, plot_h) = (w - LEFT - right, H - TOP - BOTTOM);
    imgproc::line(&mut img, Point::new(LEFT, H - BOTTOM), Point::new(w - right, H - BOTTOM), black, 1, imgproc::LINE_8, 0)?;
    imgproc::line(&mut img, Point::new(LEFT, TOP), Point::new(LEFT, H - BOTTOM), black, 1, imgproc::LINE_8, 0)?;
    if all.is_empty() {
        text(&mut img, "no selection was sent", LEFT + 20, TOP + 40, 0.6, black)?;
    } else {
        // The data's own range, a little wider.
        let (min, max) = (all.iter().copied().fold(f64::INFINITY, f64::min), all.iter().copied().fold(f64::NEG_INFINITY, f64::max));
        let pad = ((max - min) * 0.05).max(1.0);
        let (lo, hi) = ((min - pad).max(0.0), max + pad);
        let bins = 20usize;
        let counts: Vec<Vec<usize>> = series
            .iter()
            .map(|(_, v)| {
                let mut c = vec![0; bins];
                for &x in v.iter().filter(|x| x.is_finite()) {
                    c[(((x - lo) / (hi - lo)) * bins as f64).floor().clamp(0.0, bins as f64 - 1.0) as usize] += 1;
                }
                c
            })
            .collect();
        let top = counts.iter().flatten().copied().max().unwrap_or(1).max(1);
        let bin_w = plot_w as f64 / bins as f64;
        let bar_w = (bin_w / series.len().max(1) as f64).max(1.0);
        for (k, c) in counts.iter().enumerate() {
            for (b, &n) in c.iter().enumerate() {
                if n == 0 {
                    continue;
                }
                let x0 = LEFT as f64 + b as f64 * bin_w + k as f64 * bar_w;
                let h = (n as f64 / top as f64 * plot_h as f64).round() as i32;
                let r = opencv::core::Rect::new(x0 as i32, H - BOTTOM - h, bar_w.ceil() as i32, h);
                imgproc::rectangle(&mut img, r, colour(k), imgproc::FILLED, imgproc::LINE_8, 0)?;
            }
        }
        for i in 0..=5 {
            let v = lo + (hi - lo) * i as f64 / 5.0;
            let x = LEFT + (plot_w as f64 * i as f64 / 5.0) as i32;
            text(&mut img, &format!("{v:.0}"), x - 12, H - BOTTOM + 22, 0.45, black)?;
        }
        text(&mut img, &format!("{top}"), 20, TOP + 5, 0.45, black)?;
        text(&mut img, "0", 40, H - BOTTOM, 0.45, black)?;
    }
    for (k, (name, v)) in series.iter().enumerate() {
        let y = TOP + 10 + 22 * k as i32;
        imgproc::rectangle(&mut img, opencv::core::Rect::new(w - right + 15, y - 12, 14, 14), colour(k), imgproc::FILLED, imgproc::LINE_8, 0)?;
        text(&mut img, &format!("{name} (n = {})", v.len()), w - right + 35, y, 0.5, black)?;
    }
    let p = path.to_string_lossy().to_string();
    if !opencv::imgcodecs::imwrite(&p, &img, &Vector::new())? {
        return Err(eyre!("{p}: could not write"));
    }
    Ok(())
}

/// Lines of `series` (name, (x, y) points) on common axes: `title` on top,
/// `x_label` below. Ten colours, then they repeat.
pub fn line_plot(path: &Path, title: &str, x_label: &str, series: &[(String, Vec<(f64, f64)>)]) -> eyre::Result<()> {
    let black = Scalar::new(0.0, 0.0, 0.0, 0.0);
    let (w, h, right) = (W + 260, H, RIGHT + 260);
    let mut img = Mat::new_rows_cols_with_default(h, w, opencv::core::CV_8UC3, Scalar::all(255.0))?;
    text(&mut img, title, LEFT, 30, 0.6, black)?;
    let pts: Vec<(f64, f64)> = series.iter().flat_map(|(_, v)| v.iter().copied()).filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
    let (plot_w, plot_h) = (w - LEFT - right, h - TOP - BOTTOM);
    imgproc::line(&mut img, Point::new(LEFT, h - BOTTOM), Point::new(w - right, h - BOTTOM), black, 1, imgproc::LINE_8, 0)?;
    imgproc::line(&mut img, Point::new(LEFT, TOP), Point::new(LEFT, h - BOTTOM), black, 1, imgproc::LINE_8, 0)?;
    text(&mut img, x_label, LEFT + plot_w / 2 - 40, h - 15, 0.5, black)?;
    if !pts.is_empty() {
        let x1 = pts.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max).max(1e-9);
        let y1 = pts.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max).max(1e-9) * 1.1;
        let at = |x: f64, y: f64| Point::new(LEFT + (x / x1 * plot_w as f64) as i32, h - BOTTOM - (y / y1 * plot_h as f64) as i32);
        for (k, (_, v)) in series.iter().enumerate() {
            let c = colour(k);
            let v: Vec<&(f64, f64)> = v.iter().filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
            for pair in v.windows(2) {
                imgproc::line(&mut img, at(pair[0].0, pair[0].1), at(pair[1].0, pair[1].1), c, 2, imgproc::LINE_AA, 0)?;
            }
            if let [only] = v.as_slice() {
                imgproc::circle(&mut img, at(only.0, only.1), 3, c, imgproc::FILLED, imgproc::LINE_AA, 0)?;
            }
        }
        // Axes under 10 (a distance threshold of 0.4) need decimals.
        let tick = |v: f64, top: f64| if top < 10.0 { format!("{v:.2}") } else { format!("{v:.0}") };
        for i in 0..=5 {
            let f = i as f64 / 5.0;
            text(&mut img, &tick(x1 * f, x1), LEFT + (plot_w as f64 * f) as i32 - 10, h - BOTTOM + 20, 0.45, black)?;
            text(&mut img, &tick(y1 * f, y1), 5, h - BOTTOM - (plot_h as f64 * f) as i32 + 5, 0.45, black)?;
        }
    }
    for (k, (name, _)) in series.iter().enumerate() {
        let y = TOP + 10 + 20 * k as i32;
        imgproc::rectangle(&mut img, opencv::core::Rect::new(w - right + 15, y - 11, 12, 12), colour(k), imgproc::FILLED, imgproc::LINE_8, 0)?;
        text(&mut img, name, w - right + 32, y, 0.45, black)?;
    }
    let p = path.to_string_lossy().to_string();
    if !opencv::imgcodecs::imwrite(&p, &img, &Vector::new())? {
        return Err(eyre!("{p}: could not write"));
    }
    Ok(())
}
