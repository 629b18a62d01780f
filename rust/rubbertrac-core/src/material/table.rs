//! Monotone piecewise-cubic (PCHIP) interpolation and the tabulated master curve (docs/model.md §7).
//!
//! [`Pchip`] is the Fritsch–Carlson shape-preserving Hermite interpolant with the node slopes of
//! F. N. Fritsch & J. Butland, "A method for constructing local monotone piecewise cubic
//! interpolants", SIAM J. Sci. Stat. Comput. 5 (1984) 300–304 — the slopes SciPy's
//! `PchipInterpolator` uses, so that the two agree to rounding:
//!
//! * interior node k: d_k = 0 where the secants m_{k−1}, m_k differ in sign or one is 0, else the
//!   weighted harmonic mean (w₁ + w₂)/(w₁/m_{k−1} + w₂/m_k), w₁ = 2h_k + h_{k−1},
//!   w₂ = h_k + 2h_{k−1};
//! * end nodes: the one-sided three-point estimate ((2h₀ + h₁)m₀ − h₀m₁)/(h₀ + h₁), set to 0 if
//!   its sign differs from m₀ and limited to 3m₀ if m₀, m₁ differ in sign and it exceeds 3|m₀|;
//! * two nodes: the straight line.
//!
//! On every interval whose end values are ordered the interpolant stays between them (no
//! overshoot), and it passes through the nodes exactly.
//!
//! [`TableCurve`] interpolates log G′ and log G″ over log ω with two such interpolants (log–log
//! PCHIP); outside the table it either refuses or continues each curve with its end slope in
//! log–log (a power law, "flat in slope"), and says which points were continued.

use crate::error::{Error, Result};
use crate::tolerances::FREQUENCY_DUPLICATE_RTOL;

/// A monotone piecewise-cubic Hermite interpolant y(x) through strictly increasing x.
#[derive(Debug, Clone, PartialEq)]
pub struct Pchip {
    x: Vec<f64>,
    y: Vec<f64>,
    d: Vec<f64>,
}

impl Pchip {
    /// The interpolant through `(x_k, y_k)`; `x` finite and strictly increasing, `y` finite, at
    /// least two nodes. `x_name`, `y_name` name the arguments in errors.
    pub fn new(x_name: &'static str, x: Vec<f64>, y_name: &'static str, y: Vec<f64>) -> Result<Self> {
        let n = x.len();
        if y.len() != n {
            return Err(Error::data(y_name, format!("{} values for {n} values of {x_name}", y.len())));
        }
        if n < 2 {
            return Err(Error::insufficient(x_name, format!("{n} nodes; interpolation needs at least 2")));
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(Error::data(x_name, format!("value {} at index {i} is not finite", x[i])));
        }
        if let Some(i) = y.iter().position(|v| !v.is_finite()) {
            return Err(Error::data(y_name, format!("value {} at index {i} is not finite", y[i])));
        }
        if let Some(i) = x.windows(2).position(|w| w[1] <= w[0]) {
            let what = if x[i + 1] == x[i] { "duplicate" } else { "decreasing" };
            return Err(Error::data(
                x_name,
                format!(
                    "{what} values {} and {} at indices {i} and {}; must be strictly increasing",
                    x[i],
                    x[i + 1],
                    i + 1
                ),
            ));
        }
        let d = slopes(&x, &y);
        Ok(Pchip { x, y, d })
    }

    /// The nodes x_k.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// The node values y_k.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// The node slopes dy/dx at x_k.
    pub fn slopes(&self) -> &[f64] {
        &self.d
    }

    /// First and last node.
    pub fn range(&self) -> (f64, f64) {
        (self.x[0], self.x[self.x.len() - 1])
    }

    /// Whether `u` lies in [x₀, x_{n−1}] (false for NaN).
    pub fn contains(&self, u: f64) -> bool {
        let (lo, hi) = self.range();
        u >= lo && u <= hi
    }

    /// y(u) for u in the table (the caller checks [`Pchip::contains`]; outside, the end cubic is
    /// continued). At a node the node value is returned exactly.
    pub fn eval(&self, u: f64) -> f64 {
        let n = self.x.len();
        let k = self.x.partition_point(|&v| v <= u).clamp(1, n - 1) - 1;
        let h = self.x[k + 1] - self.x[k];
        let t = (u - self.x[k]) / h;
        if t == 0.0 {
            return self.y[k];
        }
        if t == 1.0 {
            return self.y[k + 1];
        }
        let t2 = t * t;
        let t3 = t2 * t;
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        h00 * self.y[k] + h10 * h * self.d[k] + h01 * self.y[k + 1] + h11 * h * self.d[k + 1]
    }

    /// y(u), continued outside the table by the straight line with the end node's slope; the
    /// flag says whether `u` was outside.
    pub fn eval_linear_ends(&self, u: f64) -> (f64, bool) {
        let n = self.x.len();
        if u < self.x[0] {
            (self.y[0] + self.d[0] * (u - self.x[0]), true)
        } else if u > self.x[n - 1] {
            (self.y[n - 1] + self.d[n - 1] * (u - self.x[n - 1]), true)
        } else {
            (self.eval(u), false)
        }
    }
}

