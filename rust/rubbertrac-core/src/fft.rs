//! A parallel, in-place real FFT for one long sequence.
//!
//! # Why a hand-written transform
//!
//! A profile of 10⁷ points is *one* FFT of length L ≈ 2·10⁷ (zero padded for a linear
//! correlation). realfft and rustfft run each transform on one core, so a single long profile
//! cannot use the crate's thread pool, and their plans keep O(L) twiddle tables (about three times
//! the input for L = 2·10⁷). This module splits the transform into many *small* rustfft
//! transforms (length ≈ √n), runs those on the rayon pool of the caller (see
//! [`crate::parallel::install`]), and keeps every table at O(√L) entries. Short sequences (the
//! rows of a 2-D scan) are better served by realfft itself, one row per thread; see
//! [`crate::tolerances::LONG_FFT_MIN_LEN`].
//!
//! # Algorithm
//!
//! The real sequence x of even length L = 2n is packed as n complex values
//! y_j = x_{2j} + i x_{2j+1}, in place, and transformed by a complex DFT of length n = n1·n2
//! with the four-step method *without* transposes. With y viewed as the n1 × n2 row-major matrix
//! `A[j1][j2] = y[n2 j1 + j2]` and ω_m = e^{−2πi/m}:
//!
//! ```text
//! Y[k1 + n1 k2] = Σ_{j2} ω_{n2}^{j2 k2} · ω_n^{j2 k1} · Σ_{j1} ω_{n1}^{j1 k1} A[j1][j2]
//! ```
//!
//! 1. DFTs of length n1 down the columns, in blocks of [`crate::tolerances::FFT_COLUMN_BLOCK`]
//!    adjacent columns gathered into a contiguous per-thread buffer, multiplied by the twiddles
//!    ω_n^{j2 k1} and scattered back (the only `unsafe` of the module: threads write disjoint
//!    columns of the same rows);
//! 2. DFTs of length n2 along the (contiguous) rows, rows r and n1 − r in one task, followed at
//!    once by step 3 on that pair of rows while they are in cache.
//!
//! The spectrum is then in a *permuted* layout: bin k = k1 + n1 k2 sits at position
//! k1 n2 + k2 ([`LongRealFft::position`]). Step 3, the real-FFT post-processing, runs in that
//! layout:
//!
//! ```text
//! X[k] = ½ (Y[k] + conj Y[n−k]) − ½ i ω_L^k (Y[k] − conj Y[n−k]),   1 ≤ k ≤ n − 1,
//! X[0] = Re Y[0] + Im Y[0],   X[n] = Re Y[0] − Im Y[0],
//! ```
//!
//! with the pair (k, n − k) updated together (bin n − k of row k1 ≠ 0 lies in row n1 − k1,
//! column n2 − 1 − k2, so the partner of a row is another row read backwards). `X[0]` and `X[n]`
//! are real; **`X[n]` is stored in the imaginary part of position 0** (as in FFTW's
//! "halfcomplex" packing). Bins n+1 … L−1 follow from `X[L−k] = conj X[k]`.
//!
//! The factors are both within 4× of √n, with the row length n2 having as few factors 2 as
//! possible (10⁷ = 3200 × 3125): a row stride that is a multiple of a large power of two maps a
//! column block onto a few cache sets. The transform is memory bound (a 10⁷-point transform
//! moves 160 MB per pass), so the passes are fused where possible:
//! [`LongRealFft::process_real`] packs the real input inside step 1 (no separate fill), and
//! [`LongRealFft::process_real_then`] applies a pointwise product with a second spectrum inside
//! step 3.
//!
//! Every twiddle ω_L^m (0 ≤ m < L) is the product of two entries of tables of about √L roots,
//! each computed directly from sin/cos after an exact reduction to |angle| ≤ π/4, so twiddles are
//! accurate to about one ulp without long recurrences. Measured error against realfft: a
//! norm-wise relative difference of 1e-16 … 5e-16 for L from 2 to 2·10⁷ (see the tests).
//!
//! The helpers [`LongRealFft::fill`], [`LongRealFft::even_extension`] and
//! [`LongRealFft::extract`] move data between natural order and the permuted layout in parallel
//! tiles of [`crate::tolerances::FFT_TILE`]² values (a blocked transpose), never one strided access
//! per element.

