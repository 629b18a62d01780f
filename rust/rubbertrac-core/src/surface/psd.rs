//! One-sided power spectral density of profiles, normalised by Parseval (docs/model.md §1, Eq. 9).
//!
//! For a segment of `n` heights with spacing `dx`, window `w` and DFT `X_m`,
//!
//! ```text
//! S(f_m) = c_m · dx · |X_m|² / Σ w_i²,   f_m = m / (n dx),   m = 0, …, ⌊n/2⌋,
//! ```
//!
//! with c_m = 2 except at f = 0 and (n even) the Nyquist frequency, where c_m = 1. With the
//! boxcar window Σ_m S(f_m) Δf equals the mean square of the (detrended) heights exactly
//! (Parseval); other windows keep the variance in expectation. This is SciPy's `density`
//! scaling with fs = 1/dx, so `welch` matches `scipy.signal.welch`. Segments of all rows are
//! averaged (Welch), a periodogram being the case of one segment per row.
//!
//! # Dropouts
//! An FFT needs every sample. Runs of at most `max_gap` NaN samples with finite samples on both
//! sides are bridged by linear interpolation *for the spectrum only*; this removes power only
//! at wavelengths shorter than about twice the gap. Segments that still contain NaN (a longer
//! gap, or a gap at the start or end of a row) are skipped by Welch and refused by the
//! periodogram; if more than `max_bridged_fraction` of the analysed samples were bridged the
//! estimate is refused.

use rayon::prelude::*;
use realfft::num_complex::Complex;
use realfft::RealToComplex;
use std::sync::Arc;

use super::Profiles;
use crate::error::{check_positive, Error, Result};
use crate::parallel;
use crate::tolerances::PSD_PAR_LEN;

/// Taper applied to each segment before its DFT (SciPy's periodic definitions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Window {
    /// No taper.
    Boxcar,
    /// w_i = ½ − ½ cos(2πi/n).
    Hann,
    /// w_i = 0.54 − 0.46 cos(2πi/n).
    Hamming,
    /// w_i = 0.42 − 0.5 cos(2πi/n) + 0.08 cos(4πi/n).
    Blackman,
}

impl Window {
    /// The window's `n` coefficients (periodic, as `scipy.signal.get_window`).
    pub fn coefficients(self, n: usize) -> Vec<f64> {
        let t = |i: usize| 2.0 * std::f64::consts::PI * i as f64 / n as f64;
        (0..n)
            .map(|i| match self {
                Window::Boxcar => 1.0,
                Window::Hann => 0.5 - 0.5 * t(i).cos(),
                Window::Hamming => 0.54 - 0.46 * t(i).cos(),
                Window::Blackman => 0.42 - 0.5 * t(i).cos() + 0.08 * (2.0 * t(i)).cos(),
            })
            .collect()
    }
}

/// Trend removed from each segment before windowing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Detrend {
    /// Nothing removed.
    None,
    /// The segment mean.
    Mean,
    /// The least-squares straight line.
    Linear,
}

/// What to do with NaN dropouts (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DropoutPolicy {
    /// Longest run of NaN samples bridged by linear interpolation.
    pub max_gap: usize,
    /// Largest admissible fraction of bridged samples among the analysed ones.
    pub max_bridged_fraction: f64,
}

impl Default for DropoutPolicy {
    fn default() -> Self {
        DropoutPolicy {
            max_gap: crate::tolerances::PSD_DEFAULT_MAX_GAP,
            max_bridged_fraction: crate::tolerances::PSD_DEFAULT_MAX_BRIDGED_FRACTION,
        }
    }
}

/// An averaged one-sided PSD.
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// Frequencies, cycles per metre, from 0 to the Nyquist frequency 1/(2 dx).
    pub freq: Vec<f64>,
    /// S(f) in m³ (for heights in metres).
    pub psd: Vec<f64>,
    /// Segments averaged.
    pub segments: usize,
    /// Segments skipped because they contain an unbridged dropout.
    pub skipped: usize,
    /// Samples bridged by interpolation within the averaged segments' rows.
    pub bridged: usize,
}

