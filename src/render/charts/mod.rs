//! SVG charts (drawn through `io::plot`), one file per result: the cams' profiles and angles, the
//! studies, the walk and its variants.

pub mod cam;
pub mod study;
pub mod tolerance;
pub mod variants;
pub mod walk;
