//! Height-difference correlation, Eq. 7 of the paper:
//!
//! ```text
//! C_z(k·dx) = Σ_i (z_{i+k} − z_i)² / N_k
//! ```
//!
//! over the N_k pairs whose two ends are finite (NaN marks a dropout). For a scan the sums and
//! the counts of all rows are pooled before the division.
//!
//! # All lags in O(N log N)
//!
//! With the mask m_i (1 where z_i is finite, else 0), z⁰_i = m_i (z_i − z̄) and q_i = (z⁰_i)²,
//!
//! ```text
//! Σ_i m_i m_{i+k} (z_{i+k} − z_i)² = Σ_i m_i q_{i+k} + Σ_i q_i m_{i+k} − 2 Σ_i z⁰_i z⁰_{i+k}
//! N_k                              = Σ_i m_i m_{i+k}
//! ```
//!
//! are correlations. With zero padding to a length L ≥ N + k_max (chosen 7-smooth, see
//! [`super::smooth_length`]) their spectra are 2 Re(M̄ Q) − 2 |Z|² and |M|², both real and even,
//! so three forward real FFTs and two more for the inverse transforms (a real even spectrum's
//! inverse is its forward transform) give every lag exactly (to rounding). A profile without dropouts needs
//! only Z: the two mask terms are prefix sums of q and N_k = N − k.
//!
//! A single profile with L ≥ [`LONG_FFT_MIN_LEN`] is transformed by the parallel real FFT of
//! `crate::fft` (realfft runs one transform on one core): two FFT-sized buffers (each L reals,
//! about 4× the input for all lags together) and O(√L) twiddles besides the outputs (2×), see
//! `long_row_fft`. Rows of a scan and shorter profiles use realfft, one row per thread, with a
//! reused workspace of three FFT-sized arrays and one plan.

use rayon::prelude::*;
use realfft::num_complex::Complex;
use realfft::RealToComplex;
use std::sync::Arc;

use super::{finite_mean, smooth_length, Profiles};
use crate::error::{Error, Result};
use crate::fft::LongRealFft;
use crate::parallel;
use crate::tolerances::{HDC_DIRECT_WORK_FACTOR, HDC_SPARSE_COUNT_FACTOR, LONG_FFT_MIN_LEN};

/// Elementwise loops over at least this many values run in parallel.
const PAR_LEN: usize = 1 << 15;

/// The lags of an [`Hdc`], in samples.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Lags {
    /// Every lag 1, 2, …, `max_lag` (not materialised: a long profile has millions).
    Consecutive {
        /// The largest lag.
        max_lag: usize,
    },
    /// The listed lags, strictly increasing.
    Listed(Vec<usize>),
}

impl Lags {
    /// The lags as a vector.
    pub fn to_vec(&self) -> Vec<usize> {
        match self {
            Lags::Consecutive { max_lag } => (1..=*max_lag).collect(),
            Lags::Listed(v) => v.clone(),
        }
    }
}

/// Pooled height-difference correlation of a profile or scan.
#[derive(Debug, Clone, PartialEq)]
pub struct Hdc {
    /// Lags in samples (multiply by dx for metres), increasing, all ≥ 1.
    pub lags: Lags,
    /// C_z at each lag, in the squared unit of the heights; NaN where `count` is 0.
    pub cz: Vec<f64>,
    /// Number of pairs N_k with both ends finite.
    pub count: Vec<i64>,
}

impl Hdc {
    /// Turns pooled pair sums (in place) and counts into C_z.
    fn from_sums(lags: Lags, mut sums: Vec<f64>, count: Vec<i64>) -> Result<Self> {
        // In parallel (inside the crate's pool): a long profile has millions of lags.
        let all_zero = parallel::install(|| {
            // Rounding can leave a tiny negative sum at a lag where all differences vanish.
            sums.par_iter_mut()
                .zip(count.par_iter())
                .for_each(|(s, &n)| *s = if n == 0 { f64::NAN } else { s.max(0.0) / n as f64 });
            count.par_iter().all(|&n| n == 0)
        });
        if all_zero {
            return Err(Error::insufficient(
                "z",
                "no pair of finite heights at any requested lag (too many dropouts or too short)",
            ));
        }
        Ok(Hdc { lags, cz: sums, count })
    }
}

