//! Stream statistics for the monitor node: per input, how many messages,
//! at what rate, how old on arrival (host clock), and how many were invalid.

use std::collections::BTreeMap;

use arrow_array::{Array, Float64Array, StructArray};

use crate::schema::{DepthImage, Image, Message};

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

fn percentile(sorted: &[f64], p: f64) -> Option<f64> {
    if sorted.is_empty() {
        return None;
    }
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    Some(sorted[i])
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
        assert!((r["fixation"]["age_ms_p99"].as_f64().unwrap() - 30.0).abs() < 1e-6);
        assert_eq!(r["world"]["invalid"], 1);
        assert!(r["world"]["last_error"].as_str().unwrap().contains("bytes"));
        // The window holds what came since the first message, then starts again.
        let w = m.window(100.050);
        assert_eq!(w["streams"]["fixation"]["count"], 2);
        assert!((w["streams"]["fixation"]["age_ms_p99"].as_f64().unwrap() - 30.0).abs() < 1e-6);
        m.observe("fixation", f.to_arrow().as_ref(), 100.150);
        let w = m.window(101.050);
        assert_eq!((w["streams"]["fixation"]["count"].as_u64(), w["streams"]["world"]["count"].as_u64()), (Some(1), Some(0)));
        assert!((w["streams"]["fixation"]["rate_hz"].as_f64().unwrap() - 1.0).abs() < 1e-9);
        assert!((w["streams"]["fixation"]["age_ms_p50"].as_f64().unwrap() - 150.0).abs() < 1e-6);
        assert!(w["streams"]["world"]["age_ms_p50"].is_null());
        // The run's report is unchanged by windows.
        assert_eq!(m.report()["fixation"]["count"], 3);
    }
}
