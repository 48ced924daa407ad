//! The loaded contact model of a drive over one mesh cycle: the grids and compliances
//! of every position, built once; then the loaded contact of any flank state (new, or
//! worn by a [`FlankDeviation`]) from its separations alone.

use std::f64::consts::TAU;
use std::time::Instant;

use nalgebra::{Point3, Vector2, Vector3};
use rayon::prelude::*;

use super::LtcaError;
use super::compliance::{MemberInput, PositionCompliance, assemble, member_coupling};
use super::edge::{EdgeLattice, EdgeSet};
use super::grid::{GridPoint, GridSetup, GridSpacing, PinionFaceIndex, PositionGrid};
use super::options::{BodyModel, LocalModel, LtcaOptions, PairSelection};
use super::path::PathTable;
use super::result::{LoadedCycle, LoadedPoint, LoadedPosition, PairShare};
use crate::contact::{ContactProblem, UniformGridInfluence, solve_contact_from};
use crate::fe::member_model::MemberModel;
use crate::fe::{ElementKind, IsotropicElastic};
use crate::geometry::FaceGearDrive;
use crate::geometry::ParametricSurface;
use crate::geometry::deviation::{DeviatedSurface, FlankDeviation, Member, NewFlanks};
use crate::loaded_contact::half_space_correction::MemberCoupling;
use crate::loaded_contact::{CompliancePool, ContactGeometry, project_on_surface};
use crate::mesh::MemberMesh;
use crate::mesh::MeshPosition;
use crate::mesh::assembly::mesh_angles;
use crate::tca::{MeshPlacement, TcaResult};

static NEW_FLANKS: NewFlanks = NewFlanks;

/// One position's grid and compliance.
struct PositionModel {
    grid: PositionGrid,
    compliance: PositionCompliance,
}

/// The loaded contact model.
///
/// # Example
/// Build the model once (grids, compliances) and solve one position of the new flanks:
/// with one observed pair on elastic half-spaces the moment of the contact forces is
/// the torque, and the peak pressure is Hertz's $p_0$ from the TCA's relative
/// curvatures (`contact::hertz`) within 5 %.
/// ```
/// use facegear::geometry::deviation::NewFlanks;
/// use facegear::ltca::{BodyModel, LocalModel, LtcaModel, LtcaOptions, PairSelection};
/// use facegear::mesh::{MeshOptions, mesh_face_gear, mesh_pinion};
/// use facegear::samples;
/// use facegear::tca::{TcaOptions, run_tca};
///
/// let drive = samples::face_gear_drive();
/// let tca = run_tca(&drive, &TcaOptions::default())?;
/// let mesh = MeshOptions { teeth: 3, density: "12x21x3".parse()?, ..Default::default() };
/// let pinion = mesh_pinion(&drive, &mesh, &NewFlanks)?;
/// let face_gear = mesh_face_gear(&drive, &mesh, &NewFlanks)?;
/// let options = LtcaOptions {
///     torque: drive.pair.pinion_torque(),
///     positions: 4,
///     grid: (61, 41),
///     body: BodyModel::HalfSpaceOnly,
///     local: LocalModel::HalfSpace,
///     pairs: PairSelection::ObservedOnly,
///     ..Default::default()
/// };
/// let model = LtcaModel::new(&drive, &tca, &pinion, &face_gear, &options)?;
/// let p = model.solve_position(0, &NewFlanks)?;
/// let moment: f64 = p.points.iter().map(|q| q.force * q.lever).sum();
/// assert!((moment / options.torque - 1.0).abs() < 1e-6);
/// let near = |phi1: f64| (phi1 - p.phi1).abs();
/// let at = tca
///     .positions
///     .iter()
///     .min_by(|a, b| near(a.state.solution.phi1).total_cmp(&near(b.state.solution.phi1)))
///     .unwrap();
/// assert!((p.max_pressure / at.state.hertz.p_max - 1.0).abs() < 0.05);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct LtcaModel<'a> {
    drive: &'a FaceGearDrive,
    pub options: LtcaOptions,
    geometry: ContactGeometry<'a>,
    placement: MeshPlacement,
    pub path: PathTable,
    pub spacing: GridSpacing,
    table: UniformGridInfluence,
    positions: Vec<PositionModel>,
    /// $(1-\nu^2)/E$ of each member (1/MPa).
    modulus: f64,
    lever_sign: f64,
    /// Assembly and factorization of both members, and the rest of the set-up (s).
    pub factor_seconds: f64,
    pub setup_seconds: f64,
}

