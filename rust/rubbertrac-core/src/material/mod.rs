//! Viscoelastic master curves of a rubber compound (docs/model.md §7, Sect. 2 of the paper).
//!
//! A master curve gives the shear moduli G′(ω), G″(ω) (Pa) at a reference temperature T_ref
//! (°C) over the angular frequency ω (rad/s); a shift function a_T(T) ([`shift`]) carries it to
//! other temperatures by time–temperature superposition,
//!
//! ```text
//! G*(ω, T) = G*(ω a_T(T), T_ref).
//! ```
//!
//! The curve at T_ref is a Prony series ([`prony`]) or a measured table interpolated in log–log
//! ([`table`]); measured data are brought to ω and the shear moduli by [`units`] (E = 3G).
//! [`MasterCurve::evaluate`] returns, at broadcast (ω, T) points, any of G′, G″,
//! |G*| = √(G′² + G″²), tan δ = G″/G′ and the loss compliance J″ = G″/|G*|² (Eq. 6).

pub mod fit;
pub mod isotherms;
pub mod payne;
pub mod prony;
pub mod shift;
pub mod table;
pub mod units;

use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::tolerances::{
    MATERIAL_PAR_CHUNK, MODULUS_SQUARES_MAX, MODULUS_SQUARES_MIN, SHIFT_REF_TOL, SHIFT_TABLE_MAX_ABS_LOG_AT,
};
pub use prony::{Prony, PRONY_BLOCK};
pub use shift::Shift;
pub use table::{Pchip, TableCurve};

/// The master curve at T_ref.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Source {
    /// A generalised Maxwell model.
    Prony(Prony),
    /// A measured table, log–log PCHIP.
    Table(TableCurve),
}

/// A quantity derived from G*(ω, T).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Storage modulus G′, Pa.
    Storage,
    /// Loss modulus G″, Pa.
    Loss,
    /// |G*| = √(G′² + G″²), Pa.
    Modulus,
    /// tan δ = G″/G′.
    TanDelta,
    /// J″ = G″/|G*|² (Eq. 6), 1/Pa.
    LossCompliance,
}

impl Quantity {
    /// The quantity named `name`: "storage", "loss", "modulus", "tan_delta", "loss_compliance".
    pub fn parse(name: &str) -> Result<Self> {
        Ok(match name {
            "storage" => Quantity::Storage,
            "loss" => Quantity::Loss,
            "modulus" => Quantity::Modulus,
            "tan_delta" => Quantity::TanDelta,
            "loss_compliance" => Quantity::LossCompliance,
            _ => {
                return Err(Error::parameter(
                    "quantity",
                    format!("{name:?}"),
                    "one of \"storage\", \"loss\", \"modulus\", \"tan_delta\", \"loss_compliance\"",
                ))
            }
        })
    }

    /// The quantity from G′ and G″.
    #[inline]
    pub fn from_moduli(self, gp: f64, gpp: f64) -> f64 {
        match self {
            Quantity::Storage => gp,
            Quantity::Loss => gpp,
            Quantity::Modulus => modulus(gp, gpp),
            Quantity::TanDelta => gpp / gp,
            Quantity::LossCompliance => loss_compliance(gp, gpp),
        }
    }

    /// The quantity at every (G′_j, G″_j) into `out`, the choice made once for the run.
    fn fill(self, gp: &[f64], gpp: &[f64], out: &mut [f64]) {
        let pairs = gp.iter().zip(gpp).zip(out.iter_mut());
        match self {
            Quantity::Storage => pairs.for_each(|((&a, _), o)| *o = a),
            Quantity::Loss => pairs.for_each(|((_, &b), o)| *o = b),
            Quantity::Modulus => pairs.for_each(|((&a, &b), o)| *o = modulus(a, b)),
            Quantity::TanDelta => pairs.for_each(|((&a, &b), o)| *o = b / a),
            Quantity::LossCompliance => pairs.for_each(|((&a, &b), o)| *o = loss_compliance(a, b)),
        }
    }
}

