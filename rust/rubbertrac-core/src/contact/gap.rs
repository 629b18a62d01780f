//! Load → gap (Eq. 13): σ0 = 0.53 (ξ⊥/ξ∥) |G*(ω_min)| σ_s^(3/2) F^s_{3/2}(t_s), solved for the
//! summit gap t_s given y = F^s_{3/2}(t_s).
//!
//! F_{3/2} is decreasing in t (dF_{3/2}/dt = −(3/2) F_{1/2} < 0 inside the support), so the
//! inversion is a monotone root finding: a table of ln F_{3/2} at [`GAP_TABLE_NODES`] gaps,
//! built once per distribution, brackets the root between two nodes and guesses it by cubic
//! Hermite interpolation (the nodes carry the exact slope); a Newton iteration on
//! ln F_{3/2}(t) − ln y with the exact F_{3/2} and F_{1/2}, safeguarded by bisection inside the
//! bracket, then polishes it to |ln F_{3/2}(t_s) − ln y| ≤ [`GAP_LN_TOL`].

use crate::contact::gw::HeightDistribution;
use crate::error::{Error, Result};
use crate::tolerances::{GAP_LN_TOL, GAP_MAX_ITER, GAP_TABLE_BELOW, GAP_TABLE_GAUSS_RANGE, GAP_TABLE_NODES};

/// The inverse of t ↦ F_{3/2}(t) of a distribution.
#[derive(Debug, Clone)]
pub struct GapSolver {
    dist: HeightDistribution,
    /// Nodes in the shape's own coordinate u = (t − shift)/scale.
    u: Vec<f64>,
    /// ln F_{3/2}(u) of the shape (decreasing; −∞ at and above the top of a bounded support).
    l: Vec<f64>,
    /// d ln F_{3/2}/du = −(3/2) F_{1/2}/F_{3/2}.
    d: Vec<f64>,
}

