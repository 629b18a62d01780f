//! Raw isotherms shifted into a master curve by time–temperature superposition (docs/model.md §7).
//!
//! A temperature–frequency sweep gives G′, G″ over a few decades of ω at each of several
//! temperatures. With G*(ω, T) = b_T G*(ω a_T, T_ref), each isotherm is a piece of the master
//! curve at T_ref, moved by log10 a_T along log ω (and by log10 b_T along log G). The method
//! here, [`shift_isotherms`]:
//!
//! 1. **Isotherms.** Points are grouped by temperature: sorted, a gap above the tolerance starts
//!    a new isotherm, whose temperature is the mean of its points. Within an isotherm the
//!    frequencies must be strictly monotone in the order given.
//! 2. **Pairwise shifts, outward from T_ref.** The isotherm nearest T_ref is the anchor; each
//!    other isotherm B is shifted against its neighbour A on the side of the anchor, already
//!    placed: the horizontal shift δ (decades) minimises the mean squared mismatch over the
//!    overlap of the logarithm of the quantity chosen by [`Criterion`] (G′, G″ or both),
//!
//!    ```text
//!    M(δ) = mean over the overlap of (log G_B(x − δ) − log G_A(x))²,
//!    ```
//!
//!    each curve's own points compared with the other's log–log PCHIP interpolant (both ways:
//!    the points of B inside A's range, and those of A inside B's shifted range), over shifts
//!    that leave an overlap of at least `min_overlap` decades: a scan in steps of
//!    [`ISOTHERM_SHIFT_SCAN_STEP`] and Brent's refinement around the best. Then
//!    log10 a_T(B) = log10 a_T(A) + δ. This is the pairwise least-squares superposition of the
//!    literature (J. D. Ferry, *Viscoelastic Properties of Polymers*, 3rd ed., Wiley 1980,
//!    ch. 11; a closed-form overlap criterion of the same kind is M. Gergesova, B. Zupančič,
//!    I. Saprunov & I. Emri, "The closed form t-T-P shifting (CFS) algorithm", J. Rheol. 55
//!    (2011) 1–16); pyvisco fits power laws to E′ alone and intersects them. Superposing G′
//!    alone is the usual choice: below T_g, G″ often carries a secondary relaxation that does
//!    not shift with the main one (the shared pyvisco sweep: its glassy E″ isotherms coincide
//!    unshifted while E′ needs two decades per 7.5 K).
//! 3. **Vertical shift** ([`Vertical`]): none; the Rouse/entropic factor b_T = T/T_ref (kelvin,
//!    density taken constant: Ferry ch. 11, b_T = Tρ/(T_ref ρ_ref)), applied before the
//!    horizontal matching; or fitted: then δ superposes log tan δ = log G″ − log G′, which no
//!    vertical factor changes (fitting both on G′ is degenerate where log G′ is straight in
//!    log ω), and log b_T is the mean residual of log G′ and log G″ at that δ.
//! 4. **Reference.** The anchor-relative shifts are tabulated over the isotherm temperatures
//!    and referred to T_ref by PCHIP interpolation ([`Shift::with_reference`]): T_ref must lie
//!    within the isotherms' temperatures, and need not be one of them.
//! 5. **Merge.** All points at their reduced frequencies log ω + log a_T (moduli divided by b_T)
//!    are sorted; points of overlapping isotherms that fall within `merge_decades` of the first
//!    point of a bin are averaged in log ω, log G′, log G″ (geometric means), so that the merged
//!    table is strictly increasing in ω and does not zigzag where isotherms overlap.

use super::prony::Prony;
use super::shift::{Shift, ZERO_CELSIUS_IN_KELVIN};
use super::table::Pchip;
use super::{MasterCurve, Source};
use crate::error::{Error, Result};
use crate::tolerances::{
    FREQUENCY_DUPLICATE_RTOL, ISOTHERM_MIN_POINTS, ISOTHERM_SHIFT_SCAN_STEP, ISOTHERM_SHIFT_XTOL,
};

/// The vertical shift b_T of the isotherms.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Vertical {
    /// b_T = 1.
    None,
    /// b_T = T/T_ref in kelvin (entropic elasticity at constant density).
    Temperature,
    /// b_T fitted pairwise with the horizontal shift.
    Fit,
}

