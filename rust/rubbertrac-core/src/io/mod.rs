//! Reading what instruments write: delimited text of road profiles and of DMA measurements,
//! and the PNG mask images of x3p scans.
//!
//! - [`tokens`]: the tokenizer both text readers share — how bytes become text, which tokens are
//!   a dropout, what is a number (Python's `float` grammar, a decimal comma where the reader
//!   found one), Python's line and blank rules, and the messages' quoting.
//! - [`text`]: a road profile from delimited text (the header, the delimiter and decimal mark,
//!   the data block, the x and z columns, their units, the spacing from a uniform x column).
//! - [`dma`]: the rows, columns and units of a DMA table.
//! - [`units`]: the length units of scans.
//! - [`x3p`]: ISO 25178-72 x3p archives (grid, validity, checksums, mask image).
//! - [`meta`]: what a reader found besides the heights, as an ordered tree.
//! - [`decode_png`]: PNG images to 8-bit samples.

pub mod dma;
pub mod meta;
mod png;
pub mod text;
pub mod tokens;
pub mod units;
pub mod x3p;

pub use png::{decode_png, DecodedImage, MAX_PNG_PIXELS};

/// A regular expression of this module's source, compiled once on first use (each in a
/// `LazyLock`). The patterns are constants and the unit tests compile every one of them
/// (`every_pattern_compiles` in each module's tests), so the `expect` is not reachable by input.
pub(crate) fn pattern(re: &str) -> regex::Regex {
    regex::Regex::new(re).expect("a constant pattern, compiled by the tests")
}

/// Largest member of a zip archive (an x3p file) a reader extracts: 4 GiB, a grid of 2²⁹
/// doubles, beyond any scan a profilometer writes.
pub const MAX_MEMBER_BYTES: u64 = 1 << 32;
