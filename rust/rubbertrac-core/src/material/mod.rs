//! Viscoelastic master curves of a rubber compound (MODEL.md §7, Sect. 2 of the paper).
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
//! ([`table`]). [`MasterCurve::evaluate`] returns, at broadcast (ω, T) points, any of G′, G″,
//! |G*| = √(G′² + G″²), tan δ = G″/G′ and the loss compliance J″ = G″/|G*|² (Eq. 6).

pub mod fit;
pub mod isotherms;
pub mod prony;
pub mod shift;
pub mod table;

use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::tolerances::{MATERIAL_PAR_CHUNK, SHIFT_REF_TOL};
pub use prony::Prony;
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
            Quantity::Modulus => gp.hypot(gpp),
            Quantity::TanDelta => gpp / gp,
            Quantity::LossCompliance => {
                // G″/|G*|² as (G″/|G*|)/|G*|: no overflow of the squares.
                let m = gp.hypot(gpp);
                (gpp / m) / m
            }
        }
    }
}

/// G′, G″ at T_ref and a shift function: G*(ω, T) = G*(ω a_T(T), T_ref).
#[derive(Debug, Clone, PartialEq)]
pub struct MasterCurve {
    source: Source,
    t_ref: f64,
    shift: Option<Shift>,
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
        Ok(MasterCurve { source, t_ref, shift })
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

    fn log_at(&self, t: f64) -> f64 {
        self.shift.as_ref().map_or(0.0, |s| s.log_at_unchecked(t))
    }

    /// log10 a_T(T) for T in °C, checked: an error names `name` when T is outside the shift
    /// function's domain (or T ≠ T_ref without a shift function). For kernels that evaluate
    /// many frequencies at one temperature: shift once, then call [`MasterCurve::moduli_reduced`].
    pub fn log_shift(&self, name: &'static str, t: f64) -> Result<f64> {
        self.check_temperature(t).map_err(|e| match e {
            Error::InvalidData { reason, .. } => Error::data(name, reason),
            Error::InvalidParameter { value, expected, .. } => {
                Error::InvalidParameter { name, value, expected }
            }
            other => other,
        })?;
        Ok(self.log_at(t))
    }

    /// (G′, G″) in Pa at ω (rad/s, finite and > 0) and log10 a_T = `log_at` (from
    /// [`MasterCurve::log_shift`]), and whether the reduced frequency ω a_T lay outside a table.
    /// Unchecked: a table without extrapolation still returns its end-slope continuation here,
    /// with the flag set; the caller must refuse or report flagged points.
    #[inline]
    pub fn moduli_reduced(&self, omega: f64, log_at: f64) -> (f64, f64, bool) {
        self.point(omega, log_at)
    }

    /// (G′, G″, outside the table) at ω (rad/s) and log10 a_T.
    #[inline]
    fn point(&self, omega: f64, log_at: f64) -> (f64, f64, bool) {
        match &self.source {
            Source::Prony(p) => {
                // ω a_T in the log domain: a_T alone may overflow where the product does not.
                let w =
                    if log_at == 0.0 { omega } else { (omega.ln() + log_at * std::f64::consts::LN_10).exp() };
                let (a, b) = p.eval(w);
                (a, b, false)
            }
            Source::Table(t) => t.eval_log(omega.log10() + log_at),
        }
    }

    /// `quantities` at the points (ω_i, T_i), ω in rad/s, T in °C. Each of `omega`,
    /// `temperature` has the broadcast length n or length 1 (a scalar for every point). Every ω
    /// must be finite and > 0 and every T admissible for the shift, checked before any work;
    /// for a table without extrapolation, a reduced frequency ω a_T outside the table is
    /// refused. `flags` asks for [`Evaluation::extrapolated`].
    pub fn evaluate(
        &self,
        omega: &[f64],
        temperature: &[f64],
        quantities: &[Quantity],
        flags: bool,
    ) -> Result<Evaluation> {
        let n = broadcast_len(omega.len(), temperature.len())?;
        crate::parallel::install(|| {
            if let Some(i) = omega.par_iter().position_first(|w| !(w.is_finite() && *w > 0.0)) {
                return Err(Error::data(
                    "omega",
                    format!("value {} at index {i}; must be finite and > 0 (rad/s)", omega[i]),
                ));
            }
            if let Some(i) = temperature.par_iter().position_first(|&t| self.check_temperature(t).is_err()) {
                self.check_temperature(temperature[i]).map_err(|e| shift::at_index(e, i))?;
            }
            let scalar_t = (temperature.len() == 1).then(|| self.log_at(temperature[0]));
            let mut values: Vec<Vec<f64>> = quantities.iter().map(|_| vec![0.0; n]).collect();
            let mut outside = vec![false; n];
            {
                // Chunks of every output, walked together.
                let mut out_chunks: Vec<_> =
                    values.iter_mut().map(|v| v.chunks_mut(MATERIAL_PAR_CHUNK)).collect();
                let mut jobs = Vec::with_capacity(n.div_ceil(MATERIAL_PAR_CHUNK));
                for (c, flag_chunk) in outside.chunks_mut(MATERIAL_PAR_CHUNK).enumerate() {
                    let outs: Vec<&mut [f64]> = out_chunks.iter_mut().filter_map(|it| it.next()).collect();
                    jobs.push((c * MATERIAL_PAR_CHUNK, flag_chunk, outs));
                }
                jobs.into_par_iter().for_each(|(start, flag_chunk, mut outs)| {
                    for (j, flag) in flag_chunk.iter_mut().enumerate() {
                        let i = start + j;
                        let w = omega[if omega.len() == 1 { 0 } else { i }];
                        let la = scalar_t.unwrap_or_else(|| self.log_at(temperature[i]));
                        let (gp, gpp, out) = self.point(w, la);
                        *flag = out;
                        for (q, o) in quantities.iter().zip(outs.iter_mut()) {
                            o[j] = q.from_moduli(gp, gpp);
                        }
                    }
                });
            }
            if let Source::Table(t) = &self.source {
                if !t.extrapolate() {
                    if let Some(i) = outside.par_iter().position_first(|&f| f) {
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
            Ok(Evaluation { values, extrapolated: if flags { outside } else { Vec::new() } })
        })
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