/// A row with its short gaps bridged, and a prefix count of the samples still NaN.
struct BridgedRow {
    z: Vec<f64>,
    nan_prefix: Vec<u32>,
    bridged: usize,
}

impl BridgedRow {
    fn new(row: &[f64], max_gap: usize) -> Self {
        let mut z = row.to_vec();
        let mut bridged = 0;
        let n = z.len();
        let mut i = 0;
        while i < n {
            if !z[i].is_nan() {
                i += 1;
                continue;
            }
            let start = i;
            while i < n && z[i].is_nan() {
                i += 1;
            }
            let len = i - start;
            if start > 0 && i < n && len <= max_gap {
                let (a, b) = (z[start - 1], z[i]);
                let span = (len + 1) as f64;
                for (j, v) in z[start..i].iter_mut().enumerate() {
                    *v = a + (b - a) * (j + 1) as f64 / span;
                }
                bridged += len;
            }
        }
        // The prefix count is needed only when unbridged NaN remain (else every segment is clean).
        let mut nan_prefix = Vec::new();
        if z.iter().any(|v| v.is_nan()) {
            nan_prefix.reserve(n + 1);
            let mut c = 0u32;
            nan_prefix.push(0);
            for v in &z {
                c += u32::from(v.is_nan());
                nan_prefix.push(c);
            }
        }
        BridgedRow { z, nan_prefix, bridged }
    }

    fn clean(&self, start: usize, len: usize) -> bool {
        self.nan_prefix.is_empty() || self.nan_prefix[start + len] == self.nan_prefix[start]
    }
}

struct SegmentWorkspace {
    fft: Arc<dyn RealToComplex<f64>>,
    buf: Vec<f64>,
    spec: Vec<Complex<f64>>,
    acc: Vec<f64>,
    segments: usize,
}

/// Sums (Σ v, Σ t v, Σ t²) over `seg` with the centred index t = i − c, in parallel when long.
fn trend_sums(seg: &[f64], c: f64) -> (f64, f64, f64) {
    let part = |(k, chunk): (usize, &[f64])| {
        let off = k * PSD_PAR_LEN;
        chunk.iter().enumerate().fold((0.0, 0.0, 0.0), |(sy, sty, stt), (i, &v)| {
            let t = (off + i) as f64 - c;
            (sy + v, sty + t * v, stt + t * t)
        })
    };
    let add = |a: (f64, f64, f64), b: (f64, f64, f64)| (a.0 + b.0, a.1 + b.1, a.2 + b.2);
    if seg.len() >= PSD_PAR_LEN {
        seg.par_chunks(PSD_PAR_LEN).enumerate().map(part).reduce(|| (0.0, 0.0, 0.0), add)
    } else {
        part((0, seg))
    }
}

/// `seg[i] = f(i, seg[i])`, in parallel when long.
fn map_in_place(seg: &mut [f64], f: impl Fn(usize, f64) -> f64 + Sync) {
    if seg.len() >= PSD_PAR_LEN {
        seg.par_chunks_mut(PSD_PAR_LEN).enumerate().for_each(|(k, chunk)| {
            let off = k * PSD_PAR_LEN;
            chunk.iter_mut().enumerate().for_each(|(i, v)| *v = f(off + i, *v));
        });
    } else {
        seg.iter_mut().enumerate().for_each(|(i, v)| *v = f(i, *v));
    }
}

/// Removes the trend of `seg` and applies the window (None: boxcar) in one pass.
fn detrend_and_window(seg: &mut [f64], kind: Detrend, window: Option<&[f64]>) {
    let n = seg.len() as f64;
    // Least squares on the centred index t_i = i − (n − 1)/2, for which Σ t = 0.
    let c = (n - 1.0) / 2.0;
    let (a, b) = match kind {
        Detrend::None => (0.0, 0.0),
        Detrend::Mean | Detrend::Linear => {
            let (sy, sty, stt) = trend_sums(seg, c);
            let b = if kind == Detrend::Linear && stt > 0.0 { sty / stt } else { 0.0 };
            (sy / n, b)
        }
    };
    match window {
        None if kind == Detrend::None => {}
        None => map_in_place(seg, |i, v| v - (a + b * (i as f64 - c))),
        Some(w) => map_in_place(seg, |i, v| (v - (a + b * (i as f64 - c))) * w[i]),
    }
}

