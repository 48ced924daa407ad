//! The loaded contact of a mesh position by influence coefficients.
//!
//! Each member is assembled and factored once, clamped at its hub, in its own frame
//! ([`MemberModel`]); small strain makes its compliance at flank points independent of
//! the mesh position. A curve first gathers the candidates of all its positions and
//! condenses each member onto their flank nodes, one member after the other
//! ([`ContactModel::condense_for`]); with [`FactorRetention::Release`] a member's factor
//! is dropped before the next member is assembled, so the peak memory is one member's
//! factor and assembly beside the compliance matrices, not both factors (measured on
//! the seed model in [`crate::fe::memory`]). At a position the candidate points ([`crate::loaded_contact::ContactPoint`]) carry
//! the normal forces $F_i$: on the pinion spread over the four nodes $a$ of its face
//! with the bilinear weights $v_{ia}$ (into the pinion), on the face gear over the four
//! nodes $a$ of the opposing face with weights $w_{ia}$ (into the face gear). The gap
//! change they cause is $\sum_j A_{ij}F_j$ with
//! $$A_{ij} = \sum_{a,b} v_{ia}\,v_{jb}\,C^{(1)}_{ab} +
//! \sum_{a,b} w_{ia}\,w_{jb}\,C^{(2)}_{ab} + \delta_{ij}\,c_i,$$
//! $C^{(1)}$ the pinion's compliance at its flank nodes along their inward normals,
//! $C^{(2)}$ the face gear's at its flank nodes along theirs (by default the
//! condensation [`crate::fe::condensation`], $C = W^\top W$ with $W = L^{-1}PB$ over the
//! elimination-tree reach; [`ComplianceMethod::Substitution`] keeps the full
//! substitutions of [`compliance_block`] as the reference;
//! each node's own normal stands for the contact normal, so that a node's column serves
//! every position: the body's tangential displacement times the normals' turn over a
//! face is neglected, which moved the forces by up to 0.6 % of the total and the moment
//! by 0.1 % on a coarse 8x14x2 mesh against the exact-normal coupled model of
//! [`super::penalty`]), and $c_i$ the local
//! contact compliance: [`LocalCompliance::Penalty`], $c_i = 1/(K A_i)$ with $A_i$ the
//! flank area the point integrates, is the linear pressure-overclosure law
//! $p = K\,\delta$ of the deck's `*SURFACE BEHAVIOR` (so the native solve and
//! CalculiX's solve the same model). The compliance columns are computed once per
//! flank node and kept across positions (rows and columns grow together by
//! reciprocity). [`crate::contact::solve_contact`] (its active set) then gives the forces and the
//! pinion's rotation $\theta$ under the torque $T$.
//!
//! Units: mm, N, rad (compliances mm/N).

use std::collections::HashMap;
use std::f64::consts::TAU;
use std::time::Instant;

use nalgebra::{DMatrix, Vector3};

use super::StiffnessError;
use crate::contact::{
    ActiveSetOptions, ContactProblem, ContactSolution, ContactSolver, solve_contact,
};
use crate::fe::member_model::MemberModel;
use crate::fe::memory::PhasePeaks;
use crate::fe::sectors::{SectorCondenser, SectorLayout};
use crate::fe::{ElementKind, FeError, IsotropicElastic};
use crate::geometry::FaceGearDrive;
use crate::geometry::curve::Side;
use crate::geometry::deviation::FlankDeviation;
use crate::loaded_contact::{
    ComplianceMethod, CompliancePool, ContactGeometry, ContactPoint, GapGeometry,
    check_contact_points,
};
use crate::mesh::MemberMesh;
use crate::tca::MeshPlacement;

/// Local contact compliance added on the diagonal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LocalCompliance {
    /// The bodies' FE compliance alone.
    None,
    /// A linear pressure-overclosure law of slope `slope` (MPa/mm).
    Penalty { slope: f64 },
}

