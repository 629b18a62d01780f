//! The brush model with any tabulated local friction law, integrated over the patch
//! (docs/model.md §6, "beyond the paper").
//!
//! The local law is given on pressure nodes p_j (Pa) as ln μ_k(p_j) (kinetic, the sliding
//! stress is μ_k(p) p) and ln μ_st(p_j) (static, the stick limit is μ_st(p) p), either once for
//! all slips or one row per slip (a law that depends on the sliding velocity v_s = S v_x is
//! sampled at each slip's v_s by the caller). Between the nodes ln μ is interpolated over ln p
//! by PCHIP ([`crate::material::Pchip`]: monotone, through the nodes, exact for a power law);
//! below the lowest node it is continued as the power law of the end slope (the straight line
//! in log–log). The nodes must reach p_m, the largest pressure of the patch.
//!
//! Per slip S (x = ξ/l, p(x) = 4 p_m x(1 − x), K = k_x l/p_m, S_a = S/(1 − S)):
//!
//! * **Breakaway**: a bristle entering at x = 0 sticks until its stress K S_a x p_m first
//!   reaches the static limit μ_st(p(x)) p(x), i.e. α_a is the first root of
//!   H(x) = ln μ_st(p(x)) + ln(4(1 − x)) − ln(K S_a). H is scanned on
//!   [`GENERAL_SCAN_POINTS`] points uniform in t = ln(x/(1 − x)) on ±[`GENERAL_SCAN_LOGIT`],
//!   the first sign change refined by the Illinois method to [`GENERAL_ROOT_TTOL`]; a root
//!   below the first point is bracketed in ln x down to [`GENERAL_MIN_LN_X`] (below: full
//!   sliding). A first crossing that enters and leaves within one scan cell is not seen.
//! * **Force**: μ = F_x/F_z = 3 μ_st(p(α_a)) α_a² (1 − α_a) + (3/2) ∫_{α_a}^1 μ_k(p(x)) 4x(1 − x) dx
//!   (Eqs. 24–27 with the stick term K S_a α_a²·3/4 rewritten by the breakaway condition, so
//!   that it stays finite at S = 1). The integral is by tanh–sinh quadrature in x = α_a + α_s y
//!   (step [`GENERAL_DE_STEP`], |τ| ≤ [`GENERAL_DE_TMAX`]), which converges exponentially
//!   despite the (1 − x)^(1−n) end behaviour of a power law.
//!
//! For μ_k = μ_0 (p/p_m)^(−n), μ_st = μ_s (p/p_m)^(−n) this is the model of
//! [`crate::tire::brush`]; the tests check the two against each other.

use rayon::prelude::*;

use crate::error::{check_positive, Error, Result};
use crate::material::Pchip;
use crate::numerics::brent_minimize;
use crate::parallel;
use crate::readings::{StaticLaw, TIRE_STATIC_FIT_DECADES, TIRE_STATIC_MAX_EXPONENT};
pub use crate::tire::Geometry;
use crate::tire::{adhesional_slip, check_slips, Curve, Peak};
use crate::tolerances::{
    GENERAL_DE_STEP, GENERAL_DE_TMAX, GENERAL_MIN_LN_X, GENERAL_PM_COVER_RTOL, GENERAL_ROOT_MAX_ITER,
    GENERAL_ROOT_TTOL, GENERAL_SCAN_LOGIT, GENERAL_SCAN_POINTS,
};

/// One row of the local law: ln μ_k and ln μ_st over ln p.
struct Law {
    kinetic: Pchip,
    stat: Pchip,
}

impl Law {
    fn new(ln_p: &[f64], ln_mu_kinetic: &[f64], ln_mu_static: &[f64]) -> Result<Self> {
        Ok(Law {
            kinetic: Pchip::new("pressure", ln_p.to_vec(), "mu", ln_mu_kinetic.to_vec())?,
            stat: Pchip::new("pressure", ln_p.to_vec(), "mu_static", ln_mu_static.to_vec())?,
        })
    }
}

/// Tanh–sinh nodes y in (0, 1) with 1 − y and weights, for ∫₀¹ f(y) dy.
fn de_nodes() -> Vec<(f64, f64, f64)> {
    let h = GENERAL_DE_STEP;
    let m = (GENERAL_DE_TMAX / h).round() as i64;
    (-m..=m)
        .map(|k| {
            let tau = k as f64 * h;
            let s = std::f64::consts::FRAC_PI_2 * tau.sinh();
            let y = 1.0 / (1.0 + (-2.0 * s).exp());
            let ym = 1.0 / (1.0 + (2.0 * s).exp());
            let c = s.cosh();
            let w = h * std::f64::consts::FRAC_PI_2 * tau.cosh() / (2.0 * c * c);
            (y, ym, w)
        })
        .collect()
}

