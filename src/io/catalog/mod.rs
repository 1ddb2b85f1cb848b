//! The drive-part catalogs (TOML, editable: `designs/catalogs/`): roller followers (`rollers`), step
//! motors and gearmotors (`motors`), worm sets (`worm_sets`).
//!
//! Each file is read by serde (`#[serde(deny_unknown_fields)]`, kebab-case keys as the files write them)
//! into rows whose figures are [`quantity::Quantity`]: a text with its unit, converted to SI by
//! `core::units` (the design file's own unit parser). `read` checks the schema version and turns every
//! error into a `read::CatalogError` naming the catalog, the row and the field.
//!
//! **Why the rows live here.** The catalog types are plain data in SI (figures, names, sources, what is
//! assumed) with look-ups by name or diameter; `io` may import only `core`, and `math::strength` (above
//! it) imports them where its formulas take a catalog part as it is (`FollowerCatalog`, `FollowerEntry`,
//! `Gearmotor`). Where the strength checks' own type can also come from a design file's table
//! (`StepMotor`, `WormGeometry`), strength converts a catalog row with `From`. That is one place for
//! the files' schema and no conversion layer in `design/`, which only chooses the file and reports its
//! error at the design-file key that names it.

pub mod motors;
pub mod quantity;
pub mod read;
pub mod rollers;
pub mod worm_sets;
