//! Criterion benchmarks of the surface kernels (`cargo bench -p rubbertrac-core`).
//!
//! Sizes are moderate so that `cargo test --benches` (one iteration each) stays quick; the
//! Python benchmarks in `benches/` time the 10⁷-point and 2048 × 2048 cases beside NumPy.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use rubbertrac_core::surface::{hdc, Profiles};

fn profile(n: usize, dropout_every: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            if dropout_every > 0 && (i * 7919) % dropout_every == 0 {
                f64::NAN
            } else {
                (i as f64 * 0.01).sin() + (i as f64 * 0.173).cos() * 0.1
            }
        })
        .collect()
}

fn bench_hdc(c: &mut Criterion) {
    let mut g = c.benchmark_group("hdc_all_lags");
    g.sample_size(10);
    for &n in &[1usize << 16, 1 << 20] {
        let z = profile(n, 20);
        g.bench_with_input(BenchmarkId::new("dropouts_5pct", n), &z, |b, z| {
            b.iter(|| hdc::height_difference_correlation(Profiles::single("z", z).unwrap(), n - 1))
        });
    }
    g.finish();
}

criterion_group!(benches, bench_hdc);
criterion_main!(benches);
