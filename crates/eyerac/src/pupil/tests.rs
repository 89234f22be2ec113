use super::frames::{self, FrameFormat};
use super::*;

fn hex(s: &str) -> Vec<u8> {
    (0..s.len()).step_by(2).map(|i| u8::from_str_radix(&s[i..i + 2], 16).unwrap()).collect()
}

// Golden bytes from msgpack 1.2.4 with use_bin_type=True (docs/pupil-core.md).
const SET_FORMAT: &str = "82a77375626a656374bb6672616d655f7075626c697368696e672e7365745f666f726d6174a6666f726d6174a3626772";
const FRAME_HEADER: &str = "86a5746f706963ab6672616d652e776f726c64a57769647468cd0500a6686569676874cd02d0a5696e6465782aa974696d657374616d70cb40934a0000000000a6666f726d6174a3626772";
const FIXATION: &str = "89a5746f706963a96669786174696f6e73a86e6f726d5f706f7392cb3fe0000000000000cb3fd0000000000000aa64697370657273696f6ecb3ff3333333333333a66d6574686f64a732642067617a65a9626173655f646174619292ab67617a652e33642e30312ecb405900000000000092ab67617a652e33642e30312ecb4059004189374bc7a974696d657374616d70cb4059000000000000a86475726174696f6ecb4072c80000000000aa636f6e666964656e6365cb3fee666666666666a2696407";

fn golden_fixation() -> FixationDatum {
    FixationDatum {
        topic: "fixations".into(),
        norm_pos: [0.5, 0.25],
        dispersion: 1.2,
        method: "2d gaze".into(),
        base_data: vec![("gaze.3d.01.".into(), 100.0), ("gaze.3d.01.".into(), 100.004)],
        timestamp: 100.0,
        duration: 300.5,
        confidence: 0.95,
        id: 7,
        gaze_point_3d: None,
    }
}

#[test]
fn golden_vectors_encode_byte_exactly() {
    let n = Notification::new("frame_publishing.set_format").with("format", "bgr");
    assert_eq!(n.encode(), hex(SET_FORMAT));
    let h = FrameHeader { topic: "frame.world".into(), width: 1280, height: 720, index: 42, timestamp: 1234.5, format: "bgr".into() };
    assert_eq!(encode_named(&h), hex(FRAME_HEADER));
    assert_eq!(encode_named(&golden_fixation()), hex(FIXATION));
}

#[test]
fn golden_vectors_decode() {
    let msg = decode(&[b"fixations".to_vec(), hex(FIXATION)]).unwrap();
    assert_eq!(msg, BusMessage::Fixation(golden_fixation()));
    let msg = decode(&[b"frame.world".to_vec(), hex(FRAME_HEADER), vec![0; 4]]).unwrap();
    let BusMessage::Frame(h, blob) = msg else { panic!("{msg:?}") };
    assert_eq!((h.width, h.height, h.index, h.timestamp, h.format.as_str()), (1280, 720, 42, 1234.5, "bgr"));
    assert_eq!(blob.len(), 4);
    let msg = decode(&[b"notify.frame_publishing.set_format".to_vec(), hex(SET_FORMAT)]).unwrap();
    let BusMessage::Notification(n) = msg else { panic!() };
    assert_eq!(n.subject, "frame_publishing.set_format");
    assert_eq!(n.get("format").and_then(|v| v.as_str()), Some("bgr"));
}

#[test]
fn integers_for_floats_and_unknown_fields_are_accepted() {
    // A hand-written peer may send 0 for 0.0; Pupil adds fields freely.
    let v = rmpv::Value::Map(vec![
        ("topic".into(), "fixations".into()),
        ("norm_pos".into(), rmpv::Value::Array(vec![0.into(), 1.into()])),
        ("dispersion".into(), 1.into()),
        ("timestamp".into(), 100.into()),
        ("duration".into(), 300.into()),
        ("confidence".into(), 1.into()),
        ("id".into(), 3.into()),
        ("something_new".into(), "x".into()),
    ]);
    let mut buf = Vec::new();
    rmpv::encode::write_value(&mut buf, &v).unwrap();
    let BusMessage::Fixation(f) = decode(&[b"fixations".to_vec(), buf]).unwrap() else { panic!() };
    assert_eq!((f.norm_pos, f.duration, f.id), ([0.0, 1.0], 300.0, 3));
}

