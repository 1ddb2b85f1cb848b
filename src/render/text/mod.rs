//! Text for the terminal and CSV tables, one file per result: the cams, the drive's checks, the fits,
//! the studies.

pub mod cam;
pub mod drive;
pub mod study;
pub mod tolerance;
pub mod trajectory;