/// The per-slip solver: the law, the patch constants and the quadrature nodes.
struct Solver<'a> {
    ln_4pm: f64,
    ln_k: f64,
    nodes: &'a [(f64, f64, f64)],
    scan: &'a [(f64, f64, f64)],
}

impl Solver<'_> {
    /// H at (ln x, ln(1 − x)) for ln(K S_a) = `ln_ksa`.
    #[inline]
    fn h(&self, law: &Law, ln_x: f64, ln_1mx: f64, ln_ksa: f64) -> f64 {
        let (lmu, _) = law.stat.eval_linear_ends(self.ln_4pm + ln_x + ln_1mx);
        lmu + 4f64.ln() + ln_1mx - ln_ksa
    }

    /// ln x and ln(1 − x) at logit t.
    #[inline]
    fn logs(t: f64) -> (f64, f64) {
        (-(-t).exp().ln_1p(), -t.exp().ln_1p())
    }

    /// The first root of H in t between `a` (H > 0) and `b` (H ≤ 0), Illinois method.
    fn refine(
        &self,
        law: &Law,
        ln_ksa: f64,
        mut a: f64,
        mut fa: f64,
        mut b: f64,
        mut fb: f64,
    ) -> Result<f64> {
        let mut side = 0i8;
        for _ in 0..GENERAL_ROOT_MAX_ITER {
            if (b - a).abs() <= GENERAL_ROOT_TTOL * a.abs().max(b.abs()).max(1.0) {
                return Ok(0.5 * (a + b));
            }
            let mut c = (a * fb - b * fa) / (fb - fa);
            if !(c > a.min(b) && c < a.max(b)) {
                c = 0.5 * (a + b);
            }
            let (lx, l1) = Self::logs(c);
            let fc = self.h(law, lx, l1, ln_ksa);
            if fc > 0.0 {
                a = c;
                fa = fc;
                if side == 1 {
                    fb *= 0.5;
                }
                side = 1;
            } else {
                b = c;
                fb = fc;
                if side == -1 {
                    fa *= 0.5;
                }
                side = -1;
            }
        }
        Err(Error::NoConvergence {
            method: "general brush breakaway (Illinois)",
            reason: format!("bracket [{a}, {b}] in ln(x/(1 − x)) after {GENERAL_ROOT_MAX_ITER} steps"),
        })
    }

    /// (α_a, α_s, stick term of μ) for S_a in (0, ∞): the stick term is (3/4) K S_a α_a²,
    /// written 3 μ_st(p(α_a)) α_a² α_s at a breakaway point.
    fn breakaway(&self, law: &Law, sa: f64) -> Result<(f64, f64, f64)> {
        let ln_ksa = self.ln_k + sa.ln();
        let mut prev: Option<(f64, f64)> = None;
        let mut crossing = None;
        for &(t, lx, l1) in self.scan {
            let f = self.h(law, lx, l1, ln_ksa);
            if f <= 0.0 {
                crossing = Some((t, f));
                break;
            }
            prev = Some((t, f));
        }
        let t = match (prev, crossing) {
            // H > 0 on the whole scan: the static limit exceeds the stick stress up to the
            // trailing edge (a law rising faster than 1/p at low pressure): all of it sticks.
            (_, None) => return Ok((1.0, 0.0, 0.75 * ln_ksa.exp())),
            (Some((a, fa)), Some((b, fb))) => self.refine(law, ln_ksa, a, fa, b, fb)?,
            (None, Some((b, fb))) => {
                // Below the scan: bisect in ln x (here x ≈ e^(ln x), ln(1 − x) ≈ −x ≈ 0).
                let hx = |lx: f64| self.h(law, lx, -lx.exp(), ln_ksa);
                let (mut lo, mut hi) = (GENERAL_MIN_LN_X, Self::logs(b).0);
                if hx(lo) <= 0.0 {
                    return Ok((0.0, 1.0, 0.0)); // full sliding
                }
                let _ = fb;
                while hi - lo > GENERAL_ROOT_TTOL * lo.abs() {
                    let mid = 0.5 * (lo + hi);
                    if hx(mid) > 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let lx = 0.5 * (lo + hi);
                let x = lx.exp();
                let (lm, _) = law.stat.eval_linear_ends(self.ln_4pm + lx - x);
                return Ok((x, 1.0 - x, 3.0 * lm.exp() * x * x * (1.0 - x)));
            }
        };
        let (lx, l1) = Self::logs(t);
        let (a, s) = (lx.exp(), l1.exp());
        let (lm, _) = law.stat.eval_linear_ends(self.ln_4pm + lx + l1);
        Ok((a, s, 3.0 * lm.exp() * a * a * s))
    }

    /// (3/2) ∫_{α_a}^1 μ_k(p(x)) 4x(1 − x) dx with α_s = 1 − α_a.
    fn sliding(&self, law: &Law, adhesion: f64, sliding: f64) -> f64 {
        if sliding <= 0.0 {
            return 0.0;
        }
        let mut sum = 0.0;
        for &(y, ym, w) in self.nodes {
            if w == 0.0 {
                continue;
            }
            let x = adhesion + sliding * y;
            let xm = sliding * ym;
            if x <= 0.0 || xm <= 0.0 {
                continue;
            }
            let q = 4.0 * x * xm;
            let (lmu, _) = law.kinetic.eval_linear_ends(self.ln_4pm + x.ln() + xm.ln());
            sum += w * lmu.exp() * q;
        }
        1.5 * sliding * sum
    }

    fn at(&self, law: &Law, slip: f64) -> Result<(f64, f64, f64)> {
        if slip <= 0.0 {
            return Ok((0.0, 1.0, 0.0));
        }
        let (adhesion, sliding, stick) =
            if slip >= 1.0 { (0.0, 1.0, 0.0) } else { self.breakaway(law, adhesional_slip(slip))? };
        Ok((stick + self.sliding(law, adhesion, sliding), adhesion, sliding))
    }
}

