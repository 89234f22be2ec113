//! The gaze cursor's settings (`GAZE_*`) and its selection rule.

/// How a dwell on a card becomes a selection.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SelectionRule {
    /// The paper's: the dwell alone selects.
    Dwell,
    /// The dwell names the task ("drink — look again to confirm"); the
    /// selection waits until the user looks away and back at the same card
    /// for `confirm_dwell_s`, within `confirm_window_s`. Looking at a cup
    /// to see whether it is empty dwells on its card as long as meaning
    /// it does; looking away and back on purpose is a second, distinct act.
    LookAgain,
}

impl SelectionRule {
    pub const ALL: [SelectionRule; 2] = [Self::Dwell, Self::LookAgain];
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Dwell => "dwell",
            Self::LookAgain => "look-again",
        }
    }
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|r| r.as_str() == s)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct CursorConfig {
    pub selection_rule: SelectionRule,
    /// Dwell needed on one pictogram over one fixation id, seconds.
    pub dwell_s: f64,
    /// `LookAgain`: the dwell of the look back at the card, s.
    pub confirm_dwell_s: f64,
    /// `LookAgain`: the look back must complete within this of the first
    /// dwell's, s; else nothing is selected ("not confirmed").
    pub confirm_window_s: f64,
    /// `LookAgain`: confident gaze this long off the card counts as having
    /// looked away (with the `gaze` input; a fixation elsewhere always
    /// does), s. Longer than a saccade's landing, shorter than a look.
    pub confirm_away_s: f64,
    /// `LookAgain`: the look back must begin within this of leaving the
    /// card, s: a look away on purpose is brief, where looking elsewhere
    /// and coming back later is what just looking does.
    pub confirm_max_away_s: f64,
    /// Boxes are grown by this many pixels for the hit test (tracker accuracy
    /// of 0.5–0.6° is ≈ 8 px on Pupil Core's world camera).
    pub hit_tolerance_px: f64,
    /// The cutout grows the pictogram box by `scale` × its width (height) on
    /// each side (the paper: 2).
    pub cutout_scale: f64,
    /// Secondary object without a pictogram: a square cutout of this share
    /// of the image height around the fixation.
    pub secondary_cutout_share: f64,
    /// The cutout is taken once this share of the dwell is done, and the
    /// selection carries it. Below 1 it is also sent at once
    /// (`Output::CutoutAhead`), so the matcher describes it while the dwell
    /// runs on, not after (its features were the largest part of the
    /// matcher's time); 1: taken when the dwell completes, nothing ahead.
    pub cutout_at: f64,
    /// A fixation pairs with the detection frame nearest its end, if within this, seconds.
    pub max_pair_gap_s: f64,
    /// A fixation whose end is older than this (host clock) never selects.
    pub max_fixation_age_s: f64,
    pub min_confidence: f64,
    /// World frames (image + detections) kept for pairing.
    pub frame_buffer: usize,
    /// Waiting longer than this for the matcher or the robot abandons the
    /// selection: its goal is cancelled and carries this as its deadline.
    pub answer_timeout_s: f64,
    /// A task the robot has not reported done this long after it started is
    /// cancelled and the user told: a silent robot never locks the interface.
    pub busy_timeout_s: f64,
    /// The stop path (world frames, the pictogram detector's answers) is
    /// lost after this long without them: a running goal is cancelled and
    /// its heartbeat stops.
    pub stop_path_timeout_s: f64,
    /// The object detector is told lost after this long without an answer
    /// while its camera sends. Longer than the stop path's: it is not on
    /// it, it runs on demand (a few frames a second between dwells) and
    /// niced, so a loaded machine stretches its gaps past a second — and a
    /// decision never takes stale boxes anyway (the matcher refuses them).
    pub object_detector_timeout_s: f64,
    /// Eyes shut this long (gaze below `min_confidence`) cancel whatever
    /// runs; 0: off. Needs the Pupil source's `gaze` output wired in.
    pub eyes_closed_stop_s: f64,
    /// The arm's states saying it runs no goal, or another, this long while
    /// the task runs: the arm forgot it (restarted, however quickly): the
    /// task is cancelled and the user told. Longer than the arm's final
    /// status takes to come round through the localizer.
    pub arm_lost_goal_s: f64,
    /// First selection id (the operator derives it from the host clock, so
    /// ids stay unique across restarts and swaps).
    pub first_selection_id: u64,
}