use std::sync::Arc;

use rayon::prelude::*;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

use crate::error::{Error, Result};
use crate::tolerances::{FFT_COLUMN_BLOCK, FFT_TILE, PLAN_CACHE_SIZE};

type C64 = Complex<f64>;

/// Natural-order values handled by one parallel task of the elementwise helpers (at least).
const MIN_CHUNK: usize = 1 << 13;

/// ω_L^m = e^{−2πi m/L} for 0 ≤ m < L, as `hi[m >> shift] · lo[m & mask]` from two tables of
/// about √L entries.
#[derive(Debug, Clone)]
struct Roots {
    shift: u32,
    mask: usize,
    lo: Vec<C64>,
    hi: Vec<C64>,
}

impl Roots {
    fn new(l: usize) -> Self {
        let bits = usize::BITS - l.leading_zeros();
        let shift = bits.div_ceil(2);
        let lo = (0..1usize << shift).map(|m| root(m, l)).collect();
        let hi = (0..=(l >> shift)).map(|a| root(a << shift, l)).collect();
        Roots { shift, mask: (1 << shift) - 1, lo, hi }
    }

    #[inline]
    fn get(&self, m: usize) -> C64 {
        self.hi[m >> self.shift] * self.lo[m & self.mask]
    }
}

/// e^{−2πi m/l}, accurate to about one ulp: with 4m = j·l + r exactly (j = round(4m/l)), the
/// angle is (π/2)(j + r/l), the rotation by −jπ/2 is exact and |(π/2) r/l| ≤ π/4.
fn root(m: usize, l: usize) -> C64 {
    let m = m % l;
    let four_m = 4 * m as u128;
    let l128 = l as u128;
    let j = (2 * four_m + l128) / (2 * l128); // round(4m / l), 0..=4
    let r = four_m as f64 - (j * l128) as f64; // exact: |r| ≤ l/2 < 2^53
    let phi = std::f64::consts::FRAC_PI_2 * (r / l as f64);
    let (s, c) = phi.sin_cos();
    match j % 4 {
        0 => C64::new(c, -s),
        1 => C64::new(-s, -c),
        2 => C64::new(-c, s),
        _ => C64::new(s, c),
    }
}

/// A raw pointer to a buffer whose disjoint parts are written by several threads of the column
/// pass (each thread owns a set of whole columns; see `LongRealFft::column_pass`).
#[derive(Clone, Copy)]
struct Shared {
    ptr: *mut C64,
    len: usize,
}

// SAFETY: `Shared` is only handed to the threads of one column pass, each of which touches only
// the elements of its own columns (disjoint index sets); the buffer outlives the pass because
// the pass borrows it mutably for its whole duration.
unsafe impl Sync for Shared {}
// SAFETY: as above.
unsafe impl Send for Shared {}

impl Shared {
    fn ptr(&self) -> *mut C64 {
        self.ptr
    }
}

/// Plan of a parallel forward real FFT of even length L = 2n, in place on n packed complex values.
///
/// The output is in the permuted layout described in the [module documentation](self): bin
/// k (1 ≤ k ≤ n − 1) at [`position(k)`](Self::position), X[0] in the real and X[n] in the
/// imaginary part of position 0. Memory of the plan: O(√L).
#[derive(Clone)]
pub struct LongRealFft {
    n: usize,
    n1: usize,
    n2: usize,
    columns: Arc<dyn Fft<f64>>,
    rows: Arc<dyn Fft<f64>>,
    roots: Roots,
}

impl std::fmt::Debug for LongRealFft {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LongRealFft")
            .field("len", &(2 * self.n))
            .field("n1", &self.n1)
            .field("n2", &self.n2)
            .finish()
    }
}

impl LongRealFft {
    /// A plan for real sequences of length `len` (even, ≥ 2).
    ///
    /// Fast when n = len/2 has two divisors near √n (a 7-smooth n, see
    /// [`crate::surface::smooth_length`]); correct for every even length.
    ///
    /// # Errors
    /// `len` odd or below 2.
    pub fn new(len: usize) -> Result<Self> {
        if len < 2 || len % 2 != 0 {
            return Err(Error::parameter("len", len, "even and at least 2"));
        }
        let n = len / 2;
        let (n1, n2) = split(n);
        let mut planner = FftPlanner::<f64>::new();
        let columns = planner.plan_fft_forward(n1);
        let rows = planner.plan_fft_forward(n2);
        Ok(LongRealFft { n, n1, n2, columns, rows, roots: Roots::new(len) })
    }

