use super::*;
use crate::contact::coupling::TrackParams;
use crate::contact::gw::HeightDistribution;
use crate::friction::model::tests::{model, sbr};
use crate::friction::{ModelOptions, ShearStrength};

fn flash() -> FlashTemperature {
    let rubber = Body::new(("k", "c"), 0.25, 1.9e6).unwrap();
    let road = Body::from_effusivity(("e", "c"), 1800.0, 2.0e6).unwrap();
    FlashTemperature::new(rubber, road, ContactLength::XiPar, HeatArea::Nominal, 1e-12).unwrap()
}

#[test]
fn rise_has_the_moving_source_limit_at_high_peclet_and_the_stationary_disc_at_low() {
    let th = flash();
    let (er, es) = (th.rubber.effusivity(), th.road.effusivity());
    assert!((es - 1800.0).abs() < 1e-9);
    let (q, l) = (3e5_f64, 4.2e-3_f64);
    // Pe = v l/(4κ) ≈ 8e3 at 1 m/s for the rubber: the correction is 1/(πPe/4) ≈ 1e-4 relative
    for v in [1.0_f64, 10.0, 30.0] {
        let high = 2.0 * q * (l / v).sqrt() / (PI.sqrt() * (er + es));
        let r = th.rise(q, v, l) / high - 1.0;
        let pe = v * l / (4.0 * th.rubber.diffusivity().max(th.road.diffusivity()));
        assert!(r < 0.0 && -r < 1.0 / (PI * pe / 4.0), "v = {v}: {r}");
        let share = th.rubber_share(v, l);
        assert!((share / (er / (er + es)) - 1.0).abs() < 1.0 / (PI * pe / 4.0));
    }
    let v = 1e-12;
    let low = q * l / (2.0 * (th.rubber.conductivity + th.road.conductivity));
    assert!((th.rise(q, v, l) / low - 1.0).abs() < 1e-6);
}

#[test]
fn loss_table_gives_the_isothermal_hysteresis_integral() {
    let dist = HeightDistribution::gaussian();
    let m = model(&dist);
    let table = crate::parallel::install(|| LossTable::new(&m.track, &m.curve, -20.0, 60.0)).unwrap();
    for (v, t, u) in [(1e-3, 0.0, 9.0), (0.3, 25.0, 12.5), (10.0, 80.0, 0.01), (1.0, 40.0, 0.0137)] {
        let ex = Excitation::new(&m.track, &m.curve, v, t).unwrap();
        let want = Integrand::new(&m.track, &m.curve, ex).k(u, None).unwrap();
        let got = table.k(&m.curve, &ex, u).unwrap();
        assert!((got / want - 1.0).abs() < 1e-13, "v = {v}, T = {t}, U = {u}: {}", got / want - 1.0);
    }
    // outside the table: no answer (the caller integrates directly)
    let ex = Excitation::new(&m.track, &m.curve, 10.0, 20.0).unwrap();
    assert!(table.k(&m.curve, &ex, 100.0).is_none());
}

#[test]
fn contact_temperature_solves_the_fixed_point_against_the_isothermal_chain() {
    let dist = HeightDistribution::gaussian();
    let iso = model(&dist);
    let th = flash();
    let hot = model(&dist).with_thermal(th);
    let p = [1e5, 3e5, 1e6, 3e5, 2e5];
    let v = [0.01, 1.0, 3.0, 20.0, 1e-6];
    let t = [20.0, 0.0, 40.0, 60.0, 10.0];
    let r = hot.evaluate(&p, &v, &t, None).unwrap();
    for i in 0..p.len() {
        assert!(r.solved[i]);
        let tc = r.contact_temperature[i];
        let one = iso.evaluate(&[p[i]], &[v[i]], &[tc], None).unwrap();
        assert!((one.mu[0] / r.mu[i] - 1.0).abs() < 1e-13, "μ at T_c, point {i}");
        let dt = th.rise(one.mu[0] * p[i] * v[i], v[i], iso.track.xi_par);
        let res = tc - t[i] - dt;
        assert!(res.abs() < 1e-10, "residual at {i}: {res} K");
        assert!((r.temperature_rise[i] - (tc - t[i])).abs() < 1e-10);
    }
    // heating lowers μ_k (above T_g μ_k falls with T) and ΔT grows with v
    let cold = iso.evaluate(&p, &v, &t, None).unwrap();
    assert!(r.mu[3] < cold.mu[3] && r.temperature_rise[3] > r.temperature_rise[1]);
}

#[test]
fn vanishing_speed_recovers_the_isothermal_model() {
    let dist = HeightDistribution::gaussian();
    let iso = model(&dist);
    let hot = model(&dist).with_thermal(flash());
    let a = iso.evaluate(&[3e5], &[1e-10], &[20.0], None).unwrap();
    let b = hot.evaluate(&[3e5], &[1e-10], &[20.0], None).unwrap();
    assert!((b.mu[0] / a.mu[0] - 1.0).abs() < 1e-9);
    assert!(b.temperature_rise[0] < 1e-6);
    assert_eq!(a.temperature_rise[0], 0.0);
    assert_eq!(a.contact_temperature[0], 20.0);
}

#[test]
fn a_contact_temperature_beyond_the_material_is_refused_naming_the_point() {
    let dist = HeightDistribution::gaussian();
    let tr = TrackParams::new(2.35, 1.18e-3, 4.2e-3, 1.18e-3 / 2f64.sqrt(), 0.85, 0.35e-3).unwrap();
    let curve = sbr().with_temperature_range(-20.0, 30.0).unwrap();
    let hot =
        FrictionModel::new(tr, &dist, curve, ShearStrength::constant(1e6).unwrap(), ModelOptions::default())
            .unwrap()
            .with_thermal(flash());
    let e = hot.evaluate(&[3e5, 1e6], &[0.01, 10.0], &[20.0], None).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, Error::NoConvergence { .. }) && msg.contains("point 1"), "{msg}");
}

#[test]
fn the_real_area_needs_a_spot_size_not_the_macro_asperity_scale() {
    let f = flash();
    let e = FlashTemperature::new(f.rubber, f.road, ContactLength::XiPar, HeatArea::Real, 1e-10).unwrap_err();
    assert!(e.to_string().starts_with("heat_area must be"), "{e}");
    for l in [ContactLength::LambdaMin, ContactLength::Fixed(1e-5)] {
        assert!(FlashTemperature::new(f.rubber, f.road, l, HeatArea::Real, 1e-10).is_ok());
    }
}
