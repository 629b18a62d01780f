//! Friction of a compound on a track (docs/model.md §4, Eqs. 10, 11, 16 of the paper).
//!
//! * [`hysteresis`] — K of Eq. 11 and μ_hys = c_H <δ> K/(σ0 ℓ²).
//! * [`adhesion`] — the interfacial shear strength τ_s(v) and μ_adh = (τ_s/σ0)(A_c/A_0) (Eq. 16).
//! * [`model`] — μ_k = μ_hys + μ_adh (Eq. 10) over broadcast (σ0, v, T) maps, in parallel,
//!   with the work shared by the points of one (v, T) done once.
//! * [`thermal`] — frictional heating (docs/model.md §8): the flash temperature of a sliding
//!   contact and the per-point contact temperature T_c = T_bulk + ΔT(μ_k(T_c)).
//! * [`calibrate`] — b and τ_s fitted to measured μ (linear in both), and the load exponent
//!   μ_k = μ_0 (σ0/p_m)^(−n) (Eq. 22).
//! * [`tread`] — tread deformation friction μ_D and μ = μ_C + μ_D (Eqs. 2–6, docs/model.md §5).

pub mod adhesion;
pub mod calibrate;
pub mod hysteresis;
pub mod model;
pub mod thermal;
pub mod tread;

pub use adhesion::ShearStrength;
pub use model::{FrictionMap, FrictionModel, ModelOptions};
pub use thermal::{Body, FlashTemperature};
