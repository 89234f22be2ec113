//! The EyeRAC message schema: the one place that defines what travels between
//! nodes and operators, as Rust types and as Arrow structs.
//!
//! Each message is a single-row Arrow `Struct` whose dora type URN is declared
//! in `types/eyerac/v1.yml`; a contract test checks that the two agree field for
//! field. Std-compatible messages (`Image`, `Detections`, `PointCloud`, `Pose`)
//! are supersets of dora's `std/` types, so std consumers can read them.
//!
//! Conventions:
//! - `timestamp` is seconds on the *source device's* clock (Pupil time for the
//!   eye tracker, the camera's clock for the robot camera); `host_timestamp` is
//!   the same instant on this host's Unix clock, from the source's offset estimate.
//! - Boxes are in pixels of the frame named by the message's `frame`, origin top-left,
//!   `x`/`y` the top-left corner.
//! - Image data is row-major; `bgr8`/`rgb8` 3 bytes, `mono8` 1, `mono16` 2 (little-endian).

mod arm;
mod camera;
mod cues;
mod decisions;
mod goals;
mod images;
mod math;
mod perception;
mod row;
pub use arm::*;
pub use camera::*;
pub use cues::*;
pub use decisions::*;
pub use goals::*;
pub use images::*;
pub use math::*;
pub use perception::*;

use arrow_buffer::Buffer;

pub use row::{Message, Nested, Reader, Row, SchemaError};

#[cfg(test)]
mod tests;
