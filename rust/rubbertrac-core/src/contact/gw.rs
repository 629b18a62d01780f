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

use std::f64::consts::{FRAC_1_SQRT_2, PI};
use std::sync::{Arc, OnceLock};

use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::numerics::integrate;
use crate::tolerances::{
    GW_GAUSS_DEEP_MAX_TERMS, GW_GAUSS_DEEP_T, GW_GAUSS_F1_CLOSED_MAX_T, GW_GAUSS_LOG_RANGE, GW_GAUSS_RTOL,
    GW_GAUSS_TAYLOR_RANGE, GW_GAUSS_TAYLOR_STEP, GW_GAUSS_TAYLOR_TERMS, GW_TREE_LEAF, GW_TREE_MOMENTS,
    GW_TREE_SERIES_TOL, GW_TREE_THETA, GW_TREE_THETA_N,
};

/// ln √(2π).
const LN_SQRT_2PI: f64 = 0.918_938_533_204_672_8;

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

// ------------------------------------------------------------------------------------------
// Gaussian
// ------------------------------------------------------------------------------------------

/// exp(−t²/2) with t² formed exactly (an FMA recovers its rounding error), so that the
/// relative error stays at rounding level where t²/2 is large.
#[inline]
fn exp_neg_half_square(t: f64) -> f64 {
    let sq = t * t;
    let err = t.mul_add(t, -sq);
    (-0.5 * sq).exp() * (1.0 - 0.5 * err)
}

/// The standard normal density φ(t).
#[inline]
pub fn normal_pdf(t: f64) -> f64 {
    exp_neg_half_square(t) * (0.5 / PI).sqrt()
}

/// F_0 of the Gaussian: ½ erfc(t/√2).
#[inline]
pub fn gauss_f0(t: f64) -> f64 {
    0.5 * libm::erfc(t * FRAC_1_SQRT_2)
}

/// F_1 of the Gaussian: φ(t) − t F_0(t) for t ≤ [`GW_GAUSS_F1_CLOSED_MAX_T`]; above, the two
/// terms cancel (measured against mpmath: 3e-11 relative at t = 30) and the quadrature is used.
#[inline]
pub fn gauss_f1(t: f64) -> f64 {
    if t < GW_GAUSS_DEEP_T {
        // φ(t) and the tail of F_0 are below 1e-190 relatively: F_1 = E[z − t] = −t
        -t
    } else if t <= GW_GAUSS_F1_CLOSED_MAX_T {
        normal_pdf(t) - t * gauss_f0(t)
    } else {
        gauss_ln_tabulated(1.0, t).unwrap_or_else(|| gauss_ln_gw(1.0, t)).exp()
    }
}

/// F_n(t) of the standard normal density (see the module documentation).
pub fn gauss_gw(n: f64, t: f64) -> f64 {
    if n == 0.0 {
        gauss_f0(t)
    } else if n == 1.0 && t <= GW_GAUSS_F1_CLOSED_MAX_T {
        gauss_f1(t)
    } else {
        gauss_ln_tabulated(n, t).unwrap_or_else(|| gauss_ln_gw(n, t)).exp()
    }
}

