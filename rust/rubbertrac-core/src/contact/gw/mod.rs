//! Greenwood–Williamson functions (Eq. 14) of a height distribution φ of unit variance:
//!
//! ```text
//! F_n(t) = ∫_t^∞ (z − t)^n φ(z) dz,   n ≥ 0,   t = d/σ the normalised gap.
//! ```
//!
//! Three shapes of φ ([`Shape`]), each with an exact evaluator:
//!
//! * **Gaussian.** F_0 = ½ erfc(t/√2) and F_1 = φ(t) − t F_0 (t ≤ 1) in closed form; every other n by
//!   the substitution z = t + w², which turns the integral into
//!   F_n(t) = 2 ∫_0^∞ w^(2n+1) φ(t + w²) dw, an entire integrand for half-integer n (w⁴ φ for
//!   n = 3/2). Its logarithm is integrated around its unique maximum (located in closed form),
//!   over the range where it lies within [`GW_GAUSS_LOG_RANGE`] of the maximum, by adaptive
//!   Gauss–Kronrod to [`GW_GAUSS_RTOL`]; the result is returned as a logarithm, so that
//!   F_n(t) far below the smallest double is still a number ([`HeightDistribution::ln_gw`]).
//!   For n = 1/2, 1, 3/2 (the model's orders) the scaled pairs F_n/φ, F_{n−1}/φ are tabulated
//!   once from that quadrature and continued between nodes by the Taylor series of the linear
//!   ODE they satisfy (`GaussTaylor`): the same accuracy at ~1/100 of the cost.
//! * **Empirical** (N samples): F_n(t) = Σ max(z_i − t, 0)^n / N over the samples sorted once.
//!   n = 0 is a binary search; n = 1 uses the non-negative suffix sums G_j = Σ_{i ≥ j}(z_i − z_j)
//!   (compensated), F_1 = (G_j + (N − j)(z_j − t))/N without cancellation; every other n a
//!   one-dimensional multipole tree over the sorted samples: a block of samples within ±h of its
//!   centre c, lying at R = c − t ≥ h/θ above the gap, contributes
//!   count · R^n Σ_k C(n, k) m_k (h/R)^k with its normalised moments m_k; blocks nearer the gap
//!   are opened, down to leaves of [`GW_TREE_LEAF`] samples summed directly. The series is
//!   truncated where its bound falls below [`GW_TREE_SERIES_TOL`] of the leading term (it
//!   terminates for integer n): the result agrees with the direct sum to ~1e-15 relative at a
//!   cost of O(log N) per gap.
//! * **Histogram** (bin edges and counts): φ constant within each bin,
//!   F_n(t) = Σ_j p_j/(w_j (n+1)) [(e_{j+1} − t)^(n+1) − (max(e_j, t) − t)^(n+1)], the
//!   differences formed as A^(n+1) expm1((n+1) ln1p(w/A)) without cancellation.
//!
//! A [`HeightDistribution`] is a shape under an affine map Z ↦ a Z + b, whose GW functions are
//! F_n(t) = a^n F_n^shape((t − b)/a): the summit distribution φ_s(z) = φ((z − z_0)/s)/s of
//! docs/model.md §1 is `affine(s, z_0/σ)` of φ in units of σ.

mod empirical;
mod gauss;
mod histogram;

pub use empirical::Empirical;
pub use gauss::{gauss_f0, gauss_f1, gauss_gw, gauss_ln_gw, normal_pdf};
use gauss::{gauss_f32_pair, gauss_ln_tabulated};
pub use histogram::Histogram;

use std::sync::Arc;

use rayon::prelude::*;

use crate::error::{Error, Result};
#[cfg(doc)]
use crate::tolerances::{GW_GAUSS_LOG_RANGE, GW_GAUSS_RTOL, GW_TREE_LEAF, GW_TREE_SERIES_TOL};

/// The shape of a height distribution of zero mean and unit variance (if normalised).
#[derive(Debug)]
#[non_exhaustive]
pub enum Shape {
    /// The standard normal density.
    Gaussian,
    /// An empirical distribution of samples.
    Empirical(Empirical),
    /// A piecewise-constant density.
    Histogram(Histogram),
}

/// A height distribution: a [`Shape`] under Z ↦ `scale` Z + `shift` (heights in units of σ).
#[derive(Debug, Clone)]
pub struct HeightDistribution {
    shape: Arc<Shape>,
    scale: f64,
    shift: f64,
}

fn check_order(n: f64) -> Result<f64> {
    if n.is_finite() && n >= 0.0 {
        Ok(n)
    } else {
        Err(Error::parameter("n", n, "finite and >= 0"))
    }
}

impl HeightDistribution {
    /// The standard normal φ.
    pub fn gaussian() -> Self {
        HeightDistribution { shape: Arc::new(Shape::Gaussian), scale: 1.0, shift: 0.0 }
    }

    /// The empirical distribution of `samples` (finite; ≥ 1, or ≥ 2 and not all equal with
    /// `normalize`). `normalize` centres them and divides by their rms (population, ddof 0).
    pub fn empirical(samples: &[f64], normalize: bool) -> Result<Self> {
        let e = Empirical::new(samples, normalize)?;
        Ok(HeightDistribution { shape: Arc::new(Shape::Empirical(e)), scale: 1.0, shift: 0.0 })
    }

