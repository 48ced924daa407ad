//! The face-gear loaded contact analysis (`facegear::ltca`) against independent
//! references: Hertz theory on new flanks, the KKT conditions and the torque balance at
//! every position, the influence-coefficient stiffness curve of `facegear::stiffness` on
//! the same meshes, and the seed's qualitative wear law over the whole life.

mod common;
use common::{run_density_meshes as meshes, seed_drive as drive};
use facegear::fe::ElementKind;
use facegear::gear_data::GearPair;
use facegear::geometry::FaceGearDrive;
use facegear::geometry::deviation::NewFlanks;
use facegear::ltca::{
    BodyModel, LoadedLifeSettings, LocalModel, LtcaModel, LtcaOptions, PairSelection,
    run_loaded_wear,
};
use facegear::mesh::{MeshDensity, MeshOptions, mesh_face_gear, mesh_pinion};
use facegear::stiffness::{
    ContactModel, ContactOptions, GapGeometry, LocalCompliance, StiffnessOptions,
    mesh_stiffness_curve,
};
use facegear::tca::{TcaOptions, TcaResult, run_tca};
use facegear::wear::WearOptions;

/// Centre, principal directions and semi-axes from the force-weighted second moments
/// of the loaded cells: for the Hertz pressure $p_0\sqrt{1 - x^2/a^2 - y^2/b^2}$,
/// $\int p x^2 dA / \int p\,dA = a^2/5$.
struct Moments {
    centre: (f64, f64),
    /// Unit vector of the major axis.
    major: (f64, f64),
    a: f64,
    b: f64,
}

fn moment_ellipse(points: &[(f64, f64, f64)]) -> Moments {
    let w: f64 = points.iter().map(|p| p.2).sum();
    let mx = points.iter().map(|p| p.0 * p.2).sum::<f64>() / w;
    let my = points.iter().map(|p| p.1 * p.2).sum::<f64>() / w;
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for (x, y, f) in points {
        sxx += f * (x - mx).powi(2) / w;
        syy += f * (y - my).powi(2) / w;
        sxy += f * (x - mx) * (y - my) / w;
    }
    let tr = 0.5 * (sxx + syy);
    let d = (0.25 * (sxx - syy).powi(2) + sxy * sxy).sqrt();
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    Moments {
        centre: (mx, my),
        major: (angle.cos(), angle.sin()),
        a: (5.0 * (tr + d)).sqrt(),
        b: (5.0 * (tr - d)).sqrt(),
    }
}

/// RMS and largest deviation, over p_0, of the cells' pressures from Hertz's
/// p_0 sqrt(1 - rho^2) inside rho < 0.8 of the moment ellipse.
fn profile_deviation(
    pos: &facegear::ltca::LoadedPosition,
    sp: &facegear::ltca::grid::GridSpacing,
    p0: f64,
) -> (f64, f64) {
    let cells: Vec<(f64, f64, f64)> = pos
        .points
        .iter()
        .filter(|p| p.force > 0.0)
        .map(|p| (p.col as f64 * sp.d_xi, f64::from(p.row) * sp.d_eta, p.force))
        .collect();
    let m = moment_ellipse(&cells);
    let (mut worst, mut sum2, mut n) = (0.0f64, 0.0, 0usize);
    for p in &pos.points {
        let (x, y) = (
            p.col as f64 * sp.d_xi - m.centre.0,
            f64::from(p.row) * sp.d_eta - m.centre.1,
        );
        let (s1, s2) = (
            x * m.major.0 + y * m.major.1,
            -x * m.major.1 + y * m.major.0,
        );
        let rho2 = (s1 / m.a).powi(2) + (s2 / m.b).powi(2);
        if rho2 < 0.64 {
            let e = (p.pressure - p0 * (1.0 - rho2).sqrt()).abs() / p0;
            worst = worst.max(e);
            sum2 += e * e;
            n += 1;
        }
    }
    assert!(n > 30, "{n} interior cells");
    ((sum2 / n as f64).sqrt(), worst)
}

