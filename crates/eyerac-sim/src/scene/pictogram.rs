//! Task pictograms: each catalog task's icons (Apache-2.0 Material Design
//! Icons, assets/icons/mdi/LICENSE) drawn in one high-contrast frame, as SVG
//! for print and as raster textures for the simulator.

use crate::SimError;
use std::path::Path;

use super::texture::Texture;
use eyerac::catalog::{Catalog, Task};

/// The card's black frame (the matcher finds cards by it).
pub use eyerac::card::{FRAME_INSET, FRAME_STROKE};

/// Side of a rendered pictogram texture, pixels.
pub const TEXTURE_SIZE: u32 = 256;

fn icon_body(icons_dir: &Path, name: &str) -> Result<String, SimError> {
    let path = icons_dir.join(format!("{name}.svg"));
    let svg = std::fs::read_to_string(&path).map_err(SimError::io(&path))?;
    // Material Design Icons: one <svg viewBox="0 0 24 24"> around <path> elements.
    if !svg.contains("viewBox=\"0 0 24 24\"") {
        return Err(SimError::invalid(path.display(), "expected a 24×24 icon"));
    }
    let start = svg.find('>').map(|i| i + 1).ok_or_else(|| SimError::invalid(path.display(), "not SVG"))?;
    let end = svg.rfind("</svg>").ok_or_else(|| SimError::invalid(path.display(), "not SVG"))?;
    Ok(svg[start..end].to_string())
}

/// The pictogram of `task` as an SVG group in a 100×100 box (no <svg> wrapper).
pub fn group(task: &Task, icons_dir: &Path) -> Result<String, SimError> {
    let icons: Vec<String> = task.pictogram.icons.iter().map(|i| icon_body(icons_dir, i)).collect::<Result<_, _>>()?;
    let stop = task.pictogram.frame.as_deref() == Some("stop");
    let (frame, ink) = if stop {
        // Red octagon with a white hand, like a stop sign.
        let pts: Vec<String> = (0..8)
            .map(|i| {
                let a = (22.5 + 45.0 * i as f64).to_radians();
                format!("{:.2},{:.2}", 50.0 + 47.0 * a.cos(), 50.0 + 47.0 * a.sin())
            })
            .collect();
        (format!("<rect width=\"100\" height=\"100\" fill=\"#ffffff\"/><polygon points=\"{}\" fill=\"#c8102e\"/>", pts.join(" ")), "#ffffff")
    } else {
        (
            format!(
                "<rect width=\"100\" height=\"100\" fill=\"#ffffff\"/><rect x=\"{i}\" y=\"{i}\" width=\"{s}\" height=\"{s}\" rx=\"9\" fill=\"none\" stroke=\"#000000\" stroke-width=\"{FRAME_STROKE}\"/>",
                i = FRAME_INSET,
                s = 100.0 - 2.0 * FRAME_INSET
            ),
            "#000000",
        )
    };
    let placed = match (task.pictogram.layout.as_deref(), icons.as_slice()) {
        (None | Some("single"), [one]) => format!("<g transform=\"translate(20,20) scale(2.5)\">{one}</g>"),
        (Some("pour"), [from, into]) => format!("<g transform=\"translate(14,12) scale(1.9) rotate(-50 12 12)\">{from}</g><g transform=\"translate(44,42) scale(1.75)\">{into}</g>"),
        // An object held out on an open hand (hand over).
        (Some("give"), [object, hand]) => format!("<g transform=\"translate(46,13) scale(1.6)\">{object}</g><g transform=\"translate(11,37) scale(2.15)\">{hand}</g>"),
        (layout, _) => return Err(SimError::invalid(format!("task {:?}", task.name), format!("layout {layout:?} with {} icons", icons.len()))),
    };
    Ok(format!("{frame}<g fill=\"{ink}\">{placed}</g>"))
}

/// A standalone SVG document of one pictogram, `size_mm` wide.
pub fn svg(task: &Task, icons_dir: &Path, size_mm: f64) -> Result<String, SimError> {
    Ok(format!("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{size_mm}mm\" height=\"{size_mm}mm\" viewBox=\"0 0 100 100\">{}</svg>\n", group(task, icons_dir)?))
}

