//! Criterion benchmarks of the brush tire kernels (`cargo bench -p rubbertrac-core --bench tire`).
//!
//! 10⁵ slips per call so that `cargo test --benches` (one iteration each) stays quick; the
//! Python benchmark `benches/bench_tire.py` times 10⁷ slips beside NumPy/SciPy.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use rubbertrac_core::tire::general::{curve_tabulated, Geometry};
use rubbertrac_core::tire::{BrushTire, Curve};

fn slips(n: usize) -> Vec<f64> {
    (0..n).map(|i| (i as f64 + 0.5) / n as f64).collect()
}

fn bench_brush(c: &mut Criterion) {
    let mut g = c.benchmark_group("brush_curve");
    g.sample_size(20);
    let s = slips(100_000);
    for &n in &[0.0, 0.2, 1.0 / 3.0] {
        let tire = BrushTire::new(4000.0, 0.15, 0.2, 3e7, 1.0, 1.2, n).unwrap();
        let mut out = Curve::zeros(s.len());
        g.bench_with_input(BenchmarkId::new("n", n), &s, |b, s| {
            b.iter(|| tire.curve_into(s, &mut out).unwrap())
        });
    }
    g.finish();
}

fn bench_general(c: &mut Criterion) {
    let geom = Geometry::new(4000.0, 0.15, 0.2, 3e7).unwrap();
    let pm = geom.peak_pressure();
    let lp: Vec<f64> =
        (0..=240).map(|i| pm.ln() + (i as f64 / 40.0 - 6.0) * std::f64::consts::LN_10).collect();
    let lk: Vec<f64> = lp.iter().map(|l| -0.2 * (l - pm.ln())).collect();
    let ls: Vec<f64> = lk.iter().map(|v| v + 1.2f64.ln()).collect();
    let s = slips(1000);
    let mut g = c.benchmark_group("brush_curve_tabulated");
    g.sample_size(10);
    g.bench_function("power_law_1000_slips", |b| {
        b.iter(|| curve_tabulated(&geom, &lp, &lk, &ls, 1, &s).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench_brush, bench_general);
criterion_main!(benches);
