//! # rubbertrac-core
//!
//! The numerics of rubbertrac_rs, a Python library for rubber friction on rough roads after
//! G. Heinrich & M. Klüppel, "Rubber friction, tread deformation and tire traction",
//! Wear 265 (2008) 1052–1060. This crate has no Python dependency: every kernel takes slices,
//! returns [`Result`], and runs on the crate's own rayon pool (see [`parallel`]).
//!
//! Modules follow the physics, with the same names in every layer of the project:
//!
//! * [`surface`] — profiles and scans of a road track: height-difference correlation (Eq. 7),
//!   power spectrum (Eq. 9), self-affine fits (Eqs. 8–9), height and summit distributions,
//!   preprocessing and synthesis.
//! * [`material`] — viscoelastic master curves G′, G″(ω, T) and shift functions.
//! * [`contact`] — Greenwood–Williamson functions (Eq. 14), load → gap (Eq. 13), λ_min (Eq. 15),
//!   real contact area (Eq. 17), penetration (Eq. 12).
//! * [`friction`] — μ_hys (Eq. 11), μ_adh (Eq. 16), μ_k (Eq. 10) over friction maps.
//! * [`io`] — decoding of the images that come with scans (the PNG mask of an x3p file).
//! * [`readings`] — every reading docs/model.md chose for an ambiguity of the paper, in one place.
//! * [`tire`] — the non-Amontons brush model: μ–slip curves (Sect. 4, Eqs. 18–42) and slip
//!   kinematics (Eq. 1).
//!
//! All quantities are SI (metres, pascals, seconds).
#![warn(missing_docs)]
#![deny(clippy::undocumented_unsafe_blocks)]

pub mod contact;
pub mod error;
mod fft;
pub mod friction;
pub mod io;
pub mod material;
mod numerics;
pub mod parallel;
pub mod readings;
pub mod surface;
pub mod tire;
pub mod tolerances;

pub use error::{Error, Result};
/// The one scalar minimiser of the crate (Brent's method), for callers outside it.
pub use numerics::brent_minimize;
