//! The breakaway point and μ(S) of the non-Amontons brush model (Eqs. 18–34, docs/model.md §6).
//!
//! Along the contact x = ξ/l ∈ [0, 1] the pressure is p = 4 p_m x(1 − x) (Eq. 18). A bristle
//! sticks from the leading edge while its stress k_x S_a ξ (Eq. 19) is below the static limit
//! μ_s (p/p_m)^(−n) p, and slides behind the breakaway point a = α_a l under the kinetic stress
//! μ_0 (p/p_m)^(−n) p (Eqs. 21–23). With r_a = S_a/S*_aC (Eq. 31) the breakaway condition
//! (Eq. 28 as docs/model.md §6 reads it, consistent with Eqs. 30–34) is
//!
//! ```text
//! ¼ [4 α_a (1 − α_a)]^(1−n) = r_a α_a   ⇔   r_a (4 α_a)^n = (1 − α_a)^(1−n).
//! ```
//!
//! * n = 0: α_s = 1 − α_a = min(r_a, 1) (Eq. 30): full sliding from r_a = 1, i.e. S = S*_C.
//! * n = 1/3: α_a² − (r³ + 2) α_a + 1 = 0, r³ = 4 r_a³ (Eq. 33), smaller root (Eq. 34), taken
//!   as 2/(r³ + 2 + √(r³(r³ + 4))) so that neither α_a nor α_s = 1 − α_a cancels.
//! * any 0 < n < 1: the equation in logarithms, `n ln(4α_a) + ln r_a = (1 − n) ln(1 − α_a)`,
//!   has exactly one root in (0, 1) for every finite r_a > 0 (the left side increases, the right
//!   decreases in α_a): the patch never slides entirely before S = 1 (the paper's main result).
//!   It is solved for the smaller of α_a, α_s, whose logarithm u makes both sides of the form
//!   Φ(u) = c₁ u − c₂ ln(1 − eᵘ) − K, u ≤ −ln 2: Φ increases and is convex, so Newton's method
//!   started at the asymptote u₀ = K/c₁ (where Φ ≥ 0) descends monotonically onto the root
//!   without overshoot — a bracketed iteration by construction, with the bracket
//!   [(K − c₂ ln 2)/c₁, min(u₀, −ln 2)] checked on every step.
//!
//! The force (Eq. 27, with the beta function B(2 − n, 2 − n) = Γ(2 − n)²/Γ(4 − 2n)) divided by
//! F_z = (2/3) w p_m l (Eq. 24) is
//!
//! ```text
//! μ/μ_0 = 3γ r_a α_a² + (3/2) 4^(1−n) [B(2 − n, 2 − n) − B(α_a; 2 − n, 2 − n)],   γ = μ_s/μ_0,
//! ```
//!
//! and the stick term is evaluated as 3γ 4^(−n) α_a^(2−n) α_s^(1−n) (the breakaway condition
//! substituted for r_a), which stays finite up to S = 1 where r_a = ∞ and α_a = 0.

use crate::error::{Error, Result};
use crate::tire::beta::SymmetricBeta;
use crate::tolerances::{
    BRUSH_ROOT_MAX_ITER, BRUSH_ROOT_UTOL, BRUSH_TABLE_ASYMPTOTE_TOL, BRUSH_TABLE_MAX_NODES, BRUSH_TABLE_STEP,
};

/// The exponent n = 1/3 (Hertzian asperities) for which Eq. 34 is used; compared exactly.
pub const N_HERTZ: f64 = 1.0 / 3.0;

/// The split of the contact at the breakaway point, each share with its logarithm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Breakaway {
    /// Adhesion ratio α_a = a/l (stick share of the contact length).
    pub adhesion: f64,
    /// Sliding ratio α_s = 1 − α_a.
    pub sliding: f64,
    /// ln α_a (−∞ when α_a = 0).
    pub ln_adhesion: f64,
    /// ln α_s (−∞ when α_s = 0).
    pub ln_sliding: f64,
}

impl Breakaway {
    /// From the smaller share given by its logarithm `u ≤ −ln 2`; `small_is_sliding` says which.
    #[inline]
    fn from_small(u: f64, small_is_sliding: bool) -> Self {
        let small = u.exp();
        let large = 1.0 - small;
        let ln_large = (-small).ln_1p();
        if small_is_sliding {
            Breakaway { adhesion: large, sliding: small, ln_adhesion: ln_large, ln_sliding: u }
        } else {
            Breakaway { adhesion: small, sliding: large, ln_adhesion: u, ln_sliding: ln_large }
        }
    }