/// Pair counts accumulated in f64 (exact integers below 2^53) as integers.
fn to_counts(counts: &[f64]) -> Vec<i64> {
    counts.par_iter().map(|&c| c.round().max(0.0) as i64).collect()
}

fn check_input(z: &Profiles) -> Result<()> {
    if z.cols() < 2 {
        return Err(Error::insufficient(
            "z",
            format!("a profile needs at least 2 points for a height difference, got {}", z.cols()),
        ));
    }
    if z.count_finite() == 0 {
        return Err(Error::data("z", "all heights are NaN (dropouts)"));
    }
    Ok(())
}

/// C_z at every lag 1, 2, …, `max_lag` (in samples) by FFT correlation.
///
/// # Errors
/// `max_lag` outside [1, cols − 1]; a profile shorter than 2 points; all heights NaN; no finite
/// pair at any lag.
pub fn height_difference_correlation(z: Profiles, max_lag: usize) -> Result<Hdc> {
    check_input(&z)?;
    if max_lag == 0 || max_lag >= z.cols() {
        return Err(Error::parameter("max_lag", max_lag, "between 1 and the profile length − 1"));
    }
    let (sums, counts) = parallel::install(|| fft_sums(&z, max_lag));
    Hdc::from_sums(Lags::Consecutive { max_lag }, sums, counts)
}

/// C_z at the given lags (in samples, each in [1, cols − 1], strictly increasing).
///
/// Sums pairs directly when that is cheaper than the FFT path (few lags), else takes the
/// requested lags from the all-lag FFT result; both are exact to rounding.
pub fn height_difference_correlation_at(z: Profiles, lags: &[usize]) -> Result<Hdc> {
    check_input(&z)?;
    if lags.is_empty() {
        return Err(Error::data("lags", "no lags given"));
    }
    if let Some(w) = lags.windows(2).find(|w| w[1] <= w[0]) {
        return Err(Error::data("lags", format!("must be strictly increasing, got {} then {}", w[0], w[1])));
    }
    let (first, last) = (lags[0], lags[lags.len() - 1]);
    if first == 0 || last >= z.cols() {
        let bad = if first == 0 { first } else { last };
        return Err(Error::parameter("lags", bad, "each between 1 and the profile length − 1"));
    }
    let n = z.cols() as f64;
    let l = smooth_length(z.cols() + last) as f64;
    let direct_cost = lags.len() as f64 * n;
    let fft_cost = HDC_DIRECT_WORK_FACTOR * l * l.log2();
    let (sums, counts) = parallel::install(|| {
        if direct_cost <= fft_cost {
            let (s, c) = direct_sums(&z, lags);
            (s, to_counts(&c))
        } else {
            let (s, c) = fft_sums(&z, last);
            (lags.iter().map(|&k| s[k - 1]).collect(), lags.iter().map(|&k| c[k - 1]).collect())
        }
    });
    Hdc::from_sums(Lags::Listed(lags.to_vec()), sums, counts)
}

/// Pair sums and counts at the given lags by direct summation, pooled over rows.
fn direct_sums(z: &Profiles, lags: &[usize]) -> (Vec<f64>, Vec<f64>) {
    lags.par_iter()
        .map(|&k| {
            z.iter_rows()
                .filter(|row| row.len() > k)
                .map(|row| {
                    let (a, b) = (&row[..row.len() - k], &row[k..]);
                    a.par_chunks(PAR_LEN)
                        .zip(b.par_chunks(PAR_LEN))
                        .map(|(a, b)| {
                            let (mut s, mut c) = (0.0, 0.0);
                            for (&x, &y) in a.iter().zip(b) {
                                let d = y - x;
                                if d.is_finite() {
                                    s += d * d;
                                    c += 1.0;
                                }
                            }
                            (s, c)
                        })
                        .reduce(|| (0.0, 0.0), |p, q| (p.0 + q.0, p.1 + q.1))
                })
                .fold((0.0, 0.0), |p, q| (p.0 + q.0, p.1 + q.1))
        })
        .unzip()
}

