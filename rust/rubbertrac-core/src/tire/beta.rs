//! The symmetric incomplete beta function B(x; a, a) for one fixed a in [1, 2] (Eq. 27).
//!
//! The brush model's sliding force (Eq. 27) is
//! `∫_α^1 (x(1 − x))^(1−n) dx = B(a, a) − B(α; a, a)`, a = 2 − n, with one a for a whole μ–slip
//! curve. [`SymmetricBeta::new`] builds, once per a, a Chebyshev expansion of
//!
//! ```text
//! h(x) = x^(−a) B(x; a, a) = Σ_k (1 − a)_k / (k! (a + k)) x^k      (0 ≤ x ≤ 1/2),
//! ```
//!
//! (the hypergeometric series of the incomplete beta function, DLMF 8.17.8), on
//! [`BETA_CHEBYSHEV_PIECES`] equal pieces of [0, 1/2], so that every evaluation is one power
//! x^a and a polynomial of [`BETA_CHEBYSHEV_TERMS`] terms (the Chebyshev expansion converted to
//! monomials in t, evaluated by Estrin's scheme); above
//! x = 1/2 the symmetry B(x; a, a) = B(a, a) − B(1 − x; a, a) is used, and
//! B(a, a) = 2^(1−a) h(1/2) (the same symmetry at x = 1/2), so that no Gamma function is needed.
//!
//! Why not a crate: the maintained Rust incomplete-beta implementations (statrs' `beta_reg`,
//! puruspe's `betai`) evaluate ln Γ three times and a continued fraction of 10–30 terms on
//! every call, for arbitrary (a, b); here (a, b) is fixed for 10⁷ calls, so that work is done
//! once (checked against SciPy's `betainc` in `tests/test_tire.py`, and against the closed
//! forms a = 2 and a = 3/2 in the unit tests).
//!
//! Accuracy: h is analytic in the disc |x| < 1, so its Chebyshev series on a piece converges
//! like ρ^(−k), ρ = d + √(d² − 1), d the distance of x = 1 from the piece's centre in
//! half-widths: d = 9, ρ = 17.9 on the last piece [3/8, 1/2], where 16 terms reach 1e-20 —
//! below rounding; the evaluation rounds to a few ulps (≤ 4e-15 relative, tested). The series that builds the expansion converges like 2^(−k)
//! at x = 1/2 and has terms of one sign after the first (no cancellation).

use crate::tolerances::{BETA_CHEBYSHEV_PIECES, BETA_CHEBYSHEV_TERMS, BETA_SERIES_TERMS};

/// B(x; a, a) for a fixed a in [1, 2], by a Chebyshev expansion of x^(−a) B(x; a, a) on [0, 1/2].
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricBeta {
    a: f64,
    /// Per piece, the expansion in monomials of t ∈ [−1, 1] (converted from Chebyshev).
    mono: [[f64; BETA_CHEBYSHEV_TERMS]; BETA_CHEBYSHEV_PIECES],
    complete: f64,
}

// Estrin's scheme in [`SymmetricBeta::h`] is written out for 16 terms.
const _: () = assert!(BETA_CHEBYSHEV_TERMS == 16);

/// The monomial coefficients of Σ' c_k T_k(t): T_{k+1} = 2t T_k − T_{k−1} on coefficient
/// vectors. The terms fall like 17.9^(−k) and T_k's coefficients grow like ~2^k, so the
/// monomial sum is as well conditioned as the Chebyshev one (Σ|a_k| ≈ 1.1 |a_0|).
fn chebyshev_to_monomial(c: &[f64; BETA_CHEBYSHEV_TERMS]) -> [f64; BETA_CHEBYSHEV_TERMS] {
    let m = BETA_CHEBYSHEV_TERMS;
    let mut out = [0.0; BETA_CHEBYSHEV_TERMS];
    let (mut prev, mut cur) = (vec![0.0; m], vec![0.0; m]);
    prev[0] = 1.0; // T_0
    cur[1] = 1.0; // T_1
    out[0] += c[0];
    for (j, v) in cur.iter().enumerate() {
        out[j] += c[1] * v;
    }
    for &ck in &c[2..] {
        let mut next = vec![0.0; m];
        for j in 0..m {
            let shifted = if j > 0 { 2.0 * cur[j - 1] } else { 0.0 };
            next[j] = shifted - prev[j];
        }
        for (o, v) in out.iter_mut().zip(&next) {
            *o += ck * v;
        }
        prev = std::mem::replace(&mut cur, next);
    }
    out
}

