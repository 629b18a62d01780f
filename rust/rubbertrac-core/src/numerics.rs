//! Quadrature and root finding shared by [`crate::contact`] and [`crate::friction`].
//!
//! Hand-written on purpose: both run inside rayon workers millions of times per friction map,
//! on closures that borrow per-point state, and must neither allocate nor box the integrand;
//! their stopping rules are the tolerances of [`crate::tolerances`]. The algorithms are the
//! textbook ones: adaptive Gauss–Kronrod 7/15 with QUADPACK's error estimate (Piessens et al.,
//! *QUADPACK*, 1983, routine QK15/QAG) and Brent's zero finder (Brent, *Algorithms for
//! Minimization without Derivatives*, 1973, ch. 4; the same as SciPy's `brentq`).

use crate::error::{Error, Result};
use crate::tolerances::MINIMIZE_MAX_ITER;

/// Kronrod abscissae of the 15-point rule on [−1, 1] (the positive half; QUADPACK's XGK).
#[allow(clippy::excessive_precision)]
const XGK: [f64; 8] = [
    0.991_455_371_120_812_639_206_854_697_526_329,
    0.949_107_912_342_758_524_526_189_684_047_851,
    0.864_864_423_359_769_072_789_712_788_640_926,
    0.741_531_185_599_394_439_863_864_773_280_788,
    0.586_087_235_467_691_130_294_144_845_693_013,
    0.405_845_151_377_397_166_906_606_412_076_961,
    0.207_784_955_007_898_467_600_689_403_773_245,
    0.0,
];
/// Kronrod weights (QUADPACK's WGK).
#[allow(clippy::excessive_precision)]
const WGK: [f64; 8] = [
    0.022_935_322_010_529_224_963_732_008_058_970,
    0.063_092_092_629_978_553_290_700_663_189_204,
    0.104_790_010_322_250_183_839_876_322_541_518,
    0.140_653_259_715_525_918_745_189_590_510_238,
    0.169_004_726_639_267_902_826_583_426_598_550,
    0.190_350_578_064_785_409_913_256_402_421_014,
    0.204_432_940_075_298_892_414_161_999_234_649,
    0.209_482_141_084_727_828_012_999_174_891_714,
];
/// Gauss weights of the embedded 7-point rule, at XGK[1], XGK[3], XGK[5], XGK[7] (QUADPACK's WG).
#[allow(clippy::excessive_precision)]
const WG: [f64; 4] = [
    0.129_484_966_168_869_693_270_611_432_679_082,
    0.279_705_391_489_276_667_901_467_771_423_780,
    0.381_830_050_505_118_944_950_369_775_488_975,
    0.417_959_183_673_469_387_755_102_040_816_327,
];

/// Most subintervals [`integrate`] keeps (bisections beyond are not needed by any integrand of
/// the crate: smooth or with a few kinks; reaching it reports `converged = false`).
pub const QUAD_MAX_INTERVALS: usize = 64;

/// One 15-point Gauss–Kronrod panel: (Kronrod value, QUADPACK error estimate).
#[inline]
pub fn gk15(f: &mut impl FnMut(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let fc = f(c);
    let mut kron = fc * WGK[7];
    let mut gauss = fc * WG[3];
    let mut resabs = kron.abs();
    let mut fv1 = [0.0; 7];
    let mut fv2 = [0.0; 7];
    for j in 0..7 {
        let dx = h * XGK[j];
        let (f1, f2) = (f(c - dx), f(c + dx));
        fv1[j] = f1;
        fv2[j] = f2;
        kron += WGK[j] * (f1 + f2);
        resabs += WGK[j] * (f1.abs() + f2.abs());
        if j % 2 == 1 {
            gauss += WG[j / 2] * (f1 + f2);
        }
    }
    let mean = kron * 0.5;
    let mut resasc = WGK[7] * (fc - mean).abs();
    for j in 0..7 {
        resasc += WGK[j] * ((fv1[j] - mean).abs() + (fv2[j] - mean).abs());
    }
    let (kron, resabs, resasc) = (kron * h, resabs * h.abs(), resasc * h.abs());
    let mut err = ((kron - gauss * h) * 1.0).abs();
    if resasc != 0.0 && err != 0.0 {
        err = resasc * (200.0 * err / resasc).powf(1.5).min(1.0);
    }
    let floor = 50.0 * f64::EPSILON * resabs;
    if resabs > f64::MIN_POSITIVE / (50.0 * f64::EPSILON) && err < floor {
        err = floor;
    }
    (kron, err)
}

/// The result of [`integrate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadrature {
    /// The integral.
    pub value: f64,
    /// The estimated absolute error.
    pub error: f64,
    /// Whether the estimate met the tolerance within [`QUAD_MAX_INTERVALS`] subintervals.
    pub converged: bool,
}

