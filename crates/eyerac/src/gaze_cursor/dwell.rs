//! The dwell: each fixation paired with the world frame it fell on and
//! the pictogram it hit, a run of them on one pictogram timed against the
//! dwell, the look-again confirmation, and when a run would select.

use super::*;

impl GazeCursor {
    /// Pairs waiting fixations with detection frames; each fixation waits
    /// until a frame at or after its end has detections and its image (the
    /// detector lags the eye tracker), or until it is too old.
    pub(super) fn process(&mut self, now: f64) -> Vec<Output> {
        let mut out = Vec::new();
        while let Some(w) = self.waiting.front() {
            let f = &w.fixation;
            let end = f.timestamp + f.duration_ms / 1000.0;
            let host_end = f.host_timestamp + f.duration_ms / 1000.0;
            if now - host_end > self.cfg.max_fixation_age_s {
                let w = self.waiting.pop_front().expect("front");
                self.drop("stale-fixation", format!("fixation {} ended {:.2} s ago", w.fixation.id, now - host_end));
                continue;
            }
            // A frame counts once it has both halves: detections may come
            // before their image (a detector faster than the image path).
            let complete = |e: &&FrameEntry| e.detections.is_some() && e.image.is_some();
            let newest = self.frames.iter().filter(complete).map(|e| e.frame.timestamp).fold(f64::NEG_INFINITY, f64::max);
            if newest < end && now - w.arrived < self.cfg.max_fixation_age_s {
                break; // its frame's detections are not here yet
            }
            let w = self.waiting.pop_front().expect("front");
            let best = self
                .frames
                .iter()
                .filter(complete)
                .min_by(|a, b| (a.frame.timestamp - end).abs().total_cmp(&(b.frame.timestamp - end).abs()))
                .filter(|e| (e.frame.timestamp - end).abs() <= self.cfg.max_pair_gap_s)
                .map(|e| (e.frame.frame_index, hit_test(e.detections.as_ref().expect("filtered"), &w.fixation, self.cfg.hit_tolerance_px)));
            match best {
                Some((frame_index, target)) => out.extend(self.observe(&w.fixation, frame_index, target, now)),
                None => self.drop("no-frame-near-fixation", format!("fixation {} at {end:.3}", w.fixation.id)),
            }
        }
        out
    }

    pub(super) fn observe(&mut self, f: &Fixation, frame_index: u64, target: Target, now: f64) -> Vec<Output> {
        // Leaving the last selected pictogram re-arms it.
        if let Some(d) = &self.disarmed
            && !matches!(&target, Target::Pictogram { task, .. } if task == d)
        {
            self.disarmed = None;
        }
        let end = f.timestamp + f.duration_ms / 1000.0;
        let seen_from = *self.seen_from.get_or_insert(end);
        match &mut self.run {
            Some(r) if r.fixation_id == f.id && r.target.same_as(&target) => {
                r.end = r.end.max(end);
                r.target = target;
                r.frame_index = frame_index;
            }
            _ => self.run = Some(Run { fixation_id: f.id, target, start: f.timestamp.max(seen_from), end, frame_index, fired: false, taken: None }),
        }
        let mut out = Vec::new();
        let r = self.run.as_ref().expect("set above");
        if !r.fired && r.taken.is_none() && r.end - r.start >= self.cfg.cutout_at * self.cfg.dwell_s && self.would_select(r, f) {
            // Taken now, the selection carries this cutout; sent ahead so
            // the matcher can describe it while the dwell runs on.
            if let Ok(t) = self.cut(r) {
                if self.cfg.cutout_at < 1.0 {
                    out.push(Output::CutoutAhead(t.cutout.clone()));
                }
                self.run.as_mut().expect("set above").taken = Some(t);
            }
        }
        if let Some(confirmed) = self.look_again(f, now) {
            out.extend(confirmed);
            return out;
        }
        let r = self.run.as_ref().expect("set above");
        if r.fired || r.end - r.start < self.cfg.dwell_s {
            return out;
        }
        if let Target::Pictogram { task, .. } = &r.target
            && self.disarmed.as_deref() == Some(task.as_str())
        {
            return out;
        }
        let r = r.clone();
        self.run.as_mut().expect("set").fired = true;
        out.extend(self.fire(&r, f, now));
        out
    }