/// ln F_n(t) of the standard normal density by quadrature in w (z = t + w²):
/// ln F_n = ln(2/√(2π)) + E* + ln ∫ exp(E(w) − E*) dw, E(w) = (2n+1) ln w − (t + w²)²/2.
pub fn gauss_ln_gw(n: f64, t: f64) -> f64 {
    if n == 0.0 && t < 30.0 {
        return gauss_f0(t).ln();
    }
    if t < GW_GAUSS_DEEP_T {
        return gauss_ln_gw_deep(n, t);
    }
    let p = 2.0 * n + 1.0;
    let e = |w: f64| -> f64 {
        let s = t + w * w;
        p * w.ln() - 0.5 * s * s
    };
    // the maximum: 2y(t + y) = 2n + 1 with y = w², the positive root, formed without cancellation
    let disc = (t * t + 2.0 * p).sqrt();
    let y = if t >= 0.0 { p / (t + disc) } else { 0.5 * (disc - t) };
    let w0 = y.sqrt();
    let e0 = e(w0);
    let width = 1.0 / (2.0 * p / y + 4.0 * y).sqrt();
    // the range where E lies within GW_GAUSS_LOG_RANGE of its maximum (E is unimodal)
    let mut k = 1.0;
    while e(w0 + k * width) - e0 > -GW_GAUSS_LOG_RANGE {
        k *= 2.0;
    }
    let b = w0 + k * width;
    let mut k = 1.0;
    let a = loop {
        let w = w0 - k * width;
        if w <= 0.0 {
            break 0.0;
        }
        if e(w) - e0 < -GW_GAUSS_LOG_RANGE {
            break w;
        }
        k *= 2.0;
    };
    let f = |w: f64| if w > 0.0 { (e(w) - e0).exp() } else { 0.0 };
    // four starting panels about the maximum help the adaptive rule on peaked integrands
    let cuts = [a, 0.5 * (a + w0), w0, 0.5 * (w0 + b), b];
    let mut sum = 0.0;
    for c in cuts.windows(2) {
        if c[1] > c[0] {
            sum += integrate(f, c[0], c[1], GW_GAUSS_RTOL, 0.0).value;
        }
    }
    (2.0f64).ln() - LN_SQRT_2PI + e0 + sum.ln()
}

/// ln F_n(t) far below the heights (t < [`GW_GAUSS_DEEP_T`]): with u = −t, F_n is the moment
/// E[(u + z)^n] of the standard normal up to the tail below z = −u (relatively below 1e-190),
///
/// ```text
/// F_n(t) = u^n Σ_j C(n, 2j) (2j − 1)!! u^(−2j),
/// ```
///
/// summed to rounding (terms fall by ~2j/u² each; the series ends for integer n). The
/// quadrature in w cancels catastrophically here (s = t + w² near its peak) and its range
/// search does not end for |t| ≳ 1e160.
fn gauss_ln_gw_deep(n: f64, t: f64) -> f64 {
    let u = -t;
    let inv_u2 = (1.0 / u) / u;
    let (mut sum, mut term) = (1.0f64, 1.0f64);
    for j in 1..=GW_GAUSS_DEEP_MAX_TERMS {
        let jf = j as f64;
        term *= (n - 2.0 * jf + 2.0) * (n - 2.0 * jf + 1.0) / (2.0 * jf) * inv_u2;
        sum += term;
        if term == 0.0 || term.abs() <= f64::EPSILON * 0.25 * sum.abs() {
            break;
        }
    }
    n * u.ln() + sum.ln()
}

/// The scaled Gaussian GW pair u(t) = (I_n(t), I_{n−1}(t)), I_m(t) = ∫_0^∞ w^m e^(−tw − w²/2) dw
/// = F_m(t)/φ(t), tabulated at nodes t_k = lo + k h and continued between them by its Taylor
/// series: the pair solves the linear ODE I_n′ = t I_n − n I_{n−1}, I_{n−1}′ = −I_n
/// (integration by parts: I_{n+1} = n I_{n−1} − t I_n, and I_m′ = −I_{m+1}), whose Taylor
/// coefficients about t_k follow from (k+1) p_{k+1} = t_k p_k + p_{k−1} − n q_k,
/// (k+1) q_{k+1} = −p_k. The node values come from the quadrature [`gauss_ln_gw`]; with
/// |s| ≤ h/2 = [`GW_GAUSS_TAYLOR_STEP`]/2 and [`GW_GAUSS_TAYLOR_TERMS`] terms the series is at
/// rounding level (the scaled functions vary like powers of t, without cancellation), so an
/// evaluation costs ~20 multiply–adds instead of a quadrature.
#[derive(Debug)]
struct GaussTaylor {
    n: f64,
    lo: f64,
    p: Vec<f64>,
    q: Vec<f64>,
}

