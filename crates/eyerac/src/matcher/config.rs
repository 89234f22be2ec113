//! The matcher's settings (`MATCH_*`, read by `service::MatcherService::from_settings`).

use super::features::{Detector, MatcherKind};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verification {
    /// The paper: ratio-test matches count.
    None,
    /// RANSAC homography inliers count (one plane: the card, a box face).
    Homography,
    /// RANSAC fundamental-matrix inliers count: any rigid scene, card and
    /// object together (needs 8 matches).
    Fundamental,
}

#[derive(Debug, Clone, PartialEq)]
pub struct MatcherConfig {
    pub detector: Detector,
    pub matcher: MatcherKind,
    /// Lowe's ratio (the paper: 0.75).
    pub ratio: f32,
    /// Ratio-test matches a box needs (the paper: 5).
    pub min_matches: usize,
    pub verification: Verification,
    /// RANSAC inliers a box needs when verifying (without a surround check).
    pub min_inliers: usize,
    pub ransac_px: f64,
    /// Leave the pictogram's own pixels out of the cutout's features.
    pub mask_pictogram: bool,
    /// Verified matches that must lie off the pictogram, on the object
    /// itself (0: no such rule). The same card exists elsewhere; its
    /// object does not.
    pub min_object_inliers: usize,
    /// Matches whose robot point lies on a card the robot sees (its bounds
    /// grown by this share of its larger side) are not on the object: a
    /// card's frame and print are no object's own. Negative: off, the
    /// default — with it on, SU1's cup, its card in doubt, has nothing
    /// but its card's frame to confirm it (docs/matcher.md, "A card's
    /// frame is no object's own").
    pub robot_card_margin: f64,
    /// Surround check (0: off): the Bhattacharyya distance (0 same … 1
    /// disjoint) allowed between the colours around the card in the cutout
    /// and around where the homography puts the card in the robot image.
    /// The same card sits on other objects (SU3.1); their surface and what
    /// stands behind them do not look alike.
    pub surround_max_distance: f64,
    /// The surround: a ring this many card sizes wide around the card.
    pub surround_ring: f32,
    /// RANSAC inliers a box needs when its surround is checked (the check
    /// is evidence of its own); `min_inliers` otherwise.
    pub surround_min_inliers: usize,
    /// With the surround check: the normalized cross-correlation (at 8×8)
    /// the inside of the card must reach against the robot's pixels where
    /// the card is placed (0: no such check). Every card has the same frame:
    /// matches on another card's frame place the card off its pictogram, or
    /// on a pictogram of another shape. It does not tell apart pictograms
    /// of similar shape (drink, eat, scratch against place: 0.7).
    pub icon_min_correlation: f64,
    /// Cards found by their frame (card::find_cards; 0: not used): the
    /// normalized cross-correlation (8×8) a robot card's pictogram must reach
    /// against the cutout's to be the same pictogram. Placed exactly by its
    /// frame, the same pictogram correlates at 0.94–0.99 on the SU cases,
    /// another at most 0.80.
    pub card_min_face: f64,
    /// A card whose face correlates at least this with the cutout's may be
    /// the card looked at, seen worse (blurred, grazing, dim): never chosen
    /// below `card_min_face`, it still stops a decision as a card alike
    /// would (a false send at random-scenes-tune 3000010: a twin's card at
    /// 0.86 let the other twin be sent). Under `card_min_face`; other
    /// pictograms of a similar shape reach it too, and must then differ
    /// in their surround.
    pub card_rival_face: f64,
    /// A card found by its frame correlating under this with the cutout's
    /// shows another pictogram: the catalog lint keeps every pair of
    /// pictograms under it (matcher_in_scenes, `every_catalog_pictogram_…`),
    /// while the same card seen a little worse reaches it (SU1's bottle at
    /// 0.89 in one look).
    pub card_other_face: f64,
    /// The largest surround distance of the card chosen by its frame.
    pub card_max_surround: f64,
    /// How much farther the next card with the same pictogram (on another
    /// allowed box) must be in surround distance: the same card on two
    /// objects of one table differs only in its surround.
    pub card_margin: f64,
    /// A card chosen by its frame with a surround distance over this (and
    /// within `card_max_surround`) is in doubt: sent only where the
    /// cutout's matches pass the paper's test on its box too
    /// (`matcher::witness::doubtful_card_unconfirmed`).
    pub card_sure_surround: f64,
    /// Ratio-test matches the box of a card decided by its frame needs
    /// (the paper's rule, `min_matches`, kept as the object's own say).
    pub card_min_matches: usize,
    /// A twin (another box of the chosen card's class, no card the robot
    /// can see) is the one looked at as far as the robot can tell, unless
    /// it looks clearly unlike the chosen object in the robot's own image:
    /// the Bhattacharyya distance of their Lab histograms (each box's
    /// middle, the card left out) at least this. 0: no twin is ever ruled
    /// out by its look.
    pub twin_min_unlikeness: f64,
    /// And the cutout's surround ring must be at least this much nearer
    /// the chosen box than the twin's (chromaticity, twin minus chosen).
    pub twin_min_margin: f64,
    /// A card lies on two objects alike where another box (not a second
    /// box of the same object: its IoU with the owner's under 0.5) covers at
    /// least this share of what the owning box covers: boxes alone do not
    /// say which object carries it, and none is chosen by it (a card at a
    /// mug's edge seen edge-on, the juice bottle behind covering more of
    /// it, sent the bottle: random-scenes-seen-6 9700024). 0: off.
    pub card_contest_share: f32,
    /// Two cards alike (surrounds within `card_margin`) on two boxes are
    /// told apart by their objects' own features where one box passes the
    /// paper's test whole (matches, verified inliers, some off the card,
    /// the card placed on its own card) and the other has fewer than
    /// `min_matches` although its card is seen at least this large (its
    /// side against the first's): seen as well, matched far worse, it is
    /// not the one looked at. A rival seen smaller may be the one looked at,
    /// matched badly for being small. 0: off (two cards alike never decide).
    pub card_alike_seen_ratio: f32,
    /// A card found by its frame is the one looked at where its surround,
    /// rectified by its frame in both views, correlates with the cutout's
    /// at least this (`surround_texture`, the whole ring), its fine texture
    /// at least `card_texture_fine_min`, and every other card alike in view
    /// at least `card_texture_margin` less (whole). 0: off (the other rules
    /// decide alone).
    pub card_texture_min: f64,
    pub card_texture_fine_min: f64,
    pub card_texture_margin: f64,
    pub in_the_wild: bool,
    /// In-the-wild: matches against the whole image needed to try at all,
    /// and the share of them the chosen box must hold.
    pub wild_min_matches: usize,
    pub wild_min_share: f64,
    /// Robot boxes smaller than this (either side, px) are not matched.
    pub min_box_px: f32,
    /// Robot crops whose shorter side is below this are scaled up to it
    /// before detection: an object 40 px wide in a 640×480 frame gives AKAZE
    /// too few keypoints at its native scale.
    pub upscale_to_px: f32,
    /// The cutout is described at most this short side (px; 0: as it
    /// comes): scaled down first, its keypoints put back in its own pixels.
    /// The user's cutout shows the object 3–8 times larger than the
    /// robot's crop does, so its finest detail has nothing to match, and
    /// its AKAZE was the largest stage of a selection.
    pub cutout_short_px: f32,
    pub seed: u64,
}