/// Reusable FFT plans and buffers for rows of one length.
struct Workspace {
    forward: Arc<dyn RealToComplex<f64>>,
    real: Vec<f64>,
    spec_a: Vec<Complex<f64>>,
    spec_b: Vec<Complex<f64>>,
    prefix: Vec<f64>,
}

impl Workspace {
    fn new(l: usize) -> Self {
        let forward = crate::fft::real_forward_plan(l);
        let real = forward.make_input_vec();
        let spec_a = forward.make_output_vec();
        // spec_b is allocated on first use: rows without dropouts never need it.
        Workspace { forward, real, spec_a, spec_b: Vec::new(), prefix: Vec::new() }
    }

    fn len(&self) -> usize {
        self.real.len()
    }
}

/// Fills `buf[..row.len()]` with `f(row value)` and zero-pads the rest, in parallel when long.
fn fill(buf: &mut [f64], row: &[f64], f: impl Fn(f64) -> f64 + Sync) {
    let (head, tail) = buf.split_at_mut(row.len());
    if head.len() >= PAR_LEN {
        head.par_chunks_mut(PAR_LEN).zip(row.par_chunks(PAR_LEN)).for_each(|(h, r)| {
            h.iter_mut().zip(r).for_each(|(h, &v)| *h = f(v));
        });
        tail.par_chunks_mut(PAR_LEN).for_each(|t| t.fill(0.0));
    } else {
        head.iter_mut().zip(row).for_each(|(h, &v)| *h = f(v));
        tail.fill(0.0);
    }
}

/// `a[j] = f(a[j], b[j])` over two spectra, in parallel when long.
fn zip_spectra(
    a: &mut [Complex<f64>],
    b: &mut [Complex<f64>],
    f: impl Fn(&mut Complex<f64>, &mut Complex<f64>) + Sync,
) {
    if a.len() >= PAR_LEN {
        a.par_chunks_mut(PAR_LEN).zip(b.par_chunks_mut(PAR_LEN)).for_each(|(a, b)| {
            a.iter_mut().zip(b.iter_mut()).for_each(|(x, y)| f(x, y));
        });
    } else {
        a.iter_mut().zip(b.iter_mut()).for_each(|(x, y)| f(x, y));
    }
}

// The plan and its buffers come from realfft with matching lengths, so `process` cannot fail; a
// failure would be a bug here.
fn forward(ws: &mut Workspace, into_b: bool) {
    let out = if into_b { &mut ws.spec_b } else { &mut ws.spec_a };
    let r = ws.forward.process(&mut ws.real, out);
    debug_assert!(r.is_ok(), "forward FFT: {r:?}");
}

/// Inverse DFT of a real, even spectrum by a *forward* real FFT.
///
/// For a spectrum R_j that is real and even (R_{L−j} = R_j), the inverse DFT
/// s_k = (1/L) Σ_j R_j e^{+2πijk/L} equals (1/L) Σ_j R_j e^{−2πijk/L}, the forward DFT of the
/// even extension, and is real. Reusing the forward plan saves the inverse plan's twiddle tables
/// (as large as three input arrays for a 10⁷-point profile). `R_j` is read from the real parts of
/// `spec` (j = 0..=L/2), and the result s_k·L lands in the real parts of `spec`.
fn inverse_even(ws: &mut Workspace, from_b: bool) {
    let l = ws.real.len();
    let spec = if from_b { &mut ws.spec_b } else { &mut ws.spec_a };
    let half = spec.len(); // L/2 + 1 (L even) or (L + 1)/2 (L odd)
    let real = &mut ws.real;
    for j in 0..half {
        real[j] = spec[j].re;
    }
    for j in 1..half {
        if l - j >= half {
            real[l - j] = spec[j].re;
        }
    }
    let r = ws.forward.process(real, spec);
    debug_assert!(r.is_ok(), "forward FFT: {r:?}");
}

