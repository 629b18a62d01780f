//! Hysteresis friction (Eq. 11 as docs/model.md §4 reduces it):
//!
//! ```text
//! μ_hys = c_H <δ> K / (σ0 ℓ²),   K = ∫_{1/ξ∥}^{1/λ_min} f S(f) G″(2π v f, T) df,
//! ```
//!
//! with the Eq. 9 spectrum S(f) = k (f/f_min)^(2D−7), k = (3 − D) ξ⊥² ξ∥, f_min = 1/ξ∥. In
//! u = ln(f/f_min) the integral is K = (3 − D)(ξ⊥²/ξ∥) ∫_0^U e^((2D−5)u) G″(ω_min e^u) du with
//! U = ln(ξ∥/λ_min): integrated in panels of [`HYSTERESIS_PANEL`] (a quarter decade), each by
//! adaptive Gauss–Kronrod to [`HYSTERESIS_RTOL`] (the integrand is positive, so the sum meets
//! the same relative tolerance). Kinks of a tabulated master curve are found by the adaptive
//! bisection. c_H and ℓ are **\[readings\]** ([`crate::readings::HysteresisPrefactor`],
//! [`crate::readings::SpectrumLength`]; default c_H = π, ℓ = ξ⊥).

use rayon::prelude::*;

use crate::contact::coupling::{Excitation, TrackParams};
use crate::error::{Error, Result};
use crate::material::{MasterCurve, ShiftAt};
use crate::numerics::integrate;
use crate::tolerances::{HYSTERESIS_PANEL, HYSTERESIS_RTOL, THERMAL_END_GAUSS_POINTS, THERMAL_TABLE_STEP};

/// The integrand of K in u and its prefactor (3 − D) ξ⊥²/ξ∥, for one excitation.
pub struct Integrand<'a> {
    curve: &'a MasterCurve,
    ex: Excitation,
    exponent: f64,
    prefactor: f64,
}

impl<'a> Integrand<'a> {
    /// The integrand at velocity/temperature state `ex`.
    pub fn new(track: &TrackParams, curve: &'a MasterCurve, ex: Excitation) -> Self {
        Integrand {
            curve,
            ex,
            exponent: 2.0 * track.d - 5.0,
            prefactor: (3.0 - track.d) * track.xi_perp * track.xi_perp / track.xi_par,
        }
    }

    #[inline]
    fn value(&self, u: f64) -> f64 {
        let (_, gpp, _) = self.curve.moduli_reduced(self.ex.omega_min * u.exp(), self.ex.shift);
        (self.exponent * u).exp() * gpp
    }

    /// ∫_a^b of the integrand in u, without the prefactor.
    pub fn panel(&self, a: f64, b: f64) -> Result<f64> {
        let q = integrate(|u| self.value(u), a, b, HYSTERESIS_RTOL, 0.0);
        if !q.converged {
            return Err(Error::NoConvergence {
                method: "hysteresis integral (Eq. 11)",
                reason: format!("panel [{a}, {b}] in ln(f/f_min): estimate {} ± {}", q.value, q.error),
            });
        }
        Ok(q.value)
    }

    /// Cumulative panel integrals: c\[j\] = ∫_0^(j Δ), j = 0..=ceil(U/Δ).
    pub fn table(&self, u_max: f64) -> Result<Vec<f64>> {
        let m = (u_max / HYSTERESIS_PANEL).ceil().max(0.0) as usize;
        let mut c = Vec::with_capacity(m + 1);
        c.push(0.0);
        let mut s = 0.0;
        for j in 0..m {
            s += self.panel(j as f64 * HYSTERESIS_PANEL, (j + 1) as f64 * HYSTERESIS_PANEL)?;
            c.push(s);
        }
        Ok(c)
    }

    /// K (Pa m) up to U = ln(ξ∥/λ_min), from a cumulative table (if it reaches U) or panel by panel.
    pub fn k(&self, u: f64, table: Option<&[f64]>) -> Result<f64> {
        if u <= 0.0 {
            return Ok(0.0);
        }
        let j = (u / HYSTERESIS_PANEL).floor() as usize;
        let base = match table {
            Some(c) if j < c.len() => c[j],
            _ => {
                let mut s = 0.0;
                for i in 0..j {
                    s += self.panel(i as f64 * HYSTERESIS_PANEL, (i + 1) as f64 * HYSTERESIS_PANEL)?;
                }
                s
            }
        };
        let a = j as f64 * HYSTERESIS_PANEL;
        let rest = if u > a { self.panel(a, u)? } else { 0.0 };
        Ok(self.prefactor * (base + rest))
    }
}

/// Gauss–Legendre nodes on [−1, 1] ([`THERMAL_END_GAUSS_POINTS`] of them).
#[allow(clippy::excessive_precision)]
const GL_X: [f64; THERMAL_END_GAUSS_POINTS] =
    [-0.906_179_845_938_664, -0.538_469_310_105_683_1, 0.0, 0.538_469_310_105_683_1, 0.906_179_845_938_664];
/// Gauss–Legendre weights for [`GL_X`].
#[allow(clippy::excessive_precision)]
const GL_W: [f64; THERMAL_END_GAUSS_POINTS] = [
    0.236_926_885_056_189_1,
    0.478_628_670_499_366_5,
    0.568_888_888_888_888_9,
    0.478_628_670_499_366_5,
    0.236_926_885_056_189_1,
];

