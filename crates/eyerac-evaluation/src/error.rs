//! What can go wrong in an evaluation: one error type for the crate, so a
//! benchmark can tell the simulator failing from a component refusing to
//! start or a case that cannot be run.

use std::fmt::Display;

#[derive(Debug, thiserror::Error)]
pub enum EvalError {
    #[error(transparent)]
    Sim(#[from] eyerac_sim::SimError),
    #[error(transparent)]
    Setting(#[from] eyerac::settings::SettingError),
    #[error(transparent)]
    Match(#[from] eyerac::matcher::MatchError),
    #[error("object model: {0}")]
    Detector(#[from] eyerac::detector::DetectorError),
    #[error("robot camera: {0}")]
    Geometry(#[from] eyerac::localizer::GeometryError),
    #[error(transparent)]
    Mat(#[from] eyerac::cvmat::MatError),
    #[error("OpenCV: {0}")]
    OpenCv(#[from] opencv::Error),
    /// A case or a request the evaluation cannot run: what, and why.
    #[error("{what}: {why}")]
    Invalid { what: String, why: String },
}

impl EvalError {
    pub fn invalid(what: impl Display, why: impl Display) -> Self {
        Self::Invalid { what: what.to_string(), why: why.to_string() }
    }
}