impl Vertical {
    /// "none", "temperature" or "fit".
    pub fn parse(name: &str) -> Result<Self> {
        Ok(match name {
            "none" => Vertical::None,
            "temperature" => Vertical::Temperature,
            "fit" => Vertical::Fit,
            _ => {
                return Err(Error::parameter(
                    "vertical",
                    format!("{name:?}"),
                    "\"none\", \"temperature\" or \"fit\"",
                ))
            }
        })
    }
}

/// Options of [`shift_isotherms`].
#[derive(Debug, Clone, PartialEq)]
pub struct IsothermOptions {
    /// Vertical shift.
    pub vertical: Vertical,
    /// What the horizontal shift superposes (with [`Vertical::Fit`]: tan δ whatever this says).
    pub shift_on: Criterion,
    /// Temperature tolerance (K): see [`crate::tolerances::ISOTHERM_TEMPERATURE_TOLERANCE`].
    pub temperature_tolerance: f64,
    /// Least overlap of neighbouring isotherms (decades of ω).
    pub min_overlap: f64,
    /// Bin width of the merge (decades, ≥ 0; 0 merges only coincident frequencies).
    pub merge_decades: f64,
}

/// The result of [`shift_isotherms`]: per isotherm (in increasing temperature) and the merged
/// master curve at T_ref.
#[derive(Debug, Clone, PartialEq)]
pub struct ShiftedIsotherms {
    /// Mean temperature of each isotherm (°C), increasing.
    pub temperature: Vec<f64>,
    /// Points in each isotherm.
    pub counts: Vec<usize>,
    /// log10 a_T of each isotherm, referred to T_ref.
    pub log_at: Vec<f64>,
    /// log10 b_T of each isotherm (0 without vertical shift).
    pub log_bt: Vec<f64>,
    /// RMS mismatch (decades of the superposed quantity) of each isotherm with its neighbour towards
    /// the anchor at the shift found; 0 for the anchor.
    pub mismatch: Vec<f64>,
    /// Overlap (decades of ω) with that neighbour; 0 for the anchor.
    pub overlap: Vec<f64>,
    /// Index of the anchor isotherm (nearest T_ref).
    pub anchor: usize,
    /// Merged reduced angular frequencies (rad/s at T_ref), strictly increasing.
    pub omega: Vec<f64>,
    /// Merged G′ at T_ref (Pa, divided by b_T).
    pub storage: Vec<f64>,
    /// Merged G″ at T_ref (Pa).
    pub loss: Vec<f64>,
    /// Raw points averaged into each merged point.
    pub merged: Vec<usize>,
}

/// One isotherm in log10: ω ascending, with its PCHIP interpolants.
struct Iso {
    lw: Vec<f64>,
    lgp: Vec<f64>,
    lgpp: Vec<f64>,
    pgp: Pchip,
    pgpp: Pchip,
}

impl Iso {
    fn range(&self) -> (f64, f64) {
        (self.lw[0], self.lw[self.lw.len() - 1])
    }
}

/// What the horizontal shift superposes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Criterion {
    /// log G′ only (as pyvisco and instrument software usually do).
    Storage,
    /// log G″ only.
    Loss,
    /// log G′ and log G″ together, equally weighted.
    Both,
    /// log tan δ = log G″ − log G′, independent of any vertical shift (used when b_T is fitted).
    TanDelta,
}

impl Criterion {
    /// "storage", "loss" or "both" (tan δ is chosen by the vertical fit, not by name).
    pub fn parse(name: &str) -> Result<Self> {
        Ok(match name {
            "storage" => Criterion::Storage,
            "loss" => Criterion::Loss,
            "both" => Criterion::Both,
            _ => {
                return Err(Error::parameter(
                    "shift_on",
                    format!("{name:?}"),
                    "\"storage\", \"loss\" or \"both\"",
                ))
            }
        })
    }
}

