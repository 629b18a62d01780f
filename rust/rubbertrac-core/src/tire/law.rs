//! The local friction law a general brush tire is given (docs/model.md §6): its pressure
//! nodes, a table's end at p_m, the check of the values a law returns, and the rules by which
//! a friction model's μ_k(σ0, v) is handed over to the tire (the pressure grid, the velocity
//! nodes, the low-pressure continuation).

use crate::error::{Error, Result};
use crate::io::tokens::{float_repr, format_g};
use crate::readings::{
    TIRE_FLOOR_PRESSURE_RATIO, TIRE_MIN_HOLDING_RATIO, TIRE_STATIC_FIT_DECADES,
    TIRE_VELOCITY_NODES_PER_DECADE,
};
use crate::tolerances::GENERAL_PM_COVER_RTOL;

/// Default pressure grid on which a callable law is sampled: p_m × 10^k for k from
/// −[`PRESSURE_DECADES`] to 0 in steps of 1/[`PRESSURE_POINTS_PER_DECADE`] (241 nodes).
/// Between the nodes ln μ is interpolated over ln p by PCHIP, which is exact for a power law;
/// for a law whose log–log slope changes by 0.5 per decade the interpolation error is ~1e-7
/// relative. Below 1e-6 p_m (the last 2.5e-7 of the contact length at either end) the law is
/// continued as the power law of its end slope.
pub const PRESSURE_DECADES: f64 = 6.0;

/// See [`PRESSURE_DECADES`].
pub const PRESSURE_POINTS_PER_DECADE: f64 = 40.0;

/// p_m × 10^(j/[`PRESSURE_POINTS_PER_DECADE`]) for j from −[`PRESSURE_DECADES`]·40 to 0, the
/// last node exactly p_m.
fn default_grid(p_m: f64) -> Vec<f64> {
    let k = (PRESSURE_DECADES * PRESSURE_POINTS_PER_DECADE) as i64;
    let mut grid: Vec<f64> =
        (-k..=0).map(|j| p_m * 10f64.powf(j as f64 / PRESSURE_POINTS_PER_DECADE)).collect();
    grid[k as usize] = p_m;
    grid
}

/// `count` points from `start` to `stop`, as `numpy.linspace` computes them (j·step + start,
/// the last exactly `stop`), so that grids agree to the bit with the NumPy references.
fn linspace(start: f64, stop: f64, count: usize) -> Vec<f64> {
    let step = (stop - start) / (count - 1) as f64;
    let mut out: Vec<f64> = (0..count).map(|j| j as f64 * step + start).collect();
    out[count - 1] = stop;
    out
}

/// Checks the pressures of a law (`name`: `"pressure_grid"` or `"pressure"`): at least 2,
/// finite and > 0 (Pa), strictly increasing, the last reaching p_m (within
/// [`GENERAL_PM_COVER_RTOL`]).
///
/// # Errors
/// [`Error::InvalidData`] naming the values and their indices.
pub fn check_pressures(name: &'static str, p: &[f64], p_m: f64) -> Result<()> {
    if p.len() < 2 {
        return Err(Error::data(name, format!("{} pressure; at least 2 are needed", p.len())));
    }
    if let Some(i) = p.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(Error::data(
            name,
            format!("value {} at index {i} is not a pressure > 0 (Pa)", float_repr(p[i])),
        ));
    }
    if let Some(i) = p.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::data(
            name,
            format!(
                "values {} and {} at indices {i}, {}; pressures must be strictly increasing",
                float_repr(p[i]),
                float_repr(p[i + 1]),
                i + 1
            ),
        ));
    }
    let last = p[p.len() - 1];
    if last < p_m * (1.0 - GENERAL_PM_COVER_RTOL) {
        return Err(Error::data(
            name,
            format!(
                "the last pressure {} Pa is below the peak pressure p_m = {} Pa of the patch; the law must cover [0, p_m]",
                float_repr(last),
                float_repr(p_m)
            ),
        ));
    }
    Ok(())
}

/// The nodes of a law up to p_m and no further: those below p_m (1 − 1e-12) and p_m itself
/// (unchanged when the last node is p_m already); the count kept of the nodes given.
fn end_at_p_m(p: &[f64], p_m: f64) -> (Vec<f64>, usize) {
    let below = p.iter().take_while(|&&x| x < p_m * (1.0 - 1e-12)).count();
    if below == p.len() && (p[below - 1] - p_m).abs() <= 1e-12 * p_m {
        return (p.to_vec(), below);
    }
    let mut q = p[..below].to_vec();
    q.push(p_m);
    (q, below)
}