    /// The real length L.
    pub fn len(&self) -> usize {
        2 * self.n
    }

    /// The number n = L/2 of packed complex values (and the length of every buffer).
    #[cfg(test)]
    pub fn complex_len(&self) -> usize {
        self.n
    }

    /// The factors (n1, n2) of n = n1·n2: the rows and columns of the matrix view (see the module
    /// documentation), n1 ≤ n2.
    #[cfg(test)]
    pub fn factors(&self) -> (usize, usize) {
        (self.n1, self.n2)
    }

    /// Where bin k (0 ≤ k < n) lies in the transformed buffer: k1 n2 + k2 for k = k1 + n1 k2.
    /// Bin 0 is at 0, and shares it with bin n (see [`LongRealFft::process`]).
    #[inline]
    #[cfg(test)]
    pub fn position(&self, k: usize) -> usize {
        (k % self.n1) * self.n2 + k / self.n1
    }

    /// A zeroed buffer of n complex values, written (and so paged in) in parallel.
    pub fn make_buffer(&self) -> Vec<C64> {
        (0..self.n).into_par_iter().with_min_len(MIN_CHUNK).map(|_| C64::default()).collect()
    }

    /// Bin k (0 ≤ k ≤ n) of a transformed buffer, in natural numbering; bins 0 and n are real.
    #[cfg(test)]
    pub fn bin(&self, buf: &[C64], k: usize) -> C64 {
        if k == 0 {
            C64::new(buf[0].re, 0.0)
        } else if k == self.n {
            C64::new(buf[0].im, 0.0)
        } else {
            buf[self.position(k)]
        }
    }

    fn check(&self, name: &'static str, len: usize) -> Result<()> {
        if len != self.n {
            return Err(Error::data(
                name,
                format!("buffer of {len} values for a plan of {} packed values", self.n),
            ));
        }
        Ok(())
    }

    /// Packs `f(x_i)` (natural order) into `buf`, zero padded: buf[j] = f(x_{2j}) + i f(x_{2j+1}).
    ///
    /// # Errors
    /// `buf` not of length n, or `x` longer than L.
    #[cfg(test)]
    pub fn fill(&self, buf: &mut [C64], x: &[f64], f: impl Fn(f64) -> f64 + Sync) -> Result<()> {
        self.check_real(buf, x)?;
        buf.par_chunks_mut(MIN_CHUNK).enumerate().for_each(|(c, chunk)| pack(chunk, x, c * MIN_CHUNK, &f));
        Ok(())
    }

    /// Forward real FFT in place (see the type's documentation for the output layout).
    ///
    /// # Errors
    /// `buf` not of length n.
    pub fn process(&self, buf: &mut [C64]) -> Result<()> {
        self.check("buf", buf.len())?;
        self.column_pass(buf, None::<(&[f64], &fn(f64) -> f64)>);
        self.rows_and_post_process(buf, None::<(&mut [C64], &fn(&mut C64, &mut C64))>);
        Ok(())
    }

    /// The forward real FFT of f(x) (natural order, zero padded to L) into `buf`, as
    /// [`fill`](Self::fill) then [`process`](Self::process) but without the separate pass over
    /// `buf`: the first step of the transform reads `x` directly.
    ///
    /// # Errors
    /// `buf` not of length n, or `x` longer than L.
    pub fn process_real(&self, x: &[f64], f: impl Fn(f64) -> f64 + Sync, buf: &mut [C64]) -> Result<()> {
        self.check_real(buf, x)?;
        self.column_pass(buf, Some((x, &f)));
        self.rows_and_post_process(buf, None::<(&mut [C64], &fn(&mut C64, &mut C64))>);
        Ok(())
    }

