//! The Payne effect of filled rubber: the Kraus model (Kraus 1984, in the form of Ulmer 1996),
//! docs/model.md §3.
//!
//! With x = γ/γ_c (γ the strain amplitude, a fraction) the moduli are
//!
//! ```text
//! G′(γ) = G′_∞ + (G′_0 − G′_∞) / (1 + x^(2m))
//! G″(γ) = G″_∞ + 2 (G″_max − G″_∞) x^m / (1 + x^(2m))
//! ```
//!
//! and in relative form, r = G′_∞/G′_0 and q = G″_max/G″_∞,
//! G′/G′_0 = r + (1 − r)/(1 + x^(2m)), G″/G″_∞ = 1 + 2(q − 1)/(x^(−m) + x^m) (the second form
//! stays finite where x^(2m) overflows). A master curve measured at a reference amplitude is
//! carried to another amplitude by the ratios of these ([`Kraus::storage_factor`],
//! [`Kraus::loss_factor`]), taken as independent of frequency and temperature.

use crate::error::{Error, Result};
use crate::numerics::brent_minimize;
use crate::tolerances::{
    KRAUS_GRID_DECADES, KRAUS_GRID_LGC, KRAUS_GRID_M, KRAUS_GRID_M_RANGE, KRAUS_MIN_AMPLITUDES,
    KRAUS_M_BOUNDS, KRAUS_REFINE_ROUNDS, KRAUS_SHAPE_TOL, KRAUS_XTOL,
};

/// The Kraus model in relative form (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kraus {
    /// Characteristic amplitude γ_c (fraction), > 0.
    pub gamma_c: f64,
    /// r = G′_∞/G′_0 in (0, 1].
    pub storage_ratio: f64,
    /// q = G″_max/G″_∞ ≥ 1.
    pub loss_peak_ratio: f64,
    /// Exponent m in (0, 5].
    pub m: f64,
    /// Amplitude (fraction, ≥ 0) at which the corrected master curve was measured.
    pub reference_amplitude: f64,
}

impl Kraus {
    /// A checked model.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming the first value outside its domain.
    pub fn new(
        gamma_c: f64,
        storage_ratio: f64,
        loss_peak_ratio: f64,
        m: f64,
        reference_amplitude: f64,
    ) -> Result<Self> {
        if !(gamma_c.is_finite() && gamma_c > 0.0) {
            return Err(Error::parameter("gamma_c", gamma_c, "finite and > 0"));
        }
        if !(storage_ratio > 0.0 && storage_ratio <= 1.0) {
            return Err(Error::parameter("storage_ratio", storage_ratio, "in (0, 1]"));
        }
        if !(loss_peak_ratio.is_finite() && loss_peak_ratio >= 1.0) {
            return Err(Error::parameter("loss_peak_ratio", loss_peak_ratio, "finite and >= 1"));
        }
        if !(m > 0.0 && m <= 5.0) {
            return Err(Error::parameter("m", m, "in (0, 5]"));
        }
        if !(reference_amplitude.is_finite() && reference_amplitude >= 0.0) {
            return Err(Error::parameter("reference_amplitude", reference_amplitude, "finite and >= 0"));
        }
        Ok(Kraus { gamma_c, storage_ratio, loss_peak_ratio, m, reference_amplitude })
    }

    /// G′(γ)/G′_0, between r and 1, at an amplitude γ ≥ 0.
    pub fn storage_relative(&self, amplitude: f64) -> f64 {
        let x2m = (amplitude / self.gamma_c).powf(2.0 * self.m);
        self.storage_ratio + (1.0 - self.storage_ratio) / (1.0 + x2m)
    }

    /// G″(γ)/G″_∞, between 1 and q (reached at γ = γ_c), at an amplitude γ ≥ 0.
    pub fn loss_relative(&self, amplitude: f64) -> f64 {
        let xm = (amplitude / self.gamma_c).powf(self.m);
        1.0 + 2.0 * (self.loss_peak_ratio - 1.0) / (1.0 / xm + xm)
    }

    /// G′(γ)/G′(γ_ref): the factor on a master curve measured at the reference amplitude.
    pub fn storage_factor(&self, amplitude: f64) -> f64 {
        self.storage_relative(amplitude) / self.storage_relative(self.reference_amplitude)
    }

    /// G″(γ)/G″(γ_ref).
    pub fn loss_factor(&self, amplitude: f64) -> f64 {
        self.loss_relative(amplitude) / self.loss_relative(self.reference_amplitude)
    }
}

/// Checks strain amplitudes: finite and ≥ 0.
///
/// # Errors
/// [`Error::InvalidData`] naming the first bad value and its index.
pub fn check_amplitudes(name: &'static str, amplitude: &[f64]) -> Result<()> {
    match amplitude.iter().position(|a| !(a.is_finite() && *a >= 0.0)) {
        Some(i) => Err(Error::data(
            name,
            format!(
                "value {} at index {i}; strain amplitudes must be finite and >= 0 (a fraction: 0.01 is 1 %)",
                amplitude[i]
            ),
        )),
        None => Ok(()),
    }
}

