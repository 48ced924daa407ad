//! Archard wear of the pinion and the face gear against physics and hand calculation:
//! zero wear where the flanks roll without sliding, most wear near root and tip, the
//! pinion worn more than the face gear (seed 002), linearity in k and N, monotonic
//! growth with torque, the seed's ellipse formulas recomputed by hand, and the rebuilt
//! flanks displaced by exactly the wear depth.

mod common;
use common::seed_drive as drive;
use facegear::assert_near;
use facegear::geometry::ParametricSurface;
use facegear::geometry::deviation::{DeviatedSurface, FlankDeviation, Member};
use facegear::tca::placement::MeshPlacement;
use facegear::tca::{TcaOptions, run_tca, run_tca_with_deviation};
use facegear::wear::archard::{ellipse_samples, wear_per_pass_at};
use facegear::wear::{WearOptions, run_wear};
use nalgebra::Vector3;

fn linear(cycles: f64) -> WearOptions {
    WearOptions {
        cycles: vec![cycles],
        update_geometry: false,
        grid: (25, 25),
        ..Default::default()
    }
}

#[test]
fn no_wear_where_the_flanks_do_not_slide() {
    // The pitch-point contact lies on the instantaneous axis of the relative motion:
    // zero sliding, zero wear; points of the same ellipse away from it wear.
    let d = drive();
    let tca = run_tca(&d, &TcaOptions::default()).unwrap();
    let k = d.pair.wear_coefficient();
    let rp2 = d.face_gear_pitch_radius();
    let (i, _) = tca
        .positions
        .iter()
        .enumerate()
        .map(|(i, p)| (i, p.state.sliding_speed))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    let s = &tca.positions[i].state;
    assert!(s.sliding_speed < 0.02 * tca.positions[0].state.sliding_speed);
    assert_near!(s.face_gear_radius, rp2, 0.1);
    let at_pitch = wear_per_pass_at(&d, &tca, Member::Pinion, &s.point_s1, k);
    let root = wear_per_pass_at(
        &d,
        &tca,
        Member::Pinion,
        &tca.positions[2].state.point_s1,
        k,
    );
    assert!(root > 0.0);
    assert!(
        at_pitch < 0.05 * root,
        "pitch {at_pitch:e} vs root {root:e}"
    );
}

#[test]
fn pinion_wears_most_near_root_and_tip_and_more_than_the_face_gear() {
    let d = drive();
    let r = run_wear(&d, &linear(5e7), &mut |_, _| {}).unwrap();
    let map = &r.snapshots[0].map;
    let path = &r.new_tca.positions;
    let n = path.len();
    let depth: Vec<f64> = path
        .iter()
        .map(|p| {
            map.pinion
                .eval(p.state.solution.params[0], p.state.solution.params[1])
                .v
        })
        .collect();
    let mid = depth[2 * n / 5..3 * n / 5]
        .iter()
        .copied()
        .fold(0.0, f64::max);
    let root = depth[..n / 5].iter().copied().fold(0.0, f64::max);
    let tip = depth[4 * n / 5..].iter().copied().fold(0.0, f64::max);
    assert!(
        root > 2.0 * mid && tip > 2.0 * mid,
        "root {root}, mid {mid}, tip {tip}"
    );
    assert!(map.pinion.max_depth() > 3.0 * map.face_gear.max_depth());
    assert!(map.face_gear.max_depth() > 0.0);
}

#[test]
fn linear_law_is_proportional_to_k_and_cycles() {
    let d = drive();
    let base = run_wear(&d, &linear(1e7), &mut |_, _| {}).unwrap();
    let twice_n = run_wear(&d, &linear(2e7), &mut |_, _| {}).unwrap();
    let mut o = linear(1e7);
    o.wear_coefficient = Some(2.0 * d.pair.wear_coefficient());
    let twice_k = run_wear(&d, &o, &mut |_, _| {}).unwrap();
    for other in [&twice_n, &twice_k] {
        for (a, b) in [
            (
                &base.snapshots[0].map.pinion,
                &other.snapshots[0].map.pinion,
            ),
            (
                &base.snapshots[0].map.face_gear,
                &other.snapshots[0].map.face_gear,
            ),
        ] {
            for (x, y) in a.depth.iter().flatten().zip(b.depth.iter().flatten()) {
                assert_near!(2.0 * x, *y, 1e-15 + 1e-12 * y.abs());
            }
        }
    }
}

#[test]
fn wear_grows_with_torque() {
    let d = drive();
    let mut last = (0.0, 0.0);
    for torque_nm in [50.0, 100.0, 200.0, 400.0] {
        let mut o = linear(5e7);
        o.tca.torque = Some(torque_nm * 1e3);
        let r = run_wear(&d, &o, &mut |_, _| {}).unwrap();
        let m = &r.snapshots[0].map;
        let now = (m.pinion.max_depth(), m.face_gear.max_depth());
        assert!(
            now.0 > last.0 && now.1 > last.1,
            "{torque_nm} N m: {now:?} after {last:?}"
        );
        last = now;
    }
}

