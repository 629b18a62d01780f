//! The two-segment broken-line fit shared by the Eq. 8 and Eq. 9 fits (see the parent module).
use nalgebra::Matrix3;

use crate::error::{Error, Result};
use crate::numerics::brent_minimize;
#[cfg(doc)]
use crate::surface::synth::{SelfAffineSpectrum, SpectrumModel};
use crate::tolerances::{FIT_BREAK_XTOL, FIT_MIN_SEGMENT_POINTS};

/// Which side of the break the flat segment lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plateau {
    /// `y = c + b·min(x − x_b, 0)`: sloped below the break, flat above (Eq. 8 in ln λ).
    AboveBreak,
    /// `y = c + b·max(x − x_b, 0)`: flat below the break, sloped above (Eq. 9 in ln f).
    BelowBreak,
}

/// Where the best break lies relative to the data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BreakAt {
    /// Both segments hold at least [`FIT_MIN_SEGMENT_POINTS`] points: all three parameters are
    /// determined.
    Interior,
    /// Fewer than [`FIT_MIN_SEGMENT_POINTS`] points lie below the break.
    LowEnd,
    /// Fewer than [`FIT_MIN_SEGMENT_POINTS`] points lie above the break.
    HighEnd,
}

/// A least-squares broken line `y = c + b·min(x − x_b, 0)` or `y = c + b·max(x − x_b, 0)`.
#[derive(Debug, Clone, PartialEq)]
pub struct BrokenLine {
    /// Level of the flat segment.
    pub c: f64,
    /// Slope of the sloped segment.
    pub b: f64,
    /// Abscissa of the break.
    pub x_break: f64,
    /// Gauss–Newton covariance of (c, b, x_break), s² (JᵀWJ)⁻¹; NaN unless
    /// [`BreakAt::Interior`].
    pub covariance: [[f64; 3]; 3],
    /// Number of points fitted.
    pub n_points: usize,
    /// Points on the flat segment (abscissa on the flat side of the break).
    pub n_flat: usize,
    /// Weighted rms residual sqrt(Σ w r² / Σ w).
    pub rms_residual: f64,
    /// Where the break lies.
    pub break_at: BreakAt,
}

/// Sums of the linear least-squares problem y = c + b u at a fixed break.
struct LinearFit {
    sse: f64,
    c: f64,
    b: f64,
}

struct Problem<'a> {
    x: &'a [f64],
    y: &'a [f64],
    w: &'a [f64],
    plateau: Plateau,
}

impl Problem<'_> {
    /// u(x) = min(x − x_b, 0) or max(x − x_b, 0): the distance from the break on the sloped side.
    fn u(&self, x: f64, xb: f64) -> f64 {
        match self.plateau {
            Plateau::AboveBreak => (x - xb).min(0.0),
            Plateau::BelowBreak => (x - xb).max(0.0),
        }
    }

    /// Closed-form weighted least squares of y = c + b u at a fixed break (centred sums).
    fn linear(&self, xb: f64) -> LinearFit {
        let (mut sw, mut su, mut sy) = (0.0, 0.0, 0.0);
        for ((&x, &y), &w) in self.x.iter().zip(self.y).zip(self.w) {
            sw += w;
            su += w * self.u(x, xb);
            sy += w * y;
        }
        let (um, ym) = (su / sw, sy / sw);
        let (mut suu, mut suy) = (0.0, 0.0);
        for ((&x, &y), &w) in self.x.iter().zip(self.y).zip(self.w) {
            let du = self.u(x, xb) - um;
            suu += w * du * du;
            suy += w * du * (y - ym);
        }
        // All points on the flat side: the slope is not identified and the fit is a constant.
        let b = if suu > 0.0 { suy / suu } else { 0.0 };
        let c = ym - b * um;
        let sse = self
            .x
            .iter()
            .zip(self.y)
            .zip(self.w)
            .map(|((&x, &y), &w)| {
                let r = y - c - b * self.u(x, xb);
                w * r * r
            })
            .sum();
        LinearFit { sse, c, b }
    }

    fn n_flat(&self, xb: f64) -> usize {
        match self.plateau {
            Plateau::AboveBreak => self.x.iter().filter(|&&x| x >= xb).count(),
            Plateau::BelowBreak => self.x.iter().filter(|&&x| x <= xb).count(),
        }
    }
}

