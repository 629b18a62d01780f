//! The readings of the paper chosen by docs/model.md, in ONE place (docs/model.md §1–4 and §8,
//! **\[reading\]**).
//!
//! The extracted text of Heinrich & Klüppel (2008) lost its Greek letters and two of its
//! normalisations; docs/model.md fixes one reading for each ambiguity. Every kernel of
//! [`crate::contact`] and [`crate::friction`] takes its constants from here, so a reading can be
//! changed (and its effect traced) in one line. The Python layer shows the same values as
//! `rubbertrac_rs.READINGS`.

use std::f64::consts::PI;

use crate::error::{Error, Result};

/// Eq. 13: σ0 = [`EQ13_PREFACTOR`] (ξ⊥/ξ∥) |G*(ω_min)| σ_s^(3/2) F^s_{3/2}(t_s) (as printed).
pub const EQ13_PREFACTOR: f64 = 0.53;

/// Eq. 15 **[reading: no lost constant]**: (λ_min/ξ∥)^(3D−6) = 0.09 σ_s^(3/2) (ξ⊥/ξ∥)
/// ((2D−4)/(2D−2)) (|G*(λ_min)|/|G*(ξ∥)|) F_0(t)/F^s_{3/2}(t_s). This is the factor 0.09.
///
/// The extracted text reads "0.09", one lost glyph, "s3/2": that glyph is the σ of σ_s^(3/2),
/// exactly as in Eq. 13's "|G*(ω_min)|", lost glyph, "s3/2" (an earlier reading took it for π; see
/// docs/model.md §3). With it, (A_c/A_0)³ (λ_min/ξ∥)^(3D−6) = (0.09/808) F_0³ ((D−2)/(D−1))³
/// holds identically.
pub const EQ15_PREFACTOR: f64 = 0.09;

/// Eq. 17 **[reading: no lost constant; the lost glyphs are σ_s and ξ, as in Eq. 15]**:
/// (A_c/A_0)³ = (2D−4)² ξ∥ F_0² F^s_{3/2} |G*(ξ∥)| / (808 σ_s^(3/2) (2D−2)² ξ⊥ |G*(λ_min)|).
/// This is the 808.
pub const EQ17_DENOMINATOR: f64 = 808.0;

/// The smallest minimum coupling length λ_min (m) the chain accepts **\[reading\]**: 1 nm, a few
/// monomer lengths (the Kuhn length of SBR is about 1 nm), below which a continuum modulus
/// |G*(ω)| has no meaning. A root of Eq. 15 below it (tracks with D near 2 at high pressure,
/// where (λ_min/ξ∥)^(3D−6) varies slowly) is reported unsolved, never as a number.
pub const MIN_COUPLING_LENGTH: f64 = 1e-9;

/// A_c/A_0 at or above this is full contact **\[reading\]**: Eq. 17 is a partial-contact law,
/// unbounded as the gap falls far below the heights (e.g. 10⁸ Pa on the paper's asphalt), so
/// such points are reported unsolved with every number NaN, never as numbers.
pub const CONTACT_AREA_MAX: f64 = 1.0;

/// Eq. 12: <δ> = b σ F_1(t); the default b (a calibration constant: Eq. 12 is a proportionality).
pub const DEFAULT_PENETRATION_FACTOR: f64 = 1.0;

/// The prefactor c_H of μ_hys = c_H <δ> K/(σ0 ℓ²) (Eq. 11 as docs/model.md §4 reduces it), by
/// name.
///
/// **\[reading\]** As printed Eq. 11 is not dimensionless: S(ω) is the spectrum of the height
/// normalised by a length ℓ ([`SpectrumLength`]), and its prefactor is not recoverable from the
/// extracted text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HysteresisPrefactor {
    /// `"pi"` (default): c_H = π. With ℓ = ξ⊥ and the spectrum-consistent descriptors of the
    /// paper's blunt asphalt it gives μ_hys ≈ 0.5 at 0.01 m/s and ≈ 1.4 at 1 m/s (0.3 MPa,
    /// 20 °C, the representative filled E-SBR): the paper's Sect. 3 ratio of about 3.
    Pi,
    /// `"printed"`: the printed 1/(2(2π)²) with S(ω) = S(f)/(2π v ℓ²), i.e. c_H = 1/(4π).
    Printed,
    /// `"custom"`: any c_H > 0 given by value.
    Custom(f64),
}

