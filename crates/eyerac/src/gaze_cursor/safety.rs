//! What keeps a running task safe: the robot side heard (a silent part is
//! cued), the arm that forgot its goal, the eyes-shut stop, the lost stop
//! path and the heartbeat of a goal that may run, and giving a task up.

use super::*;

impl GazeCursor {
    /// A message from a robot-side part (its camera, its object detector,
    /// the arm): only its arrival counts, so a silent one is cued.
    pub fn on_robot_side(&mut self, part: Part, now: f64) -> Vec<Output> {
        self.supervision.heard(part, now, self.cfg.stop_path_timeout_s);
        Vec::new()
    }

    /// An arm state: the arm is heard, and it says which goal it runs. One
    /// that has named no goal, or another, for `arm_lost_goal_s` while this
    /// cursor's task runs has forgotten it (restarted faster than its
    /// silence shows): the task is cancelled and the user told to look
    /// again, rather than waiting for a report that never comes.
    pub fn on_arm_state(&mut self, a: &ArmState, now: f64) -> Vec<Output> {
        self.supervision.heard(Part::Arm, now, self.cfg.stop_path_timeout_s);
        let State::Busy { selection_id, task, .. } = &self.state else {
            self.arm_elsewhere = None;
            return Vec::new();
        };
        let (id, task) = (*selection_id, task.clone());
        if a.goal_id == goal_id_for(id) {
            self.arm_elsewhere = None;
            return Vec::new();
        }
        let since = match self.arm_elsewhere {
            Some((running, since)) if running == id => since,
            _ => self.arm_elsewhere.insert((id, now)).1,
        };
        if now - since < self.cfg.arm_lost_goal_s {
            return Vec::new();
        }
        self.arm_elsewhere = None;
        let why = if a.goal_id.is_empty() { "the arm runs no goal".to_string() } else { format!("the arm runs {} instead", a.goal_id) };
        self.give_up(id, &task, &why, CueKind::Cancelled, "the arm lost the task: look again", now).into()
    }

    /// Fault cues, the eyes-shut stop, the lost-stop-path cancel and the
    /// heartbeat of a goal that may run.
    pub(super) fn supervise(&mut self, now: f64) -> Vec<Output> {
        let timeout = self.cfg.stop_path_timeout_s;
        let mut out = Vec::new();
        for (kind, part) in self.supervision.changes(now, timeout, self.cfg.object_detector_timeout_s) {
            out.push(self.cue(kind, "", part.cue_text(kind), 0, now));
            // An arm that went silent and is back may have restarted and
            // forgotten the goal (it will never report it done): the goal
            // is cancelled, the user told to look again.
            if (kind, part) == (CueKind::Recovered, Part::Arm)
                && let State::Pending { selection_id, task, .. } | State::Busy { selection_id, task, .. } = &self.state
            {
                let (id, task) = (*selection_id, task.clone());
                out.extend(self.give_up(id, &task, "the arm was not responding", CueKind::Cancelled, "the arm was not responding: task stopped, look again", now));
            }
        }
        if self.supervision.eyes_closed(now, self.cfg.eyes_closed_stop_s) {
            match &self.state {
                State::Pending { selection_id, task, .. } | State::Busy { selection_id, task, .. } => {
                    let (id, task) = (*selection_id, task.clone());
                    out.extend(self.give_up(id, &task, "eyes closed", CueKind::Cancelled, "eyes closed: stopped", now));
                }
                State::AwaitingSecondary { draft, .. } => {
                    let (id, task) = (draft.selection.selection_id, draft.task.name.clone());
                    self.state = State::Idle;
                    out.push(self.cue(CueKind::Cancelled, &task, "eyes closed: cancelled", id, now));
                }
                State::AwaitingConfirmation { task, .. } => {
                    let task = task.name.clone();
                    self.state = State::Idle;
                    out.push(self.cue(CueKind::Cancelled, &task, "eyes closed: cancelled", 0, now));
                }
                // Nothing of ours runs, but something may (this cursor was
                // restarted): a stop never does nothing. Silent: a user
                // resting their eyes is not told of it each time.
                State::Idle => out.push(self.cancel_all("eyes closed", now)),
            }
        }
        let (State::Pending { selection_id, task, .. } | State::Busy { selection_id, task, .. }) = &self.state else {
            return out;
        };
        let (id, task) = (*selection_id, task.clone());
        match self.supervision.stop_path_fault(now, timeout) {
            Some(part) => {
                let why = format!("stop path lost: {}", part.lost_text());
                out.extend(self.give_up(id, &task, &why, CueKind::Cancelled, &format!("{}: task stopped", part.lost_text()), now));
            }
            None if now - self.beat_at >= HEARTBEAT_PERIOD_S => {
                self.beat_at = now;
                out.push(Output::Heartbeat(Heartbeat { goal_id: goal_id_for(id), timestamp: now }));
            }
            None => {}
        }
        out
    }

    /// Abandons selection `id` on a timeout: its goal cancelled at once, not
    /// only forgotten (a goal on its way must not start a motion the user
    /// was told was abandoned), the user told, the cursor idle.
    pub(super) fn give_up(&mut self, id: u64, task: &str, reason: &str, kind: CueKind, text: &str, now: f64) -> [Output; 2] {
        self.abandoned.insert(id);
        self.state = State::Idle;
        [self.cancel_goal(&goal_id_for(id), reason, now), self.cue(kind, task, text, id, now)]
    }
}