impl Default for CursorConfig {
    fn default() -> Self {
        Self {
            selection_rule: SelectionRule::Dwell,
            dwell_s: 1.0,
            confirm_dwell_s: 0.5,
            confirm_window_s: 3.0,
            confirm_away_s: 0.25,
            confirm_max_away_s: 1.0,
            hit_tolerance_px: 8.0,
            cutout_scale: 2.0,
            secondary_cutout_share: 0.3,
            cutout_at: 0.5,
            max_pair_gap_s: 0.12,
            max_fixation_age_s: 1.0,
            min_confidence: 0.6,
            frame_buffer: 90,
            answer_timeout_s: 15.0,
            busy_timeout_s: 120.0,
            stop_path_timeout_s: 1.0,
            object_detector_timeout_s: 3.0,
            eyes_closed_stop_s: 1.5,
            arm_lost_goal_s: 2.0,
            first_selection_id: 1,
        }
    }
}

impl CursorConfig {
    /// The rules between settings a cursor needs to run by; the first
    /// broken one names its setting.
    pub fn validate(&self) -> Result<(), crate::settings::SettingError> {
        let rules = [
            ("GAZE_DWELL_S", self.dwell_s, self.dwell_s > 0.0, "a positive time"),
            ("GAZE_CUTOUT_SCALE", self.cutout_scale, self.cutout_scale >= 0.0, "not negative"),
            ("GAZE_HIT_TOLERANCE_PX", self.hit_tolerance_px, self.hit_tolerance_px >= 0.0, "not negative"),
            ("GAZE_FRAME_BUFFER", self.frame_buffer as f64, self.frame_buffer > 0, "at least 1"),
            ("GAZE_CUTOUT_AT", self.cutout_at, self.cutout_at > 0.0 && self.cutout_at <= 1.0, "a share of the dwell in (0, 1]"),
            ("GAZE_CONFIRM_DWELL_S", self.confirm_dwell_s, self.confirm_dwell_s > 0.0, "a positive time"),
            ("GAZE_CONFIRM_WINDOW_S", self.confirm_window_s, self.confirm_window_s > self.confirm_dwell_s, "longer than GAZE_CONFIRM_DWELL_S"),
            ("GAZE_CONFIRM_AWAY_S", self.confirm_away_s, self.confirm_away_s > 0.0, "a positive time"),
            ("GAZE_CONFIRM_MAX_AWAY_S", self.confirm_max_away_s, self.confirm_max_away_s > self.confirm_away_s, "longer than GAZE_CONFIRM_AWAY_S"),
            ("GAZE_ANSWER_TIMEOUT_S", self.answer_timeout_s, self.answer_timeout_s > 0.0, "a positive time"),
            ("GAZE_BUSY_TIMEOUT_S", self.busy_timeout_s, self.busy_timeout_s > 0.0, "a positive time"),
            ("GAZE_STOP_PATH_TIMEOUT_S", self.stop_path_timeout_s, self.stop_path_timeout_s > 0.0, "a positive time"),
            ("GAZE_OBJECT_DETECTOR_TIMEOUT_S", self.object_detector_timeout_s, self.object_detector_timeout_s > 0.0, "a positive time"),
            ("GAZE_EYES_CLOSED_STOP_S", self.eyes_closed_stop_s, self.eyes_closed_stop_s >= 0.0, "0 (off) or a positive time"),
            ("GAZE_ARM_LOST_GOAL_S", self.arm_lost_goal_s, self.arm_lost_goal_s > 0.0, "a positive time"),
        ];
        crate::settings::check_rules(rules)
    }