impl HysteresisPrefactor {
    /// The names accepted by [`HysteresisPrefactor::parse`].
    pub const NAMES: [&'static str; 2] = ["pi", "printed"];

    /// The default reading, c_H = π.
    pub const DEFAULT: Self = Self::Pi;

    /// The name of a named prefactor (`"custom"` for a value).
    pub fn name(self) -> &'static str {
        match self {
            Self::Pi => "pi",
            Self::Printed => "printed",
            Self::Custom(_) => "custom",
        }
    }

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

/// The length ℓ that normalises the height spectrum in Eq. 11, μ_hys = c_H <δ> K/(σ0 ℓ²),
/// by name **\[reading\]** (docs/model.md §4).
///
/// As printed, Eq. 11 carries a length² too many: the spectrum is that of the height in units
/// of ℓ. The default ℓ = ξ⊥ (heights in units of the roughness amplitude) gives, with the
/// spectrum-consistent descriptors, the paper's Sect. 3 statements all at once (windows of
/// about 5 and 4 decades at 0.01 and 1 m/s, μ_hys ratio about 3). ℓ = ξ∥ (an earlier reading)
/// gives μ_hys about 300× smaller with those descriptors; ℓ = σ multiplies μ_hys by ξ⊥²/σ²,
/// 1/(3.5 − D) for the Eq. 9 descriptors (σ² = ξ⊥²(3.5 − D)) and 2 for Eq. 8's (σ² = ξ⊥²/2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SpectrumLength {
    /// `"xi_perp"` (default): ℓ = ξ⊥.
    #[default]
    XiPerp,
    /// `"xi_par"`: ℓ = ξ∥.
    XiPar,
    /// `"sigma"`: ℓ = σ, the rms height of the track.
    Sigma,
}

impl SpectrumLength {
    /// The names accepted by [`SpectrumLength::parse`], the default first.
    pub const NAMES: [&'static str; 3] = ["xi_perp", "xi_par", "sigma"];

    /// The length named `name`.
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "xi_perp" => Ok(Self::XiPerp),
            "xi_par" => Ok(Self::XiPar),
            "sigma" => Ok(Self::Sigma),
            _ => Err(Error::parameter(
                "spectrum_length",
                format!("{name:?}"),
                "\"xi_perp\", \"xi_par\" or \"sigma\"",
            )),
        }
    }

    /// The name of this length (an element of [`SpectrumLength::NAMES`]).
    pub fn name(self) -> &'static str {
        match self {
            Self::XiPerp => "xi_perp",
            Self::XiPar => "xi_par",
            Self::Sigma => "sigma",
        }
    }

    /// ℓ (m) for a track with ξ⊥, ξ∥ and rms height σ (m).
    #[inline]
    pub fn length(self, xi_perp: f64, xi_par: f64, sigma: f64) -> f64 {
        match self {
            Self::XiPerp => xi_perp,
            Self::XiPar => xi_par,
            Self::Sigma => sigma,
        }
    }
}

/// The contact length ℓ_c of the flash temperature (docs/model.md §8) **[reading: the one
/// scale]**: it sets the contact time t_c = ℓ_c/v and the spot the heat flows from.
///
/// Default ξ∥, the macro-asperity scale of the track: the heat of hysteresis is generated in the
/// rubber volume deformed at that scale. λ_min (the smallest coupled scale, per point) and any
/// length in metres are offered.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum ContactLength {
    /// `"xi_par"` (default): ℓ_c = ξ∥.
    #[default]
    XiPar,
    /// `"lambda_min"`: ℓ_c = λ_min of the point (ξ∥ where the contact is confined).
    LambdaMin,
    /// A fixed length in metres (finite, > 0).
    Fixed(f64),
}

impl ContactLength {
    /// The names accepted by [`ContactLength::parse`], the default first.
    pub const NAMES: [&'static str; 2] = ["xi_par", "lambda_min"];

    /// The length named `name`.
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "xi_par" => Ok(Self::XiPar),
            "lambda_min" => Ok(Self::LambdaMin),
            _ => Err(Error::parameter(
                "contact_length",
                format!("{name:?}"),
                "\"xi_par\", \"lambda_min\" or a length in metres (finite, > 0)",
            )),
        }
    }

    /// A fixed length in metres (finite and > 0).
    pub fn fixed(length: f64) -> Result<Self> {
        if length.is_finite() && length > 0.0 {
            Ok(Self::Fixed(length))
        } else {
            Err(Error::parameter(
                "contact_length",
                length,
                "\"xi_par\", \"lambda_min\" or a length in metres (finite, > 0)",
            ))
        }
    }

    /// ℓ_c (m) at a point with ξ∥ and λ_min (m).
    #[inline]
    pub fn length(self, xi_par: f64, lambda_min: f64) -> f64 {
        match self {
            Self::XiPar => xi_par,
            Self::LambdaMin => lambda_min,
            Self::Fixed(l) => l,
        }
    }
}