/// μ at p_m of a table, interpolated linearly in log–log (the end value beyond the ends), in
/// numpy.interp's arithmetic.
fn mu_at_p_m(p: &[f64], mu: &[f64], p_m: f64) -> f64 {
    let (lp, lm): (Vec<f64>, Vec<f64>) = p.iter().zip(mu).map(|(p, m)| (p.ln(), m.ln())).unzip();
    let x = p_m.ln();
    let j = lp.partition_point(|&l| l <= x);
    let at = if j == 0 {
        lm[0]
    } else if j == lp.len() {
        lm[lp.len() - 1]
    } else {
        (lm[j] - lm[j - 1]) / (lp[j] - lp[j - 1]) * (x - lp[j - 1]) + lm[j - 1]
    };
    at.exp()
}

/// The pressure nodes at which a callable law is sampled: `given` (checked, ended at p_m), or
/// the default grid ([`PRESSURE_DECADES`]); with the static law's secant node,
/// p_m/10^[`TIRE_STATIC_FIT_DECADES`], added where the grid reaches below it without it.
///
/// # Errors
/// Those of [`check_pressures`] for `given`.
pub fn law_grid(p_m: f64, given: Option<&[f64]>) -> Result<Vec<f64>> {
    let mut grid = match given {
        None => default_grid(p_m),
        Some(p) => {
            check_pressures("pressure_grid", p, p_m)?;
            end_at_p_m(p, p_m).0
        }
    };
    let p_fit = p_m * 10f64.powf(-TIRE_STATIC_FIT_DECADES);
    if grid[0] < p_fit && !grid.iter().any(|g| (g / p_fit - 1.0).abs() < 1e-9) {
        grid.push(p_fit);
        grid.sort_by(f64::total_cmp);
    }
    Ok(grid)
}

/// A tabulated law (p, μ) checked ([`check_pressures`], [`check_values`]) and ended at p_m.
///
/// # Errors
/// Those of the checks, and values not one per pressure.
pub fn law_table(p_m: f64, p: &[f64], mu: &[f64]) -> Result<(Vec<f64>, Vec<f64>)> {
    check_pressures("pressure", p, p_m)?;
    if mu.len() != p.len() {
        return Err(Error::data("mu", format!("{} values for {} pressures", mu.len(), p.len())));
    }
    check_values(mu, &[mu.len()], "table")?;
    let (q, kept) = end_at_p_m(p, p_m);
    let mut m = mu[..kept].to_vec();
    if q.len() > kept {
        m.push(mu_at_p_m(p, mu, p_m));
    }
    Ok((q, m))
}

/// Checks the friction coefficients a law returned (`shape` row-major, `place` names the
/// array in the message): finite and > 0.
///
/// # Errors
/// [`Error::InvalidData`] naming the first bad value and its index.
pub fn check_values(values: &[f64], shape: &[usize], place: &str) -> Result<()> {
    let Some(k) = values.iter().position(|v| !(v.is_finite() && *v > 0.0)) else { return Ok(()) };
    let mut index = Vec::with_capacity(shape.len());
    let mut rest = k;
    for (d, _) in shape.iter().enumerate() {
        let stride: usize = shape[d + 1..].iter().product();
        index.push(rest / stride.max(1));
        rest %= stride.max(1);
    }
    let shown = match index.as_slice() {
        [i] => format!("({i},)"),
        _ => format!("({})", index.iter().map(usize::to_string).collect::<Vec<_>>().join(", ")),
    };
    Err(Error::data(
        "mu",
        format!(
            "the law returned {} at {place} index {shown}; a friction coefficient must be finite and > 0",
            float_repr(values[k])
        ),
    ))
}

/// The pressure nodes of the hand-over of a friction model to a tire: the floor node
/// p_m·[`TIRE_FLOOR_PRESSURE_RATIO`], then p_m·10^k from −`decades` to 0 at
/// [`PRESSURE_POINTS_PER_DECADE`].
///
/// # Errors
/// `decades` outside (0, 6].
pub fn handover_pressures(p_m: f64, decades: f64) -> Result<Vec<f64>> {
    if !(decades > 0.0 && decades <= PRESSURE_DECADES) {
        return Err(Error::parameter("pressure_decades", decades, "in (0, 6]"));
    }
    let k = ((decades * PRESSURE_POINTS_PER_DECADE).ceil() as usize).max(2);
    let mut grid = vec![p_m * TIRE_FLOOR_PRESSURE_RATIO];
    grid.extend(linspace(-decades, 0.0, k + 1).into_iter().map(|x| p_m * 10f64.powf(x)));
    grid[k + 1] = p_m;
    Ok(grid)
}