/// ∫_a^b f by globally adaptive Gauss–Kronrod 7/15 (QUADPACK QAG): the panel with the largest
/// error is bisected until the summed error estimate is ≤ max(`atol`, `rtol` |value|).
/// Allocation-free (a fixed stack of [`QUAD_MAX_INTERVALS`] panels).
pub fn integrate(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, rtol: f64, atol: f64) -> Quadrature {
    if a == b {
        return Quadrature { value: 0.0, error: 0.0, converged: true };
    }
    let mut lo = [0.0; QUAD_MAX_INTERVALS];
    let mut hi = [0.0; QUAD_MAX_INTERVALS];
    let mut val = [0.0; QUAD_MAX_INTERVALS];
    let mut err = [0.0; QUAD_MAX_INTERVALS];
    let (v0, e0) = gk15(&mut f, a, b);
    lo[0] = a;
    hi[0] = b;
    val[0] = v0;
    err[0] = e0;
    let mut n = 1;
    loop {
        let total: f64 = val[..n].iter().sum();
        let total_err: f64 = err[..n].iter().sum();
        if total_err <= atol.max(rtol * total.abs()) || !total.is_finite() {
            return Quadrature { value: total, error: total_err, converged: total.is_finite() };
        }
        if n == QUAD_MAX_INTERVALS {
            return Quadrature { value: total, error: total_err, converged: false };
        }
        // bisect the panel with the largest error
        let mut k = 0;
        for i in 1..n {
            if err[i] > err[k] {
                k = i;
            }
        }
        let (a1, b1) = (lo[k], hi[k]);
        let m = 0.5 * (a1 + b1);
        if m <= a1 || m >= b1 {
            // the panel cannot be split in floating point: the estimate is what it is
            return Quadrature { value: total, error: total_err, converged: false };
        }
        let (vl, el) = gk15(&mut f, a1, m);
        let (vr, er) = gk15(&mut f, m, b1);
        lo[k] = a1;
        hi[k] = m;
        val[k] = vl;
        err[k] = el;
        lo[n] = m;
        hi[n] = b1;
        val[n] = vr;
        err[n] = er;
        n += 1;
    }
}

/// A root of f in [a, b] by Brent's method, given the ends `(a, f(a))` and `(b, f(b))` with
/// f values of opposite signs (or one of them 0). Stops when the bracket is shorter than 2 (`xtol` + 2ε|x|) or
/// |f(x)| ≤ `ftol`. Returns (x, f(x)). Fails (NoConvergence) after `max_iter` steps.
pub fn brent_root(
    mut f: impl FnMut(f64) -> f64,
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    xtol: f64,
    ftol: f64,
    max_iter: usize,
) -> Result<(f64, f64)> {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fa == 0.0 {
        return Ok((a, fa));
    }
    if fb == 0.0 {
        return Ok((b, fb));
    }
    if fa.signum() == fb.signum() || fa.is_nan() || fb.is_nan() {
        return Err(Error::NoConvergence {
            method: "Brent root finding",
            reason: format!("f({a}) = {fa} and f({b}) = {fb} do not bracket a root"),
        });
    }
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (b - a, b - a);
    for _ in 0..max_iter {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * xtol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb.abs() <= ftol {
            return Ok((b, fb));
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            // inverse quadratic interpolation or secant
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
        if fb.is_nan() {
            return Err(Error::NoConvergence {
                method: "Brent root finding",
                reason: format!("f({b}) is NaN"),
            });
        }
    }
    Err(Error::NoConvergence {
        method: "Brent root finding",
        reason: format!("{max_iter} iterations, bracket [{b}, {c}], f = {fb}"),
    })
}

#[cfg(test)]
#[path = "tests/numerics.rs"]
mod tests;

/// Brent's minimisation of `f` on [a, b] (golden section with parabolic steps; R. P. Brent,
/// *Algorithms for Minimization without Derivatives*, 1973, ch. 5). Returns the best of the
/// interior iterate and the two end points, with its value.
///
/// Converges to a local minimum of a continuous `f` to within `xtol·(1 + |x|)`. The one
/// scalar minimiser of the project: the self-affine fits, the WLF and isotherm fits, and the
/// Python layer (through the binding's `minimize_scalar`) all use it.
pub fn brent_minimize(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, xtol: f64) -> Result<(f64, f64)> {
    let golden = 0.5 * (3.0 - 5f64.sqrt());
    let (mut a, mut b) = (a.min(b), a.max(b));
    let (fa, fb) = (f(a), f(b));
    let ends = if fa <= fb { (a, fa) } else { (b, fb) };
    let mut x = a + golden * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    let mut converged = false;
    for _ in 0..MINIMIZE_MAX_ITER {
        let xm = 0.5 * (a + b);
        let tol1 = xtol * (1.0 + x.abs());
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            converged = true;
            break;
        }
        let mut golden_step = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            } else {
                q = -q;
            }
            let e_prev = e;
            e = d;
            if p.abs() < (0.5 * q * e_prev).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden_step = false;
            }
        }
        if golden_step {
            e = if x >= xm { a - x } else { b - x };
            d = golden * e;
        }
        let u = if d.abs() >= tol1 { x + d } else { x + tol1.copysign(d) };
        let fu = f(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    if !converged {
        return Err(Error::NoConvergence {
            method: "Brent minimisation",
            reason: format!("bracket [{a}, {b}] after {MINIMIZE_MAX_ITER} iterations"),
        });
    }
    Ok(if ends.1 < fx { ends } else { (x, fx) })
}
