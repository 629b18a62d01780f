//! Criterion benchmarks of the contact kernels (`cargo bench -p rubbertrac-core --bench contact`).
//!
//! The empirical height distribution: sort, suffix sums and the query tree of 10⁶ samples
//! (`benches/bench_friction.py` times 10⁷ beside NumPy), then F_{3/2} at 10³ gaps.

use criterion::{criterion_group, criterion_main, Criterion};
use rubbertrac_core::contact::HeightDistribution;

fn uniform(n: usize) -> Vec<f64> {
    let mut state = 1u64;
    (0..n)
        .map(|_| {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

fn bench_empirical(c: &mut Criterion) {
    let z = uniform(1_000_000);
    let mut g = c.benchmark_group("empirical_distribution");
    g.sample_size(10);
    g.bench_function("build_1e6_samples", |b| b.iter(|| HeightDistribution::empirical(&z, true).unwrap()));
    let d = HeightDistribution::empirical(&z, true).unwrap();
    let gaps: Vec<f64> = (0..1000).map(|i| -3.0 + 6.0 * i as f64 / 1000.0).collect();
    g.bench_function("f32_at_1e3_gaps", |b| b.iter(|| gaps.iter().map(|&t| d.gw(1.5, t)).sum::<f64>()));
    g.finish();
}

criterion_group!(benches, bench_empirical);
criterion_main!(benches);
