//! Stream statistics for the monitor node: per input, how many messages,
//! at what rate, how old on arrival (host clock), and how many were invalid;
//! and [`Looks`]: what became of each selection, told in a few lines.

use std::collections::BTreeMap;

pub mod component;

pub use component::{MonitorComponent, ReportPaths};

use arrow_array::{Array, Float64Array, StructArray};

use crate::schema::{ArmState, DepthImage, GoalState, GoalStatus, Image, MatchResult, Message, ObjectRole, Selection, TaskGoal, selection_of_goal};

#[derive(Debug, Default, Clone)]
pub struct StreamStats {
    pub count: u64,
    pub invalid: u64,
    pub first_arrival: Option<f64>,
    pub last_arrival: Option<f64>,
    /// Arrival − `host_timestamp`, milliseconds.
    ages_ms: Vec<f64>,
    pub last_error: Option<String>,
    /// Since the last [`Monitor::window`]: messages and ages.
    window_count: u64,
    window_ages_ms: Vec<f64>,
}

/// The host timestamp a message carries, top level or in its `frame`.
pub fn host_timestamp(array: &dyn Array) -> Option<f64> {
    let s = array.as_any().downcast_ref::<StructArray>()?;
    let direct = s.column_by_name("host_timestamp");
    let nested = || s.column_by_name("frame")?.as_any().downcast_ref::<StructArray>()?.column_by_name("host_timestamp").cloned();
    let col = direct.cloned().or_else(nested)?;
    let f = col.as_any().downcast_ref::<Float64Array>()?;
    (f.len() == 1 && !f.is_null(0) && f.value(0).is_finite()).then(|| f.value(0))
}

/// Which image type a message is, by its fields (the monitor is wired to
/// any stream).
enum ImageKind {
    Color,
    Depth,
}

fn image_kind(array: &dyn Array) -> Option<ImageKind> {
    let s = array.as_any().downcast_ref::<StructArray>()?;
    if !["width", "height", "encoding", "data"].iter().all(|n| s.column_by_name(n).is_some()) {
        return None;
    }
    Some(if s.column_by_name("depth_scale").is_some() { ImageKind::Depth } else { ImageKind::Color })
}

fn percentile(v: &[f64], q: f64) -> Option<f64> {
    (!v.is_empty()).then(|| crate::stats::percentile(v, q))
}

#[derive(Debug, Default)]
pub struct Monitor {
    pub streams: BTreeMap<String, StreamStats>,
    window_start: Option<f64>,
}

impl Monitor {
    pub fn observe(&mut self, input: &str, array: &dyn Array, arrival: f64) {
        let st = self.streams.entry(input.to_string()).or_default();
        st.count += 1;
        st.first_arrival.get_or_insert(arrival);
        st.last_arrival = Some(arrival);
        st.window_count += 1;
        self.window_start.get_or_insert(arrival);
        if let Some(t) = host_timestamp(array) {
            let age = (arrival - t) * 1000.0;
            // Bounded: enough for percentiles over a long run.
            if st.ages_ms.len() < 1_000_000 {
                st.ages_ms.push(age);
            }
            st.window_ages_ms.push(age);
        }
        let check = match image_kind(array) {
            Some(ImageKind::Color) => Image::from_arrow(array).and_then(|img| img.validate()),
            Some(ImageKind::Depth) => DepthImage::from_arrow(array).and_then(|img| img.validate()),
            None => Ok(()),
        };
        if let Err(e) = check {
            st.invalid += 1;
            st.last_error = Some(e.to_string());
        }
    }

    /// Per stream, since the last call (or the first message): count, rate,
    /// age p50 / p99 — a long run's time series, where an age that keeps
    /// growing is a queue building up. `at` is `now`, host clock.
    pub fn window(&mut self, now: f64) -> serde_json::Value {
        let span = now - self.window_start.unwrap_or(now);
        self.window_start = Some(now);
        let streams: serde_json::Map<String, serde_json::Value> = self
            .streams
            .iter_mut()
            .map(|(k, s)| {
                let mut ages = std::mem::take(&mut s.window_ages_ms);
                ages.sort_by(f64::total_cmp);
                let count = std::mem::take(&mut s.window_count);
                let rate = if span > 0.0 { count as f64 / span } else { 0.0 };
                (k.clone(), serde_json::json!({ "count": count, "rate_hz": rate, "age_ms_p50": percentile(&ages, 0.5), "age_ms_p99": percentile(&ages, 0.99) }))
            })
            .collect();
        serde_json::json!({ "at": now, "span_s": span, "streams": streams })
    }