impl GaussTaylor {
    fn build(n: f64) -> GaussTaylor {
        let (lo, hi) = GW_GAUSS_TAYLOR_RANGE;
        let h = GW_GAUSS_TAYLOR_STEP;
        let m = ((hi - lo) / h).round() as usize + 1;
        let ln_phi = |t: f64| -0.5 * t * t - LN_SQRT_2PI;
        let nodes: Vec<(f64, f64)> = crate::parallel::install(|| {
            (0..m)
                .into_par_iter()
                .map(|k| {
                    let t = lo + k as f64 * h;
                    let a = (gauss_ln_gw(n, t) - ln_phi(t)).exp();
                    let b = if n == 1.0 {
                        (gauss_ln_gw(0.0, t) - ln_phi(t)).exp()
                    } else {
                        (gauss_ln_gw(n - 1.0, t) - ln_phi(t)).exp()
                    };
                    (a, b)
                })
                .collect()
        });
        GaussTaylor { n, lo, p: nodes.iter().map(|v| v.0).collect(), q: nodes.iter().map(|v| v.1).collect() }
    }

    /// (I_n(t), I_{n−1}(t)) for t inside the table's range, else None.
    #[inline]
    fn eval(&self, t: f64) -> Option<(f64, f64)> {
        let h = GW_GAUSS_TAYLOR_STEP;
        let x = (t - self.lo) / h;
        if !(x >= 0.0 && x <= (self.p.len() - 1) as f64) {
            return None;
        }
        let k = x.round() as usize;
        let t0 = self.lo + k as f64 * h;
        let s = t - t0;
        let (mut p_prev, mut p, mut q) = (0.0, self.p[k], self.q[k]);
        let (mut sum_p, mut sum_q) = (p, q);
        let mut sk = 1.0;
        for j in 0..GW_GAUSS_TAYLOR_TERMS {
            let jf = (j + 1) as f64;
            let p_next = (t0 * p + p_prev - self.n * q) / jf;
            let q_next = -p / jf;
            p_prev = p;
            p = p_next;
            q = q_next;
            sk *= s;
            sum_p += p * sk;
            sum_q += q * sk;
        }
        Some((sum_p, sum_q))
    }
}

fn taylor_table(n: f64) -> Option<&'static GaussTaylor> {
    static T32: OnceLock<GaussTaylor> = OnceLock::new();
    static T1: OnceLock<GaussTaylor> = OnceLock::new();
    if n == 1.5 {
        Some(T32.get_or_init(|| GaussTaylor::build(1.5)))
    } else if n == 1.0 {
        Some(T1.get_or_init(|| GaussTaylor::build(1.0)))
    } else {
        None
    }
}

/// (ln F_{3/2}(t), F_{1/2}(t)/F_{3/2}(t)) of the Gaussian: from the Taylor table inside its
/// range, by quadrature outside.
fn gauss_f32_pair(t: f64) -> (f64, f64) {
    if let Some((p, q)) = taylor_table(1.5).and_then(|tb| tb.eval(t)) {
        return (-0.5 * t * t - LN_SQRT_2PI + p.ln(), q / p);
    }
    let a = gauss_ln_gw(1.5, t);
    let b = gauss_ln_gw(0.5, t);
    (a, (b - a).exp())
}

/// ln F_n(t) of the Gaussian for n = 1/2, 1, 3/2 from the Taylor tables where they reach.
fn gauss_ln_tabulated(n: f64, t: f64) -> Option<f64> {
    let (m, second) = if n == 0.5 { (1.5, true) } else { (n, false) };
    let (p, q) = taylor_table(m)?.eval(t)?;
    Some(-0.5 * t * t - LN_SQRT_2PI + if second { q.ln() } else { p.ln() })
}

// ------------------------------------------------------------------------------------------
// Empirical
// ------------------------------------------------------------------------------------------

/// An empirical distribution: sorted samples, suffix sums for F_1 and a multipole tree.
#[derive(Debug)]
pub struct Empirical {
    z: Vec<f64>,
    /// G_j = Σ_{i ≥ j} (z_i − z_j) ≥ 0.
    g: Vec<f64>,
    tree: Tree,
    mean: f64,
    std: f64,
}