/// Residuals log G_B − log G_A of the quantities of `c` at relative shift δ of B, with the
/// known vertical offsets `va`, `vb` (log10 b_T) subtracted; into `out`.
#[allow(clippy::too_many_arguments)]
fn pair_residuals(a: &Iso, b: &Iso, delta: f64, va: f64, vb: f64, c: Criterion, out: &mut Vec<f64>) {
    out.clear();
    let (alo, ahi) = a.range();
    let (blo, bhi) = b.range();
    let mut push = |gp_b: f64, gpp_b: f64, gp_a: f64, gpp_a: f64| match c {
        Criterion::Storage => out.push((gp_b - vb) - (gp_a - va)),
        Criterion::Loss => out.push((gpp_b - vb) - (gpp_a - va)),
        Criterion::Both => {
            out.push((gp_b - vb) - (gp_a - va));
            out.push((gpp_b - vb) - (gpp_a - va));
        }
        Criterion::TanDelta => out.push((gpp_b - gp_b) - (gpp_a - gp_a)),
    };
    for k in 0..b.lw.len() {
        let x = b.lw[k] + delta;
        if x >= alo && x <= ahi {
            push(b.lgp[k], b.lgpp[k], a.pgp.eval(x), a.pgpp.eval(x));
        }
    }
    for k in 0..a.lw.len() {
        let x = a.lw[k] - delta;
        if x >= blo && x <= bhi {
            push(b.pgp.eval(x), b.pgpp.eval(x), a.lgp[k], a.lgpp[k]);
        }
    }
}

/// Mean squared mismatch of `c` at δ.
fn mismatch(a: &Iso, b: &Iso, delta: f64, va: f64, vb: f64, c: Criterion, buf: &mut Vec<f64>) -> f64 {
    pair_residuals(a, b, delta, va, vb, c, buf);
    if buf.is_empty() {
        return f64::INFINITY;
    }
    buf.iter().map(|r| r * r).sum::<f64>() / buf.len() as f64
}

/// The vertical offset of B relative to A that best superposes log G′ and log G″ at δ: the
/// mean of their residuals.
fn vertical_offset(a: &Iso, b: &Iso, delta: f64, buf: &mut Vec<f64>) -> f64 {
    pair_residuals(a, b, delta, 0.0, 0.0, Criterion::Both, buf);
    if buf.is_empty() {
        0.0
    } else {
        buf.iter().sum::<f64>() / buf.len() as f64
    }
}

fn overlap(a: &Iso, b: &Iso, delta: f64) -> f64 {
    let (alo, ahi) = a.range();
    let (blo, bhi) = b.range();
    ahi.min(bhi + delta) - alo.max(blo + delta)
}

/// The shift δ of B against A by the criterion `c`, with its rms mismatch.
fn pair_shift(
    a: &Iso,
    b: &Iso,
    va: f64,
    vb: f64,
    c: Criterion,
    min_overlap: f64,
    t: (f64, f64),
) -> Result<(f64, f64)> {
    let (alo, ahi) = a.range();
    let (blo, bhi) = b.range();
    let (lo, hi) = (alo - bhi + min_overlap, ahi - blo - min_overlap);
    if hi.is_nan() || lo.is_nan() || hi < lo {
        return Err(Error::insufficient(
            "frequency",
            format!(
                "the isotherms at {:.4} °C and {:.4} °C span {:.3} and {:.3} decades: too short for an \
                 overlap of min_overlap = {min_overlap} decades",
                t.0,
                t.1,
                ahi - alo,
                bhi - blo
            ),
        ));
    }
    let mut buf = Vec::new();
    let steps = ((hi - lo) / ISOTHERM_SHIFT_SCAN_STEP).ceil().max(1.0) as usize;
    let (mut best, mut best_m) = (lo, f64::INFINITY);
    for k in 0..=steps {
        let d = lo + (hi - lo) * k as f64 / steps as f64;
        let m = mismatch(a, b, d, va, vb, c, &mut buf);
        if m < best_m {
            (best, best_m) = (d, m);
        }
    }
    let h = (hi - lo) / steps as f64;
    let (x0, x1) = ((best - h).max(lo), (best + h).min(hi));
    let f = |d: f64| mismatch(a, b, d, va, vb, c, &mut buf);
    let (d, m) = if x1 > x0 {
        crate::numerics::brent_minimize(f, x0, x1, ISOTHERM_SHIFT_XTOL)?
    } else {
        (best, best_m)
    };
    let (d, m) = if m <= best_m { (d, m) } else { (best, best_m) };
    // A minimum on the edge of the admissible shifts means the data do not fix the shift (a
    // curve flat in frequency matches equally at every δ; the scan then keeps its first
    // point): refuse rather than return the edge of the search range as a shift factor.
    if d - lo <= h || hi - d <= h {
        return Err(Error::NoConvergence {
            method: "isotherm shifting",
            reason: format!(
                "the best shift of the isotherm at {:.4} °C against the one at {:.4} °C lies at \
                 the edge of the admissible range ({lo:.3} … {hi:.3} decades, at least \
                 min_overlap = {min_overlap} decades of overlap): the curves do not fix it \
                 (flat in frequency, or too short an overlap); shift on another quantity \
                 (shift_on=) or pass the shift factors (shift=)",
                t.1, t.0
            ),
        });
    }
    Ok((d, m.sqrt()))
}

