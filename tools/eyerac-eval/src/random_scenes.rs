//! `eyerac-eval random-scenes`: the matcher on tables nobody tuned it on.
//! Cases generated from a seed range of config/seeds.yml
//! (`scene::random_case`), each run in process through the chain the
//! embedded default configures, with scene-truth detectors so that only the
//! matcher (and the localizer behind it) is judged — or, with
//! `--trained-objects`, the robot's boxes from the shipped object model; a
//! few "other table" cases, where the robot sees another table, must send
//! nothing.
//!
//! A send is correct when its goal is for the very object instance the user
//! looked at, with that card's task, within 2 cm of the object's centre;
//! any other send is false.

use std::path::Path;

use eyerac::catalog::Catalog;
use eyerac_evaluation::in_process::run;
use eyerac_evaluation::{Outcome, Spread, first_selections};
use eyerac_sim::scene::random_case::{lookable, random_case};
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyerac_sim::scene::spec::{ObjectLibrary, SceneSpec};
use eyerac_sim::seeds::SeedRegistry;
use eyre::eyre;
use serde::Serialize;

use crate::inproc::chain_for;
use crate::{case_slug, dataflow_for, render_scale_of, score_case};

/// A correct send's goal is within this of the object's true centre.
pub const MAX_ERROR_MM: f64 = 20.0;

#[derive(Serialize, Clone)]
pub struct SceneResult {
    pub seed: u64,
    pub other_table: bool,
    pub objects: usize,
    pub cards: usize,
    pub selections: usize,
    pub sent: usize,
    pub correct: usize,
    pub false_sends: usize,
    /// Selections the matcher matched to another object than the one
    /// looked at, sent or not: its own errors, also where the localizer's
    /// refusal then kept them from the arm.
    pub wrong_matches: usize,
    /// Selections whose card the robot's camera sees (in view, ≥ 90 %
    /// unoccluded, by the scene's truth): the rest no matcher could send.
    pub robot_sees_card: usize,
    /// Sends among those.
    pub sent_of_seen: usize,
    /// The matcher's reasons for the selections it rejected, with counts.
    pub rejections: std::collections::BTreeMap<String, usize>,
}

impl SceneResult {
    fn sent_pct(&self) -> f64 {
        if self.selections == 0 { 0.0 } else { 100.0 * self.sent as f64 / self.selections as f64 }
    }

    /// Sent % of the selections whose card the robot sees; None where it sees none.
    fn sent_pct_of_seen(&self) -> Option<f64> {
        (self.robot_sees_card > 0).then(|| 100.0 * self.sent_of_seen as f64 / self.robot_sees_card as f64)
    }
}

/// Whether the robot's camera sees a card: in view and at most 10 %
/// hidden (any size: the robot's cards are 20–40 px).
fn robot_sees(t: &eyerac_sim::scene::truth::PictogramTruth) -> bool {
    t.fully_in_view && t.visible_fraction >= 0.9
}

/// The matcher chose an object other than the one looked at.
fn wrong_match(o: &Outcome) -> bool {
    o.matched.is_some() && o.matched != o.intended
}

/// The send is for the object meant, with its task, at its place.
pub fn correct(o: &Outcome) -> bool {
    o.sent && o.correct && o.error_mm.is_some_and(|e| e <= MAX_ERROR_MM)
}

pub struct Plan<'a> {
    pub root: &'a Path,
    pub registry: &'a Path,
    pub range: &'a str,
    pub scenes: u64,
    pub other_tables: u64,
    pub selections: u32,
    pub fps: f64,
    /// The robot's camera mode (scene::rig), for every case.
    pub robot_camera: &'a str,
    /// The user's frames' render scale; None: the dataflow's.
    pub user_render_scale: Option<f64>,
    /// Settings given to the chain's nodes: `(node, key, value)`.
    pub envs: &'a [(String, String, String)],
    /// The robot's boxes from this trained model; None: the scene truth.
    pub trained_objects: Option<TrainedObjects>,
    pub out: &'a Path,
}

