//! Named numerical constants: tolerances, thresholds and defaults used by the kernels.
//!
//! Kept in one place so that a reader can see, and a maintainer can change, every numerical
//! choice that is not physics.

/// [`crate::surface::hdc::height_difference_correlation_at`] sums pairs directly when
/// `n_lags · N ≤ factor · L log2 L` (L the FFT length, ≈ 2N), else takes the lags from the
/// all-lag FFT. Measured on the 2-core machine (N = 10⁴…10⁶, 6 % dropouts): the FFT of all lags
/// costs as much as 65–115 directly summed lags, about 4–6 log2 L; factor 2 puts the switch at
/// ≈ 4 log2 L lags.
pub const HDC_DIRECT_WORK_FACTOR: f64 = 2.0;

/// Relative tolerance of 1-D minimisations in the self-affine fits (breakpoint in log λ).
pub const FIT_BREAK_XTOL: f64 = 1e-10;

/// Default longest run of NaN dropouts bridged by linear interpolation for a PSD, in samples.
pub const PSD_DEFAULT_MAX_GAP: usize = 8;

/// Default largest fraction of bridged samples a PSD accepts.
pub const PSD_DEFAULT_MAX_BRIDGED_FRACTION: f64 = 0.1;

/// A set of heights is *constant* — σ, skewness and kurtosis undefined, no roughness to fit —
/// when σ ≤ this × max |z| (rounding of the mean leaves σ ~ 1e-16 · |z| on exactly equal heights).
pub const CONSTANT_PROFILE_RTOL: f64 = 1e-12;

/// A summit window (docs/model.md §1, [`crate::surface::summits`]) yields a summit only when at least
/// this fraction of its samples is finite; sparser windows (mostly dropout) are skipped.
pub const SUMMIT_MIN_FINITE_FRACTION: f64 = 0.5;

/// Consistency factor of the MAD for a Gaussian: σ = MAD / Φ⁻¹(3/4) = 1.4826 · MAD.
pub const MAD_TO_SIGMA: f64 = 1.482_602_218_505_602;

/// Consistency factor of the mean absolute deviation for a Gaussian: σ = √(π/2) · E|z − median|,
/// the fallback robust scale of [`crate::surface::preprocess::despike`] when the MAD is 0.
pub const MEAN_ABS_DEV_TO_SIGMA: f64 = 1.253_314_137_315_500_3;

/// Default window of [`crate::surface::preprocess::despike`], in finite samples (odd). It must be
/// more than twice as long as the longest artefact to remove: the out-of-range plateaus of the
/// CAPTIF laser profiles span up to ~170 finite samples (0.0375 mm each).
pub const DESPIKE_WINDOW: usize = 401;

/// Default threshold k of [`crate::surface::preprocess::despike`], in robust standard deviations.
pub const DESPIKE_THRESHOLD: f64 = 6.0;

/// Default floor f of [`crate::surface::preprocess::despike`]: the local robust scale is never
/// taken below f × the row's robust scale (so flat stretches do not flag their noise).
pub const DESPIKE_FLOOR: f64 = 0.5;

/// Default maximum number of passes of [`crate::surface::preprocess::despike`] (each pass re-runs
/// the filter on the points the previous passes kept; it stops early when a pass removes none).
pub const DESPIKE_MAX_PASSES: usize = 5;

/// Largest polynomial degree [`crate::surface::preprocess::detrend`] accepts: the Legendre Gram
/// matrix of a full row is well conditioned far beyond, but higher degrees are not detrending.
pub const DETREND_MAX_DEGREE: usize = 32;

/// Iteration cap of [`crate::numerics::brent_minimize`], the project's one scalar minimiser (the
/// break of the self-affine fits, the WLF and isotherm shifts, the Python layer's refinements):
/// the bracket shrinks by at least the golden ratio every two steps, so 200 is never reached in
/// practice.
pub const MINIMIZE_MAX_ITER: usize = 200;

/// The NNLS passive-set subproblem is solved by Householder QR when every |R_ii| exceeds this ×
/// ε · max(m, n) · max |R_ii| (a condition number below ~1e12 for the small Prony problems),
/// else by the SVD, which handles rank-deficient sets of nearly collinear columns.
pub const NNLS_QR_RANK_FACTOR: f64 = 1e3;

/// First lag of the default range of the Eq. 8 fit, in samples: λ ≥ 3·dx. The first lags carry
/// the sensor noise (a constant 2σ_n² on C_z, relatively largest where C_z is smallest) and the
/// scanner's low-pass filtering; the PSD fit's default upper frequency, 2/3 of the Nyquist
/// frequency, is the same wavelength.
pub const FIT_HDC_FIRST_LAG_SAMPLES: f64 = 3.0;