/// Settings of the loaded contact solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactOptions {
    /// Pinion torque (N mm).
    pub torque: f64,
    pub gaps: GapGeometry,
    pub local: LocalCompliance,
    /// Candidate cut-off on $g - \theta_0 h$ (mm); doubled (up to 4 times) when the loaded
    /// approach reaches it.
    pub cutoff: f64,
}

impl ContactOptions {
    /// Checks the torque, the cut-off and the penalty slope.
    pub fn check(&self) -> Result<(), StiffnessError> {
        let slope = match self.local {
            LocalCompliance::Penalty { slope } => slope,
            LocalCompliance::None => 1.0,
        };
        for (field, v) in [
            ("torque", self.torque),
            ("cutoff", self.cutoff),
            ("penalty slope", slope),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(StiffnessError::NotPositive { field, value: v });
            }
        }
        Ok(())
    }
}

/// The load carried by one tooth pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairLoad {
    pub pinion_flank: i32,
    pub face_gear_tooth: i32,
    /// Normal force (N).
    pub force: f64,
    pub active_points: usize,
}

/// The loaded contact at one mesh position.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedPosition {
    pub phi1: f64,
    pub phi2: f64,
    /// Rigid pinion rotation to first contact and under the torque (rad).
    pub theta0: f64,
    pub theta: f64,
    pub points: Vec<ContactPoint>,
    pub solution: ContactSolution,
    /// $\sum F_i$ (N).
    pub total_force: f64,
    /// Force-weighted lever $\bar h = T / \sum F_i$ (mm).
    pub lever: f64,
    /// Tooth pairs carrying load, sorted by pinion flank.
    pub pairs: Vec<PairLoad>,
    /// Largest contact pressure $F_i / A_i$ (MPa).
    pub max_pressure: f64,
    /// The candidate cut-off used (mm).
    pub cutoff: f64,
}

impl LoadedPosition {
    /// Mesh stiffness along the line of action (N/mm):
    /// $k_m = F_n/\delta_n$ with $F_n = T/\bar h$ and $\delta_n = \bar h(\theta - \theta_0)$.
    pub fn mesh_stiffness(&self, torque: f64) -> f64 {
        torque / (self.lever * self.lever * (self.theta - self.theta0))
    }
}

/// Whether a member keeps its Cholesky factor once its flank compliance is condensed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FactorRetention {
    /// Both factors stay for later solves on the bodies (the stresses, the coupled
    /// penalty model of [`super::penalty`], new candidate nodes at no refactorization).
    #[default]
    Keep,
    /// A member's factor and assembled stiffness are dropped as soon as its flank
    /// compliance is condensed ([`ContactModel::condense_for`]): one member's factor is
    /// in memory at a time. A later position that reaches a node outside the condensed
    /// set (a doubled cut-off) re-assembles and re-factors that member and condenses it
    /// again over all its nodes ([`ContactModel::factorizations`] counts them).
    Release,
}

/// Which member of the pair.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Member {
    Pinion,
    FaceGear,
}

/// One member: its mesh, its FE model while held, its flank compliance.
struct Body<'a> {
    mesh: &'a MemberMesh,
    model: Option<MemberModel>,
    /// Its teeth as sectors (tooth n turned by n pitches) and their condensation while
    /// held ([`ComplianceMethod::Sectors`]).
    layout: SectorLayout,
    sectors: Option<SectorCondenser>,
    pool: CompliancePool,
    equations: usize,
    nnz_l: usize,
    factorizations: usize,
}

impl<'a> Body<'a> {
    fn new(mesh: &'a MemberMesh, teeth: u32) -> Self {
        Self {
            mesh,
            model: None,
            layout: SectorLayout::from_teeth(&mesh.element_tooth, TAU / f64::from(teeth)),
            sectors: None,
            pool: CompliancePool::with_method(ComplianceMethod::Sectors),
            equations: 0,
            nnz_l: 0,
            factorizations: 0,
        }
    }
}