/// The object model and threshold dataflow.yml's yolo-objects runs (one
/// place for them), loaded per scene on one thread.
pub struct TrainedObjects {
    pub model: std::path::PathBuf,
    pub confidence: f32,
}

impl TrainedObjects {
    pub fn of_dataflow(root: &Path) -> eyre::Result<Self> {
        let node = crate::shipped_node(root, "yolo-objects")?;
        let model = node["env"]["YOLO_MODEL"].as_str().ok_or_else(|| eyre!("dataflow.yml: yolo-objects has no YOLO_MODEL"))?;
        let confidence = node["env"]["YOLO_CONFIDENCE"].as_str().ok_or_else(|| eyre!("dataflow.yml: yolo-objects has no YOLO_CONFIDENCE"))?.parse()?;
        Ok(Self { model: root.join(model), confidence })
    }

    pub(crate) fn load(&self) -> eyre::Result<eyerac::detector::Detector> {
        let cfg = eyerac::detector::DetectorConfig { model: self.model.clone(), confidence: self.confidence, threads: 1, ..Default::default() };
        eyerac::detector::Detector::load(cfg).map_err(|e| eyre!(e))
    }

    pub(crate) fn describe(&self, root: &Path) -> String {
        let model = self.model.strip_prefix(root).unwrap_or(&self.model);
        format!("objects: trained, {} at confidence {} (dataflow.yml's yolo-objects) on every robot frame; pictograms: scene truth", model.display(), self.confidence)
    }
}

/// What `scene::random_case` makes tables from, for a seed range of the
/// registry: its photo pool, the catalog, the object library and the
/// scene templates.
pub(crate) struct Generator {
    pub range: eyerac_sim::seeds::SeedRange,
    pub photos: Vec<String>,
    pub catalog_path: std::path::PathBuf,
    pub objects_path: std::path::PathBuf,
    pub catalog: Catalog,
    pub library: ObjectLibrary,
    pub templates: Vec<SceneSpec>,
}

impl Generator {
    pub(crate) fn load(root: &Path, registry: &Path, range: &str) -> eyre::Result<Self> {
        let reg = SeedRegistry::load(registry)?;
        let range = reg.range(range)?;
        let photos = reg.photos_for(&range).to_vec();
        let catalog_path = root.join("config/tasks.yml");
        let objects_path = root.join("scenes/objects.yml");
        let catalog = Catalog::load(&catalog_path).map_err(|e| eyre!(e))?;
        let library = ObjectLibrary::load(&objects_path).map_err(|e| eyre!(e))?;
        let templates = ["scenes/kitchen-a.yml", "scenes/kitchen-b.yml"].iter().map(|f| SceneSpec::load(&root.join(f))).collect::<Result<_, _>>().map_err(|e| eyre!(e))?;
        Ok(Self { range, photos, catalog_path, objects_path, catalog, library, templates })
    }
}

