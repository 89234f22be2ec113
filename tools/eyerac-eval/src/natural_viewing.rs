//! `eyerac-eval natural-viewing`: looking is not commanding. Tables from a
//! seed range of config/seeds.yml (`scene::random_case`), each viewed for
//! some minutes by a person who just looks around (`scene::natural_viewing`)
//! and now and then selects on purpose; the chain runs in process, as the
//! embedded default configures it, with scene-truth detectors. Counts per
//! 10 minutes of viewing what just looking selected and sent, and how the
//! intended selections fared (`evaluation::natural_viewing`).

use std::collections::BTreeMap;
use std::path::Path;

use eyerac::gaze_cursor::{CursorConfig, SelectionRule};
use eyerac_evaluation::Record;
use eyerac_evaluation::Spread;
use eyerac_evaluation::in_process::run;
use eyerac_evaluation::natural_viewing::{Judged, judge};
use eyerac_sim::scene::natural_viewing::{ActStep, Table, ViewingScript, natural_viewing};
use eyerac_sim::scene::random_case::{lookable, random_case};
use eyerac_sim::scene::scenario::{Scenario, repo_root_of, resolve_target};
use eyerac_sim::scene::spec::SceneSpec;
use eyre::eyre;
use serde::Serialize;

use crate::inproc::chain_for;
use crate::random_scenes::Generator;
use crate::{case_slug, dataflow_for, render_scale_of, score_case};

pub struct Plan<'a> {
    pub root: &'a Path,
    pub registry: &'a Path,
    pub range: &'a str,
    pub scenes: u64,
    pub minutes_per_scene: f64,
    /// An intended selection about this often, s.
    pub intended_every_s: f64,
    pub fps: f64,
    /// `env:` settings of the evaluation's dataflow changed (node, key,
    /// value): the selection rule under test, its times.
    pub envs: &'a [(String, String, String)],
    pub out: &'a Path,
}

/// The act a person makes to select on purpose under the gaze cursor's
/// rule: the paper's dwell, a look at the card twice the dwell long; look
/// again, a look at the card, away and back, each a little longer than its
/// dwell (the fixation detector reports a fixation ~0.3 s into it).
fn act_for(c: &CursorConfig) -> Vec<ActStep> {
    match c.selection_rule {
        SelectionRule::Dwell => vec![ActStep::Card(2.0 * c.dwell_s)],
        SelectionRule::LookAgain => vec![ActStep::Card(c.dwell_s + 0.4), ActStep::Away(0.5), ActStep::Card(c.confirm_dwell_s + 0.5)],
    }
}

fn rule_of(c: &CursorConfig) -> String {
    match c.selection_rule {
        SelectionRule::Dwell => format!("dwell (the paper's): GAZE_DWELL_S = {} s", c.dwell_s),
        SelectionRule::LookAgain => format!(
            "look-again: GAZE_DWELL_S = {} s, GAZE_CONFIRM_DWELL_S = {} s, GAZE_CONFIRM_WINDOW_S = {} s, GAZE_CONFIRM_AWAY_S = {} s, GAZE_CONFIRM_MAX_AWAY_S = {} s",
            c.dwell_s, c.confirm_dwell_s, c.confirm_window_s, c.confirm_away_s, c.confirm_max_away_s
        ),
    }
}

#[derive(Serialize)]
struct SceneResult {
    seed: u64,
    minutes: f64,
    cards: usize,
    intended: usize,
    intended_made: usize,
    intended_sent: usize,
    unintended_selections: usize,
    unintended_sends: usize,
}

#[derive(Serialize)]
pub struct Summary {
    pub seeds: String,
    pub scenes: usize,
    pub viewing_minutes: f64,
    /// The gaze cursor's selection rule the figures are for.
    pub selection_rule: String,
    pub unintended_selections: usize,
    pub unintended_selections_per_10min: f64,
    pub unintended_sends: usize,
    pub intended_looks: usize,
    /// Intended looks whose task was sent within 5 s.
    pub intended_selected_pct: f64,
    /// Intended looks the gaze cursor made a selection of within 5 s,
    /// sent or not (the selection rule's own part).
    pub intended_selection_made_pct: f64,
    pub intended_time_to_sent_s_p50: f64,
    pub intended_time_to_sent_s_p95: f64,
    pub skipped_seeds: Vec<u64>,
    pub detector: String,
    pub fps: f64,
    pub seconds: f64,
    pub command: String,
    pub commit: String,
}