/// The area that carries the friction heat q = μ_k σ0 v of the flash temperature
/// (docs/model.md §8) **[reading: the one scale]**.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HeatArea {
    /// `"nominal"` (default): q over the nominal area, on a spot of size ℓ_c.
    #[default]
    Nominal,
    /// `"real"`: q/(A_c/A_0) on the real contact, spots of size ℓ_c.
    Real,
}

impl HeatArea {
    /// The names accepted by [`HeatArea::parse`], the default first.
    pub const NAMES: [&'static str; 2] = ["nominal", "real"];

    /// The area named `name`.
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "nominal" => Ok(Self::Nominal),
            "real" => Ok(Self::Real),
            _ => Err(Error::parameter("heat_area", format!("{name:?}"), "\"nominal\" or \"real\"")),
        }
    }
}

/// The static law μ_st(p) of the general brush tire from its kinetic law (docs/model.md §6)
/// **\[reading\]**: the stick zone needs the static limit μ_st p (Eq. 21a) beside the kinetic
/// law; the paper's power-law model has μ_st = μ_s (p/p_m)^(−n), the kinetic law's load
/// exponent with the static coefficient μ_s at p_m (Eq. 28).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum StaticLaw {
    /// `"load_exponent"` (default): the paper's form μ_st = μ_s (p/p_m)^(−n_s), n_s the load
    /// exponent of the kinetic law at the slip's sliding velocity — the secant −Δln μ/Δln p
    /// between p_m/10^[`TIRE_STATIC_FIT_DECADES`] (or a table's lowest node, if higher) and p_m —
    /// bounded to [0, [`TIRE_STATIC_MAX_EXPONENT`]]. With n_s ≥ 0 the stick limit over the stick
    /// stress falls along the patch, so the breakaway point is unique and moves continuously
    /// with the slip, and a stick zone starts at the leading edge; a law whose μ rises with
    /// pressure would otherwise break away at the leading edge at any slip. For a power law
    /// μ_0 (p/p_m)^(−n), 0 ≤ n < 1, it is exactly the paper's static law.
    #[default]
    LoadExponent,
    /// `"scaled"`: μ_st(p, v) = μ_s μ(p, v)/μ(p_m, v), the kinetic law's own shape.
    Scaled,
}