pub fn run_all(p: &Plan) -> eyre::Result<()> {
    let Generator { range, photos, catalog_path, objects_path, catalog: cat, library: lib, templates } = Generator::load(p.root, p.registry, p.range)?;
    std::fs::create_dir_all(p.out.join("cases"))?;
    let started = std::time::Instant::now();
    // The code measured is the code at the start (a commit made meanwhile is not it).
    let commit = crate::commit_of(p.root);
    let (mut results, mut matcher_ms, mut skipped) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..p.scenes + p.other_tables {
        let other = k >= p.scenes;
        let seed = range.seed(p.range, k)?;
        let mut case = random_case(seed, &templates, &lib, &cat, &photos, other, p.selections);
        case.scenario.robot.camera = p.robot_camera.into();
        let cards = case.user_scene.objects.iter().filter(|o| o.pictogram.is_some()).count();
        let objects = case.user_scene.objects.len();
        let dir = p.out.join("cases").join(&case.scenario.name);
        let path = case.write(&dir, &catalog_path, &objects_path).map_err(|e| eyre!(e))?;
        // The user looks only at cards they can see; a table where they see
        // none is skipped (and said so).
        let first = Scenario::load(&path, &repo_root_of(&catalog_path)).map_err(|e| eyre!(e))?;
        let (_, truth) = first.render_user(0, 0.0).map_err(|e| eyre!(e))?;
        let seen: Vec<String> = truth.pictograms.iter().filter(|t| lookable(t)).map(|t| t.object_id.clone()).collect();
        if !case.look_only_at(&seen) {
            eprintln!("{}: the user sees no card whole: skipped", case.scenario.name);
            skipped.push(seed);
            continue;
        }
        // Written again for whoever reruns the case; the loaded scenario
        // takes the new looks as they are (its worlds do not depend on them).
        let path = case.write(&dir, &catalog_path, &objects_path).map_err(|e| eyre!(e))?;
        let mut s = first;
        s.spec.gaze.looks = case.scenario.gaze.looks.clone();
        let slug = case_slug(&s.spec.name);
        let yaml = dataflow_for(p.root, &path, p.fps, 0.1, Path::new("/dev/null"), &dir, &slug, p.envs)?;
        s.render_scale = p.user_render_scale.or_else(|| render_scale_of(&yaml)).unwrap_or(1.0);
        let mut chain = chain_for(p.root, &yaml, &s, p.fps)?;
        if let Some(t) = &p.trained_objects {
            chain.object_model = Some(t.load()?);
        }
        let n = p.selections as usize;
        // Each card looked at for 2.6 s a round: time for every selection twice over.
        let max_s = 2.0 * (n as f64 * 2.6) + 30.0;
        let made = run(&s, chain, n, max_s, |_, _| {}).map_err(|e| eyre!(e))?;
        let records = first_selections(&made.records, n);
        let outcomes = score_case(&s, &records, p.fps)?;
        for o in &outcomes {
            let wall = made.matcher_wall_ms.iter().find(|(id, _)| *id == o.selection_id).map_or(0.0, |w| w.1);
            // Frames waited for, in scenario time, plus the decision's own time.
            matcher_ms.push(o.match_ms.unwrap_or(0.0) + wall);
        }
        let robot_seen: std::collections::HashSet<String> = s.robot_truth(0, 0.0).pictograms.iter().filter(|t| robot_sees(t)).map(|t| t.object_id.clone()).collect();
        let seen_by_robot = |o: &&Outcome| o.intended.as_ref().is_some_and(|id| robot_seen.contains(id));
        let mut rejections = std::collections::BTreeMap::new();
        for o in outcomes.iter().filter(|o| !o.rejection.is_empty()) {
            *rejections.entry(o.rejection.clone()).or_insert(0) += 1;
        }
        let r = SceneResult {
            seed,
            other_table: other,
            objects,
            cards,
            selections: outcomes.len(),
            sent: outcomes.iter().filter(|o| o.sent).count(),
            correct: outcomes.iter().filter(|o| correct(o)).count(),
            false_sends: outcomes.iter().filter(|o| o.sent && !correct(o)).count(),
            wrong_matches: outcomes.iter().filter(|o| wrong_match(o)).count(),
            robot_sees_card: outcomes.iter().filter(seen_by_robot).count(),
            sent_of_seen: outcomes.iter().filter(seen_by_robot).filter(|o| o.sent).count(),
            rejections,
        };
        eprintln!(
            "{}: {} objects, {cards} cards: {} selections, {} sent ({:.0} %), {} correct, {} false ({:.0} s so far)",
            s.spec.name,
            objects,
            r.selections,
            r.sent,
            r.sent_pct(),
            r.correct,
            r.false_sends,
            started.elapsed().as_secs_f64()
        );
        crate::write_outcomes(&dir.join("outcomes.csv"), &outcomes)?;
        // Which looks the robot could have sent, for reading the outcomes.
        let mut robot_seen: Vec<&String> = robot_seen.iter().collect();
        robot_seen.sort();
        std::fs::write(dir.join("robot_sees_card.txt"), robot_seen.iter().map(|id| format!("{id}\n")).collect::<String>())?;
        results.push(r);
    }
    let mut summary = summarise(&results, &matcher_ms, p, started.elapsed().as_secs_f64(), &commit);
    summary.skipped_seeds = skipped;
    std::fs::write(p.out.join("summary.json"), serde_json::to_string_pretty(&summary)? + "\n")?;
    let mut csv = String::from("seed,other_table,objects,cards,selections,sent,correct,false_sends,wrong_matches,robot_sees_card,sent_of_seen,top_rejection\n");
    for r in &results {
        let top = r.rejections.iter().max_by_key(|(_, n)| **n).map(|(k, n)| format!("{n}x {k}")).unwrap_or_default();
        csv += &format!(
            "{},{},{},{},{},{},{},{},{},{},{},\"{}\"\n",
            r.seed,
            r.other_table,
            r.objects,
            r.cards,
            r.selections,
            r.sent,
            r.correct,
            r.false_sends,
            r.wrong_matches,
            r.robot_sees_card,
            r.sent_of_seen,
            top.replace('"', "'")
        );
    }
    std::fs::write(p.out.join("scenes.csv"), csv)?;
    print_summary(&summary, &results);
    Ok(())
}

