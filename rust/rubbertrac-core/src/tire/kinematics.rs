//! Slip kinematics (Eqs. 1, 20): slip from speeds, slip velocity and its shares.
//!
//! Slip S = (v_x − v_c)/v_x with v_x the vehicle (drum) speed and v_c the speed of the tread
//! base; the slip velocity v = v_x − v_c = S v_x splits into a mean deformation velocity v_d
//! and a mean sliding velocity v_s, v = v_d + v_s. With the contact length l = L + d (footprint
//! L, tread deformation d) the contact time is t* = l/v_c, v_d = d/t*, which is Eq. 1:
//!
//! ```text
//! S = v/v_x = v_s/v_x + (d/L)/(1 + d/L) · (1 − v/v_x),   i.e.  v_d = (d/L)/(1 + d/L) (v_x − v).
//! ```
//!
//! Where S < (d/L)/(1 + d/L) (1 − S), i.e. S < d/(2d + L), the deformation alone exceeds the
//! slip: Eq. 1 then gives v_s < 0, which is returned as is (no sliding solution; the flag says so).

use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::parallel;
use crate::tolerances::TIRE_PAR_CHUNK;

/// The velocities of Eq. 1 at each point.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SlipShares {
    /// Slip velocity v = S v_x, m/s.
    pub slip_velocity: Vec<f64>,
    /// Mean deformation velocity v_d, m/s.
    pub deformation_velocity: Vec<f64>,
    /// Mean sliding velocity v_s = v − v_d, m/s (negative where the flag is set).
    pub sliding_velocity: Vec<f64>,
    /// True where v_s < 0: the slip is below the deformation share and Eq. 1 has no sliding.
    pub deformation_only: Vec<bool>,
}

fn at(v: &[f64], i: usize) -> f64 {
    if v.len() == 1 {
        v[0]
    } else {
        v[i]
    }
}

/// Common length of broadcast operands (each of that length or 1).
fn common_len(args: &[(&'static str, &[f64])]) -> Result<usize> {
    let len = args.iter().map(|(_, v)| v.len()).max().unwrap_or(0);
    for (name, v) in args {
        if v.is_empty() {
            return Err(Error::data(name, "empty array"));
        }
        if v.len() != len && v.len() != 1 {
            return Err(Error::data(name, format!("{} values where the others have {len}", v.len())));
        }
    }
    Ok(len)
}

fn check_all(name: &'static str, v: &[f64], ok: impl Fn(f64) -> bool + Sync, what: &str) -> Result<()> {
    match v.par_iter().position_first(|&x| !ok(x)) {
        None => Ok(()),
        Some(i) => Err(Error::data(name, format!("value {} at index {i} is not {what}", v[i]))),
    }
}

/// S = (v_x − v_c)/v_x at broadcast points; v_x > 0 finite, 0 ≤ v_c ≤ v_x (braking).
///
/// # Errors
/// [`Error::InvalidData`] naming the argument for a value out of its domain, NaN, or lengths
/// that do not broadcast.
pub fn slip_from_speeds(vehicle_speed: &[f64], tread_base_speed: &[f64]) -> Result<Vec<f64>> {
    let len = common_len(&[("vehicle_speed", vehicle_speed), ("tread_base_speed", tread_base_speed)])?;
    check_all("vehicle_speed", vehicle_speed, |x| x.is_finite() && x > 0.0, "a finite speed > 0 (m/s)")?;
    check_all(
        "tread_base_speed",
        tread_base_speed,
        |x| x.is_finite() && x >= 0.0,
        "a finite speed ≥ 0 (m/s)",
    )?;
    if let Some(i) = (0..len).find(|&i| at(tread_base_speed, i) > at(vehicle_speed, i)) {
        return Err(Error::data(
            "tread_base_speed",
            format!(
                "value {} at index {i} exceeds vehicle_speed {} (driving slip; the brush model here is for braking, 0 ≤ S ≤ 1)",
                at(tread_base_speed, i),
                at(vehicle_speed, i)
            ),
        ));
    }
    let mut out = vec![0.0; len];
    parallel::install(|| {
        out.par_chunks_mut(TIRE_PAR_CHUNK).enumerate().for_each(|(c, o)| {
            for (j, o) in o.iter_mut().enumerate() {
                let i = c * TIRE_PAR_CHUNK + j;
                let vx = at(vehicle_speed, i);
                *o = ((vx - at(tread_base_speed, i)) / vx).clamp(0.0, 1.0);
            }
        })
    });
    Ok(out)
}

/// The velocities of Eq. 1 at broadcast points of slip S in [0, 1], vehicle speed v_x > 0 (m/s)
/// and deformation ratio d/L ≥ 0.
///
/// # Errors
/// [`Error::InvalidData`] naming the argument for a value out of its domain, NaN, or lengths
/// that do not broadcast.
pub fn slip_shares(slip: &[f64], vehicle_speed: &[f64], deformation_ratio: &[f64]) -> Result<SlipShares> {
    let len = common_len(&[
        ("slip", slip),
        ("vehicle_speed", vehicle_speed),
        ("deformation_ratio", deformation_ratio),
    ])?;
    check_all("slip", slip, |x| (0.0..=1.0).contains(&x), "a slip in [0, 1]")?;
    check_all("vehicle_speed", vehicle_speed, |x| x.is_finite() && x > 0.0, "a finite speed > 0 (m/s)")?;
    check_all(
        "deformation_ratio",
        deformation_ratio,
        |x| x.is_finite() && x >= 0.0,
        "a finite ratio d/L ≥ 0",
    )?;
    let mut out = SlipShares {
        slip_velocity: vec![0.0; len],
        deformation_velocity: vec![0.0; len],
        sliding_velocity: vec![0.0; len],
        deformation_only: vec![false; len],
    };
    parallel::install(|| {
        (
            out.slip_velocity.par_chunks_mut(TIRE_PAR_CHUNK),
            out.deformation_velocity.par_chunks_mut(TIRE_PAR_CHUNK),
            out.sliding_velocity.par_chunks_mut(TIRE_PAR_CHUNK),
            out.deformation_only.par_chunks_mut(TIRE_PAR_CHUNK),
        )
            .into_par_iter()
            .enumerate()
            .for_each(|(c, (v, vd, vs, flag))| {
                for j in 0..v.len() {
                    let i = c * TIRE_PAR_CHUNK + j;
                    let (s, vx, r) = (at(slip, i), at(vehicle_speed, i), at(deformation_ratio, i));
                    v[j] = s * vx;
                    // (d/L)/(1 + d/L) (v_x − v) = (d/L)/(1 + d/L) (1 − S) v_x
                    vd[j] = r / (1.0 + r) * (1.0 - s) * vx;
                    vs[j] = v[j] - vd[j];
                    flag[j] = vs[j] < 0.0;
                }
            })
    });
    Ok(out)
}

#[cfg(test)]
#[path = "tests/kinematics.rs"]
mod tests;
