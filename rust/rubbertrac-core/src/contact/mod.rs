//! Contact of rubber with a self-affine road track (docs/model.md §2–3, Eqs. 12–17 of the paper).
//!
//! * [`gw`] — Greenwood–Williamson functions F_n(t) (Eq. 14) of a height distribution.
//! * [`gap`] — load → summit gap: Eq. 13 inverted by monotone root finding.
//! * [`coupling`] — minimum coupling length λ_min (Eq. 15), real contact area (Eq. 17) and
//!   penetration (Eq. 12).
//!
//! The constants and choices docs/model.md marks **\[reading\]** are in [`crate::readings`].

pub mod coupling;
pub mod gap;
pub mod gw;

pub use coupling::{Coupling, TrackParams};
pub use gap::GapSolver;
pub use gw::{HeightDistribution, Shape};