/// Last lag of the default range of the Eq. 8 fit, as a fraction of the profile length L
/// (docs/model.md §1: C_z at lags > L/10 rests on few independent pairs).
pub const FIT_HDC_MAX_LAG_FRACTION: f64 = 0.1;

/// Density of the log-spaced points the self-affine fits use: an all-lag C_z is thinned to the
/// lag nearest each of this many log-uniform grid points per decade (uniform weights), a PSD is
/// averaged in bins of this many per decade.
pub const FIT_POINTS_PER_DECADE: f64 = 20.0;

/// Fewest points on each segment of the broken line for its three parameters to count as
/// determined; with fewer on the flat (sloped) side the fit reports ξ∥ (D) as not determined.
pub const FIT_MIN_SEGMENT_POINTS: usize = 3;

/// Fewest spectral values averaged in one log bin of the PSD fit (narrower bins at the lowest
/// frequencies are merged with the next): the log of a mean of n periodogram values is biased by
/// about −1/(2n) (−γ = −0.58 for n = 1).
pub const FIT_PSD_MIN_BIN_VALUES: usize = 4;

/// C_z values (m²) at or below this are not roughness: an rms height difference below 1 pm is
/// the rounding noise of the FFT sums of a constant profile (measured: ≤ 1e-30 m² for 10⁵
/// constant heights of 123 m).
pub const FIT_HDC_MIN_CZ: f64 = 1e-24;

/// Relative slack when comparing lags or frequencies with the bounds of a fit range (a lag k·dx
/// computed in floating point may miss a bound typed as a multiple of dx by an ulp).
pub const FIT_RANGE_SLACK: f64 = 1e-9;

/// A fitted slope within this many (Gauss–Newton) standard errors of zero is a plateau with
/// noise, not a power law: the self-affine fits then report D as not determined.
pub const FIT_MIN_SLOPE_SIGNIFICANCE: f64 = 3.0;

/// Cap of the local robust scale in [`crate::surface::preprocess::despike`], as a multiple of
/// the row's robust σ: a cluster of spikes that fills ~40 % of its windows inflates their MAD
/// 2–4-fold and would hide itself without it (measured on CAPTIF); rougher stretches of road
/// keep a threshold of up to k × this × σ.
pub const DESPIKE_SCALE_CAP: f64 = 2.0;

/// Real FFT lengths L from which a single profile is transformed by the parallel
/// `crate::fft::LongRealFft` instead of realfft on one core. Measured on 2 cores (one
/// transform, best of 5, realfft time / parallel time): 0.8 at L = 5·10⁵, 1.3 at 10⁶, 1.7 at
/// 2·10⁶, 1.8 … 2.0 from 4·10⁶ to 2·10⁷; below about 10⁶ the fork-join and the strided column pass
/// cost what the second core saves.
pub const LONG_FFT_MIN_LEN: usize = 1 << 20;

/// Adjacent columns gathered into one contiguous block by the column pass of
/// `crate::fft::LongRealFft` (each strided row access then reads this many complex values,
/// 16 bytes each; the block of n1 ≈ √n rows stays within the L2 cache).
pub const FFT_COLUMN_BLOCK: usize = 16;

/// Side of the square tiles (in complex values) in which `crate::fft::LongRealFft` converts
/// between natural order and its permuted layout (a tile of 32 × 32 values is 16 KB, in L1).
pub const FFT_TILE: usize = 32;

/// Most bins [`crate::surface::distribution::histogram`] accepts (a guard against allocating
/// gigabytes for a typo; 2²⁶ bins is far beyond any resolvable density).
pub const HISTOGRAM_MAX_BINS: usize = 1 << 26;

/// At and below this a, [`crate::surface::synth::tail_integral`] evaluates I_β(a) by its power
/// series, above by the rotated contour. Measured (tests/test_fit.py; against a SciPy QAWS +
/// QAWF quadrature and against each other): the series loses ~log10(cosh a) digits and more as
/// β → 3 (c_β a^(β−1) and a²/(2(3 − β)) cancel): relative 2e-15 at a = 1 for β ≤ 2.95,
/// 4e-13 at β = 2.99, 1e-13 … 2e-11 at a = 8; the contour's panels are at rounding level
/// (≤ 4e-14) from a = 1 up to 1e6 but fail below (1e-12 at a = 0.5 for β = 2.7, 1e-3 at
/// a = 0.1). So a = 1.
pub const IBETA_SERIES_MAX_A: f64 = 1.0;

/// Cap on the terms of the power series of I_β(a) and of 1 − sin(a)/a (a ≤ 3 needs ~20).
pub const IBETA_SERIES_MAX_TERMS: usize = 200;