/// ln μ_st on the pressure nodes from ln μ_k by the static-law reading ([`StaticLaw`]):
/// `ln_mu_kinetic` is rows × `ln_p.len()` row-major, each row's last column at p = p_m; the
/// result has the same layout. The one place where that choice is applied.
///
/// # Errors
/// [`Error::InvalidData`] for fewer than 2 nodes, or values that do not fill whole rows.
pub fn static_law(ln_p: &[f64], ln_mu_kinetic: &[f64], mu_s: f64, rule: StaticLaw) -> Result<Vec<f64>> {
    let np = ln_p.len();
    if np < 2 || ln_mu_kinetic.len() % np != 0 {
        return Err(Error::data(
            "mu",
            format!("{} values on {np} pressure nodes (at least 2 nodes, whole rows)", ln_mu_kinetic.len()),
        ));
    }
    let ln_mu_s = mu_s.ln();
    let top = ln_p[np - 1];
    let x: Vec<f64> = ln_p.iter().map(|l| l - top).collect();
    // the top decade, or the whole table where its nodes start higher
    let x_fit = (-TIRE_STATIC_FIT_DECADES * std::f64::consts::LN_10).max(x[0]);
    let j = x.partition_point(|&v| v < x_fit).min(np - 1);
    let mut out = Vec::with_capacity(ln_mu_kinetic.len());
    for row in ln_mu_kinetic.chunks_exact(np) {
        let end = row[np - 1];
        match rule {
            StaticLaw::Scaled => out.extend(row.iter().map(|l| ln_mu_s + l - end)),
            StaticLaw::LoadExponent => {
                // the secant of ln μ over the top decade (linear in log–log between nodes)
                let at_fit = if (x[j] - x_fit).abs() < 1e-9 || j == 0 {
                    row[j]
                } else {
                    let w = (x_fit - x[j - 1]) / (x[j] - x[j - 1]);
                    (1.0 - w) * row[j - 1] + w * row[j]
                };
                let n = ((end - at_fit) / x_fit).clamp(0.0, TIRE_STATIC_MAX_EXPONENT);
                out.extend(x.iter().map(|xi| ln_mu_s - n * xi));
            }
        }
    }
    Ok(out)
}

/// Refuses a law that falls as p^(−e), e ≥ 1, over its lowest two nodes: below them it is
/// continued as that power law, and the sliding stress μ p ∝ p^(1−e) would give the patch edges
/// an unbounded share of the force (the power-law tire refuses n ≥ 1 alike).
///
/// # Errors
/// [`Error::InvalidData`] naming the steepest such slope.
pub fn check_end_slope(ln_p: &[f64], ln_mu_kinetic: &[f64]) -> Result<()> {
    let np = ln_p.len();
    if np < 2 {
        return Ok(());
    }
    let worst = ln_mu_kinetic
        .chunks_exact(np)
        .map(|r| (r[1] - r[0]) / (ln_p[1] - ln_p[0]))
        .fold(f64::INFINITY, f64::min);
    if worst <= -1.0 {
        return Err(Error::data(
            "mu",
            format!(
                "the law falls as p^({worst:.3}) at its lowest pressures; its continuation below them \
                 needs an exponent > −1 (the sliding force would not be finite)"
            ),
        ));
    }
    Ok(())
}

