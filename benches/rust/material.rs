//! Criterion benchmarks of the master-curve kernel (`cargo bench -p rubbertrac-core --bench
//! material`): a 20-term Prony series with a WLF shift at 10⁶ (ω, T) points, into buffers
//! allocated once (the kernel alone; `benches/bench_material.py` times the Python call, whose
//! fresh output arrays add the kernel's page-zeroing, beside NumPy).

use criterion::{criterion_group, criterion_main, Criterion};
use rubbertrac_core::material::{MasterCurve, Prony, Quantity, Shift, Source};

fn curve() -> MasterCurve {
    let tau: Vec<f64> = (0..20).map(|i| 10f64.powf(-10.0 + 0.5 * i as f64)).collect();
    let g: Vec<f64> = tau.iter().map(|t| 1e6 * t.powf(-0.3)).collect();
    let p = Prony::new(1e6, &g, &tau).unwrap();
    MasterCurve::new(Source::Prony(p), 20.0, Some(Shift::wlf(8.86, 101.6, 20.0).unwrap())).unwrap()
}

fn bench_evaluate(c: &mut Criterion) {
    let n = 1_000_000;
    let m = curve();
    // Deterministic scatter: ω log-uniform over 1e-2 … 1e8 rad/s, T over −20 … 80 °C.
    let omega: Vec<f64> =
        (0..n).map(|i| 10f64.powf(-2.0 + 10.0 * ((i * 7919) % n) as f64 / n as f64)).collect();
    let t: Vec<f64> = (0..n).map(|i| -20.0 + 100.0 * ((i * 104_729) % n) as f64 / n as f64).collect();
    let mut g = c.benchmark_group("master_curve_1e6");
    g.sample_size(10);
    for (name, q) in [
        ("loss", vec![Quantity::Loss]),
        ("modulus_loss", vec![Quantity::Modulus, Quantity::Loss]),
        (
            "all_five",
            vec![
                Quantity::Storage,
                Quantity::Loss,
                Quantity::Modulus,
                Quantity::TanDelta,
                Quantity::LossCompliance,
            ],
        ),
    ] {
        let mut bufs = vec![vec![0.0; n]; q.len()];
        let mut flags = vec![false; n];
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut outs: Vec<&mut [f64]> = bufs.iter_mut().map(|v| v.as_mut_slice()).collect();
                m.evaluate_into(&omega, &t, &q, &mut outs, &mut flags).unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench_evaluate);
criterion_main!(benches);