impl Empirical {
    fn new(samples: &[f64], normalize: bool) -> Result<Self> {
        if samples.is_empty() {
            return Err(Error::data("samples", "empty array"));
        }
        let mut z = crate::parallel::install(|| -> Result<Vec<f64>> {
            if let Some(i) = samples.par_iter().position_first(|v| !v.is_finite()) {
                return Err(Error::data(
                    "samples",
                    format!("value {} at index {i}; samples must be finite", samples[i]),
                ));
            }
            // sort the IEEE bit patterns mapped to an order-preserving u64 (integer compares;
            // the samples are finite, so the total order is the numeric one)
            let key = |v: f64| {
                let b = v.to_bits();
                if b >> 63 == 1 {
                    !b
                } else {
                    b | (1 << 63)
                }
            };
            let unkey = |k: u64| f64::from_bits(if k >> 63 == 1 { k & !(1 << 63) } else { !k });
            let mut keys: Vec<u64> = samples.par_iter().map(|&v| key(v)).collect();
            keys.par_sort_unstable();
            Ok(keys.into_par_iter().map(unkey).collect())
        })?;
        let n = z.len() as f64;
        let mean = crate::parallel::install(|| z.par_iter().sum::<f64>()) / n;
        let var = crate::parallel::install(|| z.par_iter().map(|v| (v - mean) * (v - mean)).sum::<f64>()) / n;
        let std = var.sqrt();
        let (mean, std) = if normalize {
            if z.len() < 2 || std <= 1e-12 * mean.abs().max(z[z.len() - 1].abs()) {
                return Err(Error::insufficient(
                    "samples",
                    format!("{} samples with rms {std:e}: no spread to normalise", z.len()),
                ));
            }
            crate::parallel::install(|| z.par_iter_mut().for_each(|v| *v = (*v - mean) / std));
            (0.0, 1.0)
        } else {
            (mean, std)
        };
        // compensated backward recurrence G_j = G_{j+1} + (N − 1 − j)(z_{j+1} − z_j)
        let len = z.len();
        let mut g = vec![0.0; len];
        let (mut s, mut comp) = (0.0f64, 0.0f64);
        for j in (0..len.saturating_sub(1)).rev() {
            let term = (len - 1 - j) as f64 * (z[j + 1] - z[j]) - comp;
            let next = s + term;
            comp = (next - s) - term;
            s = next;
            g[j] = s;
        }
        let tree = Tree::build(&z);
        Ok(Empirical { z, g, tree, mean, std })
    }

    /// The sorted samples.
    pub fn sorted(&self) -> &[f64] {
        &self.z
    }

    /// F_n(t).
    pub fn gw(&self, n: f64, t: f64) -> f64 {
        let len = self.z.len();
        let j = self.z.partition_point(|&v| v <= t);
        if j == len {
            return 0.0;
        }
        let above = (len - j) as f64;
        if n == 0.0 {
            return above / len as f64;
        }
        if n == 1.0 {
            return (self.g[j] + above * (self.z[j] - t)) / len as f64;
        }
        self.tree.sum(&self.z, j, t, &[n])[0] / len as f64
    }

    /// (F_a(t), F_b(t)) in one traversal of the tree.
    pub fn gw_pair(&self, a: f64, b: f64, t: f64) -> (f64, f64) {
        let len = self.z.len();
        let j = self.z.partition_point(|&v| v <= t);
        if j == len {
            return (0.0, 0.0);
        }
        let s = self.tree.sum(&self.z, j, t, &[a, b]);
        (s[0] / len as f64, s[1] / len as f64)
    }

    /// F_n(t) by the direct sum Σ max(z_i − t, 0)^n / N (the definition; for tests).
    pub fn gw_direct(&self, n: f64, t: f64) -> f64 {
        let j = self.z.partition_point(|&v| v <= t);
        self.z[j..].iter().map(|&v| pow(v - t, n)).sum::<f64>() / self.z.len() as f64
    }
}