    /// Free rolling: the whole contact sticks.
    pub const STICK: Breakaway =
        Breakaway { adhesion: 1.0, sliding: 0.0, ln_adhesion: 0.0, ln_sliding: f64::NEG_INFINITY };
    /// The whole contact slides.
    pub const SLIDE: Breakaway =
        Breakaway { adhesion: 0.0, sliding: 1.0, ln_adhesion: f64::NEG_INFINITY, ln_sliding: 0.0 };
}

/// ln r_a = ln(S_a/S*_aC) for a slip S in [0, 1]: −∞ at S = 0, +∞ at S = 1.
#[inline]
pub fn ln_ratio(slip: f64, ln_critical_adhesional_slip: f64) -> f64 {
    slip.ln() - (-slip).ln_1p() - ln_critical_adhesional_slip
}

/// The breakaway point for exponent `n` in [0, 1) at ln r_a (`±∞` allowed: S = 1 or S = 0).
///
/// # Errors
/// [`Error::NoConvergence`] if Newton's iteration (general n) did not meet
/// [`BRUSH_ROOT_UTOL`] in [`BRUSH_ROOT_MAX_ITER`] steps — not observed; it would mean rounding
/// trouble, and is reported rather than returned as a number.
#[inline]
pub fn breakaway(n: f64, ln_ra: f64) -> Result<Breakaway> {
    match breakaway_closed(n, ln_ra) {
        Some(b) => Ok(b),
        None => breakaway_newton(n, ln_ra),
    }
}

/// The breakaway point where it needs no iteration: the limits ln r_a = ±∞, n = 0 (Eq. 30)
/// and n = 1/3 (Eq. 34); None for the general n.
#[inline]
fn breakaway_closed(n: f64, ln_ra: f64) -> Option<Breakaway> {
    if ln_ra == f64::NEG_INFINITY {
        Some(Breakaway::STICK)
    } else if ln_ra == f64::INFINITY {
        Some(Breakaway::SLIDE)
    } else if n == 0.0 {
        Some(breakaway_amontons(ln_ra))
    } else if n == N_HERTZ {
        Some(breakaway_hertz(ln_ra))
    } else {
        None
    }
}

/// n = 0 (Eq. 30): α_s = min(r_a, 1).
#[inline]
pub fn breakaway_amontons(ln_ra: f64) -> Breakaway {
    if ln_ra >= 0.0 {
        Breakaway::SLIDE
    } else if ln_ra <= -std::f64::consts::LN_2 {
        Breakaway::from_small(ln_ra, true)
    } else {
        let s = ln_ra.exp();
        Breakaway { adhesion: 1.0 - s, sliding: s, ln_adhesion: (-s).ln_1p(), ln_sliding: ln_ra }
    }
}

/// n = 1/3 (Eq. 34): α_a = 2/(r³ + 2 + √(r³(r³ + 4))), α_s = (r³ + √(r³(r³ + 4)))/(same).
#[inline]
pub fn breakaway_hertz(ln_ra: f64) -> Breakaway {
    let ln_r3 = 4f64.ln() + 3.0 * ln_ra;
    if ln_r3 > 600.0 {
        // α_a = 1/r³ − 1/r⁹ + …: the first term is exact in double precision.
        return Breakaway::from_small(-ln_r3, false);
    }
    if ln_r3 < -600.0 {
        // α_s = √r³ − r³/2 + …: the first term is exact in double precision.
        return Breakaway::from_small(0.5 * ln_r3, true);
    }
    let r3 = ln_r3.exp();
    let root = (r3 * (r3 + 4.0)).sqrt();
    let den = r3 + 2.0 + root;
    let (a, s) = (2.0 / den, (r3 + root) / den);
    Breakaway { adhesion: a, sliding: s, ln_adhesion: a.ln(), ln_sliding: s.ln() }
}

/// The coefficients (c₁, c₂, K) of Φ(u) = c₁ u − c₂ ln(1 − eᵘ) − K for exponent n at ln r_a,
/// and whether the unknown u is ln α_s (else ln α_a).
#[inline]
fn coefficients(n: f64, ln_ra: f64) -> (f64, f64, f64, bool) {
    let c = n * 4f64.ln() + ln_ra;
    // r_a ≤ 1/2 ⇔ α_s ≤ 1/2: solve for u = ln α_s, else for u = ln α_a.
    if ln_ra <= -std::f64::consts::LN_2 {
        (1.0 - n, n, c, true)
    } else {
        (n, 1.0 - n, -c, false)
    }
}

