//! Synthesis of random self-affine tracks whose statistics follow Eqs. 8–9.
//!
//! # Spectral synthesis
//!
//! A profile of n points at spacing dx is the inverse real FFT of independent Gaussian Fourier
//! coefficients with the one-sided PSD S(f) of a [`SelfAffineSpectrum`], sampled at the
//! frequencies f_m = m Δf, Δf = 1/(n dx):
//!
//! ```text
//! z_j = Σ_{m=0}^{n−1} X_m e^{2πi mj/n},  X_{n−m} = conj(X_m),
//! X_0 = 0,  X_m = sqrt(S(f_m) Δf / 4) (g + i g′) for 0 < m < n/2,  X_{n/2} = sqrt(S(f_{n/2}) Δf) g
//! ```
//!
//! with g, g′ independent standard normals, so that E\[z_j²\] = Σ_{m≥1} S(f_m) Δf (Parseval, the
//! convention of the periodogram S_m = 2|Z_m|² dx/n) and the track has zero mean exactly. The
//! track is periodic, hence stationary, and its expected height-difference correlation is exact:
//!
//! ```text
//! E[C_z(k dx)] = 2 Σ_{m=1}^{⌊n/2⌋} S(f_m) Δf (1 − cos(2π m k / n))
//! ```
//!
//! # Random streams
//!
//! Row r of a scan uses the xoshiro256++ generator seeded by `seed_from_u64(seed)` and advanced
//! by r jumps of 2¹²⁸ steps: the rows are non-overlapping streams, the result does not depend on
//! the number of threads, and row 0 of any scan is the single profile of the same seed.

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_xoshiro::Xoshiro256PlusPlus;
use rayon::prelude::*;
use realfft::num_complex::Complex;
use realfft::RealFftPlanner;
use std::f64::consts::PI;
use std::sync::OnceLock;

use crate::error::{check_fractal_dimension, check_positive, Error, Result};
use crate::parallel;
use crate::tolerances::{
    IBETA_CONTOUR_PANELS, IBETA_SERIES_FORCED_MAX_A, IBETA_SERIES_MAX_A, IBETA_SERIES_MAX_TERMS,
    SYNTH_MAX_SAMPLES,
};

/// [`SYNTH_MAX_SAMPLES`] in words, for the error messages (checked by a test).
const SYNTH_MAX_SAMPLES_TEXT: &str = "at most 2^31 = 2147483648 samples per call";

/// The shape of the synthesis spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpectrumModel {
    /// A PSD of the shape of Eq. 9, A for f ≤ f_c and A (f/f_c)^(−β) above (β = 7 − 2D =
    /// 2H + 1, H = 3 − D), with A and f_c chosen so that C_z has exactly the two asymptotes of
    /// Eq. 8: C_z ≈ ξ⊥² (λ/ξ∥)^(2H) for λ → 0 and the plateau ξ⊥² (variance ξ⊥²/2) for λ → ∞.
    ///
    /// C_z(λ) = 2∫S(f)(1 − cos 2πfλ) df. For λ → 0 the power law dominates:
    /// C_z ≈ 2 A f_c^β (2πλ)^(2H) c_β with c_β = ∫₀^∞ u^(−β)(1 − cos u) du
    /// = π / (2 Γ(β) sin(π(β − 1)/2)) ([`cz_power_law_integral`]); the variance is
    /// A f_c β/(β − 1). Hence A f_c = ξ⊥² H/(2H + 1) and
    /// f_c = (1/(2π ξ∥)) [(2H + 1)/(2H c_β)]^(1/(2H)) (≈ 0.18/ξ∥ at D = 2.35).
    Eq8,
    /// The PSD of Eq. 9 as printed: k for f ≤ f_min = 1/ξ∥, k (f/f_min)^(2D−7) above, topothesy
    /// k = (3 − D) ξ⊥² ξ∥. Its variance is not ξ⊥²/2: on an infinitely long track the
    /// power-law part contributes k f_min/(β − 1) = ξ⊥²/2 and the plateau adds
    /// k f_min = (3 − D) ξ⊥² (Eqs. 8 and 9 agree on the exponent and the variance of the
    /// power-law part, not on the small-λ prefactor; docs/model.md §1).
    Eq9,
}