#[inline]
fn pow(d: f64, n: f64) -> f64 {
    if n == 1.5 {
        d * d.sqrt()
    } else if n == 0.5 {
        d.sqrt()
    } else if n == 0.0 {
        1.0
    } else if n == 1.0 {
        d
    } else if n == 2.0 {
        d * d
    } else {
        d.powf(n)
    }
}

/// A node of the multipole tree: samples lo..hi within c ± h, normalised moments at `m`.
#[derive(Debug, Clone, Copy)]
struct Node {
    lo: usize,
    hi: usize,
    c: f64,
    h: f64,
}

/// Levels of nodes (level 0: leaves of GW_TREE_LEAF samples; each level pairs the one below),
/// with GW_TREE_MOMENTS normalised moments m_k = Σ ((z − c)/h)^k / count per node.
#[derive(Debug)]
struct Tree {
    levels: Vec<Vec<Node>>,
    moments: Vec<Vec<f64>>,
}

impl Tree {
    fn build(z: &[f64]) -> Tree {
        const P: usize = GW_TREE_MOMENTS;
        let leaves: Vec<Node> = (0..z.len().div_ceil(GW_TREE_LEAF))
            .map(|i| {
                let lo = i * GW_TREE_LEAF;
                let hi = (lo + GW_TREE_LEAF).min(z.len());
                Node { lo, hi, c: 0.5 * (z[lo] + z[hi - 1]), h: 0.5 * (z[hi - 1] - z[lo]) }
            })
            .collect();
        let leaf_moments: Vec<f64> = crate::parallel::install(|| {
            leaves
                .par_iter()
                .flat_map_iter(|nd| {
                    let mut m = [0.0; P];
                    m[0] = 1.0;
                    if nd.h > 0.0 {
                        // powers of all samples of the leaf advanced together (independent
                        // multiplies, four partial sums per power: no serial dependency chain)
                        let inv = 1.0 / nd.h;
                        let mut x = [0.0; GW_TREE_LEAF];
                        let cnt = nd.hi - nd.lo;
                        for (xi, &v) in x.iter_mut().zip(&z[nd.lo..nd.hi]) {
                            *xi = (v - nd.c) * inv;
                        }
                        let mut pw = x;
                        for mk in m.iter_mut().skip(1) {
                            let mut acc = [0.0; 4];
                            for (q, (p, xi)) in pw[..cnt].iter_mut().zip(&x[..cnt]).enumerate() {
                                acc[q & 3] += *p;
                                *p *= *xi;
                            }
                            *mk = (acc[0] + acc[1]) + (acc[2] + acc[3]);
                        }
                        for mk in m.iter_mut().skip(1) {
                            *mk /= cnt as f64;
                        }
                    }
                    m.into_iter()
                })
                .collect()
        });
        // binomial coefficients C(k, j) for the translation of moments
        let mut binom = vec![[0.0f64; P]; P];
        for k in 0..P {
            binom[k][0] = 1.0;
            for j in 1..=k {
                binom[k][j] = binom[k - 1][j - 1] + if j < k { binom[k - 1][j] } else { 0.0 };
            }
        }
        let mut levels = vec![leaves];
        let mut moments = vec![leaf_moments];
        while levels.last().map_or(0, Vec::len) > 1 {
            let below = levels.last().unwrap_or_else(|| unreachable!());
            let mb = moments.last().unwrap_or_else(|| unreachable!());
            let parents: Vec<(Node, [f64; P])> = crate::parallel::install(|| {
                (0..below.len().div_ceil(2))
                    .into_par_iter()
                    .map(|i| {
                        let kids = &below[2 * i..(2 * i + 2).min(below.len())];
                        let (lo, hi) = (kids[0].lo, kids[kids.len() - 1].hi);
                        let c = 0.5 * (z[lo] + z[hi - 1]);
                        let h = 0.5 * (z[hi - 1] - z[lo]);
                        let mut m = [0.0; P];
                        m[0] = 1.0;
                        if h > 0.0 {
                            m[0] = 0.0;
                            let total = (hi - lo) as f64;
                            for (q, kid) in kids.iter().enumerate() {
                                let w = (kid.hi - kid.lo) as f64 / total;
                                let mk = &mb[(2 * i + q) * P..(2 * i + q + 1) * P];
                                let alpha = kid.h / h;
                                let beta = (kid.c - c) / h;
                                // powers of alpha and beta
                                let mut pa = [1.0; P];
                                let mut pb = [1.0; P];
                                for k in 1..P {
                                    pa[k] = pa[k - 1] * alpha;
                                    pb[k] = pb[k - 1] * beta;
                                }
                                for k in 0..P {
                                    let mut s = 0.0;
                                    for j in 0..=k {
                                        s += binom[k][j] * mk[j] * pa[j] * pb[k - j];
                                    }
                                    m[k] += w * s;
                                }
                            }
                        }
                        (Node { lo, hi, c, h }, m)
                    })
                    .collect()
            });
            levels.push(parents.iter().map(|p| p.0).collect());
            moments.push(parents.into_iter().flat_map(|p| p.1).collect());
        }
        Tree { levels, moments }
    }