/// The shares after the final Newton step Δu from u (eᵘ = e, ln(1 − eᵘ) = l1).
#[inline]
fn finish(e: f64, l1: f64, u: f64, step: f64, small_is_sliding: bool) -> Breakaway {
    if step.abs() > BRUSH_ROOT_UTOL {
        // |u| > 1e7: the share underflows; no expansion in Δu
        return Breakaway::from_small(u - step, small_is_sliding);
    }
    // e^(u − Δu) = e (1 − Δu + Δu²/2) and ln(1 − e^(u−Δu)) = l1 − (e^(u−Δu) − e)/(1 − e),
    // both to O(Δu³) ≤ 1e-24 relative: no further exp or log.
    let small = e * (1.0 - step * (1.0 - 0.5 * step));
    let ln_large = l1 - (small - e) / (1.0 - e);
    let (u, large) = (u - step, 1.0 - small);
    if small_is_sliding {
        Breakaway { adhesion: large, sliding: small, ln_adhesion: ln_large, ln_sliding: u }
    } else {
        Breakaway { adhesion: small, sliding: large, ln_adhesion: u, ln_sliding: ln_large }
    }
}

/// Newton's iteration on Φ from `start` (clamped into the bracket), the share from the last
/// step (module docs): a step from the left of the root lands right of it (Φ convex), and from
/// there the iterates descend monotonically; the error after a step |Δu| is ≤ Δu².
#[inline]
fn newton(c1: f64, c2: f64, k: f64, small_is_sliding: bool, start: f64) -> Result<Breakaway> {
    let lo = (k - c2 * std::f64::consts::LN_2) / c1;
    let hi = (k / c1).min(-std::f64::consts::LN_2);
    // max-then-min, not clamp: lo and hi coincide at r_a = 1/2 and may cross by rounding.
    let mut u = if start.is_nan() { k / c1 } else { start }.max(lo).min(hi);
    if u == f64::NEG_INFINITY {
        // K/c₁ overflows (c₁ = n or 1 − n below ~1e-300): the smaller share underflows to 0.
        return Ok(Breakaway::from_small(u, small_is_sliding));
    }
    for _ in 0..BRUSH_ROOT_MAX_ITER {
        let e = u.exp();
        let l1 = (-e).ln_1p();
        let phi = c1 * u - c2 * l1 - k;
        let dphi = c1 + c2 * e / (1.0 - e);
        let step = phi / dphi;
        if step.abs() <= BRUSH_ROOT_UTOL.max(4.0 * f64::EPSILON * u.abs()) {
            return Ok(finish(e, l1, u, step, small_is_sliding));
        }
        u = (u - step).max(lo).min(hi);
    }
    Err(Error::NoConvergence {
        method: "brush breakaway (Newton in ln α)",
        reason: format!("Φ(u) = {c1} u − {c2} ln(1 − eᵘ) − {k}: no convergence in {BRUSH_ROOT_MAX_ITER} steps, last u = {u}"),
    })
}

/// Any 0 < n < 1: Newton's method on Φ for the smaller share started at the asymptote
/// u₀ = K/c₁ (module docs). The reference solver; [`BreakawaySolver`] starts closer.
pub fn breakaway_newton(n: f64, ln_ra: f64) -> Result<Breakaway> {
    let (c1, c2, k, small_is_sliding) = coefficients(n, ln_ra);
    newton(c1, c2, k, small_is_sliding, k / c1)
}

/// A cubic Hermite table of the root u(ln r_a) on one side of r_a = 1/2.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct StartTable {
    rho0: f64,
    inv_h: f64,
    h: f64,
    /// (u, du/dρ) at ρ₀ + j h.
    pub(crate) nodes: Vec<(f64, f64)>,
}

