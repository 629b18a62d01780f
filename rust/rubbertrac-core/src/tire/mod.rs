//! The non-Amontons brush model of a tire's longitudinal force–slip curve (docs/model.md §5–6,
//! Sect. 4 of the paper).
//!
//! A tire of load F_z (N), contact length l (m), width w (m) and tread stiffness k_x per unit
//! area (N/m³) has the parabolic pressure p(x) = 4 p_m x(1 − x), x = ξ/l (Eq. 18), with
//! p_m = 3F_z/(2wl) (Eq. 25), the slip stiffness C_s = w l² k_x/2 (Eq. 29), the critical
//! adhesional slip S*_aC = 3μ_s F_z/C_s (Eq. 31) and the critical slip
//! S*_C = S*_aC/(1 + S*_aC) (Eq. 36). Slip S = (v_x − v_c)/v_x ∈ [0, 1] (1: locked wheel) and
//! the adhesional slip S_a = S/(1 − S) (Eq. 20).
//!
//! * [`brush`] — the breakaway point α_a(S) and μ(S) for μ_k = μ_0 (p/p_m)^(−n) (Eqs. 27–34),
//!   with [`BrushTire::curve`] over slip arrays in parallel and [`BrushTire::peak`].
//! * `beta` — the incomplete beta function of the sliding force (Eq. 27).
//! * [`published`] — the curves f₁ (Eq. 35) and f₂ (Eq. 41) as the paper prints them.
//! * [`general`] — any tabulated local law μ(p) (or μ(p, v_s) per slip), integrated over the
//!   patch.
//! * [`law`] — the pressure nodes and checks of a general law, and the rules of a friction
//!   model's hand-over to the tire.
//! * [`kinematics`] — slip from speeds, slip velocity and its shares (Eq. 1).

mod beta;
pub mod brush;
pub mod general;
pub mod kinematics;
pub mod law;
pub mod published;

use rayon::prelude::*;

use crate::error::{check_positive, Error, Result};
use crate::parallel;
use crate::tolerances::TIRE_PAR_CHUNK;
use brush::{Breakaway, BreakawaySolver, PowerLawForce, BLOCK};

/// The tire of the brush model: geometry, stiffness and the power-law local friction.
#[derive(Debug, Clone, PartialEq)]
pub struct BrushTire {
    geometry: Geometry,
    mu0: f64,
    mu_s: f64,
    n: f64,
    force: PowerLawForce,
    solver: BreakawaySolver,
}

/// μ(S) and its parts at every slip of a [`BrushTire::curve`] call.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Curve {
    /// μ = F_x/F_z.
    pub mu: Vec<f64>,
    /// F_x in N.
    pub force: Vec<f64>,
    /// Adhesion ratio α_a = a/l.
    pub adhesion_ratio: Vec<f64>,
    /// Sliding ratio α_s = 1 − α_a.
    pub sliding_ratio: Vec<f64>,
    /// Adhesional slip S_a = S/(1 − S) (Eq. 20; +∞ at S = 1).
    pub adhesional_slip: Vec<f64>,
}

impl Curve {
    /// Zeroed outputs for `len` slips.
    pub fn zeros(len: usize) -> Self {
        Curve {
            mu: output(len),
            force: output(len),
            adhesion_ratio: output(len),
            sliding_ratio: output(len),
            adhesional_slip: output(len),
        }
    }
}

/// A zeroed output array. Large ones are fresh memory (calloc maps zero pages) that the kernel
/// faults in page by page as the kernel writes it: 4 KiB pages cost ~50 ns per slip over five
/// outputs (measured on the 2-core VM, 10⁷ slips), more than the numerics; on Linux the array
/// is therefore advised for transparent huge pages (2 MiB), which removes almost all faults.
pub fn output(len: usize) -> Vec<f64> {
    let v = vec![0.0f64; len];
    #[cfg(target_os = "linux")]
    advise_huge_pages(&v);
    v
}