fn check_options(o: &IsothermOptions) -> Result<()> {
    crate::error::check_positive("temperature_tolerance", o.temperature_tolerance)?;
    if !(o.min_overlap.is_finite() && o.min_overlap > 0.0) {
        return Err(Error::parameter("min_overlap", o.min_overlap, "finite and > 0 (decades)"));
    }
    if !(o.merge_decades.is_finite() && o.merge_decades >= 0.0) {
        return Err(Error::parameter("merge_decades", o.merge_decades, "finite and >= 0 (decades)"));
    }
    Ok(())
}

/// Groups point indices into isotherms by temperature; returns (mean T, indices in input order)
/// in increasing temperature.
fn group(temperature: &[f64], tol: f64) -> Result<Vec<(f64, Vec<usize>)>> {
    let mut idx: Vec<usize> = (0..temperature.len()).collect();
    idx.sort_by(|&i, &j| temperature[i].total_cmp(&temperature[j]).then(i.cmp(&j)));
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for &i in &idx {
        match groups.last_mut() {
            Some(g) if temperature[i] - temperature[*g.last().unwrap_or(&i)] <= tol => g.push(i),
            _ => groups.push(vec![i]),
        }
    }
    groups
        .into_iter()
        .map(|g| {
            let (lo, hi) = (temperature[g[0]], temperature[g[g.len() - 1]]);
            if hi - lo > tol {
                return Err(Error::data(
                    "temperature",
                    format!(
                        "the temperatures {lo} … {hi} °C run into each other in steps of at most \
                         temperature_tolerance = {tol} K but span {} K: not one isotherm; pass a \
                         smaller temperature_tolerance or label the isotherms' temperatures",
                        hi - lo
                    ),
                ));
            }
            let mean = g.iter().map(|&i| temperature[i]).sum::<f64>() / g.len() as f64;
            let mut g = g;
            g.sort_unstable();
            Ok((mean, g))
        })
        .collect()
}

/// One isotherm from its points (input order): frequencies strictly monotone, ≥ 3 points.
fn isotherm(mean_t: f64, idx: &[usize], omega: &[f64], storage: &[f64], loss: &[f64]) -> Result<Iso> {
    if idx.len() < ISOTHERM_MIN_POINTS {
        return Err(Error::insufficient(
            "frequency",
            format!(
                "the isotherm at {mean_t:.4} °C has {} point(s) (indices {idx:?}); shifting needs at least {ISOTHERM_MIN_POINTS}",
                idx.len()
            ),
        ));
    }
    let mut idx = idx.to_vec();
    if omega[idx[1]] < omega[idx[0]] {
        idx.reverse();
    }
    for w in idx.windows(2) {
        let (a, b) = (omega[w[0]], omega[w[1]]);
        if b - a <= FREQUENCY_DUPLICATE_RTOL * b {
            let what = if b >= a { "duplicate (equal to within a relative 1e-9)" } else { "non-monotone" };
            let (i, j) = (w[0].min(w[1]), w[0].max(w[1]));
            return Err(Error::data(
                "frequency",
                format!(
                    "{what} values {} and {} at indices {i} and {j} within the isotherm at {mean_t:.4} °C; \
                     an isotherm's frequencies must be strictly monotone",
                    omega[i], omega[j]
                ),
            ));
        }
    }
    let lw: Vec<f64> = idx.iter().map(|&i| omega[i].log10()).collect();
    let lgp: Vec<f64> = idx.iter().map(|&i| storage[i].log10()).collect();
    let lgpp: Vec<f64> = idx.iter().map(|&i| loss[i].log10()).collect();
    Ok(Iso {
        pgp: Pchip::new("frequency", lw.clone(), "storage", lgp.clone())?,
        pgpp: Pchip::new("frequency", lw.clone(), "loss", lgpp.clone())?,
        lw,
        lgp,
        lgpp,
    })
}