/// Panel edges in s = a t of the 16-point Gauss–Legendre quadrature of the rotated-contour
/// integral J = (1/a) ∫₀^∞ (1 + is/a)^(−β) e^(−s) ds of I_β(a): doubling widths, so every panel
/// is a few units long against the decay e^(−s), truncated at s = 47 (e^(−47) = 4e-21).
pub const IBETA_CONTOUR_PANELS: [f64; 7] = [0.0, 1.0, 3.0, 7.0, 15.0, 31.0, 47.0];

/// The Eq. 9-implied C_z fit ([`crate::surface::fit::fit_hdc_eq9`]) starts from the Eq. 8 fit
/// with D lowered by this: measured, the Eq. 8 fit of Eq. 9-shaped tracks returns D too large by
/// 0.07 (D = 2.5) … 0.24 (D = 2.1).
pub const FIT_EQ9_START_D_SHIFT: f64 = 0.1;

/// … and ξ∥ multiplied by this (the Eq. 8 fit of Eq. 9-shaped tracks returns ξ∥ × 0.29).
pub const FIT_EQ9_START_XI_PAR_FACTOR: f64 = 3.4;

/// The Levenberg–Marquardt iteration of the Eq. 9-implied C_z fit keeps D in
/// (2 + this, 3 − this): I_β diverges as β = 7 − 2D → 1 or 3.
pub const FIT_EQ9_D_MARGIN: f64 = 1e-4;

/// Central-difference step in D and ln ξ∥ of the Jacobian of the Eq. 9-implied C_z fit (the
/// model is accurate to ~1e-14 relative, so the derivatives are good to ~1e-8).
pub const FIT_EQ9_FD_STEP: f64 = 1e-6;

/// The Eq. 9-implied C_z fit has converged when every component of a Levenberg–Marquardt step
/// in (D, ln ξ⊥, ln ξ∥) is below this.
pub const FIT_EQ9_XTOL: f64 = 1e-10;

/// Iteration cap of the Eq. 9-implied C_z fit (measured: 5–15 iterations from the Eq. 8 start).
pub const FIT_EQ9_MAX_ITER: usize = 200;

/// Initial, smallest and largest Marquardt damping μ (JᵀJ + μ diag JᵀJ) of the Eq. 9-implied
/// C_z fit; beyond the largest no step lowers the SSE and the iterate is a minimum to rounding.
pub const FIT_EQ9_LM_MU0: f64 = 1e-3;
/// See [`FIT_EQ9_LM_MU0`].
pub const FIT_EQ9_LM_MU_MIN: f64 = 1e-12;
/// See [`FIT_EQ9_LM_MU0`].
pub const FIT_EQ9_LM_MU_MAX: f64 = 1e12;

/// Most samples (rows · n heights, and the n/2 + 1 values of a discrete synthesis spectrum)
/// [`crate::surface::synth`] produces in one call: 2³¹ heights are 16 GiB of f64, beyond any
/// scan that is measured, so a larger request is a typo and is refused before allocating (the
/// allocation itself is also fallible: a smaller request that does not fit in memory is refused
/// too).
pub const SYNTH_MAX_SAMPLES: usize = 1 << 31;

/// Largest a at which [`crate::surface::synth::tail_integral`] evaluates the power series when
/// it is requested explicitly (a larger a is refused): the terms grow like cosh a before they
/// fall, so the error grows about as fast — measured against the contour, relative ≤ 1e-13 at
/// a = 8, 2e-10 … 9e-10 at a = 20 (β from 1.01 to 2.99), ∞ beyond a ≈ 710.
pub const IBETA_SERIES_FORCED_MAX_A: f64 = 20.0;

/// Number of realfft plans (by length) kept by `crate::fft::real_forward_plan`.
pub const PLAN_CACHE_SIZE: usize = 8;

/// Elementwise loops of a PSD segment at least this long run in parallel.
pub const PSD_PAR_LEN: usize = 1 << 16;

/// Points per parallel work item of the master-curve kernels ([`crate::material`]): a chunk of
/// 4096 points costs 10–100 µs (a Prony series of 10–30 terms), far above rayon's per-task cost.
pub const MATERIAL_PAR_CHUNK: usize = 4096;

/// A shift table attached to a master curve must give |log10 a_T(T_ref)| at most this (decades):
/// a_T(T_ref) = 1 by definition, and tables carry log10 a_T to a few decimals at most.
pub const SHIFT_REF_TOL: f64 = 1e-9;

/// Two frequencies of a master-curve table closer than this (relative) are the same frequency:
/// no instrument resolves them, and the moduli at both are typically two overlapping isotherm
/// segments of a merged master curve (the shared pyvisco `freq_user_master.csv` has f = 10^3.2 Hz
/// twice, 4e-15 apart, with E′ 5 % apart). Such a pair is refused as a duplicate rather than
/// interpolated as a step.
pub const FREQUENCY_DUPLICATE_RTOL: f64 = 1e-9;