    /// [`process_real`](Self::process_real), then `then(&mut buf[p], &mut other[p])` at every
    /// position p ≥ 1 (every bin but 0 and n, which share position 0 and are left to the caller),
    /// while each row of the spectrum is still in cache.
    ///
    /// # Errors
    /// `buf` or `other` not of length n, or `x` longer than L.
    pub fn process_real_then(
        &self,
        x: &[f64],
        f: impl Fn(f64) -> f64 + Sync,
        buf: &mut [C64],
        other: &mut [C64],
        then: impl Fn(&mut C64, &mut C64) + Sync,
    ) -> Result<()> {
        self.check_real(buf, x)?;
        self.check("other", other.len())?;
        self.column_pass(buf, Some((x, &f)));
        self.rows_and_post_process(buf, Some((other, &then)));
        Ok(())
    }

    fn check_real(&self, buf: &[C64], x: &[f64]) -> Result<()> {
        self.check("buf", buf.len())?;
        if x.len() > self.len() {
            return Err(Error::data(
                "x",
                format!("{} values for a transform of length {}", x.len(), self.len()),
            ));
        }
        Ok(())
    }

    /// Step 1: DFTs of length n1 down the columns, times ω_n^{j2 k1}. The input is `buf`, or the
    /// packed f(x) when `real` is given.
    fn column_pass<S: Fn(f64) -> f64 + Sync>(&self, buf: &mut [C64], real: Option<(&[f64], &S)>) {
        let (n1, n2) = (self.n1, self.n2);
        if n1 == 1 {
            // A DFT of length 1 and twiddles ω_n^0 = 1: only the input remains to be packed.
            if let Some((x, f)) = real {
                buf.par_chunks_mut(MIN_CHUNK)
                    .enumerate()
                    .for_each(|(c, chunk)| pack(chunk, x, c * MIN_CHUNK, f));
            }
            return;
        }
        let block = FFT_COLUMN_BLOCK.min(n2);
        let n_blocks = n2.div_ceil(block);
        let tasks = (4 * rayon::current_num_threads()).clamp(1, n_blocks);
        let scratch_len = self.columns.get_inplace_scratch_len();
        let shared = Shared { ptr: buf.as_mut_ptr(), len: buf.len() };
        let roots = &self.roots;
        (0..tasks).into_par_iter().for_each(|t| {
            let mut work = vec![C64::default(); block * n1];
            let mut seg_in = vec![C64::default(); block];
            let mut scratch = vec![C64::default(); scratch_len];
            for b in (t * n_blocks / tasks)..((t + 1) * n_blocks / tasks) {
                let c0 = b * block;
                let w = block.min(n2 - c0);
                let work = &mut work[..w * n1];
                for j1 in 0..n1 {
                    let start = j1 * n2 + c0;
                    let seg: &[C64] = match real {
                        Some((x, f)) => {
                            pack(&mut seg_in[..w], x, start, f);
                            &seg_in[..w]
                        }
                        None => {
                            debug_assert!(start + w <= shared.len);
                            // SAFETY: columns c0..c0+w belong to this task alone (the blocks are
                            // split among the tasks without overlap), start + w ≤ n1·n2 =
                            // buf.len(), and no other reference to these elements exists while
                            // this one lives.
                            unsafe { std::slice::from_raw_parts(shared.ptr().add(start), w) }
                        }
                    };
                    for (c, &v) in seg.iter().enumerate() {
                        work[c * n1 + j1] = v;
                    }
                }
                self.columns.process_with_scratch(work, &mut scratch);
                for k1 in 0..n1 {
                    let start = k1 * n2 + c0;
                    debug_assert!(start + w <= shared.len);
                    // SAFETY: as for the gather above: these w elements of row k1 lie in this
                    // task's columns and are referenced nowhere else during this write.
                    let seg = unsafe { std::slice::from_raw_parts_mut(shared.ptr().add(start), w) };
                    for (c, out) in seg.iter_mut().enumerate() {
                        // ω_n^{j2 k1} = ω_L^{2 j2 k1}, and j2 k1 < n1 n2 = n.
                        *out = work[c * n1 + k1] * roots.get(2 * (c0 + c) * k1);
                    }
                }
            }
        });
    }

