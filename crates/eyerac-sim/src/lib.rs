//! EyeRAC's simulators: the ray-traced tabletop [`scene`] (scenarios, the
//! robot's RGB-D camera, the user's head camera and their truth), the
//! wire-exact Pupil Capture stand-in ([`capture`]) and the one registry of
//! which seeds train, tune and report ([`seeds`]). They may import the
//! production libraries (`eyerac`: the schema, the catalog, the card's
//! geometry); no production crate imports them (a test over `cargo
//! metadata` says so).

pub mod capture;
pub mod capture_node;
mod error;
pub mod scene;
pub mod seeds;

pub use error::SimError;