/// A self-affine one-sided PSD with a flat part below a corner frequency and a power law of
/// exponent −β = 2D − 7 above it (Eq. 9's shape).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelfAffineSpectrum {
    /// Fractal dimension D in (2, 3).
    pub d: f64,
    /// ξ⊥ (m).
    pub xi_perp: f64,
    /// ξ∥ (m).
    pub xi_par: f64,
    /// Which spectrum.
    pub model: SpectrumModel,
    level: f64,
    corner: f64,
    c_beta: f64,
}

/// c_β = ∫₀^∞ u^(−β)(1 − cos u) du = π / (2 Γ(β) sin(π(β − 1)/2)), for 1 < β < 3: the constant
/// of the small-lag power law of C_z for a PSD ∝ f^(−β).
///
/// # Errors
/// β outside (1, 3), where the integral diverges.
pub fn cz_power_law_integral(beta: f64) -> Result<f64> {
    if !(beta.is_finite() && beta > 1.0 && beta < 3.0) {
        return Err(Error::parameter("beta", beta, "in (1, 3)"));
    }
    Ok(PI / (2.0 * gamma(beta) * (PI * (beta - 1.0) / 2.0).sin()))
}

/// How [`tail_integral`] evaluates I_β(a).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TailMethod {
    /// The power series for a ≤ [`IBETA_SERIES_MAX_A`], the rotated contour above (the
    /// switch measured: see [`IBETA_SERIES_MAX_A`]).
    Auto,
    /// The power series, for a ≤ [`IBETA_SERIES_FORCED_MAX_A`] (it loses ~ log10(cosh a)
    /// digits, and overflows beyond a ≈ 710; a larger a is refused): for testing.
    Series,
    /// The rotated contour at any a (inaccurate for a < 1: for testing).
    Contour,
}

/// I_β(a) = ∫₁^∞ u^(−β) (1 − cos a u) du for 1 < β < 3 and a ≥ 0: the part of the
/// height-difference correlation contributed by the power-law segment of a flat-then-power-law
/// PSD (Eq. 9's shape), see [`SelfAffineSpectrum::hdc`].
///
/// Two representations, each accurate where the other is not:
///
/// - *Series* (small and moderate a). With t = a u, I_β(a) = a^(β−1) [c_β − ∫₀^a t^(−β)(1 − cos t) dt]
///   and the cosine series integrated term by term:
///
///   ```text
///   I_β(a) = c_β a^(β−1) − Σ_{m≥1} (−1)^(m+1) a^(2m) / ((2m)! (2m − β + 1))
///   ```
///
///   with c_β = [`cz_power_law_integral`]. The terms grow to ~cosh a before they fall, so the
///   series loses about log10(cosh a) digits.
/// - *Rotated contour* (large a). I_β(a) = 1/(β − 1) − Re ∫₁^∞ u^(−β) e^(iau) du, and on
///   u = 1 + i t (the integrand decays in the upper half plane)
///
///   ```text
///   ∫₁^∞ u^(−β) e^(iau) du = i e^(ia) J,   J = (1/a) ∫₀^∞ (1 + i s/a)^(−β) e^(−s) ds,
///   I_β(a) = 1/(β − 1) + Jr sin a + Ji cos a      (J = Jr + i Ji)
///   ```
///
///   J by 16-point Gauss–Legendre on the panels [`IBETA_CONTOUR_PANELS`] of s (truncated
///   where e^(−s) < 1e-20). The integrand is analytic but for the branch point s = i a, so the
///   panels near s = 0 need a ≳ 1.
///
/// [`TailMethod::Auto`] switches at a = [`IBETA_SERIES_MAX_A`] = 1; measured against an
/// independent SciPy quadrature (tests/test_fit.py), the relative error is ≤ 4e-15 for
/// β ∈ [1.01, 2.95] and ≤ 4e-13 at β = 2.99 (a ∈ [1e-6, 1e6]; the reference's own error is
/// ~1e-11 at a ≥ 1e5).
///
/// # Errors
/// β outside (1, 3) (the integral diverges), a negative or NaN; with [`TailMethod::Series`],
/// a above [`IBETA_SERIES_FORCED_MAX_A`] (or infinite).
pub fn tail_integral(beta: f64, a: f64, method: TailMethod) -> Result<f64> {
    let t = TailIntegral::new(beta)?;
    if a.is_nan() || a < 0.0 {
        return Err(Error::parameter("a", a, ">= 0"));
    }
    Ok(match method {
        TailMethod::Auto => t.eval(a),
        TailMethod::Series => {
            if a > IBETA_SERIES_FORCED_MAX_A {
                return Err(Error::parameter(
                    "a",
                    a,
                    "in [0, 20] for method 'series' (its terms grow like cosh a: use 'auto' or \
                     'contour' above)",
                ));
            }
            t.series(a)
        }
        TailMethod::Contour => t.contour(a),
    })
}

