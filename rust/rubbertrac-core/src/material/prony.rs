//! Prony series (generalised Maxwell model, shear) at the reference temperature (docs/model.md §7).
//!
//! G(t) = G∞ + Σ g_i e^(−t/τ_i), and its Fourier transform
//!
//! ```text
//! G′(ω) = G∞ + Σ g_i ω²τ_i² / (1 + ω²τ_i²),     G″(ω) = Σ g_i ωτ_i / (1 + ω²τ_i²),
//! ```
//!
//! G′ and G″ from the same discrete relaxation spectrum {(g_i, τ_i)}, hence Kramers–Kronig
//! consistent by construction. Each term is evaluated as g/(1 + 1/x²) and g/(x + 1/x) with
//! x = ωτ, exact in the limits x → 0 and x → ∞ (no ∞/∞).

use crate::error::{Error, Result};
use crate::tolerances::{PRONY_BLOCK_CLAMP, PRONY_LARGE_X};

/// A generalised Maxwell model: G∞ ≥ 0 and terms (g_i ≥ 0, τ_i > 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Prony {
    g_inf: f64,
    g: Vec<f64>,
    tau: Vec<f64>,
    /// The longest τ_i (0 without terms): bounds ωτ over a block.
    tau_max: f64,
}

impl Prony {
    /// The series G∞ + Σ g_i e^(−t/τ_i): `g_inf` ≥ 0 (Pa), `g` ≥ 0 (Pa), `tau` > 0 (s), all
    /// finite, `g` and `tau` of the same length (may be empty: a purely elastic solid), and not
    /// all moduli zero.
    pub fn new(g_inf: f64, g: &[f64], tau: &[f64]) -> Result<Self> {
        if !(g_inf.is_finite() && g_inf >= 0.0) {
            return Err(Error::parameter("g_inf", g_inf, "finite and >= 0"));
        }
        if g.len() != tau.len() {
            return Err(Error::data(
                "tau_i",
                format!("{} relaxation times for {} moduli g_i", tau.len(), g.len()),
            ));
        }
        if let Some(i) = g.iter().position(|v| !(v.is_finite() && *v >= 0.0)) {
            return Err(Error::data("g_i", format!("value {} at index {i}; must be finite and >= 0", g[i])));
        }
        if let Some(i) = tau.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            return Err(Error::data(
                "tau_i",
                format!("value {} at index {i}; must be finite and > 0", tau[i]),
            ));
        }
        let total = g_inf + g.iter().sum::<f64>();
        if !total.is_finite() {
            return Err(Error::data("g_i", format!("G∞ + Σ g_i = {total}: the glassy modulus overflows")));
        }
        if g_inf == 0.0 && g.iter().all(|&v| v == 0.0) {
            return Err(Error::data("g_i", "every modulus (g_inf and all g_i) is 0: no material"));
        }
        let tau_max = tau.iter().fold(0.0f64, |m, &t| m.max(t));
        Ok(Prony { g_inf, g: g.to_vec(), tau: tau.to_vec(), tau_max })
    }

    /// G∞ (Pa).
    pub fn g_inf(&self) -> f64 {
        self.g_inf
    }

    /// The moduli g_i (Pa).
    pub fn g(&self) -> &[f64] {
        &self.g
    }

    /// The relaxation times τ_i (s).
    pub fn tau(&self) -> &[f64] {
        &self.tau
    }

    /// One Maxwell term of unit modulus at x = ωτ ≥ 0: (x²/(1 + x²), x/(1 + x²)), exact in
    /// the limits (no overflow of x²).
    #[inline]
    pub fn unit_term(x: f64) -> (f64, f64) {
        if x < PRONY_LARGE_X {
            let d = 1.0 / (1.0 + x * x);
            (x * x * d, x * d)
        } else {
            (1.0, 1.0 / x)
        }
    }

    /// (G′, G″) in Pa at the (reduced) angular frequency ω ≥ 0 (rad/s; +∞ allowed).
    pub fn eval(&self, omega: f64) -> (f64, f64) {
        let mut gp = self.g_inf;
        let mut gpp = 0.0;
        // One division per term: with d = 1/(1 + x²), each Maxwell term is g x² d and g x d.
        // Beyond PRONY_LARGE_X, x² would overflow: the terms are then g and g/x to rounding.
        for (&g, &tau) in self.g.iter().zip(&self.tau) {
            let x = omega * tau;
            if x < PRONY_LARGE_X {
                let d = 1.0 / (1.0 + x * x);
                gp += g * (x * x * d);
                gpp += g * (x * d);
            } else {
                gp += g;
                gpp += g / x;
            }
        }
        (gp, gpp)
    }
}