/// One pair on two elastic half-spaces with the exact flank separations: the peak
/// pressure and both semi-axes agree with Hertz theory (exact elliptic integrals,
/// `contact::hertz`, from the TCA's relative curvatures under the same normal force),
/// and refining the grid moves the peak by less than 2 %.
#[test]
fn one_pair_on_half_spaces_matches_hertz() {
    let drive = drive();
    let tca = run_tca(&drive, &TcaOptions::default()).unwrap();
    let (pm, gm) = meshes(&drive, 3);
    let torque = drive.pair.pinion_torque();
    let solve = |grid: (usize, usize)| {
        let opts = LtcaOptions {
            torque,
            positions: 4,
            grid,
            body: BodyModel::HalfSpaceOnly,
            local: LocalModel::HalfSpace,
            pairs: PairSelection::ObservedOnly,
            ..Default::default()
        };
        let model = LtcaModel::new(&drive, &tca, &pm, &gm, &opts).unwrap();
        let spacing = model.spacing;
        let pos = model.solve_position(0, &NewFlanks).unwrap();
        (spacing, pos)
    };
    let (sp, pos) = solve((61, 41));
    // Hertz at the same pinion angle, from the TCA.
    let at = tca
        .positions
        .iter()
        .min_by(|a, b| {
            (a.state.solution.phi1 - pos.phi1)
                .abs()
                .total_cmp(&(b.state.solution.phi1 - pos.phi1).abs())
        })
        .unwrap();
    assert!(
        (at.state.solution.phi1 - pos.phi1).abs() < 0.01,
        "TCA position near"
    );
    let h = &at.state.hertz;
    let cells: Vec<(f64, f64, f64)> = pos
        .points
        .iter()
        .filter(|p| p.force > 0.0)
        .map(|p| (p.col as f64 * sp.d_xi, f64::from(p.row) * sp.d_eta, p.force))
        .collect();
    let m = moment_ellipse(&cells);
    let (a, b) = (m.a, m.b);
    let rel = |x: f64, y: f64| (x - y).abs() / y;
    println!(
        "ltca p_max {:.1} a {:.3} b {:.4}; hertz {:.1} {:.3} {:.4}",
        pos.max_pressure, a, b, h.p_max, h.a, h.b
    );
    assert!((pos.total_force - at.state.normal_force).abs() / at.state.normal_force < 0.01);
    assert!(rel(pos.max_pressure, h.p_max) < 0.05, "peak pressure");
    assert!(rel(a, h.a) < 0.05, "semi-axis a");
    assert!(rel(b, h.b) < 0.05, "semi-axis b");
    let (rms, worst) = profile_deviation(&pos, &sp, h.p_max);
    println!("elliptical profile 61x41: RMS {rms:.4}, worst {worst:.4} of p0");
    let (sf, fine) = solve((61, 61));
    let (rms_f, worst_f) = profile_deviation(&fine, &sf, h.p_max);
    println!("elliptical profile 61x61: RMS {rms_f:.4}, worst {worst_f:.4} of p0");
    // Measured: RMS 5.0 % and worst 10.4 % of p_0 at both profile densities; refining
    // along the profile does not reduce it, so it is the exact flanks' departure from
    // Hertz's quadratic separation over a 22 mm ellipse (and the 0.8 mm face-width
    // cells), not the profile discretisation.
    for (r, w) in [(rms, worst), (rms_f, worst_f)] {
        assert!(
            r < 0.06 && w < 0.12,
            "pressure profile off the ellipse: RMS {r}, worst {w}"
        );
    }
    assert!(
        rel(fine.max_pressure, pos.max_pressure) < 0.02,
        "refinement: {} against {}",
        fine.max_pressure,
        pos.max_pressure
    );
}

/// Every position of the full model (FE bodies, half-space correction, all pairs):
/// moment equal to the torque to 1e-6, forces and separations complementary, the pair
/// loads summing to the normal load, and the mesh stiffness between the ISO 6336
/// method-B scale of 1e8 and 1e9 N/m.
#[test]
fn every_position_balances_the_torque_with_complementary_forces() {
    let drive = drive();
    let tca = run_tca(&drive, &TcaOptions::default()).unwrap();
    let (pm, gm) = meshes(&drive, 3);
    for torque_nm in [50.0, 200.0, 400.0] {
        let opts = LtcaOptions {
            torque: torque_nm * 1e3,
            positions: 8,
            ..Default::default()
        };
        let model = LtcaModel::new(&drive, &tca, &pm, &gm, &opts).unwrap();
        let cycle = model.solve_cycle(&NewFlanks).unwrap();
        for p in &cycle.positions {
            let moment: f64 = p.points.iter().map(|q| q.force * q.lever).sum();
            assert!(
                (moment - opts.torque).abs() < 1e-6 * opts.torque,
                "moment {moment} vs {}",
                opts.torque
            );
            let shares: f64 = p.pairs.iter().map(|s| s.force).sum();
            assert!((shares - p.total_force).abs() < 1e-9 * p.total_force);
            assert!(p.points.iter().all(|q| q.force >= 0.0));
            assert!(p.theta > p.theta0);
            let km = p.mesh_stiffness(opts.torque) * 1e3;
            assert!((1e8..1e9).contains(&km), "k_m {km:e} N/m");
        }
    }
}