/// The material, element and bookkeeping every member's factorization shares.
struct FactorContext {
    material: IsotropicElastic,
    element: ElementKind,
    retention: FactorRetention,
    factor_seconds: f64,
    solve_seconds: f64,
    memory: PhasePeaks,
}

impl FactorContext {
    /// Assembles and factors the member (a factor phase).
    fn factor(&mut self, body: &mut Body<'_>) -> Result<MemberModel, StiffnessError> {
        let t = Instant::now();
        let model = PhasePeaks::measure(&mut self.memory.factor_mb, || {
            MemberModel::from_mesh(body.mesh, &self.material, self.element)
        })?;
        self.factor_seconds += t.elapsed().as_secs_f64();
        body.equations = model.equations();
        body.nnz_l = model.cholesky.nnz_l();
        body.factorizations += 1;
        Ok(model)
    }

    /// The member's model, assembled and factored if it is not held (then held).
    fn factored<'b>(&mut self, body: &'b mut Body<'_>) -> Result<&'b MemberModel, StiffnessError> {
        let model = match body.model.take() {
            Some(model) => model,
            None => self.factor(body)?,
        };
        Ok(body.model.insert(model))
    }

    /// Assembles and factors the member's reference sector and its interface matrix
    /// (a factor phase); `None` when its teeth are not identical sectors.
    fn factor_sectors(
        &mut self,
        body: &mut Body<'_>,
    ) -> Result<Option<SectorCondenser>, StiffnessError> {
        let t = Instant::now();
        let m = body.mesh;
        let built = PhasePeaks::measure(&mut self.memory.factor_mb, || {
            SectorCondenser::new(
                &m.nodes,
                &m.elements,
                &m.hub_nodes,
                &body.layout,
                &self.material,
                self.element,
            )
        });
        self.factor_seconds += t.elapsed().as_secs_f64();
        match built {
            Ok(c) => {
                body.equations = c.member_equations();
                body.nnz_l = c.nnz_l();
                body.factorizations += 1;
                Ok(Some(c))
            }
            Err(FeError::SectorMismatch { .. }) => Ok(None),
            Err(e) => Err(e.into()),
        }
    }

    /// Adds the compliance of the `wanted` flank nodes to the member's pool; with
    /// [`FactorRetention::Release`] the factor is dropped afterwards.
    fn ensure(
        &mut self,
        body: &mut Body<'_>,
        wanted: Vec<(usize, Vector3<f64>)>,
    ) -> Result<(), StiffnessError> {
        if wanted.iter().all(|(n, _)| body.pool.slot(*n).is_some()) {
            return Ok(());
        }
        let mut wanted = wanted;
        let sectors = body.pool.method() == ComplianceMethod::Sectors;
        let held = if sectors {
            body.sectors.is_some()
        } else {
            body.model.is_some()
        };
        if !held && !body.pool.is_empty() {
            // Released: the pool is rebuilt over its nodes and the new ones.
            let held = body.pool.held();
            body.pool = CompliancePool::with_method(body.pool.method());
            wanted = held.into_iter().chain(wanted).collect();
        }
        if sectors {
            let sectors = match body.sectors.take() {
                Some(c) => Some(c),
                None => self.factor_sectors(body)?,
            };
            match sectors {
                Some(mut sectors) => {
                    let t = Instant::now();
                    let pool = &mut body.pool;
                    let added = PhasePeaks::measure(&mut self.memory.condensation_mb, || {
                        pool.ensure_sectors(&mut sectors, wanted)
                    });
                    self.solve_seconds += t.elapsed().as_secs_f64();
                    if self.retention == FactorRetention::Keep {
                        body.sectors = Some(sectors);
                    }
                    return Ok(added?);
                }
                // Not identical sectors: the monolithic condensation.
                None => body.pool = CompliancePool::with_method(ComplianceMethod::Condensation),
            }
        }
        let model = match body.model.take() {
            Some(model) => model,
            None => self.factor(body)?,
        };
        let t = Instant::now();
        let pool = &mut body.pool;
        let added = PhasePeaks::measure(&mut self.memory.condensation_mb, || {
            pool.ensure(&model, wanted)
        });
        self.solve_seconds += t.elapsed().as_secs_f64();
        match self.retention {
            FactorRetention::Keep => body.model = Some(model),
            FactorRetention::Release => body.pool.release_condenser(),
        }
        Ok(added?)
    }
}