/// |G*| = √(G′² + G″²): the plain square root where the sum of squares is a normal number far
/// from overflow (every physical modulus), `hypot` otherwise (3–5× slower, exact scaling).
#[inline]
fn modulus(gp: f64, gpp: f64) -> f64 {
    let s = gp * gp + gpp * gpp;
    if (MODULUS_SQUARES_MIN..MODULUS_SQUARES_MAX).contains(&s) {
        s.sqrt()
    } else {
        gp.hypot(gpp)
    }
}

/// J″ = G″/|G*|² (Eq. 6), with the same split as [`modulus`]: (G″/|G*|)/|G*| near the limits,
/// so that the squares neither overflow nor underflow.
#[inline]
fn loss_compliance(gp: f64, gpp: f64) -> f64 {
    let s = gp * gp + gpp * gpp;
    if (MODULUS_SQUARES_MIN..MODULUS_SQUARES_MAX).contains(&s) {
        gpp / s
    } else {
        let m = gp.hypot(gpp);
        (gpp / m) / m
    }
}

/// ω a_T with a_T = 10^`log_at`: the product, one exp per point, where a_T itself is finite
/// and non-zero; in the log domain where a_T alone would overflow or underflow but the
/// product may not.
#[inline]
fn reduced_frequency(omega: f64, log_at: f64) -> f64 {
    if log_at == 0.0 {
        return omega;
    }
    let a = (log_at * std::f64::consts::LN_10).exp();
    if a.is_normal() && a.is_finite() {
        omega * a
    } else {
        (omega.ln() + log_at * std::f64::consts::LN_10).exp()
    }
}

/// G′, G″ at T_ref and a shift function: G*(ω, T) = G*(ω a_T(T), T_ref).
#[derive(Debug, Clone, PartialEq)]
pub struct MasterCurve {
    source: Source,
    t_ref: f64,
    shift: Option<Shift>,
    /// Factors (on G′, on G″) applied to every value: a strain-amplitude (Payne) correction of
    /// a linear master curve, (1, 1) without one.
    scale: (f64, f64),
    /// The vertical shift b_T(T) of G*(ω, T) = b_T G*(ω a_T, T_ref), if any.
    vertical: Option<VerticalShift>,
    /// The temperatures (°C) at which the curve is declared valid, if restricted.
    t_range: Option<(f64, f64)>,
}

/// A vertical shift factor b_T(T) of time–temperature superposition (from shifting raw
/// isotherms, [`isotherms`]): G*(ω, T) = b_T G*(ω a_T, T_ref).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum VerticalShift {
    /// The Rouse (entropic) factor b_T = T/T_ref in kelvin, at constant density.
    Rouse,
    /// log10 b_T tabulated over T (°C), monotone PCHIP; T outside the table is refused.
    Table(Pchip),
}

/// The shift of a master curve at one temperature, from [`MasterCurve::log_shift`]: log10 a_T
/// (horizontal) and b_T (vertical factor, 1 without).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShiftAt {
    /// log10 a_T(T).
    pub log_at: f64,
    /// b_T(T).
    pub factor: f64,
}

/// The values of [`MasterCurve::evaluate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// One vector per requested quantity, each of the broadcast length.
    pub values: Vec<Vec<f64>>,
    /// Per point, whether the reduced frequency ω a_T lay outside a table (always false for a
    /// Prony series); empty unless flags were requested.
    pub extrapolated: Vec<bool>,
}