/// New flanks with the deck's penalty law on the same meshes: the loaded k_m of the
/// LTCA's grid equals the influence-coefficient curve of `facegear::stiffness` (4 x 4
/// Gauss points per FE face: with 2 x 2 the faces cannot resolve the 0.5 mm wide
/// contact band and differ by up to 1.7 %) within 1 % at every position.
#[test]
fn penalty_model_equals_the_stiffness_curve() {
    let drive = drive();
    let tca = run_tca(&drive, &TcaOptions::default()).unwrap();
    let (pm, gm) = meshes(&drive, 3);
    let torque = drive.pair.pinion_torque();
    let slope = 10.0 * drive.pair.material.youngs_modulus_mpa;
    let positions = 6;
    let opts = LtcaOptions {
        torque,
        positions,
        local: LocalModel::Penalty { slope },
        ..Default::default()
    };
    let model = LtcaModel::new(&drive, &tca, &pm, &gm, &opts).unwrap();
    let cycle = model.solve_cycle(&NewFlanks).unwrap();
    let mut cm = ContactModel::new(
        &drive,
        &pm,
        &gm,
        tca.options.side,
        &NewFlanks,
        ElementKind::C3D8ICalculix,
        4,
    )
    .unwrap();
    let curve = mesh_stiffness_curve(
        &mut cm,
        &drive,
        &tca,
        &StiffnessOptions {
            positions,
            contact: ContactOptions {
                torque,
                gaps: GapGeometry::Exact,
                local: LocalCompliance::Penalty { slope },
                cutoff: 0.02,
            },
            fourier_order: 2,
        },
        &mut |_, _| {},
    )
    .unwrap();
    for (a, b) in cycle.mesh_stiffness().iter().zip(&curve.km) {
        println!("ltca {a:.5e} stiffness {b:.5e} N/mm");
        assert!((a - b).abs() / b < 0.01, "{a} vs {b}");
    }
}

/// Out-of-range options are refused by name before any work.
#[test]
fn bad_options_name_the_option() {
    let drive = drive();
    let tca: TcaResult = run_tca(&drive, &TcaOptions::default()).unwrap();
    let (pm, gm) = meshes(&drive, 3);
    let base = LtcaOptions {
        torque: 1e5,
        ..Default::default()
    };
    for (opts, field) in [
        (
            LtcaOptions {
                torque: -1.0,
                ..base
            },
            "torque",
        ),
        (
            LtcaOptions {
                grid: (2, 41),
                ..base
            },
            "grid",
        ),
        (
            LtcaOptions {
                grid: (400, 400),
                ..base
            },
            "grid",
        ),
        (
            LtcaOptions {
                positions: 0,
                ..base
            },
            "positions",
        ),
        (
            LtcaOptions {
                band: Some(f64::NAN),
                ..base
            },
            "band",
        ),
    ] {
        match LtcaModel::new(&drive, &tca, &pm, &gm, &opts) {
            Err(e) if e.option().is_some() => assert_eq!(e.option(), Some(field), "{e}"),
            Err(e) => panic!("{field}: {e}"),
            Ok(_) => panic!("{field} accepted"),
        }
    }
}

/// The loaded wear life of `wear` with the default LTCA settings.
fn default_life(drive: &FaceGearDrive, wear: &WearOptions) -> facegear::ltca::LoadedLife {
    run_loaded_wear(drive, wear, &LoadedLifeSettings::default(), &mut |_, _| {}).unwrap()
}