/// h(x) = Σ_k (1 − a)_k/(k! (a + k)) x^k by its power series (x ≤ 1/2; construction only).
fn h_series(a: f64, x: f64) -> f64 {
    let mut term = 1.0; // (1 − a)_k / k! · x^k
    let mut sum = 1.0 / a;
    for k in 0..BETA_SERIES_TERMS {
        let kf = k as f64;
        term *= (kf + 1.0 - a) / (kf + 1.0) * x;
        let add = term / (a + kf + 1.0);
        sum += add;
        if add.abs() <= f64::EPSILON * 1e-3 * sum.abs() {
            break;
        }
    }
    sum
}

impl SymmetricBeta {
    /// The expansion for `a` (the caller checks 1 ≤ a ≤ 2, i.e. 0 ≤ n ≤ 1 with a = 2 − n).
    pub fn new(a: f64) -> Self {
        let m = BETA_CHEBYSHEV_TERMS;
        let mf = m as f64;
        let pieces = BETA_CHEBYSHEV_PIECES as f64;
        let mut cheb = [[0.0; BETA_CHEBYSHEV_TERMS]; BETA_CHEBYSHEV_PIECES];
        for (p, coef) in cheb.iter_mut().enumerate() {
            // Values at the Chebyshev points of the first kind on piece p of [0, 1/2], then the
            // discrete cosine transform that gives the coefficients of Σ' c_j T_j(t).
            let (lo, half) = (0.5 * p as f64 / pieces, 0.25 / pieces);
            let values: Vec<f64> = (0..m)
                .map(|j| {
                    let t = (std::f64::consts::PI * (j as f64 + 0.5) / mf).cos();
                    h_series(a, lo + half * (t + 1.0))
                })
                .collect();
            for (i, c) in coef.iter_mut().enumerate() {
                // cos(π i (j + 1/2)/m) with the angle reduced exactly, as i(2j + 1) mod 4m in
                // units of π/(2m): an unreduced angle of tens of radians costs ~1e-15.
                let s: f64 = values
                    .iter()
                    .enumerate()
                    .map(|(j, v)| {
                        let k = (i * (2 * j + 1)) % (4 * m);
                        v * (std::f64::consts::PI * k as f64 / (2.0 * mf)).cos()
                    })
                    .sum();
                *c = 2.0 * s / mf;
            }
            coef[0] *= 0.5;
        }
        let complete = 2.0 * (-a * std::f64::consts::LN_2).exp() * h_series(a, 0.5);
        let mono = cheb.map(|c| chebyshev_to_monomial(&c));
        SymmetricBeta { a, mono, complete }
    }

    /// The parameter a.
    pub fn a(&self) -> f64 {
        self.a
    }

    /// The complete beta function B(a, a) = Γ(a)²/Γ(2a).
    pub fn complete(&self) -> f64 {
        self.complete
    }

    /// h(x) = x^(−a) B(x; a, a) for 0 ≤ x ≤ 1/2 (Clenshaw's recurrence).
    #[inline]
    pub fn h(&self, x: f64) -> f64 {
        let scaled = x * (2 * BETA_CHEBYSHEV_PIECES) as f64;
        let p = (scaled as usize).min(BETA_CHEBYSHEV_PIECES - 1);
        let t = 2.0 * (scaled - p as f64) - 1.0;
        // Estrin's scheme: four levels of independent multiply–adds instead of Horner's or
        // Clenshaw's chain of 16 (the kernel is latency-bound; measured 23 → 9 ns).
        let a = &self.mono[p];
        let (t2, t4) = (t * t, t * t * t * t);
        let t8 = t4 * t4;
        let pair = |k: usize| a[k] + a[k + 1] * t;
        let quad = |k: usize| pair(k) + pair(k + 2) * t2;
        let oct = |k: usize| quad(k) + quad(k + 4) * t4;
        oct(0) + oct(8) * t8
    }

    /// B(x; a, a) = ∫₀ˣ (t(1 − t))^(a−1) dt from x and 1 − x, each given with its logarithm
    /// (the caller knows them to full relative accuracy; `ln_x = −∞` for x = 0). Both ends are
    /// exact: B(0; a, a) = 0 and B(1; a, a) = B(a, a).
    #[inline]
    pub fn lower(&self, x: f64, ln_x: f64, one_minus_x: f64, ln_one_minus_x: f64) -> f64 {
        if x <= 0.5 {
            (self.a * ln_x).exp() * self.h(x)
        } else {
            self.complete - (self.a * ln_one_minus_x).exp() * self.h(one_minus_x)
        }
    }

    /// The regularized I_x(a, a) = B(x; a, a)/B(a, a) for x in [0, 1].
    pub fn regularized(&self, x: f64) -> f64 {
        let y = 1.0 - x;
        self.lower(x, x.ln(), y, (-x).ln_1p()) / self.complete
    }
}

#[cfg(test)]
#[path = "tests/beta.rs"]
mod tests;