    /// A piecewise-constant density over `edges` (strictly increasing, finite) with `counts`
    /// per bin (finite, ≥ 0, not all 0). `normalize` maps it to zero mean and unit variance.
    pub fn histogram(edges: &[f64], counts: &[f64], normalize: bool) -> Result<Self> {
        let h = Histogram::new(edges, counts, normalize)?;
        Ok(HeightDistribution { shape: Arc::new(Shape::Histogram(h)), scale: 1.0, shift: 0.0 })
    }

    /// The distribution of `scale` Z + `shift` (scale finite and > 0, shift finite): its density
    /// is φ((z − shift)/scale)/scale, the affine image of docs/model.md §1.
    pub fn affine(&self, scale: f64, shift: f64) -> Result<Self> {
        if !(scale.is_finite() && scale > 0.0) {
            return Err(Error::parameter("scale", scale, "finite and > 0"));
        }
        if !shift.is_finite() {
            return Err(Error::parameter("shift", shift, "finite"));
        }
        Ok(HeightDistribution {
            shape: Arc::clone(&self.shape),
            scale: self.scale * scale,
            shift: scale * self.shift + shift,
        })
    }

    /// The shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// (scale, shift) of the affine map.
    pub fn affine_map(&self) -> (f64, f64) {
        (self.scale, self.shift)
    }

    /// Mean and standard deviation of the distribution.
    pub fn moments(&self) -> (f64, f64) {
        let (m, s) = match &*self.shape {
            Shape::Gaussian => (0.0, 1.0),
            Shape::Empirical(e) => (e.mean, e.std),
            Shape::Histogram(h) => (h.mean, h.std),
        };
        (self.scale * m + self.shift, self.scale * s)
    }

    /// F_n(t) (Eq. 14) for n ≥ 0 and finite t (unchecked; see [`HeightDistribution::gw_many`]).
    pub fn gw(&self, n: f64, t: f64) -> f64 {
        let u = (t - self.shift) / self.scale;
        let f = self.shape.gw(n, u);
        if n == 0.0 {
            f
        } else {
            f * self.scale.powf(n)
        }
    }

    /// ln F_n(t) (−∞ where F_n is 0); finite far below the smallest double for a Gaussian.
    pub fn ln_gw(&self, n: f64, t: f64) -> f64 {
        let u = (t - self.shift) / self.scale;
        self.shape.ln_gw(n, u) + n * self.scale.ln()
    }

    /// F_n at every t (finite) in parallel; n ≥ 0.
    pub fn gw_many(&self, n: f64, t: &[f64]) -> Result<Vec<f64>> {
        check_order(n)?;
        crate::parallel::install(|| {
            if let Some(i) = t.par_iter().position_first(|v| !v.is_finite()) {
                return Err(Error::data("t", format!("value {} at index {i}; gaps must be finite", t[i])));
            }
            Ok(t.par_iter().with_min_len(64).map(|&x| self.gw(n, x)).collect())
        })
    }
}

impl Shape {
    /// F_n(t) of the shape.
    pub fn gw(&self, n: f64, t: f64) -> f64 {
        match self {
            Shape::Gaussian => gauss_gw(n, t),
            Shape::Empirical(e) => e.gw(n, t),
            Shape::Histogram(h) => h.gw(n, t),
        }
    }

    /// ln F_n(t) of the shape.
    pub fn ln_gw(&self, n: f64, t: f64) -> f64 {
        match self {
            Shape::Gaussian => gauss_ln_tabulated(n, t).unwrap_or_else(|| gauss_ln_gw(n, t)),
            _ => self.gw(n, t).ln(),
        }
    }

    /// (ln F_{3/2}(t), F_{1/2}(t)/F_{3/2}(t)): what the load → gap inversion needs
    /// (d ln F_{3/2}/dt = −(3/2) F_{1/2}/F_{3/2}).
    pub fn ln_f32_and_ratio(&self, t: f64) -> (f64, f64) {
        match self {
            Shape::Gaussian => gauss_f32_pair(t),
            Shape::Empirical(e) => {
                let (a, b) = e.gw_pair(1.5, 0.5, t);
                (a.ln(), b / a)
            }
            Shape::Histogram(h) => {
                let (a, b) = (h.gw(1.5, t), h.gw(0.5, t));
                (a.ln(), b / a)
            }
        }
    }

    /// The interval of t outside which the shape's F_{3/2} is 0 above (`hi`) and has no more
    /// structure below (`lo`): the range of the tables built on it.
    pub fn support(&self) -> (f64, f64) {
        match self {
            Shape::Gaussian => (f64::NEG_INFINITY, f64::INFINITY),
            Shape::Empirical(e) => (e.z[0], e.z[e.z.len() - 1]),
            Shape::Histogram(h) => (h.edges[0], h.edges[h.edges.len() - 1]),
        }
    }
}

#[cfg(test)]
#[path = "../tests/gw.rs"]
mod tests;