/// The sliding velocities at which the hand-over samples μ_k for `rows` slips (`v`, one per
/// row, m/s), [`TIRE_VELOCITY_NODES_PER_DECADE`] log-spaced between the slowest and the
/// fastest (both exact); None when that is not fewer than half the distinct velocities (each
/// row is then sampled at its own).
pub fn velocity_nodes(v: &[f64]) -> Option<Vec<f64>> {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if v.is_empty() || hi <= lo {
        return None;
    }
    let k = ((hi / lo).log10() * TIRE_VELOCITY_NODES_PER_DECADE).ceil() as usize + 1;
    let mut distinct = v.to_vec();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    if 2 * k >= distinct.len() {
        return None;
    }
    let mut nodes: Vec<f64> = linspace(lo.ln(), hi.ln(), k).into_iter().map(f64::exp).collect();
    nodes[0] = lo;
    nodes[k - 1] = hi;
    Some(nodes)
}

/// μ at velocities `v` from a `table` sampled at `nodes` (rows, `cols` pressures each),
/// linear in (ln v, ln μ) between the nodes (the end intervals extended).
pub fn interpolate_in_velocity(nodes: &[f64], table: &[f64], cols: usize, v: &[f64]) -> Vec<f64> {
    let ln_nodes: Vec<f64> = nodes.iter().map(|x| x.ln()).collect();
    let n = ln_nodes.len();
    let mut out = Vec::with_capacity(v.len() * cols);
    for &vi in v {
        let x = vi.ln();
        let j = ln_nodes.partition_point(|&l| l < x).saturating_sub(1).min(n - 2);
        let w = (x - ln_nodes[j]) / (ln_nodes[j + 1] - ln_nodes[j]);
        for c in 0..cols {
            let (a, b) = (table[j * cols + c].ln(), table[(j + 1) * cols + c].ln());
            out.push(((1.0 - w) * a + w * b).exp());
        }
    }
    out
}

/// The low-pressure rule of the hand-over (readings.rs [`crate::readings::TIRE_LOW_PRESSURE_RULE`]):
/// in each row of `mu` (rows × `p.len()` nodes), below the last node where the model does not
/// hold (`holds` false: unsolved, confined or μ ≤ 0), μ takes its value at the next node.
///
/// # Errors
/// [`Error::InvalidData`] when a row holds only above p_m·[`TIRE_MIN_HOLDING_RATIO`] (the
/// message names the point and the likely causes); `velocity` (m/s, per row) and
/// `temperature` (°C) are for the message.
pub fn continue_low_pressures(
    mu: &mut [f64],
    holds: &[bool],
    p: &[f64],
    velocity: &[f64],
    temperature: f64,
    p_m: f64,
) -> Result<()> {
    let cols = p.len();
    let holding = TIRE_MIN_HOLDING_RATIO * p_m;
    for (r, row) in mu.chunks_mut(cols).enumerate() {
        let ok = &holds[r * cols..(r + 1) * cols];
        let Some(last_bad) = ok.iter().rposition(|&h| !h) else { continue };
        let first = last_bad + 1;
        if first == cols || p[first] > holding * (1.0 + 1e-12) {
            return Err(Error::data(
                "tire",
                format!(
                    "the tire cannot be built: the friction model does not hold at p = {} Pa, v = {} m/s, T = {} °C, \
                     and the tire needs μ_k from p_m/10 = {} Pa up to p_m. At low pressures the usual cause is an \
                     empirical φ that ends at its highest sample (use a Gaussian height distribution, \
                     Track(..., heights=None), or a larger load or smaller patch to raise p_m); at high pressures \
                     full contact (A_c/A_0 ≥ 1) or λ_min below the 1 nm floor (a track with D close to 2; lower the \
                     load or check the descriptors). Check the units of the track's descriptors (m) and the \
                     compound's moduli (Pa)",
                    format_g(p[last_bad], 4),
                    format_g(velocity[r], 4),
                    float_repr(temperature),
                    format_g(holding, 4),
                ),
            ));
        }
        let held = row[first];
        row[..first].iter_mut().for_each(|m| *m = held);
    }
    Ok(())
}

#[cfg(test)]
#[path = "tests/law.rs"]
mod tests;