/// Rasterizes a pictogram to a BGR texture.
pub fn texture(task: &Task, icons_dir: &Path) -> Result<Texture, SimError> {
    let doc = svg(task, icons_dir, 50.0)?;
    let tree = resvg::usvg::Tree::from_str(&doc, &resvg::usvg::Options::default()).map_err(|e| SimError::invalid(format!("pictogram {}", task.name), e))?;
    let mut pix = resvg::tiny_skia::Pixmap::new(TEXTURE_SIZE, TEXTURE_SIZE).ok_or_else(|| SimError::invalid(format!("pictogram {}", task.name), "no pixmap"))?;
    let s = TEXTURE_SIZE as f32 / tree.size().width();
    resvg::render(&tree, resvg::tiny_skia::Transform::from_scale(s, s), &mut pix.as_mut());
    // Opaque everywhere (white card), so premultiplied RGBA is plain RGB.
    let bgr: Vec<u8> = pix.data().chunks_exact(4).flat_map(|p| [p[2], p[1], p[0]]).collect();
    Ok(Texture::from_bgr(TEXTURE_SIZE as usize, TEXTURE_SIZE as usize, &bgr))
}

/// A printable A4 sheet with every pictogram at `size_mm`, names underneath,
/// and a 50 mm scale bar to check the print scale.
pub fn sheet(catalog: &Catalog, icons_dir: &Path, size_mm: f64) -> Result<String, SimError> {
    let (page_w, page_h, margin, gap) = (210.0, 297.0, 15.0, 12.0);
    let cols = ((page_w - 2.0 * margin + gap) / (size_mm + gap)).floor().max(1.0) as usize;
    let mut body = String::new();
    for (i, t) in catalog.tasks.iter().enumerate() {
        let (c, r) = (i % cols, i / cols);
        let x = margin + c as f64 * (size_mm + gap);
        let y = margin + 12.0 + r as f64 * (size_mm + gap + 6.0);
        if y + size_mm > page_h - margin {
            return Err(SimError::invalid(format!("{} pictograms of {size_mm} mm", catalog.tasks.len()), "do not fit one A4 page"));
        }
        let k = size_mm / 100.0;
        body += &format!(
            "<g transform=\"translate({x},{y}) scale({k})\">{}</g>\n<text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"4\" text-anchor=\"middle\">{}</text>\n",
            group(t, icons_dir)?,
            x + size_mm / 2.0,
            y + size_mm + 5.0,
            t.name
        );
    }
    Ok(format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{page_w}mm\" height=\"{page_h}mm\" viewBox=\"0 0 {page_w} {page_h}\">\n\
<rect width=\"{page_w}\" height=\"{page_h}\" fill=\"#ffffff\"/>\n\
<text x=\"{margin}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"5\">EyeRAC task pictograms, {size_mm} mm. Print at 100 % (no fit-to-page); the bar below is 50 mm.</text>\n\
<rect x=\"{margin}\" y=\"{}\" width=\"50\" height=\"2\" fill=\"#000000\"/>\n{body}</svg>\n",
        margin,
        margin + 4.0
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn repo() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
    }

    #[test]
    fn every_catalog_pictogram_renders_and_they_differ() {
        let cat = Catalog::load(&repo().join("config/tasks.yml")).unwrap();
        let icons = repo().join("assets/icons");
        let tex: Vec<Texture> = cat.tasks.iter().map(|t| texture(t, &icons).unwrap()).collect();
        for (i, a) in tex.iter().enumerate() {
            let ink = a.data.iter().filter(|p| p[0] + p[1] + p[2] < 600.0).count();
            assert!(ink > 4000, "{}: {ink} inked pixels", cat.tasks[i].name);
            for (j, b) in tex.iter().enumerate().skip(i + 1) {
                let diff = a.data.iter().zip(&b.data).filter(|(p, q)| (p[1] - q[1]).abs() > 100.0).count();
                assert!(diff > 2500, "{} and {} look alike ({diff} pixels differ)", cat.tasks[i].name, cat.tasks[j].name);
            }
        }
    }

    #[test]
    fn committed_sheet_is_what_the_catalog_makes() {
        let cat = Catalog::load(&repo().join("config/tasks.yml")).unwrap();
        let made = sheet(&cat, &repo().join("assets/icons"), 50.0).unwrap();
        let committed = std::fs::read_to_string(repo().join("assets/pictograms/sheet-a4-50mm.svg")).unwrap();
        assert!(made == committed, "run `eyerac-scene pictograms` to regenerate assets/pictograms");
    }

    #[test]
    fn unknown_icon_is_an_error() {
        let mut t = Catalog::load(&repo().join("config/tasks.yml")).unwrap().tasks[0].clone();
        t.pictogram.icons = vec!["mdi/no-such-icon".into()];
        assert!(texture(&t, &repo().join("assets/icons")).unwrap_err().to_string().contains("no-such-icon"));
    }
}
