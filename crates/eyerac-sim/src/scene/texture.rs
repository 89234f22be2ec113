//! Surface appearance: real photographs (Debian's opencv-doc and the
//! scikit-image wheel's data, both installed by scripts/setup), project-made
//! procedural patterns seeded from the scene file, and pictogram cards.

use crate::SimError;
use std::path::{Path, PathBuf};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Where `opencv:` photo names live.
pub use eyerac::cvmat::OPENCV_DATA;

/// Colours in data files are RGB (as people write them); textures are BGR.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(rename_all = "lowercase", deny_unknown_fields)]
pub enum TextureSpec {
    Solid([u8; 3]),
    Photo {
        /// `opencv:<name>`, `skimage:<name>` or a path relative to the scene file.
        file: String,
        /// x, y, width, height in the photo's pixels.
        #[serde(default)]
        crop: Option<[u32; 4]>,
    },
    Pattern {
        kind: PatternKind,
        base: [u8; 3],
        accent: [u8; 3],
        #[serde(default)]
        text: Option<String>,
        #[serde(default)]
        seed: u64,
    },
}

#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum PatternKind {
    /// A product label: band with text, printed shapes around it.
    Label,
    Stripes,
    Wood,
    Metal,
    Speckle,
    Checks,
}

/// A BGR float image sampled with wrap-around bilinear filtering.
#[derive(Debug, Clone)]
pub struct Texture {
    pub width: usize,
    pub height: usize,
    pub data: Vec<[f32; 3]>,
    /// How many times the image repeats across the surface (u, v).
    pub repeat: [f64; 2],
}

impl Texture {
    pub fn solid(rgb: [u8; 3]) -> Self {
        Self { width: 1, height: 1, data: vec![[rgb[2] as f32, rgb[1] as f32, rgb[0] as f32]], repeat: [1.0, 1.0] }
    }

    pub fn from_bgr(width: usize, height: usize, bgr: &[u8]) -> Self {
        let data = bgr.chunks_exact(3).map(|p| [p[0] as f32, p[1] as f32, p[2] as f32]).collect();
        Self { width, height, data, repeat: [1.0, 1.0] }
    }

    pub fn with_repeat(mut self, repeat: [f64; 2]) -> Self {
        self.repeat = repeat;
        self
    }

    pub fn sample(&self, uv: [f64; 2]) -> [f32; 3] {
        if self.data.len() == 1 {
            return self.data[0];
        }
        let (w, h) = (self.width as f64, self.height as f64);
        let x = (uv[0] * self.repeat[0]).rem_euclid(1.0) * w - 0.5;
        let y = (uv[1] * self.repeat[1]).rem_euclid(1.0) * h - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = ((x - x0) as f32, (y - y0) as f32);
        let wrap = |v: f64, n: usize| (v as i64).rem_euclid(n as i64) as usize;
        let (xa, xb) = (wrap(x0, self.width), wrap(x0 + 1.0, self.width));
        let (ya, yb) = (wrap(y0, self.height), wrap(y0 + 1.0, self.height));
        let px = |x: usize, y: usize| self.data[y * self.width + x];
        let (a, b, c, d) = (px(xa, ya), px(xb, ya), px(xa, yb), px(xb, yb));
        let mut out = [0.0f32; 3];
        for i in 0..3 {
            let top = a[i] + (b[i] - a[i]) * fx;
            let bot = c[i] + (d[i] - c[i]) * fx;
            out[i] = top + (bot - top) * fy;
        }
        out
    }
}

/// Resolves a photo name to a file.
pub fn photo_path(file: &str, scene_dir: &Path) -> Result<PathBuf, SimError> {
    if let Some(name) = file.strip_prefix("opencv:") {
        let p = Path::new(OPENCV_DATA).join(name);
        return if p.is_file() { Ok(p) } else { Err(SimError::invalid(p.display(), "missing (apt-get install opencv-doc; scripts/setup does)")) };
    }
    if let Some(name) = file.strip_prefix("skimage:") {
        let mut roots: Vec<PathBuf> = std::env::var_os("PYTHONPATH").map(|v| std::env::split_paths(&v).collect()).unwrap_or_default();
        if let Some(r) = std::env::var_os("EYERAC_ROOT") {
            roots.push(Path::new(&r).join(".deps/python"));
        }
        // The repository's own .deps, found from the scene file's folder.
        for anc in scene_dir.ancestors() {
            roots.push(anc.join(".deps/python"));
        }
        return roots
            .iter()
            .map(|r| r.join("skimage/data").join(name))
            .find(|p| p.is_file())
            .ok_or_else(|| SimError::invalid(format!("skimage:{name}"), "scikit-image data not found (run scripts/setup)"));
    }
    let p = scene_dir.join(file);
    if p.is_file() { Ok(p) } else { Err(SimError::invalid(p.display(), "missing")) }
}