/// The SSE at a break inside one interval between consecutive abscissae, where the set of
/// sloped points is fixed, in O(1) per evaluation and without cancellation in the sums.
///
/// With y centred on its weighted mean (Σwy = 0) and the sloped points' offsets
/// e_i = x_i − x̄_s from their own weighted mean, u_i = e_i + δ with δ = x̄_s − x_b, so
/// Σwu = W_s δ, Σwu² = V_s + W_s δ², Σwuy = C_s + δ Y_s (V_s = Σwe², C_s = Σwey, Y_s = Σwy
/// over the sloped points). The 2 × 2 normal equations then give
/// SSE = Y₂ − W (Σwuy)² / det with det = W V_s + W_s δ² (W − W_s), a sum of non-negative terms.
struct IntervalSse {
    w: f64,
    y2: f64,
    ws: f64,
    x_mean: f64,
    vs: f64,
    ys: f64,
    cs: f64,
}

impl IntervalSse {
    /// The interval's sloped points are `sloped` (indices into the problem), y centred by `y0`.
    fn new(p: &Problem, sloped: std::ops::Range<usize>, y0: f64, w: f64, y2: f64) -> Self {
        let (xs, ys, wsl) = (&p.x[sloped.clone()], &p.y[sloped.clone()], &p.w[sloped]);
        let ws: f64 = wsl.iter().sum();
        if ws <= 0.0 {
            return IntervalSse { w, y2, ws: 0.0, x_mean: 0.0, vs: 0.0, ys: 0.0, cs: 0.0 };
        }
        let x_mean = xs.iter().zip(wsl).map(|(x, w)| w * x).sum::<f64>() / ws;
        let (mut vs, mut sy, mut cs) = (0.0, 0.0, 0.0);
        for ((&x, &y), &wi) in xs.iter().zip(ys).zip(wsl) {
            let (e, yc) = (x - x_mean, y - y0);
            vs += wi * e * e;
            sy += wi * yc;
            cs += wi * e * yc;
        }
        IntervalSse { w, y2, ws, x_mean, vs, ys: sy, cs }
    }

    fn sse(&self, xb: f64) -> f64 {
        if self.ws <= 0.0 {
            return self.y2;
        }
        let delta = self.x_mean - xb;
        let suy = self.cs + delta * self.ys;
        let det = self.w * self.vs + self.ws * delta * delta * (self.w - self.ws);
        if det <= 0.0 {
            return self.y2;
        }
        (self.y2 - self.w * suy * suy / det).max(0.0)
    }
}