/// The candidates of a position computed by [`ContactModel::condense_for`], kept for
/// its solve.
struct PlannedCandidates {
    phi: (f64, f64),
    gaps: GapGeometry,
    cutoff: f64,
    points: Vec<ContactPoint>,
    theta0: f64,
}

/// Both members as FE models (factored when first needed) with their flank geometry.
pub struct ContactModel<'a> {
    pub geometry: ContactGeometry<'a>,
    pinion: Body<'a>,
    face_gear: Body<'a>,
    context: FactorContext,
    planned: HashMap<usize, PlannedCandidates>,
    /// Time spent in the contact solves (influence matrices and active sets, s).
    pub contact_seconds: f64,
}

impl<'a> ContactModel<'a> {
    /// The contact model of both meshes (built with `deviation`) with `element`; the
    /// members are assembled and factored when their compliance is first needed.
    pub fn new(
        drive: &FaceGearDrive,
        pinion: &'a MemberMesh,
        face_gear: &'a MemberMesh,
        side: Side,
        deviation: &'a dyn FlankDeviation,
        element: ElementKind,
        points_per_edge: usize,
    ) -> Result<Self, StiffnessError> {
        let geometry =
            ContactGeometry::new(drive, pinion, face_gear, side, deviation, points_per_edge)?;
        let material = IsotropicElastic::new(
            drive.pair.material.youngs_modulus_mpa,
            drive.pair.material.poisson_ratio,
        )?;
        Ok(Self {
            geometry,
            pinion: Body::new(pinion, drive.pinion.teeth),
            face_gear: Body::new(face_gear, drive.pair.face_gear.teeth),
            context: FactorContext {
                material,
                element,
                retention: FactorRetention::default(),
                factor_seconds: 0.0,
                solve_seconds: 0.0,
                memory: PhasePeaks::default(),
            },
            planned: HashMap::new(),
            contact_seconds: 0.0,
        })
    }

    /// Chooses how the flank compliance is computed (before the first position; the
    /// columns already computed are dropped).
    pub fn set_compliance_method(&mut self, method: ComplianceMethod) {
        for body in [&mut self.pinion, &mut self.face_gear] {
            body.pool = CompliancePool::with_method(method);
            body.sectors = None;
        }
    }

    /// Chooses whether the factors are kept after the condensation.
    pub fn set_factor_retention(&mut self, retention: FactorRetention) {
        self.context.retention = retention;
    }

    /// Whether the factors are kept after the condensation.
    pub fn retention(&self) -> FactorRetention {
        self.context.retention
    }

    /// A member's FE model, assembled and factored again if it was released.
    pub fn member_model(&mut self, member: Member) -> Result<&MemberModel, StiffnessError> {
        let body = match member {
            Member::Pinion => &mut self.pinion,
            Member::FaceGear => &mut self.face_gear,
        };
        self.context.factored(body)
    }

    /// Drops a member's FE model and factor, or its sectors' (the stresses of one
    /// member after the other); [`Self::member_model`] factors it again. Its condensed flank compliance
    /// stays.
    pub fn release_model(&mut self, member: Member) {
        let body = match member {
            Member::Pinion => &mut self.pinion,
            Member::FaceGear => &mut self.face_gear,
        };
        body.model = None;
        body.sectors = None;
        body.pool.release_condenser();
    }

