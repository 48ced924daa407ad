//! The sector condensation (`fe::sectors`: one tooth sector's factor and the Schur
//! complement on the sector interfaces) against the monolithic path kept as the
//! reference (`ComplianceMethod::Condensation`: the whole member assembled, ordered
//! and factored, `fe::condensation`), solved in the same run: the compliance entries
//! agree to round-off (interior flank nodes of every tooth and interface nodes), the
//! k_m curve to 1e-9 at every position for 3 and 5 teeth at 8x14x2 and 3 teeth at
//! 12x21x3, released sector factors give the kept ones' curve (also when positions
//! double the cut-off), and teeth that are not copies of one sector (a deviation that
//! differs per tooth) are refused by the decomposition and solved monolithically.

mod common_stiffness;

use common_stiffness::{contact_model, drive, exact_gaps, members, mesh_options};
use facegear::fe::condensation::FlankCondenser;
use facegear::fe::member_model::MemberModel;
use facegear::fe::sectors::{SectorCondenser, SectorLayout};
use facegear::fe::{ElementKind, FeError, IsotropicElastic};
use facegear::geometry::curve::Side;
use facegear::geometry::deviation::{FlankDeviation, Member as DevMember};
use facegear::geometry::sampling::Region;
use facegear::mesh::{MemberMesh, MeshDensity, mesh_face_gear, mesh_pinion};
use facegear::stiffness::{
    ComplianceMethod, ContactModel, FactorRetention, StiffnessOptions, mesh_stiffness_curve,
};
use facegear::tca::{TcaOptions, run_tca};
use nalgebra::Vector3;
use std::f64::consts::TAU;
use std::time::Instant;

fn density(width: usize, height: usize, thickness: usize) -> MeshDensity {
    MeshDensity {
        width,
        height,
        thickness,
    }
}

fn material() -> IsotropicElastic {
    let d = drive();
    IsotropicElastic::new(
        d.pair.material.youngs_modulus_mpa,
        d.pair.material.poisson_ratio,
    )
    .expect("material")
}

/// Every third flank node of every tooth (its unit normal as direction), and every
/// fifth node shared by two teeth (the interface, along a fixed oblique direction).
fn sample_nodes(mesh: &MemberMesh) -> Vec<(usize, Vector3<f64>)> {
    let mut out: Vec<(usize, Vector3<f64>)> = mesh
        .profile_nodes
        .iter()
        .filter(|p| p.region == Region::Flank)
        .step_by(3)
        .map(|p| (p.node, -p.normal))
        .collect();
    let mut teeth_of = vec![Vec::<i32>::new(); mesh.nodes.len()];
    for (e, t) in mesh.elements.iter().zip(&mesh.element_tooth) {
        for &n in e {
            if !teeth_of[n].contains(t) {
                teeth_of[n].push(*t);
            }
        }
    }
    let hub: std::collections::HashSet<usize> = mesh.hub_nodes.iter().copied().collect();
    let shared: Vec<usize> = (0..mesh.nodes.len())
        .filter(|&n| teeth_of[n].len() > 1 && !hub.contains(&n))
        .step_by(5)
        .collect();
    assert!(!shared.is_empty(), "no interface nodes");
    let d = Vector3::new(0.3, -0.5, 0.8).normalize();
    out.extend(shared.into_iter().map(|n| (n, d)));
    out.sort_by_key(|p| p.0);
    out.dedup_by_key(|p| p.0);
    out
}

/// The member's sectors (each tooth a copy of the reference sector).
fn sector_condenser(mesh: &MemberMesh, teeth: u32) -> SectorCondenser {
    let layout = SectorLayout::from_teeth(&mesh.element_tooth, TAU / f64::from(teeth));
    SectorCondenser::new(
        &mesh.nodes,
        &mesh.elements,
        &mesh.hub_nodes,
        &layout,
        &material(),
        ElementKind::C3D8ICalculix,
    )
    .expect("sectors")
}

/// The sector condensation's compliance against the monolithic factor's at the
/// sampled nodes, columns added in two steps (rows then grow by reciprocity).
fn assert_compliance_agrees(mesh: &MemberMesh, teeth: u32) {
    let m = material();
    let kind = ElementKind::C3D8ICalculix;
    let t = Instant::now();
    let model = MemberModel::from_mesh(mesh, &m, kind).expect("member model");
    let t_mono = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let mut sectors = sector_condenser(mesh, teeth);
    let t_sect = t.elapsed().as_secs_f64();
    assert_eq!(sectors.member_equations(), model.equations());
    let wanted = sample_nodes(mesh);
    let (nodes, dirs): (Vec<usize>, Vec<Vector3<f64>>) = wanted.into_iter().unzip();
    let half = nodes.len() / 2;
    let mut mono = FlankCondenser::new(&model);
    for (lo, hi) in [(0, half), (half, nodes.len())] {
        let a = mono
            .add(&model, &nodes[lo..hi], &dirs[lo..hi])
            .expect("monolithic");
        let b = sectors.add(&nodes[lo..hi], &dirs[lo..hi]).expect("sectors");
        assert_eq!((a.nrows(), a.ncols()), (b.nrows(), b.ncols()));
        let scale = a.amax();
        let diff = (&a - &b).amax();
        eprintln!(
            "{:?}: {} x {} entries, largest {scale:.3e} mm/N, largest difference {diff:.3e}",
            mesh.member,
            a.nrows(),
            a.ncols()
        );
        assert!(diff <= 1e-9 * scale, "difference {diff} of {scale}");
    }
    eprintln!(
        "{:?}: factor monolithic {t_mono:.2} s (nnz(L) {}), sectors {t_sect:.2} s (nnz {})",
        mesh.member,
        model.cholesky.nnz_l(),
        sectors.nnz_l()
    );
}

