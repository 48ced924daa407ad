//! The same loaded position solved by CalculiX from the deck, for comparison.
//!
//! The deck ([`crate::io::inp`]) holds both meshes at the position, the hubs as rigid
//! bodies (face gear held, pinion free about its axis), penalty surface-to-surface
//! contact with the linear pressure-overclosure slope $K$ and the pinion torque in its
//! second step. The pinion rotation node's rotation about its axis (the `.dat`'s last
//! `*NODE PRINT` of `ROTNODES`) is the loaded rotation $\theta$ of the native solve,
//! measured from the same assembled position. For the same model the native solve
//! must use [`crate::fe::ElementKind::C3D8ICalculix`], the faceted gaps
//! ([`super::GapGeometry::Mesh`]) and [`super::LocalCompliance::Penalty`] with the same
//! $K$.
//!
//! The native solve of the comparison also samples the contact as ccx does: seven
//! points per triangle of each pinion face's overlap with the face-gear faces
//! (`face_intersections` of [`crate::loaded_contact`], [`super::ContactSampling::FaceIntersections`]).
//!
//! **Where the two differed, and agree now** (3 teeth, position 0 of 20,
//! `tests/stiffness_calculix_study.rs`, committed in
//! `tests/reference/stiffness_calculix.json`). With 2 x 2 Gauss points per pinion face,
//! and ccx's k_m taken with the Gauss points' first-contact rotation $\theta_0$, the
//! native k_m read 3.1 % below ccx's at 8x14x2, 6.4 % at 9x13x2, 4.3 % at 12x21x3: not
//! monotone in the mesh. Not the source: ccx without `NLGEOM` moves its k_m by 0.04 %;
//! the linear law's tension at large clearance (0.1 MPa, lowered to 1e-6 MPa) leaves
//! ccx's rotation unchanged to seven digits; the elements are the same to 1e-5
//! (`tests/fe_member.rs`). The source was the sampling of the faceted gaps. On facets a
//! few times the size of the contact patch, the four Gauss points of a face find first
//! contact at 2.8 times the rotation ccx's points do (1.10e-4 against 3.96e-5 rad at
//! 8x14x2), k_m divides by $\theta - \theta_0$, and the loaded rotation itself differs
//! by 2 to 5 %. With ccx's points the loaded rotations agree to 0.03 % at 8x14x2 and
//! 0.02 % at 9x13x2, and to 0.07 % or better at every density up to 21x33x3; k_m
//! likewise. Without `NLGEOM` in the deck (the native solve is linear) the k_m agree
//! to 2e-5 at 8x14x2 and 1e-4 at 9x13x2. Measured with each solver's own first contact, the Gauss sampling is 16 %
//! above ccx at 8x14x2 and 0.6 % at 16x28x3: it converges with the mesh, and the curve
//! itself uses the exact flank gaps. The hub constraints (ccx's rigid bodies, the
//! native clamp with the rigid rotation in the gaps) and the load (the torque on ccx's
//! rotation node, the moment balance natively) are equivalent for rigid hubs.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use super::StiffnessError;
use crate::geometry::FaceGearDrive;
use crate::io::ccx_dat::last_node_block;
use crate::io::inp::{DeckOptions, ElementType, write_deck};
use crate::mesh::{Assembly, MemberMesh, MeshPosition};
use crate::tca::TcaResult;

/// CalculiX's loaded rotation at one position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalculixResult {
    /// Pinion rotation about its axis in the driving sense (rad).
    pub theta: f64,
    /// Wall time of the ccx run (s).
    pub seconds: f64,
    pub nodes: usize,
    pub elements: usize,
}

/// Default wall-time limit of a ccx run (s).
pub const DEFAULT_CCX_TIMEOUT_S: f64 = 1800.0;

/// Writes the deck of `position` into `dir` (as `gears.inp`) and runs `ccx` on it
/// (`threads` OpenMP threads) with the [`DEFAULT_CCX_TIMEOUT_S`] time limit.
#[allow(clippy::too_many_arguments)]
pub fn run_calculix(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    pinion: &MemberMesh,
    face_gear: &MemberMesh,
    position: MeshPosition,
    options: &DeckOptions,
    dir: &Path,
    threads: usize,
) -> Result<CalculixResult, StiffnessError> {
    run_calculix_with_timeout(
        drive,
        tca,
        pinion,
        face_gear,
        position,
        options,
        dir,
        threads,
        Duration::from_secs_f64(DEFAULT_CCX_TIMEOUT_S),
    )
}

/// What went wrong in a ccx run that did not finish, from its output: the cause and
/// what to try.
pub fn explain_ccx_failure(stdout: &str) -> String {
    let lower = stdout.to_ascii_lowercase();
    if lower.contains("number of contact spring elements=0")
        || lower.contains("number of contact spring elements= 0")
    {
        "ccx found no contact (\"Number of contact spring elements=0\"): the two \
         surfaces of the deck do not come within the contact search distance at this \
         position; check the misalignment flags and the mesh position, or use a finer \
         `mesh.density`"
            .into()
    } else if lower.contains("nonpositive jacobian") || lower.contains("negative jacobian") {
        "ccx found distorted elements (nonpositive Jacobian): the mesh is too coarse or \
         too distorted for this geometry; try a finer or more even `mesh.density`"
            .into()
    } else if lower.contains("too many cutbacks")
        || lower.contains("increment size smaller than minimum")
        || lower.contains("divergence")
    {
        "the contact iterations of ccx diverged (too many cutbacks / increment below the \
         minimum): the contact is unstable at this load; check the torque and the \
         penalty stiffness"
            .into()
    } else if lower.contains("not enough memory") || lower.contains("allocation") {
        "ccx ran out of memory: use a coarser `mesh.density` or fewer `mesh.teeth`".into()
    } else if lower.contains("*error") {
        let line = stdout
            .lines()
            .find(|l| l.to_ascii_lowercase().contains("*error"))
            .unwrap_or("")
            .trim();
        format!("ccx reported an error: {line}")
    } else {
        "ccx stopped without \"Job finished\" and without a known error message".into()
    }
}

