//! `eyerac-match`: matcher benchmarks that print their figures.
//!   table3  the paper's Table 3: 4 detectors × 2 matchers on real image pairs
//!   su      the matcher on the SU scenarios (oracle robot detections from the
//!           scene truth), the paper's rule against this project's
//!   stages  the matcher's time per selection and per stage on SU looks
//!   calibrate  threshold sweeps on SU scenarios
//!   scaling the time per selection against the number of candidate boxes

use eyerac::stats::percentile;
use std::path::PathBuf;
use std::time::Instant;

use clap::{Parser, Subcommand};
use eyerac::matcher::confirm::{Confirmation, verdict};
use eyerac::matcher::features::{Detector, MatcherKind, detect, ratio_matches};
use eyerac::matcher::{MatcherConfig, Verification, cutout_of_image, find_object, find_object_in_image, gray};
use eyerac::schema::MatchResult;
use eyerac_evaluation::matcher::{look_times, oracle_robot, user_view};
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyerac_sim::scene::texture::OPENCV_DATA;
use eyre::eyre;
use opencv::core::Mat;
use opencv::prelude::*;

#[derive(Parser)]
#[command(version, about = "EyeRAC matcher benchmarks")]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Detector × matcher on real pairs (opencv-doc) and a simulator pair.
    Table3 {
        #[arg(long, default_value_t = 5)]
        repeats: usize,
    },
    /// Matcher decisions on SU scenarios: sent / success / false sends.
    Su {
        #[arg(num_args = 1.., default_values = ["scenarios/su1.yml", "scenarios/su2.yml", "scenarios/su3-1.yml", "scenarios/su3-2.yml"])]
        scenarios: Vec<PathBuf>,
        /// Selections per scenario (one per pictogram look, in script order).
        #[arg(long, default_value_t = 24)]
        selections: usize,
        /// Also print each look's decision under each setting (object looked
        /// at → box chosen, or the rejection reason).
        #[arg(long)]
        detail: bool,
    },
    /// Times the matcher's stages on SU looks (default settings, oracle
    /// boxes): the cutout's features, each candidate crop's, the
    /// whole-frame features of the in-the-wild fallback, and the decision
    /// three ways: stage after stage on one thread; as the operator takes it
    /// when the cutout comes only with its selection (its features on a
    /// second thread); and when the gaze cursor sent it ahead (its features
    /// described during the dwell). Fails if any two decide differently.
    Stages {
        #[arg(num_args = 1.., default_values = ["scenarios/su1.yml", "scenarios/su2.yml"])]
        scenarios: Vec<PathBuf>,
        #[arg(long, default_value_t = 12)]
        selections: usize,
        /// The cutout described at most this short side (px; 0: as it
        /// comes; default: the matcher's default).
        #[arg(long)]
        cutout_px: Option<f32>,
        /// The robot's boxes from this object model (e.g. models/objects.onnx,
        /// at `--confidence`) instead of the scene truth: the candidates a
        /// trained detector hands the matcher, spurious ones included.
        #[arg(long)]
        model: Option<PathBuf>,
        #[arg(long, default_value_t = 0.25)]
        confidence: f32,
    },
    /// The time per selection against the number of candidate boxes in the
    /// robot view (the cutout described ahead, as in the operator): the
    /// scene's boxes of the classes the task takes, then decoys — windows of
    /// the frame off every object, labelled with a class the task takes —
    /// up to each count. Prints p50 / p95 per count, the growth per box, and
    /// how many decisions differ from those on the scene's boxes alone
    /// (a decoy must never be chosen).
    Scaling {
        #[arg(default_value = "scenarios/su1.yml")]
        scenario: PathBuf,
        #[arg(long, default_value_t = 12)]
        selections: usize,
        #[arg(long, value_delimiter = ',', default_value = "1,2,4,8,16")]
        boxes: Vec<usize>,
    },
    /// Sweeps the thresholds (every combination of the lists) on SU
    /// scenarios and prints success / sent / false-send rates per setting:
    /// the paper's lessons learned (calibrate cutout scale, minimum matches,
    /// ratio), automated. Other settings stay at the defaults.
    Calibrate {
        #[arg(num_args = 1.., default_values = ["scenarios/su1.yml", "scenarios/su3-1.yml"])]
        scenarios: Vec<PathBuf>,
        #[arg(long, default_value_t = 12)]
        selections: usize,
        #[arg(long, value_delimiter = ',', default_value = "0.75,0.8")]
        ratio: Vec<f32>,
        #[arg(long, value_delimiter = ',', default_value = "5")]
        min_matches: Vec<usize>,
        #[arg(long, value_delimiter = ',', default_value = "6,8")]
        min_inliers: Vec<usize>,
        #[arg(long, value_delimiter = ',', default_value = "2")]
        cutout_scale: Vec<f64>,
        #[arg(long, value_delimiter = ',', default_value = "true,false")]
        mask_pictogram: Vec<bool>,
        /// Verified matches that must lie off the pictogram card.
        #[arg(long, value_delimiter = ',', default_value = "0")]
        min_object_inliers: Vec<usize>,
        /// Surround check's largest colour distance (0: off).
        #[arg(long, value_delimiter = ',', default_value = "0")]
        surround: Vec<f64>,
        /// The card found by its frame: the pictogram correlation it needs
        /// (0: cards not used; they need the surround check on).
        #[arg(long, value_delimiter = ',', default_value = "0.9")]
        card_face: Vec<f64>,
        /// The card found by its frame: its largest surround distance.
        #[arg(long, value_delimiter = ',', default_value = "0.4")]
        card_surround: Vec<f64>,
        /// The cutout described at most this short side (px; 0: as it comes).
        #[arg(long, value_delimiter = ',', default_value = "0")]
        cutout_px: Vec<f32>,
    },
}