#[test]
fn seed_ellipse_sample_matches_a_hand_calculation() {
    // p = p_max sqrt(1 - (y/a)^2), v = |w1 z x (Q - c1) - w2 a2 x (Q - c2)|,
    // dt = (phi_{n+1} - phi_n) / w1, s = v dt, h = k p s.
    let d = drive();
    let tca = run_tca(
        &d,
        &TcaOptions {
            positions: 12,
            ..Default::default()
        },
    )
    .unwrap();
    let k = d.pair.wear_coefficient();
    let samples = ellipse_samples(&d, &tca, 11, k);
    assert_eq!(samples.len(), 12 * 11);
    let s = samples
        .iter()
        .find(|s| s.path_index == 3 && s.major_index == 2)
        .unwrap();
    let st = &tca.positions[3].state;
    let pl = MeshPlacement::new(&d, &Default::default());
    let w1 = 1800.0 * std::f64::consts::TAU / 60.0;
    let w2 = w1 * 25.0 / 160.0;
    let a = st.hertz.a;
    let y = -a + 2.0 * a * 2.5 / 11.0;
    let q = st.solution.point + st.major_axis * y;
    let p = st.hertz.p_max * (1.0 - (y / a).powi(2)).sqrt();
    let v = (Vector3::z().cross(&(q - pl.pinion_centre)) * w1
        - pl.face_gear_axis.cross(&(q - pl.face_gear_centre)) * w2)
        .norm();
    let dt = (tca.positions[4].state.solution.phi1 - tca.positions[3].state.solution.phi1) / w1;
    assert_near!(s.y, y, 1e-12);
    assert_near!(s.pressure, p, 1e-9);
    assert_near!(s.sliding_speed, v, 1e-9);
    assert_near!(s.dt, dt, 1e-15);
    assert_near!(s.depth_per_pass, k * p * v * dt, 1e-20);
    // 1 GPa order pressure, mm/s sliding, 1e-10 mm per pass at k = 1e-18 m^2/N.
    assert!(p > 100.0 && p < 3000.0 && s.depth_per_pass > 1e-13 && s.depth_per_pass < 1e-8);
}

/// 2e6 cycles of the linear law: at 5e6 the worn flanks' relative
/// curvature at the start of the path reaches zero (-7.5e-4 1/mm; the wear's steep edge
/// there, which the shape-preserving interpolant keeps instead of spreading it in
/// ripples), and the point-contact TCA rightly stops there.
#[test]
fn rebuilt_flanks_are_displaced_by_the_wear_depth_and_change_the_te() {
    let d = drive();
    let r = run_wear(&d, &linear(2e6), &mut |_, _| {}).unwrap();
    let map = &r.snapshots[0].map;
    let side = map.side;
    let pinion = d.pinion_involute_surface(side);
    let face_gear = d.face_gear_involute(side);
    for (member, base, grid) in [
        (
            Member::Pinion,
            &pinion as &dyn ParametricSurface,
            &map.pinion,
        ),
        (
            Member::FaceGear,
            &face_gear as &dyn ParametricSurface,
            &map.face_gear,
        ),
    ] {
        let worn = DeviatedSurface {
            base,
            deviation: map,
            member,
            tooth: 0,
            side,
        };
        let mut checked = 0;
        for (j, &t) in grid.t.iter().enumerate() {
            for (i, &u) in grid.u.iter().enumerate() {
                let (Ok(b), Ok(w)) = (base.derivatives(u, t), worn.derivatives(u, t)) else {
                    continue;
                };
                let h = grid.depth[j][i];
                assert_near!(map.depth(member, 0, side, u, t), h, 1e-15);
                assert_near!((b.point - w.point).dot(&b.normal), h, 1e-12);
                assert_near!((b.point - w.point).norm(), h, 1e-12);
                checked += 1;
            }
        }
        assert!(checked > 300);
    }
    // The worn pair's TE is no longer zero (about an arcsecond here).
    let worn = run_tca_with_deviation(&d, &TcaOptions::default(), map).unwrap();
    let te = worn
        .positions
        .iter()
        .map(|p| p.transmission_error.abs())
        .fold(0.0, f64::max)
        .to_degrees()
        * 3600.0;
    assert!(te > 0.1 && te < 100.0, "worn TE {te} arcsec");
    // The first-contact TE of the worn pair (the second method, which the wear report
    // uses) agrees with the tangency TCA while the worn flanks still touch at a point.
    let fc = r.snapshots[0].transmission_error.as_ref().unwrap();
    let fc_max = fc
        .iter()
        .map(|x| x.1.abs())
        .fold(0.0, f64::max)
        .to_degrees()
        * 3600.0;
    assert_near!(fc_max, te, rel = 0.05);
}