/// Weighted least-squares fit of a two-segment broken line with one flat segment:
/// `y = c + b·min(x − x_b, 0)` ([`Plateau::AboveBreak`]) or `y = c + b·max(x − x_b, 0)`
/// ([`Plateau::BelowBreak`]), minimising Σ w (y − model)² over (c, b, x_b) with x_b in
/// [min x, max x].
///
/// For a fixed break (c, b) are the closed-form solution of the 2 × 2 normal equations. Inside
/// each interval between consecutive distinct abscissae the split of the points between the
/// segments is fixed and the SSE smooth in x_b: every interval is scanned (ends and midpoint)
/// and refined by Brent's minimisation to the tolerance [`FIT_BREAK_XTOL`] (relative, in units
/// of x) with an O(1) SSE from the interval's sums, and the best one and its neighbours once more
/// with the two-pass SSE of the residuals. The result is the global least-squares optimum over
/// x_b in [min x, max x]; the cost is O(n²) for the sums plus O(1) per Brent iteration. The covariance is the
/// Gauss–Newton s² (JᵀWJ)⁻¹ with J = ∂model/∂(c, b, x_b) and s² = Σ w r²/(n − 3); it is
/// computed only when both segments hold at least [`FIT_MIN_SEGMENT_POINTS`] points
/// ([`BreakAt::Interior`]), else NaN.
///
/// # Errors
/// Lengths differ; fewer than 2·[`FIT_MIN_SEGMENT_POINTS`] points; non-finite x or y; weights
/// not finite and > 0; x not non-decreasing; all x equal; a singular Gauss–Newton matrix at an
/// interior break (collinear data).
pub fn fit_broken_line(x: &[f64], y: &[f64], w: &[f64], plateau: Plateau) -> Result<BrokenLine> {
    if y.len() != x.len() || w.len() != x.len() {
        return Err(Error::data(
            "x, y, w",
            format!("lengths differ: {}, {} and {}", x.len(), y.len(), w.len()),
        ));
    }
    let min_points = 2 * FIT_MIN_SEGMENT_POINTS;
    if x.len() < min_points {
        return Err(Error::insufficient(
            "x",
            format!("a broken-line fit needs at least {min_points} points, got {}", x.len()),
        ));
    }
    if let Some((i, v)) = x.iter().zip(y).enumerate().find(|(_, (a, b))| !a.is_finite() || !b.is_finite()) {
        return Err(Error::data("x, y", format!("non-finite point ({}, {}) at index {i}", v.0, v.1)));
    }
    if let Some((i, v)) = w.iter().enumerate().find(|(_, v)| !(v.is_finite() && **v > 0.0)) {
        return Err(Error::data("w", format!("weights must be finite and > 0, got {v} at index {i}")));
    }
    if let Some(i) = x.windows(2).position(|p| p[1] < p[0]) {
        return Err(Error::data("x", format!("must be non-decreasing, got {} then {}", x[i], x[i + 1])));
    }
    let mut xs: Vec<f64> = x.to_vec();
    xs.dedup();
    if xs.len() < 2 {
        return Err(Error::insufficient("x", "all abscissae are equal; a slope needs two distinct values"));
    }
    let p = Problem { x, y, w, plateau };

    // 1. Every interval between consecutive distinct abscissae: the split of the points is
    //    fixed inside it and the SSE smooth in x_b. Scan its end points and midpoint, and refine
    //    it by Brent, with the O(1) SSE of [`IntervalSse`].
    let sw: f64 = w.iter().sum();
    let y0 = y.iter().zip(w).map(|(y, w)| w * y).sum::<f64>() / sw;
    let y2: f64 = y.iter().zip(w).map(|(y, w)| w * (y - y0) * (y - y0)).sum();
    let n = x.len();
    let mut ranked: Vec<(f64, usize)> = Vec::with_capacity(xs.len() - 1);
    for (i, iv) in xs.windows(2).enumerate() {
        let (a, b) = (iv[0], iv[1]);
        // Sloped inside (a, b): x ≤ a (flat above the break) or x ≥ b (flat below).
        let sloped = match plateau {
            Plateau::AboveBreak => 0..x.partition_point(|&v| v <= a),
            Plateau::BelowBreak => x.partition_point(|&v| v < b)..n,
        };
        let part = IntervalSse::new(&p, sloped, y0, sw, y2);
        let scan = [a, 0.5 * (a + b), b].iter().map(|&t| part.sse(t)).fold(f64::INFINITY, f64::min);
        let (_, refined) = brent_minimize(|t| part.sse(t), a, b, FIT_BREAK_XTOL)?;
        ranked.push((scan.min(refined), i));
    }
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    // 2. The best interval and its neighbours again with the two-pass SSE of the residuals
    //    (the O(1) form loses digits to cancellation when the residuals are tiny).
    let mut best = (f64::INFINITY, xs[0]);
    let i0 = ranked[0].1;
    for i in i0.saturating_sub(1)..=(i0 + 1).min(xs.len() - 2) {
        let (xb, sse) = brent_minimize(|t| p.linear(t).sse, xs[i], xs[i + 1], FIT_BREAK_XTOL)?;
        if sse < best.0 {
            best = (sse, xb);
        }
    }
    let xb = best.1;
    let lin = p.linear(xb);
    let n_flat = p.n_flat(xb);
    let rms_residual = (lin.sse / sw).sqrt();
    let (low, high) = match plateau {
        Plateau::AboveBreak => (n - n_flat, n_flat),
        Plateau::BelowBreak => (n_flat, n - n_flat),
    };
    let break_at = if low < FIT_MIN_SEGMENT_POINTS {
        BreakAt::LowEnd
    } else if high < FIT_MIN_SEGMENT_POINTS {
        BreakAt::HighEnd
    } else {
        BreakAt::Interior
    };
    let mut covariance = [[f64::NAN; 3]; 3];
    if break_at == BreakAt::Interior {
        // J rows: ∂/∂c = 1, ∂/∂b = u, ∂/∂x_b = −b on the sloped side (u ≠ 0 there), 0 on the flat.
        let mut jtj = Matrix3::<f64>::zeros();
        for (&xi, &wi) in x.iter().zip(w) {
            let u = p.u(xi, xb);
            let sloped = match plateau {
                Plateau::AboveBreak => xi < xb,
                Plateau::BelowBreak => xi > xb,
            };
            let row = [1.0, u, if sloped { -lin.b } else { 0.0 }];
            for r in 0..3 {
                for c in 0..3 {
                    jtj[(r, c)] += wi * row[r] * row[c];
                }
            }
        }
        let inv = jtj.try_inverse().ok_or_else(|| {
            Error::insufficient("x, y", "the Gauss–Newton matrix is singular: the break is not determined")
        })?;
        let s2 = lin.sse / (n as f64 - 3.0);
        for (r, row) in covariance.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = s2 * inv[(r, c)];
            }
        }
    }
    Ok(BrokenLine {
        c: lin.c,
        b: lin.b,
        x_break: xb,
        covariance,
        n_points: n,
        n_flat,
        rms_residual,
        break_at,
    })
}
