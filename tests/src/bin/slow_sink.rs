//! Test peer: a deliberately slow consumer. Takes every input through
//! `eyerac_node::next_input` (the loop all nodes use), sleeping
//! `SINK_DELAY_MS` on each, and prints how many it got per input id — so a
//! test can see that inputs still queued when the sources end are handed
//! over, not dropped.

use std::collections::BTreeMap;
use std::time::Duration;

use dora_node_api::DoraNode;
use eyerac::telemetry::Counters;
use eyerac_node::next_input;

fn main() -> eyre::Result<()> {
    let delay: u64 = std::env::var("SINK_DELAY_MS").unwrap_or_else(|_| "0".into()).parse()?;
    let (_node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("slow-sink");
    let mut counts: BTreeMap<String, u64> = BTreeMap::new();
    while let Some((id, _)) = next_input(&mut events, &mut counters) {
        *counts.entry(id).or_default() += 1;
        std::thread::sleep(Duration::from_millis(delay));
    }
    println!("SLOW_SINK_COUNTS {}", serde_json::to_string(&counts)?);
    Ok(())
}