/// The whole wear life on the loaded contact runs every stage to 15e7 cycles with no
/// stop, and the seed's qualitative law holds: the pinion wears more than the face
/// gear, and along the mid face width the wear is largest toward the root and the tip
/// and near zero at the pitch line.
#[test]
fn wear_life_runs_to_the_last_cycle_with_the_seed_pattern() {
    let drive = drive();
    let wear = WearOptions::default();
    let life = default_life(&drive, &wear);
    let r = &life.result;
    assert!(r.update_stopped.is_none());
    assert!(r.stages >= 5, "{} stages", r.stages);
    let last = r.snapshots.last().unwrap();
    assert_eq!(last.cycles, 15e7);
    let (hp, hg) = (last.map.pinion.max_depth(), last.map.face_gear.max_depth());
    assert!(hp > hg && hg > 0.0, "pinion {hp} face gear {hg}");
    // Wear grows with cycles.
    let maxes: Vec<f64> = r
        .snapshots
        .iter()
        .map(|s| s.map.pinion.max_depth())
        .collect();
    assert!(maxes.windows(2).all(|w| w[1] > w[0]));
    // Mid face width profile of the pinion: the minimum lies inside, far below both
    // ends' maxima.
    let grid = &last.map.pinion;
    let i = grid.u.len() / 2;
    let profile: Vec<f64> = grid.depth.iter().map(|row| row[i]).collect();
    // Worn: above a thousandth of the profile's largest wear (the lattice's edge cells
    // leave round-off-sized wear on the flank's last nodes).
    let floor = 1e-3 * profile.iter().copied().fold(0.0, f64::max);
    let worn: Vec<usize> = (0..profile.len()).filter(|&j| profile[j] > floor).collect();
    let (first, end) = (worn[0], *worn.last().unwrap());
    let (jmin, hmin) = (first..=end)
        .map(|j| (j, profile[j]))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    let root = profile[first..jmin].iter().copied().fold(0.0, f64::max);
    let tip = profile[jmin..=end].iter().copied().fold(0.0, f64::max);
    assert!(jmin > first && jmin < end);
    assert!(hmin < 0.1 * root && hmin < 0.2 * tip, "{profile:?}");
    // The loaded report exists at every requested count.
    assert!(r.snapshots.iter().all(|s| s.report.is_some()) && r.new_report.is_some());
}

/// Vijayakar's checks of the FE/half-space combination (`shared/reference/
/// loaded-contact.md`): at a fixed FE mesh, refining the contact grid changes the
/// loaded approach (the total compliance under the torque) by a vanishing amount; at a
/// fixed contact grid, refining the FE mesh changes it by little, the correction taking
/// up what the coarse FE cannot resolve.
#[test]
fn approach_converges_with_the_contact_grid_and_the_fe_mesh() {
    let drive = drive();
    let tca = run_tca(&drive, &TcaOptions::default()).unwrap();
    let torque = drive.pair.pinion_torque();
    let approach = |density: MeshDensity, grid: (usize, usize), local: LocalModel| {
        let mo = MeshOptions {
            teeth: 3,
            density,
            ..Default::default()
        };
        let pm = mesh_pinion(&drive, &mo, &NewFlanks).unwrap();
        let gm = mesh_face_gear(&drive, &mo, &NewFlanks).unwrap();
        let opts = LtcaOptions {
            torque,
            positions: 4,
            grid,
            local,
            ..Default::default()
        };
        let model = LtcaModel::new(&drive, &tca, &pm, &gm, &opts).unwrap();
        model.solve_position(0, &NewFlanks).unwrap().approach()
    };
    let d = |w, h, t| MeshDensity {
        width: w,
        height: h,
        thickness: t,
    };
    let hs = LocalModel::HalfSpace;
    let grids: Vec<f64> = [(21, 21), (31, 41), (41, 61)]
        .iter()
        .map(|&g| approach(d(12, 21, 3), g, hs))
        .collect();
    let meshes: Vec<f64> = [d(8, 14, 2), d(12, 21, 3), d(16, 28, 4)]
        .iter()
        .map(|&m| approach(m, (31, 41), hs))
        .collect();
    let bare: Vec<f64> = [d(8, 14, 2), d(12, 21, 3), d(16, 28, 4)]
        .iter()
        .map(|&m| {
            approach(
                m,
                (31, 41),
                LocalModel::Penalty {
                    slope: 1e3 * drive.pair.material.youngs_modulus_mpa,
                },
            )
        })
        .collect();
    println!(
        "grid refinement: {grids:?}\nFE refinement (corrected): {meshes:?}\nFE refinement (bare FE): {bare:?}"
    );
    let step = |v: &[f64], i: usize| (v[i + 1] - v[i]).abs() / v[i + 1];
    // Measured: grid steps 1.1 % then 0.8 %; corrected FE steps 2.9 % then 0.3 %, while
    // the bare FE's approach keeps growing (1.7 % then 5.2 %) as the mesh resolves more
    // of the local deformation.
    assert!(step(&grids, 0) < 0.015 && step(&grids, 1) < step(&grids, 0));
    assert!(step(&meshes, 1) < 0.01);
    assert!(step(&bare, 1) > 3.0 * step(&meshes, 1));
}