/// A Kraus model fitted to a strain sweep, with the absolute moduli and the residuals.
#[derive(Debug, Clone, PartialEq)]
pub struct KrausFit {
    /// The relative model, referred to the reference amplitude.
    pub model: Kraus,
    /// G′_0, in the unit of the data.
    pub storage_small: f64,
    /// G′_∞.
    pub storage_large: f64,
    /// G″_∞.
    pub loss_large: f64,
    /// G″_max.
    pub loss_max: f64,
    /// rms relative residual of G′.
    pub storage_rms: f64,
    /// rms relative residual of G″.
    pub loss_rms: f64,
    /// Points fitted.
    pub n: usize,
}

/// The least-squares solution (p₀, p₁) of min Σ ((p₀ + p₁ h_i)/y_i − 1)² and its residual sum of
/// squares, by Gram–Schmidt on the two scaled columns (a QR factorisation). When the columns are
/// parallel to rounding (h constant over the sweep) the one-column solution is returned: its
/// residual is the minimum, and such a grid point is never the optimum of a Kraus-shaped sweep.
fn relative_line(h: &[f64], y: &[f64]) -> ([f64; 2], f64) {
    let a1: Vec<f64> = y.iter().map(|v| 1.0 / v).collect();
    let a2: Vec<f64> = h.iter().zip(y).map(|(h, v)| h / v).collect();
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let n1 = dot(&a1, &a1).sqrt();
    let q1: Vec<f64> = a1.iter().map(|v| v / n1).collect();
    // classical Gram–Schmidt with one re-orthogonalisation (as accurate as Householder QR)
    let mut r12 = dot(&q1, &a2);
    let mut v: Vec<f64> = a2.iter().zip(&q1).map(|(a, q)| a - r12 * q).collect();
    let again = dot(&q1, &v);
    v.iter_mut().zip(&q1).for_each(|(x, q)| *x -= again * q);
    r12 += again;
    let r22 = dot(&v, &v).sqrt();
    let b1 = q1.iter().sum::<f64>();
    let p = if r22 > 1e-12 * dot(&a2, &a2).sqrt() {
        let q2: Vec<f64> = v.iter().map(|x| x / r22).collect();
        let b2 = q2.iter().sum::<f64>();
        let p1 = b2 / r22;
        [(b1 - r12 * p1) / n1, p1]
    } else {
        [b1 / n1, 0.0]
    };
    let sse = a1.iter().zip(&a2).map(|(c1, c2)| (p[0] * c1 + p[1] * c2 - 1.0).powi(2)).sum();
    (p, sse)
}

/// The two linear sub-problems at fixed (log10 γ_c, m): (G′_∞, G′_0 − G′_∞, G″_∞,
/// G″_max − G″_∞) and the total relative residual sum of squares.
fn solve(g: &[f64], sp: &[f64], lo: &[f64], lgc: f64, m: f64) -> ([f64; 4], f64) {
    let gc = 10f64.powf(lgc);
    let (h, k): (Vec<f64>, Vec<f64>) = g
        .iter()
        .map(|&a| {
            let x = a / gc;
            let x2m = x.powf(2.0 * m);
            (1.0 / (1.0 + x2m), 2.0 / (1.0 / x.powf(m) + x.powf(m)))
        })
        .unzip();
    let (p1, s1) = relative_line(&h, sp);
    let (p2, s2) = relative_line(&k, lo);
    ([p1[0], p1[1], p2[0], p2[1]], s1 + s2)
}