    /// Steps 2 and 3: DFTs of length n2 along the rows, then the real-FFT post-processing,
    /// the rows r and n1 − r together (while both are in cache), then `then` on each value and
    /// the value of `other` at the same position (except position 0).
    fn rows_and_post_process<G: Fn(&mut C64, &mut C64) + Sync>(
        &self,
        buf: &mut [C64],
        then: Option<(&mut [C64], &G)>,
    ) {
        let (n1, n2) = (self.n1, self.n2);
        let scratch_len = self.rows.get_inplace_scratch_len();
        let row_fft = |row: &mut [C64], scratch: &mut Vec<C64>| {
            if n2 > 1 {
                self.rows.process_with_scratch(row, scratch);
            }
        };
        // Rows r and n1 − r (1 ≤ r ≤ p), with row n1/2 alone when n1 is even.
        let p = n1.saturating_sub(1) / 2;
        let split = |s| split_rows(s, n1, n2);
        let (row0, top, middle, bottom) = split(buf);
        // The rows of `other` matching row 0, row n1/2 and each pair (r, n1 − r).
        type Rows<'a> = Option<(&'a mut [C64], &'a mut [C64])>;
        let (other_single, other_pairs, then): (Rows<'_>, Vec<Rows<'_>>, Option<&G>) = match then {
            Some((other, g)) => {
                let (o0, otop, omid, obot) = split(other);
                let pairs = otop.chunks_mut(n2).zip(obot.chunks_mut(n2).rev()).map(Some).collect();
                (Some((o0, omid)), pairs, Some(g))
            }
            None => (None, (0..p).map(|_| None).collect(), None),
        };
        let apply = |a: &mut [C64], b: &mut [C64]| {
            if let Some(g) = then {
                a.iter_mut().zip(b.iter_mut()).for_each(|(x, y)| g(x, y));
            }
        };
        rayon::join(
            || {
                let mut scratch = vec![C64::default(); scratch_len];
                row_fft(row0, &mut scratch);
                self.post_process_row0(row0);
                if !middle.is_empty() {
                    row_fft(middle, &mut scratch);
                    self.post_process_middle(middle);
                }
                if let Some((o0, omid)) = other_single {
                    apply(&mut row0[1..], &mut o0[1..]);
                    apply(middle, omid);
                }
            },
            || {
                top.par_chunks_mut(n2)
                    .zip(bottom.par_chunks_mut(n2).rev())
                    .zip(other_pairs.into_par_iter())
                    .enumerate()
                    .for_each_init(
                        || vec![C64::default(); scratch_len],
                        |scratch, (i, ((ra, rb), other))| {
                            row_fft(ra, scratch);
                            row_fft(rb, scratch);
                            let r = i + 1;
                            for (k2, (a, b)) in ra.iter_mut().zip(rb.iter_mut().rev()).enumerate() {
                                self.pair(r + n1 * k2, a, b);
                            }
                            if let Some((oa, ob)) = other {
                                apply(ra, oa);
                                apply(rb, ob);
                            }
                        },
                    );
            },
        );
    }

    /// The real-FFT post-processing of the pair of bins k (in `a`) and n − k (in `b`), k ≠ n/2:
    /// X[k] = E − F and X[n−k] = conj(E + F) with E = ½(Y[k] + conj Y[n−k]),
    /// D = ½(Y[k] − conj Y[n−k]) and F = i ω_L^k D (because ω_L^{n−k} = −conj ω_L^k).
    /// Bin n/2 pairs with itself: E = Re Y, D = i Im Y, ω_L^{n/2} = −i, so X = conj Y.
    #[inline]
    fn pair(&self, k: usize, a: &mut C64, b: &mut C64) {
        let (yk, ym) = (*a, b.conj());
        let e = (yk + ym) * 0.5;
        let wd = self.roots.get(k) * ((yk - ym) * 0.5);
        let f = C64::new(-wd.im, wd.re);
        *a = e - f;
        *b = (e + f).conj();
    }

    /// Post-processing of row 0 (bins n1·k2; the partner of k2 is n2 − k2), packing X[0] and
    /// X[n] into position 0.
    fn post_process_row0(&self, row0: &mut [C64]) {
        let (n1, n2) = (self.n1, self.n2);
        let y0 = row0[0];
        row0[0] = C64::new(y0.re + y0.im, y0.re - y0.im);
        for k2 in 1..=n2 / 2 {
            let m = n2 - k2;
            if k2 < m {
                let (lo, hi) = row0.split_at_mut(m);
                self.pair(n1 * k2, &mut lo[k2], &mut hi[0]);
            } else {
                row0[k2] = row0[k2].conj();
            }
        }
    }