    /// Builds a member's sector factor and interface matrix again if they were
    /// released (a factor phase, one tooth's factor instead of the member's), for
    /// [`Self::held_sectors`]. `false` when the member is not solved by sectors (its
    /// teeth are not copies of one sector, or another compliance method was chosen).
    pub fn prepare_sectors(&mut self, member: Member) -> Result<bool, StiffnessError> {
        let body = match member {
            Member::Pinion => &mut self.pinion,
            Member::FaceGear => &mut self.face_gear,
        };
        if body.pool.method() != ComplianceMethod::Sectors {
            return Ok(false);
        }
        if body.sectors.is_none() {
            body.sectors = self.context.factor_sectors(body)?;
        }
        Ok(body.sectors.is_some())
    }

    /// A member's sector factor and interface matrix if they are held
    /// ([`crate::fe::sectors::SectorCondenser::solve_loads`] solves the whole member on
    /// them).
    pub fn held_sectors(&self, member: Member) -> Option<&SectorCondenser> {
        match member {
            Member::Pinion => self.pinion.sectors.as_ref(),
            Member::FaceGear => self.face_gear.sectors.as_ref(),
        }
    }

    /// The material and element both members are assembled with.
    pub fn material_and_element(&self) -> (&IsotropicElastic, ElementKind) {
        (&self.context.material, self.context.element)
    }

    /// A member's FE model if it is held (always with [`FactorRetention::Keep`] once
    /// factored).
    pub fn held_model(&self, member: Member) -> Option<&MemberModel> {
        match member {
            Member::Pinion => self.pinion.model.as_ref(),
            Member::FaceGear => self.face_gear.model.as_ref(),
        }
    }

    /// Both FE models (pinion, face gear), factored if needed (then held).
    pub fn models(&mut self) -> Result<(&MemberModel, &MemberModel), StiffnessError> {
        let pinion = self.context.factored(&mut self.pinion)?;
        let face_gear = self.context.factored(&mut self.face_gear)?;
        Ok((pinion, face_gear))
    }

    /// Assembly and factorization time of the members so far (s).
    pub fn factor_seconds(&self) -> f64 {
        self.context.factor_seconds
    }

    /// Time spent in the condensation onto the flank nodes (compliance columns, s).
    pub fn solve_seconds(&self) -> f64 {
        self.context.solve_seconds
    }

    /// Peak resident memory of the factorization, condensation and contact phases.
    pub fn memory(&self) -> PhasePeaks {
        self.context.memory
    }

    /// Factorizations done (pinion, face gear): 1 each unless a released member was
    /// needed again.
    pub fn factorizations(&self) -> (usize, usize) {
        (self.pinion.factorizations, self.face_gear.factorizations)
    }

    /// Free equations of both members (once factored).
    pub fn equations(&self) -> usize {
        self.pinion.equations + self.face_gear.equations
    }

    /// Flank nodes whose compliance is held (pinion, face gear).
    pub fn compliance_nodes(&self) -> (usize, usize) {
        (self.pinion.pool.len(), self.face_gear.pool.len())
    }

    /// Values held by the condensation of both members ($W$ blocks and the two
    /// compliance matrices; 8 bytes each).
    pub fn condensed_values(&self) -> usize {
        [&self.pinion.pool, &self.face_gear.pool]
            .iter()
            .map(|p| p.stored_values())
            .sum()
    }

    /// Stored entries of both Cholesky factors (once factored).
    pub fn nnz_l(&self) -> usize {
        self.pinion.nnz_l + self.face_gear.nnz_l
    }

