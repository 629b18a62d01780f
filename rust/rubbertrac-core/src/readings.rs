//! The readings of the paper chosen by MODEL.md, in ONE place (MODEL.md §1–4, **[reading]**).
//!
//! The extracted text of Heinrich & Klüppel (2008) lost its Greek letters and two of its
//! normalisations; MODEL.md fixes one reading for each ambiguity. Every kernel of
//! [`crate::contact`] and [`crate::friction`] takes its constants from here, so a reading can be
//! changed (and its effect traced) in one line. The Python layer shows the same values as
//! `rubbertrac_rs.READINGS`.

use std::f64::consts::PI;

use crate::error::{Error, Result};

/// Eq. 13: σ0 = [`EQ13_PREFACTOR`] (ξ⊥/ξ∥) |G*(ω_min)| σ_s^(3/2) F^s_{3/2}(t_s) (as printed).
pub const EQ13_PREFACTOR: f64 = 0.53;

/// Eq. 15 **[reading: the lost symbol is π]**: (λ_min/ξ∥)^(3D−6) = 0.09 π σ_s^(3/2) (ξ⊥/ξ∥)
/// ((2D−4)/(2D−2)) (|G*(λ_min)|/|G*(ξ∥)|) F_0(t)/F^s_{3/2}(t_s). This is the factor 0.09 π.
pub const EQ15_PREFACTOR: f64 = 0.09 * PI;

/// Eq. 17 **[reading: both lost symbols are π, they cancel]**: (A_c/A_0)³ = (2D−4)² ξ∥ F_0²
/// F^s_{3/2} |G*(ξ∥)| / (808 σ_s^(3/2) (2D−2)² ξ⊥ |G*(λ_min)|). This is the 808.
pub const EQ17_DENOMINATOR: f64 = 808.0;

/// Eq. 12: <δ> = b σ F_1(t); the default b (a calibration constant: Eq. 12 is a proportionality).
pub const DEFAULT_PENETRATION_FACTOR: f64 = 1.0;

/// The prefactor c_H of μ_hys = c_H <δ> K/(σ0 ξ∥²) (Eq. 11 as MODEL.md §4 reduces it), by name.
///
/// **[reading]** S(ω) in Eq. 11 is the spectrum of the height normalised by ξ∥; the seed's
/// normalisation of it is not recoverable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HysteresisPrefactor {
    /// `"pi"` (default): c_H = π. With a representative filled SBR on the paper's blunt asphalt
    /// it gives μ_hys ≈ 0.1–0.2 near 1 m/s, the order reported for tread compounds.
    Pi,
    /// `"printed"`: the printed 1/(2(2π)²) with S(ω) = S(f)/(2π v ξ∥²), i.e. c_H = 1/(4π).
    Printed,
    /// `"custom"`: any c_H > 0 given by value.
    Custom(f64),
}

impl HysteresisPrefactor {
    /// The names accepted by [`HysteresisPrefactor::parse`].
    pub const NAMES: [&'static str; 2] = ["pi", "printed"];

    /// The prefactor named `name` (`"pi"` or `"printed"`).
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "pi" => Ok(Self::Pi),
            "printed" => Ok(Self::Printed),
            _ => Err(Error::parameter(
                "hysteresis_prefactor",
                format!("{name:?}"),
                "\"pi\", \"printed\" or a number > 0",
            )),
        }
    }

    /// A prefactor given by value (finite and > 0).
    pub fn custom(c: f64) -> Result<Self> {
        if c.is_finite() && c > 0.0 {
            Ok(Self::Custom(c))
        } else {
            Err(Error::parameter("hysteresis_prefactor", c, "\"pi\", \"printed\" or a number > 0"))
        }
    }

    /// c_H.
    pub fn value(self) -> f64 {
        match self {
            Self::Pi => PI,
            Self::Printed => 1.0 / (4.0 * PI),
            Self::Custom(c) => c,
        }
    }
}

/// σ_s of Eqs. 13, 15, 17 **[reading]**: dimensionless, the summit rms height divided by ξ⊥,
/// σ_s = s σ/ξ⊥ (`summit_scale` s, rms height σ in metres).
#[inline]
pub fn sigma_s(summit_scale: f64, sigma: f64, xi_perp: f64) -> f64 {
    summit_scale * sigma / xi_perp
}

/// The normalised gap t = d/σ of the height distribution from the summit gap t_s of φ_s in its
/// own normalisation **[reading: φ_s is the affine image of φ, MODEL.md §1]**:
/// t = s t_s + z_0/σ.
#[inline]
pub fn gap_from_summit_gap(summit_gap: f64, summit_scale: f64, summit_shift: f64, sigma: f64) -> f64 {
    summit_scale * summit_gap + summit_shift / sigma
}

/// Every reading as (name, value) for the Python layer's `READINGS`.
pub fn table() -> Vec<(&'static str, f64)> {
    vec![
        ("eq13_prefactor", EQ13_PREFACTOR),
        ("eq15_prefactor", EQ15_PREFACTOR),
        ("eq17_denominator", EQ17_DENOMINATOR),
        ("default_penetration_factor", DEFAULT_PENETRATION_FACTOR),
        ("hysteresis_prefactor_pi", HysteresisPrefactor::Pi.value()),
        ("hysteresis_prefactor_printed", HysteresisPrefactor::Printed.value()),
    ]
}