pub fn read_photo(path: &Path, crop: Option<[u32; 4]>) -> Result<Texture, SimError> {
    use opencv::prelude::*;
    let name = path.to_str().ok_or_else(|| SimError::invalid(path.display(), "not UTF-8"))?;
    let m = opencv::imgcodecs::imread(name, opencv::imgcodecs::IMREAD_COLOR)?;
    if m.empty() {
        return Err(SimError::invalid(path.display(), "cannot read image"));
    }
    let (w, h) = (m.cols() as u32, m.rows() as u32);
    let bytes = m.data_bytes()?;
    let [cx, cy, cw, ch] = crop.unwrap_or([0, 0, w, h]);
    if cw == 0 || ch == 0 || cx + cw > w || cy + ch > h {
        return Err(SimError::invalid(path.display(), format!("crop {:?} outside the {w}×{h} image", [cx, cy, cw, ch])));
    }
    let mut out = Vec::with_capacity((cw * ch * 3) as usize);
    for y in cy..cy + ch {
        let row = (y * w + cx) as usize * 3;
        out.extend_from_slice(&bytes[row..row + cw as usize * 3]);
    }
    Ok(Texture::from_bgr(cw as usize, ch as usize, &out))
}

/// Smooth seeded value noise in [0, 1], period `cells` over [0, 1).
struct ValueNoise {
    cells: usize,
    grid: Vec<f32>,
}

impl ValueNoise {
    fn new(rng: &mut ChaCha8Rng, cells: usize) -> Self {
        Self { cells, grid: (0..cells * cells).map(|_| rng.random::<f32>()).collect() }
    }
    fn at(&self, u: f64, v: f64) -> f32 {
        let n = self.cells;
        let (x, y) = (u.rem_euclid(1.0) * n as f64, v.rem_euclid(1.0) * n as f64);
        let (x0, y0) = (x.floor() as usize % n, y.floor() as usize % n);
        let (x1, y1) = ((x0 + 1) % n, (y0 + 1) % n);
        let s = |t: f64| (t * t * (3.0 - 2.0 * t)) as f32;
        let (fx, fy) = (s(x.fract()), s(y.fract()));
        let g = |x: usize, y: usize| self.grid[y * n + x];
        let top = g(x0, y0) + (g(x1, y0) - g(x0, y0)) * fx;
        let bot = g(x0, y1) + (g(x1, y1) - g(x0, y1)) * fx;
        top + (bot - top) * fy
    }
}

fn mix(a: [u8; 3], b: [u8; 3], t: f32) -> [f32; 3] {
    // RGB in → BGR out.
    let t = t.clamp(0.0, 1.0);
    [2, 1, 0].map(|i| a[i] as f32 + (b[i] as f32 - a[i] as f32) * t)
}

pub const PATTERN_SIZE: usize = 256;

/// A project-made pattern, deterministic from its seed.
pub fn pattern(kind: PatternKind, base: [u8; 3], accent: [u8; 3], text: Option<&str>, seed: u64) -> Result<Texture, SimError> {
    let n = PATTERN_SIZE;
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5EED_7E47);
    let noise = ValueNoise::new(&mut rng, 16);
    let fine = ValueNoise::new(&mut rng, 64);
    let mut data = vec![[0.0f32; 3]; n * n];
    for y in 0..n {
        for x in 0..n {
            let (u, v) = (x as f64 / n as f64, y as f64 / n as f64);
            let t = match kind {
                PatternKind::Wood => {
                    let ring = ((v * 9.0 + noise.at(u, v) as f64 * 2.5) * std::f64::consts::TAU).sin() * 0.5 + 0.5;
                    (ring as f32) * 0.7 + fine.at(u * 3.0, v) * 0.3
                }
                PatternKind::Metal => (v as f32) * 0.5 + fine.at(u * 0.2, v * 4.0) * 0.3 + noise.at(u, v) * 0.2,
                PatternKind::Speckle => {
                    if fine.at(u, v) > 0.78 {
                        1.0
                    } else {
                        noise.at(u, v) * 0.25
                    }
                }
                PatternKind::Checks => {
                    let c = ((u * 8.0).floor() + (v * 8.0).floor()) as i64 % 2;
                    c as f32 * 0.85 + fine.at(u, v) * 0.15
                }
                PatternKind::Stripes => {
                    if ((u + v) * 10.0 + noise.at(u, v) as f64 * 0.6).fract() < 0.45 {
                        1.0
                    } else {
                        0.0
                    }
                }
                PatternKind::Label => {
                    if (0.36..0.64).contains(&v) {
                        1.0
                    } else {
                        fine.at(u, v) * 0.15
                    }
                }
            };
            data[y * n + x] = mix(base, accent, t);
        }
    }
    if kind == PatternKind::Label {
        // Printed shapes above and below the band: corners for feature matching.
        for _ in 0..14 {
            let (cx, cy): (usize, usize) = (rng.random_range(0..n), if rng.random() { rng.random_range(8..80) } else { rng.random_range(176..248) });
            let r = rng.random_range(5..16usize);
            let colour = mix(accent, [rng.random(), rng.random(), rng.random()], 0.5);
            let square = rng.random::<bool>();
            for y in cy.saturating_sub(r)..(cy + r).min(n) {
                for x in cx.saturating_sub(r)..(cx + r).min(n) {
                    let (dx, dy) = (x as i64 - cx as i64, y as i64 - cy as i64);
                    if square || dx * dx + dy * dy <= (r * r) as i64 {
                        data[y * n + x] = colour;
                    }
                }
            }
        }
    }
    let mut tex = Texture { width: n, height: n, data, repeat: [1.0, 1.0] };
    if let Some(text) = text {
        draw_text(&mut tex, text, base)?;
    }
    Ok(tex)
}