    /// Post-processing of row n1/2 (n1 even), its own partner: k2 ↔ n2 − 1 − k2.
    fn post_process_middle(&self, middle: &mut [C64]) {
        let (n1, n2) = (self.n1, self.n2);
        let r = n1 / 2;
        for k2 in 0..n2.div_ceil(2) {
            let m = n2 - 1 - k2;
            if k2 < m {
                let (lo, hi) = middle.split_at_mut(m);
                self.pair(r + n1 * k2, &mut lo[k2], &mut hi[0]);
            } else {
                middle[k2] = middle[k2].conj();
            }
        }
    }

    /// Calls `f(k, buf[position(k)])` for every bin k in `lo..hi` (1 ≤ … or 0 ≤ lo, hi ≤ n), tile
    /// by tile: within a tile of T rows × T columns, k runs contiguously down each column.
    fn visit(&self, buf: &[C64], lo: usize, hi: usize, mut f: impl FnMut(usize, C64)) {
        if lo >= hi {
            return;
        }
        let (n1, n2) = (self.n1, self.n2);
        let (c_first, c_end) = (lo / n1, (hi - 1) / n1 + 1);
        let tile = FFT_TILE;
        let mut c0 = c_first;
        while c0 < c_end {
            let c1 = (c0 + tile).min(c_end);
            let mut r0 = 0;
            while r0 < n1 {
                let r1 = (r0 + tile).min(n1);
                for k2 in c0..c1 {
                    let base = n1 * k2;
                    let a = r0.max(lo.saturating_sub(base));
                    let b = r1.min(hi - base);
                    for k1 in a..b {
                        f(base + k1, buf[k1 * n2 + k2]);
                    }
                }
                r0 = r1;
            }
            c0 = c1;
        }
    }

    /// `out[i] = pick(bin first + i)` in natural order, from a buffer in the permuted layout.
    ///
    /// # Errors
    /// `buf` not of length n; the bins not within 1 ..= n − 1.
    pub fn extract<T: Send>(
        &self,
        buf: &[C64],
        first: usize,
        out: &mut [T],
        pick: impl Fn(C64) -> T + Sync,
    ) -> Result<()> {
        self.check("buf", buf.len())?;
        if first == 0 || first + out.len() > self.n {
            return Err(Error::parameter("first", first, "≥ 1 with first + out.len() ≤ n"));
        }
        let chunk = (self.n1 * FFT_TILE).max(MIN_CHUNK);
        out.par_chunks_mut(chunk).enumerate().for_each(|(c, o)| {
            let lo = first + c * chunk;
            self.visit(buf, lo, lo + o.len(), |k, v| o[k - lo] = pick(v));
        });
        Ok(())
    }

    /// Writes into `out` (natural order, packed) the even extension e of a real spectrum R of
    /// length L given in the permuted layout: e_i = R_i for 0 ≤ i ≤ n and e_{L−i} = R_i for
    /// 1 ≤ i < n, where R_k = `pick(spectrum[position(k)])` for k < n (R_0 from position 0) and
    /// R_n = `last`.
    ///
    /// The forward real FFT of e is then L times the inverse DFT of R (both real and even).
    ///
    /// # Errors
    /// `spectrum` or `out` not of length n.
    pub fn even_extension(
        &self,
        spectrum: &[C64],
        pick: impl Fn(C64) -> f64 + Sync,
        last: f64,
        out: &mut [C64],
    ) -> Result<()> {
        self.check("spectrum", spectrum.len())?;
        self.check("out", out.len())?;
        let (n, l) = (self.n, self.len());
        let chunk = (self.n1 * FFT_TILE).div_ceil(2).max(MIN_CHUNK);
        let set = |o: &mut [C64], i: usize, v: f64| {
            let c = &mut o[i >> 1];
            if i & 1 == 0 {
                c.re = v;
            } else {
                c.im = v;
            }
        };
        out.par_chunks_mut(chunk).enumerate().for_each(|(c, o)| {
            // This chunk holds e_i for a ≤ i < b.
            let a = 2 * c * chunk;
            let b = a + 2 * o.len();
            self.visit(spectrum, a, b.min(n), |k, v| set(o, k - a, pick(v)));
            if (a..b).contains(&n) {
                set(o, n - a, last);
            }
            // e_i = R_{L−i} for n < i < L: k = L − i runs over (L − b, L − max(a, n + 1)].
            let i0 = a.max(n + 1);
            if i0 < b {
                self.visit(spectrum, l - b + 1, l - i0 + 1, |k, v| set(o, l - k - a, pick(v)));
            }
        });
        Ok(())
    }
}

