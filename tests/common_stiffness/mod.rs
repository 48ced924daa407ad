//! The contact model of the face-gear stiffness tests (`stiffness_face_gear`,
//! `stiffness_refinement`): the default pair, member meshes of a density, both members
//! factored with ccx's C3D8I and the penalty contact options.

use facegear::fe::ElementKind;
use facegear::gear_data::GearPair;
use facegear::geometry::FaceGearDrive;
use facegear::geometry::deviation::NewFlanks;
use facegear::mesh::{MemberMesh, MeshDensity, MeshOptions, mesh_face_gear, mesh_pinion};
use facegear::stiffness::{ContactModel, ContactOptions, GapGeometry, LocalCompliance};

/// The drive of the default pair.
pub fn drive() -> FaceGearDrive {
    FaceGearDrive::try_new(&GearPair::default_pair().expect("pair")).expect("drive")
}

/// Mesh options for `teeth` teeth at `density`, the rest default.
pub fn mesh_options(teeth: usize, density: MeshDensity) -> MeshOptions {
    MeshOptions {
        teeth,
        density,
        ..Default::default()
    }
}

/// The pinion and face-gear meshes with new flanks.
pub fn members(d: &FaceGearDrive, o: &MeshOptions) -> (MemberMesh, MemberMesh) {
    let pinion = mesh_pinion(d, o, &NewFlanks).expect("pinion");
    let face = mesh_face_gear(d, o, &NewFlanks).expect("face gear");
    (pinion, face)
}

/// Both members factored with ccx's C3D8I, 2 x 2 Gauss points per pinion face.
pub fn contact_model<'a>(
    d: &FaceGearDrive,
    o: &MeshOptions,
    pinion: &'a MemberMesh,
    face: &'a MemberMesh,
) -> ContactModel<'a> {
    ContactModel::new(
        d,
        pinion,
        face,
        o.side,
        &NewFlanks,
        ElementKind::C3D8ICalculix,
        2,
    )
    .expect("model")
}

/// The operating torque, gaps from the mesh, ccx's penalty slope (10 E) and cutoff.
pub fn ccx_like(d: &FaceGearDrive) -> ContactOptions {
    ContactOptions {
        torque: d.pair.pinion_torque(),
        gaps: GapGeometry::Mesh,
        local: LocalCompliance::Penalty {
            slope: 10.0 * d.pair.material.youngs_modulus_mpa,
        },
        cutoff: 0.02,
    }
}

/// [`ccx_like`] with the exact flank gaps.
pub fn exact_gaps(d: &FaceGearDrive) -> ContactOptions {
    ContactOptions {
        gaps: GapGeometry::Exact,
        ..ccx_like(d)
    }
}
