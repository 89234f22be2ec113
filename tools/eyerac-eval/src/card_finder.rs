//! `eyerac-eval card-finder`: the matcher's card finder alone
//! (`eyerac_evaluation::card_finder`) on the generated tables of
//! `random-scenes`, by card size, slant and light — seconds, where the
//! whole benchmark takes tens of minutes. Each missed card's surroundings
//! are written for a person to look at.

use std::path::Path;

use eyerac::matcher::card::{self, Quad};
use eyerac_evaluation::card_finder::{CardSeen, cards_of_case, found_pct};
use eyerac_sim::scene::random_case::random_case;
use eyerac_sim::scene::scenario::{Scenario, repo_root_of};
use eyre::eyre;
use opencv::core::{Mat, Rect};
use opencv::prelude::*;
use serde::Serialize;

use crate::random_scenes::Generator;

pub struct Plan<'a> {
    pub root: &'a Path,
    pub registry: &'a Path,
    pub range: &'a str,
    pub scenes: u64,
    pub robot_camera: &'a str,
    /// The user's frames' render scale (the embedded dataflow's by default).
    pub user_render_scale: f64,
    pub out: &'a Path,
}

/// A card seen, with its table.
struct Row {
    seed: u64,
    /// The scene's light gain (dim < 1 < bright).
    light_gain: f64,
    card: CardSeen,
}

#[derive(Serialize)]
pub struct Summary {
    pub seeds: String,
    pub scenes: u64,
    pub robot_cards: usize,
    /// Found around the card's object's box (the card that decides).
    pub robot_box_found_pct: Option<f64>,
    /// Found in the whole image (the rivals of the card that decides).
    pub robot_image_found_pct: Option<f64>,
    /// Quads found in the robot's images where no card is.
    pub robot_spurious: usize,
    /// The whole image's search, per robot frame, ms (p50).
    pub image_search_ms_p50: Option<f64>,
    pub user_cards: usize,
    pub user_found_pct: Option<f64>,
    pub robot_camera: String,
    pub user_render_scale: f64,
    pub command: String,
}

/// A missed card's surroundings (its bounds grown by its side), scaled up
/// ×4: `dir/miss-<view>-<object>.png`.
fn write_miss(dir: &Path, c: &CardSeen, gray: &Mat) -> eyre::Result<()> {
    let q: &Quad = &c.quad;
    let (x0, y0, x1, y1) = card::bounds(q);
    let s = card::side_of(q);
    let r = Rect::new((x0 - s) as i32, (y0 - s) as i32, (x1 - x0 + 2.0 * s) as i32, (y1 - y0 + 2.0 * s) as i32) & Rect::new(0, 0, gray.cols(), gray.rows());
    if r.width <= 0 || r.height <= 0 {
        return Ok(());
    }
    let region = Mat::roi(gray, r)?;
    let mut big = Mat::default();
    opencv::imgproc::resize(&region, &mut big, opencv::core::Size::new(0, 0), 4.0, 4.0, opencv::imgproc::INTER_NEAREST)?;
    opencv::imgcodecs::imwrite_def(dir.join(format!("miss-{}-{}.png", c.view, c.object)), &big)?;
    Ok(())
}