/// The rows of an n1 × n2 matrix as (row 0, rows 1..=p, row n1/2 or empty, the p rows after it),
/// p = ⌊(n1 − 1)/2⌋: row r of the second part pairs with row n1 − r of the last.
fn split_rows(s: &mut [C64], n1: usize, n2: usize) -> (&mut [C64], &mut [C64], &mut [C64], &mut [C64]) {
    let p = n1.saturating_sub(1) / 2;
    let (row0, rest) = s.split_at_mut(n2);
    let (top, rest) = rest.split_at_mut(p * n2);
    let (middle, bottom) = if n1 % 2 == 0 { rest.split_at_mut(n2) } else { rest.split_at_mut(0) };
    (row0, top, middle, bottom)
}

/// `out[j] = f(x[2(start + j)]) + i f(x[2(start + j) + 1])`, zero beyond the end of `x`.
fn pack(out: &mut [C64], x: &[f64], start: usize, f: &(impl Fn(f64) -> f64 + ?Sized)) {
    let a = (2 * start).min(x.len());
    let b = (a + 2 * out.len()).min(x.len());
    let mut pairs = x[a..b].chunks_exact(2);
    let mut i = 0;
    for p in &mut pairs {
        out[i] = C64::new(f(p[0]), f(p[1]));
        i += 1;
    }
    if let [v] = pairs.remainder() {
        out[i] = C64::new(f(*v), 0.0);
        i += 1;
    }
    out[i..].fill(C64::default());
}

/// The factors (n1, n2) of n = n1·n2 for the matrix view, both within a factor 4 of √n.
///
/// A row stride of n2·16 bytes that is a multiple of a large power of two maps the rows of a
/// column block onto a few cache sets (conflict misses in the column pass and in the tiles), so
/// the most balanced pair whose n2 has at most two factors 2 is taken when there is one, else the
/// most balanced pair (n a power of two). Without any pair within 4× of √n (n prime, say), n1 is
/// the largest divisor not above √n.
fn split(n: usize) -> (usize, usize) {
    // (n2 has more than two factors 2, the larger factor, n1)
    let mut best: Option<(bool, usize, usize)> = None;
    let mut fallback = 1;
    let mut d = 1;
    while d * d <= n {
        if n % d == 0 {
            fallback = d;
            for (n1, n2) in [(d, n / d), (n / d, d)] {
                if n2 <= 16 * n1 && n1 <= 16 * n2 {
                    let key = (n2.trailing_zeros() > 2, n1.max(n2), n1);
                    if best.is_none_or(|b| (key.0, key.1) < (b.0, b.1)) {
                        best = Some(key);
                    }
                }
            }
        }
        d += 1;
    }
    let n1 = best.map_or(fallback, |b| b.2);
    (n1, n / n1)
}

/// A cache of realfft forward plans by length, most recently used first.
///
/// Planning a real FFT computes its twiddle tables (for 10⁷ points about 0.15 s and as much
/// memory as the input); a user who analyses thousands of scans of one length should pay that
/// once, as NumPy's pocketfft plan cache does. The cache keeps the last [`PLAN_CACHE_SIZE`]
/// lengths.
static PLAN_CACHE: std::sync::Mutex<Vec<(usize, RealPlan)>> = std::sync::Mutex::new(Vec::new());

/// A shared realfft forward plan.
pub type RealPlan = Arc<dyn realfft::RealToComplex<f64>>;

/// The cached forward real-FFT plan of length `len` (planned on first use).
pub fn real_forward_plan(len: usize) -> RealPlan {
    let mut cache = PLAN_CACHE.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some(i) = cache.iter().position(|(l, _)| *l == len) {
        let entry = cache.remove(i);
        let plan = Arc::clone(&entry.1);
        cache.insert(0, entry);
        return plan;
    }
    let plan = realfft::RealFftPlanner::<f64>::new().plan_fft_forward(len);
    cache.insert(0, (len, Arc::clone(&plan)));
    cache.truncate(PLAN_CACHE_SIZE);
    plan
}

#[cfg(test)]
#[path = "tests/fft.rs"]
mod tests;
