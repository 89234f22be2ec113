//! The scene simulator: tabletop scenes with task pictograms, seen
//! consistently by the user's head-mounted world camera and by the robot's
//! eye-in-hand RGB-D camera, with per-frame ground truth. It is how the
//! system is run, tested and measured without hardware.
//!
//! Data (not code) describes what is simulated: `scenes/objects.yml` (object
//! library), `scenes/*.yml` (scenes), `scenarios/*.yml` (set-up cases).

pub mod camera;
pub mod detector;
pub mod export;
pub mod frame_clock;
pub mod geometry;
pub mod hand_eye_views;
pub mod natural_viewing;
pub mod pictogram;
pub mod random_case;
pub mod render;
pub mod rig;
pub mod robot_camera;
pub mod scenario;
pub mod spec;
pub mod texture;
pub mod truth;
pub mod world;

#[cfg(test)]
mod tests;
