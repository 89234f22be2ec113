//! Local features and descriptor matching on OpenCV: the four detectors and
//! two matchers of the paper's Table 3, with Lowe's ratio test.

use opencv::core::{DMatch, KeyPoint, Mat, Ptr, Vector};
use opencv::features2d;
use opencv::prelude::*;

/// The matcher could not run (not a refusal: a refusal is a reason in its
/// decision, and this is a fault in its inputs or in OpenCV).
#[derive(Debug, thiserror::Error)]
pub enum MatchError {
    #[error("OpenCV: {}", .0.message)]
    OpenCv(#[from] opencv::Error),
    #[error(transparent)]
    Pixels(#[from] crate::cvmat::MatError),
    #[error(transparent)]
    Image(#[from] crate::schema::SchemaError),
    #[error("cannot match on a {0} image")]
    Encoding(String),
    #[error("the cutout's feature detection panicked")]
    Panicked,
    /// The in-the-wild clustering of match points.
    #[error("clustering: {0}")]
    Clustering(String),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Detector {
    Akaze,
    Brisk,
    Orb,
    Sift,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MatcherKind {
    /// Brute force (Hamming for binary descriptors, L2 for SIFT).
    Bf,
    /// FLANN: LSH for binary descriptors (table 6, key 12, multi-probe 1, as
    /// the paper), KD-trees for SIFT; 50 checks.
    Flann,
}

impl Detector {
    pub const ALL: [Detector; 4] = [Detector::Akaze, Detector::Brisk, Detector::Orb, Detector::Sift];
    pub fn name(self) -> &'static str {
        match self {
            Detector::Akaze => "AKAZE",
            Detector::Brisk => "BRISK",
            Detector::Orb => "ORB",
            Detector::Sift => "SIFT",
        }
    }
    fn binary(self) -> bool {
        self != Detector::Sift
    }
    fn create(self) -> Result<Ptr<features2d::Feature2D>, MatchError> {
        // OpenCV's defaults throughout, as the paper used them.
        Ok(match self {
            Detector::Akaze => features2d::AKAZE::create_def()?.into(),
            Detector::Brisk => features2d::BRISK::create_def()?.into(),
            Detector::Orb => features2d::ORB::create_def()?.into(),
            Detector::Sift => features2d::SIFT::create_def()?.into(),
        })
    }
}

impl MatcherKind {
    pub const ALL: [MatcherKind; 2] = [MatcherKind::Bf, MatcherKind::Flann];
    pub fn name(self) -> &'static str {
        match self {
            MatcherKind::Bf => "BF",
            MatcherKind::Flann => "FLANN",
        }
    }
}

/// Keypoints and descriptors of one image.
pub struct Features {
    pub keypoints: Vector<KeyPoint>,
    pub descriptors: Mat,
}

impl Features {
    /// No keypoints: what an empty image gives.
    pub fn empty() -> Self {
        Self { keypoints: Vector::new(), descriptors: Mat::default() }
    }
    /// A copy (OpenCV's `Mat` is shared, not copied, by `clone`).
    pub fn try_clone(&self) -> Result<Self, MatchError> {
        Ok(Self { keypoints: self.keypoints.iter().collect(), descriptors: self.descriptors.try_clone()? })
    }
    pub fn len(&self) -> usize {
        self.keypoints.len()
    }
    pub fn is_empty(&self) -> bool {
        self.keypoints.is_empty()
    }
    pub fn point(&self, i: usize) -> Result<(f32, f32), MatchError> {
        let k = self.keypoints.get(i)?;
        Ok((k.pt().x, k.pt().y))
    }
}

/// Detects and describes features of an 8-bit gray image.
pub fn detect(det: Detector, gray: &Mat) -> Result<Features, MatchError> {
    let mut f = det.create()?;
    let Features { mut keypoints, mut descriptors } = Features::empty();
    if gray.rows() > 0 && gray.cols() > 0 {
        f.detect_and_compute(gray, &Mat::default(), &mut keypoints, &mut descriptors, false)?;
    }
    Ok(Features { keypoints, descriptors })
}

fn matcher(kind: MatcherKind, det: Detector) -> Result<Ptr<features2d::DescriptorMatcher>, MatchError> {
    use opencv::core::{NORM_HAMMING, NORM_L2};
    Ok(match (kind, det.binary()) {
        (MatcherKind::Bf, binary) => features2d::BFMatcher::create(if binary { NORM_HAMMING } else { NORM_L2 }, false)?.into(),
        (MatcherKind::Flann, true) => {
            let index: opencv::flann::IndexParams = opencv::flann::LshIndexParams::new(6, 12, 1)?.into();
            let search: opencv::flann::SearchParams = opencv::flann::SearchParams::new(50, 0.0, true, false)?;
            Ptr::new(features2d::FlannBasedMatcher::new(&Ptr::new(index), &Ptr::new(search))?).into()
        }
        (MatcherKind::Flann, false) => {
            let index: opencv::flann::IndexParams = opencv::flann::KDTreeIndexParams::new(5)?.into();
            let search: opencv::flann::SearchParams = opencv::flann::SearchParams::new(50, 0.0, true, false)?;
            Ptr::new(features2d::FlannBasedMatcher::new(&Ptr::new(index), &Ptr::new(search))?).into()
        }
    })
}

/// Matches `query` against `train` (k = 2) and keeps the matches that pass
/// Lowe's ratio test. Empty inputs give no matches, not an error.
pub fn ratio_matches(kind: MatcherKind, det: Detector, query: &Features, train: &Features, ratio: f32) -> Result<Vec<DMatch>, MatchError> {
    // FLANN-LSH needs a few train descriptors to build its tables; k = 2 needs two.
    if query.len() < 2 || train.len() < 2 {
        return Ok(Vec::new());
    }
    // FLANN's LSH tables are drawn from OpenCV's thread RNG: seed it, so the
    // same input gives the same matches (and the same decision).
    opencv::core::set_rng_seed(0x5EED)?;
    let m = matcher(kind, det)?;
    let mut knn = Vector::<Vector<DMatch>>::new();
    m.knn_train_match(&query.descriptors, &train.descriptors, &mut knn, 2, &Mat::default(), false)?;
    let mut good = Vec::new();
    for pair in knn.iter() {
        // LSH may find fewer than two neighbours: no ratio, no match.
        if pair.len() == 2 {
            let (a, b) = (pair.get(0)?, pair.get(1)?);
            if a.distance < ratio * b.distance {
                good.push(a);
            }
        }
    }
    Ok(good)
}
