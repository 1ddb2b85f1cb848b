//! Text for the terminal, and the CSV and JSON tables a person reads, one file per result: the cams, the
//! drive's checks, the fits, the studies, the walk and its variants, the optimizer, the drawings.

pub mod cam;
pub mod drive;
pub mod export;
pub mod optimize;
pub mod study;
pub mod tolerance;
pub mod trajectory;
pub mod variants;
pub mod walk;
