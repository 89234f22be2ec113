//! Following a selection to its end: the matcher's answer, the arm's
//! goal status, and the timeouts of each state.

use super::*;

impl GazeCursor {
    /// The matcher's answer to the pending selection: a rejection ends it
    /// (cued, look again); a match waits for the arm. Answers to anything
    /// else are ignored.
    pub fn on_match_result(&mut self, m: &MatchResult, now: f64) -> Vec<Output> {
        match &self.state {
            State::Pending { selection_id, task, .. } if *selection_id == m.selection_id => {
                if let Err(reason) = &m.object {
                    let (id, task) = (*selection_id, task.clone());
                    self.state = State::Idle;
                    return vec![self.cue(CueKind::Rejected, &task, &format!("no matching object, look again ({reason})"), id, now)];
                }
                Vec::new()
            }
            _ => Vec::new(),
        }
    }

    /// The arm's report on a goal. This cursor's selection moves on
    /// (accepted or executing → busy, over → idle; each cued); a goal still
    /// running that it does not own, or one it gave up, is cancelled.
    pub fn on_goal_status(&mut self, g: &GoalStatus, now: f64) -> Vec<Output> {
        let owned = match &self.state {
            State::Pending { selection_id, .. } | State::Busy { selection_id, .. } => selection_of_goal(&g.goal_id) == Some(*selection_id),
            _ => false,
        };
        let sel = selection_of_goal(&g.goal_id);
        if !owned && !sel.is_some_and(|s| self.abandoned.contains(&s)) {
            if g.status.is_terminal() {
                return Vec::new(); // over already (a cancel-all's answer, an earlier instance's goal)
            }
            // A goal this cursor did not start (an earlier instance's, before
            // a restart or swap, or another sender's) is running: the user
            // cannot stop what the cursor does not know, so it is stopped.
            self.drop("foreign-goal", format!("goal id {:?} is {} and not this cursor's: cancelled", g.goal_id, g.status.as_str()));
            return vec![self.cancel_goal(&g.goal_id, "not started by this gaze cursor", now), self.cue(CueKind::Cancelled, "", "stopped a task this system did not start", 0, now)];
        }
        let Some(sel) = sel else { return Vec::new() };
        if self.abandoned.contains(&sel) {
            // The user was told this selection is over: never let it run.
            if g.status.is_terminal() {
                self.abandoned.remove(&sel);
                if let State::Busy { selection_id, task, .. } = &self.state
                    && *selection_id == sel
                {
                    let task = task.clone();
                    self.state = State::Idle;
                    return vec![self.cue(CueKind::RobotDone, &task, "stopped", sel, now)];
                }
                return Vec::new();
            }
            return vec![self.cancel(sel, now)];
        }
        match (&self.state, g.status) {
            (State::Pending { selection_id, task, .. }, GoalState::Accepted | GoalState::Executing) if *selection_id == sel => {
                let task = task.clone();
                self.state = State::Busy { selection_id: sel, task: task.clone(), since: now };
                vec![self.cue(CueKind::Sent, &task, &format!("{task} — sent"), sel, now)]
            }
            (State::Pending { selection_id, task, .. }, s) if *selection_id == sel && s.is_terminal() => {
                let task = task.clone();
                self.state = State::Idle;
                vec![self.cue(CueKind::Rejected, &task, &format!("the robot cannot do it ({})", g.message), sel, now)]
            }
            (State::Busy { selection_id, task, .. }, s) if *selection_id == sel && s.is_terminal() => {
                let task = task.clone();
                self.state = State::Idle;
                vec![self.cue(CueKind::RobotDone, &task, s.as_str(), sel, now)]
            }
            _ => Vec::new(),
        }
    }

    /// Timeouts, the stop path and the heartbeat; call at least every
    /// [`HEARTBEAT_PERIOD_S`] (the operator does on every event and tick).
    pub fn tick(&mut self, now: f64) -> Vec<Output> {
        let mut out = self.process(now);
        out.extend(self.supervise(now));
        match &self.state {
            State::AwaitingConfirmation { task, deadline, .. } if now >= *deadline => {
                let task = task.name.clone();
                self.state = State::Idle;
                out.push(self.cue(CueKind::Timeout, &task, &format!("{task} — not confirmed"), 0, now));
            }
            State::AwaitingSecondary { draft, deadline } if now >= *deadline => {
                let (task, id) = (draft.task.name.clone(), draft.selection.selection_id);
                self.state = State::Idle;
                out.push(self.cue(CueKind::Timeout, &task, "no second object, look again", id, now));
            }
            State::Pending { selection_id, task, since } if now - since >= self.cfg.answer_timeout_s => {
                let (task, id) = (task.clone(), *selection_id);
                out.extend(self.give_up(id, &task, "no answer in time", CueKind::Rejected, "no answer, look again", now));
            }
            State::Busy { selection_id, task, since } if now - since >= self.cfg.busy_timeout_s => {
                let (task, id) = (task.clone(), *selection_id);
                out.extend(self.give_up(id, &task, "the robot did not report the task done in time", CueKind::Timeout, "the robot is not answering, task stopped", now));
            }
            _ => {}
        }
        out
    }
}
