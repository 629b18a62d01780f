//! Unit tests of `crate::tire::law`: grids, checks and the hand-over rules on laws whose
//! answers are known in closed form.

use super::*;

#[test]
fn the_default_grid_spans_six_decades_to_p_m_with_the_secant_node() {
    let pm = 3e5;
    let g = law_grid(pm, None).unwrap();
    assert_eq!(g.len(), 241); // p_m/10 is a node of the grid already
    assert_eq!(g[240], pm);
    assert!((g[0] / (pm * 1e-6) - 1.0).abs() < 1e-12);
    assert!(g.windows(2).all(|w| (w[1] / w[0] - 10f64.powf(0.025)).abs() < 1e-12));
    // a given grid without p_m/10 gets it, and is ended at p_m
    let g = law_grid(pm, Some(&[1e3, 1e4, 2e5, 4e5])).unwrap();
    assert_eq!(g, [1e3, 1e4, 3e4, 2e5, 3e5]);
}

#[test]
fn a_table_is_checked_and_ended_at_p_m_in_log_log() {
    // μ = 0.9 (p/p_m)^(−0.2) on nodes past p_m: the value at p_m is the power law's
    let pm: f64 = 2e5;
    let p: [f64; 3] = [1e4, 1e5, 4e5];
    let mu: Vec<f64> = p.iter().map(|&x| 0.9 * (x / pm).powf(-0.2)).collect();
    let (q, m) = law_table(pm, &p, &mu).unwrap();
    assert_eq!(q, [1e4, 1e5, pm]);
    assert!((m[2] - 0.9).abs() < 1e-12, "{m:?}");
    assert!(law_table(pm, &[1e4, 1e5], &[1.0, 1.0]).is_err()); // does not reach p_m
    assert!(law_table(pm, &[1e4, 1e4, 3e5], &[1.0; 3]).is_err());
    let e = law_table(pm, &p, &[1.0, f64::NAN, 1.0]).unwrap_err();
    assert_eq!(
        e,
        Error::data(
            "mu",
            "the law returned nan at table index (1,); a friction coefficient must be finite and > 0"
        )
    );
    let e = check_values(&[1.0, 1.0, 1.0, -2.0], &[2, 2], "(slip, pressure)").unwrap_err();
    let Error::InvalidData { reason, .. } = e else { panic!() };
    assert!(reason.contains("-2.0 at (slip, pressure) index (1, 1)"), "{reason}");
}

#[test]
fn the_hand_over_grid_has_its_floor_and_decades() {
    let pm = 1e6;
    let g = handover_pressures(pm, 3.0).unwrap();
    assert_eq!(g.len(), 122);
    assert_eq!((g[0], g[121]), (pm * 1e-12, pm));
    assert!((g[1] / (pm * 1e-3) - 1.0).abs() < 1e-12);
    assert!(handover_pressures(pm, 7.0).is_err() && handover_pressures(pm, 0.0).is_err());
}

#[test]
fn velocity_nodes_interpolate_a_power_law_in_v_exactly() {
    // 2000 slips from 1e-3 to 10 m/s: 4 decades × 64 + 1 = 257 nodes, fewer than half
    let v: Vec<f64> = (0..2000).map(|i| 10f64.powf(-3.0 + 4.0 * i as f64 / 1999.0)).collect();
    let nodes = velocity_nodes(&v).unwrap();
    assert_eq!(nodes.len(), 257);
    assert_eq!((nodes[0], nodes[256]), (v[0], v[1999]));
    // μ = 0.5 v^0.1 at two pressures (the second ×2): linear in (ln v, ln μ), so exact
    let table: Vec<f64> = nodes.iter().flat_map(|&x| [0.5 * x.powf(0.1), x.powf(0.1)]).collect();
    let out = interpolate_in_velocity(&nodes, &table, 2, &v);
    for (i, &x) in v.iter().enumerate() {
        assert!((out[2 * i] / (0.5 * x.powf(0.1)) - 1.0).abs() < 1e-12);
        assert!((out[2 * i + 1] / x.powf(0.1) - 1.0).abs() < 1e-12);
    }
    let few: Vec<f64> = v.iter().step_by(20).copied().collect(); // 100 slips over 4 decades
    assert!(velocity_nodes(&few).is_none()); // sampled one by one
    assert!(velocity_nodes(&[1.0; 10]).is_none());
}

#[test]
fn low_pressures_continue_at_the_first_holding_node_or_refuse() {
    let pm = 1e5;
    let p = [1e2, 1e3, 1e4, 1e5];
    let mut mu = vec![0.0, 0.7, 0.8, 0.9, 0.6, 0.65, 0.7, 0.75];
    let holds = [false, true, true, true, true, true, true, true];
    continue_low_pressures(&mut mu, &holds, &p, &[1.0, 2.0], 20.0, pm).unwrap();
    assert_eq!(mu, [0.7, 0.7, 0.8, 0.9, 0.6, 0.65, 0.7, 0.75]);
    // holding only from p_m: refused, naming the last failing point
    let mut mu = vec![0.5; 4];
    let e = continue_low_pressures(&mut mu, &[false, false, false, true], &p, &[1.0], 20.0, pm).unwrap_err();
    let Error::InvalidData { reason, .. } = e else { panic!() };
    assert!(reason.starts_with("the tire cannot be built: the friction model does not hold at p = 1e+04 Pa, v = 1 m/s, T = 20.0 °C"), "{reason}");
}