impl StaticLaw {
    /// The names accepted by [`StaticLaw::parse`], the default first.
    pub const NAMES: [&'static str; 2] = ["load_exponent", "scaled"];

    /// The law named `name`.
    pub fn parse(name: &str) -> Result<Self> {
        match name {
            "load_exponent" => Ok(Self::LoadExponent),
            "scaled" => Ok(Self::Scaled),
            _ => Err(Error::parameter("static_law", format!("{name:?}"), "'load_exponent' or 'scaled'")),
        }
    }
}

/// Decades of pressure below p_m over which [`StaticLaw::LoadExponent`] takes its secant.
pub const TIRE_STATIC_FIT_DECADES: f64 = 1.0;

/// Upper bound of n_s: below 1 the stick limit's share of the patch edges stays finite (as the
/// power-law tire's n < 1).
pub const TIRE_STATIC_MAX_EXPONENT: f64 = 0.9;

/// FrictionModel's tire hand-over **\[reading\]** (docs/model.md §6): sliding velocities
/// below this (m/s) are taken at it (at S → 0 the slip velocity vanishes, where Eq. 11 has no
/// excitation).
pub const TIRE_MIN_SLIDING_VELOCITY: f64 = 1e-4;

/// The tire hand-over **\[reading\]**: decades of pressure below p_m at which μ_k is sampled;
/// below, the law is continued by the low-pressure rule.
pub const TIRE_PRESSURE_DECADES: f64 = 3.0;

/// The tire hand-over's low-pressure rule **\[reading\]** ("constant"): below the lowest
/// pressure node from which the contact holds up to p_m at a slip's sliding velocity (the chain
/// is solved and not confined to the largest scale), μ_k is continued at its value there
/// (Amontons at the patch edges, where p → 0 and the contact mechanics has no useful answer).
/// The tire is refused if that pressure lies above p_m·[`TIRE_MIN_HOLDING_RATIO`].
pub const TIRE_LOW_PRESSURE_RULE: &str = "constant";

/// See [`TIRE_LOW_PRESSURE_RULE`].
pub const TIRE_MIN_HOLDING_RATIO: f64 = 0.1;

/// The tire's lowest (flat) node, × p_m: below p_m·10^(−[`TIRE_PRESSURE_DECADES`]) μ_k is the
/// value of the lowest sampled node (the constant rule), down to here and, by the tire's own
/// end-slope continuation of a flat end, below.
pub const TIRE_FLOOR_PRESSURE_RATIO: f64 = 1e-12;

/// The tire hand-over samples μ_k at this many sliding velocities per decade (log-spaced
/// between the slowest and the fastest slip of a call, both exact) and interpolates linearly in
/// (ln v, ln μ) for the slips between them, when that is fewer evaluations than one per slip.
/// μ_k(v) of a compound is smooth in ln v; measured on the demo (CAPTIF station 0, built-in
/// compound, 20 m/s, 1001 slips): μ(S) within 1e-5 (9e-6 relative) of sampling every slip,
/// isothermal and with flash heating, at 1/5–1/6 of the time.
pub const TIRE_VELOCITY_NODES_PER_DECADE: f64 = 64.0;

/// σ_s of Eqs. 13, 15, 17 **\[reading\]**: dimensionless, the summit rms height divided by ξ⊥,
/// σ_s = s σ/ξ⊥ (`summit_scale` s, rms height σ in metres).
#[inline]
pub fn sigma_s(summit_scale: f64, sigma: f64, xi_perp: f64) -> f64 {
    summit_scale * sigma / xi_perp
}

/// The normalised gap t = d/σ of the height distribution from the summit gap t_s of φ_s in its
/// own normalisation **[reading: φ_s is the affine image of φ, docs/model.md §1]**:
/// t = s t_s + z_0/σ.
#[inline]
pub fn gap_from_summit_gap(summit_gap: f64, summit_scale: f64, summit_shift: f64, sigma: f64) -> f64 {
    summit_scale * summit_gap + summit_shift / sigma
}

/// The named (non-numeric) readings and their defaults as (name, value) for `READINGS`.
pub fn named() -> Vec<(&'static str, &'static str)> {
    vec![
        ("spectrum_length", SpectrumLength::default().name()),
        ("hysteresis_prefactor", HysteresisPrefactor::DEFAULT.name()),
        ("thermal_contact_length", ContactLength::NAMES[0]),
        ("thermal_heat_area", HeatArea::NAMES[0]),
        ("tire_static_law", StaticLaw::NAMES[0]),
        ("tire_low_pressure_rule", TIRE_LOW_PRESSURE_RULE),
    ]
}

/// Every numeric reading as (name, value) for the Python layer's `READINGS`.
pub fn table() -> Vec<(&'static str, f64)> {
    vec![
        ("eq13_prefactor", EQ13_PREFACTOR),
        ("eq15_prefactor", EQ15_PREFACTOR),
        ("eq17_denominator", EQ17_DENOMINATOR),
        ("default_penetration_factor", DEFAULT_PENETRATION_FACTOR),
        ("min_coupling_length", MIN_COUPLING_LENGTH),
        ("contact_area_max", CONTACT_AREA_MAX),
        ("hysteresis_prefactor_pi", HysteresisPrefactor::Pi.value()),
        ("hysteresis_prefactor_printed", HysteresisPrefactor::Printed.value()),
        ("tire_static_fit_decades", TIRE_STATIC_FIT_DECADES),
        ("tire_static_max_exponent", TIRE_STATIC_MAX_EXPONENT),
        ("tire_min_sliding_velocity", TIRE_MIN_SLIDING_VELOCITY),
        ("tire_pressure_decades", TIRE_PRESSURE_DECADES),
        ("tire_min_holding_ratio", TIRE_MIN_HOLDING_RATIO),
        ("tire_floor_pressure_ratio", TIRE_FLOOR_PRESSURE_RATIO),
        ("tire_velocity_nodes_per_decade", TIRE_VELOCITY_NODES_PER_DECADE),
    ]
}