/// Raw isotherms (points (ω in rad/s, G′, G″ in Pa, T in °C), in any order of temperature)
/// shifted into a master curve at `t_ref` (°C), see the module docs. With `fixed`, the
/// horizontal shifts are not fitted but taken as `fixed.log_at(T_i)` (referred to `t_ref` by
/// the caller); the mismatch is still reported.
///
/// Errors (before any shifting): lengths that differ or are 0; ω, G′, G″ not finite and > 0;
/// T not finite or ≤ −273.15 °C; options out of range; an isotherm spanning more than the
/// temperature tolerance; fewer than 3 points in an isotherm or non-monotone / duplicate
/// frequencies within one; fewer than 2 isotherms; `t_ref` outside the isotherms' temperatures;
/// isotherms too short for `min_overlap`.
pub fn shift_isotherms(
    omega: &[f64],
    storage: &[f64],
    loss: &[f64],
    temperature: &[f64],
    t_ref: f64,
    options: &IsothermOptions,
    fixed: Option<&Shift>,
) -> Result<ShiftedIsotherms> {
    let n = omega.len();
    if n == 0 {
        return Err(Error::data("frequency", "empty array"));
    }
    for (name, v) in [("storage", storage), ("loss", loss), ("temperature", temperature)] {
        if v.len() != n {
            return Err(Error::data(name, format!("{} values for {n} frequencies", v.len())));
        }
    }
    for (name, v) in [("frequency", omega), ("storage", storage), ("loss", loss)] {
        if let Some(i) = v.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
            return Err(Error::data(name, format!("value {} at index {i}; must be finite and > 0", v[i])));
        }
    }
    if let Some(i) = temperature.iter().position(|v| !(v.is_finite() && *v > -ZERO_CELSIUS_IN_KELVIN)) {
        return Err(Error::data(
            "temperature",
            format!("value {} at index {i}; must be finite and above −273.15 °C", temperature[i]),
        ));
    }
    if !(t_ref.is_finite() && t_ref > -ZERO_CELSIUS_IN_KELVIN) {
        return Err(Error::parameter("t_ref", t_ref, "a finite temperature above −273.15 °C"));
    }
    check_options(options)?;
    if let Some(s) = fixed {
        // The one rule of a shift referred to T_ref, as for a master curve.
        let probe = Source::Prony(Prony::new(1.0, &[], &[])?);
        MasterCurve::new(probe, t_ref, Some(s.clone()))?;
    }
    let groups = group(temperature, options.temperature_tolerance)?;
    if groups.len() < 2 {
        return Err(Error::insufficient(
            "temperature",
            format!(
                "one isotherm (all {n} points within {} K of {:.4} °C); a master curve needs at least 2",
                options.temperature_tolerance, groups[0].0
            ),
        ));
    }
    let temps: Vec<f64> = groups.iter().map(|g| g.0).collect();
    let (tmin, tmax) = (temps[0], temps[temps.len() - 1]);
    if !(t_ref >= tmin && t_ref <= tmax) {
        return Err(Error::data(
            "t_ref",
            format!(
                "t_ref = {t_ref} °C is outside the isotherms' temperatures {tmin:.4} … {tmax:.4} °C \
                 (the shift is interpolated between isotherms, never extrapolated)"
            ),
        ));
    }
    let isos: Vec<Iso> =
        groups.iter().map(|(t, idx)| isotherm(*t, idx, omega, storage, loss)).collect::<Result<_>>()?;
    let fixed_at: Option<Vec<f64>> = match fixed {
        Some(s) => Some(temps.iter().map(|&t| s.log_at("temperature", t)).collect::<Result<_>>()?),
        None => None,
    };
    let m = isos.len();
    let anchor =
        (0..m).min_by(|&i, &j| (temps[i] - t_ref).abs().total_cmp(&(temps[j] - t_ref).abs())).unwrap_or(0);
    let rk = t_ref + ZERO_CELSIUS_IN_KELVIN;
    let mut s = vec![0.0; m];
    let mut v: Vec<f64> = match options.vertical {
        Vertical::Temperature => temps.iter().map(|t| ((t + ZERO_CELSIUS_IN_KELVIN) / rk).log10()).collect(),
        _ => vec![0.0; m],
    };
    let mut mis = vec![0.0; m];
    let mut ovl = vec![0.0; m];
    let fit_v = options.vertical == Vertical::Fit;
    let crit = if fit_v { Criterion::TanDelta } else { options.shift_on };
    let order: Vec<(usize, usize)> =
        (anchor + 1..m).map(|i| (i - 1, i)).chain((0..anchor).rev().map(|i| (i + 1, i))).collect();
    if let Some(fa) = &fixed_at {
        s.copy_from_slice(fa);
    }
    let mut buf = Vec::new();
    for (ia, ib) in order {
        let (a, b) = (&isos[ia], &isos[ib]);
        let (d, rms) = match &fixed_at {
            Some(fa) => {
                let d = fa[ib] - fa[ia];
                (d, mismatch(a, b, d, v[ia], v[ib], crit, &mut buf).sqrt())
            }
            None => pair_shift(a, b, v[ia], v[ib], crit, options.min_overlap, (temps[ia], temps[ib]))?,
        };
        s[ib] = s[ia] + d;
        if fit_v {
            v[ib] = v[ia] + vertical_offset(a, b, d, &mut buf);
        }
        mis[ib] = rms;
        ovl[ib] = overlap(a, b, d).max(0.0);
    }
    // Refer to t_ref: interpolate the anchor-relative shifts at t_ref and subtract.
    let log_at = if fixed_at.is_some() { s } else { referred(&temps, &s, t_ref)? };
    let log_bt = if fit_v { referred(&temps, &v, t_ref)? } else { v };
    let (omega_m, storage_m, loss_m, merged) = merge(&isos, &log_at, &log_bt, options.merge_decades);
    Ok(ShiftedIsotherms {
        temperature: temps,
        counts: groups.iter().map(|g| g.1.len()).collect(),
        log_at,
        log_bt,
        mismatch: mis,
        overlap: ovl,
        anchor,
        omega: omega_m,
        storage: storage_m,
        loss: loss_m,
        merged,
    })
}