impl GapSolver {
    /// The table of `dist` (built in parallel).
    pub fn new(dist: &HeightDistribution) -> Self {
        let shape = dist.shape();
        let (lo, hi) = match shape.support() {
            (a, b) if a.is_finite() => (a - GAP_TABLE_BELOW, b),
            _ => GAP_TABLE_GAUSS_RANGE,
        };
        let n = GAP_TABLE_NODES;
        let u: Vec<f64> = (0..n).map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64).collect();
        use rayon::prelude::*;
        let ld: Vec<(f64, f64)> = crate::parallel::install(|| {
            u.par_iter()
                .map(|&x| {
                    let (l, r) = shape.ln_f32_and_ratio(x);
                    (l, -1.5 * r)
                })
                .collect()
        });
        GapSolver {
            dist: dist.clone(),
            u,
            l: ld.iter().map(|p| p.0).collect(),
            d: ld.iter().map(|p| p.1).collect(),
        }
    }

    /// The distribution.
    pub fn distribution(&self) -> &HeightDistribution {
        &self.dist
    }

    /// The gap t with F_{3/2}(t) = exp(`ln_y`) of the distribution (with its affine map), and
    /// ln F_{3/2}(t) at the returned t.
    pub fn solve_ln(&self, ln_y: f64) -> Result<(f64, f64)> {
        if !ln_y.is_finite() {
            return Err(Error::data("pressure", format!("ln F_3/2 = {ln_y} cannot be inverted (Eq. 13)")));
        }
        let (a, b) = self.dist.affine_map();
        let target = ln_y - 1.5 * a.ln();
        let (u, l) = self.solve_shape(target)?;
        Ok((a * u + b, l + 1.5 * a.ln()))
    }

    fn eval(&self, u: f64) -> (f64, f64) {
        let (l, r) = self.dist.shape().ln_f32_and_ratio(u);
        (l, -1.5 * r)
    }

    fn solve_shape(&self, target: f64) -> Result<(f64, f64)> {
        let n = self.u.len();
        let step = self.u[1] - self.u[0];
        let (mut lo, mut hi, guess);
        if target > self.l[0] {
            // below the table: F_{3/2} grows at least as |u|^(3/2); widen geometrically
            hi = self.u[0];
            let mut w = step;
            loop {
                let x = self.u[0] - w;
                if self.eval(x).0 >= target {
                    lo = x;
                    break;
                }
                hi = x;
                w *= 2.0;
                if !w.is_finite() || w > 1e300 {
                    return Err(Error::data("pressure", "Eq. 13 has no gap for this load (F_3/2 bounded)"));
                }
            }
            guess = 0.5 * (lo + hi);
        } else if target < self.l[n - 1] {
            // above the table (unbounded support only)
            lo = self.u[n - 1];
            let mut w = step;
            loop {
                let x = self.u[n - 1] + w;
                if self.eval(x).0 <= target {
                    hi = x;
                    break;
                }
                lo = x;
                w *= 2.0;
                if !w.is_finite() || w > 1e300 {
                    return Err(Error::data("pressure", "Eq. 13 has no gap for this load"));
                }
            }
            guess = 0.5 * (lo + hi);
        } else {
            // l decreasing: the last node with l ≥ target
            let k = self.l.partition_point(|&v| v >= target).saturating_sub(1).min(n - 2);
            lo = self.u[k];
            hi = self.u[k + 1];
            guess = hermite_inverse(self.l[k], self.l[k + 1], self.d[k] * step, self.d[k + 1] * step, target)
                .map_or(0.5 * (lo + hi), |s| lo + s * step);
        }
        let mut x = guess;
        for _ in 0..GAP_MAX_ITER {
            let (l, d) = self.eval(x);
            let g = l - target;
            if g.abs() <= GAP_LN_TOL {
                return Ok((x, l));
            }
            if g > 0.0 {
                lo = x;
            } else {
                hi = x;
            }
            let mut next = if g.is_finite() && d.is_finite() && d < 0.0 { x - g / d } else { f64::NAN };
            if !(next > lo && next < hi) {
                next = 0.5 * (lo + hi);
            }
            if (hi - lo) <= 4.0 * f64::EPSILON * x.abs().max(1.0) || next == x {
                let (l, _) = self.eval(next);
                return Ok((next, l));
            }
            x = next;
        }
        Err(Error::NoConvergence {
            method: "load → gap inversion (Eq. 13)",
            reason: format!("{GAP_MAX_ITER} iterations, bracket [{lo}, {hi}]"),
        })
    }
}

/// The s in [0, 1] where the cubic Hermite interpolant with end values (l0, l1) and end slopes
/// (d0, d1) (per unit s) equals `target`, by Newton from the linear guess; None if the data
/// are not finite.
fn hermite_inverse(l0: f64, l1: f64, d0: f64, d1: f64, target: f64) -> Option<f64> {
    if !(l0.is_finite() && l1.is_finite() && d0.is_finite() && d1.is_finite()) || l0 == l1 {
        return None;
    }
    let p = |s: f64| {
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * l0
            + (s3 - 2.0 * s2 + s) * d0
            + (-2.0 * s3 + 3.0 * s2) * l1
            + (s3 - s2) * d1
    };
    let dp = |s: f64| {
        let s2 = s * s;
        (6.0 * s2 - 6.0 * s) * l0
            + (3.0 * s2 - 4.0 * s + 1.0) * d0
            + (-6.0 * s2 + 6.0 * s) * l1
            + (3.0 * s2 - 2.0 * s) * d1
    };
    let mut s = ((target - l0) / (l1 - l0)).clamp(0.0, 1.0);
    for _ in 0..8 {
        let dv = dp(s);
        if dv == 0.0 || !dv.is_finite() {
            break;
        }
        s = (s - (p(s) - target) / dv).clamp(0.0, 1.0);
    }
    Some(s)
}
