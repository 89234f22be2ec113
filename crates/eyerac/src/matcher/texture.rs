//! The surround's texture: the card's surroundings in both views,
//! rectified into the card's own plane by its frame, compared as pictures
//! (the colour histograms of `surround` compare them as colours).

use opencv::core::Mat;
use opencv::prelude::*;

use super::surround::compose;
use super::*;

/// How far out the surround texture is compared, in card sides past the
/// card's edge.
pub(super) const TEXTURE_REACH: f64 = 0.6;
/// Cells per side of the grid the surround texture is compared on.
pub(super) const TEXTURE_CELLS: usize = 24;
/// The fine texture: each cell less the mean of the cells within this
/// many of it (shading and the object's outline taken out).
const FINE_RADIUS: usize = 3;

/// How the card's surroundings line up between the two views (`surround_texture`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurroundTexture {
    /// Normalized cross-correlation of the whole ring: the object's print,
    /// its outline and what stands behind it.
    pub whole: f64,
    /// The same of the fine texture alone: twins' shading and outlines
    /// line up by chance (two zebra-print lamps, cards near their right
    /// edge: 0.49 whole, −0.05 fine), the same print under the card does
    /// not.
    pub fine: f64,
}

/// The card's surroundings compared as a picture, not as a histogram: both
/// views rectified into the card's own plane by its frame (the cutout's
/// card quad, and `h` placing it in the robot image), the ring past the
/// card's border reduced to a grid and correlated (normalized, so light and
/// exposure do not count). Where the card is stuck on a printed surface
/// the same card on the same object lines up cell by cell; another object,
/// or the same print elsewhere, does not. None where either ring is flat
/// (nothing to tell by) or mostly outside its image.
pub fn surround_texture(cutout: &Cutout, robot_gray: &Mat, h: &[f64; 9]) -> Result<Option<SurroundTexture>, MatchError> {
    use opencv::core::{BORDER_CONSTANT, Scalar, Size};
    use opencv::imgproc::{INTER_AREA, INTER_LINEAR, WARP_INVERSE_MAP};
    let (Some(q), Some(cut)) = (cutout.card_quad.as_ref(), &cutout.colour) else { return Ok(None) };
    let Some(on_card) = card::perspective(&card::UNIT, q) else { return Ok(None) };
    let n = TEXTURE_CELLS;
    let big = 4 * n as i32;
    // Square (0..big)² → the card's plane, from −reach to 1 + reach sides.
    let k = (1.0 + 2.0 * TEXTURE_REACH) / big as f64;
    let s = compose(&on_card, &[k, 0.0, -TEXTURE_REACH, 0.0, k, -TEXTURE_REACH, 0.0, 0.0, 1.0]);
    let hs = compose(h, &s);
    let mut cut_gray = Mat::default();
    opencv::imgproc::cvt_color_def(cut, &mut cut_gray, opencv::imgproc::COLOR_BGR2GRAY)?;
    // Each side rectified onto the grid, with the share of each cell inside its image.
    let rectified = |img: &Mat, m: &[f64; 9]| -> Result<(Vec<f64>, Vec<f64>), MatchError> {
        let hm = Mat::from_slice_2d(&[&m[0..3], &m[3..6], &m[6..9]])?;
        let ones = Mat::new_rows_cols_with_default(img.rows(), img.cols(), opencv::core::CV_8UC1, Scalar::all(255.0))?;
        let grid = |src: &Mat| -> Result<Vec<f64>, MatchError> {
            let (mut sq, mut small) = (Mat::default(), Mat::default());
            opencv::imgproc::warp_perspective(src, &mut sq, &hm, Size::new(big, big), INTER_LINEAR | WARP_INVERSE_MAP, BORDER_CONSTANT, Scalar::all(0.0))?;
            opencv::imgproc::resize(&sq, &mut small, Size::new(n as i32, n as i32), 0.0, 0.0, INTER_AREA)?;
            Ok(small.data_bytes()?.iter().map(|&v| v as f64).collect())
        };
        Ok((grid(img)?, grid(&ones)?.into_iter().map(|v| v / 255.0).collect()))
    };
    let (a, va) = rectified(&cut_gray, &s)?;
    let (b, vb) = rectified(robot_gray, &hs)?;
    // The ring: cells past the card and its white border, inside both images.
    let on_card = |i: usize| (-0.1..=1.1).contains(&(-TEXTURE_REACH + (i as f64 + 0.5) * (1.0 + 2.0 * TEXTURE_REACH) / n as f64));
    let around = |c: usize| !(on_card(c % n) && on_card(c / n));
    let ring: Vec<usize> = (0..n * n).filter(|&c| around(c) && va[c] > 0.99 && vb[c] > 0.99).collect();
    if ring.len() * 2 < (0..n * n).filter(|&c| around(c)).count() {
        return Ok(None);
    }
    // Flat: a standard deviation under 6 grey levels.
    let Some(whole) = correlation(&a, &b, &ring, 36.0) else { return Ok(None) };
    let fine = correlation(&fine_of(&a, n), &fine_of(&b, n), &ring, 0.0).unwrap_or(0.0);
    Ok(Some(SurroundTexture { whole, fine }))
}

/// Each cell of an n × n grid less the mean of its neighbourhood (`FINE_RADIUS`).
fn fine_of(v: &[f64], n: usize) -> Vec<f64> {
    (0..n * n)
        .map(|c| {
            let (x, y) = (c % n, c / n);
            let (xs, ys) = (x.saturating_sub(FINE_RADIUS)..=(x + FINE_RADIUS).min(n - 1), y.saturating_sub(FINE_RADIUS)..=(y + FINE_RADIUS).min(n - 1));
            let cells: Vec<f64> = ys.flat_map(|yy| xs.clone().map(move |xx| yy * n + xx)).map(|i| v[i]).collect();
            v[c] - cells.iter().sum::<f64>() / cells.len() as f64
        })
        .collect()
}

/// Normalized cross-correlation of `a` and `b` over the cells `at`; None
/// where either varies less than `min_variance`.
pub(super) fn correlation(a: &[f64], b: &[f64], at: &[usize], min_variance: f64) -> Option<f64> {
    let m = at.len() as f64;
    let mean = |v: &[f64]| at.iter().map(|&c| v[c]).sum::<f64>() / m;
    let (ma, mb) = (mean(a), mean(b));
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for &c in at {
        ab += (a[c] - ma) * (b[c] - mb);
        aa += (a[c] - ma).powi(2);
        bb += (b[c] - mb).powi(2);
    }
    (aa / m >= min_variance && bb / m >= min_variance && aa > 0.0 && bb > 0.0).then(|| ab / (aa * bb).sqrt())
}