/// I_β(a) of [`tail_integral`] for one β, with c_β computed once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TailIntegral {
    beta: f64,
    c_beta: f64,
}

impl TailIntegral {
    /// For 1 < β < 3.
    ///
    /// # Errors
    /// β outside (1, 3).
    pub fn new(beta: f64) -> Result<Self> {
        Ok(TailIntegral { beta, c_beta: cz_power_law_integral(beta)? })
    }

    /// I_β(a) for a ≥ 0 (series below [`IBETA_SERIES_MAX_A`], contour above); +∞ gives the
    /// limit 1/(β − 1), NaN gives NaN.
    pub fn eval(&self, a: f64) -> f64 {
        if a.is_nan() {
            f64::NAN
        } else if a == f64::INFINITY {
            1.0 / (self.beta - 1.0)
        } else if a <= IBETA_SERIES_MAX_A {
            self.series(a)
        } else {
            self.contour(a)
        }
    }

    /// The power series (see [`tail_integral`]).
    pub fn series(&self, a: f64) -> f64 {
        if a <= 0.0 {
            return 0.0;
        }
        let a2 = a * a;
        let (mut term, mut sum) = (1.0, 0.0);
        for m in 1..=IBETA_SERIES_MAX_TERMS {
            let k = 2.0 * m as f64;
            term *= a2 / ((k - 1.0) * k);
            let t = term / (k - self.beta + 1.0);
            sum += if m % 2 == 1 { t } else { -t };
            if t <= f64::EPSILON * 1e-2 * sum.abs() {
                break;
            }
        }
        self.c_beta * a.powf(self.beta - 1.0) - sum
    }

    /// The rotated contour with Gauss–Legendre panels (see [`tail_integral`]).
    pub fn contour(&self, a: f64) -> f64 {
        if a <= 0.0 {
            return 0.0;
        }
        let (nodes, weights) = gauss_legendre_16();
        let (mut jr, mut ji) = (0.0, 0.0);
        for p in IBETA_CONTOUR_PANELS.windows(2) {
            let (mid, half) = (0.5 * (p[0] + p[1]), 0.5 * (p[1] - p[0]));
            for (&x, &w) in nodes.iter().zip(weights) {
                let s = mid + half * x;
                let q = s / a;
                // (1 + i q)^(−β) = (1 + q²)^(−β/2) e^(−iβ atan q).
                let modulus = (-0.5 * self.beta * (q * q).ln_1p() - s).exp();
                let phase = self.beta * q.atan();
                jr += half * w * modulus * phase.cos();
                ji -= half * w * modulus * phase.sin();
            }
        }
        let (jr, ji) = (jr / a, ji / a);
        1.0 / (self.beta - 1.0) + jr * a.sin() + ji * a.cos()
    }
}