    /// Condenses both members onto the flank nodes that the candidates of the positions
    /// `angles` (pinion, face gear, rad) reach at the cut-off of `options`, one member
    /// after the other (with [`FactorRetention::Release`] one factor in memory at a
    /// time); the candidates are kept for the positions' solves.
    pub fn condense_for(
        &mut self,
        placement: &MeshPlacement,
        angles: &[(f64, f64)],
        options: &ContactOptions,
    ) -> Result<(), StiffnessError> {
        options.check()?;
        let (mut pinion_nodes, mut face_gear_nodes) = (Vec::new(), Vec::new());
        for (k, &(phi1, phi2)) in angles.iter().enumerate() {
            let (points, theta0) =
                self.geometry
                    .candidates(placement, phi1, phi2, options.gaps, options.cutoff, k)?;
            pinion_nodes.extend(self.flank_nodes(&points, Member::Pinion));
            face_gear_nodes.extend(self.flank_nodes(&points, Member::FaceGear));
            let plan = PlannedCandidates {
                phi: (phi1, phi2),
                gaps: options.gaps,
                cutoff: options.cutoff,
                points,
                theta0,
            };
            self.planned.insert(k, plan);
        }
        self.context.ensure(&mut self.pinion, pinion_nodes)?;
        self.context.ensure(&mut self.face_gear, face_gear_nodes)
    }

    /// The nodes (with their inward normals) of `member` under `points`.
    fn flank_nodes(&self, points: &[ContactPoint], member: Member) -> Vec<(usize, Vector3<f64>)> {
        let flanks = match member {
            Member::Pinion => &self.geometry.pinion_flanks,
            Member::FaceGear => &self.geometry.face_gear_flanks,
        };
        points
            .iter()
            .flat_map(|p| match member {
                Member::Pinion => p.pinion_nodes,
                Member::FaceGear => p.face_gear_nodes,
            })
            .map(|n| (n, flanks.nodes[flanks.index[&n]].inward))
            .collect()
    }

    /// The candidates of a position: the planned ones when they match.
    fn candidates(
        &mut self,
        placement: &MeshPlacement,
        (phi1, phi2): (f64, f64),
        gaps: GapGeometry,
        cutoff: f64,
        position: usize,
    ) -> Result<(Vec<ContactPoint>, f64), StiffnessError> {
        if let Some(plan) = self.planned.remove(&position)
            && plan.phi == (phi1, phi2)
            && plan.gaps == gaps
            && plan.cutoff == cutoff
        {
            return Ok((plan.points, plan.theta0));
        }
        Ok(self
            .geometry
            .candidates(placement, phi1, phi2, gaps, cutoff, position)?)
    }

    /// The loaded contact with the pinion at `phi1` and the face gear at `phi2`
    /// (`position` names it in errors).
    pub fn solve_position(
        &mut self,
        placement: &MeshPlacement,
        phi1: f64,
        phi2: f64,
        options: &ContactOptions,
        position: usize,
    ) -> Result<LoadedPosition, StiffnessError> {
        options.check()?;
        let mut cutoff = options.cutoff;
        for attempt in 0..5 {
            let (points, theta0) =
                self.candidates(placement, (phi1, phi2), options.gaps, cutoff, position)?;
            check_contact_points(position, points.len())?;
            let solution = self.solve_points(&points, options)?;
            let h_max = points.iter().map(|p| p.lever).fold(0.0, f64::max);
            let approach = (solution.theta - theta0) * h_max;
            if approach >= 0.9 * cutoff {
                if attempt == 4 {
                    return Err(StiffnessError::CutoffTooSmall {
                        position,
                        approach_mm: approach,
                        cutoff_mm: cutoff,
                    });
                }
                cutoff *= 2.0;
                continue;
            }
            return Ok(summarize(
                phi1, phi2, theta0, points, solution, options, cutoff,
            ));
        }
        unreachable!("the loop returns on its last attempt")
    }