/// Rows of [`crate::surface::hdc`] with |D| dropouts count their pairs exactly in O(n + |D|²)
/// instead of by the mask's inverse FFT when |D|² ≤ this × L log2 L (e.g. 5 % dropouts in a
/// 2048-point row: 10⁴ against 2.5·10⁴).
pub const HDC_SPARSE_COUNT_FACTOR: f64 = 0.5;

/// Above this ωτ a Maxwell term of [`crate::material`]'s Prony series is taken as (g, g/(ωτ)):
/// (ωτ)² would overflow near 1.3e154, and 1/(1 + (ωτ)²) is below 1e-200 long before.
pub const PRONY_LARGE_X: f64 = 1e100;

/// The Gaussian GW quadrature ([`crate::contact::gw`]) integrates exp(E(w) − E*) over the range
/// where E lies within this of its maximum E*: the neglected tails are below e^(−45) ≈ 3e-20
/// of the peak value.
pub const GW_GAUSS_LOG_RANGE: f64 = 45.0;

/// Largest t at which the Gaussian F_1 is the closed form φ(t) − t F_0(t): beyond, t F_0 ≈ φ
/// and the difference loses digits (measured against mpmath: 3e-11 relative at t = 30; at
/// t = 1 the terms are in ratio 2), so the quadrature takes over.
pub const GW_GAUSS_F1_CLOSED_MAX_T: f64 = 1.0;

/// Relative tolerance of the adaptive Gauss–Kronrod quadrature of the Gaussian GW functions
/// (the integrand is entire for half-integer n; measured against mpmath: ≤ 3e-15 relative).
pub const GW_GAUSS_RTOL: f64 = 1e-13;

/// Samples per leaf of the empirical GW multipole tree, summed directly when the gap is near.
/// Measured (2 busy cores, skewed samples): a query costs 1.0 µs for 2·10⁴ samples and 5 µs
/// for 10⁷ with leaves of 64 (6–7 µs for 2·10⁴ with 256: the direct sums dominate); the
/// moments then take 2N/64 · 32 doubles (80 MB for 10⁷ samples).
pub const GW_TREE_LEAF: usize = 64;

/// Normalised moments kept per node of the empirical GW tree (the binomial series' length).
pub const GW_TREE_MOMENTS: usize = 32;

/// The empirical GW tree accepts a node of half-width h at distance R above the gap when
/// h ≤ θ R with θ = min([`GW_TREE_THETA`], [`GW_TREE_THETA_N`]/n): the series then converges
/// at least as 0.4^k (for n = 3/2 its tail after 32 terms is below 3e-17 of the leading
/// term), and for large n the terms cannot exceed the sum by more than
/// ((1 + θ)/(1 − θ))^n ≤ 10³ (no cancellation).
/// Measured (10⁷ samples, 2 busy cores): 32 moments build the tree in ~0.3 s.
pub const GW_TREE_THETA: f64 = 0.4;
/// See [`GW_TREE_THETA`].
pub const GW_TREE_THETA_N: f64 = 3.45;

/// The series of a node is cut where the bound of its remaining terms falls below this
/// (relative to its leading term); a node whose series does not reach it within
/// [`GW_TREE_MOMENTS`] terms is opened instead.
pub const GW_TREE_SERIES_TOL: f64 = 1e-16;

/// Nodes of the table of ln F_{3/2} that starts the load → gap inversion (Eq. 13); the table
/// only brackets the root and guesses it, the root itself is polished on the exact F_{3/2}.
pub const GAP_TABLE_NODES: usize = 2048;

/// Range of the Gaussian gap table in t: beyond it the bracket is extended.
pub const GAP_TABLE_GAUSS_RANGE: (f64, f64) = (-35.0, 38.0);

/// The empirical and histogram gap tables start this many σ (of the shape) below the lowest
/// sample or edge.
pub const GAP_TABLE_BELOW: f64 = 4.0;

/// The load → gap inversion (Eq. 13) stops when |ln F_{3/2}(t_s) − ln y| is at most this
/// (relative residual of Eq. 13), or the bracket is at rounding level.
pub const GAP_LN_TOL: f64 = 1e-13;

/// Iteration cap of the load → gap inversion (safeguarded Newton, quadratic from the table's
/// guess; measured 1–3 iterations).
pub const GAP_MAX_ITER: usize = 200;

/// λ_min is searched down to this fraction of ξ∥ (12 decades, far below any physical coupling
/// length); without a root above it the point has no solution and is flagged.
pub const CONTACT_LAMBDA_FLOOR_RATIO: f64 = 1e-12;