/// The FE models of both members (pinion, face gear) assembled and factorized, to be
/// shared by the models of several placements of the same meshes
/// ([`LtcaModel::with_members`]: a misalignment moves the members, not their meshes).
pub struct LtcaMembers {
    pinion: MemberModel,
    face_gear: MemberModel,
    /// Their assembly and factorization (s).
    pub factor_seconds: f64,
}

impl LtcaMembers {
    /// Assembles and factorizes the FE models of the meshes `pinion` and `face_gear`.
    pub fn new(
        drive: &FaceGearDrive,
        pinion: &MemberMesh,
        face_gear: &MemberMesh,
    ) -> Result<Self, LtcaError> {
        let material = &drive.pair.material;
        let t = Instant::now();
        let mat = IsotropicElastic::new(material.youngs_modulus_mpa, material.poisson_ratio)?;
        let pinion = MemberModel::from_mesh(pinion, &mat, ElementKind::C3D8ICalculix)?;
        let face_gear = MemberModel::from_mesh(face_gear, &mat, ElementKind::C3D8ICalculix)?;
        Ok(Self {
            pinion,
            face_gear,
            factor_seconds: t.elapsed().as_secs_f64(),
        })
    }
}

impl<'a> LtcaModel<'a> {
    /// Builds the model on the meshes of the new flanks (`pinion`, `face_gear`), placed
    /// over the mesh cycle by the unloaded TCA `tca` of the new flanks.
    pub fn new(
        drive: &'a FaceGearDrive,
        tca: &TcaResult,
        pinion: &'a MemberMesh,
        face_gear: &'a MemberMesh,
        options: &LtcaOptions,
    ) -> Result<Self, LtcaError> {
        Self::with_members(drive, tca, (pinion, face_gear), None, options)
    }

    /// [`Self::new`] with the members' FE models already factorized (`members`, of
    /// the same meshes): the placements of a misalignment sweep share them.
    /// `factor_seconds` is then 0.
    /// `None` (or bodies other than [`BodyModel::FiniteElement`]): as [`Self::new`].
    pub fn with_members(
        drive: &'a FaceGearDrive,
        tca: &TcaResult,
        (pinion, face_gear): (&'a MemberMesh, &'a MemberMesh),
        members: Option<&LtcaMembers>,
        options: &LtcaOptions,
    ) -> Result<Self, LtcaError> {
        options.validate()?;
        if tca.positions.len() < 2 {
            return Err(LtcaError::ShortPath {
                positions: tca.positions.len(),
                min: 2,
            });
        }
        let start = Instant::now();
        let side = tca.options.side;
        let geometry = ContactGeometry::new(drive, pinion, face_gear, side, &NEW_FLANKS, 1)?;
        let placement = MeshPlacement::new(drive, &tca.options.misalignment);
        let path = PathTable::new(drive, &placement, tca);
        let spacing = grid_spacing(drive, tca, options)?;
        let faces = PinionFaceIndex::new(&geometry);
        let setup = GridSetup {
            geometry: &geometry,
            faces: &faces,
            placement: &placement,
            path: &path,
            spacing: &spacing,
            observed_only: options.pairs == PairSelection::ObservedOnly,
            pitch: TAU / f64::from(drive.pinion.teeth),
            margin: options.phase_margin,
        };
        let grids = position_grids(&setup, drive, tca, options.positions)?;
        let table = UniformGridInfluence::new(
            spacing.d_xi,
            spacing.d_eta,
            spacing.columns,
            table_rows(&grids),
        );
        let material = &drive.pair.material;
        let modulus = (1.0 - material.poisson_ratio.powi(2)) / material.youngs_modulus_mpa;
        let (positions, factor_seconds) = if options.body == BodyModel::FiniteElement {
            let own;
            let (members, factor_seconds) = match members {
                Some(m) => (m, 0.0),
                None => {
                    own = LtcaMembers::new(drive, pinion, face_gear)?;
                    (&own, own.factor_seconds)
                }
            };
            let positions =
                fe_position_models(grids, members, &geometry, &placement, options, modulus)?;
            (positions, factor_seconds)
        } else {
            (rigid_position_models(grids), 0.0)
        };
        let lever_sign = lever_sign(drive, &geometry, &placement, &positions[0].grid);
        Ok(Self {
            drive,
            lever_sign,
            options: *options,
            geometry,
            placement,
            path,
            spacing,
            table,
            positions,
            modulus,
            factor_seconds,
            setup_seconds: start.elapsed().as_secs_f64(),
        })
    }

