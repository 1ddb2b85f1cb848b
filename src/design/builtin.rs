//! The built-in reference design: `designs/thesis_foot_release.toml`, embedded so that `gaitcam run`
//! works with no file.

/// Name under which the built-in design is reported.
pub const BUILTIN_NAME: &str = "built-in thesis_foot_release.toml";

/// The text of the built-in reference design.
pub fn builtin_design_text() -> &'static str {
    include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/designs/thesis_foot_release.toml"
    ))
}