    fn solve_points(
        &mut self,
        points: &[ContactPoint],
        options: &ContactOptions,
    ) -> Result<ContactSolution, StiffnessError> {
        let pinion_nodes = self.flank_nodes(points, Member::Pinion);
        let face_gear_nodes = self.flank_nodes(points, Member::FaceGear);
        self.context.ensure(&mut self.pinion, pinion_nodes)?;
        self.context.ensure(&mut self.face_gear, face_gear_nodes)?;
        let t = Instant::now();
        let mut slot = self.context.memory.contact_mb;
        let solution = PhasePeaks::measure(&mut slot, || self.contact(points, options));
        self.context.memory.contact_mb = slot;
        self.contact_seconds += t.elapsed().as_secs_f64();
        solution
    }

    /// The influence matrix of `points` (pools ensured) and the contact solve.
    fn contact(
        &self,
        points: &[ContactPoint],
        options: &ContactOptions,
    ) -> Result<ContactSolution, StiffnessError> {
        let m = points.len();
        let (pinion, face_gear) = (&self.pinion.pool, &self.face_gear.pool);
        let pinion_slots: Vec<[usize; 4]> = points
            .iter()
            .map(|p| pinion.slots(&p.pinion_nodes))
            .collect();
        let face_gear_slots: Vec<[usize; 4]> = points
            .iter()
            .map(|p| face_gear.slots(&p.face_gear_nodes))
            .collect();
        let mut a = DMatrix::zeros(m, m);
        for i in 0..m {
            for j in i..m {
                let (pi, pj) = (&points[i], &points[j]);
                let v = pinion.between(
                    (&pinion_slots[i], &pi.pinion_weights),
                    (&pinion_slots[j], &pj.pinion_weights),
                ) + face_gear.between(
                    (&face_gear_slots[i], &pi.face_gear_weights),
                    (&face_gear_slots[j], &pj.face_gear_weights),
                );
                a[(i, j)] = v;
                a[(j, i)] = v;
            }
            if let LocalCompliance::Penalty { slope } = options.local {
                a[(i, i)] += 1.0 / (slope * points[i].area);
            }
        }
        let g0: Vec<f64> = points.iter().map(|p| p.gap(options.gaps)).collect();
        let h: Vec<f64> = points.iter().map(|p| p.lever).collect();
        let scale = g0.iter().fold(0.0f64, |s, g| s.max(g.abs())).max(1e-6);
        let problem = ContactProblem {
            compliance: &a,
            gaps: &g0,
            levers: &h,
            moment: options.torque,
        };
        let solver = ContactSolver::ActiveSet(ActiveSetOptions {
            gap_tolerance: 1e-9 * scale,
        });
        Ok(solve_contact(&problem, &solver)?)
    }
}

fn summarize(
    phi1: f64,
    phi2: f64,
    theta0: f64,
    points: Vec<ContactPoint>,
    solution: ContactSolution,
    options: &ContactOptions,
    cutoff: f64,
) -> LoadedPosition {
    let total_force: f64 = solution.forces.iter().sum();
    let mut pairs: Vec<PairLoad> = Vec::new();
    let mut max_pressure = 0.0f64;
    for (p, f) in points.iter().zip(&solution.forces) {
        if *f > 0.0 {
            max_pressure = max_pressure.max(f / p.area);
        }
        let at = pairs.iter().position(|q| {
            q.pinion_flank == p.pinion_flank && q.face_gear_tooth == p.face_gear_tooth
        });
        let i = at.unwrap_or_else(|| {
            pairs.push(PairLoad {
                pinion_flank: p.pinion_flank,
                face_gear_tooth: p.face_gear_tooth,
                force: 0.0,
                active_points: 0,
            });
            pairs.len() - 1
        });
        pairs[i].force += f;
        pairs[i].active_points += usize::from(*f > 0.0);
    }
    pairs.sort_by_key(|p| (p.pinion_flank, p.face_gear_tooth));
    LoadedPosition {
        phi1,
        phi2,
        theta0,
        theta: solution.theta,
        points,
        total_force,
        lever: options.torque / total_force,
        pairs,
        max_pressure,
        cutoff,
        solution,
    }
}
