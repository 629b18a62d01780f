//! The empirical shape: sorted samples, suffix sums and a multipole tree.

use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::tolerances::{GW_TREE_LEAF, GW_TREE_MOMENTS, GW_TREE_SERIES_TOL, GW_TREE_THETA, GW_TREE_THETA_N};

/// An empirical distribution: sorted samples, suffix sums for F_1 and a multipole tree.
#[derive(Debug)]
pub struct Empirical {
    pub(super) z: Vec<f64>,
    /// G_j = Σ_{i ≥ j} (z_i − z_j) ≥ 0.
    pub(super) g: Vec<f64>,
    pub(super) tree: Tree,
    pub(super) mean: f64,
    pub(super) std: f64,
}

impl Empirical {
    pub(super) fn new(samples: &[f64], normalize: bool) -> Result<Self> {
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
pub(super) fn pow(d: f64, n: f64) -> f64 {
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
pub(super) struct Node {
    pub(super) lo: usize,
    pub(super) hi: usize,
    pub(super) c: f64,
    pub(super) h: f64,
}

/// Levels of nodes (level 0: leaves of GW_TREE_LEAF samples; each level pairs the one below),
/// with GW_TREE_MOMENTS normalised moments m_k = Σ ((z − c)/h)^k / count per node.
#[derive(Debug)]
pub(super) struct Tree {
    pub(super) levels: Vec<Vec<Node>>,
    pub(super) moments: Vec<Vec<f64>>,
}

impl Tree {
    pub(super) fn build(z: &[f64]) -> Tree {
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
    pub(super) fn sum(&self, z: &[f64], j: usize, t: f64, orders: &[f64]) -> [f64; 2] {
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