/// Step in ln λ of the downward search for a bracket of Eq. 15 when the monotone-modulus
/// bracket fails (|G*| decreasing somewhere): half a decade.
pub const CONTACT_BRACKET_STEP: f64 = 1.151_292_546_497_022_8;

/// Brent's tolerance on x = ln(λ/ξ∥) for Eq. 15 and the tolerance on its log residual
/// (dh/dx ≥ 3D − 6, so the relative residual of Eq. 15 stays below ~1e-13).
pub const CONTACT_XTOL: f64 = 1e-15;
/// See [`CONTACT_XTOL`].
pub const CONTACT_FTOL: f64 = 1e-14;

/// Iteration cap of the Brent solve of Eq. 15.
pub const CONTACT_MAX_ITER: usize = 200;

/// Panels of the hysteresis integral K (Eq. 11) in u = ln(f/f_min): half a decade each, each
/// integrated adaptively to [`HYSTERESIS_RTOL`]. The Maxwell terms of a Prony G″ have poles
/// at ±iπ/2 in u, so on half a decade the 7-point Gauss rule is already good to ~3e-11 and
/// QUADPACK's estimate accepts the 15-point value in one pass (measured: a quarter decade
/// costs twice the evaluations for the same result; a decade needs bisections).
pub const HYSTERESIS_PANEL: f64 = 1.151_292_546_497_022_8;

/// Relative tolerance of each panel of K (the integrand is positive, so the total meets it too;
/// the issue asks 1e-8).
pub const HYSTERESIS_RTOL: f64 = 1e-11;

/// A (v, T) shared by at least this many points gets its cumulative table of K panels built
/// once; smaller groups integrate per point.
pub const HYSTERESIS_TABLE_MIN_POINTS: usize = 4;

/// Panel width, in w = ln ω (rad/s at T_ref), of the table of the loss integrand
/// e^((2D−5)w) G″(e^w) that the flash-temperature fixed point (docs/model.md §8) sums K from
/// ([`crate::friction::hysteresis::LossTable`]). Each table panel is integrated by adaptive
/// Gauss–Kronrod to [`HYSTERESIS_RTOL`], the two partial end panels of a window by the 5-point
/// Gauss rule ([`THERMAL_END_GAUSS_POINTS`]). On half-panels of ≤ 0.01 next to the Maxwell
/// poles at ±iπ/2 that rule is exact to rounding; measured on the 17- and 41-term Prony SBRs
/// (2000 random points each), K agrees with the isothermal path's to ≤ 9e-16 relative (at 0.02 the table of a 60-unit
/// range costs ~45 000 moduli, ~5 ms, once per call).
pub const THERMAL_TABLE_STEP: f64 = 0.02;

/// Points of the Gauss–Legendre rule on the partial end panels of a window in the table of
/// [`THERMAL_TABLE_STEP`] (see there).
pub const THERMAL_END_GAUSS_POINTS: usize = 5;

/// Largest temperature rise ΔT = T_c − T_bulk (K) the flash-temperature fixed point brackets:
/// beyond, rubber degrades (tread compounds decompose from ~250–300 °C) and the point is
/// refused (ConvergenceError naming it). The table of the loss integrand covers the bulk
/// temperatures up to this much hotter (or the material's declared range, if lower).
pub const THERMAL_MAX_RISE: f64 = 300.0;

/// Default tolerance (K) of the contact temperature: the Brent solve of
/// g(T) = T − T_bulk − ΔT(μ_k(T)) stops when its bracket or |g| is this small (dg/dT ≥ 1
/// where μ_k falls with T), so the residual is ≤ ~1e-12 K, two decades below the 1e-10 K the
/// tests ask for.
pub const THERMAL_DEFAULT_TOLERANCE: f64 = 1e-12;

/// Iteration cap of the Brent solve of the contact temperature (measured: 4–7 evaluations of
/// the chain after the bracket).
pub const THERMAL_MAX_ITER: usize = 100;

/// Doublings of the upper bracket T_bulk + 2^j ΔT(T_bulk) of the contact temperature before the
/// point is refused (with [`THERMAL_MAX_RISE`] the tighter limit in practice).
pub const THERMAL_BRACKET_EXPANSIONS: usize = 40;

/// Range of t of the Gaussian GW Taylor tables ([`crate::contact::gw`]); outside it the
/// quadrature is used. Above: F_{3/2}(40) ≈ 1e-350, pressures far below any tire's. Below: the
/// scaled values F_n/φ grow as e^(t²/2) and stay finite down to t ≈ −37 (F_{3/2}(−35) ≈ 207,
/// pressures far above the compound's modulus).
pub const GW_GAUSS_TAYLOR_RANGE: (f64, f64) = (-35.0, 40.0);