/// Fritsch–Butland node slopes (SciPy's `PchipInterpolator`), see the module docs.
fn slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let m: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
    if n == 2 {
        return vec![m[0], m[0]];
    }
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        let (a, b) = (m[k - 1], m[k]);
        if a == 0.0 || b == 0.0 || (a > 0.0) != (b > 0.0) {
            d[k] = 0.0;
        } else {
            let w1 = 2.0 * h[k] + h[k - 1];
            let w2 = h[k] + 2.0 * h[k - 1];
            d[k] = (w1 + w2) / (w1 / a + w2 / b);
        }
    }
    d[0] = edge_slope(h[0], h[1], m[0], m[1]);
    d[n - 1] = edge_slope(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
    d
}

/// One-sided three-point end slope, limited to keep the end interval shape-preserving.
fn edge_slope(h0: f64, h1: f64, m0: f64, m1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if sign(d) != sign(m0) {
        0.0
    } else if sign(m0) != sign(m1) && d.abs() > 3.0 * m0.abs() {
        3.0 * m0
    } else {
        d
    }
}

/// NumPy's `sign`: −1, 0 or 1.
fn sign(v: f64) -> i8 {
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else {
        0
    }
}

/// A tabulated master curve at T_ref: log–log PCHIP of G′(ω) and G″(ω).
#[derive(Debug, Clone, PartialEq)]
pub struct TableCurve {
    storage: Pchip,
    loss: Pchip,
    storage_nodes: Vec<f64>,
    loss_nodes: Vec<f64>,
    extrapolate: bool,
}

impl TableCurve {
    /// The curve through `omega` (rad/s, finite, > 0, strictly increasing or strictly
    /// decreasing, no two within a relative [`FREQUENCY_DUPLICATE_RTOL`]), `storage` and `loss` (Pa, finite, > 0), at least two points. With
    /// `extrapolate`, reduced frequencies outside the table follow the end slopes in log–log
    /// (and are flagged); without, they are refused.
    pub fn new(omega: &[f64], storage: &[f64], loss: &[f64], extrapolate: bool) -> Result<Self> {
        let n = omega.len();
        for (name, v) in [("storage", storage), ("loss", loss)] {
            if v.len() != n {
                return Err(Error::data(name, format!("{} values for {n} frequencies", v.len())));
            }
        }
        for (name, v) in [("frequency", omega), ("storage", storage), ("loss", loss)] {
            if let Some(i) = v.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
                return Err(Error::data(
                    name,
                    format!("value {} at index {i}; must be finite and > 0", v[i]),
                ));
            }
        }
        let reverse = n >= 2 && omega[1] < omega[0];
        let order = |v: &[f64]| -> Vec<f64> {
            let mut out: Vec<f64> = v.to_vec();
            if reverse {
                out.reverse();
            }
            out
        };
        let (w, gp, gpp) = (order(omega), order(storage), order(loss));
        if let Some(i) = w.windows(2).position(|p| p[1] - p[0] <= FREQUENCY_DUPLICATE_RTOL * p[1]) {
            let j = if reverse { n - 2 - i } else { i };
            let what =
                if w[i + 1] >= w[i] { "duplicate (equal to within a relative 1e-9)" } else { "non-monotone" };
            let (a, b) = (omega[j], omega[j + 1]);
            return Err(Error::data(
                "frequency",
                format!("{what} values {a} and {b} at indices {j} and {}; must be strictly monotone", j + 1),
            ));
        }
        let lw: Vec<f64> = w.iter().map(|v| v.log10()).collect();
        let lgp: Vec<f64> = gp.iter().map(|v| v.log10()).collect();
        let lgpp: Vec<f64> = gpp.iter().map(|v| v.log10()).collect();
        Ok(TableCurve {
            storage: Pchip::new("frequency", lw.clone(), "storage", lgp)?,
            loss: Pchip::new("frequency", lw, "loss", lgpp)?,
            storage_nodes: gp,
            loss_nodes: gpp,
            extrapolate,
        })
    }

    /// Whether reduced frequencies outside the table are continued (else refused).
    pub fn extrapolate(&self) -> bool {
        self.extrapolate
    }

    /// The table's range of ω (rad/s).
    pub fn omega_range(&self) -> (f64, f64) {
        let (lo, hi) = self.storage.range();
        (10f64.powf(lo), 10f64.powf(hi))
    }

    /// The log10 ω range of the table.
    pub fn log_omega_range(&self) -> (f64, f64) {
        self.storage.range()
    }

    /// (G′, G″, outside the table) at log10 of the reduced frequency ω a_T. Outside, the end
    /// slopes are continued (whether or not extrapolation was requested: the caller refuses).
    pub fn eval_log(&self, log_omega: f64) -> (f64, f64, bool) {
        let (a, outside) = self.storage.eval_linear_ends(log_omega);
        let (b, _) = self.loss.eval_linear_ends(log_omega);
        if !outside {
            // The nodes themselves, not 10^(log10 G), so that the table is reproduced exactly.
            let x = self.storage.x();
            let k = x.partition_point(|&v| v < log_omega);
            if k < x.len() && x[k] == log_omega {
                return (self.storage_nodes[k], self.loss_nodes[k], false);
            }
        }
        (10f64.powf(a), 10f64.powf(b), outside)
    }
}

#[cfg(test)]
#[path = "tests/table.rs"]
mod tests;