#[derive(Serialize)]
pub struct Summary {
    pub seeds: String,
    pub scenes: usize,
    pub other_table_scenes: usize,
    pub selections: usize,
    pub sent_pct_p10: f64,
    pub sent_pct_median: f64,
    /// Correct sends over all sends, %.
    pub success_pct: f64,
    pub false_sends: usize,
    /// Matches to another object than the one looked at, sent or not.
    pub wrong_matches: usize,
    /// Selections whose card the robot's camera sees, % of all: the rest
    /// no matcher could send (hidden behind another object, out of view).
    pub robot_sees_card_pct: f64,
    /// Sent % per scene of those selections only (scenes where the robot
    /// sees none left out): the matcher's share of what it could send.
    pub sent_pct_of_seen_p10: f64,
    pub sent_pct_of_seen_median: f64,
    /// Sends where the robot saw another table (each one false).
    pub other_table_sends: usize,
    pub matcher_ms_p50: f64,
    pub matcher_ms_p95: f64,
    /// Seeds whose user saw no card whole (no look could be scripted).
    pub skipped_seeds: Vec<u64>,
    pub detector: String,
    /// The robot's camera mode (scene::rig).
    pub robot_camera: String,
    /// Share of the user's head-frame pixels rendered (then scaled up);
    /// null: the embedded dataflow's `--render-scale`.
    pub user_render_scale: Option<f64>,
    pub fps: f64,
    pub seconds: f64,
    pub command: String,
    pub commit: String,
}