#[test]
fn off_image_norm_pos_passes_through() {
    let mut f = golden_fixation();
    f.norm_pos = [-100.0, 37.5];
    let BusMessage::Fixation(back) = decode(&[b"fixations".to_vec(), encode_named(&f)]).unwrap() else { panic!() };
    assert_eq!(back.norm_pos, [-100.0, 37.5]);
}

#[test]
fn malformed_messages_are_errors() {
    let kind = |frames: &[Vec<u8>]| decode(frames).unwrap_err().kind();
    assert_eq!(kind(&[]), "too-few-frames");
    assert_eq!(kind(&[b"fixations".to_vec()]), "too-few-frames");
    assert_eq!(kind(&[vec![0xff, 0xfe], vec![0x80]]), "topic-not-utf8");
    assert_eq!(kind(&[b"fixations".to_vec(), vec![0xc1]]), "bad-payload");
    let truncated = hex(FIXATION)[..40].to_vec();
    assert_eq!(kind(&[b"fixations".to_vec(), truncated]), "bad-payload");
    assert_eq!(kind(&[b"frame.world".to_vec(), hex(FRAME_HEADER)]), "missing-blob");
    assert_eq!(kind(&[b"frame.eye.0".to_vec(), hex(FRAME_HEADER), vec![]]), "topic-mismatch");
    let mut nan = golden_fixation();
    nan.timestamp = f64::NAN;
    assert_eq!(kind(&[b"fixations".to_vec(), encode_named(&nan)]), "bad-value");
    assert_eq!(kind(&[b"notify.x".to_vec(), vec![0x92, 1, 2]]), "bad-payload");
    assert!(matches!(decode(&[b"pupil.0.3d".to_vec(), vec![0x80]]), Ok(BusMessage::Other(_))));
}

mod fuzz {
    use super::*;
    use proptest::prelude::*;

    fn mutate(base: Vec<u8>, cuts: &[(usize, u8)], truncate: usize) -> Vec<u8> {
        let mut b = base;
        for &(i, v) in cuts {
            if !b.is_empty() {
                let n = b.len();
                b[i % n] = v;
            }
        }
        b.truncate(truncate.min(b.len()));
        b
    }

    /// 10 000 corrupted or random messages: the decoder never panics and
    /// gives every one an outcome (decoded, or an error kind the node counts).
    #[test]
    fn decoder_never_panics_on_10k_malformed_messages() {
        let strategy = (0usize..4, proptest::collection::vec((any::<usize>(), any::<u8>()), 1..6), any::<usize>(), proptest::collection::vec(any::<u8>(), 0..64), 0usize..4);
        let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig { cases: 10_000, failure_persistence: None, ..ProptestConfig::default() });
        let outcomes = std::cell::RefCell::new(std::collections::BTreeMap::<&'static str, u32>::new());
        runner
            .run(&strategy, |(which, cuts, truncate, noise, nframes)| {
                let (topic, body): (&[u8], Vec<u8>) = match which {
                    0 => (b"fixations", hex(FIXATION)),
                    1 => (b"frame.world", hex(FRAME_HEADER)),
                    2 => (b"notify.frame_publishing.set_format", hex(SET_FORMAT)),
                    _ => (b"gaze.3d.01.", noise.clone()),
                };
                let body = mutate(body, &cuts, truncate);
                let frames: Vec<Vec<u8>> = [topic.to_vec(), body, noise].into_iter().take(nframes).collect();
                let outcome = match decode(&frames) {
                    Ok(BusMessage::Frame(h, blob)) => {
                        // Whatever the header claims, pixel decoding is checked too.
                        match frames::decode(&h.format, h.width, h.height, blob) {
                            Ok(_) => "frame",
                            Err(e) => e.kind(),
                        }
                    }
                    Ok(_) => "decoded",
                    Err(e) => e.kind(),
                };
                *outcomes.borrow_mut().entry(outcome).or_default() += 1;
                Ok(())
            })
            .unwrap();
        let outcomes = outcomes.into_inner();
        assert_eq!(outcomes.values().sum::<u32>(), 10_000, "{outcomes:?}");
        // The corpus really exercises the rejection paths, not only valid input.
        for kind in ["too-few-frames", "bad-payload"] {
            assert!(outcomes.get(kind).copied().unwrap_or(0) > 100, "{outcomes:?}");
        }
    }
}