/// Node spacing of the Gaussian GW Taylor tables (|s| ≤ 0.025 from a node).
pub const GW_GAUSS_TAYLOR_STEP: f64 = 0.05;

/// Taylor terms beyond the node value: the coefficients fall at least as (t h/2)^k/k!
/// (≤ 1/20! ≈ 4e-19 at t = 40), so 20 terms are at rounding level.
pub const GW_GAUSS_TAYLOR_TERMS: usize = 20;

/// [`crate::material::Prony::eval_block`] evaluates a block branch-free while every ωτ is below
/// this: (1 + x₁²)(1 + x₂²) ≤ 1e300 for the pair of terms that shares one division, and its
/// reciprocal ≥ 1e-300 stays normal, so both term forms g x²/(1 + x²) and g x/(1 + x²) are
/// accurate. Beyond it (ωτ > 1e75: far outside any measured relaxation spectrum) the block
/// takes the exact scalar path.
pub const PRONY_BLOCK_CLAMP: f64 = 1e75;

/// |G*| and J″ of [`crate::material`] use √(G′² + G″²) and G″/(G′² + G″²) directly while the sum
/// of squares lies in [MODULUS_SQUARES_MIN, MODULUS_SQUARES_MAX) (both normal, no overflow:
/// moduli from 1e-150 to 1e150 Pa), and the scaled `hypot` forms outside.
pub const MODULUS_SQUARES_MIN: f64 = 1e-300;

/// Upper end of the direct range of [`MODULUS_SQUARES_MIN`].
pub const MODULUS_SQUARES_MAX: f64 = 1e300;

/// Elements per work item of [`crate::parallel::first_failing`] (input validation scans).
pub const SCAN_PAR_CHUNK: usize = 16384;
/// [`crate::material::fit::nnls`] gives up after max(this × n, [`NNLS_MIN_MAX_ITER`]) passes of
/// its active-set loop for n unknowns (SciPy's `nnls` default is 3n; Lawson–Hanson terminates
/// in at most a few n passes in practice).
pub const NNLS_MAX_ITER_FACTOR: usize = 3;
/// See [`NNLS_MAX_ITER_FACTOR`].
pub const NNLS_MIN_MAX_ITER: usize = 30;

/// Default relaxation times per decade of [`crate::material::fit::fit_prony`]. One per decade
/// leaves a ripple of a few per cent in G″ (the Maxwell loss peak is ~1.1 decades wide at half
/// height); two bring the fit to the noise of measured DMA data (measured on the shared
/// pyvisco master curve: see tests/test_prony_fit.py) at a cost of 2 × 26 candidates.
pub const PRONY_FIT_TERMS_PER_DECADE: f64 = 2.0;

/// Most relaxation times per decade [`crate::material::fit::fit_prony`] accepts: closer τ_i
/// give nearly collinear columns and no better fit (the Maxwell bump is ~1.1 decades wide).
pub const PRONY_FIT_MAX_TERMS_PER_DECADE: f64 = 10.0;

/// Most candidate relaxation times of one Prony fit (a guard: 10 per decade over 200 decades).
pub const PRONY_FIT_MAX_TERMS: usize = 2000;

/// Points per decade at which [`crate::material::fit::fit_prony`]'s callers sample a tabulated
/// master curve (log-uniform: every decade weighs the same however densely it was measured).
pub const PRONY_FIT_SAMPLES_PER_DECADE: f64 = 20.0;

/// Range of C₂ − max(0, max_i(T_ref − T_i)) (K) over which [`crate::material::fit::fit_wlf`]
/// searches, and the number of log-spaced scan points before Brent's refinement.
pub const WLF_FIT_C2_SPAN: (f64, f64) = (1e-3, 1e5);
/// See [`WLF_FIT_C2_SPAN`].
pub const WLF_FIT_C2_SCAN: usize = 321;
/// Tolerance of the Brent refinement of ln(C₂ − C₂,min) in the WLF fit.
pub const WLF_FIT_XTOL: f64 = 1e-10;

/// Default tolerance (K) of [`crate::material::isotherms`]: sorted temperatures closer than this
/// belong to one isotherm, and one isotherm may not span more. DMA sweeps hold each temperature
/// to ±0.2 K (the shared pyvisco sweep: ≤ 0.31 K within an isotherm, 7–8 K between them).
pub const ISOTHERM_TEMPERATURE_TOLERANCE: f64 = 1.0;

/// Fewest points an isotherm must have to be shifted (two give only a straight line).
pub const ISOTHERM_MIN_POINTS: usize = 3;

/// Default least overlap (decades of ω) of two neighbouring shifted isotherms: below half a
/// decade the mismatch rests on one or two points per curve and a spurious slide to the edge
/// of the overlap can look like a match.
pub const ISOTHERM_MIN_OVERLAP_DECADES: f64 = 0.5;