    /// Σ_{i ≥ j} (z_i − t)^n for each n of `orders` (at most 2), samples z_i > t for i ≥ j.
    fn sum(&self, z: &[f64], j: usize, t: f64, orders: &[f64]) -> [f64; 2] {
        const P: usize = GW_TREE_MOMENTS;
        let no = orders.len().min(2);
        // per order: the binomial series coefficients, the acceptance ratio θ and the
        // number of terms that brings the truncation bound below GW_TREE_SERIES_TOL
        let mut coef = [[0.0f64; P]; 2];
        let mut theta = [0.0f64; 2];
        for q in 0..no {
            let n = orders[q];
            coef[q][0] = 1.0;
            for k in 1..P {
                coef[q][k] = coef[q][k - 1] * (n - (k - 1) as f64) / k as f64;
            }
            theta[q] = GW_TREE_THETA.min(GW_TREE_THETA_N / n.max(1e-300));
        }
        let th = theta[0].min(if no > 1 { theta[1] } else { f64::INFINITY });
        let mut out = [0.0f64; 2];
        let top = self.levels.len() - 1;
        let mut stack: Vec<(usize, usize)> = Vec::with_capacity(2 * self.levels.len() + 2);
        stack.push((top, 0));
        while let Some((lev, idx)) = stack.pop() {
            let nd = self.levels[lev][idx];
            if nd.hi <= j {
                continue;
            }
            if nd.lo >= j {
                let r = nd.c - t;
                if nd.h <= th * r {
                    let m = &self.moments[lev][idx * P..(idx + 1) * P];
                    let cnt = (nd.hi - nd.lo) as f64;
                    let x = nd.h / r;
                    // both orders share the powers of x; the series of each stops where the
                    // bound of its remaining terms (|m_k| ≤ 1, |C(n, k)| falling for k > n)
                    // is below the tolerance
                    let tol = GW_TREE_SERIES_TOL * (1.0 - x);
                    let nmax = orders[..no].iter().fold(0.0f64, |a, &b| a.max(b));
                    let mut sums = [0.0f64; 2];
                    let mut xp = 1.0;
                    let mut ok = false;
                    for k in 0..P {
                        let mk = m[k] * xp;
                        let mut small = (k as f64) > nmax;
                        for q in 0..no {
                            let c = coef[q][k];
                            sums[q] += c * mk;
                            small &= (c * xp).abs() <= tol;
                        }
                        if small {
                            ok = true;
                            break;
                        }
                        xp *= x;
                    }
                    if ok {
                        for q in 0..no {
                            out[q] += cnt * pow(r, orders[q]) * sums[q];
                        }
                        continue;
                    }
                }
            }
            if lev == 0 {
                for &v in &z[nd.lo.max(j)..nd.hi] {
                    let d = v - t;
                    for q in 0..no {
                        out[q] += pow(d, orders[q]);
                    }
                }
                continue;
            }
            let below = self.levels[lev - 1].len();
            for k in [2 * idx + 1, 2 * idx] {
                if k < below {
                    stack.push((lev - 1, k));
                }
            }
        }
        out
    }
}

