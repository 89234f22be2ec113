//! The part of a dora node that is the same in every EyeRAC node: wait
//! for the next input (counted in the node's telemetry; end with the stream),
//! and send a schema message on an output (counted). The library crate
//! `eyerac` stays free of dora; this one is the thin layer between.

pub mod args;

use dora_node_api::arrow_v59::array::ArrayRef;
use dora_node_api::dora_core::config::DataId;
use std::time::Duration;

use dora_node_api::{DoraNode, Event, EventStream, MetadataParameters, TryRecvError};
use eyerac::schema::Message;
use eyerac::telemetry::Counters;
use eyre::Context;

/// The next input (`id`, data), counted as received, with its queue's state
/// (events waiting behind it, dora's overflow drops); None when the stream
/// ends (after `Stop`, once the inputs queued before it are handed over).
/// Other events (input closed, reload, …) are passed over.
pub fn next_input(events: &mut EventStream, counters: &mut Counters) -> Option<(String, ArrayRef)> {
    while let Some(event) = events.recv() {
        match event {
            Event::Input { id, data, .. } => {
                counters.received(id.as_str());
                counters.taken(id.as_str(), !events.is_empty());
                for (input, n) in events.drain_drop_counts() {
                    counters.queue_dropped(input.as_str(), n);
                }
                return Some((id.to_string(), data.as_array().clone()));
            }
            // dora delivers Stop ahead of inputs still queued (the end of
            // a source's stream jumps the queue) and then hands those over
            // before the stream ends: keep taking them, or the last
            // messages of every stream are lost under load.
            _ => continue,
        }
    }
    None
}

/// For nodes without inputs that run on their own clock (sources): waits
/// up to `wait` (zero: only looks) and says whether the dataflow asked to
/// stop or the event stream has closed. Other events are passed over.
pub fn stop_requested(events: &mut EventStream, wait: Duration) -> bool {
    if !wait.is_zero() && matches!(events.recv_timeout(wait), Some(Event::Stop(_))) {
        return true;
    }
    matches!(events.try_recv(), Ok(Event::Stop(_)) | Err(TryRecvError::Closed))
}

/// Sends `msg` on `output`, counted as sent.
pub fn send<M: Message>(node: &mut DoraNode, counters: &mut Counters, output: &str, msg: &M) -> eyre::Result<()> {
    node.send_output(DataId::from(output.to_string()), MetadataParameters::default(), msg.to_arrow()).wrap_err_with(|| format!("send {output}"))?;
    counters.sent(output);
    Ok(())
}

/// A component's side of its node: its messages to dora, its telemetry
/// (under the node's dataflow id: `arm` for any arm), its log lines (under
/// the component's name).
struct Outlet {
    node: DoraNode,
    counters: Counters,
    name: &'static str,
}

impl Outlet {
    fn new(node: DoraNode, name: &'static str) -> Self {
        let counters = Counters::new(node.id().as_ref());
        Self { node, counters, name }
    }

    fn deliver(&mut self, outcome: Result<eyerac::component::Reaction, eyerac::component::Dropped>) -> eyre::Result<()> {
        let node = &mut self.node;
        eyerac::component::deliver(self.name, &mut self.counters, outcome, |output, data| {
            node.send_output(DataId::from(output.to_string()), MetadataParameters::default(), data).wrap_err_with(|| format!("send {output}"))
        })
    }

    /// The component's last word, then the summary line.
    fn end(mut self, last: Result<eyerac::component::Reaction, eyerac::component::FinishError>) -> eyre::Result<()> {
        let last = last.map_err(|e| eyre::eyre!("{}: {e}", self.name))?;
        self.deliver(Ok(last))?;
        println!("{}", self.counters.summary_line());
        Ok(())
    }
}

/// Runs `source` as this process's dora node until the dataflow stops or
/// it is done: polled (waiting up to `wait` each time), its messages sent,
/// its log lines printed under its name, its drops and events counted; the
/// summary line printed at the end.
pub fn run_source<S: eyerac::component::Source>(mut source: S, wait: Duration) -> eyre::Result<()> {
    let (node, mut events) = DoraNode::init_from_env()?;
    let mut out = Outlet::new(node, source.name());
    while !source.is_done() && !stop_requested(&mut events, Duration::ZERO) {
        out.deliver(Ok(source.poll(wait)))?;
    }
    out.end(source.finish())
}

/// Runs `component` as this process's dora node until the dataflow stops:
/// each input handed to it with the host time, its messages sent, its log
/// lines printed under its name, its drops and a bad input counted; the
/// summary line printed at the end.
pub fn run<C: eyerac::component::Component>(mut component: C) -> eyre::Result<()> {
    let (node, mut events) = DoraNode::init_from_env()?;
    let mut out = Outlet::new(node, component.name());
    while let Some((id, array)) = next_input(&mut events, &mut out.counters) {
        let outcome = component.on_input(&id, array.as_ref(), eyerac::clock::host_now());
        out.deliver(outcome)?;
    }
    out.end(component.finish())
}