/// Designs a user brings (20 deg, an 18/20 pinion and shaper, a 60-tooth face gear, a
/// module-2 pair) at a light and the rated torque: every position solves, balances
/// the torque to 1e-6, and on one pair carrying the whole load (half-spaces) matches
/// Hertz's peak pressure within 5 %.
#[test]
fn designs_and_loads_balance_the_torque_and_match_hertz() {
    let base = GearPair::default_pair().unwrap();
    let edit = |f: &dyn Fn(&mut GearPair)| {
        let mut p = base.clone();
        f(&mut p);
        p
    };
    let designs = [
        edit(&|p| {
            p.pair.pressure_angle_deg = 20.0;
            p.face_gear.inner_radius_mm = 230.0;
            p.face_gear.outer_radius_mm = 268.0;
        }),
        edit(&|p| {
            p.pinion.teeth = 18;
            p.shaper.teeth = 20;
        }),
        edit(&|p| {
            p.face_gear.teeth = 60;
            p.face_gear.inner_radius_mm = 85.321;
            p.face_gear.outer_radius_mm = 99.75;
        }),
        edit(&|p| {
            p.pair.module_mm = 2.0;
            p.face_gear.inner_radius_mm = 150.0;
            p.face_gear.outer_radius_mm = 176.0;
        }),
    ];
    for pair in &designs {
        let drive = FaceGearDrive::try_new(pair).unwrap();
        let (pm, gm) = meshes(&drive, 3);
        for torque in [
            0.25 * drive.pair.pinion_torque(),
            drive.pair.pinion_torque(),
        ] {
            let tca = run_tca(
                &drive,
                &TcaOptions {
                    torque: Some(torque),
                    ..Default::default()
                },
            )
            .unwrap();
            let opts = LtcaOptions {
                torque,
                positions: 4,
                ..Default::default()
            };
            let cycle = LtcaModel::new(&drive, &tca, &pm, &gm, &opts)
                .unwrap()
                .solve_cycle(&NewFlanks)
                .unwrap();
            for p in &cycle.positions {
                let moment: f64 = p.points.iter().map(|q| q.force * q.lever).sum();
                assert!((moment - torque).abs() < 1e-6 * torque);
            }
            let hs = LtcaOptions {
                body: BodyModel::HalfSpaceOnly,
                pairs: PairSelection::ObservedOnly,
                grid: (61, 41),
                ..opts
            };
            let pos = LtcaModel::new(&drive, &tca, &pm, &gm, &hs)
                .unwrap()
                .solve_position(0, &NewFlanks)
                .unwrap();
            let at = tca
                .positions
                .iter()
                .min_by(|a, b| {
                    (a.state.solution.phi1 - pos.phi1)
                        .abs()
                        .total_cmp(&(b.state.solution.phi1 - pos.phi1).abs())
                })
                .unwrap();
            let p0 = at.state.hertz.p_max;
            println!(
                "{} deg, N1 {}, N2 {}, m {}: T {:.0} N m, p_max {:.1} vs Hertz {:.1}",
                pair.pair.pressure_angle_deg,
                pair.pinion.teeth,
                pair.face_gear.teeth,
                pair.pair.module_mm,
                torque * 1e-3,
                pos.max_pressure,
                p0
            );
            assert!((pos.max_pressure - p0).abs() < 0.05 * p0);
        }
    }
}

/// The loaded wear life is well conditioned: a torque 1e-12 apart gives the same wear
/// map after the first stage to 1e-9 of its largest depth. (It did not while the wear
/// lattice's inverse bilinear interpolation gave up on points at random: 22 of the
/// 1,681 pinion nodes took no wear under one of the two torques, up to 1.7 um apart.)
#[test]
fn the_first_wear_stage_does_not_amplify_a_tiny_torque_change() {
    let drive = drive();
    let torque = drive.pair.pinion_torque();
    let map_at = |t: f64| {
        let mut wear = WearOptions {
            cycles: vec![1.2e7],
            ..Default::default()
        };
        wear.tca.torque = Some(t);
        let life = default_life(&drive, &wear);
        assert_eq!(life.result.stages, 1);
        life.result.snapshots[0].map.clone()
    };
    let (a, b) = (map_at(torque), map_at(torque * (1.0 + 1e-12)));
    for (ga, gb) in [(&a.pinion, &b.pinion), (&a.face_gear, &b.face_gear)] {
        let top = ga.max_depth();
        let worst = ga
            .depth
            .iter()
            .flatten()
            .zip(gb.depth.iter().flatten())
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max);
        assert!(top > 0.0 && worst < 1e-9 * top, "{worst} of {top}");
    }
}
