//! The one shape of a dataflow component: named inputs in; messages on
//! named outputs, log lines, counted drops and events out. A production
//! library implements [`Component`] (or [`Source`], where it runs on its own
//! clock) over its pure logic; `eyerac_node::run` / `run_source` are the
//! dora node around any of them and `eyerac_operator::Operator` the dora
//! operator, so a node's `main.rs` or an operator's `lib.rs` only reads its
//! settings, builds the component and runs it (docs/adding-a-task.md).

use arrow_array::{Array, ArrayRef};

use crate::schema::Message;
use crate::telemetry::Counters;

/// An input the component could not use, or one it set aside: counted
/// under `kind` in the node's telemetry, logged with `why`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{why}")]
pub struct Dropped {
    pub kind: &'static str,
    pub why: String,
}

/// Why a component could not finish its work when the dataflow stopped
/// (a recording not written): its own error, boxed.
pub type FinishError = Box<dyn std::error::Error + Send + Sync>;

/// Why a component cannot start: a setting, or the catalog it names.
#[derive(Debug, thiserror::Error)]
pub enum StartError {
    #[error(transparent)]
    Setting(#[from] crate::settings::SettingError),
    #[error(transparent)]
    Catalog(#[from] crate::catalog::CatalogError),
}

/// The drops a library makes inside itself (a stale fixation, a
/// duplicate result): counted by kind for good, and each kept with its own
/// reason until its component takes it into a [`Reaction`] — one way for
/// every component. Kept drops are bounded: a library run without a
/// component (the in-process evaluation) never takes them.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Drops {
    totals: std::collections::BTreeMap<&'static str, u64>,
    new: Vec<Dropped>,
}

const DROPS_KEPT: usize = 1024;

impl Drops {
    pub fn record(&mut self, kind: &'static str, why: impl Into<String>) {
        *self.totals.entry(kind).or_default() += 1;
        if self.new.len() < DROPS_KEPT {
            self.new.push(Dropped { kind, why: why.into() });
        }
    }

    /// How many of `kind` so far.
    pub fn get(&self, kind: &str) -> Option<&u64> {
        self.totals.get(kind)
    }

    pub fn is_empty(&self) -> bool {
        self.totals.is_empty()
    }

    /// The last drop's reason, if one is still kept.
    pub fn last(&self) -> Option<&Dropped> {
        self.new.last()
    }

    /// The drops since the last take, each with its reason, into `r`.
    pub fn take_into(&mut self, r: &mut Reaction) {
        r.dropped.append(&mut self.new);
    }
}

impl std::ops::Index<&str> for Drops {
    type Output = u64;
    fn index(&self, kind: &str) -> &u64 {
        &self.totals[kind]
    }
}

impl Dropped {
    /// A malformed message on `input` (the schema's or the component's own
    /// validation said why).
    pub fn bad_input(input: &str, why: impl std::fmt::Display) -> Self {
        Self { kind: "bad-input", why: format!("{input}: {why}") }
    }
}

/// What one input made the component do.
#[derive(Debug, Default)]
pub struct Reaction {
    /// Messages, each on its output id, in the order they go out.
    pub sent: Vec<(&'static str, ArrayRef)>,
    /// Lines for the node's log (`<name>: ` is put in front).
    pub log: Vec<String>,
    /// What it set aside on its own (a stale frame, a duplicate result).
    pub dropped: Vec<Dropped>,
    /// Named occurrences counted in the telemetry (a goal planned, one
    /// refused), each with how many.
    pub events: Vec<(String, u64)>,
}

impl Reaction {
    pub fn send<M: Message>(&mut self, output: &'static str, msg: &M) {
        self.sent.push((output, msg.to_arrow()));
    }

    pub fn event(&mut self, name: impl Into<String>) {
        self.events.push((name.into(), 1));
    }
}

/// What a node or an operator does with one input's outcome, whichever
/// runtime carries it: a drop counted; else each message handed to `send`
/// and counted (the first failing send ends it), the log lines printed under
/// `name`, the drops and events counted; the telemetry's progress line
/// printed when one is due.
pub fn deliver<E>(name: &str, counters: &mut Counters, outcome: Result<Reaction, Dropped>, send: impl FnMut(&'static str, ArrayRef) -> Result<(), E>) -> Result<(), E> {
    let delivered = match outcome {
        Err(d) => {
            counters.dropped(d.kind, &d.why);
            Ok(())
        }
        Ok(r) => deliver_reaction(name, counters, r, send),
    };
    if let Some(line) = counters.progress() {
        eprintln!("{line}");
    }
    delivered
}

fn deliver_reaction<E>(name: &str, counters: &mut Counters, r: Reaction, mut send: impl FnMut(&'static str, ArrayRef) -> Result<(), E>) -> Result<(), E> {
    for line in &r.log {
        eprintln!("{name}: {line}");
    }
    for (output, data) in r.sent {
        send(output, data)?;
        counters.sent(output);
    }
    for d in &r.dropped {
        counters.dropped(d.kind, &d.why);
    }
    for (e, n) in r.events {
        counters.add_event(&e, n);
    }
    Ok(())
}

/// A component that runs on its own clock rather than on inputs (the
/// Pupil connection, a camera): each poll hands over what came, waiting up
/// to `wait` for it. `eyerac_node::run_source` is its dora node.
pub trait Source {
    fn name(&self) -> &'static str;
    fn poll(&mut self, wait: std::time::Duration) -> Reaction;
    /// Whether it has nothing more to give (a replay at its end): its
    /// node then ends as if stopped.
    fn is_done(&self) -> bool {
        false
    }
    /// When the dataflow stops, as [`Component::finish`].
    fn finish(&mut self) -> Result<Reaction, FinishError> {
        Ok(Reaction::default())
    }
}

pub trait Component {
    /// Its name: the log lines' prefix and the telemetry's node.
    fn name(&self) -> &'static str;
    /// Input `input` with `data`, arrived at host time `now` (seconds).
    fn on_input(&mut self, input: &str, data: &dyn Array, now: f64) -> Result<Reaction, Dropped>;
    /// When the dataflow stops, before the summary line: its last log lines
    /// and counts (messages sent here may find no one to take them), or
    /// why it could not finish its work (a recording not written): the
    /// node then fails.
    fn finish(&mut self) -> Result<Reaction, FinishError> {
        Ok(Reaction::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drops_are_counted_for_good_and_each_taken_once_with_its_own_reason() {
        let mut d = Drops::default();
        assert!(d.is_empty());
        d.record("stale-fixation", "fixation 3: 1.2 s old");
        d.record("stale-fixation", "fixation 4: 1.5 s old");
        d.record("foreign-goal", "goal 9");
        let mut r = Reaction::default();
        d.take_into(&mut r);
        let whys: Vec<&str> = r.dropped.iter().map(|x| x.why.as_str()).collect();
        assert_eq!(whys, ["fixation 3: 1.2 s old", "fixation 4: 1.5 s old", "goal 9"]);
        assert_eq!((d["stale-fixation"], d.get("foreign-goal"), d.get("bad-input")), (2, Some(&1), None));
        let mut again = Reaction::default();
        d.take_into(&mut again);
        assert!(again.dropped.is_empty(), "taken once");
        // Never taken (a library run alone): counted, the kept ones bounded.
        for i in 0..5000 {
            d.record("stale-fixation", format!("{i}"));
        }
        assert_eq!(d["stale-fixation"], 5002);
        d.take_into(&mut again);
        assert_eq!(again.dropped.len(), DROPS_KEPT);
    }
}