    pub fn report(&self) -> serde_json::Value {
        let streams: serde_json::Map<String, serde_json::Value> = self
            .streams
            .iter()
            .map(|(k, s)| {
                let mut ages = s.ages_ms.clone();
                ages.sort_by(f64::total_cmp);
                let span = match (s.first_arrival, s.last_arrival) {
                    (Some(a), Some(b)) if b > a => b - a,
                    _ => 0.0,
                };
                let rate = if span > 0.0 { (s.count.saturating_sub(1)) as f64 / span } else { 0.0 };
                (
                    k.clone(),
                    serde_json::json!({
                        "count": s.count,
                        "invalid": s.invalid,
                        "rate_hz": rate,
                        "age_ms_p50": percentile(&ages, 0.5),
                        "age_ms_p99": percentile(&ages, 0.99),
                        "age_ms_max": ages.last(),
                        "last_error": s.last_error,
                    }),
                )
            })
            .collect();
        serde_json::Value::Object(streams)
    }
}

/// What became of one selection.
#[derive(Debug, Default, Clone)]
struct Look {
    task: String,
    /// Host clock of the selection.
    at: f64,
    /// The primary object's match: its class, or why none.
    matched: Option<Result<String, String>>,
    /// The goal's target in the base frame, metres.
    target: Option<[f64; 3]>,
    /// The arm's last report: its state and message.
    status: Option<(GoalState, String)>,
    /// Where the hand ended (the arm's first state after it reported the
    /// goal done), base frame, metres.
    hand: Option<[f64; 3]>,
}

/// Each selection's way through the chain (selection → match → goal → the
/// arm's report), from the decision streams wired to the monitor, told as
/// a readable summary: what a person who ran the demo wants to know.
#[derive(Debug, Default)]
pub struct Looks {
    looks: BTreeMap<u64, Look>,
    first_at: Option<f64>,
    /// A look whose goal the arm reported done: its hand is in the next
    /// arm state.
    hand_of: Option<u64>,
}

impl Looks {
    /// A message on `input`, by the name the dataflows give it
    /// (`selection`, `match_result`, `goal`, `goal_status`, `arm_state`);
    /// others are not decisions. Undecodable ones are left to the stream counts.
    pub fn observe(&mut self, input: &str, array: &dyn Array, arrival: f64) {
        match input {
            "selection" => {
                if let Ok(sel) = Selection::from_arrow(array) {
                    self.first_at.get_or_insert(arrival);
                    self.looks.insert(sel.selection_id, Look { task: sel.task, at: arrival, ..Look::default() });
                }
            }
            "match_result" => {
                if let Ok(m) = MatchResult::from_arrow(array)
                    && m.role == ObjectRole::Primary
                    && let Some(l) = self.looks.get_mut(&m.selection_id)
                {
                    l.matched = Some(m.object.map(|(b, _)| b.label));
                }
            }
            "goal" => {
                if let Ok(g) = TaskGoal::from_arrow(array)
                    && let Some(l) = self.looks.get_mut(&g.selection_id)
                {
                    let p = &g.target.position;
                    l.target = Some([p.x, p.y, p.z]);
                }
            }
            "goal_status" => {
                if let Ok(st) = GoalStatus::from_arrow(array)
                    && let Some(l) = selection_of_goal(&st.goal_id).and_then(|id| self.looks.get_mut(&id))
                {
                    if st.status == GoalState::Succeeded {
                        self.hand_of = selection_of_goal(&st.goal_id);
                    }
                    l.status = Some((st.status, st.message));
                }
            }
            "arm_state" => {
                if let Ok(a) = ArmState::from_arrow(array)
                    && let Some(l) = self.hand_of.take().and_then(|id| self.looks.get_mut(&id))
                {
                    let p = &a.ee_pose.position;
                    l.hand = Some([p.x, p.y, p.z]);
                }
            }
            _ => {}
        }
    }