/// `y` over `t` less its PCHIP interpolant at `t_ref`.
fn referred(t: &[f64], y: &[f64], t_ref: f64) -> Result<Vec<f64>> {
    match Shift::table(t, y)?.with_reference(t_ref)? {
        Shift::Table(p) => Ok(p.y().to_vec()),
        _ => unreachable!("a table referred to a new temperature is a table"),
    }
}

/// Every point at its reduced frequency, sorted and averaged in bins (see the module docs).
type Merged = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<usize>);

fn merge(isos: &[Iso], log_at: &[f64], log_bt: &[f64], width: f64) -> Merged {
    let mut pts: Vec<(f64, f64, f64)> = Vec::new();
    for (k, iso) in isos.iter().enumerate() {
        for j in 0..iso.lw.len() {
            pts.push((iso.lw[j] + log_at[k], iso.lgp[j] - log_bt[k], iso.lgpp[j] - log_bt[k]));
        }
    }
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Coincident in the sense of the table's duplicate test, in decades, with a factor 2 margin.
    let dup = 2.0 * (1.0 + FREQUENCY_DUPLICATE_RTOL).log10();
    let w = width.max(dup);
    let mut bins: Vec<(f64, f64, f64, usize)> = Vec::new();
    let mut start = f64::NEG_INFINITY;
    for (x, a, b) in pts {
        match bins.last_mut() {
            Some(bin) if x < start + w => {
                bin.0 += x;
                bin.1 += a;
                bin.2 += b;
                bin.3 += 1;
            }
            _ => {
                start = x;
                bins.push((x, a, b, 1));
            }
        }
    }
    // Bin means are increasing but two may still be closer than a duplicate: join those.
    let mut out: Vec<(f64, f64, f64, usize)> = Vec::new();
    for bin in bins {
        match out.last_mut() {
            Some(o) if bin.0 / bin.3 as f64 - o.0 / o.3 as f64 <= dup => {
                o.0 += bin.0;
                o.1 += bin.1;
                o.2 += bin.2;
                o.3 += bin.3;
            }
            _ => out.push(bin),
        }
    }
    let f = |s: f64, c: usize| 10f64.powf(s / c as f64);
    (
        out.iter().map(|o| f(o.0, o.3)).collect(),
        out.iter().map(|o| f(o.1, o.3)).collect(),
        out.iter().map(|o| f(o.2, o.3)).collect(),
        out.iter().map(|o| o.3).collect(),
    )
}

#[cfg(test)]
#[path = "tests/isotherms.rs"]
mod tests;