    /// Grid points of position `k`.
    pub fn grid(&self, k: usize) -> &PositionGrid {
        &self.positions[k].grid
    }

    /// Number of positions.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// Whether the model has no positions (never for a built model).
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// The loaded contact over the cycle with the flanks worn by `deviation`.
    pub fn solve_cycle(&self, deviation: &dyn FlankDeviation) -> Result<LoadedCycle, LtcaError> {
        self.solve_cycle_from(deviation, None)
    }

    /// [`Self::solve_cycle`] with each position's contact solve warm-started from the
    /// forces of `previous` (a cycle of this model on nearby flanks, e.g. the last wear
    /// stage's; [`Self::solve_position_from`]).
    pub fn solve_cycle_from(
        &self,
        deviation: &dyn FlankDeviation,
        previous: Option<&LoadedCycle>,
    ) -> Result<LoadedCycle, LtcaError> {
        let t = Instant::now();
        let positions = (0..self.positions.len())
            .into_par_iter()
            .map(|k| {
                let start = previous.and_then(|c| c.positions.get(k));
                self.solve_position_from(k, deviation, start)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(LoadedCycle {
            torque: self.options.torque,
            ratio: f64::from(self.drive.pinion.teeth) / f64::from(self.drive.pair.face_gear.teeth),
            positions,
            solve_seconds: t.elapsed().as_secs_f64(),
        })
    }

    /// The loaded contact at position `k` with the flanks worn by `deviation`.
    pub fn solve_position(
        &self,
        k: usize,
        deviation: &dyn FlankDeviation,
    ) -> Result<LoadedPosition, LtcaError> {
        self.solve_position_from(k, deviation, None)
    }

    /// [`Self::solve_position`] with the contact solve warm-started from the forces of
    /// `previous` (this model's position `k` on nearby flanks), taken at the same grid
    /// points ([`crate::contact::solve_contact_from`]: the exact polish from their
    /// support, the same answer as the cold start). A `previous` of another grid is
    /// ignored.
    pub fn solve_position_from(
        &self,
        k: usize,
        deviation: &dyn FlankDeviation,
        previous: Option<&LoadedPosition>,
    ) -> Result<LoadedPosition, LtcaError> {
        let pos = &self.positions[k];
        let grid = &pos.grid;
        let previous_forces = previous
            .filter(|p| p.phi1 == grid.phi1 && p.points.iter().all(|q| q.index < grid.points.len()))
            .map(|p| {
                let mut f = vec![0.0; grid.points.len()];
                p.points.iter().for_each(|q| f[q.index] = q.force);
                f
            });
        let gaps: Vec<Option<PointGap>> = grid
            .points
            .iter()
            .map(|p| self.point_gap(grid, p, deviation))
            .collect();
        let valid: Vec<usize> = (0..gaps.len()).filter(|&i| gaps[i].is_some()).collect();
        let g = |i: usize| gaps[i].as_ref().map_or(f64::INFINITY, |x| x.gap);
        let h = |i: usize| gaps[i].as_ref().map_or(1.0, |x| x.lever);
        let theta0 = valid
            .iter()
            .map(|&i| g(i) / h(i))
            .fold(f64::INFINITY, f64::min);
        if !theta0.is_finite() {
            return Err(LtcaError::NoCandidates { position: k });
        }
        let mut cutoff = self.options.cutoff;
        for attempt in 0..5 {
            let subset: Vec<usize> = valid
                .iter()
                .copied()
                .filter(|&i| g(i) - theta0 * h(i) < cutoff)
                .collect();
            let a = assemble(
                grid,
                &pos.compliance,
                &subset,
                &self.table,
                self.options.local,
                self.options.body,
                2.0 * self.modulus,
            );
            let g0: Vec<f64> = subset.iter().map(|&i| g(i)).collect();
            let levers: Vec<f64> = subset.iter().map(|&i| h(i)).collect();
            let problem = ContactProblem {
                compliance: &a,
                gaps: &g0,
                levers: &levers,
                moment: self.options.torque,
            };
            let start: Option<Vec<f64>> = previous_forces
                .as_ref()
                .map(|f| subset.iter().map(|&i| f[i]).collect());
            let sol = solve_contact_from(&problem, &self.options.solver, start.as_deref())
                .map_err(|source| LtcaError::Solve {
                    position: k,
                    source,
                })?;
            let h_max = levers.iter().copied().fold(0.0, f64::max);
            let approach = (sol.theta - theta0) * h_max;
            if approach >= 0.9 * cutoff {
                if attempt == 4 {
                    return Err(LtcaError::CutoffTooSmall {
                        position: k,
                        approach_mm: approach,
                        cutoff_mm: cutoff,
                    });
                }
                cutoff *= 2.0;
                continue;
            }
            self.check_band(grid, &subset, &sol.forces, k)?;
            let lattice = EdgeLattice::new(
                grid,
                |i| gaps[i].is_some(),
                self.spacing.columns,
                self.spacing.half_rows,
                self.tip_is_up(),
            );
            let reach = self.spacing.interior_reach();
            let points = subset
                .iter()
                .zip(&sol.forces)
                .zip(&g0)
                .map(|((&i, &force), &gap0)| {
                    let pg = gaps[i].as_ref().expect("subset points are valid");
                    let p = &grid.points[i];
                    LoadedPoint {
                        index: i,
                        band: p.band,
                        col: p.col,
                        row: p.row,
                        force,
                        pressure: force / p.area,
                        gap0,
                        lever: pg.lever,
                        sliding_speed: pg.sliding_speed,
                        face_gear_params: pg.face_gear_params,
                        point: pg.point,
                        edges: if force > 0.0 {
                            lattice.edges_of(p)
                        } else {
                            EdgeSet::default()
                        },
                        interior: !lattice.near_edge(p, reach),
                    }
                })
                .collect();
            let mut centre_lines = vec![vec![None; self.spacing.columns]; grid.bands.len()];
            for (p, pg) in grid.points.iter().zip(&gaps) {
                if let (true, Some(pg)) = (p.row == grid.bands[p.band].column_centre[p.col], pg) {
                    centre_lines[p.band][p.col] = Some(pg.face_gear_params);
                }
            }
            let mut out = summarize(
                grid,
                points,
                theta0,
                sol.theta,
                sol.iterations,
                self.options.torque,
            );
            out.centre_lines = centre_lines;
            return Ok(out);
        }
        unreachable!("the loop returns on its last attempt")
    }

    /// Whether the pinion's radius grows with the roll angle (the rows toward its tip).
    fn tip_is_up(&self) -> bool {
        let base = &self.geometry.pinion_surfaces.base;
        let ((_, _), (t_lo, t_hi)) = base.parameter_range();
        let u = self.spacing.u_first;
        let radius = |t: f64| base.subs(u, t).map_or(f64::NAN, |p| p.x.hypot(p.y));
        (radius(t_hi) > radius(t_lo)) == (t_hi > t_lo)
    }

    fn check_band(
        &self,
        grid: &PositionGrid,
        subset: &[usize],
        forces: &[f64],
        position: usize,
    ) -> Result<(), LtcaError> {
        for (&i, &f) in subset.iter().zip(forces) {
            if f <= 0.0 {
                continue;
            }
            let p = &grid.points[i];
            if grid.bands[p.band].is_open_edge(p.col, p.row, self.spacing.half_rows) {
                return Err(LtcaError::BandTooNarrow {
                    position,
                    half_width_mm: self.spacing.d_eta * f64::from(self.spacing.half_rows),
                });
            }
        }
        Ok(())
    }

    /// Separation of grid point `p`, with the lever in the drive sense; `None` where
    /// the point faces no face-gear surface or faces it the wrong way.
    fn point_gap(
        &self,
        grid: &PositionGrid,
        p: &GridPoint,
        deviation: &dyn FlankDeviation,
    ) -> Option<PointGap> {
        let mut pg = raw_point_gap(
            self.drive,
            &self.geometry,
            &self.placement,
            grid,
            p,
            deviation,
        )?;
        pg.lever *= self.lever_sign;
        (pg.lever > 0.0).then_some(pg)
    }
}

/// The grid spacing: `options.grid` columns across the pinion's face width and rows
/// over a band of `options.band` (else 4 times the path's largest Hertz semi-axis $b$,
/// the aligned drive's where the whole path is edge contact) on each side of the
/// contact line.
fn grid_spacing(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    options: &LtcaOptions,
) -> Result<GridSpacing, LtcaError> {
    let mut b_max = tca
        .positions
        .iter()
        .map(|p| p.state.hertz.b)
        .fold(0.0f64, f64::max);
    if b_max == 0.0 {
        // The whole path is edge contact (`crate::tca::edge_contact`: a sharp edge
        // has no Hertz ellipse): the Hertz scale of the aligned drive's path, whose
        // contact the misalignment moved onto the edge.
        let aligned = crate::tca::TcaOptions {
            misalignment: Default::default(),
            ..tca.options
        };
        b_max = crate::tca::run_tca(drive, &aligned)?
            .positions
            .iter()
            .map(|p| p.state.hertz.b)
            .fold(0.0f64, f64::max);
    }
    let band = options.band.unwrap_or(4.0 * b_max);
    if !(band.is_finite() && band > 0.0) {
        return Err(LtcaError::DerivedBand { band_mm: band });
    }
    let (u0, u1) = drive.pinion_axial_range();
    let columns = options.grid.0;
    let half_rows = (options.grid.1 / 2).max(2) as i32;
    let d_xi = (u1 - u0) / columns as f64;
    Ok(GridSpacing {
        columns,
        half_rows,
        d_xi,
        d_eta: band / f64::from(half_rows),
        u_first: u0 + d_xi / 2.0,
        hertz_b: b_max,
    })
}

/// The grids of the `k_total` positions of the mesh cycle; fails at a position with no
/// grid point.
fn position_grids(
    setup: &GridSetup,
    drive: &FaceGearDrive,
    tca: &TcaResult,
    k_total: usize,
) -> Result<Vec<PositionGrid>, LtcaError> {
    let mut grids = Vec::with_capacity(k_total);
    for k in 0..k_total {
        let (phi1, phi2) = mesh_angles(drive, tca, MeshPosition { k, of: k_total })?;
        let grid = setup.position_grid(phi1, phi2);
        if grid.points.is_empty() {
            return Err(LtcaError::NoCandidates { position: k });
        }
        grids.push(grid);
    }
    Ok(grids)
}

/// The most rows any band spans (the influence table's row count).
fn table_rows(grids: &[PositionGrid]) -> usize {
    grids
        .iter()
        .flat_map(|g| g.bands.iter())
        .map(|b| {
            let lo = b.row_params.first().map_or(0, |r| r.0);
            let hi = b.row_params.last().map_or(0, |r| r.0);
            (hi - lo + 1) as usize
        })
        .max()
        .unwrap_or(1)
}

/// The positions with the compliances of both FE members (`members`) at their grid
/// points.
fn fe_position_models(
    grids: Vec<PositionGrid>,
    members: &LtcaMembers,
    geometry: &ContactGeometry,
    placement: &MeshPlacement,
    options: &LtcaOptions,
    modulus: f64,
) -> Result<Vec<PositionModel>, LtcaError> {
    let (pm, gm) = (&members.pinion, &members.face_gear);
    let (mut pp, mut gp) = (CompliancePool::default(), CompliancePool::default());
    let pf = &geometry.pinion_flanks;
    let gf = &geometry.face_gear_flanks;
    let all = grids.iter().flat_map(|g| g.points.iter());
    pp.ensure(
        pm,
        all.clone()
            .flat_map(|p| p.pinion_nodes.map(|n| (n, pf.nodes[pf.index[&n]].inward))),
    )?;
    gp.ensure(
        gm,
        all.flat_map(|p| {
            p.face_gear_nodes
                .map(|n| (n, gf.nodes[gf.index[&n]].inward))
        }),
    )?;
    let positions = grids
        .into_par_iter()
        .map(|grid| {
            let compliance =
                position_compliance(&grid, geometry, placement, &pp, &gp, options.local, modulus);
            PositionModel { grid, compliance }
        })
        .collect();
    Ok(positions)
}

/// The positions with rigid bodies (no member compliance).
fn rigid_position_models(grids: Vec<PositionGrid>) -> Vec<PositionModel> {
    grids
        .into_iter()
        .map(|grid| PositionModel {
            grid,
            compliance: PositionCompliance {
                pinion: None,
                face_gear: None,
            },
        })
        .collect()
}

/// The sense of the pinion axis that makes the levers positive (as in
/// `crate::stiffness::candidates`): the sign of their sum on the new flanks of the
/// `first` position's grid.
fn lever_sign(
    drive: &FaceGearDrive,
    geometry: &ContactGeometry,
    placement: &MeshPlacement,
    first: &PositionGrid,
) -> f64 {
    let lever_sum: f64 = first
        .points
        .iter()
        .filter_map(|p| raw_point_gap(drive, geometry, placement, first, p, &NEW_FLANKS))
        .map(|pg| pg.lever)
        .sum();
    if lever_sum < 0.0 { -1.0 } else { 1.0 }
}

/// Separation of grid point `p` from the face gear along its normal, both flanks worn
/// by `deviation`, and the lever $h = -(a_1\times(P - O_1))\cdot n$ with the mesh's
/// pinion axis (of either sense).
fn raw_point_gap(
    drive: &FaceGearDrive,
    g: &ContactGeometry<'_>,
    pl: &MeshPlacement,
    grid: &PositionGrid,
    p: &GridPoint,
    deviation: &dyn FlankDeviation,
) -> Option<PointGap> {
    let side = g.side;
    let band = &grid.bands[p.band];
    let pinion = DeviatedSurface {
        base: &g.pinion_surfaces.base,
        deviation,
        member: Member::Pinion,
        tooth: band.pinion_flank,
        side,
    };
    let p1 = g.pinion_surfaces.rotation(band.pinion_tooth) * pinion.subs(p.u, p.t).ok()?;
    let pf = pl.pinion_to_fixed(&p1, grid.phi1);
    let rot = g.face_gear_surfaces.rotation(p.face_gear_tooth);
    let q = rot.inverse() * pl.fixed_to_face_gear(&pf, grid.phi2);
    let surface = DeviatedSurface {
        base: &g.face_gear_surfaces.base,
        deviation,
        member: Member::FaceGear,
        tooth: p.face_gear_flank,
        side,
    };
    let (uv, d) = project_on_surface(&surface, &q, p.face_gear_start)?;
    let gap = (q - d.point).dot(&d.normal);
    let normal = pl.face_gear_rotation(grid.phi2).0 * (rot * d.normal);
    let o1 = pl.pinion_to_fixed(&g.pinion.axis_point, grid.phi1);
    let a1 = pl.pinion_rotation(grid.phi1) * g.pinion.axis;
    let lever = -(a1.cross(&(pf - o1))).dot(&normal);
    let w1 = drive.pair.pinion_speed();
    let w2 = w1 * f64::from(drive.pinion.teeth) / f64::from(drive.pair.face_gear.teeth);
    let v1 = Vector3::z().cross(&(pf - pl.pinion_centre)) * w1;
    let v2 = pl.face_gear_axis.cross(&(pf - pl.face_gear_centre)) * w2;
    Some(PointGap {
        gap,
        lever,
        sliding_speed: (v1 - v2).norm(),
        face_gear_params: uv,
        point: pf,
    })
}

/// Separation of one grid point.
struct PointGap {
    gap: f64,
    lever: f64,
    sliding_speed: f64,
    face_gear_params: Vector2<f64>,
    point: Point3<f64>,
}

fn position_compliance(
    grid: &PositionGrid,
    geometry: &ContactGeometry<'_>,
    placement: &MeshPlacement,
    pinion_pool: &CompliancePool,
    face_gear_pool: &CompliancePool,
    local: LocalModel,
    modulus: f64,
) -> PositionCompliance {
    let (phi1, phi2) = (grid.phi1, grid.phi2);
    let identity = |x: &Point3<f64>| *x;
    let to_s1 = move |x: &Point3<f64>| {
        placement.fixed_to_pinion(&placement.face_gear_to_fixed(x, phi2), phi1)
    };
    let pinion: MemberCoupling = member_coupling(
        grid,
        &MemberInput {
            flanks: &geometry.pinion_flanks,
            pool: pinion_pool,
            coords: &geometry.pinion.nodes,
            to_s1: &identity,
            pick: |p| (p.pinion_nodes, p.pinion_weights),
            modulus,
        },
        local,
    );
    let face_gear = member_coupling(
        grid,
        &MemberInput {
            flanks: &geometry.face_gear_flanks,
            pool: face_gear_pool,
            coords: &geometry.face_gear.nodes,
            to_s1: &to_s1,
            pick: |p| (p.face_gear_nodes, p.face_gear_weights),
            modulus,
        },
        local,
    );
    PositionCompliance {
        pinion: Some(pinion),
        face_gear: Some(face_gear),
    }
}

fn summarize(
    grid: &PositionGrid,
    points: Vec<LoadedPoint>,
    theta0: f64,
    theta: f64,
    iterations: usize,
    torque: f64,
) -> LoadedPosition {
    let mut pairs: Vec<PairShare> = grid
        .bands
        .iter()
        .map(|b| PairShare {
            pinion_tooth: b.pinion_tooth,
            phase: b.phase,
            force: 0.0,
            contact_area: 0.0,
            max_pressure: 0.0,
            interior_max_pressure: 0.0,
            edges: EdgeSet::default(),
            edge_force: 0.0,
        })
        .collect();
    for p in &points {
        let s = &mut pairs[p.band];
        s.force += p.force;
        if p.force > 0.0 {
            s.contact_area += grid.points[p.index].area;
            s.max_pressure = s.max_pressure.max(p.pressure);
            if p.interior {
                s.interior_max_pressure = s.interior_max_pressure.max(p.pressure);
            }
            if !p.edges.is_empty() {
                s.edges = s.edges.union(p.edges);
                s.edge_force += p.force;
            }
        }
    }
    let total_force: f64 = pairs.iter().map(|p| p.force).sum();
    LoadedPosition {
        phi1: grid.phi1,
        phi2: grid.phi2,
        theta0,
        theta,
        total_force,
        lever: torque / total_force,
        max_pressure: pairs.iter().map(|p| p.max_pressure).fold(0.0, f64::max),
        interior_max_pressure: pairs
            .iter()
            .map(|p| p.interior_max_pressure)
            .fold(0.0, f64::max),
        edges: pairs
            .iter()
            .fold(EdgeSet::default(), |e, p| e.union(p.edges)),
        edge_force: pairs.iter().map(|p| p.edge_force).sum(),
        contact_area: pairs.iter().map(|p| p.contact_area).sum(),
        pairs,
        points,
        centre_lines: Vec::new(),
        iterations,
    }
}