#[test]
fn sector_compliance_equals_the_monolithic_factor() {
    let d = drive();
    for teeth in [3, 5] {
        let o = mesh_options(teeth, density(8, 14, 2));
        let (pinion, face) = members(&d, &o);
        assert_compliance_agrees(&pinion, d.pinion.teeth);
        assert_compliance_agrees(&face, d.pair.face_gear.teeth);
    }
}

fn km(
    teeth: usize,
    dens: MeshDensity,
    positions: usize,
    method: ComplianceMethod,
    retention: FactorRetention,
    cutoff: f64,
) -> (Vec<f64>, usize) {
    let d = drive();
    let o = mesh_options(teeth, dens);
    let (pinion, face) = members(&d, &o);
    let tca = run_tca(&d, &TcaOptions::default()).expect("tca");
    let mut model = contact_model(&d, &o, &pinion, &face);
    model.set_compliance_method(method);
    model.set_factor_retention(retention);
    let mut contact = exact_gaps(&d);
    contact.cutoff = cutoff;
    let so = StiffnessOptions {
        positions,
        contact,
        fourier_order: 1,
    };
    let t = Instant::now();
    let c = mesh_stiffness_curve(&mut model, &d, &tca, &so, &mut |_, _| {}).expect("curve");
    let (p, g) = model.factorizations();
    eprintln!(
        "{method:?} {retention:?} {teeth} teeth {}x{}x{}: curve {:.2} s (factor {:.2} s, \
         compliance {:.2} s), factorizations {p} + {g}, nnz {}",
        dens.width,
        dens.height,
        dens.thickness,
        t.elapsed().as_secs_f64(),
        model.factor_seconds(),
        model.solve_seconds(),
        model.nnz_l()
    );
    (c.km, p + g)
}

fn assert_curves_agree(teeth: usize, dens: MeshDensity, positions: usize) {
    let keep = FactorRetention::Keep;
    let (mono, _) = km(
        teeth,
        dens,
        positions,
        ComplianceMethod::Condensation,
        keep,
        0.02,
    );
    let (sect, _) = km(
        teeth,
        dens,
        positions,
        ComplianceMethod::Sectors,
        keep,
        0.02,
    );
    assert_eq!(mono.len(), sect.len());
    for (k, (a, b)) in mono.iter().zip(&sect).enumerate() {
        let rel = (a - b).abs() / a;
        assert!(
            rel < 1e-9,
            "position {k}: k_m {a} monolithic vs {b} sectors"
        );
    }
}

/// 3 and 5 teeth at 8x14x2, 3 teeth at 12x21x3.
#[test]
fn sector_curve_equals_the_monolithic_curve() {
    for (teeth, dens, positions) in [
        (3, density(8, 14, 2), 6),
        (5, density(8, 14, 2), 6),
        (3, density(12, 21, 3), 4),
    ] {
        assert_curves_agree(teeth, dens, positions);
    }
}

/// Released sector factors against kept ones; with a cut-off small enough that
/// positions double it, released members are factored again (over all their nodes).
#[test]
fn released_sectors_give_the_curve_of_kept_ones() {
    for cutoff in [0.02, 0.0015] {
        let dens = density(8, 14, 2);
        let m = ComplianceMethod::Sectors;
        let (kept, kept_f) = km(3, dens, 6, m, FactorRetention::Keep, cutoff);
        let (released, released_f) = km(3, dens, 6, m, FactorRetention::Release, cutoff);
        assert_eq!(kept_f, 2);
        if cutoff < 0.01 {
            assert!(released_f > 2, "no member was factored again");
        }
        for (k, (a, b)) in kept.iter().zip(&released).enumerate() {
            assert!(
                (a - b).abs() <= 1e-10 * a,
                "position {k}: kept {a} released {b}"
            );
        }
    }
}

/// A flank deviation that differs per tooth (0.5 um per tooth index, on the pinion).
struct PerTooth;

