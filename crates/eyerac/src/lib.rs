//! EyeRAC: eye-tracking-driven control for assistive robotic arms.
//!
//! This crate holds everything the dora nodes and operators share: the
//! message [`schema`], the Pupil Core protocol ([`pupil`]), the task
//! [`catalog`], the [`scene`] simulator and the counters every component
//! reports ([`telemetry`]). Nodes stay thin adapters over it.

pub mod catalog;
pub mod cvmat;
pub mod detector;
pub mod evaluation;
pub mod feedback;
pub mod gaze_cursor;
pub mod hand_over;
pub mod localizer;
pub mod matcher;
pub mod monitor;
pub mod pupil;
pub mod realsense;
pub mod robot;
pub mod scene;
pub mod seeds;
pub mod schema;
pub mod session;
pub mod settings;
pub mod telemetry;
pub mod workspace;
