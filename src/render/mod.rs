//! What people read, made from the values the layers below return: text for the terminal, CSV tables,
//! SVG charts and the run's engineering report (report.html). Nothing here computes an engineering
//! figure or decides a check: a renderer formats what it is given.
//!
//! `render` imports every layer below it; nothing imports it but `pipeline` (the jobs) and the binary.

pub mod charts;
pub mod html;
pub mod text;