fn summarise(results: &[SceneResult], matcher_ms: &[f64], p: &Plan, seconds: f64, commit: &str) -> Summary {
    let own: Vec<&SceneResult> = results.iter().filter(|r| !r.other_table).collect();
    let pcts: Vec<f64> = own.iter().map(|r| r.sent_pct()).collect();
    let spread = Spread::of(&pcts);
    let sent: usize = own.iter().map(|r| r.sent).sum();
    let correct: usize = own.iter().map(|r| r.correct).sum();
    let times = Spread::of(matcher_ms);
    let of_seen: Vec<f64> = own.iter().filter_map(|r| r.sent_pct_of_seen()).collect();
    let selections: usize = own.iter().map(|r| r.selections).sum();
    let seen: usize = own.iter().map(|r| r.robot_sees_card).sum();
    Summary {
        seeds: p.range.into(),
        scenes: own.len(),
        other_table_scenes: results.len() - own.len(),
        selections,
        sent_pct_p10: eyerac::stats::percentile(&pcts, 0.1),
        sent_pct_median: spread.p50,
        success_pct: if sent > 0 { 100.0 * correct as f64 / sent as f64 } else { 0.0 },
        false_sends: results.iter().map(|r| r.false_sends).sum(),
        wrong_matches: results.iter().map(|r| r.wrong_matches).sum(),
        robot_sees_card_pct: if selections > 0 { 100.0 * seen as f64 / selections as f64 } else { 0.0 },
        sent_pct_of_seen_p10: eyerac::stats::percentile(&of_seen, 0.1),
        sent_pct_of_seen_median: Spread::of(&of_seen).p50,
        other_table_sends: results.iter().filter(|r| r.other_table).map(|r| r.sent).sum(),
        matcher_ms_p50: times.p50,
        matcher_ms_p95: times.p95,
        skipped_seeds: Vec::new(),
        detector: match &p.trained_objects {
            Some(t) => t.describe(p.root),
            None => "scene-truth (simulated detectors: only the matcher and localizer are judged)".into(),
        },
        robot_camera: p.robot_camera.into(),
        user_render_scale: p.user_render_scale,
        fps: p.fps,
        seconds: seconds.round(),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        commit: commit.into(),
    }
}

fn print_summary(s: &Summary, results: &[SceneResult]) {
    println!(
        "{} scenes ({}), {} selections: sent p10 {:.0} %, median {:.0} %; success {:.1} % of sent; {} false sends ({} with the robot at another table over {} such scenes); matcher ms p50 {:.1}, p95 {:.1}",
        s.scenes, s.seeds, s.selections, s.sent_pct_p10, s.sent_pct_median, s.success_pct, s.false_sends, s.other_table_sends, s.other_table_scenes, s.matcher_ms_p50, s.matcher_ms_p95
    );
    println!("{} matches to another object than the one looked at (sent or not)", s.wrong_matches);
    println!("the robot sees the card of {:.0} % of the selections; of those, sent per scene p10 {:.0} %, median {:.0} %", s.robot_sees_card_pct, s.sent_pct_of_seen_p10, s.sent_pct_of_seen_median);
    let mut worst: Vec<&SceneResult> = results.iter().filter(|r| !r.other_table).collect();
    worst.sort_by(|a, b| a.sent_pct().total_cmp(&b.sent_pct()));
    println!("worst scenes:");
    for r in worst.iter().take(5) {
        println!("  seed {}: {} of {} sent ({} objects, {} cards; the robot sees the card of {}); most frequent reasons:", r.seed, r.sent, r.selections, r.objects, r.cards, r.robot_sees_card);
        for (n, why) in top_reasons(&r.rejections, 3) {
            println!("    {n}x {why}");
        }
    }
}

/// The `n` most frequent rejections, grouped by their first clause (the
/// comparative verdict; what in the wild then said follows it), each cut
/// to one line.
fn top_reasons(rejections: &std::collections::BTreeMap<String, usize>, n: usize) -> Vec<(usize, String)> {
    let mut by_head: std::collections::BTreeMap<String, usize> = std::collections::BTreeMap::new();
    for (why, k) in rejections {
        // Numbers as '#', so that one reason with other counts groups as one.
        let mut head = String::new();
        for c in why.split(';').next().unwrap_or(why).chars() {
            let c = if c.is_ascii_digit() { '#' } else { c };
            if !((c == '#' || c == '.') && head.ends_with('#')) {
                head.push(c);
            }
        }
        *by_head.entry(head.trim().to_string()).or_default() += k;
    }
    let mut v: Vec<(usize, String)> = by_head.into_iter().map(|(k, n)| (n, k.chars().take(140).collect())).collect();
    v.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
    v.truncate(n);
    v
}