/// Structure-aware mutations of the messages Capture sends: each valid
/// msgpack map decoded, one to three of its values replaced by another
/// msgpack type or an extreme (nil, bools, negative and huge integers,
/// NaN/inf, long and empty strings, binary, nested arrays and maps — a
/// frame header's width and height among them), keys dropped or added, the
/// top level swapped for a non-map, then re-encoded; the multipart frames
/// dropped, duplicated, reordered or truncated, and a frame's blob of any
/// length whatever its header says.
mod structured_fuzz {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use rmpv::Value;

    fn extreme(rng: &mut ChaCha8Rng) -> Value {
        match rng.random_range(0..15) {
            0 => Value::Nil,
            1 => Value::Boolean(rng.random_bool(0.5)),
            2 => Value::from(-1i64),
            3 => Value::from(u64::MAX),
            4 => Value::from(i64::MIN),
            5 => Value::from(u32::MAX as u64 + 1),
            6 => Value::F64(f64::NAN),
            7 => Value::F64(if rng.random_bool(0.5) { f64::INFINITY } else { f64::NEG_INFINITY }),
            8 => Value::F64(1e300),
            9 => Value::from("x".repeat(rng.random_range(0..3000))),
            10 => Value::from(""),
            11 => Value::Binary(vec![0xFF; rng.random_range(0..64)]),
            12 => Value::Array((0..rng.random_range(0..4)).map(|_| Value::F64(rng.random())).collect()),
            13 => Value::Map(vec![(Value::from("k"), Value::Nil)]),
            _ => Value::from(rng.random_range(0u64..100_000)),
        }
    }

    fn mutate_value(v: &mut Value, rng: &mut ChaCha8Rng) {
        match v {
            Value::Map(entries) if !entries.is_empty() => {
                let i = rng.random_range(0..entries.len());
                match rng.random_range(0..5) {
                    0 => {
                        entries.remove(i);
                    }
                    1 => entries.push((Value::from("unexpected"), extreme(rng))),
                    // Into a nested value (norm_pos, base_data) or replace it.
                    2 => mutate_value(&mut entries[i].1, rng),
                    _ => entries[i].1 = extreme(rng),
                }
            }
            Value::Array(items) if !items.is_empty() => {
                let i = rng.random_range(0..items.len());
                if rng.random_bool(0.5) { mutate_value(&mut items[i], rng) } else { items[i] = extreme(rng) }
            }
            other => *other = extreme(rng),
        }
    }

    #[test]
    fn decoder_never_panics_on_10k_structure_aware_mutations() {
        let mut rng = ChaCha8Rng::seed_from_u64(0x9A_2E);
        let bases: [(&[u8], Vec<u8>); 3] = [(b"fixations", hex(FIXATION)), (b"frame.world", hex(FRAME_HEADER)), (b"notify.frame_publishing.set_format", hex(SET_FORMAT))];
        let mut outcomes = std::collections::BTreeMap::<&'static str, u32>::new();
        for _ in 0..10_000 {
            let (topic, body) = &bases[rng.random_range(0..bases.len())];
            let mut v = rmpv::decode::read_value(&mut body.as_slice()).unwrap();
            if rng.random_bool(0.05) {
                v = extreme(&mut rng); // not a map at all
            } else {
                for _ in 0..rng.random_range(1..=3) {
                    mutate_value(&mut v, &mut rng);
                }
            }
            let mut bytes = Vec::new();
            rmpv::encode::write_value(&mut bytes, &v).unwrap();
            let blob: Vec<u8> = vec![7; [0, 1, 100, 1280 * 720 * 3, 1280 * 720 * 3 - 1][rng.random_range(0..5)]];
            let mut frames = vec![topic.to_vec(), bytes, blob];
            match rng.random_range(0..8) {
                0 => frames.truncate(rng.random_range(0..3)),
                1 => frames.swap(0, 1),
                2 => frames.push(frames[1].clone()),
                3 => {
                    let n = frames[1].len();
                    frames[1].truncate(rng.random_range(0..n.max(1)));
                }
                _ => {}
            }
            let outcome = match decode(&frames) {
                Ok(BusMessage::Frame(h, blob)) => match frames::decode(&h.format, h.width, h.height, blob) {
                    Ok(_) => "frame",
                    Err(e) => e.kind(),
                },
                Ok(BusMessage::Fixation(f)) => {
                    // What decodes is usable: finite, as the source relies on.
                    assert!(f.timestamp.is_finite() && f.duration.is_finite() && f.norm_pos.iter().all(|p| p.is_finite()), "{f:?}");
                    "fixation"
                }
                Ok(_) => "decoded",
                Err(e) => e.kind(),
            };
            *outcomes.entry(outcome).or_default() += 1;
        }
        assert_eq!(outcomes.values().sum::<u32>(), 10_000, "{outcomes:?}");
        eprintln!("structure-aware Pupil fuzz: {outcomes:?}");
        for kind in ["bad-payload", "bad-value", "too-few-frames", "fixation"] {
            assert!(outcomes.get(kind).copied().unwrap_or(0) > 50, "{kind}: {outcomes:?}");
        }
    }
}