/// C_z(λ) = 2 A f_c [(1 − sin a/a) + I_β(a)], a = 2π|λ| f_c, of the one-sided PSD A for
/// f ≤ f_c and A (f/f_c)^(−β) above (see [`SelfAffineSpectrum::hdc`]); `level` A (m³),
/// `corner` f_c (1/m), `lag` λ (m). NaN propagates; an infinite lag gives the plateau
/// 2 A f_c β/(β − 1).
pub fn flat_power_law_hdc(tail: &TailIntegral, level: f64, corner: f64, lag: f64) -> f64 {
    let a = 2.0 * PI * lag.abs() * corner;
    let shape = if a == f64::INFINITY { 1.0 + tail.eval(a) } else { one_minus_sinc(a) + tail.eval(a) };
    2.0 * level * corner * shape
}

/// 1 − sin(a)/a, by its Taylor series below a = 1 (no cancellation), directly above.
pub fn one_minus_sinc(a: f64) -> f64 {
    if a.abs() >= 1.0 {
        return 1.0 - a.sin() / a;
    }
    let a2 = a * a;
    let (mut term, mut sum) = (1.0, 0.0);
    for m in 1..=IBETA_SERIES_MAX_TERMS {
        let k = 2.0 * m as f64;
        term *= a2 / (k * (k + 1.0));
        sum += if m % 2 == 1 { term } else { -term };
        if term <= f64::EPSILON * 1e-2 * sum {
            break;
        }
    }
    sum
}

/// Nodes and weights of the 16-point Gauss–Legendre rule on [−1, 1], by Newton's iteration on
/// P₁₆ from the Chebyshev-like guesses cos(π(i − ¼)/(n + ½)) (converged to rounding), computed
/// once.
fn gauss_legendre_16() -> &'static ([f64; 16], [f64; 16]) {
    static RULE: OnceLock<([f64; 16], [f64; 16])> = OnceLock::new();
    RULE.get_or_init(|| {
        const N: usize = 16;
        let (mut x, mut w) = ([0.0; N], [0.0; N]);
        for i in 0..N / 2 {
            let mut z = (PI * (i as f64 + 0.75) / (N as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                // P_n(z) by the three-term recurrence, and P_n'(z).
                let (mut p0, mut p1) = (1.0, z);
                for k in 2..=N {
                    let kf = k as f64;
                    (p0, p1) = (p1, ((2.0 * kf - 1.0) * z * p1 - (kf - 1.0) * p0) / kf);
                }
                dp = N as f64 * (z * p1 - p0) / (z * z - 1.0);
                let dz = p1 / dp;
                z -= dz;
                if dz.abs() < 1e-16 {
                    break;
                }
            }
            x[i] = -z;
            x[N - 1 - i] = z;
            w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
            w[N - 1 - i] = w[i];
        }
        (x, w)
    })
}

