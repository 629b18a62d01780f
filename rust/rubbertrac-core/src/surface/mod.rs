//! Statistics of road profiles and scans (docs/model.md §1, Sect. 3 of the paper).
//!
//! A *profile* is heights `z_i` (metres) at uniform spacing `dx` along the sliding direction;
//! NaN marks a dropout. A *scan* is a row-major 2-D array whose rows are profiles; statistics of
//! a scan pool the sums and pair counts of its rows (never average per-row results).

pub mod descriptors;
pub mod distribution;
pub mod fit;
pub mod hdc;
pub mod preprocess;
pub mod psd;
pub mod summits;
pub mod synth;

use crate::error::{check_no_infinity, check_shape, Result};

/// A borrowed row-major stack of profiles: `rows × cols` heights, NaN for dropouts.
#[derive(Debug, Clone, Copy)]
pub struct Profiles<'a> {
    data: &'a [f64],
    rows: usize,
    cols: usize,
}

impl<'a> Profiles<'a> {
    /// Wraps `data` as `rows` profiles of `cols` points, checking the shape and that no value is
    /// infinite (NaN is a dropout and allowed).
    pub fn new(name: &'static str, data: &'a [f64], rows: usize, cols: usize) -> Result<Self> {
        check_shape(name, data.len(), rows, cols)?;
        check_no_infinity(name, data)?;
        Ok(Profiles { data, rows, cols })
    }

    /// One profile.
    pub fn single(name: &'static str, data: &'a [f64]) -> Result<Self> {
        Self::new(name, data, 1, data.len())
    }

    /// Number of profiles.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Points per profile.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Profile `r`.
    pub fn row(&self, r: usize) -> &'a [f64] {
        &self.data[r * self.cols..(r + 1) * self.cols]
    }

    /// All heights, row after row.
    pub fn as_slice(&self) -> &'a [f64] {
        self.data
    }

    /// Iterator over the profiles.
    pub fn iter_rows(&self) -> impl Iterator<Item = &'a [f64]> + 'a {
        self.data.chunks_exact(self.cols)
    }

    /// Number of finite (non-dropout) heights.
    pub fn count_finite(&self) -> usize {
        use rayon::prelude::*;
        self.data.par_chunks(1 << 16).map(|c| c.iter().filter(|v| v.is_finite()).count()).sum()
    }
}

/// Mean of the finite values of `z`, and their number.
pub(crate) fn finite_mean(z: &[f64]) -> (f64, usize) {
    let (mut s, mut n) = (0.0, 0usize);
    for &v in z {
        if v.is_finite() {
            s += v;
            n += 1;
        }
    }
    if n == 0 {
        (f64::NAN, 0)
    } else {
        (s / n as f64, n)
    }
}

/// The smallest 7-smooth integer (2^a 3^b 5^c 7^d) that is ≥ `n`: an FFT length for which
/// rustfft's mixed-radix algorithms are fast (a prime length near 2N costs several times more).
pub fn smooth_length(n: usize) -> usize {
    let n = n.max(1);
    let mut best = n.next_power_of_two();
    let mut p7 = 1usize;
    while p7 < best {
        let mut p5 = p7;
        while p5 < best {
            let mut p3 = p5;
            while p3 < best {
                let mut p2 = p3;
                while p2 < n {
                    p2 *= 2;
                }
                if p2 < best {
                    best = p2;
                }
                p3 *= 3;
            }
            p5 *= 5;
        }
        p7 *= 7;
    }
    best
}

#[cfg(test)]
#[path = "tests/surface.rs"]
mod tests;