#[cfg(target_os = "linux")]
fn advise_huge_pages(v: &[f64]) {
    const HUGE: usize = 2 << 20;
    let bytes = std::mem::size_of_val(v);
    if bytes < 4 * HUGE {
        return;
    }
    let start = v.as_ptr() as usize;
    let aligned = (start + HUGE - 1) & !(HUGE - 1);
    let end = (start + bytes) & !(HUGE - 1);
    if end > aligned {
        // SAFETY: [aligned, end) lies inside the allocation of `v`; MADV_HUGEPAGE changes only
        // how the kernel backs the pages, never their contents, and its failure is harmless.
        unsafe {
            libc::madvise(aligned as *mut libc::c_void, end - aligned, libc::MADV_HUGEPAGE);
        }
    }
}

/// The maximum of μ(S) ([`BrushTire::peak`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// The slip of the maximum (the first slip where it is reached).
    pub slip: f64,
    /// μ at the maximum.
    pub mu: f64,
    /// α_a at the maximum.
    pub adhesion_ratio: f64,
    /// α_s at the maximum.
    pub sliding_ratio: f64,
    /// Whether the maximum lies inside (0, 1) with μ falling after it; false when μ rises up to
    /// full sliding (n = 0: reached at S*_C and kept; n > 0: at the locked wheel S = 1).
    pub interior: bool,
    /// The slip of full sliding (α_a = 0) if below 1: S*_C for n = 0, none for n > 0.
    pub critical_slip: Option<f64>,
}

/// Checks that every slip lies in [0, 1] (NaN refused), naming the first offender.
pub fn check_slips(name: &'static str, slip: &[f64]) -> Result<()> {
    match slip.par_iter().position_first(|s| !(0.0..=1.0).contains(s)) {
        None => Ok(()),
        Some(i) => Err(Error::data(
            name,
            format!(
                "value {} at index {i} is not a slip in [0, 1] (S = (v_x − v_c)/v_x, 1 = locked wheel)",
                slip[i]
            ),
        )),
    }
}

/// Checks the load exponent n of μ_k = μ_0 (p/p_m)^(−n): 0 ≤ n < 1.
pub fn check_exponent(name: &'static str, n: f64) -> Result<f64> {
    if n.is_finite() && (0.0..1.0).contains(&n) {
        Ok(n)
    } else {
        Err(Error::parameter(name, n, "in [0, 1)"))
    }
}

/// S_a = S/(1 − S) (Eq. 20), +∞ at S = 1.
#[inline]
pub fn adhesional_slip(slip: f64) -> f64 {
    if slip >= 1.0 {
        f64::INFINITY
    } else {
        slip / (1.0 - slip)
    }
}

/// The geometry and stiffness of a brush tire (no friction law).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    /// Load F_z, N.
    pub load: f64,
    /// Contact length l, m.
    pub contact_length: f64,
    /// Contact width w, m.
    pub width: f64,
    /// Tread stiffness per unit area k_x, N/m³.
    pub kx: f64,
}

impl Geometry {
    /// Checked: every value finite and > 0, and p_m and K = k_x l/p_m finite and > 0.
    pub fn new(load: f64, contact_length: f64, width: f64, kx: f64) -> Result<Self> {
        let g = Geometry {
            load: check_positive("load", load)?,
            contact_length: check_positive("contact_length", contact_length)?,
            width: check_positive("width", width)?,
            kx: check_positive("kx", kx)?,
        };
        let (pm, k) = (g.peak_pressure(), g.stiffness_ratio());
        if !(pm.is_finite() && pm > 0.0 && k.is_finite() && k > 0.0) {
            return Err(Error::parameter(
                "load, contact_length, width, kx",
                format!("values giving p_m = {pm}, k_x l/p_m = {k}"),
                "such that p_m and k_x l/p_m are finite and > 0",
            ));
        }
        Ok(g)
    }

    /// p_m = 3F_z/(2wl) (Eq. 25), Pa.
    pub fn peak_pressure(&self) -> f64 {
        1.5 * self.load / (self.width * self.contact_length)
    }

    /// K = k_x l/p_m: the stick stress is K S_a x p_m.
    pub fn stiffness_ratio(&self) -> f64 {
        self.kx * self.contact_length / self.peak_pressure()
    }