/// Γ(x) for x > 0 by the Lanczos approximation (g = 7, 9 terms; relative error ~1e-15).
fn gamma(x: f64) -> f64 {
    // The standard published coefficients, kept at full printed precision.
    #[allow(clippy::excessive_precision)]
    const COEF: [f64; 9] = [
        0.999_999_999_999_809_93,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_13,
        -176.615_029_162_140_59,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_571_6e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return PI / ((PI * x).sin() * gamma(1.0 - x));
    }
    let x = x - 1.0;
    let mut a = COEF[0];
    let t = x + 7.5;
    for (i, &c) in COEF.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    (2.0 * PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * a
}

impl SelfAffineSpectrum {
    /// The spectrum of `model` for D in (2, 3), ξ⊥ > 0, ξ∥ > 0 (metres).
    ///
    /// # Errors
    /// A parameter outside its domain.
    pub fn new(d: f64, xi_perp: f64, xi_par: f64, model: SpectrumModel) -> Result<Self> {
        check_fractal_dimension("D", d)?;
        check_positive("xi_perp", xi_perp)?;
        check_positive("xi_par", xi_par)?;
        let h = 3.0 - d;
        let (level, corner) = match model {
            SpectrumModel::Eq9 => (crate::surface::descriptors::topothesy(d, xi_perp, xi_par), 1.0 / xi_par),
            SpectrumModel::Eq8 => {
                let c_beta = cz_power_law_integral(2.0 * h + 1.0)?;
                let fc = ((2.0 * h + 1.0) / (2.0 * h * c_beta)).powf(1.0 / (2.0 * h)) / (2.0 * PI * xi_par);
                (xi_perp * xi_perp * h / ((2.0 * h + 1.0) * fc), fc)
            }
        };
        if !(level.is_finite() && level > 0.0 && corner.is_finite() && corner > 0.0) {
            return Err(Error::parameter(
                "xi_perp, xi_par",
                format!("({xi_perp}, {xi_par})"),
                "lengths whose spectrum level and corner are finite",
            ));
        }
        let c_beta = cz_power_law_integral(7.0 - 2.0 * d)?;
        Ok(SelfAffineSpectrum { d, xi_perp, xi_par, model, level, corner, c_beta })
    }

    /// The flat level of the PSD (m³): k for [`SpectrumModel::Eq9`], A for Eq8.
    pub fn level(&self) -> f64 {
        self.level
    }

    /// The corner frequency (1/m): f_min = 1/ξ∥ for Eq9, f_c for Eq8.
    pub fn corner(&self) -> f64 {
        self.corner
    }

    /// The one-sided PSD S(f) (m³) at f ≥ 0 (cycles/m): level for f ≤ corner, level
    /// (f/corner)^(2D−7) above.
    pub fn psd(&self, f: f64) -> f64 {
        if f <= self.corner {
            self.level
        } else {
            self.level * (f / self.corner).powf(2.0 * self.d - 7.0)
        }
    }

    /// The C_z (m²) of this continuous spectrum at a lag λ ≥ 0 (m), Eq. 7's expectation
    /// C_z(λ) = 2 ∫₀^∞ S(f) (1 − cos 2πfλ) df; with the level A, the corner f_c and
    /// a = 2π λ f_c:
    ///
    /// ```text
    /// C_z(λ) = 2 A f_c [(1 − sin a / a) + I_β(a)],   β = 7 − 2D,
    /// ```
    ///
    /// I_β by [`tail_integral`]. For [`SpectrumModel::Eq9`] (A = k = (3 − D) ξ⊥² ξ∥,
    /// f_c = 1/ξ∥) this is *the C_z implied by Eq. 9*, 2(3 − D) ξ⊥² [(1 − sin a/a) + I_β(a)]
    /// with a = 2πλ/ξ∥; its limits are ξ⊥² (λ/ξ∥)^(6−2D) · 2(3 − D) c_β (2π)^(β−1) as λ → 0
    /// and the plateau 2(3 − D) ξ⊥² β/(β − 1) = ξ⊥² (1 + 2(3 − D)) as λ → ∞. A sampled track
    /// lacks the frequencies above its Nyquist frequency, and its expected C_z is lower (tests
    /// of the fit). NaN propagates; λ < 0 is treated as |λ| (C_z is even); +∞ gives the plateau.
    pub fn hdc(&self, lag: f64) -> f64 {
        // β = 7 − 2D is in (1, 3): `new` checked D in (2, 3).
        let t = TailIntegral { beta: 7.0 - 2.0 * self.d, c_beta: self.c_beta };
        flat_power_law_hdc(&t, self.level, self.corner, lag)
    }

    /// The discrete spectrum of an n-point track at spacing dx: S(f_m) at f_m = m/(n dx) for
    /// m = 0..=n/2, with S_0 = 0 (the synthesised track has zero mean).
    ///
    /// # Errors
    /// n < 2 or > [`SYNTH_MAX_SAMPLES`], dx not finite and > 0, the n/2 + 1 values not fitting
    /// in memory.
    pub fn discrete_psd(&self, n: usize, dx: f64) -> Result<Vec<f64>> {
        check_length(n)?;
        check_positive("dx", dx)?;
        let df = 1.0 / (n as f64 * dx);
        let mut s = try_vec("n", n, n / 2 + 1)?;
        s.extend((0..=n / 2).map(|m| if m == 0 { 0.0 } else { self.psd(m as f64 * df) }));
        Ok(s)
    }
}

fn check_length(n: usize) -> Result<()> {
    if n < 2 {
        return Err(Error::parameter("n", n, ">= 2"));
    }
    if n > SYNTH_MAX_SAMPLES {
        return Err(Error::parameter("n", n, SYNTH_MAX_SAMPLES_TEXT));
    }
    Ok(())
}

/// An empty vector with room for `len` values, or an error naming `name` (= `value`) if the
/// allocation fails: a request that does not fit in memory is refused instead of aborting.
fn try_vec<T>(name: &'static str, value: usize, len: usize) -> Result<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(len).map_err(|_| Error::InvalidParameter {
        name,
        value: value.to_string(),
        expected: "small enough that the synthesis fits in memory",
    })?;
    Ok(v)
}

