//! A peer that sends mutated messages through a running dataflow
//! (eyerac_evaluation::fuzz): on each tick, one message on each output
//! FUZZ_OUTPUTS names (`output:Kind,…`, Kind a schema type), every tenth
//! of them valid, until FUZZ_MESSAGES (default 300) went out on each. The
//! consumers must neither crash nor act on what does not decode; each
//! counts what it dropped. Prints its summary (sent per output) at the end.

use dora_node_api::dora_core::config::DataId;
use dora_node_api::{DoraNode, Event, MetadataParameters};
use eyerac::telemetry::Counters;
use eyerac_evaluation::fuzz::{mutated, rng, samples};

fn main() -> eyre::Result<()> {
    let spec = std::env::var("FUZZ_OUTPUTS").map_err(|_| eyre::eyre!("FUZZ_OUTPUTS: output:Kind,… to send"))?;
    let per_output: usize = std::env::var("FUZZ_MESSAGES").ok().map(|s| s.parse()).transpose()?.unwrap_or(300);
    let seed: u64 = std::env::var("FUZZ_SEED").ok().map(|s| s.parse()).transpose()?.unwrap_or(0xF0_23);
    let samples = samples();
    let mut outputs = Vec::new();
    for pair in spec.split(',').filter(|p| !p.trim().is_empty()) {
        let (output, kind) = pair.trim().split_once(':').ok_or_else(|| eyre::eyre!("FUZZ_OUTPUTS: {pair:?} is not output:Kind"))?;
        let valid = samples.iter().find(|(k, _)| *k == kind).ok_or_else(|| eyre::eyre!("FUZZ_OUTPUTS: no sample of {kind}"))?.1.clone();
        outputs.push((output.to_string(), valid));
    }
    let (mut node, mut events) = DoraNode::init_from_env()?;
    let mut counters = Counters::new("fuzz-peer");
    let mut rng = rng(seed);
    let mut k = 0usize;
    while let Some(event) = events.recv() {
        let Event::Input { id, .. } = event else { continue };
        counters.received(id.as_str());
        if id.as_str() != "tick" || k >= per_output {
            continue;
        }
        for (output, valid) in &outputs {
            // Every tenth valid: consumers must go on taking good messages.
            let a = if k % 10 == 9 { valid.clone() } else { mutated(valid, k, &mut rng) };
            node.send_output(DataId::from(output.clone()), MetadataParameters::default(), a)?;
            counters.sent(output);
        }
        k += 1;
        if k == per_output {
            println!("FUZZ_PEER_DONE {k}");
        }
    }
    eprintln!("{}", counters.summary_line());
    Ok(())
}