/// What the user sees of `s`'s table at the start: the objects whose card
/// they see whole (with the card's centre) and the other objects in view.
fn table_of(s: &Scenario, scene: &SceneSpec) -> eyre::Result<Table> {
    let (_, truth) = s.render_user(0, 0.0).map_err(|e| eyre!(e))?;
    let mut carded = Vec::new();
    for t in truth.pictograms.iter().filter(|t| lookable(t)) {
        let c = resolve_target(&s.user_world, &format!("pictogram:{}", t.object_id)).map_err(|e| eyre!(e))?.ok_or_else(|| eyre!("a card without a place"))?;
        carded.push((t.object_id.clone(), [c.x, c.y, c.z]));
    }
    let plain = truth.objects.iter().filter(|o| o.bbox.is_some() && !carded.iter().any(|c| c.0 == o.id)).map(|o| o.id.clone()).collect();
    Ok(Table { carded, plain, centre: scene.table.centre, size: scene.table.size })
}

pub fn run_all(p: &Plan) -> eyre::Result<()> {
    let Generator { range, photos, catalog_path, objects_path, catalog: cat, library: lib, templates } = Generator::load(p.root, p.registry, p.range)?;
    std::fs::create_dir_all(p.out.join("cases"))?;
    let started = std::time::Instant::now();
    let commit = crate::commit_of(p.root);
    let (mut all, mut results, mut skipped, mut rule) = (Judged::default(), Vec::new(), Vec::new(), String::new());
    let mut unintended_csv = String::from("seed,selection_id,t_s,task,selected,sent,look_target,look_hold_s\n");
    let mut seconds_viewed = 0.0;
    for k in 0..p.scenes {
        let seed = range.seed(p.range, k)?;
        let mut case = random_case(seed, &templates, &lib, &cat, &photos, false, 1);
        case.scenario.name = format!("natural-{seed}");
        let dir = p.out.join("cases").join(&case.scenario.name);
        let path = case.write(&dir, &catalog_path, &objects_path).map_err(|e| eyre!(e))?;
        let mut s = Scenario::load(&path, &repo_root_of(&catalog_path)).map_err(|e| eyre!(e))?;
        let table = table_of(&s, &case.user_scene)?;
        let slug = case_slug(&s.spec.name);
        let yaml = dataflow_for(p.root, &path, p.fps, 0.1, Path::new("/dev/null"), &dir, &slug, p.envs)?;
        s.render_scale = render_scale_of(&yaml).unwrap_or(1.0);
        let chain = chain_for(p.root, &yaml, &s, p.fps)?;
        rule = rule_of(&chain.cursor);
        let script: ViewingScript = match natural_viewing(seed, &table, p.minutes_per_scene * 60.0, p.intended_every_s, &act_for(&chain.cursor)) {
            Ok(script) => script,
            Err(e) => {
                eprintln!("{}: {e}: skipped", s.spec.name);
                skipped.push(seed);
                continue;
            }
        };
        // Written with its script, so that the case reruns as it ran.
        case.scenario.gaze.looks = script.looks.clone();
        case.scenario.gaze.looped = false;
        case.write(&dir, &catalog_path, &objects_path).map_err(|e| eyre!(e))?;
        s.spec.gaze.looks = script.looks.clone();
        s.spec.gaze.looped = false;
        let made = run(&s, chain, usize::MAX, script.seconds, |_, _| {}).map_err(|e| eyre!(e))?;
        let outcomes = score_case(&s, &made.records, p.fps)?;
        let goals: BTreeMap<u64, f64> = made.records.iter().filter_map(|r| if let Record::Goal { rx, selection_id, .. } = r { Some((*selection_id, *rx)) } else { None }).collect();
        let j = judge(&script.intended, &outcomes, &goals, 1.0 / p.fps);
        for u in &j.unintended {
            let (i, _, _) = s.look_at(u.t).unwrap_or((0, 0, 0.0));
            let l = &script.looks[i.min(script.looks.len() - 1)];
            unintended_csv += &format!("{seed},{},{:.2},{},{},{},{},{:.2}\n", u.selection_id, u.t, u.task, u.selected.as_deref().unwrap_or(""), u.sent, l.target, l.hold_s);
        }
        crate::write_outcomes(&dir.join("outcomes.csv"), &outcomes)?;
        let r = SceneResult {
            seed,
            minutes: script.seconds / 60.0,
            cards: table.carded.len(),
            intended: j.intended,
            intended_made: j.intended_made,
            intended_sent: j.intended_sent,
            unintended_selections: j.unintended.len(),
            unintended_sends: j.unintended_sends(),
        };
        eprintln!(
            "{}: {:.1} min, {} cards: of {} intended, {} selected, {} sent; just looking: {} selections, {} sent ({:.0} s so far)",
            s.spec.name,
            r.minutes,
            r.cards,
            r.intended,
            r.intended_made,
            r.intended_sent,
            r.unintended_selections,
            r.unintended_sends,
            started.elapsed().as_secs_f64()
        );
        seconds_viewed += script.seconds;
        all.add(j);
        results.push(r);
    }
    let minutes = seconds_viewed / 60.0;
    let times = Spread::of(&all.time_to_sent_s);
    let summary = Summary {
        seeds: p.range.into(),
        scenes: results.len(),
        viewing_minutes: minutes,
        selection_rule: rule,
        unintended_selections: all.unintended.len(),
        unintended_selections_per_10min: if minutes > 0.0 { all.unintended.len() as f64 * 10.0 / minutes } else { f64::NAN },
        unintended_sends: all.unintended_sends(),
        intended_looks: all.intended,
        intended_selected_pct: if all.intended > 0 { 100.0 * all.intended_sent as f64 / all.intended as f64 } else { f64::NAN },
        intended_selection_made_pct: if all.intended > 0 { 100.0 * all.intended_made as f64 / all.intended as f64 } else { f64::NAN },
        intended_time_to_sent_s_p50: times.p50,
        intended_time_to_sent_s_p95: times.p95,
        skipped_seeds: skipped,
        detector: "scene-truth (simulated detectors: the selection rule and the matcher are judged)".into(),
        fps: p.fps,
        seconds: started.elapsed().as_secs_f64().round(),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        commit,
    };
    std::fs::write(p.out.join("summary.json"), serde_json::to_string_pretty(&summary)? + "\n")?;
    std::fs::write(p.out.join("unintended.csv"), unintended_csv)?;
    let mut csv = String::from("seed,minutes,cards,intended,intended_made,intended_sent,unintended_selections,unintended_sends\n");
    for r in &results {
        csv += &format!("{},{:.2},{},{},{},{},{},{}\n", r.seed, r.minutes, r.cards, r.intended, r.intended_made, r.intended_sent, r.unintended_selections, r.unintended_sends);
    }
    std::fs::write(p.out.join("scenes.csv"), csv)?;
    println!(
        "{} scenes ({}), {:.1} min of viewing, rule {}: just looking made {} selections ({:.1} per 10 min), {} sent; intended: of {} looks {:.1} % selected, {:.1} % sent within 5 s, look start → sent p50 {:.2} s, p95 {:.2} s",
        summary.scenes,
        summary.seeds,
        summary.viewing_minutes,
        summary.selection_rule,
        summary.unintended_selections,
        summary.unintended_selections_per_10min,
        summary.unintended_sends,
        summary.intended_looks,
        summary.intended_selection_made_pct,
        summary.intended_selected_pct,
        summary.intended_time_to_sent_s_p50,
        summary.intended_time_to_sent_s_p95
    );
    Ok(())
}