    /// The configuration from `GAZE_*` settings (a dataflow's `env:`), any
    /// missing one at its default; a malformed one is an error naming it.
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, crate::settings::SettingError> {
        Self::read(&crate::settings::Settings::new(get))
    }

    /// The configuration from `s`, each setting declared where it is read.
    pub fn read(s: &crate::settings::Settings) -> Result<Self, crate::settings::SettingError> {
        let d = Self::default();
        let names = SelectionRule::ALL.map(|r| r.as_str());
        let rule = s.choice("GAZE_SELECTION_RULE", d.selection_rule.as_str(), &names, "`dwell` (the paper's) or `look-again`: confirm by a brief look away and back")?;
        let cfg = Self {
            selection_rule: SelectionRule::parse(rule).expect("one of ALL"),
            dwell_s: s.number("GAZE_DWELL_S", d.dwell_s, "dwell on a card that selects it")?,
            confirm_dwell_s: s.number("GAZE_CONFIRM_DWELL_S", d.confirm_dwell_s, "`look-again`: the look back's dwell")?,
            confirm_window_s: s.number("GAZE_CONFIRM_WINDOW_S", d.confirm_window_s, "`look-again`: the look back completes within this of the first dwell")?,
            confirm_away_s: s.number("GAZE_CONFIRM_AWAY_S", d.confirm_away_s, "`look-again`: confident gaze this long off the card is a look away")?,
            confirm_max_away_s: s.number("GAZE_CONFIRM_MAX_AWAY_S", d.confirm_max_away_s, "`look-again`: the look back begins within this of leaving the card")?,
            hit_tolerance_px: s.number("GAZE_HIT_TOLERANCE_PX", d.hit_tolerance_px, "boxes grown by this for the hit test (the tracker's accuracy)")?,
            cutout_scale: s.number("GAZE_CUTOUT_SCALE", d.cutout_scale, "the cutout grows the pictogram's box by this × its size on each side")?,
            secondary_cutout_share: s.number("GAZE_SECONDARY_CUTOUT_SHARE", d.secondary_cutout_share, "a second object without a card: a square cutout of this share of the image height")?,
            cutout_at: s.number("GAZE_CUTOUT_AT", d.cutout_at, "the cutout taken (and sent ahead) once this share of the dwell is done")?,
            max_pair_gap_s: s.number("GAZE_MAX_PAIR_GAP_S", d.max_pair_gap_s, "a fixation pairs with the detection frame nearest its end within this")?,
            max_fixation_age_s: s.number("GAZE_MAX_FIXATION_AGE_S", d.max_fixation_age_s, "a fixation that ended longer ago never selects")?,
            min_confidence: s.number("GAZE_MIN_CONFIDENCE", d.min_confidence, "gaze and fixations below this confidence are not looks")?,
            frame_buffer: s.integer("GAZE_FRAME_BUFFER", d.frame_buffer, "world frames (image and boxes) kept for pairing")?,
            answer_timeout_s: s.number("GAZE_ANSWER_TIMEOUT_S", d.answer_timeout_s, "a selection unanswered this long is over (and each goal's deadline)")?,
            busy_timeout_s: s.number("GAZE_BUSY_TIMEOUT_S", d.busy_timeout_s, "a task not reported done this long after it started is cancelled")?,
            stop_path_timeout_s: s.number("GAZE_STOP_PATH_TIMEOUT_S", d.stop_path_timeout_s, "the stop path silent this long: cancel, cue, no heartbeat")?,
            object_detector_timeout_s: s.number("GAZE_OBJECT_DETECTOR_TIMEOUT_S", d.object_detector_timeout_s, "the object detector silent this long (its camera sending): a fault cue")?,
            eyes_closed_stop_s: s.number("GAZE_EYES_CLOSED_STOP_S", d.eyes_closed_stop_s, "eyes shut this long stop the arm (0: off)")?,
            arm_lost_goal_s: s.number("GAZE_ARM_LOST_GOAL_S", d.arm_lost_goal_s, "the arm naming no goal this long while one runs: task over")?,
            first_selection_id: d.first_selection_id,
        };
        Ok(cfg)
    }
}