fn read_gray(name: &str) -> eyre::Result<Mat> {
    let m = opencv::imgcodecs::imread(format!("{OPENCV_DATA}/{name}"), opencv::imgcodecs::IMREAD_GRAYSCALE)?;
    if m.empty() {
        return Err(eyre!("{OPENCV_DATA}/{name} missing (scripts/setup installs opencv-doc)"));
    }
    Ok(m)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn default_scale() -> f64 {
    eyerac::gaze_cursor::CursorConfig::default().cutout_scale
}

/// One SU1 selection as the pipeline makes it: the cutout around the cup's
/// pictogram in the user's frame (the script's first look), and the
/// robot's image.
fn simulator_pair() -> eyre::Result<(Mat, Mat)> {
    let path = PathBuf::from("scenarios/su1.yml");
    let s = Scenario::load(&path, &repo_root_of(&path)).map_err(|e| eyre!(e))?;
    let look = user_view(&s, 15, 0.5).map_err(|e| eyre!(e))?.and_then(|v| v.look(default_scale())).ok_or_else(|| eyre!("no card in view"))?;
    eyre::ensure!(look.object_id == "cup-1", "SU1's first look is at {}, not the cup", look.object_id);
    let robot = oracle_robot(&s, 1).map_err(|e| eyre!(e))?;
    let mut robot_gray = Mat::default();
    opencv::imgproc::cvt_color_def(&robot.frames[0], &mut robot_gray, opencv::imgproc::COLOR_BGR2GRAY)?;
    Ok((gray(&look.cutout).map_err(|e| eyre!(e))?, robot_gray))
}

fn table3(repeats: usize) -> eyre::Result<()> {
    let graf_h = [[7.6285898e-01, -2.9922929e-01, 2.2567123e+02], [3.3443473e-01, 1.0143901e+00, -7.6999973e+01], [3.4663091e-04, -1.4364524e-05, 1.0]];
    let (sim_q, sim_t) = simulator_pair()?;
    let pairs: Vec<(&str, Mat, Mat, Option<[[f64; 3]; 3]>)> = vec![
        ("box → box_in_scene", read_gray("box.png")?, read_gray("box_in_scene.png")?, None),
        ("graf1 → graf3", read_gray("graf1.png")?, read_gray("graf3.png")?, Some(graf_h)),
        ("SU1 cutout → robot view", sim_q, sim_t, None),
    ];
    println!("Table 3 (paper: mean per match on its own images, CPU unknown) beside this machine ({} threads), median of {repeats} runs", std::thread::available_parallelism().map_or(1, |n| n.get()));
    println!("paper: FLANN-AKAZE 0.551 s, 0.194 ms/feature, 22.8 matches | BF-ORB 0.407 s, 12.5 matches | FLANN-SIFT 1.229 s, 35.1 matches | BF-SIFT 12.4 s");
    for (name, q, t, gt) in &pairs {
        println!("\n{name} ({}x{} → {}x{}):", q.cols(), q.rows(), t.cols(), t.rows());
        println!("  {:<13} {:>10} {:>14} {:>9} {:>9}", "pair", "total ms", "ms/match", "matches", "correct");
        for det in Detector::ALL {
            for kind in MatcherKind::ALL {
                let mut times = Vec::new();
                let mut last = None;
                for _ in 0..repeats.max(1) {
                    let t0 = Instant::now();
                    let fq = detect(det, q).map_err(|e| eyre!(e))?;
                    let ft = detect(det, t).map_err(|e| eyre!(e))?;
                    let good = ratio_matches(kind, det, &fq, &ft, 0.75).map_err(|e| eyre!(e))?;
                    times.push(ms_since(t0));
                    last = Some((fq, ft, good));
                }
                let (fq, ft, good) = last.expect("≥ 1 run");
                let correct = match gt {
                    Some(h) => {
                        let mut n = 0;
                        for m in &good {
                            let (x, y) = fq.point(m.query_idx as usize).map_err(|e| eyre!(e))?;
                            let (u, v) = ft.point(m.train_idx as usize).map_err(|e| eyre!(e))?;
                            let (x, y) = (x as f64, y as f64);
                            let w = h[2][0] * x + h[2][1] * y + h[2][2];
                            let (px, py) = ((h[0][0] * x + h[0][1] * y + h[0][2]) / w, (h[1][0] * x + h[1][1] * y + h[1][2]) / w);
                            if (px - u as f64).hypot(py - v as f64) < 3.0 {
                                n += 1;
                            }
                        }
                        format!("{n}")
                    }
                    None => "—".into(),
                };
                let total = median(&mut times);
                let per = if good.is_empty() { f64::NAN } else { total / good.len() as f64 };
                println!("  {:<13} {:>10.1} {:>14.3} {:>9} {:>9}", format!("{}-{}", kind.name(), det.name()), total, per, good.len(), correct);
            }
        }
    }
    Ok(())
}

/// A matcher setting under test: its name, configuration, cutout scale and
/// robot-frame confirmation.
type Variant = (String, MatcherConfig, f64, Confirmation);

/// Matcher settings compared on the SU cases.
fn variants() -> Vec<Variant> {
    let ours = MatcherConfig::default();
    let paper = MatcherConfig {
        verification: Verification::None,
        mask_pictogram: false,
        surround_max_distance: 0.0,
        // Its in-the-wild had no gate: any cluster, any share.
        wild_min_matches: ours.min_matches,
        wild_min_share: 0.0,
        ..ours.clone()
    };
    let verify_only = MatcherConfig { min_inliers: 8, surround_max_distance: 0.0, ..ours.clone() };
    let masked = MatcherConfig { mask_pictogram: true, ..verify_only.clone() };
    let epipolar = MatcherConfig { verification: Verification::Fundamental, min_inliers: 8, min_object_inliers: 3, surround_max_distance: 0.0, ..ours.clone() };
    let two_of_three = Confirmation { k: 2, n: 3, ..Confirmation::SINGLE };
    let three_of_three = Confirmation { k: 3, n: 3, ..Confirmation::SINGLE };
    [
        ("paper rule (≥5 matches, no geometry)", paper.clone(), Confirmation::SINGLE),
        ("paper rule, 2 of 3 robot frames", paper, two_of_three),
        ("+ homography inliers ≥ 8", verify_only.clone(), Confirmation::SINGLE),
        ("+ homography ≥ 8, 3 of 3 robot frames", verify_only, three_of_three),
        ("+ homography ≥ 8, pictogram masked", masked, Confirmation::SINGLE),
        ("F-matrix inliers ≥ 8, ≥ 3 off the card", epipolar, Confirmation::SINGLE),
        ("homography ≥ 6 + surround (until 2026-12-14)", MatcherConfig { icon_min_correlation: 0.0, min_object_inliers: 0, card_min_face: 0.0, ..ours.clone() }, Confirmation::SINGLE),
        ("+ card's face, 2 on the object (no frames)", MatcherConfig { card_min_face: 0.0, ..ours.clone() }, Confirmation::SINGLE),
        ("+ the card found by its frame (default)", ours.clone(), Confirmation::SINGLE),
        ("default, 2 of 3 robot frames", ours, two_of_three),
    ]
    .into_iter()
    .map(|(n, c, k)| (n.to_string(), c, default_scale(), k))
    .collect()
}

fn su(paths: &[PathBuf], n: usize, variants: &[Variant], detail: bool) -> eyre::Result<()> {
    println!("Matcher on the SU cases: oracle robot detections (scene truth boxes, visible ≥ 30 %), cutouts as the gaze cursor cuts them");
    println!("from the user's frame mid-look; sent = a box was chosen; success = sent and the same object; false = sent, wrong object.");
    for path in paths {
        let s = Scenario::load(path, &repo_root_of(path)).map_err(|e| eyre!(e))?;
        let n_frames = variants.iter().map(|v| v.3.n).max().unwrap_or(1);
        let robot = oracle_robot(&s, n_frames).map_err(|e| eyre!(e))?;
        let dets = &robot.detections;
        let times = look_times(&s, n);
        let mut stats: Vec<(usize, usize, usize, Vec<f64>)> = vec![(0, 0, 0, Vec::new()); variants.len()];
        for (i, &t) in times.iter().enumerate() {
            let Some(view) = user_view(&s, i as u64, t).map_err(|e| eyre!(e))? else { continue };
            for (v, (_, cfg, scale, confirm)) in variants.iter().enumerate() {
                let Some(look) = view.look(*scale) else { continue };
                let t0 = Instant::now();
                let f = cutout_of_image(cfg, &look.cutout, Some(&look.card)).map_err(|e| eyre!(e))?;
                // One vote per robot frame until the confirmation settles
                // (the oracle boxes are the same in every frame).
                let mut votes = Vec::new();
                let mut settled = None;
                for g in robot.frames.iter().take(confirm.n) {
                    let d = find_object(cfg, &f, &look.allowed, g, dets, None).map_err(|e| eyre!(e))?;
                    if detail {
                        let what = d.object.as_ref().map_or_else(|why| format!("rejected: {why}"), |&j| format!("{} ({} inliers)", robot.object_ids[j], d.inliers));
                        println!("  look {i} at {} — {}: {what}", look.object_id, variants[v].0);
                    }
                    let object = d.object.map(|i| (dets.boxes[i].clone(), dets.class_ids[i]));
                    votes.push(vec![MatchResult { object, ..MatchResult::default() }]);
                    settled = verdict(*confirm, &votes);
                    if settled.is_some() {
                        break;
                    }
                }
                stats[v].3.push(ms_since(t0));
                let chosen = settled.and_then(|r| r[0].object.clone().ok()).and_then(|(b, _)| dets.boxes.iter().position(|x| *x == b));
                if let Some(j) = chosen {
                    stats[v].0 += 1;
                    if robot.object_ids[j] == look.object_id {
                        stats[v].1 += 1;
                    } else {
                        stats[v].2 += 1;
                    }
                }
            }
        }
        println!("\n{} — {} ({} selections, {} robot boxes)", s.spec.name, s.spec.description, times.len(), dets.boxes.len());
        for (v, (name, ..)) in variants.iter().enumerate() {
            let (sent, ok, wrong, ref mut ms) = stats[v];
            let m = times.len().max(1) as f64;
            let success = if sent > 0 { format!("{:.1} %", 100.0 * ok as f64 / sent as f64) } else { "—".into() };
            println!(
                "  {:<44} sent {:>5.1} %  success {:>7}  false sends {:>3}  matcher p50 {:>6.1} ms, p95 {:>6.1} ms",
                name,
                100.0 * sent as f64 / m,
                success,
                wrong,
                percentile(ms, 0.5),
                percentile(ms, 0.95)
            );
        }
    }
    println!("\npaper (Table 4): SU1 47.3 % sent, 97.1 % success | SU2 57.8 %, 92.8 % | SU3.1 47.4 % sent, all false | SU3.2 57.4 % sent, all false");
    Ok(())
}

/// Milliseconds since `t0`, as every timing here is kept.
fn ms_since(t0: Instant) -> f64 {
    t0.elapsed().as_secs_f64() * 1e3
}

/// p50 / p95 of a list of milliseconds, as printed.
fn p50_p95(ms: &mut [f64]) -> String {
    if ms.is_empty() {
        return "—".into();
    }
    format!("p50 {:>6.1} ms, p95 {:>6.1} ms (n {})", percentile(ms, 0.5), percentile(ms, 0.95), ms.len())
}

fn stages(paths: &[PathBuf], n: usize, cutout_px: Option<f32>, model: Option<(PathBuf, f32)>) -> eyre::Result<()> {
    let d = MatcherConfig::default();
    let cfg = MatcherConfig { cutout_short_px: cutout_px.unwrap_or(d.cutout_short_px), ..d };
    let described = if cfg.cutout_short_px > 0.0 { format!("at most {} px short side", cfg.cutout_short_px) } else { "as it comes".into() };
    let mut detector = match &model {
        Some((m, confidence)) => {
            Some(eyerac::detector::Detector::load(eyerac::detector::DetectorConfig { model: m.clone(), confidence: *confidence, threads: 1, ..Default::default() }).map_err(|e| eyre!(e))?)
        }
        None => None,
    };
    let boxes = model.as_ref().map_or("oracle robot boxes".to_string(), |(m, c)| format!("robot boxes from {} at confidence {c}", m.display()));
    println!("Matcher stages, default settings (the cutout described {described}), {boxes}, this machine ({} threads)", std::thread::available_parallelism().map_or(1, |n| n.get()));
    for path in paths {
        let s = Scenario::load(path, &repo_root_of(path)).map_err(|e| eyre!(e))?;
        let mut robot = oracle_robot(&s, 1).map_err(|e| eyre!(e))?;
        if let Some(det) = detector.as_mut() {
            let (color, ..) = s.robot_messages(0, 0.0, 0.0).map_err(|e| eyre!(e))?;
            let (boxes, class_ids) = det.detect(&color).map_err(|e| eyre!(e))?.into_iter().unzip();
            robot.detections = eyerac::schema::Detections { boxes, class_ids, ..robot.detections };
        }
        let frame = &robot.frames[0];
        let mut robot_gray = Mat::default();
        opencv::imgproc::cvt_color_def(frame, &mut robot_gray, opencv::imgproc::COLOR_BGR2GRAY)?;
        let (mut cut, mut crops, mut matching, mut whole, mut serial, mut operator, mut ahead) = (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut sizes: Vec<(u32, u32)> = Vec::new();
        for (i, &t) in look_times(&s, n).iter().enumerate() {
            let Some(look) = user_view(&s, i as u64, t).map_err(|e| eyre!(e))?.and_then(|v| v.look(default_scale())) else { continue };
            sizes.push((look.cutout.width, look.cutout.height));
            let t0 = Instant::now();
            let c = cutout_of_image(&cfg, &look.cutout, Some(&look.card)).map_err(|e| eyre!(e))?;
            cut.push(ms_since(t0));
            for b in robot.detections.boxes.iter().filter(|b| look.allowed.contains(&b.label)) {
                let t0 = Instant::now();
                let f = eyerac::matcher::crop_features(&cfg, &robot_gray, b).map_err(|e| eyre!(e))?;
                crops.push(ms_since(t0));
                if let Some((f, _, _)) = f {
                    let t0 = Instant::now();
                    ratio_matches(cfg.matcher, cfg.detector, &c.features, &f, cfg.ratio).map_err(|e| eyre!(e))?;
                    matching.push(ms_since(t0));
                }
            }
            let t0 = Instant::now();
            eyerac::matcher::frame_features(&cfg, &robot_gray).map_err(|e| eyre!(e))?;
            whole.push(ms_since(t0));
            // One thread, stage after stage; as the matcher operator decides
            // when the selection brings an undescribed cutout (its features
            // beside the robot side); and as it decides when the cutout came
            // ahead, during the dwell (its features ready, not timed here).
            // The order rotates: none always finds the caches warm.
            let ready = eyerac::matcher::describe_cutout(&cfg, &look.cutout).map_err(|e| eyre!(e))?;
            let path = |k: usize| -> eyre::Result<(eyerac::matcher::Decision, f64)> {
                let t0 = Instant::now();
                let d = match k {
                    0 => {
                        let f = cutout_of_image(&cfg, &look.cutout, Some(&look.card)).map_err(|e| eyre!(e))?;
                        find_object(&cfg, &f, &look.allowed, frame, &robot.detections, None)
                    }
                    1 => find_object_in_image(&cfg, &look.cutout, None, Some(&look.card), &look.allowed, frame, &robot.detections, None),
                    _ => find_object_in_image(&cfg, &look.cutout, Some(&ready), Some(&look.card), &look.allowed, frame, &robot.detections, None),
                }
                .map_err(|e| eyre!(e))?;
                Ok((d, ms_since(t0)))
            };
            let mut timed: [Option<(eyerac::matcher::Decision, f64)>; 3] = [None, None, None];
            for j in 0..3 {
                let k = (i + j) % 3;
                timed[k] = Some(path(k)?);
            }
            let [Some((one, t1)), Some((two, t2)), Some((three, t3))] = timed else { return Err(eyre!("look {i}: a path was not timed")) };
            serial.push(t1);
            operator.push(t2);
            ahead.push(t3);
            if one != two || one != three {
                return Err(eyre!("look {i}: the three ways decided differently: {one:?} / {two:?} / {three:?}"));
            }
        }
        let span = |v: Vec<u32>| format!("{}–{}", v.iter().min().unwrap_or(&0), v.iter().max().unwrap_or(&0));
        let (ws, hs) = sizes.into_iter().unzip();
        println!("\n{} ({}x{} robot frame, {} boxes; cutouts {} × {} px)", s.spec.name, frame.cols(), frame.rows(), robot.detections.boxes.len(), span(ws), span(hs));
        println!("  cutout features          {}", p50_p95(&mut cut));
        println!("  one candidate crop       {}", p50_p95(&mut crops));
        println!("  its FLANN ratio matches  {}", p50_p95(&mut matching));
        println!("  whole frame, in the wild {}", p50_p95(&mut whole));
        println!("  selection, one thread    {}", p50_p95(&mut serial));
        println!("  selection, as operator   {}", p50_p95(&mut operator));
        println!("  …its cutout sent ahead   {}", p50_p95(&mut ahead));
    }
    Ok(())
}

/// Windows of `side` px tiling a `w`×`h` frame, each off every box of `avoid`.
fn decoys(w: u32, h: u32, side: f32, avoid: &[eyerac::schema::BoundingBox]) -> Vec<eyerac::schema::BoundingBox> {
    let mut out = Vec::new();
    let overlaps = |x: f32, y: f32| avoid.iter().any(|b| x < b.x + b.width && b.x < x + side && y < b.y + b.height && b.y < y + side);
    let mut y = 4.0;
    while y + side <= h as f32 {
        let mut x = 4.0;
        while x + side <= w as f32 {
            if !overlaps(x, y) {
                out.push(eyerac::schema::BoundingBox { x, y, width: side, height: side, ..Default::default() });
            }
            x += side + 4.0;
        }
        y += side + 4.0;
    }
    out
}

fn scaling(path: &std::path::Path, n: usize, counts: &[usize]) -> eyre::Result<()> {
    let cfg = MatcherConfig::default();
    let s = Scenario::load(path, &repo_root_of(path)).map_err(|e| eyre!(e))?;
    let robot = oracle_robot(&s, 1).map_err(|e| eyre!(e))?;
    let frame = &robot.frames[0];
    let all = &robot.detections.boxes;
    let windows = decoys(frame.cols() as u32, frame.rows() as u32, 72.0, all);
    println!(
        "Matcher time per selection against candidate boxes, {} ({} looks, the cutout described ahead), this machine ({} threads)",
        s.spec.name,
        n,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!("{:>6} {:>10} {:>10} {:>12}", "boxes", "p50 ms", "p95 ms", "decisions ≠");
    let mut rows = Vec::new();
    for &count in counts {
        let (mut ms, mut differ) = (Vec::new(), 0);
        for (i, &t) in look_times(&s, n).iter().enumerate() {
            let Some(look) = user_view(&s, i as u64, t).map_err(|e| eyre!(e))?.and_then(|v| v.look(default_scale())) else { continue };
            let label = look.allowed.first().cloned().unwrap_or_default();
            // The meant object's box first, then the scene's others the task takes, then decoys.
            let mut order: Vec<usize> = (0..all.len()).filter(|&k| look.allowed.contains(&all[k].label)).collect();
            order.sort_by_key(|&k| robot.object_ids[k] != look.object_id);
            let real: Vec<_> = order.iter().map(|&k| (all[k].clone(), robot.detections.class_ids[k])).collect();
            let mut cands: Vec<_> = real.iter().take(count).cloned().collect();
            for w in windows.iter().take(count.saturating_sub(cands.len())) {
                cands.push((eyerac::schema::BoundingBox { label: label.clone(), ..w.clone() }, 0));
            }
            let dets = |c: &[(eyerac::schema::BoundingBox, u32)]| eyerac::schema::Detections {
                boxes: c.iter().map(|b| b.0.clone()).collect(),
                class_ids: c.iter().map(|b| b.1).collect(),
                ..robot.detections.clone()
            };
            let ready = eyerac::matcher::describe_cutout(&cfg, &look.cutout).map_err(|e| eyre!(e))?;
            let decide = |d: &eyerac::schema::Detections| find_object_in_image(&cfg, &look.cutout, Some(&ready), Some(&look.card), &look.allowed, frame, d, None).map_err(|e| eyre!(e));
            let with = dets(&cands);
            let t0 = Instant::now();
            let d = decide(&with)?;
            ms.push(ms_since(t0));
            // The same look on the scene's boxes alone (up to the count): a decoy chosen differs.
            let alone = decide(&dets(&real[..real.len().min(count)]))?;
            let chose = |d: &eyerac::matcher::Decision, c: &[(eyerac::schema::BoundingBox, u32)]| d.object.as_ref().ok().map(|&k| (c[k].0.x, c[k].0.y));
            if chose(&d, &cands) != chose(&alone, &real) {
                differ += 1;
            }
        }
        let (p50, p95) = (percentile(&ms, 0.5), percentile(&ms, 0.95));
        println!("{count:>6} {p50:>10.1} {p95:>10.1} {differ:>12}");
        rows.push((count as f64, p50));
    }
    if let (Some(a), Some(b)) = (rows.first(), rows.last())
        && b.0 > a.0
    {
        println!("growth: {:.2} ms per box from {} to {} boxes (p50)", (b.1 - a.1) / (b.0 - a.0), a.0, b.0);
    }
    Ok(())
}

fn main() -> eyre::Result<()> {
    match Cli::parse().cmd {
        Cmd::Table3 { repeats } => table3(repeats),
        Cmd::Scaling { scenario, selections, boxes } => scaling(&scenario, selections, &boxes),
        Cmd::Stages { scenarios, selections, cutout_px, model, confidence } => stages(&scenarios, selections, cutout_px, model.map(|m| (m, confidence))),
        Cmd::Su { scenarios, selections, detail } => su(&scenarios, selections, &variants(), detail),
        Cmd::Calibrate { scenarios, selections, ratio, min_matches, min_inliers, cutout_scale, mask_pictogram, min_object_inliers, surround, card_face, card_surround, cutout_px } => {
            let mut cards = Vec::new();
            for &f in &card_face {
                for &cs in &card_surround {
                    for &px in &cutout_px {
                        cards.push((f, cs, px));
                    }
                }
            }
            let mut grid = Vec::new();
            for &r in &ratio {
                for &mm in &min_matches {
                    for &mi in &min_inliers {
                        for &sc in &cutout_scale {
                            for &mask in &mask_pictogram {
                                for &mo in &min_object_inliers {
                                    for (&sd, &(face, card_surround, px)) in surround.iter().flat_map(|sd| cards.iter().map(move |c| (sd, c))) {
                                        let cfg = MatcherConfig {
                                            ratio: r,
                                            min_matches: mm,
                                            card_min_matches: mm,
                                            // With or without the surround check.
                                            min_inliers: mi,
                                            surround_min_inliers: mi,
                                            mask_pictogram: mask,
                                            min_object_inliers: mo,
                                            surround_max_distance: sd,
                                            card_min_face: face,
                                            card_max_surround: card_surround,
                                            cutout_short_px: px,
                                            ..MatcherConfig::default()
                                        };
                                        let name =
                                            format!("ratio {r} inl {mi} cut {sc} mask {} off-card {mo} surround {sd} card {face}/{card_surround} cutout ≤ {px} px", if mask { "on" } else { "off" });
                                        grid.push((name, cfg, sc, Confirmation::SINGLE));
                                    }
                                }
                            }
                        }
                    }
                }
            }
            su(&scenarios, selections, &grid, false)
        }
    }
}