/// Averaged PSD of all clean segments of length `nperseg` starting every `nperseg − noverlap`
/// samples in every row (Welch's method). `require_all`: refuse instead of skipping a segment
/// with an unbridged dropout (the periodogram's policy).
#[allow(clippy::too_many_arguments)]
fn averaged(
    z: Profiles,
    dx: f64,
    nperseg: usize,
    noverlap: usize,
    window: Window,
    trend: Detrend,
    policy: DropoutPolicy,
    require_all: bool,
) -> Result<Psd> {
    check_positive("dx", dx)?;
    if z.cols() < 2 {
        return Err(Error::insufficient(
            "z",
            format!("a spectrum needs at least 2 points, got {}", z.cols()),
        ));
    }
    if nperseg < 2 || nperseg > z.cols() {
        return Err(Error::parameter("nperseg", nperseg, "between 2 and the profile length"));
    }
    if noverlap >= nperseg {
        return Err(Error::parameter("noverlap", noverlap, "smaller than nperseg"));
    }
    if !(policy.max_bridged_fraction.is_finite() && (0.0..=1.0).contains(&policy.max_bridged_fraction)) {
        return Err(Error::parameter("max_bridged_fraction", policy.max_bridged_fraction, "in [0, 1]"));
    }
    let step = nperseg - noverlap;
    // The boxcar needs no coefficients (a 10⁷-point periodogram would hold 80 MB of ones).
    let w = (window != Window::Boxcar).then(|| window.coefficients(nperseg));
    let w2: f64 = w.as_ref().map_or(nperseg as f64, |w| w.iter().map(|v| v * v).sum());
    let nfreq = nperseg / 2 + 1;
    parallel::install(|| {
        let mut rows: Vec<BridgedRow> = z
            .iter_rows()
            .collect::<Vec<_>>()
            .par_iter()
            .map(|r| BridgedRow::new(r, policy.max_gap))
            .collect();
        let starts: Vec<usize> = (0..=(z.cols() - nperseg)).step_by(step).collect();
        let jobs: Vec<(usize, usize)> =
            (0..rows.len()).flat_map(|r| starts.iter().map(move |&s| (r, s))).collect();
        let total = jobs.len();
        let clean: Vec<(usize, usize)> =
            jobs.into_iter().filter(|&(r, s)| rows[r].clean(s, nperseg)).collect();
        let skipped = total - clean.len();
        if require_all && skipped > 0 {
            let r = (0..rows.len()).find(|&r| !rows[r].clean(0, nperseg)).unwrap_or(0);
            let first_nan = rows[r].z.iter().position(|v| v.is_nan()).unwrap_or(0);
            return Err(Error::insufficient(
                "z",
                format!(
                    "row {r} has a dropout gap longer than max_gap = {} samples (or at its start or end) \
                     near index {first_nan}; a periodogram needs every sample: use method='welch', which \
                     skips such segments, trim the profile, or raise max_gap",
                    policy.max_gap
                ),
            ));
        }
        if clean.is_empty() {
            return Err(Error::insufficient(
                "z",
                format!(
                    "none of the {total} segments of {nperseg} samples is free of dropout gaps longer than \
                     max_gap = {}; use a shorter nperseg or a larger max_gap",
                    policy.max_gap
                ),
            ));
        }
        let bridged: usize = rows.iter().map(|r| r.bridged).sum();
        let analysed = rows.len() * z.cols();
        let frac = bridged as f64 / analysed as f64;
        if frac > policy.max_bridged_fraction {
            return Err(Error::insufficient(
                "z",
                format!(
                    "{bridged} of {analysed} samples ({:.1} %) would be interpolated across dropouts, more than \
                     max_bridged_fraction = {}",
                    100.0 * frac,
                    policy.max_bridged_fraction
                ),
            ));
        }
        let planner_fft = crate::fft::real_forward_plan(nperseg);
        let new_ws = || SegmentWorkspace {
            fft: Arc::clone(&planner_fft),
            buf: vec![0.0; nperseg],
            spec: vec![Complex::new(0.0, 0.0); nfreq],
            acc: vec![0.0; nfreq],
            segments: 0,
        };
        let process = |mut ws: SegmentWorkspace, &(r, s): &(usize, usize)| {
            ws.buf.copy_from_slice(&rows[r].z[s..s + nperseg]);
            detrend_and_window(&mut ws.buf, trend, w.as_deref());
            let res = ws.fft.process(&mut ws.buf, &mut ws.spec);
            debug_assert!(res.is_ok(), "{res:?}"); // lengths come from the plan itself
            ws.acc.iter_mut().zip(&ws.spec).for_each(|(a, x)| *a += x.norm_sqr());
            ws.segments += 1;
            ws
        };
        let merge = |mut a: SegmentWorkspace, b: SegmentWorkspace| {
            a.acc.iter_mut().zip(&b.acc).for_each(|(x, y)| *x += y);
            a.segments += b.segments;
            a
        };
        let ws = if clean.len() == 1 {
            // One (long) segment, e.g. the periodogram of a profile: transform the bridged row in
            // place of a copy, with the elementwise passes in parallel.
            let (r, s) = clean[0];
            let mut buf = std::mem::take(&mut rows[r].z);
            if s != 0 || buf.len() != nperseg {
                buf = buf[s..s + nperseg].to_vec();
            }
            drop(rows);
            detrend_and_window(&mut buf, trend, w.as_deref());
            let mut spec = planner_fft.make_output_vec();
            let res = planner_fft.process(&mut buf, &mut spec);
            debug_assert!(res.is_ok(), "{res:?}"); // lengths come from the plan itself
            drop(buf);
            let mut acc = vec![0.0; nfreq];
            acc.par_chunks_mut(PSD_PAR_LEN).zip(spec.par_chunks(PSD_PAR_LEN)).for_each(|(a, x)| {
                a.iter_mut().zip(x).for_each(|(a, x)| *a = x.norm_sqr());
            });
            SegmentWorkspace { fft: planner_fft, buf: Vec::new(), spec: Vec::new(), acc, segments: 1 }
        } else {
            clean.par_iter().fold(new_ws, process).reduce(new_ws, merge)
        };
        let scale = dx / (w2 * ws.segments as f64);
        let nyquist_bin = if nperseg % 2 == 0 { Some(nperseg / 2) } else { None };
        let psd: Vec<f64> = ws
            .acc
            .iter()
            .enumerate()
            .map(|(m, &a)| {
                let c = if m == 0 || Some(m) == nyquist_bin { 1.0 } else { 2.0 };
                c * scale * a
            })
            .collect();
        let df = 1.0 / (nperseg as f64 * dx);
        let freq = (0..nfreq).map(|m| m as f64 * df).collect();
        Ok(Psd { freq, psd, segments: ws.segments, skipped, bridged })
    })
}

/// Periodogram: one segment per row (the whole row), averaged over rows.
///
/// # Errors
/// `dx` not > 0; a row with an unbridgeable dropout gap; too many bridged samples.
pub fn periodogram(
    z: Profiles,
    dx: f64,
    window: Window,
    trend: Detrend,
    policy: DropoutPolicy,
) -> Result<Psd> {
    averaged(z, dx, z.cols(), 0, window, trend, policy, true)
}

/// Welch's averaged periodogram over segments of `nperseg` samples overlapping by `noverlap`.
///
/// # Errors
/// `dx` not > 0; `nperseg` outside [2, cols]; `noverlap ≥ nperseg`; no clean segment; too many
/// bridged samples.
#[allow(clippy::too_many_arguments)]
pub fn welch(
    z: Profiles,
    dx: f64,
    nperseg: usize,
    noverlap: usize,
    window: Window,
    trend: Detrend,
    policy: DropoutPolicy,
) -> Result<Psd> {
    averaged(z, dx, nperseg, noverlap, window, trend, policy, false)
}

#[cfg(test)]
#[path = "tests/psd.rs"]
mod tests;