/// Step (decades) of the scan of the horizontal shift between two isotherms, before Brent's
/// refinement within one step of the best (well below the ~0.05-decade scatter of the shifts of
/// measured isotherms).
pub const ISOTHERM_SHIFT_SCAN_STEP: f64 = 0.01;

/// Tolerance (decades) of the Brent refinement of a pairwise horizontal shift.
pub const ISOTHERM_SHIFT_XTOL: f64 = 1e-6;

/// Default width (decades of reduced ω) of the bins in which the shifted points of overlapping
/// isotherms are averaged into one master-curve point: well below the 1/3-decade spacing of a
/// standard sweep (0.1, 0.215, 0.464, 1 … Hz), so that one isotherm's own points never merge.
pub const ISOTHERM_MERGE_DECADES: f64 = 0.1;

/// Decades by which the relaxation times of [`crate::material::fit::prony_tau_grid`] reach
/// beyond 1/ω_max and 1/ω_min of the data: a Maxwell term shapes G′ and G″ about a decade
/// either side of ω = 1/τ, so the spectrum just outside the data must be representable (a
/// Prony curve sampled over 11 decades refitted without the margin: 9 % max error at its top
/// frequency; with it, below 0.2 %).
pub const PRONY_FIT_GRID_MARGIN_DECADES: f64 = 1.0;

/// Largest |log10 a_T| a shift table may hold (decades): measured shifts span tens of decades;
/// beyond this the PCHIP arithmetic (slopes, differences) would overflow to ∞ − ∞.
pub const SHIFT_TABLE_MAX_ABS_LOG_AT: f64 = 1e4;

/// Widest frequency range (decades) of the data of a Prony fit: master curves of rubber span
/// 20–40 decades; a wider table (a unit slip, a stray point) would make a least-squares
/// problem of thousands of columns that takes minutes, so it is refused.
pub const PRONY_FIT_MAX_DECADES: f64 = 80.0;
/// Slips per rayon task of the tire kernels ([`crate::tire`]): ~50 ns each, so a task is
/// ~0.2 ms, far above rayon's scheduling cost.
pub const TIRE_PAR_CHUNK: usize = 4096;

/// Step cap of Newton's iteration for the brush breakaway point ([`crate::tire::brush`]). The
/// iteration descends monotonically and converges quadratically once c₁ + c₂eᵘ is dominated by
/// neither term alone; where c₂eᵘ ≫ c₁ and the root lies far below, each step lowers u by about
/// 1 (Φ ≈ c₂(eᵘ − e^u*)), at most ln(c₂/(2c₁)) ≤ 710 steps for any n of f64 in (0, 1) — the
/// extreme n ≲ 1e-6 or ≳ 1 − 1e-6, beyond the start tables. In practice 1 step.
pub const BRUSH_ROOT_MAX_ITER: usize = 1000;

/// Newton's iteration for the breakaway point stops after a step |Δu| ≤ this (u = ln α), or
/// ≤ 4ε|u| where u's own rounding is larger (|u| > 1e7: α underflows): the error after a step
/// is at most Δu² (Φ''/(2Φ') ≤ 1 on u ≤ −ln 2), i.e. ≤ 1e-16, rounding.
pub const BRUSH_ROOT_UTOL: f64 = 1e-8;

/// The start of Newton's iteration for the breakaway point is tabulated (cubic Hermite in
/// ln r_a, [`crate::tire::brush::BreakawaySolver`]) wherever the asymptote u₀ = K/c₁ would be
/// off by more than this in u; elsewhere the asymptote is the start.
pub const BRUSH_TABLE_ASYMPTOTE_TOL: f64 = 1e-8;

/// Node spacing of the breakaway start table, in ln r_a, times c₁ (n on the α_a side, 1 − n on
/// the α_s side: u's k-th derivative scales like c₁^(−k)): the cubic Hermite error
/// h⁴ max|u⁗|/384 is then ≈ 3e-9, so one Newton step reaches rounding.
pub const BRUSH_TABLE_STEP: f64 = 1.0 / 32.0;

/// Cap on the nodes of each breakaway start table: the α_a side spans ≈ ln 2 + 20n in ln r_a
/// at spacing n/32, i.e. ≈ 22/n nodes (2200 at n = 0.01); below n ≈ 0.005 (or above
/// 1 − n ≈ 0.005 on the α_s side) the spacing grows instead, and Newton takes a step or two
/// more there. 4096 nodes of 16 bytes stay in the L2 cache; building them takes ~0.5 ms.
pub const BRUSH_TABLE_MAX_NODES: usize = 4096;