/// A smooth test image (B, G: gradients in x and y; R constant), as the
/// Capture simulator's pattern: what JPEG and YUV keep nearly exact.
fn pattern(w: u32, h: u32) -> Vec<u8> {
    (0..h).flat_map(|y| (0..w).flat_map(move |x| [(x * 255 / (w - 1).max(1)) as u8, (y * 255 / (h - 1).max(1)) as u8, 40])).collect()
}

fn mean_abs_diff(a: &[u8], b: &[u8]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (*x as f64 - *y as f64).abs()).sum::<f64>() / a.len() as f64
}

#[test]
fn all_four_formats_round_trip() {
    let (w, h) = (64, 48);
    let bgr = pattern(w, h);
    for fmt in FrameFormat::ALL {
        let blob = frames::encode(fmt, w, h, &bgr, 95).unwrap();
        let px = frames::decode(fmt.as_str(), w, h, blob).unwrap();
        match fmt {
            FrameFormat::Bgr => assert_eq!(px.data, bgr),
            FrameFormat::Gray => {
                assert_eq!(px.encoding, "mono8");
                let expect: Vec<u8> = bgr.chunks(3).map(|p| (0.114 * p[0] as f32 + 0.587 * p[1] as f32 + 0.299 * p[2] as f32).round() as u8).collect();
                assert_eq!(px.data, expect);
            }
            FrameFormat::Yuv => {
                assert_eq!(px.encoding, "bgr8");
                assert!(mean_abs_diff(&px.data, &bgr) < 2.0, "yuv {}", mean_abs_diff(&px.data, &bgr));
            }
            FrameFormat::Jpeg => {
                assert_eq!(px.encoding, "bgr8");
                assert!(mean_abs_diff(&px.data, &bgr) < 4.0, "jpeg {}", mean_abs_diff(&px.data, &bgr));
            }
        }
    }
}

#[test]
fn frame_sizes_are_checked() {
    let e = |f: &str, w, h, n: usize| frames::decode(f, w, h, vec![0u8; n]).unwrap_err().kind();
    assert_eq!(e("bgr", 4, 4, 47), "truncated-frame");
    assert_eq!(e("gray", 4, 4, 17), "truncated-frame");
    assert_eq!(e("yuv", 4, 4, 31), "truncated-frame");
    assert_eq!(e("yuv", 5, 4, 40), "odd-width");
    assert_eq!(e("bgr", 0, 4, 0), "bad-dimensions");
    assert_eq!(e("bgr", 100_000, 100_000, 3), "bad-dimensions");
    assert_eq!(e("png", 4, 4, 48), "unknown-format");
    assert_eq!(e("jpeg", 4, 4, 48), "bad-jpeg");
    let jpeg = frames::encode(FrameFormat::Jpeg, 8, 8, &pattern(8, 8), 90).unwrap();
    assert_eq!(frames::decode("jpeg", 16, 8, jpeg).unwrap_err().kind(), "bad-jpeg");
}
