//! Making a selection: the cutout of the user's view around the
//! pictogram, the primary and secondary objects, the selection and its
//! cues, and the cancels the cursor sends.

use super::*;

impl GazeCursor {
    /// The cutout run `r` selects, from the frame it was last paired with:
    /// around the pictogram, grown by `cutout_scale`; around a point (a
    /// secondary object without a pictogram), a square of
    /// `secondary_cutout_share` of the image height.
    pub(super) fn cut(&self, r: &Run) -> Result<Taken, NoCutout> {
        let image = self.frame_entry(r.frame_index).and_then(|e| e.image.as_ref()).ok_or(NoCutout::NoImage)?;
        let ((x0, y0, x1, y1), pictogram) = match &r.target {
            Target::Pictogram { bbox, .. } => (cutout_bounds(bbox, self.cfg.cutout_scale), Some(bbox.clone())),
            Target::Point { x, y } => {
                let half = (self.cfg.secondary_cutout_share * image.height as f64 / 2.0) as f32;
                ((*x as f32 - half, *y as f32 - half, *x as f32 + half, *y as f32 + half), None)
            }
        };
        let (cutout, x, y) = crop(image, x0, y0, x1, y1).ok_or(NoCutout::Empty)?;
        Ok(Taken { cutout, x, y, pictogram })
    }

    /// The run's cutout: the one taken during its dwell, else one taken now.
    pub(super) fn cutout_of(&self, r: &Run) -> Result<Taken, NoCutout> {
        r.taken.clone().map_or_else(|| self.cut(r), Ok)
    }

    pub(super) fn cue(&self, kind: CueKind, task: &str, text: &str, selection_id: u64, now: f64) -> Output {
        Output::Cue(Cue { kind, task: task.into(), text: text.into(), selection_id, timestamp: now })
    }

    pub(super) fn fire(&mut self, r: &Run, f: &Fixation, now: f64) -> Vec<Output> {
        let task = match &r.target {
            Target::Pictogram { task, .. } => match self.catalog.task(task) {
                Some(t) => Some(t.clone()),
                None => {
                    self.drop("unknown-pictogram", format!("class {task:?} is not in the catalog"));
                    return Vec::new();
                }
            },
            Target::Point { .. } => None,
        };
        if let Some(t) = &task {
            self.disarmed = Some(t.name.clone());
        }
        let is_stop = task.as_ref().is_some_and(|t| t.action == Action::Cancel);
        match std::mem::replace(&mut self.state, State::Idle) {
            State::Idle => match task {
                Some(t) if t.action == Action::Task && self.cfg.selection_rule == SelectionRule::LookAgain => self.await_confirmation(t, r, now),
                Some(t) if t.action == Action::Task => self.select_primary(t, r, f, now),
                // Nothing of ours runs, but this cursor may have been restarted
                // while a goal ran: a stop never does nothing.
                Some(_) => vec![self.cancel_all("stop pictogram, no task known", now), self.cue(CueKind::Cancelled, "stop", "stopped", 0, now)],
                None => Vec::new(), // a plain look at a point
            },
            // Only a bare point's dwell comes here: a fixation on any card
            // has already confirmed the wait or ended it (`look_again`), and
            // the stop card's dwell then acts as when idle.
            waiting @ State::AwaitingConfirmation { .. } => {
                self.state = waiting;
                Vec::new()
            }
            State::AwaitingSecondary { draft, deadline } => {
                if is_stop {
                    return vec![self.cancel_all("stop pictogram", now), self.cue(CueKind::Cancelled, &draft.task.name, "cancelled", 0, now)];
                }
                if f.id == draft.fixation_id {
                    self.state = State::AwaitingSecondary { draft, deadline };
                    return Vec::new();
                }
                self.select_secondary(*draft, r, now)
            }
            State::Pending { selection_id, task: name, since } => {
                if !is_stop {
                    self.state = State::Pending { selection_id, task: name, since };
                    return Vec::new();
                }
                self.abandoned.insert(selection_id);
                vec![self.cancel(selection_id, now), self.cue(CueKind::Cancelled, &name, "cancelled", selection_id, now)]
            }
            State::Busy { selection_id, task: name, since } => {
                let out = if is_stop {
                    self.abandoned.insert(selection_id);
                    vec![self.cancel(selection_id, now), self.cue(CueKind::Cancelled, &name, "cancelled", selection_id, now)]
                } else {
                    Vec::new()
                };
                // Busy until the robot says it is done, cancelled or not.
                self.state = State::Busy { selection_id, task: name, since };
                out
            }
        }
    }

