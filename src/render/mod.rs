//! What people read: the run's engineering report (`html`: report.html).
//!
//! `render` imports every layer below `jobs`; nothing imports it but `jobs` and the binary.

pub mod html;