impl MasterCurve {
    /// The master curve `source` at `t_ref` (°C) with `shift`. Without a shift it can be
    /// evaluated at T = T_ref only. A law's own T_ref must equal `t_ref`; a table must give
    /// |log10 a_T(t_ref)| ≤ [`SHIFT_REF_TOL`].
    pub fn new(source: Source, t_ref: f64, shift: Option<Shift>) -> Result<Self> {
        if !(t_ref.is_finite() && t_ref > -shift::ZERO_CELSIUS_IN_KELVIN) {
            return Err(Error::parameter("t_ref", t_ref, "a finite temperature above −273.15 °C"));
        }
        if let Some(s) = &shift {
            if let Some(tr) = s.t_ref() {
                if tr != t_ref {
                    return Err(Error::data(
                        "shift",
                        format!(
                            "its reference temperature {tr} °C differs from the master curve's \
                             t_ref = {t_ref} °C; refer it with with_reference({t_ref})"
                        ),
                    ));
                }
            } else {
                let l = s.log_at("t_ref", t_ref).map_err(|e| Error::data("shift", e.to_string()))?;
                if l.abs() > SHIFT_REF_TOL {
                    return Err(Error::data(
                        "shift",
                        format!(
                            "the table gives log10 a_T = {l} at t_ref = {t_ref} °C, but a_T(T_ref) \
                             must be 1; refer it with with_reference({t_ref})"
                        ),
                    ));
                }
            }
        }
        Ok(MasterCurve { source, t_ref, shift, scale: (1.0, 1.0), vertical: None, t_range: None })
    }

    /// The same curve with G′ multiplied by `storage_factor` and G″ by `loss_factor` at every
    /// (ω, T), replacing any earlier factors: the strain-amplitude dependence of filled rubber
    /// (Payne effect, e.g. a Kraus model evaluated at the excitation amplitude) taken as
    /// independent of frequency and temperature. Both factors finite and > 0.
    pub fn with_scale(&self, storage_factor: f64, loss_factor: f64) -> Result<Self> {
        crate::error::check_positive("storage_factor", storage_factor)?;
        crate::error::check_positive("loss_factor", loss_factor)?;
        Ok(MasterCurve { scale: (storage_factor, loss_factor), ..self.clone() })
    }

    /// The same curve with the vertical shift `vertical` (replacing any earlier one); a table
    /// must give |log10 b_T(T_ref)| ≤ [`SHIFT_REF_TOL`] and cover T_ref.
    pub fn with_vertical(&self, vertical: VerticalShift) -> Result<Self> {
        if let VerticalShift::Table(p) = &vertical {
            if !p.contains(self.t_ref) || p.eval(self.t_ref).abs() > SHIFT_REF_TOL {
                return Err(Error::data(
                    "vertical",
                    format!("the table of log10 b_T must cover t_ref = {} °C and vanish there", self.t_ref),
                ));
            }
            if let Some(i) = p.y().iter().position(|v| v.is_nan() || v.abs() > SHIFT_TABLE_MAX_ABS_LOG_AT) {
                return Err(Error::data("vertical", format!("log10 b_T = {} at row {i}", p.y()[i])));
            }
        }
        Ok(MasterCurve { vertical: Some(vertical), ..self.clone() })
    }