    /// While a dwell awaits its confirmation: the current run off that card
    /// marks that the gaze left it (None: the run goes on as any other); on
    /// another card, the user is looking across the cards, not confirming:
    /// not confirmed (that card's own dwell may name its task). On the card,
    /// Some — nothing yet while it is still the first look, not confirmed
    /// when the look back began more than `confirm_max_away_s` after the
    /// gaze left, or the selection once it has dwelt `confirm_dwell_s`.
    pub(super) fn look_again(&mut self, f: &Fixation, now: f64) -> Option<Vec<Output>> {
        let State::AwaitingConfirmation { task, first, left_at, .. } = &mut self.state else { return None };
        let r = self.run.as_ref()?;
        if !first.target.same_as(&r.target) {
            if matches!(r.target, Target::Pictogram { .. }) {
                let task = task.name.clone();
                self.state = State::Idle;
                return Some(vec![self.cue(CueKind::Timeout, &task, &format!("{task} — not confirmed"), 0, now)]);
            }
            left_at.get_or_insert(r.start);
            return None;
        }
        let Some(left) = *left_at else { return Some(Vec::new()) };
        if r.start - left > self.cfg.confirm_max_away_s {
            let task = task.name.clone();
            self.state = State::Idle;
            return Some(vec![self.cue(CueKind::Timeout, &task, &format!("{task} — not confirmed"), 0, now)]);
        }
        if r.fired || r.end - r.start < self.cfg.confirm_dwell_s {
            return Some(Vec::new());
        }
        let (start, end, fixation_id) = (r.start, r.end, r.fixation_id);
        self.run.as_mut().expect("checked").fired = true;
        let State::AwaitingConfirmation { task, first, .. } = std::mem::replace(&mut self.state, State::Idle) else { unreachable!("matched above") };
        self.disarmed = Some(task.name.clone());
        // The first look's cutout (described ahead already), the look
        // back's timing: the decision is the confirmation.
        let confirmed = Run { start, end, fixation_id, ..*first };
        Some(self.select_primary(*task, &confirmed, f, now))
    }

    /// Enters `AwaitingConfirmation` for run `r`'s card, its cutout taken now
    /// (its frame may leave the buffer before the look back comes).
    pub(super) fn await_confirmation(&mut self, task: Task, r: &Run, now: f64) -> Vec<Output> {
        let Some(taken) = self.primary_cutout(r) else { return Vec::new() };
        let frame_size = self.frame_entry(r.frame_index).and_then(|e| e.detections.as_ref()).map_or((taken.cutout.width, taken.cutout.height), |d| (d.image_width, d.image_height));
        let first = Run { taken: Some(taken), ..r.clone() };
        let cue = self.cue(CueKind::Confirm, &task.name, &format!("{} — look again to confirm", task.cue), 0, now);
        self.state = State::AwaitingConfirmation { task: Box::new(task), first: Box::new(first), deadline: now + self.cfg.confirm_window_s, left_at: None, off_since: None, frame_size };
        vec![cue]
    }

    /// Whether run `r`, once its dwell completes, makes a selection (the
    /// primary object's or the secondary's) rather than nothing, a stop or
    /// a drop: only then is its cutout taken ahead.
    pub(super) fn would_select(&self, r: &Run, f: &Fixation) -> bool {
        let action = match &r.target {
            Target::Pictogram { task, .. } if self.disarmed.as_deref() == Some(task.as_str()) => return false,
            Target::Pictogram { task, .. } => match self.catalog.task(task) {
                Some(t) => Some(t.action),
                None => return false,
            },
            Target::Point { .. } => None,
        };
        match &self.state {
            State::Idle => action == Some(Action::Task),
            // Another card ends the wait (not confirmed) and may name its own
            // task; the look back at the awaiting card selects with the
            // cutout already taken.
            State::AwaitingConfirmation { first, .. } => action == Some(Action::Task) && !first.target.same_as(&r.target),
            State::AwaitingSecondary { draft, .. } => f.id != draft.fixation_id && action != Some(Action::Cancel),
            State::Pending { .. } | State::Busy { .. } => false,
        }
    }
}