impl StartTable {
    /// Nodes from `lo` to `hi` (ρ = ln r_a) spaced at most `h_max`, the last exactly at `hi` (so
    /// that every node is on the same side of r_a = 1/2); empty if lo ≥ hi.
    fn build(n: f64, lo: f64, hi: f64, h_max: f64) -> Result<Self> {
        // At most BRUSH_TABLE_MAX_NODES (n or 1 − n below ~1e-2 would ask for more): a coarser
        // table only costs Newton steps, not accuracy.
        let count = if hi > lo && (hi - lo).is_finite() {
            (((hi - lo) / h_max).ceil().min(BRUSH_TABLE_MAX_NODES as f64 - 1.0) as usize) + 1
        } else {
            0
        };
        let h = if count > 1 { (hi - lo) / (count - 1) as f64 } else { h_max };
        let nodes = (0..count)
            .map(|j| {
                let rho = if j + 1 == count { hi } else { lo + j as f64 * h };
                let (c1, c2, _, small_is_sliding) = coefficients(n, rho);
                let b = breakaway_newton(n, rho)?;
                let (u, e) =
                    if small_is_sliding { (b.ln_sliding, b.sliding) } else { (b.ln_adhesion, b.adhesion) };
                // Φ(u) = K(ρ), dK/dρ = ±1 (α_s side / α_a side): du/dρ = ±1/Φ'(u).
                let dphi = c1 + c2 * e / (1.0 - e);
                Ok((u, if small_is_sliding { 1.0 / dphi } else { -1.0 / dphi }))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(StartTable { rho0: lo, inv_h: 1.0 / h, h, nodes })
    }

    /// The interpolated u at ρ, or None outside the table.
    #[inline]
    pub(crate) fn start(&self, rho: f64) -> Option<f64> {
        let t = (rho - self.rho0) * self.inv_h;
        if t.is_nan() || t < 0.0 || t >= (self.nodes.len().saturating_sub(1)) as f64 {
            return None;
        }
        let j = t as usize;
        let f = t - j as f64;
        let ((u0, d0), (u1, d1)) = (self.nodes[j], self.nodes[j + 1]);
        let (f2, f3) = (f * f, f * f * f);
        let h00 = 2.0 * f3 - 3.0 * f2 + 1.0;
        let h10 = f3 - 2.0 * f2 + f;
        let h01 = 3.0 * f2 - 2.0 * f3;
        let h11 = f3 - f2;
        Some(h00 * u0 + h01 * u1 + self.h * (h10 * d0 + h11 * d1))
    }
}

/// The breakaway point for one exponent n, with Newton's iteration started from a table where
/// the asymptote is poor (so that one step reaches rounding; [`BRUSH_TABLE_ASYMPTOTE_TOL`],
/// [`BRUSH_TABLE_STEP`]), and the closed forms for n = 0 and n = 1/3.
#[derive(Debug, Clone, PartialEq)]
pub struct BreakawaySolver {
    n: f64,
    /// ρ ≤ −ln 2 (unknown ln α_s) and ρ > −ln 2 (unknown ln α_a); empty for n = 0, 1/3.
    pub(crate) tables: [StartTable; 2],
}

impl BreakawaySolver {
    /// The solver for `n` in [0, 1) (checked by the caller).
    ///
    /// # Errors
    /// [`Error::NoConvergence`] if a table root failed (not observed).
    pub fn new(n: f64) -> Result<Self> {
        let empty = || StartTable { rho0: 0.0, inv_h: 1.0, h: 1.0, nodes: Vec::new() };
        if n == 0.0 || n == N_HERTZ {
            return Ok(BreakawaySolver { n, tables: [empty(), empty()] });
        }
        let (ln4, ln2, tol) = (4f64.ln(), std::f64::consts::LN_2, BRUSH_TABLE_ASYMPTOTE_TOL);
        // The asymptote's error in u is ≈ (c₂/c₁) × the smaller share at u₀: tabulate where
        // that exceeds `tol` (module docs for c₁, c₂ on each side).
        let lo_s = (1.0 - n) * (tol * (1.0 - n) / n).ln() - n * ln4;
        let hi_a = -n * (tol * n / (1.0 - n)).ln() - n * ln4;
        Ok(BreakawaySolver {
            n,
            tables: [
                StartTable::build(n, lo_s, -ln2, BRUSH_TABLE_STEP * (1.0 - n))?,
                StartTable::build(n, -ln2 + 1e-12, hi_a, BRUSH_TABLE_STEP * n)?,
            ],
        })
    }

    /// The breakaway point at ln r_a (`±∞` allowed).
    #[inline]
    pub fn solve(&self, ln_ra: f64) -> Result<Breakaway> {
        let n = self.n;
        if let Some(b) = breakaway_closed(n, ln_ra) {
            return Ok(b);
        }
        let (c1, c2, k, small_is_sliding) = coefficients(n, ln_ra);
        let table = &self.tables[usize::from(!small_is_sliding)];
        let start = table.start(ln_ra).unwrap_or(k / c1);
        newton(c1, c2, k, small_is_sliding, start)
    }

    /// [`BreakawaySolver::solve`] for [`BLOCK`] finite ln r_a at once, stage by stage (every
    /// stage a loop over independent points), so that the latency of one point's chain of
    /// ln → exp → ln1p → division overlaps with the others'. The same operations as `solve`;
    /// a point whose first Newton step is not final (not observed) continues in `solve`.
    ///
    /// # Errors
    /// As [`BreakawaySolver::solve`].
    #[inline]
    pub fn solve_block(&self, ln_ra: &[f64; BLOCK], out: &mut [Breakaway; BLOCK]) -> Result<()> {
        let n = self.n;
        if n == 0.0 || n == N_HERTZ || ln_ra.iter().any(|v| !v.is_finite()) {
            for (o, &l) in out.iter_mut().zip(ln_ra) {
                *o = self.solve(l)?;
            }
            return Ok(());
        }
        let mut c = [(0.0, 0.0, 0.0, false); BLOCK];
        let mut u = [0.0; BLOCK];
        for i in 0..BLOCK {
            c[i] = coefficients(n, ln_ra[i]);
            let (c1, c2, k, side) = c[i];
            let start = self.tables[usize::from(!side)].start(ln_ra[i]).unwrap_or(k / c1);
            let lo = (k - c2 * std::f64::consts::LN_2) / c1;
            let hi = (k / c1).min(-std::f64::consts::LN_2);
            u[i] = start.max(lo).min(hi);
        }
        let mut e = [0.0; BLOCK];
        for i in 0..BLOCK {
            e[i] = u[i].exp();
        }
        let mut l1 = [0.0; BLOCK];
        for i in 0..BLOCK {
            l1[i] = (-e[i]).ln_1p();
        }
        for i in 0..BLOCK {
            let (c1, c2, k, side) = c[i];
            let step = (c1 * u[i] - c2 * l1[i] - k) / (c1 + c2 * e[i] / (1.0 - e[i]));
            // (u = −∞: the share underflows; `newton` returns it)
            if u[i] > f64::NEG_INFINITY && step.abs() <= BRUSH_ROOT_UTOL.max(4.0 * f64::EPSILON * u[i].abs())
            {
                out[i] = finish(e[i], l1[i], u[i], step, side);
            } else {
                out[i] = newton(c1, c2, k, side, u[i] - step)?;
            }
        }
        Ok(())
    }
}

/// Points per block of [`BreakawaySolver::solve_block`].
pub const BLOCK: usize = 8;

/// μ/μ_0 of the power-law brush model for one exponent n and ratio γ (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct PowerLawForce {
    n: f64,
    beta: SymmetricBeta,
    /// 3γ 4^(−n).
    stick: f64,
    /// (3/2) 4^(1−n).
    slide: f64,
    /// 3γ.
    gamma3: f64,
}

impl PowerLawForce {
    /// For `n` in [0, 1) and γ = μ_s/μ_0 > 0 (checked by the caller).
    pub fn new(n: f64, gamma: f64) -> Self {
        let four_n = 4f64.powf(n);
        PowerLawForce {
            n,
            beta: SymmetricBeta::new(2.0 - n),
            stick: 3.0 * gamma / four_n,
            slide: 6.0 / four_n,
            gamma3: 3.0 * gamma,
        }
    }