    /// Slip stiffness C_s = w l² k_x/2 (Eq. 29) = dF_x/dS at S = 0 (Eq. 37), N.
    pub fn slip_stiffness(&self) -> f64 {
        0.5 * self.width * self.contact_length * self.contact_length * self.kx
    }

    /// Critical adhesional slip S*_aC = 3μ_s F_z/C_s (Eq. 31) for the static coefficient μ_s at
    /// p_m.
    pub fn critical_adhesional_slip(&self, mu_s: f64) -> f64 {
        3.0 * mu_s * self.load / self.slip_stiffness()
    }

    /// Critical slip S*_C = S*_aC/(1 + S*_aC) (Eq. 36): full sliding there when n = 0.
    pub fn critical_slip(&self, mu_s: f64) -> f64 {
        let s = self.critical_adhesional_slip(mu_s);
        s / (1.0 + s)
    }
}

impl BrushTire {
    /// A tire of `load` F_z (N), `contact_length` l (m), `width` w (m), tread stiffness `kx`
    /// (N/m³), kinetic coefficient `mu0` at p = p_m, static coefficient `mu_s` and load
    /// exponent `n` in [0, 1).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a value that is not finite and > 0 (n: not in [0, 1)).
    pub fn new(
        load: f64,
        contact_length: f64,
        width: f64,
        kx: f64,
        mu0: f64,
        mu_s: f64,
        n: f64,
    ) -> Result<Self> {
        // the values one by one, then what follows from them (below, with μ_s): the power-law
        // tire needs p_m, C_s and S*_aC, not the general tire's k_x l/p_m
        let geometry = Geometry {
            load: check_positive("load", load)?,
            contact_length: check_positive("contact_length", contact_length)?,
            width: check_positive("width", width)?,
            kx: check_positive("kx", kx)?,
        };
        check_positive("mu0", mu0)?;
        check_positive("mu_s", mu_s)?;
        check_exponent("n", n)?;
        if !(mu_s / mu0).is_finite() {
            return Err(Error::parameter(
                "gamma = mu_s/mu0",
                format!("{mu_s}/{mu0}"),
                "finite (it overflows)",
            ));
        }
        let tire = BrushTire {
            geometry,
            mu0,
            mu_s,
            n,
            force: PowerLawForce::new(n, mu_s / mu0),
            solver: BreakawaySolver::new(n)?,
        };
        // Derived quantities must be finite (C_s overflows for kx ~ 1e308, S*_aC underflows…).
        let derived = [
            ("p_m", tire.peak_pressure()),
            ("C_s", tire.slip_stiffness()),
            ("S*_aC", tire.critical_adhesional_slip()),
        ];
        if let Some((what, v)) = derived.iter().find(|(_, v)| !(v.is_finite() && *v > 0.0)) {
            return Err(Error::parameter(
                "load, contact_length, width, kx, mu_s",
                format!("values giving {what} = {v}"),
                "such that p_m, C_s and S*_aC are finite and > 0",
            ));
        }
        Ok(tire)
    }