/// Fits the Kraus model to a strain sweep: G′ and G″ (any one unit) at the amplitudes
/// `amplitude` (fractions, > 0) at one ω and T.
///
/// For fixed (γ_c, m) both equations are linear in their moduli, solved by least squares in
/// relative residuals; (log10 γ_c, m) is found on a grid ([`KRAUS_GRID_LGC`] × [`KRAUS_GRID_M`])
/// and refined by [`KRAUS_REFINE_ROUNDS`] rounds of coordinate-wise Brent minimisation. The
/// reference amplitude is `reference` or, by default, the smallest amplitude of the sweep.
///
/// # Errors
/// [`Error::InvalidData`]: lengths differ, a value not finite and > 0, or a fitted sweep without
/// the Kraus shape (G′ rising, G″ with a minimum); [`Error::InsufficientData`]: fewer than
/// [`KRAUS_MIN_AMPLITUDES`] distinct amplitudes; [`Error::InvalidParameter`]: a bad `reference`.
pub fn fit_kraus(
    amplitude: &[f64],
    storage: &[f64],
    loss: &[f64],
    reference: Option<f64>,
) -> Result<KrausFit> {
    check_amplitudes("amplitude", amplitude)?;
    if amplitude.len() != storage.len() || amplitude.len() != loss.len() {
        return Err(Error::data(
            "amplitude, storage, loss",
            format!("lengths {}, {}, {} differ", amplitude.len(), storage.len(), loss.len()),
        ));
    }
    for (name, v) in [("amplitude", amplitude), ("storage", storage), ("loss", loss)] {
        if let Some(i) = v.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
            return Err(Error::data(name, format!("value {} at index {i}; must be > 0", v[i])));
        }
    }
    let mut distinct = amplitude.to_vec();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    if distinct.len() < KRAUS_MIN_AMPLITUDES {
        return Err(Error::insufficient(
            "amplitude",
            format!("{} distinct amplitudes; the Kraus fit needs >= {KRAUS_MIN_AMPLITUDES}", distinct.len()),
        ));
    }
    let (gmin, gmax) = (distinct[0], distinct[distinct.len() - 1]);
    let reference = reference.unwrap_or(gmin);
    // Only ratios matter: fit the moduli divided by their largest value (any unit, 1e-300 to
    // 1e300, without under- or overflow), and scale the fitted moduli back.
    let largest = |v: &[f64]| v.iter().fold(0.0f64, |a, &b| a.max(b));
    let (s_scale, l_scale) = (largest(storage), largest(loss));
    let storage: Vec<f64> = storage.iter().map(|v| v / s_scale).collect();
    let loss: Vec<f64> = loss.iter().map(|v| v / l_scale).collect();
    let (storage, loss) = (&storage[..], &loss[..]);
    let cost = |lgc: f64, m: f64| solve(amplitude, storage, loss, lgc, m).1;
    let node = |lo: f64, hi: f64, n: usize, i: usize| lo + (hi - lo) * i as f64 / (n - 1) as f64;
    let (a0, a1) = (gmin.log10() - KRAUS_GRID_DECADES, gmax.log10() + KRAUS_GRID_DECADES);
    let (m0, m1) = KRAUS_GRID_M_RANGE;
    let (mut lgc, mut m, mut best) = (a0, m0, f64::INFINITY);
    for i in 0..KRAUS_GRID_LGC {
        for j in 0..KRAUS_GRID_M {
            let (a, b) = (node(a0, a1, KRAUS_GRID_LGC, i), node(m0, m1, KRAUS_GRID_M, j));
            let c = cost(a, b);
            if c < best {
                (lgc, m, best) = (a, b, c);
            }
        }
    }
    let mut da = (a1 - a0) / (KRAUS_GRID_LGC - 1) as f64;
    let mut dm = (m1 - m0) / (KRAUS_GRID_M - 1) as f64;
    for _ in 0..KRAUS_REFINE_ROUNDS {
        lgc = brent_minimize(|x| cost(x, m), lgc - da, lgc + da, KRAUS_XTOL)?.0;
        let (lo_m, hi_m) = ((m - dm).max(KRAUS_M_BOUNDS.0), (m + dm).min(KRAUS_M_BOUNDS.1));
        m = brent_minimize(|x| cost(lgc, x), lo_m, hi_m, KRAUS_XTOL)?.0;
        da /= 3.0;
        dm /= 3.0;
    }
    let ([ginf, b, cc, d], _) = solve(amplitude, storage, loss, lgc, m);
    let (g0, lmax) = (ginf + b, cc + d);
    let tol = KRAUS_SHAPE_TOL;
    if !(g0 > 0.0 && ginf > 0.0 && ginf <= g0 * (1.0 + tol) && cc > 0.0 && lmax >= cc * (1.0 - tol)) {
        return Err(Error::data(
            "storage, loss",
            format!(
                "the sweep does not have the Kraus shape (G′ falling to a plateau, G″ with a maximum): \
                 fitted G′_0 = {g0:.4e}, G′_∞ = {ginf:.4e}, G″_∞ = {cc:.4e}, G″_max = {lmax:.4e}"
            ),
        ));
    }
    let model = Kraus::new(10f64.powf(lgc), (ginf / g0).min(1.0), (lmax / cc).max(1.0), m, reference)?;
    let n = amplitude.len();
    let rel = Kraus { reference_amplitude: 0.0, ..model };
    let rms = |f: &dyn Fn(f64) -> f64, data: &[f64]| {
        (amplitude.iter().zip(data).map(|(&a, &y)| (f(a) / y - 1.0).powi(2)).sum::<f64>() / n as f64).sqrt()
    };
    let storage_rms = rms(&|a| g0 * rel.storage_relative(a), storage);
    let loss_rms = rms(&|a| cc * rel.loss_relative(a), loss);
    Ok(KrausFit {
        model,
        storage_small: g0 * s_scale,
        storage_large: ginf * s_scale,
        loss_large: cc * l_scale,
        loss_max: lmax * l_scale,
        storage_rms,
        loss_rms,
        n,
    })
}

#[cfg(test)]
#[path = "tests/payne.rs"]
mod tests;
