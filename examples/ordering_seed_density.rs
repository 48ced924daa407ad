//! Seed density (5 teeth, 51 x 81 x 4): nnz(L) and the Cholesky flops of AMD and nested
//! dissection on both members, symbolic analysis only (the numeric factors take tens of
//! seconds and ~4 GB each). The flops of a supernodal factor are
//! $\sum_s \sum_{k=0}^{c_s-1} (r_s - k)^2 \approx c_s r_s^2 - c_s^2 r_s + c_s^3/3$ over the
//! supernodes $s$ of $c_s$ columns and $r_s$ rows (diagonal block included): the
//! multiply-adds of the column updates (George & Liu 1981, ch. 2).
//! `cargo run --release --example ordering_seed_density`.

use facegear::fe::ordering::{NestedDissectionParams, nested_dissection_permutation};
use facegear::fe::solve::Ordering;
use facegear::fe::{Dirichlet, ElementKind, IsotropicElastic, SymbolicCholesky, assemble};
use facegear::gear_data::GearPair;
use facegear::geometry::FaceGearDrive;
use facegear::geometry::deviation::NewFlanks;
use facegear::mesh::{MeshOptions, mesh_face_gear, mesh_pinion};
use std::time::Instant;

/// The multiply-adds of the supernodal factorization of `s` (module doc); `NaN` for a
/// simplicial factor.
fn flops(s: &SymbolicCholesky) -> f64 {
    use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
    let SymbolicCholeskyRaw::Supernodal(sn) = s.faer_symbolic().raw() else {
        return f64::NAN;
    };
    let (begin, end) = (sn.supernode_begin(), sn.supernode_end());
    let rows = sn.col_ptr_for_row_idx();
    (0..sn.n_supernodes())
        .map(|k| {
            let c = (end[k] - begin[k]) as f64;
            let r = c + (rows[k + 1] - rows[k]) as f64;
            c * r * r - c * c * r + c * c * c / 3.0
        })
        .sum()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let d = FaceGearDrive::try_new(&GearPair::default_pair()?)?;
    let o = MeshOptions::default();
    let mat = IsotropicElastic::new(
        d.pair.material.youngs_modulus_mpa,
        d.pair.material.poisson_ratio,
    )?;
    let meshes = [
        mesh_pinion(&d, &o, &NewFlanks)?,
        mesh_face_gear(&d, &o, &NewFlanks)?,
    ];
    for mesh in &meshes {
        let bc: Vec<Dirichlet> = mesh
            .hub_nodes
            .iter()
            .flat_map(|&h| Dirichlet::fix_node(h))
            .collect();
        let sys = assemble(&mesh.nodes, &mesh.elements, &mat, ElementKind::C3D8I, &bc)?;
        let t = Instant::now();
        let amd = SymbolicCholesky::analyze(&sys.stiffness)?;
        let t_amd = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let p = nested_dissection_permutation(
            &mesh.nodes,
            &mesh.elements,
            &sys.equation,
            NestedDissectionParams::default(),
        )?;
        let nd = SymbolicCholesky::analyze_with(&sys.stiffness, Ordering::Custom(&p))?;
        let t_nd = t.elapsed().as_secs_f64();
        println!(
            "seed {}: {} equations, AMD nnz(L) {:.3e} flops {:.3e} ({t_amd:.2} s), \
             ND nnz(L) {:.3e} flops {:.3e} ({t_nd:.2} s), flop ratio ND/AMD {:.3}",
            mesh.member_name(),
            sys.equations(),
            amd.nnz_l() as f64,
            flops(&amd),
            nd.nnz_l() as f64,
            flops(&nd),
            flops(&nd) / flops(&amd)
        );
    }
    Ok(())
}
