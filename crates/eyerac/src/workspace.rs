//! The workspace: the box (robot base frame, metres) the arm may be sent
//! into. One setting, `EYERAC_WORKSPACE_M`, read by the localizer (which
//! refuses to make a goal outside it) and by every arm adapter (which
//! refuses to move outside it): a bad depth reading can put a target
//! metres away, and the localizer alone accepts any depth in 0.15–4 m.

use crate::settings::SettingError;

/// The setting's name: `x_min,x_max,y_min,y_max,z_min,z_max`, metres.
pub const SETTING: &str = "EYERAC_WORKSPACE_M";

/// An axis-aligned box in the robot base frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Workspace {
    pub min_m: [f64; 3],
    pub max_m: [f64; 3],
}

impl Default for Workspace {
    /// The reference rig's table (scenes/: 0.9 × 1.3 m, centred 0.62 m in
    /// front of the base, objects up to 0.3 m tall), with a margin. A real
    /// installation sets its own.
    fn default() -> Self {
        Self { min_m: [0.05, -0.8, -0.05], max_m: [1.2, 0.8, 0.6] }
    }
}

impl Workspace {
    /// `x_min,x_max,y_min,y_max,z_min,z_max`, finite, each min below its max.
    pub fn parse(s: &str) -> Result<Self, SettingError> {
        let bad = |expected: &str| SettingError::new(SETTING, s, expected);
        let v: Vec<f64> = s.split(',').map(|p| p.trim().parse::<f64>()).collect::<Result<_, _>>().map_err(|e| bad(&e.to_string()))?;
        let [x0, x1, y0, y1, z0, z1] = v[..] else { return Err(bad("six numbers x_min,x_max,y_min,y_max,z_min,z_max")) };
        let w = Self { min_m: [x0, y0, z0], max_m: [x1, y1, z1] };
        if v.iter().all(|a| a.is_finite()) && (0..3).all(|i| w.min_m[i] < w.max_m[i]) { Ok(w) } else { Err(bad("finite numbers, each min below its max")) }
    }

    /// From the settings source `get` (the default where unset).
    pub fn from_settings(get: impl Fn(&str) -> Option<String>) -> Result<Self, SettingError> {
        Self::read(&crate::settings::Settings::new(get))
    }

    pub fn read(s: &crate::settings::Settings) -> Result<Self, SettingError> {
        let d = Self::default();
        let shown = format!("{},{},{},{},{},{}", d.min_m[0], d.max_m[0], d.min_m[1], d.max_m[1], d.min_m[2], d.max_m[2]);
        Ok(s.custom(SETTING, "x_min,x_max,y_min,y_max,z_min,z_max", &shown, "the box in the base frame no goal is made or run outside", Self::parse)?.unwrap_or(d))
    }

    /// Why `p` (base frame, metres) is outside, or None inside. A NaN is
    /// outside.
    pub fn outside(&self, p: [f64; 3]) -> Option<String> {
        let inside = (0..3).all(|i| p[i] >= self.min_m[i] && p[i] <= self.max_m[i]);
        (!inside).then(|| {
            format!(
                "out of reach: ({:.2}, {:.2}, {:.2}) m is outside the workspace x {:.2}..{:.2}, y {:.2}..{:.2}, z {:.2}..{:.2} m",
                p[0], p[1], p[2], self.min_m[0], self.max_m[0], self.min_m[1], self.max_m[1], self.min_m[2], self.max_m[2]
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_workspace_parses_one_setting_and_refuses_a_bad_one() {
        let w = Workspace::parse("0.1, 1.0, -0.5, 0.5, 0, 0.4").unwrap();
        assert_eq!(w, Workspace { min_m: [0.1, -0.5, 0.0], max_m: [1.0, 0.5, 0.4] });
        for bad in ["1,2,3", "0.1,1,-0.5,0.5,0,nan", "1,0.1,-0.5,0.5,0,0.4", "a,b,c,d,e,f"] {
            assert_eq!(Workspace::parse(bad).unwrap_err().key, SETTING, "{bad}");
        }
        let get = |k: &str| (k == SETTING).then(|| "0,1,0,1,0,1".to_string());
        assert_eq!(Workspace::from_settings(get).unwrap().max_m, [1.0, 1.0, 1.0]);
        assert_eq!(Workspace::from_settings(|_| None).unwrap(), Workspace::default());
    }

    #[test]
    fn a_point_is_inside_or_told_why_not_and_nan_is_never_inside() {
        let w = Workspace::default();
        assert_eq!(w.outside([0.6, 0.0, 0.05]), None);
        assert!(w.outside([3.5, 0.0, 0.05]).unwrap().contains("out of reach"));
        assert!(w.outside([0.6, 0.0, -0.5]).is_some());
        assert!(w.outside([f64::NAN, 0.0, 0.05]).is_some());
    }
}