// ------------------------------------------------------------------------------------------
// Histogram
// ------------------------------------------------------------------------------------------

/// A piecewise-constant density: probabilities per bin over strictly increasing edges.
#[derive(Debug)]
pub struct Histogram {
    edges: Vec<f64>,
    prob: Vec<f64>,
    mean: f64,
    std: f64,
}

impl Histogram {
    fn new(edges: &[f64], counts: &[f64], normalize: bool) -> Result<Self> {
        if counts.is_empty() {
            return Err(Error::data("counts", "empty array"));
        }
        if edges.len() != counts.len() + 1 {
            return Err(Error::data(
                "edges",
                format!("{} edges for {} bins; need one more edge than counts", edges.len(), counts.len()),
            ));
        }
        if let Some(i) = edges.iter().position(|v| !v.is_finite()) {
            return Err(Error::data(
                "edges",
                format!("value {} at index {i}; edges must be finite", edges[i]),
            ));
        }
        if let Some(i) = edges.windows(2).position(|w| w[1] <= w[0]) {
            return Err(Error::data(
                "edges",
                format!(
                    "edges[{}] = {} is not above edges[{i}] = {}; edges must increase strictly",
                    i + 1,
                    edges[i + 1],
                    edges[i]
                ),
            ));
        }
        if let Some(i) = counts.iter().position(|v| !(v.is_finite() && *v >= 0.0)) {
            return Err(Error::data(
                "counts",
                format!("value {} at index {i}; counts must be finite and >= 0", counts[i]),
            ));
        }
        let total: f64 = counts.iter().sum();
        if !(total > 0.0 && total.is_finite()) {
            return Err(Error::data(
                "counts",
                format!("the counts sum to {total}; need a positive finite total"),
            ));
        }
        let prob: Vec<f64> = counts.iter().map(|c| c / total).collect();
        let mean: f64 = prob.iter().zip(edges.windows(2)).map(|(p, w)| p * 0.5 * (w[0] + w[1])).sum();
        let var: f64 = prob
            .iter()
            .zip(edges.windows(2))
            .map(|(p, w)| {
                let (m, b) = (0.5 * (w[0] + w[1]) - mean, w[1] - w[0]);
                p * (m * m + b * b / 12.0)
            })
            .sum();
        let std = var.sqrt();
        let (edges, mean, std) = if normalize {
            if !(std > 0.0 && std.is_finite()) {
                return Err(Error::insufficient(
                    "counts",
                    format!("a histogram of rms {std:e} cannot be normalised"),
                ));
            }
            (edges.iter().map(|e| (e - mean) / std).collect(), 0.0, 1.0)
        } else {
            (edges.to_vec(), mean, std)
        };
        Ok(Histogram { edges, prob, mean, std })
    }

    /// F_n(t).
    pub fn gw(&self, n: f64, t: f64) -> f64 {
        let m = n + 1.0;
        // first bin whose right edge lies above t
        let first = self.edges[1..].partition_point(|&e| e <= t);
        let mut s = 0.0;
        for j in first..self.prob.len() {
            let p = self.prob[j];
            if p == 0.0 {
                continue;
            }
            let (lo, hi) = (self.edges[j], self.edges[j + 1]);
            let w = hi - lo;
            let diff = if lo <= t {
                (hi - t).powf(m)
            } else {
                let a = lo - t;
                a.powf(m) * (m * (w / a).ln_1p()).exp_m1()
            };
            s += p / w * diff;
        }
        s / m
    }
}

#[cfg(test)]
#[path = "tests/gw.rs"]
mod tests;
