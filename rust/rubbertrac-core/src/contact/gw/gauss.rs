//! The Gaussian shape: closed forms, the log-quadrature and the tabulated Taylor continuation.

use std::f64::consts::{FRAC_1_SQRT_2, PI};
use std::sync::OnceLock;

use rayon::prelude::*;

use crate::numerics::integrate;
use crate::tolerances::{
    GW_GAUSS_DEEP_MAX_TERMS, GW_GAUSS_DEEP_T, GW_GAUSS_F1_CLOSED_MAX_T, GW_GAUSS_LOG_RANGE, GW_GAUSS_RTOL,
    GW_GAUSS_TAYLOR_RANGE, GW_GAUSS_TAYLOR_STEP, GW_GAUSS_TAYLOR_TERMS,
};

/// ln √(2π).
const LN_SQRT_2PI: f64 = 0.918_938_533_204_672_8;

#[inline]
pub(super) fn exp_neg_half_square(t: f64) -> f64 {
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
pub(super) fn gauss_ln_gw_deep(n: f64, t: f64) -> f64 {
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
pub(super) struct GaussTaylor {
    pub(super) n: f64,
    pub(super) lo: f64,
    pub(super) p: Vec<f64>,
    pub(super) q: Vec<f64>,
}

impl GaussTaylor {
    pub(super) fn build(n: f64) -> GaussTaylor {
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
    pub(super) fn eval(&self, t: f64) -> Option<(f64, f64)> {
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

pub(super) fn taylor_table(n: f64) -> Option<&'static GaussTaylor> {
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
pub(super) fn gauss_f32_pair(t: f64) -> (f64, f64) {
    if let Some((p, q)) = taylor_table(1.5).and_then(|tb| tb.eval(t)) {
        return (-0.5 * t * t - LN_SQRT_2PI + p.ln(), q / p);
    }
    let a = gauss_ln_gw(1.5, t);
    let b = gauss_ln_gw(0.5, t);
    (a, (b - a).exp())
}

/// ln F_n(t) of the Gaussian for n = 1/2, 1, 3/2 from the Taylor tables where they reach.
pub(super) fn gauss_ln_tabulated(n: f64, t: f64) -> Option<f64> {
    let (m, second) = if n == 0.5 { (1.5, true) } else { (n, false) };
    let (p, q) = taylor_table(m)?.eval(t)?;
    Some(-0.5 * t * t - LN_SQRT_2PI + if second { q.ln() } else { p.ln() })
}