    pub(super) fn cancel(&self, selection_id: u64, now: f64) -> Output {
        self.cancel_goal(&goal_id_for(selection_id), "stop pictogram", now)
    }

    pub(super) fn cancel_goal(&self, goal_id: &str, reason: &str, now: f64) -> Output {
        Output::Cancel(GoalCancel { goal_id: goal_id.into(), reason: reason.into(), timestamp: now })
    }

    /// Cancels whatever goal runs ([`CANCEL_ALL`]).
    pub(super) fn cancel_all(&self, reason: &str, now: f64) -> Output {
        self.cancel_goal(CANCEL_ALL, reason, now)
    }

    pub(super) fn frame_entry(&self, frame_index: u64) -> Option<&FrameEntry> {
        self.frames.iter().find(|e| e.frame.frame_index == frame_index)
    }

    /// The cutout around run `r`'s pictogram; None for a point (no primary
    /// object) or where none can be cut (counted).
    pub(super) fn primary_cutout(&mut self, r: &Run) -> Option<Taken> {
        match self.cutout_of(r) {
            Ok(t) if t.pictogram.is_some() => Some(t),
            Ok(_) => None,
            Err(NoCutout::NoImage) => {
                self.drop("no-image-for-frame", format!("frame {} has detections but its image is gone", r.frame_index));
                None
            }
            Err(NoCutout::Empty) => {
                self.drop("empty-cutout", format!("pictogram box {:?} outside the frame", r.target));
                None
            }
        }
    }

    pub(super) fn select_primary(&mut self, task: Task, r: &Run, f: &Fixation, now: f64) -> Vec<Output> {
        let Some(Taken { pictogram: Some(bbox), cutout, x: cx, y: cy }) = self.primary_cutout(r) else { return Vec::new() };
        let id = self.next_id;
        self.next_id += 1;
        let selection = Selection {
            selection_id: id,
            task: task.name.clone(),
            allowed_classes: task.objects.clone(),
            pictogram: bbox,
            cutout,
            cutout_x: cx,
            cutout_y: cy,
            fixation_id: f.id,
            dwell_ms: (r.end - r.start) * 1000.0,
            dwell_end_host: r.end + (f.host_timestamp - f.timestamp),
            deadline_host: now + self.cfg.answer_timeout_s,
            secondary_classes: task.secondary.as_ref().map(|s| s.objects.clone()).unwrap_or_default(),
            secondary_cutout: None,
            producer: String::new(), // the operator names itself
        };
        match task.secondary.clone() {
            Some(sec) => {
                let cue = self.cue(CueKind::Selected, &task.name, &format!("{} — {}", task.cue, sec.cue), id, now);
                let deadline = now + sec.timeout_s;
                self.state = State::AwaitingSecondary { draft: Box::new(Draft { task, selection, fixation_id: f.id }), deadline };
                vec![cue]
            }
            None => {
                let cue = self.cue(CueKind::Selected, &task.name, &task.cue, id, now);
                self.state = State::Pending { selection_id: id, task: task.name, since: now };
                vec![cue, Output::Selection(selection)]
            }
        }
    }

    pub(super) fn select_secondary(&mut self, draft: Draft, r: &Run, now: f64) -> Vec<Output> {
        let id = draft.selection.selection_id;
        let cutout = match self.cutout_of(r) {
            Ok(t) => t.cutout,
            Err(NoCutout::NoImage) => {
                self.drop("no-image-for-frame", format!("frame {} has detections but its image is gone", r.frame_index));
                self.state = State::Idle;
                return vec![self.cue(CueKind::Rejected, &draft.task.name, "no view of the second object, look again", id, now)];
            }
            Err(NoCutout::Empty) => {
                self.state = State::Idle;
                return vec![self.cue(CueKind::Rejected, &draft.task.name, "the second object is out of view, look again", id, now)];
            }
        };
        let mut sel = draft.selection;
        sel.secondary_cutout = Some(cutout);
        sel.deadline_host = now + self.cfg.answer_timeout_s;
        self.state = State::Pending { selection_id: id, task: draft.task.name.clone(), since: now };
        vec![self.cue(CueKind::SecondarySelected, &draft.task.name, &draft.task.cue, id, now), Output::Selection(sel)]
    }
}
