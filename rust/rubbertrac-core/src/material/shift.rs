//! Time–temperature shift factors a_T(T) (docs/model.md §7): G*(ω, T) = G*(ω a_T(T), T_ref).
//!
//! Temperatures are in °C at the interface; differences are in K, absolute temperatures are
//! converted to kelvin where the law needs them (Arrhenius).
//!
//! * WLF (M. L. Williams, R. F. Landel & J. D. Ferry, J. Am. Chem. Soc. 77 (1955) 3701):
//!   log10 a_T = −C₁ (T − T_ref)/(C₂ + T − T_ref), defined for C₂ + T − T_ref > 0 (it diverges
//!   at T = T_ref − C₂, near the Vogel temperature, and is refused at and below it);
//! * Arrhenius: log10 a_T = E_a/(R ln 10) · (1/T − 1/T_ref), T in kelvin, E_a in J/mol;
//! * a table of (T, log10 a_T), interpolated by monotone PCHIP ([`super::table::Pchip`]) and
//!   refused outside its temperature range.

use rayon::prelude::*;

use super::table::Pchip;
use crate::error::{Error, Result};
use crate::tolerances::MATERIAL_PAR_CHUNK;
use crate::tolerances::SHIFT_TABLE_MAX_ABS_LOG_AT;

/// 0 °C in kelvin.
pub const ZERO_CELSIUS_IN_KELVIN: f64 = 273.15;

/// Molar gas constant R, J/(mol K) (exact in the 2019 SI: N_A k_B).
pub const GAS_CONSTANT: f64 = 8.314_462_618_153_24;

/// A shift function log10 a_T(T), with a_T(T_ref) = 1.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Shift {
    /// Williams–Landel–Ferry: log10 a_T = −C₁ (T − T_ref)/(C₂ + T − T_ref).
    Wlf {
        /// C₁ (decades), > 0.
        c1: f64,
        /// C₂ (K), > 0.
        c2: f64,
        /// Reference temperature, °C.
        t_ref: f64,
    },
    /// Arrhenius: log10 a_T = E_a/(R ln 10) (1/T − 1/T_ref), kelvin.
    Arrhenius {
        /// Activation energy E_a, J/mol, > 0.
        activation_energy: f64,
        /// Reference temperature, °C.
        t_ref: f64,
    },
    /// Monotone PCHIP through tabulated (T in °C, log10 a_T).
    Table(Pchip),
}

fn check_temperature(name: &'static str, t: f64) -> Result<f64> {
    if t.is_finite() && t > -ZERO_CELSIUS_IN_KELVIN {
        Ok(t)
    } else {
        Err(Error::parameter(name, t, "a finite temperature above −273.15 °C"))
    }
}

impl Shift {
    /// The WLF law; `c1` > 0 (decades), `c2` > 0 (K), `t_ref` in °C.
    pub fn wlf(c1: f64, c2: f64, t_ref: f64) -> Result<Self> {
        crate::error::check_positive("c1", c1)?;
        crate::error::check_positive("c2", c2)?;
        check_temperature("t_ref", t_ref)?;
        Ok(Shift::Wlf { c1, c2, t_ref })
    }

    /// The Arrhenius law; `activation_energy` > 0 in J/mol, `t_ref` in °C.
    pub fn arrhenius(activation_energy: f64, t_ref: f64) -> Result<Self> {
        crate::error::check_positive("activation_energy", activation_energy)?;
        check_temperature("t_ref", t_ref)?;
        Ok(Shift::Arrhenius { activation_energy, t_ref })
    }

    /// A table of `log_at` (decades) over `temperature` (°C), strictly monotone in either
    /// direction, at least two rows, all finite.
    pub fn table(temperature: &[f64], log_at: &[f64]) -> Result<Self> {
        if temperature.len() != log_at.len() {
            return Err(Error::data(
                "log_at",
                format!("{} values for {} temperatures", log_at.len(), temperature.len()),
            ));
        }
        if let Some(i) = temperature.iter().position(|&t| check_temperature("temperature", t).is_err()) {
            return Err(Error::data(
                "temperature",
                format!("value {} at index {i}; must be finite and above −273.15 °C", temperature[i]),
            ));
        }
        if let Some(i) = log_at.iter().position(|v| v.is_nan() || v.abs() > SHIFT_TABLE_MAX_ABS_LOG_AT) {
            return Err(Error::data(
                "log_at",
                format!(
                    "value {} at index {i}; must be finite with |log10 a_T| <= {SHIFT_TABLE_MAX_ABS_LOG_AT:e} \
                     decades",
                    log_at[i]
                ),
            ));
        }
        let (mut t, mut l) = (temperature.to_vec(), log_at.to_vec());
        if t.len() >= 2 && t[1] < t[0] {
            t.reverse();
            l.reverse();
        }
        Pchip::new("temperature", t, "log_at", l).map(Shift::Table)
    }

    /// The temperature at which a_T = 1 (°C): T_ref of a law; for a table, `None` (the caller
    /// checks that its log10 a_T vanishes at the master curve's T_ref).
    pub fn t_ref(&self) -> Option<f64> {
        match self {
            Shift::Wlf { t_ref, .. } | Shift::Arrhenius { t_ref, .. } => Some(*t_ref),
            Shift::Table(_) => None,
        }
    }

