//! Named numerical constants: tolerances, thresholds and defaults used by the kernels.
//!
//! Kept in one place so that a reader can see, and a maintainer can change, every numerical
//! choice that is not physics.

/// Below this many lags × points, [`crate::surface::hdc`] sums pairs directly instead of by FFT
/// (direct summation costs `n_lags · N`, the FFT path about `25 · N log2 N` flops).
pub const HDC_DIRECT_WORK_FACTOR: f64 = 25.0;

/// Relative tolerance of 1-D minimisations in the self-affine fits (breakpoint in log λ).
pub const FIT_BREAK_XTOL: f64 = 1e-10;

/// Default longest run of NaN dropouts bridged by linear interpolation for a PSD, in samples.
pub const PSD_DEFAULT_MAX_GAP: usize = 8;

/// Default largest fraction of bridged samples a PSD accepts.
pub const PSD_DEFAULT_MAX_BRIDGED_FRACTION: f64 = 0.1;