/// The loss integrand in w = ln ω (ω in rad/s at T_ref), e^((2D−5)w) G″_ref(e^w), integrated in
/// panels of [`THERMAL_TABLE_STEP`] over a range of w, for the flash-temperature fixed point
/// (docs/model.md §8), where every point has its own contact temperature and no two share a
/// (v, T). With w_0 = ln(ω_min a_T) and U = ln(ξ∥/λ_min),
///
/// ```text
/// K = (3 − D)(ξ⊥²/ξ∥) b_T e^(−(2D−5) w_0) ∫_{w_0}^{w_0+U} e^((2D−5)w) G″_ref(e^w) dw,
/// ```
///
/// the same K as [`Integrand::k`] (b_T the vertical shift), summed from the table's panels
/// inside the window plus the two partial end panels (Gauss–Legendre): every term is positive,
/// so nothing cancels.
pub struct LossTable {
    /// The first node is `first` Δ: nodes on one lattice of Δ, so that every table holds the
    /// same panel values wherever it starts (a map equals its points evaluated one by one).
    first: i64,
    panels: Vec<f64>,
    exponent: f64,
    prefactor: f64,
}

impl LossTable {
    /// The table over [`w_lo`, `w_hi`] (extended to whole panels of the lattice jΔ) for
    /// `curve` on `track`; panels in parallel (call inside the crate's pool).
    pub fn new(track: &TrackParams, curve: &MasterCurve, w_lo: f64, w_hi: f64) -> Result<Self> {
        let first = (w_lo / THERMAL_TABLE_STEP).floor() as i64;
        let last = ((w_hi / THERMAL_TABLE_STEP).ceil() as i64).max(first + 1);
        let m = (last - first) as usize;
        let mut t = LossTable {
            first,
            panels: Vec::new(),
            exponent: 2.0 * track.d - 5.0,
            prefactor: (3.0 - track.d) * track.xi_perp * track.xi_perp / track.xi_par,
        };
        let tr = &t;
        let panels = (0..m)
            .into_par_iter()
            .map(|j| {
                let (a, b) = (tr.node(j), tr.node(j + 1));
                let q = integrate(|w| tr.value(curve, w), a, b, HYSTERESIS_RTOL, 0.0);
                if !q.converged {
                    return Err(Error::NoConvergence {
                        method: "hysteresis integral (Eq. 11), loss table",
                        reason: format!("panel [{a}, {b}] in ln ω: estimate {} ± {}", q.value, q.error),
                    });
                }
                Ok(q.value)
            })
            .collect::<Result<Vec<f64>>>()?;
        t.panels = panels;
        Ok(t)
    }

    #[inline]
    fn node(&self, j: usize) -> f64 {
        (self.first + j as i64) as f64 * THERMAL_TABLE_STEP
    }

    /// The covered range of w.
    pub fn range(&self) -> (f64, f64) {
        (self.node(0), self.node(self.panels.len()))
    }

    #[inline]
    fn value(&self, curve: &MasterCurve, w: f64) -> f64 {
        let (_, gpp, _) = curve.moduli_reduced(w.exp(), ShiftAt { log_at: 0.0, factor: 1.0 });
        (self.exponent * w).exp() * gpp
    }

    #[inline]
    fn gauss(&self, curve: &MasterCurve, a: f64, b: f64) -> f64 {
        let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
        let mut s = 0.0;
        for (x, w) in GL_X.iter().zip(GL_W) {
            s += w * self.value(curve, c + h * x);
        }
        s * h
    }

    /// K (Pa m) for the excitation `ex` up to U = ln(ξ∥/λ_min) ≥ 0, or None if the window
    /// [w_0, w_0 + U] leaves the table (the caller integrates directly, [`Integrand::k`]).
    pub fn k(&self, curve: &MasterCurve, ex: &Excitation, u: f64) -> Option<f64> {
        if u <= 0.0 {
            return Some(0.0);
        }
        let w0 = ex.omega_min.ln() + ex.shift.log_at * std::f64::consts::LN_10;
        let w1 = w0 + u;
        let (lo, hi) = self.range();
        if !(w0 >= lo && w1 <= hi) {
            return None;
        }
        let j0 = ((w0 / THERMAL_TABLE_STEP).ceil() as i64 - self.first).max(0) as usize;
        let j1 =
            (((w1 / THERMAL_TABLE_STEP).floor() as i64 - self.first).max(0) as usize).min(self.panels.len());
        let s = if j0 >= j1 {
            self.gauss(curve, w0, w1)
        } else {
            let (a, b) = (self.node(j0), self.node(j1));
            let head = if w0 < a { self.gauss(curve, w0, a) } else { 0.0 };
            let tail = if w1 > b { self.gauss(curve, b, w1) } else { 0.0 };
            head + sum(&self.panels[j0..j1]) + tail
        };
        Some(self.prefactor * ex.shift.factor * (-self.exponent * w0).exp() * s)
    }
}

/// Σ of positive terms in four lanes.
#[inline]
fn sum(a: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let chunks = a.chunks_exact(4);
    let rest: f64 = chunks.remainder().iter().sum();
    for c in chunks {
        for k in 0..4 {
            acc[k] += c[k];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + rest
}

/// μ_hys = c_H <δ> K/(σ0 ℓ²), ℓ the spectrum length (m).
#[inline]
pub fn mu_hys(c_h: f64, penetration: f64, k: f64, pressure: f64, length: f64) -> f64 {
    c_h * penetration * k / (pressure * length * length)
}