impl FlankDeviation for PerTooth {
    fn depth(&self, member: DevMember, tooth: i32, _: Side, _: f64, _: f64) -> f64 {
        if member == DevMember::Pinion {
            5e-4 * f64::from(tooth + 1)
        } else {
            0.0
        }
    }
}

/// Teeth that are not copies of one sector: the decomposition refuses the pinion, and
/// the contact model solves it monolithically (the same k_m as the monolithic path).
#[test]
fn different_teeth_are_solved_monolithically() {
    let d = drive();
    let o = mesh_options(3, density(8, 14, 2));
    let pinion = mesh_pinion(&d, &o, &PerTooth).expect("pinion");
    let face = mesh_face_gear(&d, &o, &PerTooth).expect("face gear");
    let layout = SectorLayout::from_teeth(&pinion.element_tooth, TAU / f64::from(d.pinion.teeth));
    let err = SectorCondenser::new(
        &pinion.nodes,
        &pinion.elements,
        &pinion.hub_nodes,
        &layout,
        &material(),
        ElementKind::C3D8ICalculix,
    )
    .err()
    .expect("the pinion's teeth differ");
    assert!(matches!(err, FeError::SectorMismatch { .. }), "{err}");
    eprintln!("{err}");
    let tca = run_tca(&d, &TcaOptions::default()).expect("tca");
    let curve = |method: Option<ComplianceMethod>| {
        let mut model = ContactModel::new(
            &d,
            &pinion,
            &face,
            o.side,
            &PerTooth,
            ElementKind::C3D8ICalculix,
            2,
        )
        .expect("model");
        if let Some(m) = method {
            model.set_compliance_method(m);
        }
        let so = StiffnessOptions {
            positions: 4,
            contact: exact_gaps(&d),
            fourier_order: 1,
        };
        mesh_stiffness_curve(&mut model, &d, &tca, &so, &mut |_, _| {})
            .expect("curve")
            .km
    };
    let (default, mono) = (curve(None), curve(Some(ComplianceMethod::Condensation)));
    for (a, b) in default.iter().zip(&mono) {
        assert!((a - b).abs() <= 1e-9 * a, "{a} vs {b}");
    }
}

/// The member's displacements under nodal loads by the sectors
/// (`SectorCondenser::solve_loads`: forward substitution per sector, the interface
/// solve, back substitution per sector) against the monolithic factor's solve of the
/// same loads: loads on flank nodes of every tooth, on interface nodes and on inner
/// nodes, three load cases, 3 and 5 teeth at 8x14x2; every node's displacement to 1e-9
/// of the largest.
#[test]
fn member_solve_by_sectors_equals_the_monolithic_solve() {
    use facegear::fe::NodalLoad;
    use facegear::math::SplitMix64;
    let d = drive();
    let m = material();
    let kind = ElementKind::C3D8ICalculix;
    for teeth in [3, 5] {
        let o = mesh_options(teeth, density(8, 14, 2));
        let (pinion, face) = members(&d, &o);
        for (mesh, member_teeth) in [(&pinion, d.pinion.teeth), (&face, d.pair.face_gear.teeth)] {
            let model = MemberModel::from_mesh(mesh, &m, kind).expect("member model");
            let sectors = sector_condenser(mesh, member_teeth);
            let mut rng = SplitMix64::new(17 + teeth as u64);
            let nodes = sample_nodes(mesh);
            let cases: Vec<Vec<NodalLoad>> = (0..3)
                .map(|_| {
                    let mut loads = Vec::new();
                    for &(node, dir) in &nodes {
                        if rng.next_f64() < 0.3 {
                            let force = dir * (100.0 * rng.next_f64());
                            loads.push(NodalLoad { node, force });
                        }
                    }
                    // Inner nodes anywhere (clamped hub nodes take their load into the
                    // support and move by zero in both solves).
                    for _ in 0..20 {
                        let node = rng.below(mesh.nodes.len());
                        let f = Vector3::new(rng.next_f64(), rng.next_f64(), rng.next_f64());
                        loads.push(NodalLoad {
                            node,
                            force: 50.0 * (f - Vector3::repeat(0.5)),
                        });
                    }
                    loads
                })
                .collect();
            let mono = model.solve_cases(&cases).expect("monolithic solve");
            let by_sectors = sectors.solve_loads(&cases).expect("sector solve");
            for (a, b) in mono.iter().zip(&by_sectors) {
                let scale = a.iter().map(|u| u.norm()).fold(0.0, f64::max);
                let diff = a
                    .iter()
                    .zip(b)
                    .map(|(x, y)| (x - y).norm())
                    .fold(0.0, f64::max);
                eprintln!(
                    "{:?}, {teeth} teeth: largest displacement {scale:.3e} mm, difference {diff:.3e}",
                    mesh.member
                );
                assert!(
                    scale > 0.0 && diff <= 1e-9 * scale,
                    "difference {diff} of {scale}"
                );
            }
        }
    }
}