    /// The same curve declared valid for `lo` ≤ T ≤ `hi` (°C) only: every other temperature
    /// is refused (as a material's measured or trusted range, beyond the shift's own domain).
    /// `lo` < `hi`, both finite, T_ref within.
    pub fn with_temperature_range(&self, lo: f64, hi: f64) -> Result<Self> {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(Error::data("temperature_range", format!("({lo}, {hi}) °C: need finite lo < hi")));
        }
        if !(lo..=hi).contains(&self.t_ref) {
            return Err(Error::data(
                "temperature_range",
                format!("({lo}, {hi}) °C does not contain t_ref = {} °C", self.t_ref),
            ));
        }
        Ok(MasterCurve { t_range: Some((lo, hi)), ..self.clone() })
    }

    /// The declared valid temperature range (°C), if any.
    pub fn temperature_range(&self) -> Option<(f64, f64)> {
        self.t_range
    }

    /// The vertical shift, if any.
    pub fn vertical(&self) -> Option<&VerticalShift> {
        self.vertical.as_ref()
    }

    /// b_T(T) for an admissible T (1 without a vertical shift).
    #[inline]
    fn vertical_factor(&self, t: f64) -> f64 {
        match &self.vertical {
            None => 1.0,
            Some(VerticalShift::Rouse) => {
                (t + shift::ZERO_CELSIUS_IN_KELVIN) / (self.t_ref + shift::ZERO_CELSIUS_IN_KELVIN)
            }
            Some(VerticalShift::Table(p)) => 10f64.powf(p.eval(t)),
        }
    }

    /// The factors (on G′, on G″) of [`MasterCurve::with_scale`]; (1, 1) without.
    pub fn scale(&self) -> (f64, f64) {
        self.scale
    }

    /// The master curve at T_ref.
    pub fn source(&self) -> &Source {
        &self.source
    }

    /// The reference temperature, °C.
    pub fn t_ref(&self) -> f64 {
        self.t_ref
    }

    /// The shift function, if any.
    pub fn shift(&self) -> Option<&Shift> {
        self.shift.as_ref()
    }

    fn check_temperature(&self, t: f64) -> Result<()> {
        if let Some((lo, hi)) = self.t_range {
            if t.is_finite() && !(lo..=hi).contains(&t) {
                return Err(Error::data(
                    "T",
                    format!("T = {t} °C is outside the material's valid range {lo} … {hi} °C"),
                ));
            }
        }
        if let Some(VerticalShift::Table(p)) = &self.vertical {
            if t.is_finite() && !p.contains(t) {
                let (lo, hi) = p.range();
                return Err(Error::data(
                    "T",
                    format!(
                        "T = {t} °C is outside {lo} … {hi} °C, where the vertical shift b_T of \
                         the isotherms is known"
                    ),
                ));
            }
        }
        match &self.shift {
            Some(s) => s.check("T", t),
            None if t == self.t_ref => Ok(()),
            None => Err(Error::data(
                "T",
                format!(
                    "T = {t} °C, but the master curve has no shift function and is known at \
                     t_ref = {} °C only; pass shift=",
                    self.t_ref
                ),
            )),
        }
    }

    /// Whether T (°C) is admissible: [`MasterCurve::check_temperature`] without the message.
    #[inline]
    fn admits(&self, t: f64) -> bool {
        let v = match &self.vertical {
            Some(VerticalShift::Table(p)) => p.contains(t),
            _ => true,
        };
        let r = self.t_range.is_none_or(|(lo, hi)| (lo..=hi).contains(&t));
        v && r
            && match &self.shift {
                Some(s) => s.admits(t),
                None => t == self.t_ref,
            }
    }

    fn log_at(&self, t: f64) -> f64 {
        self.shift.as_ref().map_or(0.0, |s| s.log_at_unchecked(t))
    }

    /// [`MasterCurve::log_at`] of every `t` into `out`.
    #[inline]
    fn log_at_into(&self, t: &[f64], out: &mut [f64]) {
        match &self.shift {
            Some(s) => s.log_at_into(t, out),
            None => out.fill(0.0),
        }
    }

    /// log10 a_T(T) for T in °C, checked: an error names `name` when T is outside the shift
    /// function's domain (or T ≠ T_ref without a shift function). For kernels that evaluate
    /// many frequencies at one temperature: shift once, then call [`MasterCurve::moduli_reduced`].
    pub fn log_shift(&self, name: &'static str, t: f64) -> Result<ShiftAt> {
        self.check_temperature(t).map_err(|e| match e {
            Error::InvalidData { reason, .. } => Error::data(name, reason),
            Error::InvalidParameter { value, expected, .. } => {
                Error::InvalidParameter { name, value, expected }
            }
            other => other,
        })?;
        Ok(ShiftAt { log_at: self.log_at(t), factor: self.vertical_factor(t) })
    }

    /// (G′, G″) in Pa at ω (rad/s, finite and > 0) and log10 a_T = `log_at` (from
    /// [`MasterCurve::log_shift`]), and whether the reduced frequency ω a_T lay outside a table.
    /// Unchecked: a table without extrapolation still returns its end-slope continuation here,
    /// with the flag set; the caller must refuse or report flagged points.
    #[inline]
    pub fn moduli_reduced(&self, omega: f64, shift: ShiftAt) -> (f64, f64, bool) {
        let (a, b, out) = self.point(omega, shift.log_at);
        (a * shift.factor, b * shift.factor, out)
    }

    /// (G′, G″, outside the table) at ω (rad/s) and log10 a_T.
    #[inline]
    fn point(&self, omega: f64, log_at: f64) -> (f64, f64, bool) {
        let (a, b, out) = match &self.source {
            Source::Prony(p) => {
                let (a, b) = p.eval(reduced_frequency(omega, log_at));
                (a, b, false)
            }
            Source::Table(t) => t.eval_log(omega.log10() + log_at),
        };
        (a * self.scale.0, b * self.scale.1, out)
    }

    /// (G′, G″) at the first `m` of [`PRONY_BLOCK`] points (ω_j, log10 a_T,j), setting
    /// `outside[j]` where a table was left (a Prony series never writes it): a Prony series
    /// through its vectorised block kernel.
    #[inline]
    fn block(
        &self,
        omega: &[f64; PRONY_BLOCK],
        log_at: &[f64; PRONY_BLOCK],
        m: usize,
        outside: &mut [bool],
    ) -> ([f64; PRONY_BLOCK], [f64; PRONY_BLOCK]) {
        match &self.source {
            Source::Prony(p) => {
                let mut w = [0.0; PRONY_BLOCK];
                for j in 0..m {
                    w[j] = reduced_frequency(omega[j], log_at[j]);
                }
                let (mut gp, mut gpp) = p.eval_block(&w);
                if self.scale != (1.0, 1.0) {
                    gp.iter_mut().for_each(|v| *v *= self.scale.0);
                    gpp.iter_mut().for_each(|v| *v *= self.scale.1);
                }
                (gp, gpp)
            }
            Source::Table(_) => {
                let (mut gp, mut gpp) = ([0.0; PRONY_BLOCK], [0.0; PRONY_BLOCK]);
                for j in 0..m {
                    let out;
                    (gp[j], gpp[j], out) = self.point(omega[j], log_at[j]);
                    outside[j] = out;
                }
                (gp, gpp)
            }
        }
    }

    /// `quantities` at the points (ω_i, T_i), ω in rad/s, T in °C. Each of `omega`,
    /// `temperature` has the broadcast length n or length 1 (a scalar for every point). Every ω
    /// must be finite and > 0 and every T admissible for the shift, checked before any work;
    /// for a table without extrapolation, a reduced frequency ω a_T outside the table is
    /// refused. `flags` asks for [`Evaluation::extrapolated`]. Allocates the outputs and calls
    /// [`MasterCurve::evaluate_into`].
    pub fn evaluate(
        &self,
        omega: &[f64],
        temperature: &[f64],
        quantities: &[Quantity],
        flags: bool,
    ) -> Result<Evaluation> {
        let n = broadcast_len(omega.len(), temperature.len())?;
        let mut values: Vec<Vec<f64>> = quantities.iter().map(|_| vec![0.0; n]).collect();
        let mut outside = vec![false; n];
        let mut outs: Vec<&mut [f64]> = values.iter_mut().map(|v| v.as_mut_slice()).collect();
        self.evaluate_into(omega, temperature, quantities, &mut outs, &mut outside)?;
        Ok(Evaluation { values, extrapolated: if flags { outside } else { Vec::new() } })
    }

    /// [`MasterCurve::evaluate`] into caller-provided buffers (so that a caller that owns
    /// uninitialised memory, such as NumPy's `empty`, pays no zeroing): `outs[k]` receives
    /// `quantities[k]`, `outside` the extrapolation flags; each of the broadcast length.
    /// On an error the buffers' contents are unspecified.
    pub fn evaluate_into(
        &self,
        omega: &[f64],
        temperature: &[f64],
        quantities: &[Quantity],
        outs: &mut [&mut [f64]],
        outside: &mut [bool],
    ) -> Result<()> {
        let n = broadcast_len(omega.len(), temperature.len())?;
        if outs.len() != quantities.len() || outs.iter().any(|o| o.len() != n) || outside.len() != n {
            return Err(Error::data(
                "out",
                format!(
                    "{} output buffers for {} quantities, each must hold {n} points",
                    outs.len(),
                    quantities.len()
                ),
            ));
        }
        let omega_ok = |w: &f64| w.is_finite() && *w > 0.0;
        let omega_error = |i: usize| {
            Error::data("omega", format!("value {} at index {i}; must be finite and > 0 (rad/s)", omega[i]))
        };
        // Scalar operands are checked once here; arrays chunk by chunk below, each chunk
        // before any work on it (its operands then sit in cache for the computation).
        if omega.len() == 1 && !omega_ok(&omega[0]) {
            return Err(omega_error(0));
        }
        if temperature.len() == 1 {
            self.check_temperature(temperature[0]).map_err(|e| shift::at_index(e, 0))?;
        }
        crate::parallel::install(|| {
            let scalar_t = (temperature.len() == 1).then(|| self.log_at(temperature[0]));
            let issues = {
                // Chunks of every output, walked together.
                let mut out_chunks: Vec<_> =
                    outs.iter_mut().map(|v| v.chunks_mut(MATERIAL_PAR_CHUNK)).collect();
                let mut jobs = Vec::with_capacity(n.div_ceil(MATERIAL_PAR_CHUNK));
                for (c, flag_chunk) in outside.chunks_mut(MATERIAL_PAR_CHUNK).enumerate() {
                    let outs: Vec<&mut [f64]> = out_chunks.iter_mut().filter_map(|it| it.next()).collect();
                    jobs.push((c * MATERIAL_PAR_CHUNK, flag_chunk, outs));
                }
                jobs.into_par_iter()
                    .map(|(start, flag_chunk, mut outs)| {
                        let len = flag_chunk.len();
                        if omega.len() > 1 {
                            if let Some(j) = first_bad(&omega[start..start + len], omega_ok) {
                                return Issues { omega: Some(start + j), ..Issues::default() };
                            }
                        }
                        if temperature.len() > 1 {
                            if let Some(j) = first_bad(&temperature[start..start + len], |t| self.admits(*t))
                            {
                                return Issues { temperature: Some(start + j), ..Issues::default() };
                            }
                        }
                        // A Prony series never sets a flag: clear the chunk once.
                        flag_chunk.fill(false);
                        let mut issues = Issues::default();
                        // Blocks of PRONY_BLOCK points: operands gathered (broadcast, shifted),
                        // moduli by the block kernel, then each quantity over the block.
                        let (mut w, mut la) = ([0.0; PRONY_BLOCK], [0.0; PRONY_BLOCK]);
                        for (b, flags) in flag_chunk.chunks_mut(PRONY_BLOCK).enumerate() {
                            let (j0, m) = (b * PRONY_BLOCK, flags.len());
                            let i0 = start + j0;
                            if omega.len() == 1 {
                                w = [omega[0]; PRONY_BLOCK];
                            } else {
                                w[..m].copy_from_slice(&omega[i0..i0 + m]);
                            }
                            match scalar_t {
                                Some(l) => la = [l; PRONY_BLOCK],
                                None => self.log_at_into(&temperature[i0..i0 + m], &mut la[..m]),
                            }
                            let (mut gp, mut gpp) = self.block(&w, &la, m, flags);
                            if self.vertical.is_some() {
                                for j in 0..m {
                                    let tj = temperature[if temperature.len() == 1 { 0 } else { i0 + j }];
                                    let b = self.vertical_factor(tj);
                                    (gp[j], gpp[j]) = (gp[j] * b, gpp[j] * b);
                                }
                            }
                            for (k, (q, o)) in quantities.iter().zip(outs.iter_mut()).enumerate() {
                                let o = &mut o[j0..j0 + m];
                                q.fill(&gp[..m], &gpp[..m], o);
                                // An overflowed value (a far extrapolation, a shift of hundreds
                                // of decades) or an underflow into a division by zero.
                                if issues.output.is_none() {
                                    if let Some(j) = first_bad(o, |v| v.is_finite()) {
                                        issues.output = Some((i0 + j, k));
                                    }
                                }
                            }
                        }
                        issues
                    })
                    .reduce(Issues::default, Issues::first)
            };
            if let Some(i) = issues.omega {
                return Err(omega_error(i));
            }
            if let Some(i) = issues.temperature {
                self.check_temperature(temperature[i]).map_err(|e| shift::at_index(e, i))?;
            }
            if let Some((i, k)) = issues.output {
                let w = omega[if omega.len() == 1 { 0 } else { i }];
                let tt = temperature[if temperature.len() == 1 { 0 } else { i }];
                return Err(Error::data(
                    "omega",
                    format!(
                        "at index {i}, ω = {w:e} rad/s and T = {tt} °C: {:?} is {} (the reduced \
                         frequency ω a_T lies where the curve's values over- or underflow)",
                        quantities[k], outs[k][i]
                    ),
                ));
            }
            if let Source::Table(t) = &self.source {
                if !t.extrapolate() {
                    if let Some(i) = crate::parallel::first_failing(outside, |&f| !f) {
                        let w = omega[if omega.len() == 1 { 0 } else { i }];
                        let tt = temperature[if temperature.len() == 1 { 0 } else { i }];
                        let (lo, hi) = t.omega_range();
                        return Err(Error::data(
                            "omega",
                            format!(
                                "at index {i}, ω = {w:e} rad/s and T = {tt} °C give the reduced \
                                 frequency ω a_T = {:e} rad/s, outside the measured master curve \
                                 ({lo:e} … {hi:e} rad/s); pass extrapolate=True to continue it \
                                 with its end slopes (flagged)",
                                10f64.powf(w.log10() + self.log_at(tt))
                            ),
                        ));
                    }
                }
            }
            Ok(())
        })
    }
}