    /// Checks that log10 a_T(T) is defined; `name` names the temperature argument.
    pub fn check(&self, name: &'static str, t: f64) -> Result<()> {
        check_temperature(name, t)?;
        match self {
            Shift::Wlf { c2, t_ref, .. } => {
                let denom = c2 + (t - t_ref);
                if denom <= 0.0 {
                    return Err(Error::data(
                        name,
                        format!(
                            "T = {t} °C is at or below the WLF singularity T_ref − C2 = {} °C \
                             (C2 + T − T_ref = {denom} K ≤ 0)",
                            t_ref - c2
                        ),
                    ));
                }
            }
            Shift::Arrhenius { .. } => {}
            Shift::Table(p) => {
                if !p.contains(t) {
                    let (lo, hi) = p.range();
                    return Err(Error::data(
                        name,
                        format!("T = {t} °C is outside the shift table, {lo} … {hi} °C"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Whether [`Shift::check`] passes at T (°C), without building its error.
    #[inline]
    pub fn admits(&self, t: f64) -> bool {
        t.is_finite()
            && t > -ZERO_CELSIUS_IN_KELVIN
            && match self {
                Shift::Wlf { c2, t_ref, .. } => c2 + (t - t_ref) > 0.0,
                Shift::Arrhenius { .. } => true,
                Shift::Table(p) => p.contains(t),
            }
    }

    /// log10 a_T(T) for a T that passed [`Shift::check`].
    pub fn log_at_unchecked(&self, t: f64) -> f64 {
        match self {
            Shift::Wlf { c1, c2, t_ref } => {
                let dt = t - t_ref;
                // the ratio first: dt/(C2 + dt) is within (−∞, 1) and C1 × it cannot overflow
                // for T above the singularity and finite C1
                -c1 * (dt / (c2 + dt))
            }
            Shift::Arrhenius { activation_energy, t_ref } => {
                let (tk, rk) = (t + ZERO_CELSIUS_IN_KELVIN, t_ref + ZERO_CELSIUS_IN_KELVIN);
                // 1/T − 1/T_ref = (T_ref − T)/(T T_ref): exact zero at T = T_ref.
                activation_energy / (GAS_CONSTANT * std::f64::consts::LN_10) * ((rk - tk) / (tk * rk))
            }
            Shift::Table(p) => p.eval(t),
        }
    }

    /// [`Shift::log_at_unchecked`] of every `t` into `out`, the law chosen once (the WLF and
    /// Arrhenius loops vectorise).
    #[inline]
    pub fn log_at_into(&self, t: &[f64], out: &mut [f64]) {
        match self {
            Shift::Wlf { c1, c2, t_ref } => {
                for (o, &v) in out.iter_mut().zip(t) {
                    let dt = v - t_ref;
                    *o = -c1 * (dt / (c2 + dt));
                }
            }
            _ => {
                for (o, &v) in out.iter_mut().zip(t) {
                    *o = self.log_at_unchecked(v);
                }
            }
        }
    }

    /// log10 a_T(T), checked.
    pub fn log_at(&self, name: &'static str, t: f64) -> Result<f64> {
        self.check(name, t)?;
        Ok(self.log_at_unchecked(t))
    }

    /// log10 a_T at every temperature of `t` (°C), in parallel; every T is checked first.
    pub fn log_at_many(&self, name: &'static str, t: &[f64]) -> Result<Vec<f64>> {
        crate::parallel::install(|| {
            if let Some(i) = crate::parallel::first_failing(t, |&v| self.admits(v)) {
                self.check(name, t[i]).map_err(|e| at_index(e, i))?;
            }
            let mut out = vec![0.0; t.len()];
            out.par_chunks_mut(MATERIAL_PAR_CHUNK).zip(t.par_chunks(MATERIAL_PAR_CHUNK)).for_each(
                |(o, tc)| {
                    for (o, &v) in o.iter_mut().zip(tc) {
                        *o = self.log_at_unchecked(v);
                    }
                },
            );
            Ok(out)
        })
    }

    /// The same law referred to `t_new` (°C): log10 a'_T(T) = log10 a_T(T) − log10 a_T(t_new).
    ///
    /// WLF: C₂' = C₂ + t_new − T_ref, C₁' = C₁ C₂/C₂' (J. D. Ferry, *Viscoelastic properties of
    /// polymers*, 3rd ed., Wiley 1980, ch. 11), refused at or below the singularity; Arrhenius:
    /// the same E_a; a table: its values less log10 a_T(t_new), t_new inside the table.
    pub fn with_reference(&self, t_new: f64) -> Result<Self> {
        check_temperature("t_ref", t_new)?;
        self.check("t_ref", t_new)?;
        Ok(match self {
            Shift::Wlf { c1, c2, t_ref } => {
                let c2n = c2 + (t_new - t_ref);
                Shift::Wlf { c1: c1 * c2 / c2n, c2: c2n, t_ref: t_new }
            }
            Shift::Arrhenius { activation_energy, .. } => {
                Shift::Arrhenius { activation_energy: *activation_energy, t_ref: t_new }
            }
            Shift::Table(p) => {
                let l0 = p.eval(t_new);
                let l: Vec<f64> = p.y().iter().map(|v| v - l0).collect();
                Shift::Table(Pchip::new("temperature", p.x().to_vec(), "log_at", l)?)
            }
        })
    }
}

/// Adds the index of the offending element to an error about one value of an array.
pub(crate) fn at_index(e: Error, i: usize) -> Error {
    match e {
        Error::InvalidData { name, reason } => Error::data(name, format!("{reason} (index {i})")),
        Error::InvalidParameter { name, value, expected } => {
            Error::data(name, format!("value {value} at index {i}; must be {expected}"))
        }
        other => other,
    }
}

#[cfg(test)]
#[path = "tests/shift.rs"]
mod tests;
