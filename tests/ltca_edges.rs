//! Issue 30 item 3: the LTCA's edge contact (`facegear::ltca::edge`) against an
//! independent reference, the unloaded TCA of the same misaligned drive.
//!
//! A face-gear axial shift $\Delta q$ moves the bearing contact across the face width
//! (default pair: the TCA's contact radius goes from 240.0 mm aligned to 253 mm at
//! $\Delta q = +0.25$ mm and 227 mm at $-0.25$ mm, face width 222-266 mm; no unloaded
//! edge contact). Under 200 N m the loaded ellipse is long along the face width, so
//! the loaded contact reaches the end the TCA moved toward: the force within a cell of
//! that end must more than double over the aligned drive's and exceed the other end's
//! (measured: inner end 3.9 % of the force aligned, 17.5 % at -0.25 mm; outer end 0.2 %
//! aligned, 2.9 % at +0.25 mm). The TCA's contact radius decides which end that is, not
//! the LTCA's lattice.
//!
//! And what an edge peak is: refining the contact grid, the largest pressure inside
//! the flank converges while the largest pressure at the edge does not.

mod common;
use common::{run_density_meshes, seed_drive as drive};
use facegear::geometry::FaceGearDrive;
use facegear::geometry::deviation::NewFlanks;
use facegear::ltca::{FlankEdge, LoadedCycle, LtcaModel, LtcaOptions};
use facegear::mesh::MemberMesh;
use facegear::tca::placement::Misalignment;
use facegear::tca::{TcaOptions, run_tca};

/// The TCA's mean contact radius (mm) and the LTCA cycle at 200 N m with the face
/// gear shifted by `dq` (mm) toward the pinion.
fn shifted(
    drive: &FaceGearDrive,
    m: &(MemberMesh, MemberMesh),
    dq: f64,
    grid: (usize, usize),
) -> (f64, LoadedCycle) {
    let tca = run_tca(
        drive,
        &TcaOptions {
            misalignment: Misalignment {
                face_gear_axial: dq,
                ..Default::default()
            },
            ..Default::default()
        },
    )
    .unwrap();
    let radius = tca
        .positions
        .iter()
        .map(|p| p.state.face_gear_radius)
        .sum::<f64>()
        / tca.positions.len() as f64;
    let options = LtcaOptions {
        torque: 200e3,
        positions: 8,
        grid,
        ..Default::default()
    };
    let model = LtcaModel::new(drive, &tca, &m.0, &m.1, &options).unwrap();
    (radius, model.solve_cycle(&NewFlanks).unwrap())
}

/// The share of the cycle's force carried within a cell of `edge`.
fn edge_share(c: &LoadedCycle, edge: FlankEdge) -> f64 {
    let total: f64 = c.positions.iter().map(|p| p.total_force).sum();
    let at: f64 = c
        .positions
        .iter()
        .flat_map(|p| &p.points)
        .filter(|q| q.edges.contains(edge))
        .map(|q| q.force)
        .sum();
    at / total
}

#[test]
fn the_loaded_contact_reaches_the_end_the_tca_moves_toward() {
    let drive = drive();
    let m = run_density_meshes(&drive, 3);
    let grid = LtcaOptions::default().grid;
    let (r0, aligned) = shifted(&drive, &m, 0.0, grid);
    let inner0 = edge_share(&aligned, FlankEdge::InnerEnd);
    let outer0 = edge_share(&aligned, FlankEdge::OuterEnd);
    eprintln!("aligned: TCA radius {r0:.2} mm, inner end {inner0:.4}, outer end {outer0:.4}");
    for dq in [0.25, -0.25] {
        let (r, c) = shifted(&drive, &m, dq, grid);
        let inner = edge_share(&c, FlankEdge::InnerEnd);
        let outer = edge_share(&c, FlankEdge::OuterEnd);
        eprintln!("dq {dq:+}: TCA radius {r:.2} mm, inner end {inner:.4}, outer end {outer:.4}");
        let ((near, near0), (far, _)) = if r > r0 {
            ((outer, outer0), (inner, inner0))
        } else {
            ((inner, inner0), (outer, outer0))
        };
        assert!((r - r0).abs() > 5.0, "the shift must move the TCA contact");
        assert!(
            near > 2.0 * near0 && near > 0.01,
            "dq {dq}: {near} vs {near0}"
        );
        assert!(near > far, "dq {dq}: near {near}, far {far}");
        // Positions that reach the end say so at the position and the pair level.
        let edge = if r > r0 {
            FlankEdge::OuterEnd
        } else {
            FlankEdge::InnerEnd
        };
        let positions = c
            .positions
            .iter()
            .filter(|p| p.edges.contains(edge))
            .count();
        assert!(positions > 0);
        for p in &c.positions {
            let point_force: f64 = p
                .points
                .iter()
                .filter(|q| !q.edges.is_empty())
                .map(|q| q.force)
                .sum();
            assert!((point_force - p.edge_force).abs() <= 1e-9 * p.total_force);
            assert!(p.interior_max_pressure <= p.max_pressure);
        }
    }
}

/// The aligned drive on the contact grid (31 x 41) and on a finer one (45 x 81): the
/// largest pressure farther than `facegear::ltca::INTERIOR_EXCLUSION` Hertz semi-axes from every
/// edge stays within 1 %, and so does $k_m$, while the largest pressure at an edge
/// grows by about $\sqrt 2$ (a flank that ends under load: $p \propto r^{-1/2}$ at
/// the end, Johnson 1985 sec. 5.2, so the mean pressure of the last cell grows as
/// $h^{-1/2}$ when the row spacing $h$ halves). Measured over 21 x 31 to 45 x 81:
/// interior 847, 849, 853, 854, 855 MPa; with the edges 1878, 2250, 2810, 2972, 3244
/// MPa; $k_m$ within 0.4 %.
#[test]
fn the_interior_peak_converges_where_the_edge_peak_grows() {
    let drive = drive();
    let m = run_density_meshes(&drive, 3);
    let peaks = |grid| {
        let (_, c) = shifted(&drive, &m, 0.0, grid);
        let km = c
            .positions
            .iter()
            .map(|p| p.mesh_stiffness(c.torque))
            .sum::<f64>()
            / c.positions.len() as f64;
        (c.max_interior_pressure(), c.max_pressure(), km)
    };
    let (i1, e1, k1) = peaks(LtcaOptions::default().grid);
    let (i2, e2, k2) = peaks((45, 81));
    eprintln!(
        "interior {i1:.0} -> {i2:.0} MPa, with edges {e1:.0} -> {e2:.0} MPa, k_m {k1:.5e} -> \
         {k2:.5e} N/mm"
    );
    assert!((i2 - i1).abs() < 0.01 * i2, "interior {i1} -> {i2}");
    assert!((k2 - k1).abs() < 0.01 * k2, "k_m {k1} -> {k2}");
    let growth = e2 / e1;
    assert!((1.2..1.7).contains(&growth), "edge peak {e1} -> {e2}");
}