/// μ(S) of a general law given by its kinetic coefficient alone: the end slope checked
/// ([`check_end_slope`]), the static law derived by `rule` ([`static_law`]), then
/// [`curve_tabulated`].
///
/// # Errors
/// Those of the three.
pub fn curve_general(
    geometry: &Geometry,
    ln_p: &[f64],
    ln_mu_kinetic: &[f64],
    rows: usize,
    mu_s: f64,
    rule: StaticLaw,
    slip: &[f64],
) -> Result<Curve> {
    check_positive("mu_s", mu_s)?;
    check_end_slope(ln_p, ln_mu_kinetic)?;
    let ln_mu_static = static_law(ln_p, ln_mu_kinetic, mu_s, rule)?;
    curve_tabulated(geometry, ln_p, ln_mu_kinetic, &ln_mu_static, rows, slip)
}

/// μ, α_a and α_s at some slips: what [`peak_numerical`] needs of a curve.
pub type CurveParts = (Vec<f64>, Vec<f64>, Vec<f64>);

/// The maximum of μ(S) of any curve, found numerically: μ on `points` slips (half uniform on
/// [0, 1], half log-spaced from 1e-4, merged), the best refined by Brent's method on its
/// neighbours to `xtol` in S. `interior` is false when the maximum is at S = 1; the critical slip
/// is the first grid slip below 1 with α_a = 0, if any.
///
/// A tolerance below what a double resolves near the peak (4ε) is taken as 4ε.
///
/// # Errors
/// `points` outside [8, 10⁶] or `xtol` outside (0, 0.01]; the curve's own errors.
pub fn peak_numerical(
    mut curve: impl FnMut(&[f64]) -> Result<CurveParts>,
    points: i64,
    xtol: f64,
) -> Result<Peak> {
    if !(8..=1_000_000).contains(&points) {
        return Err(Error::parameter("points", points, "an integer in [8, 1000000]"));
    }
    if !(xtol > 0.0 && xtol <= 0.01) {
        return Err(Error::parameter("xtol", xtol, "in (0, 0.01]"));
    }
    let xtol = xtol.max(4.0 * f64::EPSILON);
    let points = points as usize;
    // the curve must give one value of each part per slip (it is the caller's)
    let mut curve = |s: &[f64]| -> Result<CurveParts> {
        let parts = curve(s)?;
        if parts.0.len() != s.len() || parts.1.len() != s.len() || parts.2.len() != s.len() {
            return Err(Error::data("curve", format!("parts of another length than the {} slips", s.len())));
        }
        Ok(parts)
    };
    let (nu, ng) = (points / 2, points - points / 2);
    let mut grid: Vec<f64> = (0..nu).map(|i| i as f64 / (nu - 1) as f64).collect();
    grid.extend((0..ng).map(|i| 10f64.powf(-4.0 + 4.0 * i as f64 / (ng - 1) as f64)));
    grid.sort_by(f64::total_cmp);
    grid.dedup();
    let (mu, adhesion, _) = curve(&grid)?;
    let (mut i, mut best) = (0, f64::NEG_INFINITY);
    for (k, &m) in mu.iter().enumerate() {
        if m > best {
            (i, best) = (k, m);
        }
    }
    let critical_slip = adhesion.iter().position(|&a| a == 0.0).map(|k| grid[k]).filter(|&s| s < 1.0);
    let (lo, hi) = (grid[i.saturating_sub(1)], grid[(i + 1).min(grid.len() - 1)]);
    let mut failure = None;
    let (x, neg) = brent_minimize(
        |s| match curve(&[s]) {
            Ok((m, _, _)) => -m[0],
            Err(e) => {
                failure.get_or_insert(e);
                f64::NAN
            }
        },
        lo,
        hi,
        xtol,
    )?;
    if let Some(e) = failure {
        return Err(e);
    }
    let (best_mu, best_s) = if (-neg, x) > (best, grid[i]) { (-neg, x) } else { (best, grid[i]) };
    let (_, aa, as_) = curve(&[best_s])?;
    let last = mu.last().copied().unwrap_or(f64::NAN);
    Ok(Peak {
        slip: best_s,
        mu: best_mu,
        adhesion_ratio: aa[0],
        sliding_ratio: as_[0],
        interior: best_s < 1.0 && best_mu > last,
        critical_slip,
    })
}

