//! What can go wrong in the simulators: one error type for the crate, so a
//! caller can tell a missing file from a scene that cannot be, and from
//! OpenCV or ZeroMQ failing underneath.

use std::fmt::Display;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A file or folder that could not be read or written.
    #[error("{}: {source}", path.display())]
    Io { path: PathBuf, source: std::io::Error },
    /// A YAML file (scene, scenario, object library, gaze script, dataflow) that does not parse.
    #[error("{}: {source}", path.display())]
    Yaml { path: PathBuf, source: serde_yaml::Error },
    /// A value that does not serialise (a generated scenario, a truth record).
    #[error("{what}: {source}")]
    Serialise { what: String, source: Box<dyn std::error::Error + Send + Sync> },
    /// A description that parses but cannot be simulated, or a request the
    /// simulator cannot meet: what (a file, a look target, a camera), and why.
    #[error("{what}: {why}")]
    Invalid { what: String, why: String },
    #[error(transparent)]
    Catalog(#[from] eyerac::catalog::CatalogError),
    #[error("OpenCV: {0}")]
    OpenCv(#[from] opencv::Error),
    #[error(transparent)]
    Mat(#[from] eyerac::cvmat::MatError),
    #[error("ZeroMQ: {0}")]
    Zmq(#[from] zmq::Error),
    #[error(transparent)]
    Frame(#[from] eyerac::pupil::frames::FrameError),
    #[error(transparent)]
    Seeds(#[from] crate::seeds::SeedError),
    #[error(transparent)]
    HandEye(#[from] eyerac::hand_eye::HandEyeError),
    #[error(transparent)]
    Views(#[from] eyerac::hand_eye::ViewsError),
}

impl SimError {
    pub fn invalid(what: impl Display, why: impl Display) -> Self {
        Self::Invalid { what: what.to_string(), why: why.to_string() }
    }

    /// For `map_err`: an I/O error on `path`.
    pub fn io(path: &Path) -> impl FnOnce(std::io::Error) -> Self + '_ {
        move |source| Self::Io { path: path.to_path_buf(), source }
    }

    /// For `map_err`: `path` does not parse as YAML of the expected shape.
    pub fn yaml(path: &Path) -> impl FnOnce(serde_yaml::Error) -> Self + '_ {
        move |source| Self::Yaml { path: path.to_path_buf(), source }
    }

    /// For `map_err`: `what` does not serialise.
    pub fn serialise<E: std::error::Error + Send + Sync + 'static>(what: impl Display) -> impl FnOnce(E) -> Self {
        let what = what.to_string();
        move |e| Self::Serialise { what, source: Box::new(e) }
    }

    /// The same error, said of `what` (a file, a scenario): an I/O or
    /// parse error names its file already and stays as it is.
    pub fn of(self, what: impl Display) -> Self {
        match self {
            e @ (Self::Io { .. } | Self::Yaml { .. }) => e,
            Self::Invalid { what: inner, why } => Self::Invalid { what: format!("{what}: {inner}"), why },
            e => Self::Invalid { what: what.to_string(), why: e.to_string() },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_error_says_what_it_is_about_and_why() {
        let e = SimError::invalid("scenes/a.yml", "gaze.looks is empty");
        assert_eq!(e.to_string(), "scenes/a.yml: gaze.looks is empty");
        assert_eq!(e.of("SU1").to_string(), "SU1: scenes/a.yml: gaze.looks is empty");
        let missing = std::fs::read_to_string("/no/such/file").map_err(SimError::io(Path::new("/no/such/file"))).unwrap_err();
        assert!(matches!(missing, SimError::Io { .. }) && missing.to_string().starts_with("/no/such/file: "), "{missing}");
        // A file's own error is not wrapped again.
        assert!(matches!(missing.of("SU1"), SimError::Io { .. }));
    }
}