/// [`run_calculix`] with a wall-time limit: ccx is killed when it runs longer than
/// `timeout`. Its output goes to `dir/ccx.log`; the error explains a failure
/// ([`explain_ccx_failure`]).
#[allow(clippy::too_many_arguments)]
pub fn run_calculix_with_timeout(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    pinion: &MemberMesh,
    face_gear: &MemberMesh,
    position: MeshPosition,
    options: &DeckOptions,
    dir: &Path,
    threads: usize,
    timeout: Duration,
) -> Result<CalculixResult, StiffnessError> {
    if options.element != ElementType::C3D8I {
        return Err(StiffnessError::DeckElement {
            element: options.element,
            solved: ElementType::C3D8I,
        });
    }
    let a = Assembly::new(drive, tca, position, pinion.clone(), face_gear.clone())?;
    let (_, model) = write_deck(&dir.join("gears.inp"), &a, options)?;
    let t = Instant::now();
    let log_path = dir.join("ccx.log");
    let log = std::fs::File::create(&log_path).map_err(|e| {
        StiffnessError::Calculix(format!("cannot create {}: {e}", log_path.display()))
    })?;
    let err_log = log.try_clone().map_err(|e| {
        StiffnessError::Calculix(format!("cannot create {}: {e}", log_path.display()))
    })?;
    let child = Command::new("ccx")
        .arg("gears")
        .current_dir(dir)
        .env("OMP_NUM_THREADS", threads.to_string())
        .stdin(Stdio::null())
        .stdout(log)
        .stderr(err_log)
        .spawn()
        .map_err(|e| {
            StiffnessError::Calculix(if e.kind() == std::io::ErrorKind::NotFound {
                "cannot run `ccx`: not found on PATH (install CalculiX, or leave out \
                 `compare_ccx`)"
                    .to_string()
            } else {
                format!("cannot run `ccx`: {e}")
            })
        })?;
    crate::io::staging::set_child(child);
    let status = loop {
        match crate::io::staging::with_child(|c| c.try_wait()) {
            None => {
                return Err(StiffnessError::Calculix("ccx was interrupted".into()));
            }
            Some(Err(e)) => {
                if let Some(mut c) = crate::io::staging::take_child() {
                    let _ = c.kill();
                    let _ = c.wait();
                }
                return Err(StiffnessError::Calculix(format!(
                    "cannot wait for ccx: {e}"
                )));
            }
            Some(Ok(Some(status))) => {
                let _ = crate::io::staging::take_child();
                break status;
            }
            Some(Ok(None)) => {
                if t.elapsed() > timeout {
                    if let Some(mut c) = crate::io::staging::take_child() {
                        let _ = c.kill();
                        let _ = c.wait();
                    }
                    return Err(StiffnessError::Calculix(format!(
                        "ccx did not finish within {:.0} s (`ccx_timeout_s`) and was stopped; \
                         a coarser `mesh.density` or fewer `mesh.teeth` shorten the run, or \
                         raise `ccx_timeout_s`",
                        timeout.as_secs_f64()
                    )));
                }
                std::thread::sleep(Duration::from_millis(50));
            }
        }
    };
    let seconds = t.elapsed().as_secs_f64();
    let stdout = std::fs::read_to_string(&log_path).unwrap_or_default();
    if !stdout.contains("Job finished") {
        let tail_start = stdout.len().saturating_sub(1000);
        let tail_start = (tail_start..stdout.len())
            .find(|&i| stdout.is_char_boundary(i))
            .unwrap_or(stdout.len());
        let tail = &stdout[tail_start..];
        return Err(StiffnessError::Calculix(format!(
            "{} (ccx exit status {status}); the last lines of its output:\n{tail}",
            explain_ccx_failure(&stdout)
        )));
    }
    let dat = std::fs::read_to_string(dir.join("gears.dat"))
        .map_err(|e| StiffnessError::Calculix(format!("cannot read gears.dat: {e}")))?;
    // Rotation nodes: pinion n + 2, face gear n + 4 (1-based, after the mesh nodes).
    let p_rot = model.nodes.len() + 2;
    let u = last_node_block(&dat, "displacements", "ROTNODES");
    let r = u
        .iter()
        .find(|(id, _)| *id == p_rot)
        .map(|x| x.1)
        .ok_or_else(|| {
            StiffnessError::Calculix(format!(
                "no displacement of the pinion rotation node {p_rot}"
            ))
        })?;
    let sign = if a.side == crate::geometry::curve::Side::MinusX {
        1.0
    } else {
        -1.0
    };
    Ok(CalculixResult {
        theta: sign * r[2],
        seconds,
        nodes: model.nodes.len(),
        elements: model.elements(),
    })
}