/// Receives the results of one row: the pair sums at lags 1..=k (`sums`), then the pair counts.
trait RowSink {
    /// `values[k − 1].re · scale` is the pair sum at lag k.
    fn sums(&mut self, values: &[Complex<f64>], scale: f64);
    /// Called after [`RowSink::sums`]: `values[k − 1].re · scale` is the pair count at lag k.
    fn counts(&mut self, values: &[Complex<f64>], scale: f64);
    /// Counts of a row without dropouts: N_k = n − k.
    fn counts_full(&mut self, n: usize);
    /// Exact counts of a row, `counts[k − 1]` at lag k.
    fn counts_exact(&mut self, counts: &[f64]);
}

/// Accumulates the rows of a scan (index = lag − 1).
struct Accumulate {
    sums: Vec<f64>,
    counts: Vec<f64>,
}

impl RowSink for Accumulate {
    fn sums(&mut self, values: &[Complex<f64>], scale: f64) {
        self.sums.iter_mut().zip(values).for_each(|(s, v)| *s += v.re * scale);
    }
    fn counts(&mut self, values: &[Complex<f64>], scale: f64) {
        self.counts.iter_mut().zip(values).for_each(|(c, v)| *c += (v.re * scale).round());
    }
    fn counts_full(&mut self, n: usize) {
        self.counts.iter_mut().enumerate().for_each(|(j, c)| *c += n.saturating_sub(j + 1) as f64);
    }
    fn counts_exact(&mut self, counts: &[f64]) {
        self.counts.iter_mut().zip(counts).for_each(|(c, v)| *c += v);
    }
}

/// Takes the results of a single long profile, allocating each output only when it is needed.
#[derive(Default)]
struct Collect {
    sums: Vec<f64>,
    counts: Vec<f64>,
}

impl RowSink for Collect {
    fn sums(&mut self, values: &[Complex<f64>], scale: f64) {
        self.sums = par_map(values, |v| v * scale);
    }
    fn counts(&mut self, values: &[Complex<f64>], scale: f64) {
        self.counts = par_map(values, |v| (v * scale).round());
    }
    fn counts_full(&mut self, n: usize) {
        self.counts = (1..=self.sums.len()).map(|k| n.saturating_sub(k) as f64).collect();
    }
    fn counts_exact(&mut self, counts: &[f64]) {
        self.counts = counts.to_vec();
    }
}

/// Pair counts N_k (k = 1..=k_top) of a row of `n` samples whose dropouts sit at the sorted
/// indices `drops`, exactly and without an FFT:
///
/// ```text
/// N_k = (n − k) − #{d < n − k} − #{d ≥ k} + #{(d, d′) : d′ − d = k}
/// ```
///
/// (all pairs, minus those starting or ending on a dropout, plus those doing both). Costs
/// O(n + |D|²): cheaper than the mask's inverse FFT when dropouts are few.
fn sparse_counts(n: usize, k_top: usize, drops: &[usize]) -> Vec<f64> {
    let mut before = vec![0u32; n + 1]; // before[j] = #{d < j}
    for &d in drops {
        before[d + 1] += 1;
    }
    for j in 1..=n {
        before[j] += before[j - 1];
    }
    let mut both = vec![0u32; k_top + 1];
    for (a, &d) in drops.iter().enumerate() {
        for &e in &drops[a + 1..] {
            let k = e - d;
            if k > k_top {
                break;
            }
            both[k] += 1;
        }
    }
    let total = drops.len() as i64;
    (1..=k_top)
        .map(|k| {
            let starts = i64::from(before[n - k]);
            let ends = total - i64::from(before[k]);
            ((n - k) as i64 - starts - ends + i64::from(both[k])) as f64
        })
        .collect()
}

/// `f` of the real parts, in parallel.
fn par_map(values: &[Complex<f64>], f: impl Fn(f64) -> f64 + Sync) -> Vec<f64> {
    let mut out = vec![0.0; values.len()];
    out.par_chunks_mut(PAR_LEN).zip(values.par_chunks(PAR_LEN)).for_each(|(o, v)| {
        o.iter_mut().zip(v).for_each(|(o, v)| *o = f(v.re));
    });
    out
}

