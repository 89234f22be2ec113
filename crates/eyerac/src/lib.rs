//! EyeRAC: eye-tracking-driven control for assistive robotic arms.
//!
//! The production libraries, everything the dora nodes and operators
//! share: the message [`schema`], the Pupil Core protocol ([`pupil`]), the
//! task [`catalog`], the printed [`card`], the components (gaze cursor,
//! detector, matcher, localizer, feedback, the arm contract in [`robot`])
//! and the counters every component reports ([`telemetry`]). Nodes stay
//! thin adapters over it. It imports no simulator and no evaluation: those
//! (`eyerac-sim`, `eyerac-evaluation`) sit on top of it, and
//! tests/layers.rs fails if a production crate reaches them.

pub mod card;
pub mod catalog;
pub mod clock;
pub mod component;
pub mod cvmat;
pub mod detector;
pub mod feedback;
pub mod gaze_cursor;
pub mod hand_eye;
pub mod hand_over;
pub mod localizer;
pub mod matcher;
pub mod monitor;
pub mod pupil;
pub mod realsense;
pub mod robot;
pub mod session;
pub mod session_replay;
pub mod settings;
pub mod stats;
pub mod telemetry;
pub mod transforms;
pub mod workspace;

/// The message schema, its own crate at the bottom of the layers.
pub use eyerac_schema as schema;