/// `rows` random tracks of `n` points at spacing `dx` with the spectrum `spec`, row-major.
///
/// See the module documentation for the construction and the random streams; rows are
/// synthesised in parallel on the crate's pool.
///
/// # Errors
/// n < 2, rows = 0, dx not finite and > 0, rows·n above [`SYNTH_MAX_SAMPLES`] or not fitting
/// in memory (all checked before any work; the output is allocated fallibly, so a size within
/// the limit that does not fit is an error too, not an abort).
pub fn synthesize(spec: &SelfAffineSpectrum, n: usize, dx: f64, rows: usize, seed: u64) -> Result<Vec<f64>> {
    if n < 2 {
        return Err(Error::parameter("n", n, ">= 2"));
    }
    check_positive("dx", dx)?;
    if rows == 0 {
        return Err(Error::parameter("rows", rows, ">= 1"));
    }
    if rows == 1 {
        check_length(n)?;
    }
    let total =
        rows.checked_mul(n).filter(|&t| t <= SYNTH_MAX_SAMPLES).ok_or_else(|| Error::InvalidParameter {
            name: "rows",
            value: format!("rows = {rows} with n = {n} (rows·n = {})", rows as u128 * n as u128),
            expected: "such that rows·n is at most 2^31 = 2147483648 samples per call",
        })?;
    // The largest buffers first (output, one generator per row), so that a size that does not
    // fit fails before the smaller ones are built.
    let (arg, value) = if rows == 1 { ("n", n) } else { ("rows", rows) };
    let mut out: Vec<f64> = try_vec(arg, value, total)?;
    out.resize(total, 0.0);
    let mut streams = try_vec(arg, value, rows)?;
    let df = 1.0 / (n as f64 * dx);
    let s = spec.discrete_psd(n, dx)?;
    let nyquist = if n % 2 == 0 { Some(n / 2) } else { None };
    let mut amp = try_vec("n", n, s.len())?;
    amp.extend(s.iter().enumerate().map(|(m, &v)| {
        if Some(m) == nyquist {
            (v * df).sqrt()
        } else {
            (v * df / 4.0).sqrt()
        }
    }));
    drop(s);

    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    for _ in 0..rows {
        streams.push(rng.clone());
        rng.jump();
    }
    let plan = RealFftPlanner::<f64>::new().plan_fft_inverse(n);
    let status: Result<()> = parallel::install(|| {
        out.par_chunks_mut(n).zip(streams.into_par_iter()).try_for_each_init(
            || (plan.make_input_vec(), plan.make_scratch_vec()),
            |(spectrum, scratch), (row, mut rng)| {
                spectrum[0] = Complex::new(0.0, 0.0);
                for (m, x) in spectrum.iter_mut().enumerate().skip(1) {
                    let a = amp[m];
                    *x = if Some(m) == nyquist {
                        Complex::new(a * rng.sample::<f64, _>(StandardNormal), 0.0)
                    } else {
                        let re: f64 = rng.sample(StandardNormal);
                        let im: f64 = rng.sample(StandardNormal);
                        Complex::new(a * re, a * im)
                    };
                }
                plan.process_with_scratch(spectrum, row, scratch)
                    .map_err(|e| Error::NoConvergence { method: "inverse real FFT", reason: e.to_string() })
            },
        )
    });
    status?;
    Ok(out)
}

#[cfg(test)]
#[path = "tests/synth.rs"]
mod tests;