/// Pair sums and counts of one row at lags 1..=k_max, handed to `sink`. With `release`, the
/// workspace's first spectrum is freed once it is no longer needed (single long profile: this
/// keeps the working memory at three FFT buffers plus the outputs).
fn row_fft(row: &[f64], k_max: usize, ws: &mut Workspace, sink: &mut impl RowSink, release: bool) {
    let (mean, n_finite) = finite_mean(row);
    if n_finite < 2 {
        return;
    }
    let n = row.len();
    let k_top = k_max.min(n - 1);
    let scale = 1.0 / ws.len() as f64;
    let centred = move |v: f64| if v.is_finite() { v - mean } else { 0.0 };

    if n_finite == n {
        // No dropouts: C_k = Σ z_i z_{i+k} by FFT, the mask terms by prefix sums of q = z².
        fill(&mut ws.real, row, centred);
        ws.prefix.clear();
        ws.prefix.reserve(n + 1);
        ws.prefix.push(0.0);
        let mut acc = 0.0;
        for &v in &ws.real[..n] {
            acc += v * v;
            ws.prefix.push(acc);
        }
        forward(ws, false);
        ws.spec_a.iter_mut().for_each(|c| *c = Complex::new(c.norm_sqr(), 0.0));
        inverse_even(ws, false);
        let p = &ws.prefix;
        // s_k = Σ_{i<n−k} q_i + Σ_{i≥k} q_i − 2 C_k, written over the inverse FFT in place.
        for k in 1..=k_top {
            ws.spec_a[k].re = (p[n - k] + (p[n] - p[k])) / scale - 2.0 * ws.spec_a[k].re;
        }
        sink.sums(&ws.spec_a[1..=k_top], scale);
        sink.counts_full(n);
        return;
    }

    // 1. M = FFT(m) into spec_a.
    fill(&mut ws.real, row, |v| if v.is_finite() { 1.0 } else { 0.0 });
    forward(ws, false);
    // 2. Q = FFT(q) into spec_b; keep (2 Re(M̄ Q), |M|²) in spec_b.
    fill(&mut ws.real, row, move |v| {
        let c = centred(v);
        c * c
    });
    if ws.spec_b.is_empty() {
        ws.spec_b = ws.forward.make_output_vec();
    }
    forward(ws, true);
    let (mut a, mut b) = (std::mem::take(&mut ws.spec_a), std::mem::take(&mut ws.spec_b));
    zip_spectra(&mut a, &mut b, |m, q| {
        *q = Complex::new(2.0 * (m.conj() * *q).re, m.norm_sqr());
    });
    // 3. Z = FFT(z⁰) into spec_a; spec_a ← Ŝ = 2 Re(M̄ Q) − 2|Z|², spec_b ← N̂ = |M|².
    ws.spec_a = a;
    fill(&mut ws.real, row, centred);
    forward(ws, false);
    let mut a = std::mem::take(&mut ws.spec_a);
    zip_spectra(&mut a, &mut b, |zc, sn| {
        *zc = Complex::new(sn.re - 2.0 * zc.norm_sqr(), 0.0);
        *sn = Complex::new(sn.im, 0.0);
    });
    ws.spec_a = a;
    ws.spec_b = b;
    // 4. Inverse transforms (of real, even spectra); few dropouts are counted exactly instead.
    inverse_even(ws, false);
    sink.sums(&ws.spec_a[1..=k_top], scale);
    if release {
        ws.spec_a = Vec::new();
    }
    let n_drops = (n - n_finite) as f64;
    let l = ws.len() as f64;
    if n_drops * n_drops <= HDC_SPARSE_COUNT_FACTOR * l * l.log2() {
        let drops: Vec<usize> =
            row.iter().enumerate().filter(|(_, v)| !v.is_finite()).map(|(i, _)| i).collect();
        sink.counts_exact(&sparse_counts(n, k_top, &drops));
    } else {
        inverse_even(ws, true);
        sink.counts(&ws.spec_b[1..=k_top], scale);
    }
}

