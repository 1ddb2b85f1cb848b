//! Text for the terminal and CSV tables, one file per result: the cams, the fits, the studies.

pub mod cam;
pub mod study;
pub mod tolerance;
pub mod trajectory;