/// The first index of `data` failing `ok`: a branch-free pass first (it vectorises), the
/// position only when something failed.
#[inline]
fn first_bad<T>(data: &[T], ok: impl Fn(&T) -> bool) -> Option<usize> {
    if data.iter().fold(true, |acc, x| acc & ok(x)) {
        None
    } else {
        data.iter().position(|x| !ok(x))
    }
}

/// The first problem found in each class over the chunks of [`MasterCurve::evaluate_into`].
#[derive(Debug, Default, Clone, Copy)]
struct Issues {
    omega: Option<usize>,
    temperature: Option<usize>,
    /// (point, quantity) of a non-finite output.
    output: Option<(usize, usize)>,
}

impl Issues {
    fn first(a: Self, b: Self) -> Self {
        fn min<T: Ord + Copy>(x: Option<T>, y: Option<T>) -> Option<T> {
            match (x, y) {
                (Some(x), Some(y)) => Some(x.min(y)),
                (x, None) => x,
                (None, y) => y,
            }
        }
        Issues {
            omega: min(a.omega, b.omega),
            temperature: min(a.temperature, b.temperature),
            output: min(a.output, b.output),
        }
    }
}

/// The common length of two broadcast operands, each of length n or 1.
pub fn broadcast_len(a: usize, b: usize) -> Result<usize> {
    match (a, b) {
        (0, _) => Err(Error::data("omega", "empty array")),
        (_, 0) => Err(Error::data("T", "empty array")),
        (a, b) if a == b || b == 1 => Ok(a),
        (1, b) => Ok(b),
        (a, b) => Err(Error::data("T", format!("{b} temperatures do not broadcast against {a} frequencies"))),
    }
}

#[cfg(test)]
#[path = "tests/material.rs"]
mod tests;