impl Default for MatcherConfig {
    fn default() -> Self {
        Self {
            detector: Detector::Akaze,
            matcher: MatcherKind::Flann,
            ratio: 0.75,
            min_matches: 5,
            verification: Verification::Homography,
            // Measured with `eyerac-match su` / `calibrate` (docs/matcher.md):
            // the card verified by ≥ 6 homography inliers and its surround
            // checked sends in SU1 with no false send in SU3; masking the
            // card instead sent nothing at all on the simulator's objects.
            // Without a card to check around (a secondary object), 6
            // inliers let a box through in the graffiti: 8 there.
            min_inliers: 8,
            ransac_px: 6.0,
            mask_pictogram: false,
            // `eyerac-eval in-process`, 30 looks each (docs/matcher.md): in
            // SU1 a look at the fork's card went to the bottle's card (1 of
            // 14 sends wrong); with the same card on both (same-pictogram),
            // 2 of 10. With two inliers on the object itself and the card's
            // inside compared (below): 10 and 8 sends, none wrong.
            min_object_inliers: 2,
            robot_card_margin: -1.0,
            surround_max_distance: 0.5,
            surround_min_inliers: 6,
            surround_ring: 0.6,
            icon_min_correlation: 0.3,
            card_min_face: 0.9,
            card_rival_face: 0.6,
            card_other_face: 0.85,
            card_max_surround: 0.4,
            card_margin: 0.1,
            // Tune ranges (docs/matcher.md, "A card in doubt"): the right
            // cards their objects did not confirm 0.08–0.22 (one 0.31), the
            // wrong ones alike, the card looked at hidden, 0.26–0.40.
            card_sure_surround: 0.2,
            card_min_matches: 5,
            // Tune ranges (docs/matcher.md): identical twins 0.07–0.47 (thin
            // objects: mostly the table), unlike ones 0.73–1.0.
            twin_min_unlikeness: 0.65,
            twin_min_margin: 0.0,
            card_contest_share: 0.5,
            card_alike_seen_ratio: 0.8,
            // Two tune ranges (docs/matcher.md): the card looked at lines up
            // at 0.44–0.48 median (whole), every other card found at most
            // 0.50 — twins, whose fine texture (−0.09…0.27) parts the
            // lamps; twins with the print alike under the card are left to
            // the twin and rival rules.
            card_texture_min: 0.45,
            card_texture_fine_min: 0.1,
            card_texture_margin: 0.15,
            in_the_wild: true,
            wild_min_matches: 12,
            wild_min_share: 0.5,
            min_box_px: 12.0,
            upscale_to_px: 160.0,
            cutout_short_px: 0.0,
            seed: 7,
        }
    }
}
