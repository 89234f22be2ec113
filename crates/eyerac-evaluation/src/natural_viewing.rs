//! Judging natural viewing (the "Midas touch"): which selections a run made
//! were the person's intended acts, and which came from just looking.
//!
//! An intended act is *selected* when a selection of its card's object,
//! made after the act began, had its task sent within
//! [`INTENDED_WITHIN_S`] of the act's start; the first such selection is
//! the act's. Every other selection is unintended, and so is its send.

use std::collections::BTreeMap;

use super::Outcome;
pub use eyerac_sim::scene::natural_viewing::{INTENDED_WITHIN_S, Intended};

/// A selection no intended act explains.
#[derive(Debug, Clone, PartialEq)]
pub struct Unintended {
    pub selection_id: u64,
    /// Scenario time of the selection, s.
    pub t: f64,
    pub task: String,
    /// The object whose card was selected.
    pub selected: Option<String>,
    pub sent: bool,
}

#[derive(Debug, Clone, PartialEq, Default)]
pub struct Judged {
    pub intended: usize,
    /// Intended acts the gaze cursor made a selection of (the rule's part;
    /// whether it was sent is the matcher's and the localizer's too).
    pub intended_made: usize,
    pub intended_sent: usize,
    /// Act start → its goal, s, per intended act sent in time.
    pub time_to_sent_s: Vec<f64>,
    pub unintended: Vec<Unintended>,
}

impl Judged {
    pub fn unintended_sends(&self) -> usize {
        self.unintended.iter().filter(|u| u.sent).count()
    }
    pub fn add(&mut self, other: Judged) {
        self.intended += other.intended;
        self.intended_made += other.intended_made;
        self.intended_sent += other.intended_sent;
        self.time_to_sent_s.extend(other.time_to_sent_s);
        self.unintended.extend(other.unintended);
    }
}

/// Judges a run's `outcomes` against the script's intended acts;
/// `goal_at_s`: scenario time each sent selection's goal was made, by
/// selection id. Slack: a selection's frame may precede the act's start by
/// one frame period, `frame_s`.
pub fn judge(intended: &[Intended], outcomes: &[Outcome], goal_at_s: &BTreeMap<u64, f64>, frame_s: f64) -> Judged {
    let mut taken = vec![false; outcomes.len()];
    let mut j = Judged { intended: intended.len(), ..Judged::default() };
    for act in intended {
        let window = (act.start_s - frame_s)..=(act.start_s + INTENDED_WITHIN_S);
        let Some(k) = (0..outcomes.len()).find(|&k| !taken[k] && window.contains(&outcomes[k].t) && outcomes[k].selected.as_deref() == Some(act.object_id.as_str())) else { continue };
        taken[k] = true;
        j.intended_made += 1;
        if let Some(&at) = goal_at_s.get(&outcomes[k].selection_id).filter(|&&at| at <= act.start_s + INTENDED_WITHIN_S) {
            j.intended_sent += 1;
            j.time_to_sent_s.push(at - act.start_s);
        }
    }
    for (_, o) in outcomes.iter().enumerate().filter(|(k, _)| !taken[*k]) {
        j.unintended.push(Unintended { selection_id: o.selection_id, t: o.t, task: o.task.clone(), selected: o.selected.clone(), sent: o.sent });
    }
    j
}