/// μ(S) and its parts for a tabulated local law, in parallel over slips.
///
/// `ln_p` (strictly increasing, reaching ln p_m within [`GENERAL_PM_COVER_RTOL`]) are the nodes;
/// `ln_mu_kinetic` and `ln_mu_static` are `rows × ln_p.len()` row-major, `rows` 1 (one law for
/// all slips) or `slip.len()` (row i for slip i).
///
/// # Errors
/// [`Error::InvalidData`] for slips outside [0, 1], non-finite or non-increasing nodes, a table
/// that does not reach p_m, or shapes that do not match; [`Error::NoConvergence`] if a breakaway
/// refinement failed (not observed).
pub fn curve_tabulated(
    geometry: &Geometry,
    ln_p: &[f64],
    ln_mu_kinetic: &[f64],
    ln_mu_static: &[f64],
    rows: usize,
    slip: &[f64],
) -> Result<Curve> {
    check_slips("slip", slip)?;
    let np = ln_p.len();
    if rows != 1 && rows != slip.len() {
        return Err(Error::data(
            "mu",
            format!("{rows} rows of the law for {} slips (need 1 or one per slip)", slip.len()),
        ));
    }
    for (name, v) in [("mu", ln_mu_kinetic), ("mu_static", ln_mu_static)] {
        if Some(v.len()) != rows.checked_mul(np) {
            return Err(Error::data(
                name,
                format!("{} values do not fill {rows} rows of {np} pressures", v.len()),
            ));
        }
    }
    let pm = geometry.peak_pressure();
    let top = ln_p.last().copied().unwrap_or(f64::NEG_INFINITY);
    if top.is_nan() || top < pm.ln() - GENERAL_PM_COVER_RTOL {
        return Err(Error::data(
            "pressure",
            format!("the table ends at {} Pa, below the peak pressure p_m = {pm} Pa of the patch", top.exp()),
        ));
    }
    // Validate every row up front (Pchip checks finiteness and order), before the work.
    let shared = if rows == 1 { Some(Law::new(ln_p, ln_mu_kinetic, ln_mu_static)?) } else { None };
    if rows > 1 {
        for (name, v) in [("mu", ln_mu_kinetic), ("mu_static", ln_mu_static)] {
            if let Some(i) = v.iter().position(|v| !v.is_finite()) {
                return Err(Error::data(name, format!("log value {} at flat index {i} is not finite", v[i])));
            }
        }
        Law::new(ln_p, &ln_mu_kinetic[..np], &ln_mu_static[..np])?;
    }
    let nodes = de_nodes();
    let t_max = GENERAL_SCAN_LOGIT;
    let m = GENERAL_SCAN_POINTS;
    let scan: Vec<(f64, f64, f64)> = (0..m)
        .map(|k| {
            let t = -t_max + 2.0 * t_max * k as f64 / (m - 1) as f64;
            let (lx, l1) = Solver::logs(t);
            (t, lx, l1)
        })
        .collect();
    let solver =
        Solver { ln_4pm: (4.0 * pm).ln(), ln_k: geometry.stiffness_ratio().ln(), nodes: &nodes, scan: &scan };
    let mut out = Curve::zeros(slip.len());
    let fz = geometry.load;
    parallel::install(|| {
        (
            out.mu.par_iter_mut(),
            out.force.par_iter_mut(),
            out.adhesion_ratio.par_iter_mut(),
            out.sliding_ratio.par_iter_mut(),
            out.adhesional_slip.par_iter_mut(),
        )
            .into_par_iter()
            .enumerate()
            .with_min_len(8)
            .try_for_each(|(i, (mu, f, aa, as_, sa))| {
                let own;
                let law = match &shared {
                    Some(l) => l,
                    None => {
                        let r = i * np..(i + 1) * np;
                        own = Law::new(ln_p, &ln_mu_kinetic[r.clone()], &ln_mu_static[r])?;
                        &own
                    }
                };
                let (m, a, s) = solver.at(law, slip[i])?;
                *mu = m;
                *f = m * fz;
                *aa = a;
                *as_ = s;
                *sa = adhesional_slip(slip[i]);
                Ok(())
            })
    })?;
    Ok(out)
}

#[cfg(test)]
#[path = "tests/general.rs"]
mod tests;
