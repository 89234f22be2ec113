//! The printed pictogram card: facts of the card itself, which the
//! simulator draws (scene::pictogram) and the matcher finds (matcher::card).

/// The black frame of every task's card, in the card's 100 units: a
/// square inset this far from the card's edge, drawn with this stroke
/// (centred on it).
pub const FRAME_INSET: f64 = 5.0;
pub const FRAME_STROKE: f64 = 7.0;