pub fn run_all(p: &Plan) -> eyre::Result<()> {
    let g = Generator::load(p.root, p.registry, p.range)?;
    std::fs::create_dir_all(p.out.join("cases"))?;
    let (mut rows, mut spurious, mut image_ms) = (Vec::new(), 0usize, Vec::new());
    for k in 0..p.scenes {
        let seed = g.range.seed(p.range, k)?;
        let mut case = random_case(seed, &g.templates, &g.library, &g.catalog, &g.photos, false, 1);
        case.scenario.robot.camera = p.robot_camera.into();
        let light_gain = case.user_scene.lighting.gain;
        let dir = p.out.join("cases").join(&case.scenario.name);
        let path = case.write(&dir, &g.catalog_path, &g.objects_path).map_err(|e| eyre!(e))?;
        let mut s = Scenario::load(&path, &repo_root_of(&g.catalog_path)).map_err(|e| eyre!(e))?;
        s.render_scale = p.user_render_scale;
        let found = cards_of_case(&s).map_err(|e| eyre!(e))?;
        spurious += found.robot_spurious;
        image_ms.push(found.image_search_ms);
        for c in found.cards.iter().filter(|c| !c.found) {
            write_miss(&dir, c, if c.view == "user" { &found.user_gray } else { &found.robot_gray })?;
        }
        let of = |v: &str| (found.cards.iter().filter(|c| c.view == v && c.found).count(), found.cards.iter().filter(|c| c.view == v).count());
        let ((bf, bn), (rf, rn), (uf, un)) = (of("robot-box"), of("robot-image"), of("user"));
        eprintln!("{}: the robot found {bf} of {bn} cards around their boxes, {rf} of {rn} in its whole image; the user {uf} of {un}", case.scenario.name);
        rows.extend(found.cards.into_iter().map(|card| Row { seed, light_gain, card }));
    }
    let cards: Vec<CardSeen> = rows.iter().map(|r| r.card.clone()).collect();
    image_ms.sort_by(f64::total_cmp);
    let summary = Summary {
        seeds: p.range.into(),
        scenes: p.scenes,
        robot_cards: cards.iter().filter(|c| c.view == "robot-image").count(),
        robot_box_found_pct: found_pct(&cards, "robot-box"),
        robot_image_found_pct: found_pct(&cards, "robot-image"),
        robot_spurious: spurious,
        image_search_ms_p50: image_ms.get(image_ms.len() / 2).copied(),
        user_cards: cards.iter().filter(|c| c.view == "user").count(),
        user_found_pct: found_pct(&cards, "user"),
        robot_camera: p.robot_camera.into(),
        user_render_scale: p.user_render_scale,
        command: std::env::args().collect::<Vec<_>>().join(" "),
    };
    std::fs::write(p.out.join("summary.json"), serde_json::to_string_pretty(&summary)? + "\n")?;
    let mut csv = String::from("seed,view,object,task,side_px,aspect,light_gain,found,corner_err_px\n");
    for r in &rows {
        let c = &r.card;
        csv += &format!(
            "{},{},{},{},{:.1},{:.2},{:.2},{},{}\n",
            r.seed,
            c.view,
            c.object,
            c.task,
            c.side_px,
            c.aspect,
            r.light_gain,
            c.found,
            c.corner_err_px.map_or(String::new(), |e| format!("{e:.1}"))
        );
    }
    std::fs::write(p.out.join("cards.csv"), csv)?;
    print_summary(&summary, &rows);
    Ok(())
}

fn print_summary(s: &Summary, rows: &[Row]) {
    let pct = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.1} %"));
    println!(
        "card finder on {} ({} tables): the robot sees {} cards, finds {} around their boxes and {} in its whole image ({} spurious quads, {:.1} ms p50 a frame); the user {} of {}",
        s.seeds,
        s.scenes,
        s.robot_cards,
        pct(s.robot_box_found_pct),
        pct(s.robot_image_found_pct),
        s.robot_spurious,
        s.image_search_ms_p50.unwrap_or(f64::NAN),
        pct(s.user_found_pct),
        s.user_cards
    );
    for view in ["robot-box", "robot-image", "user"] {
        println!("{view}: found / cards by side (px), aspect and light");
        let row = |label: String, pick: &dyn Fn(&Row) -> bool| {
            let n = rows.iter().filter(|r| r.card.view == view && pick(r)).count();
            let f = rows.iter().filter(|r| r.card.view == view && pick(r) && r.card.found).count();
            if n > 0 {
                println!("  {label:>18}: {f:>3} / {n:<3} ({:.0} %)", 100.0 * f as f64 / n as f64);
            }
        };
        for (lo, hi) in [(0.0, 20.0), (20.0, 30.0), (30.0, 40.0), (40.0, 60.0), (60.0, 100.0), (100.0, f64::INFINITY)] {
            row(format!("side {lo:.0}–{hi:.0}"), &|r: &Row| r.card.side_px >= lo && r.card.side_px < hi);
        }
        for (lo, hi) in [(0.0, 0.5), (0.5, 0.7), (0.7, 0.85), (0.85, 1.01)] {
            row(format!("aspect {lo:.2}–{hi:.2}"), &|r: &Row| r.card.aspect >= lo && r.card.aspect < hi);
        }
        for (lo, hi) in [(0.0, 0.8), (0.8, 1.0), (1.0, 2.0)] {
            row(format!("light {lo:.1}–{hi:.1}"), &|r: &Row| r.light_gain >= lo && r.light_gain < hi);
        }
    }
}
