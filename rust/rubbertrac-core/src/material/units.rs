//! What DMA data are in: ordinary or angular frequency, tensile or shear moduli, and their
//! conversion to what the master curves hold (ω in rad/s, the shear moduli G′, G″).

use std::f64::consts::PI;

use crate::tolerances::FREQUENCY_DUPLICATE_RTOL;

/// Tensile over shear modulus of the compound, E = 3G: rubber is incompressible (Poisson's
/// ratio ν = 1/2, E = 2(1 + ν)G).
pub const TENSILE_OVER_SHEAR: f64 = 3.0;

/// The unit of a frequency.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrequencyUnit {
    /// Ordinary frequency f, Hz.
    Hertz,
    /// Angular frequency ω = 2πf, rad/s.
    RadPerSecond,
}

impl FrequencyUnit {
    /// The names, as `unit=` spells them.
    pub const NAMES: [(&'static str, Self); 2] = [("Hz", Self::Hertz), ("rad/s", Self::RadPerSecond)];
}

/// The kind of moduli measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModulusKind {
    /// E′, E″ (tension, compression, bending).
    Tensile,
    /// G′, G″.
    Shear,
}

impl ModulusKind {
    /// The names, as `modulus=` spells them.
    pub const NAMES: [(&'static str, Self); 2] = [("shear", Self::Shear), ("tensile", Self::Tensile)];

    /// `"tensile"` or `"shear"`.
    pub fn name(self) -> &'static str {
        match self {
            ModulusKind::Tensile => "tensile",
            ModulusKind::Shear => "shear",
        }
    }
}

/// (ω in rad/s, G′, G″) of measured (frequency, storage, loss): ω = 2πf for Hz, the shear
/// moduli E/[`TENSILE_OVER_SHEAR`] for tensile data. Values are converted as they are (the
/// master curves check them).
pub fn to_shear_angular(
    frequency: &[f64],
    storage: &[f64],
    loss: &[f64],
    unit: FrequencyUnit,
    kind: ModulusKind,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let omega = match unit {
        FrequencyUnit::Hertz => frequency.iter().map(|f| 2.0 * PI * f).collect(),
        FrequencyUnit::RadPerSecond => frequency.to_vec(),
    };
    let shear = |m: &[f64]| match kind {
        ModulusKind::Tensile => m.iter().map(|v| v / TENSILE_OVER_SHEAR).collect(),
        ModulusKind::Shear => m.to_vec(),
    };
    (omega, shear(storage), shear(loss))
}

/// Sorted (f, G′, G″) with each run of equal frequencies (within a relative
/// [`FREQUENCY_DUPLICATE_RTOL`], the master curves' duplicate test) merged into one point: the
/// run's first frequency and the geometric means of its moduli (the mean in log–log, where the
/// master curve is interpolated). Two overlapping isotherm segments of an exported master
/// curve give such runs. A run holding a modulus ≤ 0 gets −1, for the table's own check to
/// refuse it with its message.
pub fn merge_duplicate_frequencies(
    f: &[f64],
    storage: &[f64],
    loss: &[f64],
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut out = (Vec::new(), Vec::new(), Vec::new());
    let mut start = 0;
    while start < f.len() {
        let mut end = start + 1;
        while end < f.len() && (f[end] - f[end - 1]).abs() <= FREQUENCY_DUPLICATE_RTOL * f[end].abs() {
            end += 1;
        }
        let gmean = |v: &[f64]| {
            let run = &v[start..end];
            if run.iter().any(|&x| x <= 0.0) {
                -1.0
            } else if run.len() == 1 {
                run[0]
            } else {
                (run.iter().map(|x| x.ln()).sum::<f64>() / run.len() as f64).exp()
            }
        };
        out.0.push(f[start]);
        out.1.push(gmean(storage));
        out.2.push(gmean(loss));
        start = end;
    }
    out
}

#[cfg(test)]
#[path = "tests/units.rs"]
mod tests;