    /// The geometry and stiffness (F_z, l, w, k_x).
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }
    /// Load F_z, N.
    pub fn load(&self) -> f64 {
        self.geometry.load
    }
    /// Contact length l, m.
    pub fn contact_length(&self) -> f64 {
        self.geometry.contact_length
    }
    /// Contact width w, m.
    pub fn width(&self) -> f64 {
        self.geometry.width
    }
    /// Tread stiffness per unit area k_x, N/m³.
    pub fn kx(&self) -> f64 {
        self.geometry.kx
    }
    /// Kinetic coefficient μ_0 at p = p_m.
    pub fn mu0(&self) -> f64 {
        self.mu0
    }
    /// Static coefficient μ_s.
    pub fn mu_s(&self) -> f64 {
        self.mu_s
    }
    /// Load exponent n.
    pub fn n(&self) -> f64 {
        self.n
    }
    /// γ = μ_s/μ_0.
    pub fn gamma(&self) -> f64 {
        self.mu_s / self.mu0
    }
    /// Peak pressure p_m = 3F_z/(2wl) (Eq. 25), Pa.
    pub fn peak_pressure(&self) -> f64 {
        self.geometry.peak_pressure()
    }
    /// Slip stiffness C_s = w l² k_x/2 (Eq. 29) = dF_x/dS at S = 0 (Eq. 37), N.
    pub fn slip_stiffness(&self) -> f64 {
        self.geometry.slip_stiffness()
    }
    /// Critical adhesional slip S*_aC = 3μ_s F_z/C_s (Eq. 31).
    pub fn critical_adhesional_slip(&self) -> f64 {
        self.geometry.critical_adhesional_slip(self.mu_s)
    }
    /// Critical slip S*_C = S*_aC/(1 + S*_aC) (Eq. 36): full sliding there when n = 0.
    pub fn critical_slip(&self) -> f64 {
        self.geometry.critical_slip(self.mu_s)
    }
    /// The force law of this tire (μ/μ_0 from the breakaway point).
    pub fn force_law(&self) -> &PowerLawForce {
        &self.force
    }

    /// The breakaway point and μ at one slip S in [0, 1] (not checked); `inv_sac` = 1/S*_aC.
    #[inline]
    pub fn at(&self, slip: f64, inv_sac: f64) -> Result<(Breakaway, f64)> {
        if slip >= 1.0 {
            return Ok((Breakaway::SLIDE, self.mu0 * self.force.locked()));
        }
        if slip <= 0.0 {
            return Ok((Breakaway::STICK, 0.0));
        }
        // r_a = S_a/S*_aC = S/((1 − S) S*_aC), finite for S < 1.
        let ra = slip / (1.0 - slip) * inv_sac;
        let b = self.solver.solve(ra.ln())?;
        Ok((b, self.mu0 * self.force.mu_ratio_at(&b, ra)))
    }

    /// μ(S) and its parts at every slip (each in [0, 1]), in parallel.
    ///
    /// # Errors
    /// [`Error::InvalidData`] naming `slip` for a value outside [0, 1] or NaN (before any work);
    /// [`Error::NoConvergence`] if a breakaway root failed (not observed).
    pub fn curve(&self, slip: &[f64]) -> Result<Curve> {
        check_slips("slip", slip)?;
        let mut out = Curve::zeros(slip.len());
        self.curve_into(slip, &mut out)?;
        Ok(out)
    }

    /// [`BrushTire::curve`] into preallocated outputs of the length of `slip` (slips checked).
    pub fn curve_into(&self, slip: &[f64], out: &mut Curve) -> Result<()> {
        let len = slip.len();
        for v in [&out.mu, &out.force, &out.adhesion_ratio, &out.sliding_ratio, &out.adhesional_slip] {
            if v.len() != len {
                return Err(Error::data("out", format!("{} values for {len} slips", v.len())));
            }
        }
        let inv_sac = 1.0 / self.critical_adhesional_slip();
        let fz = self.geometry.load;
        parallel::install(|| {
            (
                slip.par_chunks(TIRE_PAR_CHUNK),
                out.mu.par_chunks_mut(TIRE_PAR_CHUNK),
                out.force.par_chunks_mut(TIRE_PAR_CHUNK),
                out.adhesion_ratio.par_chunks_mut(TIRE_PAR_CHUNK),
                out.sliding_ratio.par_chunks_mut(TIRE_PAR_CHUNK),
                out.adhesional_slip.par_chunks_mut(TIRE_PAR_CHUNK),
            )
                .into_par_iter()
                .try_for_each(|(s, mu, f, aa, as_, sa)| {
                    let blocks = s.len() / BLOCK * BLOCK;
                    let mut b = [Breakaway::STICK; BLOCK];
                    let (mut ra, mut ln_ra) = ([0.0; BLOCK], [0.0; BLOCK]);
                    for j in (0..blocks).step_by(BLOCK) {
                        for i in 0..BLOCK {
                            // interior slips here; S = 0 and S = 1 are patched below
                            let x = s[j + i];
                            let x = if x > 0.0 && x < 1.0 { x } else { 0.5 };
                            ra[i] = x / (1.0 - x) * inv_sac;
                        }
                        for i in 0..BLOCK {
                            ln_ra[i] = ra[i].ln();
                        }
                        self.solver.solve_block(&ln_ra, &mut b)?;
                        for i in 0..BLOCK {
                            let x = s[j + i];
                            let (bb, m) = if x > 0.0 && x < 1.0 {
                                (b[i], self.mu0 * self.force.mu_ratio_at(&b[i], ra[i]))
                            } else {
                                self.at(x, inv_sac)?
                            };
                            mu[j + i] = m;
                            f[j + i] = m * fz;
                            aa[j + i] = bb.adhesion;
                            as_[j + i] = bb.sliding;
                            sa[j + i] = adhesional_slip(x);
                        }
                    }
                    for i in blocks..s.len() {
                        let (b, m) = self.at(s[i], inv_sac)?;
                        mu[i] = m;
                        f[i] = m * fz;
                        aa[i] = b.adhesion;
                        as_[i] = b.sliding;
                        sa[i] = adhesional_slip(s[i]);
                    }
                    Ok(())
                })
        })
    }

    /// The slip, from the sliding ratio α_s at the breakaway point: r_a = α_s^(1−n)/(4α_a)^n,
    /// S_a = r_a S*_aC, S = S_a/(1 + S_a).
    pub fn slip_at_sliding_ratio(&self, sliding: f64) -> f64 {
        let n = self.n;
        let adhesion = 1.0 - sliding;
        let ln_ra = (1.0 - n) * sliding.ln() - n * (4.0 * adhesion).ln();
        let sa = (ln_ra + self.critical_adhesional_slip().ln()).exp();
        if sa.is_infinite() {
            1.0
        } else {
            sa / (1.0 + sa)
        }
    }

    /// The maximum of μ(S).
    ///
    /// Setting dμ/dα_a = 0 in the self-consistent model (module [`brush`]) gives, for any n,
    /// `α_a* = (2 − γ(2 − n))/(2 − γ(3 − 2n))`, i.e. α_s* = γ(1 − n)/(γ(3 − 2n) − 2), a
    /// maximum inside (0, 1) exactly when γ(2 − n) > 2; for n = 0 these are Eqs. 38–40
    /// (α_s* = γ/(3γ − 2), μ_max/μ_0 = (4γ − 3)/(3 − 2/γ)², S_max by Eq. 39). Otherwise μ rises
    /// monotonically to full sliding: for n = 0 to μ_0 at S*_C (kept up to S = 1), for n > 0 to
    /// the locked-wheel value (3/2) 4^(1−n) B(2 − n, 2 − n) μ_0 at S = 1. (The closed form
    /// beyond n = 0 is derived here, not printed in the paper; the tests check it against a
    /// numerical maximisation.)
    pub fn peak(&self) -> Peak {
        let (n, g) = (self.n, self.gamma());
        let critical_slip = if n == 0.0 { Some(self.critical_slip()) } else { None };
        if g * (2.0 - n) > 2.0 {
            let sliding = g * (1.0 - n) / (g * (3.0 - 2.0 * n) - 2.0);
            let adhesion = (2.0 - g * (2.0 - n)) / (2.0 - g * (3.0 - 2.0 * n));
            let b = Breakaway { adhesion, sliding, ln_adhesion: adhesion.ln(), ln_sliding: sliding.ln() };
            let mu = self.mu0 * self.force.mu_ratio(&b);
            Peak {
                slip: self.slip_at_sliding_ratio(sliding),
                mu,
                adhesion_ratio: adhesion,
                sliding_ratio: sliding,
                interior: true,
                critical_slip,
            }
        } else if n == 0.0 {
            Peak {
                slip: self.critical_slip(),
                mu: self.mu0,
                adhesion_ratio: 0.0,
                sliding_ratio: 1.0,
                interior: false,
                critical_slip,
            }
        } else {
            Peak {
                slip: 1.0,
                mu: self.mu0 * self.force.locked(),
                adhesion_ratio: 0.0,
                sliding_ratio: 1.0,
                interior: false,
                critical_slip,
            }
        }
    }
}

#[cfg(test)]
#[path = "tests/brush.rs"]
mod tests;