#[test]
fn staged_run_reports_its_stages_and_ends_on_the_requested_cycles() {
    let d = drive();
    let o = WearOptions {
        cycles: vec![5e6, 1e7],
        grid: (25, 25),
        ..Default::default()
    };
    let mut calls = Vec::new();
    let r = run_wear(&d, &o, &mut |c, s| calls.push((c, s))).unwrap();
    assert!(r.stages >= 2);
    assert_eq!(calls.len(), r.stages);
    assert_eq!(calls.last().unwrap().0, 1e7);
    assert_eq!(
        r.snapshots.iter().map(|s| s.cycles).collect::<Vec<_>>(),
        vec![5e6, 1e7]
    );
    // No stage adds more than the threshold (2 um) while the flanks are rebuilt.
    assert!(r.snapshots[0].map.pinion.max_depth() <= 2e-3 * r.snapshots[0].stages as f64 + 1e-12);
    // Each state is the same whatever other states are asked for: the stages do not
    // end at requested counts (a count inside a stage takes that stage's wear part way).
    for (alone, i) in [(5e6, 0), (1e7, 1)] {
        let single = WearOptions {
            cycles: vec![alone],
            ..o.clone()
        };
        let s = run_wear(&d, &single, &mut |_, _| {}).unwrap();
        let (a, b) = (&s.snapshots[0].map, &r.snapshots[i].map);
        let scale = b.pinion.max_depth();
        for (flank_a, flank_b) in [(&a.pinion, &b.pinion), (&a.face_gear, &b.face_gear)] {
            for (ra, rb) in flank_a.depth.iter().zip(&flank_b.depth) {
                for (x, y) in ra.iter().zip(rb) {
                    assert!(
                        (x - y).abs() <= 1e-9 * scale,
                        "{alone:e} cycles: {x} vs {y}"
                    );
                }
            }
        }
    }
}

/// Options out of range are refused before any TCA, each variant with its data and the
/// documented limit (4 x 4 grid nodes, positive ascending cycles, a positive stage
/// threshold, a wear coefficient of zero or more).
#[test]
fn wear_options_out_of_range_are_refused_with_their_values() {
    use facegear::wear::WearError;
    let d = drive();
    let refused = |set: fn(&mut WearOptions)| {
        let mut o = linear(1e6);
        set(&mut o);
        run_wear(&d, &o, &mut |_, _| {}).unwrap_err()
    };
    let e = refused(|o| o.grid = (3, 5));
    assert_eq!(
        e,
        WearError::Grid {
            grid: (3, 5),
            min: 4
        }
    );
    assert_eq!(
        e.to_string(),
        "wear: invalid option `grid`: at least 4 x 4 nodes, got (3, 5)"
    );
    let e = refused(|o| o.cycles = vec![2e6, 1e6]);
    assert_eq!(
        e,
        WearError::Cycles {
            cycles: vec![2e6, 1e6]
        }
    );
    let e = refused(|o| o.stage_threshold = 0.0);
    assert_eq!(
        e.to_string(),
        "wear: invalid option `stage_threshold`: must be positive, got 0"
    );
    let e = refused(|o| o.wear_coefficient = Some(-1e-16));
    assert_eq!(
        e,
        WearError::NotPositive {
            field: "wear_coefficient",
            value: -1e-16,
            zero_allowed: true
        }
    );
    assert!(
        e.to_string()
            .ends_with("must be zero or positive, got -0.0000000000000001")
    );
}

/// The worn surface between the grid nodes (the one the mesh, the TCA and the LTCA are
/// built on) neither rises above the largest nodal depth nor falls below zero, on the
/// default wear life (Hertz wear, 15e7 cycles, 41 x 41 nodes): the natural cubic spline
/// it replaced peaked at 23.07 um against the nodal 21.95 um on the pinion (+22 % on the
/// face gear) and dipped to -3.87 um. Sampled 5 x 5 times finer than the grid.
#[test]
fn the_worn_surface_stays_between_zero_and_the_largest_nodal_depth() {
    let d = drive();
    let o = WearOptions {
        cycles: vec![15e7],
        ..Default::default()
    };
    let r = run_wear(&d, &o, &mut |_, _| {}).unwrap();
    let map = &r.snapshots[0].map;
    for (name, grid) in [("pinion", &map.pinion), ("face gear", &map.face_gear)] {
        let nodal = grid.max_depth();
        assert!(nodal > 1e-4, "{name}: no wear ({nodal} mm)");
        let (n, m) = (5 * (grid.u.len() - 1), 5 * (grid.t.len() - 1));
        let (u0, u1) = (grid.u[0], grid.u[grid.u.len() - 1]);
        let (t0, t1) = (grid.t[0], grid.t[grid.t.len() - 1]);
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for k in 0..=n {
            for l in 0..=m {
                let u = u0 + (u1 - u0) * k as f64 / n as f64;
                let t = t0 + (t1 - t0) * l as f64 / m as f64;
                let v = grid.eval(u, t).v;
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
        eprintln!("{name}: nodal max {nodal:e} mm, surface {lo:e} .. {hi:e} mm");
        assert!(
            hi <= nodal * (1.0 + 1e-3),
            "{name}: surface peak {hi} mm above {nodal} mm"
        );
        assert!(lo >= -1e-3 * nodal, "{name}: surface dips to {lo} mm");
        assert_near!(hi, nodal, 1e-12 * nodal);
    }
}