/// Pair sums and counts of one long profile at lags 1..=k_max by the parallel real FFT of
/// [`crate::fft`], with two FFT-sized buffers A and B (each L reals, as n = L/2 complex values)
/// besides the outputs:
///
/// ```text
/// A ← M = FFT(m);  B ← Q = FFT(q), then B ← (2 Re(M̄ Q), |M|²)
/// A ← Z = FFT(z⁰), then A ← (Ŝ, N̂) = (B.re − 2|Z|², B.im)
/// B ← even(Ŝ);  B ← FFT(B) = L·s_k → sums;   B ← even(N̂);  free A;  B ← FFT(B) = L·N_k → counts
/// ```
///
/// The inputs are packed by the transforms themselves and the pointwise products run inside the
/// last pass of the transform ([`LongRealFft::process_real_then`]). Bins 0 and n (real, sharing
/// position 0) are carried as scalars. Without dropouts only Z is transformed and the mask terms
/// are prefix sums, as in [`row_fft`].
fn long_row_fft(row: &[f64], k_max: usize, plan: &LongRealFft) -> (Vec<f64>, Vec<i64>) {
    let n = row.len();
    let k_top = k_max.min(n.saturating_sub(1));
    // Partial sums of fixed chunks, added in order: the same mean whatever the thread count.
    let parts: Vec<(f64, usize)> = row
        .par_chunks(PAR_LEN)
        .map(|c| c.iter().filter(|v| v.is_finite()).fold((0.0, 0usize), |(s, m), &v| (s + v, m + 1)))
        .collect();
    let (sum, n_finite) = parts.iter().fold((0.0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
    if n_finite < 2 {
        return (vec![0.0; k_max], vec![0; k_max]);
    }
    let mean = sum / n_finite as f64;
    let scale = 1.0 / plan.len() as f64;
    let centred = move |v: f64| if v.is_finite() { v - mean } else { 0.0 };
    // The buffers have the plan's length and the row fits (L ≥ n + k_max), so the transforms
    // cannot fail; a failure would be a bug here.
    let ok = |r: Result<()>| debug_assert!(r.is_ok(), "parallel FFT: {r:?}");
    let mut sums = vec![0.0; k_max];
    let mut counts = vec![0i64; k_max];
    // L·N_k is an integer to rounding (|error| ≪ ½) and ≥ 0: adding ½ and truncating rounds it
    // (a cast, where `f64::round` is a libm call without SSE4.1).
    let count = move |c: Complex<f64>| (c.re * scale + 0.5).max(0.0) as i64;

    let mut a = plan.make_buffer();
    if n_finite == n {
        ok(plan.process_real(row, centred, &mut a));
        let (z0, zn) = (a[0].re, a[0].im);
        par_each(&mut a, |c| *c = Complex::new(c.norm_sqr(), 0.0));
        a[0] = Complex::new(z0 * z0, 0.0);
        let mut b = plan.make_buffer();
        ok(plan.even_extension(&a, |c| c.re, zn * zn, &mut b));
        drop(a);
        ok(plan.process(&mut b));
        ok(plan.extract(&b, 1, &mut sums[..k_top], |c| c.re * scale));
        drop(b);
        // s_k = Σ_{i<n−k} q_i + Σ_{i≥k} q_i − 2 C_k with the prefix sums p of q = (z⁰)².
        let mut p = Vec::with_capacity(n + 1);
        p.push(0.0);
        let mut acc = 0.0;
        for &v in row {
            let c = centred(v);
            acc += c * c;
            p.push(acc);
        }
        let p = &p;
        sums[..k_top].par_chunks_mut(PAR_LEN).enumerate().for_each(|(c, s)| {
            for (j, s) in s.iter_mut().enumerate() {
                let k = c * PAR_LEN + j + 1;
                *s = p[n - k] + (p[n] - p[k]) - 2.0 * *s;
            }
        });
        counts[..k_top].par_iter_mut().enumerate().for_each(|(j, c)| *c = (n - j - 1) as i64);
        return (sums, counts);
    }

    // A ← M = FFT(m); B ← Q = FFT(q), then B ← (2 Re(M̄ Q), |M|²).
    ok(plan.process_real(row, |v| if v.is_finite() { 1.0 } else { 0.0 }, &mut a));
    let mut b = plan.make_buffer();
    let q = move |v: f64| {
        let c = centred(v);
        c * c
    };
    ok(plan.process_real_then(row, q, &mut b, &mut a, |q, m| {
        *q = Complex::new(2.0 * (m.conj() * *q).re, m.norm_sqr());
    }));
    let (m0, mn, q0, qn) = (a[0].re, a[0].im, b[0].re, b[0].im);
    b[0] = Complex::new(2.0 * m0 * q0, m0 * m0);
    let (p_n, n_n) = (2.0 * mn * qn, mn * mn);
    // A ← Z = FFT(z⁰), then A ← (Ŝ, N̂) = (2 Re(M̄ Q) − 2|Z|², |M|²).
    ok(plan.process_real_then(row, centred, &mut a, &mut b, |zc, pn| {
        *zc = Complex::new(pn.re - 2.0 * zc.norm_sqr(), pn.im);
    }));
    let (z0, zn) = (a[0].re, a[0].im);
    a[0] = Complex::new(b[0].re - 2.0 * z0 * z0, b[0].im);
    let s_n = p_n - 2.0 * zn * zn;
    // Inverse transforms of the real, even spectra by forward transforms of their even extensions.
    ok(plan.even_extension(&a, |c| c.re, s_n, &mut b));
    ok(plan.process(&mut b));
    ok(plan.extract(&b, 1, &mut sums[..k_top], |c| c.re * scale));
    ok(plan.even_extension(&a, |c| c.im, n_n, &mut b));
    drop(a);
    ok(plan.process(&mut b));
    ok(plan.extract(&b, 1, &mut counts[..k_top], count));
    (sums, counts)
}

/// `f` on every value, in parallel.
fn par_each(a: &mut [Complex<f64>], f: impl Fn(&mut Complex<f64>) + Sync) {
    a.par_chunks_mut(PAR_LEN).for_each(|a| a.iter_mut().for_each(&f));
}

/// Pooled pair sums and counts at lags 1..=k_max (index = lag − 1) by FFT.
fn fft_sums(z: &Profiles, k_max: usize) -> (Vec<f64>, Vec<i64>) {
    fft_sums_with(z, k_max, LONG_FFT_MIN_LEN)
}

/// [`fft_sums`] with the FFT length from which a single profile takes the parallel transform.
fn fft_sums_with(z: &Profiles, k_max: usize, long_min_len: usize) -> (Vec<f64>, Vec<i64>) {
    let l = smooth_length(z.cols() + k_max);
    if z.rows() == 1 {
        // The parallel transform needs an even length: the smallest even 7-smooth one.
        let l_even = if l % 2 == 0 { l } else { 2 * smooth_length((z.cols() + k_max).div_ceil(2)) };
        if l_even >= long_min_len {
            if let Ok(plan) = LongRealFft::new(l_even) {
                return long_row_fft(z.row(0), k_max, &plan);
            }
        }
        let mut ws = Workspace::new(l);
        let mut sink = Collect::default();
        row_fft(z.row(0), k_max, &mut ws, &mut sink, true);
        drop(ws);
        if sink.sums.is_empty() {
            return (vec![0.0; k_max], vec![0; k_max]);
        }
        let counts = to_counts(&sink.counts);
        return (sink.sums, counts);
    }
    let rows: Vec<&[f64]> = z.iter_rows().collect();
    let empty = || Accumulate { sums: vec![0.0; k_max], counts: vec![0.0; k_max] };
    let acc = rows
        .par_iter()
        .fold(
            || (Workspace::new(l), empty()),
            |(mut ws, mut acc), row| {
                row_fft(row, k_max, &mut ws, &mut acc, false);
                (ws, acc)
            },
        )
        .map(|(_, acc)| acc)
        .reduce(empty, |mut a, b| {
            a.sums.iter_mut().zip(&b.sums).for_each(|(x, y)| *x += y);
            a.counts.iter_mut().zip(&b.counts).for_each(|(x, y)| *x += y);
            a
        });
    let counts = to_counts(&acc.counts);
    (acc.sums, counts)
}

#[cfg(test)]
#[path = "tests/hdc.rs"]
mod tests;