    /// One line per selection, then the totals.
    pub fn summary(&self) -> String {
        let start = self.first_at.unwrap_or(0.0);
        let mut out = String::new();
        let (mut sent, mut reached, mut stopped, mut refused, mut within_2cm) = (0, 0, 0, 0, 0);
        for (n, l) in self.looks.values().enumerate() {
            let fate = match (&l.matched, &l.target, &l.status) {
                (None, ..) => "no answer from the matcher".to_string(),
                (Some(Err(why)), ..) => {
                    refused += 1;
                    format!("not sent: {why}")
                }
                (Some(Ok(class)), None, Some((_, why))) => {
                    refused += 1;
                    format!("{class} found, no goal: {why}")
                }
                (Some(Ok(class)), None, None) => format!("{class} found, no goal when the run ended"),
                (Some(Ok(class)), Some([x, y, z]), status) => {
                    sent += 1;
                    let arm = match status {
                        Some((GoalState::Succeeded, _)) => {
                            reached += 1;
                            match l.hand {
                                Some(h) => {
                                    let error_m = ((h[0] - x).powi(2) + (h[1] - y).powi(2) + (h[2] - z).powi(2)).sqrt();
                                    within_2cm += usize::from(error_m <= 0.02);
                                    format!("done, hand at ({:.2}, {:.2}, {:.2}) m, {:.1} cm from the target", h[0], h[1], h[2], error_m * 100.0)
                                }
                                None => "done".to_string(),
                            }
                        }
                        Some((GoalState::Canceled, m)) => {
                            stopped += 1;
                            format!("stopped ({m})")
                        }
                        Some((state, m)) if state.is_terminal() => format!("{} ({m})", state.as_str()),
                        Some((state, _)) => format!("{} when the run ended", state.as_str()),
                        None => "no report from the arm".to_string(),
                    };
                    format!("{class} at ({x:.2}, {y:.2}, {z:.2}) m → {arm}")
                }
            };
            out += &format!("look {} at {:.1} s: {} → {fate}\n", n + 1, l.at - start, l.task);
        }
        let hands = if self.looks.values().any(|l| l.hand.is_some()) { format!(", {within_2cm} with the hand within 2 cm") } else { String::new() };
        out += &format!("{} looks selected a task: {sent} sent to the arm ({reached} done{hands}, {stopped} stopped), {refused} not sent\n", self.looks.len());
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schema::{Fixation, FrameRef};
    use arrow_buffer::Buffer;

    #[test]
    fn counts_ages_and_invalid_images() {
        let mut m = Monitor::default();
        let f = Fixation { host_timestamp: 100.0, ..Default::default() };
        m.observe("fixation", f.to_arrow().as_ref(), 100.010);
        m.observe("fixation", f.to_arrow().as_ref(), 100.030);
        let good = Image { width: 2, height: 1, encoding: "mono8".into(), data: Buffer::from_vec(vec![1u8, 2]), frame: FrameRef { host_timestamp: 50.0, ..Default::default() } };
        let bad = Image { data: Buffer::from_vec(vec![1u8]), ..good.clone() };
        m.observe("world", good.to_arrow().as_ref(), 50.002);
        m.observe("world", bad.to_arrow().as_ref(), 50.004);
        let r = m.report();
        assert_eq!(r["fixation"]["count"], 2);
        assert!((r["fixation"]["rate_hz"].as_f64().unwrap() - 50.0).abs() < 1e-6);
        assert!((r["fixation"]["age_ms_p99"].as_f64().unwrap() - 29.8).abs() < 1e-6);
        assert_eq!(r["world"]["invalid"], 1);
        assert!(r["world"]["last_error"].as_str().unwrap().contains("bytes"));
        // The window holds what came since the first message, then starts again.
        let w = m.window(100.050);
        assert_eq!(w["streams"]["fixation"]["count"], 2);
        assert!((w["streams"]["fixation"]["age_ms_p99"].as_f64().unwrap() - 29.8).abs() < 1e-6);
        m.observe("fixation", f.to_arrow().as_ref(), 100.150);
        let w = m.window(101.050);
        assert_eq!((w["streams"]["fixation"]["count"].as_u64(), w["streams"]["world"]["count"].as_u64()), (Some(1), Some(0)));
        assert!((w["streams"]["fixation"]["rate_hz"].as_f64().unwrap() - 1.0).abs() < 1e-9);
        assert!((w["streams"]["fixation"]["age_ms_p50"].as_f64().unwrap() - 150.0).abs() < 1e-6);
        assert!(w["streams"]["world"]["age_ms_p50"].is_null());
        // The run's report is unchanged by windows.
        assert_eq!(m.report()["fixation"]["count"], 3);
    }

    #[test]
    fn each_look_is_told_from_selection_to_the_arms_report() {
        use crate::schema::{BoundingBox, Pose, Vector3};
        let mut l = Looks::default();
        let sel = |id: u64, task: &str| Selection { selection_id: id, task: task.into(), ..Default::default() }.to_arrow();
        let matched = |id: u64, object: Result<(BoundingBox, u32), String>| MatchResult { selection_id: id, object, ..Default::default() }.to_arrow();
        let cup = BoundingBox { label: "cup".into(), ..Default::default() };
        l.observe("selection", sel(7, "drink").as_ref(), 10.0);
        l.observe("match_result", matched(7, Ok((cup.clone(), 1))).as_ref(), 10.1);
        let goal = TaskGoal { goal_id: "selection-7".into(), selection_id: 7, target: Pose { position: Vector3 { x: 0.5, y: 0.1, z: 0.05 }, ..Default::default() }, ..Default::default() };
        l.observe("goal", goal.to_arrow().as_ref(), 10.2);
        let status = |id: &str, s: GoalState, m: &str| GoalStatus { goal_id: id.into(), status: s, message: m.into(), timestamp: 0.0 }.to_arrow();
        l.observe("goal_status", status("selection-7", GoalState::Executing, "").as_ref(), 10.3);
        l.observe("goal_status", status("selection-7", GoalState::Succeeded, "").as_ref(), 14.0);
        let hand = ArmState { ee_pose: Pose { position: Vector3 { x: 0.5, y: 0.1, z: 0.058 }, ..Default::default() }, ..Default::default() };
        l.observe("arm_state", hand.to_arrow().as_ref(), 14.02);
        // Later states (the hand moved on) change nothing.
        l.observe("arm_state", ArmState::default().to_arrow().as_ref(), 14.04);
        l.observe("selection", sel(8, "eat").as_ref(), 16.0);
        l.observe("match_result", matched(8, Err("the card shows another pictogram".into())).as_ref(), 16.1);
        l.observe("selection", sel(9, "drink").as_ref(), 20.0);
        l.observe("match_result", matched(9, Ok((cup, 1))).as_ref(), 20.1);
        l.observe("goal", TaskGoal { goal_id: "selection-9".into(), selection_id: 9, ..Default::default() }.to_arrow().as_ref(), 20.2);
        l.observe("goal_status", status("selection-9", GoalState::Canceled, "cancelled: stop pictogram").as_ref(), 22.0);
        l.observe("selection", sel(11, "drink").as_ref(), 24.0);
        l.observe("match_result", matched(11, Ok((BoundingBox { label: "cup".into(), ..Default::default() }, 1))).as_ref(), 24.1);
        l.observe("goal_status", status("selection-11", GoalState::Aborted, "out of reach").as_ref(), 24.2);
        // A status of a goal it never saw selected, a stream that is no decision, garbage: nothing.
        l.observe("goal_status", status("*", GoalState::Canceled, "nothing running").as_ref(), 23.0);
        l.observe("fixation", sel(10, "x").as_ref(), 23.0);
        l.observe("selection", &Float64Array::from(vec![1.0]), 23.0);
        let text = l.summary();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 5, "{text}");
        assert_eq!(lines[0], "look 1 at 0.0 s: drink → cup at (0.50, 0.10, 0.05) m → done, hand at (0.50, 0.10, 0.06) m, 0.8 cm from the target");
        assert_eq!(lines[1], "look 2 at 6.0 s: eat → not sent: the card shows another pictogram");
        assert_eq!(lines[2], "look 3 at 10.0 s: drink → cup at (0.00, 0.00, 0.00) m → stopped (cancelled: stop pictogram)");
        assert_eq!(lines[3], "look 4 at 14.0 s: drink → cup found, no goal: out of reach");
        assert_eq!(lines[4], "4 looks selected a task: 2 sent to the arm (1 done, 1 with the hand within 2 cm, 1 stopped), 2 not sent");
    }
}
