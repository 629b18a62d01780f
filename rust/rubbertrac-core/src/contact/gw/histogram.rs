//! The histogram shape: a piecewise-constant density over bin edges.

use crate::error::{Error, Result};

/// A piecewise-constant density: probabilities per bin over strictly increasing edges.
#[derive(Debug)]
pub struct Histogram {
    pub(super) edges: Vec<f64>,
    pub(super) prob: Vec<f64>,
    pub(super) mean: f64,
    pub(super) std: f64,
}

impl Histogram {
    pub(super) fn new(edges: &[f64], counts: &[f64], normalize: bool) -> Result<Self> {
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