/// Points evaluated together by [`Prony::eval_block`]: G′ and G″ of the block stay in vector
/// registers while the terms stream past (two AVX-512 or four AVX2 registers each).
pub const PRONY_BLOCK: usize = 16;

impl Prony {
    /// (G′, G″) in Pa at [`PRONY_BLOCK`] reduced frequencies `omega` (rad/s, ≥ 0, +∞
    /// allowed; pad a partial block with zeros): the same values as [`Prony::eval`] to
    /// rounding.
    ///
    /// Terms outer, points inner, and no branch in the inner loop, so that the compiler
    /// vectorises it over the points: while every ωτ of the block is below
    /// [`PRONY_BLOCK_CLAMP`] both forms of a term are finite and accurate; a block reaching
    /// beyond it (where g/(ωτ) would be lost) goes through the exact scalar path instead.
    #[inline]
    pub fn eval_block(&self, omega: &[f64; PRONY_BLOCK]) -> ([f64; PRONY_BLOCK], [f64; PRONY_BLOCK]) {
        let w_max = omega.iter().fold(0.0f64, |m, &w| m.max(w));
        let x_max = w_max * self.tau_max; // NaN for ω = ∞ without terms: scalar path too
        if x_max.is_nan() || x_max >= PRONY_BLOCK_CLAMP {
            let (mut gp, mut gpp) = ([0.0; PRONY_BLOCK], [0.0; PRONY_BLOCK]);
            for (j, &w) in omega.iter().enumerate() {
                (gp[j], gpp[j]) = self.eval(w);
            }
            return (gp, gpp);
        }
        prony_block(self.g_inf, &self.g, &self.tau, omega)
    }
}

/// The vectorised body of [`Prony::eval_block`], compiled for the baseline target and, chosen
/// at run time, for AVX2+FMA and AVX-512 (the `multiversion` crate does the CPU detection and
/// dispatch; a wheel built for baseline x86-64 would otherwise run 2-wide SSE2 only).
///
/// The divisions bound the cost (a vector division issues every 8–16 cycles, a multiplication
/// every cycle), so terms go in pairs sharing one: with d₁ = 1 + x₁², d₂ = 1 + x₂² and
/// r = 1/(d₁ d₂), 1/d₁ = d₂ r and 1/d₂ = d₁ r (two roundings more, ≤ 2 ulp). d₁ d₂ stays
/// finite because every ωτ is below [`PRONY_BLOCK_CLAMP`] = 1e75.
#[multiversion::multiversion(targets("x86_64+avx512f+avx512vl+avx2+fma", "x86_64+avx2+fma"))]
fn prony_block(
    g_inf: f64,
    g: &[f64],
    tau: &[f64],
    w: &[f64; PRONY_BLOCK],
) -> ([f64; PRONY_BLOCK], [f64; PRONY_BLOCK]) {
    let mut gp = [g_inf; PRONY_BLOCK];
    let mut gpp = [0.0; PRONY_BLOCK];
    let pairs = g.len() / 2;
    for k in 0..pairs {
        let (g1, g2, t1, t2) = (g[2 * k], g[2 * k + 1], tau[2 * k], tau[2 * k + 1]);
        for j in 0..PRONY_BLOCK {
            let (x1, x2) = (w[j] * t1, w[j] * t2);
            let (d1, d2) = (1.0 + x1 * x1, 1.0 + x2 * x2);
            let r = 1.0 / (d1 * d2);
            let (i1, i2) = (d2 * r, d1 * r);
            gp[j] += g1 * (x1 * x1 * i1) + g2 * (x2 * x2 * i2);
            gpp[j] += g1 * (x1 * i1) + g2 * (x2 * i2);
        }
    }
    if g.len() % 2 == 1 {
        let (gi, ti) = (g[g.len() - 1], tau[g.len() - 1]);
        for j in 0..PRONY_BLOCK {
            let x = w[j] * ti;
            let d = 1.0 / (1.0 + x * x);
            gp[j] += gi * (x * x * d);
            gpp[j] += gi * (x * d);
        }
    }
    (gp, gpp)
}

#[cfg(test)]
#[path = "tests/prony.rs"]
mod tests;