/// Writes `text` across the middle of a texture (opencv's Hershey font, so
/// no font files are needed).
fn draw_text(tex: &mut Texture, text: &str, rgb: [u8; 3]) -> Result<(), SimError> {
    use opencv::core::{CV_8UC3, Mat, Point, Scalar};
    use opencv::prelude::*;
    let (w, h) = (tex.width as i32, tex.height as i32);
    let mut m = Mat::new_rows_cols_with_default(h, w, CV_8UC3, Scalar::all(0.0))?;
    let font = opencv::imgproc::FONT_HERSHEY_DUPLEX;
    let mut base = 0;
    let size = opencv::imgproc::get_text_size(text, font, 1.0, 2, &mut base)?;
    let scale = (w as f64 * 0.85 / size.width.max(1) as f64).min(h as f64 * 0.22 / size.height.max(1) as f64);
    let tw = (size.width as f64 * scale) as i32;
    let th = (size.height as f64 * scale) as i32;
    let org = Point::new((w - tw) / 2, (h + th) / 2);
    opencv::imgproc::put_text(&mut m, text, org, font, scale, Scalar::all(255.0), (3.0 * scale).max(2.0) as i32, opencv::imgproc::LINE_AA, false)?;
    let mask = m.data_bytes()?;
    let ink = [rgb[2] as f32, rgb[1] as f32, rgb[0] as f32];
    for (i, px) in tex.data.iter_mut().enumerate() {
        let a = mask[i * 3] as f32 / 255.0;
        for c in 0..3 {
            px[c] = px[c] * (1.0 - a) + ink[c] * a;
        }
    }
    Ok(())
}

/// Loads a texture from its spec.
pub fn load(spec: &TextureSpec, scene_dir: &Path) -> Result<Texture, SimError> {
    match spec {
        TextureSpec::Solid(rgb) => Ok(Texture::solid(*rgb)),
        TextureSpec::Photo { file, crop } => read_photo(&photo_path(file, scene_dir)?, *crop),
        TextureSpec::Pattern { kind, base, accent, text, seed } => pattern(*kind, *base, *accent, text.as_deref(), *seed),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patterns_are_deterministic_and_seed_dependent() {
        let a = pattern(PatternKind::Label, [200, 30, 30], [250, 250, 250], Some("AQUA"), 3).unwrap();
        let b = pattern(PatternKind::Label, [200, 30, 30], [250, 250, 250], Some("AQUA"), 3).unwrap();
        let c = pattern(PatternKind::Label, [200, 30, 30], [250, 250, 250], Some("AQUA"), 4).unwrap();
        assert_eq!(a.data, b.data);
        assert_ne!(a.data, c.data);
    }

    #[test]
    fn sampling_wraps_and_interpolates() {
        let t = Texture::from_bgr(2, 1, &[0, 0, 0, 100, 100, 100]);
        assert_eq!(t.sample([0.25, 0.5])[0], 0.0);
        assert_eq!(t.sample([0.75, 0.5])[0], 100.0);
        assert_eq!(t.sample([1.25, 0.5]), t.sample([0.25, 0.5]));
        assert!((t.sample([0.5, 0.5])[0] - 50.0).abs() < 1e-3);
    }

    #[test]
    fn photos_resolve_with_clear_errors() {
        let e = photo_path("opencv:no-such.png", Path::new(".")).unwrap_err();
        assert!(e.to_string().contains("opencv-doc"), "{e}");
        let e = photo_path("nothing-here.png", Path::new("/nonexistent")).unwrap_err();
        assert!(e.to_string().contains("missing"), "{e}");
        let p = photo_path("opencv:box.png", Path::new(".")).unwrap();
        let t = read_photo(&p, Some([10, 10, 50, 40])).unwrap();
        assert_eq!((t.width, t.height), (50, 40));
        assert!(read_photo(&p, Some([0, 0, 5000, 10])).unwrap_err().to_string().contains("outside"));
    }
}
