//! SVG charts (through `io::plot`), one file per result: the cams' profiles and angles, the studies.

pub mod cam;
pub mod study;
pub mod tolerance;