    /// The beta function of the sliding term, a = 2 − n.
    pub fn beta(&self) -> &SymmetricBeta {
        &self.beta
    }

    /// The stick term 3γ r_a α_a² of μ/μ_0.
    #[inline]
    pub fn stick_term(&self, b: &Breakaway) -> f64 {
        let n = self.n;
        self.stick * ((2.0 - n) * b.ln_adhesion + (1.0 - n) * b.ln_sliding).exp()
    }

    /// The sliding term (3/2) 4^(1−n) ∫_{α_a}^1 (x(1 − x))^(1−n) dx of μ/μ_0.
    #[inline]
    pub fn slide_term(&self, b: &Breakaway) -> f64 {
        // ∫_{α_a}^1 = B(α_s; a, a) by the symmetry x → 1 − x.
        self.slide * self.beta.lower(b.sliding, b.ln_sliding, b.adhesion, b.ln_adhesion)
    }

    /// μ/μ_0 at the breakaway point `b`.
    #[inline]
    pub fn mu_ratio(&self, b: &Breakaway) -> f64 {
        self.stick_term(b) + self.slide_term(b)
    }

    /// μ/μ_0 at the breakaway point `b` of ratio r_a = S_a/S*_aC (finite; the stick term is then
    /// 3γ r_a α_a², one multiplication instead of a power).
    #[inline]
    pub fn mu_ratio_at(&self, b: &Breakaway, ra: f64) -> f64 {
        self.gamma3 * ra * b.adhesion * b.adhesion + self.slide_term(b)
    }

    /// μ/μ_0 of the locked wheel (S = 1, full sliding): (3/2) 4^(1−n) B(2 − n, 2 − n).
    pub fn locked(&self) -> f64 {
        self.slide * self.beta.complete()
    }
}
