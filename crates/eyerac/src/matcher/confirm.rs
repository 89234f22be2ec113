//! k-of-n robot-frame confirmation: one selection is decided on n
//! successive robot frames and sent only when k of them chose the same
//! object (boxes that overlap, IoU ≥ `min_iou`), primary and secondary
//! alike. A chance match rarely survives a new frame's sensor noise; a real
//! one does. Pure: the service and the SU benchmark share it.

use crate::schema::MatchResult;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Confirmation {
    /// Frames that must agree.
    pub k: usize,
    /// Frames decided at most.
    pub n: usize,
    /// Two frames' boxes are the same object above this overlap.
    pub min_iou: f32,
}

impl Confirmation {
    /// No confirmation: the first frame decides (the paper).
    pub const SINGLE: Confirmation = Confirmation { k: 1, n: 1, min_iou: 0.5 };

    /// The settings it comes from: `MATCH_CONFIRM_K`, `_N`, `_IOU`.
    pub fn validate(self) -> Result<Self, crate::settings::SettingError> {
        // A majority (2k > n): two different objects can never both be
        // confirmed, so agreement is never ambiguous.
        if self.k == 0 || self.k > self.n || 2 * self.k <= self.n || !(self.min_iou > 0.0 && self.min_iou <= 1.0) {
            let given = format!("k {} n {} IoU {}", self.k, self.n, self.min_iou);
            return Err(crate::settings::SettingError::new("MATCH_CONFIRM_K/N/IOU", given, "n/2 < k ≤ n and 0 < IoU ≤ 1"));
        }
        Ok(self)
    }
}

/// One frame's results for a selection: the primary, and the secondary
/// where the task has one (as `service::match_selection` returns them).
pub type FrameVote = Vec<MatchResult>;

fn same(a: &MatchResult, b: &MatchResult, min_iou: f32) -> bool {
    match (&a.object, &b.object) {
        (Ok((x, cx)), Ok((y, cy))) => cx == cy && x.iou(y) >= min_iou,
        _ => false,
    }
}

/// The verdict on the frames decided so far (oldest first): `Some(results)`
/// when decided — confirmed boxes from the newest agreeing frame, or
/// rejections saying how many frames agreed — and `None` while more frames
/// could still change it.
pub fn verdict(c: Confirmation, votes: &[FrameVote]) -> Option<Vec<MatchResult>> {
    let last = votes.last()?;
    // An unvalidated k = 0 must not confirm an empty group.
    let c = Confirmation { k: c.k.max(1), ..c };
    if c.k == 1 && c.n <= 1 {
        return Some(last.clone());
    }
    // The largest group of frames agreeing with one frame's primary box.
    let primary_group = |i: usize| -> Vec<usize> { (0..votes.len()).filter(|&j| matches!((votes[i].first(), votes[j].first()), (Some(a), Some(b)) if same(a, b, c.min_iou))).collect() };
    let best = (0..votes.len()).rev().map(primary_group).max_by_key(Vec::len).unwrap_or_default();
    let remaining = c.n - votes.len().min(c.n);
    if best.len() < c.k {
        if best.len() + remaining >= c.k {
            return None;
        }
        // Cannot reach k: reject, with the newest frame's own reason where it had one.
        let why = |r: &MatchResult| match &r.object {
            Err(e) => format!("confirmed on {} of {} robot frames (need {}); last: {e}", best.len(), votes.len(), c.k),
            Ok(_) => format!("confirmed on {} of {} robot frames (need {})", best.len(), votes.len(), c.k),
        };
        return Some(last.iter().map(|r| MatchResult { object: Err(why(r)), ..r.clone() }).collect());
    }
    // Primary confirmed; a secondary must be confirmed within that group.
    if last.len() < 2 {
        let newest = *best.last().expect("k ≥ 1");
        return Some(votes[newest].clone());
    }
    let secondary_group = |i: usize| -> Vec<usize> { best.iter().copied().filter(|&j| matches!((votes[i].get(1), votes[j].get(1)), (Some(a), Some(b)) if same(a, b, c.min_iou))).collect() };
    let both = best.iter().rev().map(|&i| secondary_group(i)).max_by_key(Vec::len).unwrap_or_default();
    if both.len() >= c.k {
        return Some(votes[*both.last().expect("k ≥ 1")].clone());
    }
    if both.len() + remaining >= c.k {
        return None;
    }
    let newest = *best.last().expect("k ≥ 1");
    let mut out = votes[newest].clone();
    let why = format!("secondary confirmed on {} of {} robot frames (need {})", both.len(), votes.len(), c.k);
    if let Some(sec) = out.get_mut(1) {
        sec.object = Err(why);
    }
    Some(out)
}