/// Terms of each Chebyshev expansion of x^(−a) B(x; a, a) (`crate::tire::beta`): on the
/// worst piece [3/8, 1/2] the series converges like 17.9^(−k), 16 terms reach 1e-20.
pub const BETA_CHEBYSHEV_TERMS: usize = 16;

/// Pieces of [0, 1/2] with their own Chebyshev expansion of x^(−a) B(x; a, a): 4 pieces need 16
/// terms where one piece needs 26 (and Clenshaw's rounding grows with the terms).
pub const BETA_CHEBYSHEV_PIECES: usize = 4;

/// Cap on the terms of the power series of B(x; a, a) that builds the expansion (x ≤ 1/2:
/// terms fall like 2^(−k); ~60 reach rounding).
pub const BETA_SERIES_TERMS: usize = 400;

/// Scan points of the first-crossing search of the general brush breakaway point
/// ([`crate::tire::general`]), uniform in t = ln(x/(1 − x)) on ±[`GENERAL_SCAN_LOGIT`]: cells of
/// Δt = 0.125, i.e. Δx/x ≈ 0.125 near the ends and Δx ≈ 0.03 in the middle.
pub const GENERAL_SCAN_POINTS: usize = 641;

/// Half-width of the scan in t = ln(x/(1 − x)): x from 4e-18 to 1 − 4e-18.
pub const GENERAL_SCAN_LOGIT: f64 = 40.0;

/// The Illinois refinement of the general breakaway point stops when its bracket in t is this
/// relative width.
pub const GENERAL_ROOT_TTOL: f64 = 1e-15;

/// Step cap of the Illinois refinement (it converges superlinearly; ~10 steps in practice).
pub const GENERAL_ROOT_MAX_ITER: usize = 200;

/// Below the scan the breakaway point is bisected in ln x down to this; a static limit still
/// below the stick stress there means full sliding (α_a = 0).
pub const GENERAL_MIN_LN_X: f64 = -700.0;

/// Step of the tanh–sinh quadrature of the sliding force of the general brush model.
pub const GENERAL_DE_STEP: f64 = 1.0 / 32.0;

/// Range |τ| ≤ this of the tanh–sinh quadrature: the end nodes are 2e-23 from the ends of the
/// sliding zone, where a (1 − x)^(1−n) integrand has no weight left.
pub const GENERAL_DE_TMAX: f64 = 3.5;

/// A tabulated law covers the patch when its last pressure is at least p_m (1 − this).
pub const GENERAL_PM_COVER_RTOL: f64 = 1e-9;

/// Below this normalised gap t the Gaussian GW functions are the moment series of
/// `contact::gw::gauss_ln_gw_deep` (the tail of φ below t is then below 1e-190 relatively, and
/// the quadrature in w would cancel): exact for integer n, to rounding otherwise.
pub const GW_GAUSS_DEEP_T: f64 = -30.0;

/// Most terms of that series (each term is ~2j/t² of the previous; 60 terms reach rounding at
/// t = −30 for any n ≥ 0).
pub const GW_GAUSS_DEEP_MAX_TERMS: usize = 60;

/// The Kraus fit (`material::payne::fit_kraus`) needs at least this many distinct amplitudes
/// (four parameters of the two curves plus one of scatter).
pub const KRAUS_MIN_AMPLITUDES: usize = 5;

/// Its grid search in log10 γ_c spans the measured amplitudes widened by this many decades at
/// each end, in [`KRAUS_GRID_LGC`] nodes.
pub const KRAUS_GRID_DECADES: f64 = 1.0;

/// Nodes of the grid in log10 γ_c.
pub const KRAUS_GRID_LGC: usize = 41;

/// The grid in the exponent m: [`KRAUS_GRID_M_RANGE`] in this many nodes.
pub const KRAUS_GRID_M: usize = 37;

/// Range of the grid in m (carbon-black filled rubbers: 0.5–0.6; Ulmer 1996).
pub const KRAUS_GRID_M_RANGE: (f64, f64) = (0.2, 2.0);

/// The refinement never leaves this range of m.
pub const KRAUS_M_BOUNDS: (f64, f64) = (0.05, 5.0);

/// Rounds of coordinate-wise Brent minimisation (in log10 γ_c, then m) after the grid, each
/// on a third of the previous interval.
pub const KRAUS_REFINE_ROUNDS: usize = 4;

/// Tolerance of each Brent minimisation of the refinement (xtol·(1 + |x|)).
pub const KRAUS_XTOL: f64 = 1e-10;

/// A fitted sweep has the Kraus shape when G′_∞ ≤ G′_0 (1 + this) and G″_max ≥ G″_∞ (1 − this):
/// a flat sweep ("no Payne effect") fits to rounding.
pub const KRAUS_SHAPE_TOL: f64 = 1e-9;
