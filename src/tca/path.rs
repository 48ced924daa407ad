//! The path of contact over the pinion angle, the transmission error and edge contact.
//!
//! The contact of the reference tooth pair is first solved where the aligned drive
//! touches at the pitch point, $\phi_1^p = -s\,\pi/(2N_1)$, $\phi_2^p = -s\,\pi/(2N_2)$
//! ($s = \pm 1$ the flank side), bringing the misalignments in by homotopy (scaled
//! 0, 1/4, ..., 1). It is then continued in both directions in steps of 1/16 of the
//! angular pitch until the contact point leaves the active profile (pinion: form circle
//! or tip; face gear: the end of the shaper's working involute, i.e. the fillet, the top
//! land, or the singular line of the generated surface, where its undercut part begins);
//! the ends are found by bisection. Leaving the face width (the face gear's inner or
//! outer radius) does not end the path: where the tangency point crosses an end
//! (bisected, [`Tracker::step`]) the contact goes on as that edge touching the pinion
//! flank ([`super::edge_contact`], Litvin & Fuentes 2004), with a TE continuous at the
//! switch, and returns to the flanks' tangency where the face-gear flank across the
//! edge turns toward the pinion again; the profile limits end an edge path as they end
//! a surface one. If the pitch-point contact lies beyond the face width, the
//! misalignment's homotopy follows it onto the edge ([`centre_state`]); if it lies
//! beyond a profile limit (a misalignment shifts the path in the pinion angle too),
//! the path is found from the nearest position on the profile ([`on_profile`]). A
//! tangency point beyond an end of the pinion teeth is only flagged.
//!
//! Where the tangency ends at the pinion tip or the face gear's top land while the pair
//! still carries the mesh (its TE above the TE of the pair a pitch away, which the
//! unloaded face gear would follow otherwise), the path goes on as that edge touching
//! the other flank up to where the other pair's TE reaches it ([`Tracker::extend`]);
//! on the aligned unmodified pair both TEs are zero and the path ends at the tip and
//! the top land as before.
//!
//! A modified pinion flank ([`crate::geometry::modification`]) is a smooth surface
//! $R - \delta n$ ([`FlankDeviation::is_smooth`]): the tangency goes on across it, and a
//! failed solve there is an error as on new flanks; only a worn flank ends its path at
//! the worn zone's edge ([`PathLimit::WornZoneEdge`]). The start of a linear relief is
//! a convex kink of the flank (its slope jumps): the contact moves onto that line
//! ([`FlankDeviation::slope_breaks`]) as an edge contact while neither side's flank is
//! tangent, and onto the flank ahead where that side's slope toward the face gear
//! changes sign ([`Tracker::step_once`]).
//!
//! Each continuation step is safeguarded ([`Tracker::advance_in`]): the Newton start is
//! the secant predictor from the last accepted step, and a step is accepted only if
//! Newton converges and its correction from the predictor is small against the step
//! (in the scaled unknowns: lengths over the pinion pitch radius, angles in rad);
//! otherwise the step is halved, down to 1/4096 of it. The unknown $u$ runs along the
//! ellipse's major axis, where the relative curvature is small (about 1/500 of the other)
//! and the Newton step is ill-conditioned: a plain start from the previous solution
//! could jump 26 mm along $u$ onto the singular edge of the face-gear surface (curvature
//! -6e23 1/mm) or below its existence floor $u = |m' c|$ (the issue-16 sweep designs at
//! 116 and 119 deg, `tests/design_domain.rs`).
//!
//! Transmission error (Litvin): $\Delta\phi_2(\phi_1) = \phi_2(\phi_1) - \phi_2^{c} -
//! (N_1/N_2)(\phi_1 - \phi_1^{c})$, zero at the pitch-point position $c$. Over a mesh
//! cycle, pair $k$ gives $\Delta\phi_2(\phi_1 - k\,2\pi/N_1)$ and the face gear, pushed
//! by the pinion, follows the largest of them.

use super::contact_solver::{ContactParams, ContactSolution, ContactSurfaces, solve_contact};
use super::contact_state::{ContactLoad, ContactState, contact_state, edge_contact_state};
use super::edge_contact::{FaceWidthEdge, FlankEdge, edge_slope, flank_slope, solve_edge_contact};
use super::error::TcaError;
use super::placement::{MeshPlacement, Misalignment};
use super::ranges::check_misalignment;
use crate::contact::hertz::{ContactMaterial, contact_modulus};
use crate::geometry::FaceGearDrive;
use crate::geometry::curve::Side;
use crate::geometry::deviation::{DeviatedSurface, FlankDeviation, Member, NewFlanks};
use crate::geometry::face_gear::height_of;
use std::f64::consts::PI;

/// Default elastic approach of the unloaded ellipse (mm), Litvin's 0.00635 mm.
pub const DEFAULT_APPROACH: f64 = 0.00635;

/// Options of a TCA run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TcaOptions {
    /// Flank side in contact (the pinion's `MinusX` flank drives when the pinion turns
    /// positively about $z_f$).
    pub side: Side,
    pub misalignment: Misalignment,
    /// Number of positions along the path of the reference tooth pair.
    pub positions: usize,
    /// Elastic approach for the unloaded ellipse (mm).
    pub approach: f64,
    /// Pinion torque (N mm); `None` takes the pair's.
    pub torque: Option<f64>,
}

impl Default for TcaOptions {
    fn default() -> Self {
        Self {
            side: Side::MinusX,
            misalignment: Misalignment::default(),
            positions: 41,
            approach: DEFAULT_APPROACH,
            torque: None,
        }
    }
}

/// Why the path of contact ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathLimit {
    PinionForm,
    PinionTip,
    FaceGearFillet,
    FaceGearTopLand,
    /// The singular line of the generated face-gear surface, $(r_u\times r_t)\cdot n
    /// = 0$, where its undercut (folded) part begins.
    FaceGearUndercut,
    /// On worn flanks only: the point-contact solution stops at the edge of the worn
    /// zone (a wear step), where the contact equations lose their isolated root.
    WornZoneEdge,
    /// The contact of the pinion's tip edge past the tip ([`Tracker::extend`]) ends
    /// where the pair a pitch behind takes the mesh over (its TE reaches this pair's).
    PinionTipEdge,
    /// The same for the face gear's top-land edge past the top land.
    FaceGearTopLandEdge,
    /// The contact of the pinion's tip edge or the face gear's top-land edge reaches
    /// an end of the face width, or cannot be continued: the corner of two edges,
    /// whose curve-to-curve contact beyond is not followed.
    EdgeCorner,
}

impl PathLimit {
    pub fn name(self) -> &'static str {
        match self {
            PathLimit::PinionForm => "pinion_form_circle",
            PathLimit::PinionTip => "pinion_tip",
            PathLimit::FaceGearFillet => "face_gear_fillet",
            PathLimit::FaceGearTopLand => "face_gear_top_land",
            PathLimit::FaceGearUndercut => "face_gear_undercut",
            PathLimit::WornZoneEdge => "worn_zone_edge",
            PathLimit::PinionTipEdge => "pinion_tip_edge",
            PathLimit::FaceGearTopLandEdge => "face_gear_top_land_edge",
            PathLimit::EdgeCorner => "edge_corner",
        }
    }
}

/// Contact at an edge of the flanks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EdgeContact {
    /// The face-gear flank's edge at its inner radius (the L1 side) touching the pinion
    /// flank ([`super::edge_contact`]).
    FaceGearInner,
    /// The edge at the face gear's outer radius (the L2 side) touching the pinion flank.
    FaceGearOuter,
    /// The flanks' tangency point beyond an end of the pinion teeth (flagged only).
    PinionEnd,
    /// The pinion's tip edge (the addendum circle) touching the face-gear flank, past
    /// the end of the flanks' tangency at the tip ([`Tracker::extend`]).
    PinionTipEdge,
    /// The face gear's top-land edge touching the pinion flank, past the end of the
    /// flanks' tangency at the top land.
    FaceGearTopLand,
    /// The kink where a linear relief of the pinion starts touching the face-gear
    /// flank (the tangency point moves across it from one side's flank to the other's).
    PinionReliefStart,
}

impl EdgeContact {
    /// The name in the tables (`tca.csv`'s `edge` column).
    pub fn name(self) -> &'static str {
        match self {
            EdgeContact::FaceGearInner => "face_gear_inner",
            EdgeContact::FaceGearOuter => "face_gear_outer",
            EdgeContact::PinionEnd => "pinion_end",
            EdgeContact::PinionTipEdge => "pinion_tip_edge",
            EdgeContact::FaceGearTopLand => "face_gear_top_land",
            EdgeContact::PinionReliefStart => "pinion_relief_start",
        }
    }
}

/// One position along the path.
#[derive(Debug, Clone, PartialEq)]
pub struct TcaPosition {
    pub state: ContactState,
    /// Transmission error (rad).
    pub transmission_error: f64,
    pub edge: Option<EdgeContact>,
}

/// The result of a TCA run.
#[derive(Debug, Clone, PartialEq)]
pub struct TcaResult {
    pub options: TcaOptions,
    pub positions: Vec<TcaPosition>,
    /// Pinion angles where the reference pair's contact begins and ends (rad).
    pub phi1_start: f64,
    pub phi1_end: f64,
    pub start_limit: PathLimit,
    pub end_limit: PathLimit,
    /// Path length over the angular pitch $2\pi/N_1$.
    pub contact_ratio: f64,
    /// Transmission error over one mesh cycle, $(\phi_1, \Delta\phi_2)$ (rad, rad).
    pub cycle_te: Vec<(f64, f64)>,
    /// Whether any position lies outside the face width.
    pub edge_contact: bool,
}

/// Largest accepted Newton correction from the predictor, per unit step in the pinion
/// angle, in the scaled unknowns ([`Tracker::distance`]). Along the path every scaled
/// unknown changes at a rate of about 1 or less (the roll angles follow the rotations,
/// $\phi_2$ at $N_1/N_2$, the contact's move along the face width is a fraction of the
/// pinion radius per radian), so a secant predictor is corrected by $O(h^2)$ and a
/// constant one by about $h$; a correction above these bounds is a jump to another root.
const JUMP_WITH_SECANT: f64 = 1.0;
const JUMP_WITHOUT_SECANT: f64 = 3.0;
/// On worn flanks, a Newton correction below this (scaled unknowns: 1e-3 of the pinion
/// pitch radius, about 34 um on the default pair, or 1e-3 rad) is accepted whatever the
/// step. The worn surface $R - h\,n$ carries the depth $h$ interpolated bilinearly on
/// the wear grid: continuous, with kinks in slope between the cells, across which the
/// tangency point moves by a finite amount however small the step (the correction does
/// not fall as $O(h^2)$; `tests/wear_face_gear.rs` meets 2e-4 near the start of the
/// path). The jumps the safeguard exists for land on another root a tooth-scale
/// distance away (0.8 scaled on the 116 and 119 deg designs of the design sweep), far
/// above this floor.
const WORN_JUMP_FLOOR: f64 = 1e-3;
/// A Newton correction below this (scaled unknowns) is accepted whatever the step:
/// Newton's own noise (its corrections near convergence are about 1e-12), met in the
/// bisection of a switch where the steps fall to 1e-16 rad, far below any jump.
const NEWTON_FLOOR: f64 = 1e-9;
/// The jump bounds' factor on the pinion's tip edge, a relief's kink and the face
/// gear's top land: along these edges (the pinion's axis, the face width) the contact
/// point moves at several pinion radii per radian, the relative curvature along the
/// face width being about 1/500 of the other (measured: 4.0 scaled on the tip edge at
/// dgamma 0.07 deg, against 3 allowed without a secant).
const EDGE_JUMP_FACTOR: f64 = 10.0;
/// Halvings of a rejected continuation step before the step fails.
const MAX_STEP_HALVINGS: u32 = 12;

struct Tracker<'a> {
    drive: &'a FaceGearDrive,
    placement: MeshPlacement,
    surfaces: ContactSurfaces<'a>,
    /// Sign of $(r_u\times r_t)\cdot n$ of the face-gear surface at the pitch-point
    /// contact (the regular sheet of the generated surface).
    regular_sign: f64,
    /// Correction accepted whatever the step: [`WORN_JUMP_FLOOR`] on worn flanks, 0 on
    /// new ones.
    jump_floor: f64,
    /// The edges a contact may move onto ([`Mode::Edge`]): the face-gear flank's ends
    /// of the face width, inner and outer (indices 0 and 1), the kinks of the pinion's
    /// linear reliefs, and on a path continued past its end by an edge contact
    /// ([`Tracker::extend`]) the pinion's tip edge or the face gear's top land.
    edges: Vec<FlankEdge>,
    /// What each of `edges` is.
    kinds: Vec<EdgeKind>,
    /// Whether a failed surface step may be a kink of the pinion flank (the surface
    /// contact then ends on that kink's edge).
    kinks: bool,
}

/// What an edge of [`Tracker::edges`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum EdgeKind {
    FaceWidth,
    /// A slope break of the pinion flank inside it (both sides are flank).
    Kink,
    /// The pinion's tip edge or the face gear's top land.
    Boundary,
}

/// How the flanks touch: at a tangency point of both flanks, or with an end of the
/// face width (index into [`Tracker::edges`]: 0 inner, 1 outer) on the pinion flank.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    Surface,
    Edge(usize),
}

/// A contact along the path with its mode; on an edge, the sign of
/// [`edge_slope`] while the edge contact holds (on a kink, [`flank_slope`] of the flank
/// ahead, on the side `toward`).
#[derive(Debug, Clone, Copy)]
struct State {
    sol: ContactSolution,
    mode: Mode,
    slope_sign: f64,
    toward: f64,
}

impl State {
    fn surface(sol: ContactSolution) -> Self {
        Self {
            sol,
            mode: Mode::Surface,
            slope_sign: 0.0,
            toward: 0.0,
        }
    }
}

/// The face-width edges of a drive, inner then outer.
fn face_width_edges(drive: &FaceGearDrive) -> Vec<FlankEdge> {
    let fg = &drive.pair.face_gear;
    vec![
        FlankEdge::FaceWidth(FaceWidthEdge {
            radius: fg.inner_radius_mm,
            inward: 1.0,
        }),
        FlankEdge::FaceWidth(FaceWidthEdge {
            radius: fg.outer_radius_mm,
            inward: -1.0,
        }),
    ]
}

/// The face-width end `k` (0 inner, 1 outer) of `edges` ([`face_width_edges`] first).
fn face_width(edges: &[FlankEdge], k: usize) -> FaceWidthEdge {
    match edges[k] {
        FlankEdge::FaceWidth(e) => e,
        _ => unreachable!("the face-width ends come first"),
    }
}

/// The face-width edge a surface contact lies beyond, if any.
fn crossed_edge(edges: &[FlankEdge], sol: &ContactSolution) -> Option<usize> {
    let r = sol.face_gear.point.x.hypot(sol.face_gear.point.y);
    if r < face_width(edges, 0).radius {
        Some(0)
    } else if r > face_width(edges, 1).radius {
        Some(1)
    } else {
        None
    }
}

/// Solves the contact in `mode` at `phi1` from `guess`.
fn solve_mode(
    pl: &MeshPlacement,
    surfaces: &ContactSurfaces,
    edges: &[FlankEdge],
    mode: Mode,
    phi1: f64,
    guess: &ContactParams,
) -> Result<ContactSolution, TcaError> {
    match mode {
        Mode::Surface => solve_contact(pl, surfaces, phi1, guess),
        Mode::Edge(k) => solve_edge_contact(pl, surfaces, &edges[k], phi1, guess),
    }
}

/// Most switches of mode within one continuation step ([`Tracker::step`]).
const MAX_SWITCHES_PER_STEP: usize = 8;

/// Bisections of a mode switch (in the pinion angle or the homotopy scale): 2^-40 of a
/// step of 1/16 pitch is 1e-14 rad on the default pair.
const SWITCH_BISECTIONS: u32 = 40;

/// Signed area density $(r_u\times r_t)\cdot n$ of the face-gear surface at a contact.
fn face_gear_area_density(sol: &ContactSolution) -> f64 {
    let d = &sol.face_gear;
    d.r_u.cross(&d.r_v).dot(&d.normal)
}

impl Tracker<'_> {
    fn profile_limit(&self, sol: &ContactSolution) -> Option<PathLimit> {
        self.profile_limit_in(sol, Mode::Surface)
    }

    /// [`Self::profile_limit`] of a contact in `mode`: on the pinion's tip edge or the
    /// face gear's top land, that edge's own limit is not checked (the contact lies on
    /// it, to the solver's tolerance on either side).
    fn profile_limit_in(&self, sol: &ContactSolution, mode: Mode) -> Option<PathLimit> {
        let on = |pinion: bool| match mode {
            Mode::Edge(k) if self.kinds[k] == EdgeKind::Boundary => {
                matches!(self.edges[k], FlankEdge::PinionRoll { .. }) == pinion
            }
            _ => false,
        };
        let (t1, ts) = (sol.params[1], sol.params[3]);
        let p = &self.drive.pinion;
        if t1 < p.theta_form {
            return Some(PathLimit::PinionForm);
        }
        if t1 > p.theta_tip && !on(true) {
            return Some(PathLimit::PinionTip);
        }
        if ts > self.drive.shaper.theta_junction {
            return Some(PathLimit::FaceGearFillet);
        }
        if height_of(&sol.face_gear.point, self.drive.motion.shaft_angle)
            < self.drive.top_land_height()
            && !on(false)
        {
            return Some(PathLimit::FaceGearTopLand);
        }
        let density = face_gear_area_density(sol);
        let signed = density * self.regular_sign;
        // Not regular: the signed density is zero, negative or not a number.
        if signed.is_nan() || signed <= 0.0 {
            return Some(PathLimit::FaceGearUndercut);
        }
        None
    }

    /// The factor of the continuation's jump bounds in `mode` ([`EDGE_JUMP_FACTOR`]).
    fn jump_factor(&self, mode: Mode) -> f64 {
        match mode {
            Mode::Edge(k) if self.kinds[k] != EdgeKind::FaceWidth => EDGE_JUMP_FACTOR,
            _ => 1.0,
        }
    }

    /// Scaled max-norm distance of two sets of unknowns: lengths over the pinion pitch
    /// radius, angles in rad.
    fn distance(&self, a: &ContactParams, b: &ContactParams) -> f64 {
        let l = self.drive.pinion.pitch_radius;
        let d = a - b;
        (d[0].abs() / l)
            .max(d[1].abs())
            .max(d[2].abs() / l)
            .max(d[3].abs())
            .max(d[4].abs())
    }

    /// Continues the contact in `mode` from `from` to the pinion angle `phi`: secant predictor
    /// along `rate` ($dx/d\phi_1$ of the last accepted step, if any), Newton corrector,
    /// the step accepted if the correction stays below [`JUMP_WITH_SECANT`] (or
    /// [`JUMP_WITHOUT_SECANT`]) times the step, else halved. Returns the solution at
    /// `phi` and the rate of its last step.
    fn advance_in(
        &self,
        mode: Mode,
        from: &ContactSolution,
        rate: Option<ContactParams>,
        phi: f64,
    ) -> Result<(ContactSolution, Option<ContactParams>), TcaError> {
        let mut current = *from;
        let mut rate = rate;
        let mut h = phi - from.phi1;
        let mut halvings = 0;
        while current.phi1 != phi {
            let remaining = phi - current.phi1;
            let target = if remaining.abs() <= h.abs() {
                phi
            } else {
                current.phi1 + h
            };
            let dh = target - current.phi1;
            let (predicted, bound) = match rate {
                Some(r) => (current.params + r * dh, JUMP_WITH_SECANT),
                None => (current.params, JUMP_WITHOUT_SECANT),
            };
            let failure = match self.solve_in(mode, target, &predicted) {
                Ok(s) => {
                    let correction = self.distance(&s.params, &predicted);
                    let bound = bound * self.jump_factor(mode);
                    if correction <= (bound * dh.abs()).max(self.jump_floor).max(NEWTON_FLOOR) {
                        rate = Some((s.params - current.params) / dh);
                        current = s;
                        continue;
                    }
                    TcaError::ContinuationJump {
                        phi1_deg: target.to_degrees(),
                        correction,
                        bound: bound * dh.abs(),
                    }
                }
                Err(e) => e,
            };
            halvings += 1;
            if halvings > MAX_STEP_HALVINGS {
                // Worn flanks: the step's end point, solved from the last accepted point
                // alone (the continuation of the new flanks' TCA before the safeguard),
                // where Newton stagnated on a kink of the interpolated wear depth
                // between it and the target.
                if self.jump_floor > 0.0
                    && let Ok(s) = self.solve_in(mode, phi, &current.params)
                {
                    return Ok((s, None));
                }
                return Err(failure);
            }
            h = dh / 2.0;
            // A failed secant may itself have been the cause: restart it from the
            // accepted point's rate only while it keeps working.
            if halvings > MAX_STEP_HALVINGS / 2 {
                rate = None;
            }
        }
        Ok((current, rate))
    }

    /// What an edge contact on edge `k` is.
    fn edge_contact(&self, k: usize) -> EdgeContact {
        match (k, self.kinds[k], self.edges[k]) {
            (0, ..) => EdgeContact::FaceGearInner,
            (1, ..) => EdgeContact::FaceGearOuter,
            (_, EdgeKind::Kink, _) => EdgeContact::PinionReliefStart,
            (_, _, FlankEdge::FaceGearTopLand { .. }) => EdgeContact::FaceGearTopLand,
            _ => EdgeContact::PinionTipEdge,
        }
    }

    fn edge(&self, sol: &ContactSolution) -> Option<EdgeContact> {
        let fg = &self.drive.pair.face_gear;
        let r = sol.face_gear.point.x.hypot(sol.face_gear.point.y);
        let (z0, z1) = self.drive.pinion_axial_range();
        if r < fg.inner_radius_mm {
            Some(EdgeContact::FaceGearInner)
        } else if r > fg.outer_radius_mm {
            Some(EdgeContact::FaceGearOuter)
        } else if sol.params[0] < z0 || sol.params[0] > z1 {
            Some(EdgeContact::PinionEnd)
        } else {
            None
        }
    }

    fn solve_in(
        &self,
        mode: Mode,
        phi1: f64,
        guess: &ContactParams,
    ) -> Result<ContactSolution, TcaError> {
        solve_mode(
            &self.placement,
            &self.surfaces,
            &self.edges,
            mode,
            phi1,
            guess,
        )
    }

    /// The edge a surface contact `s` continued from `from` has crossed, if any: an end
    /// of the face width (as [`crossed_edge`]), a kink of the pinion flank between the
    /// two roll angles, or the pinion's tip edge or the face gear's top land where they
    /// are among the edges.
    fn crossed(&self, from: &ContactSolution, s: &ContactSolution) -> Option<usize> {
        if let Some(k) = crossed_edge(&self.edges, s) {
            return Some(k);
        }
        (2..self.edges.len()).find(|&k| match (self.kinds[k], self.edges[k]) {
            (EdgeKind::Kink, FlankEdge::PinionRoll { theta, .. }) => {
                (from.params[1] - theta).signum() != (s.params[1] - theta).signum()
            }
            (EdgeKind::Boundary, FlankEdge::PinionRoll { theta, .. }) => s.params[1] > theta,
            (
                EdgeKind::Boundary,
                FlankEdge::FaceGearTopLand {
                    height,
                    shaft_angle,
                },
            ) => height_of(&s.face_gear.point, shaft_angle) < height,
            _ => false,
        })
    }

    /// The slope that ends an edge contact in `state` where it changes sign: across a
    /// face-width end [`edge_slope`], else [`flank_slope`] on the side `state.toward`.
    fn slope(&self, state: &State, k: usize, sol: &ContactSolution) -> f64 {
        match self.edges[k] {
            FlankEdge::FaceWidth(e) => edge_slope(&self.placement, &e, sol),
            edge => flank_slope(&self.placement, &self.surfaces, &edge, state.toward, sol)
                .unwrap_or(f64::NAN),
        }
    }

    /// The side of the flank an edge contact on edge `k` watches ([`State::toward`]):
    /// the flank's own side of a boundary (the face width's for its ends); on a kink
    /// reached from the roll angle `theta1`, the side ahead.
    fn toward(&self, k: usize, theta1: f64) -> f64 {
        match (self.kinds[k], self.edges[k]) {
            (EdgeKind::Kink, FlankEdge::PinionRoll { theta, .. }) => {
                if theta1 < theta {
                    1.0
                } else {
                    -1.0
                }
            }
            (_, FlankEdge::FaceWidth(e)) => e.inward,
            (_, FlankEdge::PinionRoll { inward, .. }) => inward,
            (_, FlankEdge::FaceGearTopLand { .. }) => 1.0,
        }
    }

    /// Continues `from` to `phi` ([`Self::step_once`] until no more switch of mode).
    fn step(
        &self,
        from: &State,
        rate: Option<ContactParams>,
        phi: f64,
    ) -> Result<(State, Option<ContactParams>), TcaError> {
        let (mut state, mut rate) = (*from, rate);
        for _ in 0..MAX_SWITCHES_PER_STEP {
            match self.step_once(&state, rate, phi)? {
                (s, r, true) => return Ok((s, r)),
                (s, r, false) => (state, rate) = (s, r),
            }
        }
        Err(TcaError::NoPath {
            reason: format!(
                "the contact changed between the flanks and a kink more than \
                 {MAX_SWITCHES_PER_STEP} times in one step at pinion angle {:.6} deg",
                state.sol.phi1.to_degrees()
            ),
        })
    }

    /// Continues `from` to `phi` ([`Self::advance_in`] in its mode), switching from the
    /// surface contact to an edge where the tangency point crosses an end of the face
    /// width (or another of [`Tracker::edges`]), and back where the edge's
    /// [`edge_slope`] changes sign; each switch is found by bisection and the
    /// continuation goes on in the new mode from there. Returns whether `phi` is
    /// reached: a switch onto or off a kink of the pinion flank returns the contact at
    /// the switch instead, for [`Self::step`] to go on from there (the contact may
    /// leave the kink again within the step). On flanks with kinks, a failed surface
    /// step counts as past the switch (no tangency point exists while the kink
    /// touches).
    fn step_once(
        &self,
        from: &State,
        rate: Option<ContactParams>,
        phi: f64,
    ) -> Result<(State, Option<ContactParams>, bool), TcaError> {
        // Past the switch: beyond an end of the face width (surface), or the
        // across-edge slope of the other sign (edge).
        let past = |s: &ContactSolution| match from.mode {
            Mode::Surface => self.crossed(&from.sol, s).is_some(),
            Mode::Edge(k) => self.slope(from, k, s) * from.slope_sign < 0.0,
        };
        let may_fail = self.kinks && from.mode == Mode::Surface;
        let advanced = match self.advance_in(from.mode, &from.sol, rate, phi) {
            Ok(a) => Some(a),
            Err(_) if may_fail => None,
            Err(e) => return Err(e),
        };
        if let Some((sol, r)) = advanced
            && !past(&sol)
        {
            return Ok((
                State {
                    sol,
                    mode: from.mode,
                    ..*from
                },
                r,
                true,
            ));
        }
        let (mut a, mut a_rate, mut b) = (from.sol, rate, phi);
        for _ in 0..SWITCH_BISECTIONS {
            let mid = 0.5 * (a.phi1 + b);
            match self.advance_in(from.mode, &a, a_rate, mid) {
                Ok((m, m_rate)) if !past(&m) => {
                    a = m;
                    a_rate = m_rate;
                }
                Ok(_) => b = mid,
                Err(_) if may_fail => b = mid,
                Err(e) => return Err(e),
            }
        }
        let mode = match from.mode {
            Mode::Surface => Mode::Edge(
                advanced
                    .and_then(|(sol, _)| self.crossed(&from.sol, &sol))
                    .or_else(|| self.nearest_kink(&a))
                    .unwrap_or(0),
            ),
            Mode::Edge(_) => Mode::Surface,
        };
        let kink = |m: Mode| matches!(m, Mode::Edge(k) if self.kinds[k] == EdgeKind::Kink);
        if kink(mode) {
            // Onto a kink: the flank ahead falls away from the other member here.
            let Mode::Edge(k) = mode else { unreachable!() };
            let at_switch = self.solve_in(mode, a.phi1, &a.params)?;
            return Ok((self.edge_state(at_switch, k, a.params[1]), None, false));
        }
        if kink(from.mode) {
            // Off a kink onto the flank ahead: solved just past the switch, from the
            // kink's point moved a nanoradian into that flank.
            let mut guess = a.params;
            guess[1] += from.toward * 1e-9;
            let at_switch = self.solve_in(Mode::Surface, b, &guess)?;
            return Ok((State::surface(at_switch), None, false));
        }
        let at_switch = self.solve_in(mode, a.phi1, &a.params)?;
        let (end, end_rate) = self.advance_in(mode, &at_switch, None, phi)?;
        let state = match mode {
            Mode::Edge(k) => self.edge_state(end, k, a.params[1]),
            Mode::Surface => State::surface(end),
        };
        Ok((state, end_rate, true))
    }

    /// The contact `sol` on edge `k`, reached from the roll angle `theta1`, with the
    /// sign of its slope ([`Self::slope`]) there.
    fn edge_state(&self, sol: ContactSolution, k: usize, theta1: f64) -> State {
        let mut state = State {
            sol,
            mode: Mode::Edge(k),
            slope_sign: 0.0,
            toward: self.toward(k, theta1),
        };
        state.slope_sign = self.slope(&state, k, &sol).signum();
        state
    }

    /// The kink of the pinion flank nearest to a contact's roll angle, if any.
    fn nearest_kink(&self, sol: &ContactSolution) -> Option<usize> {
        (2..self.edges.len())
            .filter(|&k| self.kinds[k] == EdgeKind::Kink)
            .min_by(|&i, &j| {
                let d = |k: usize| match self.edges[k] {
                    FlankEdge::PinionRoll { theta, .. } => (sol.params[1] - theta).abs(),
                    _ => f64::INFINITY,
                };
                d(i).total_cmp(&d(j))
            })
    }

    /// Continues from `from` in direction `dir` to the end of the active profile. On
    /// worn flanks (`worn`), a failed solve ends the path at the last point reached
    /// ([`PathLimit::WornZoneEdge`], refined by bisection like the other limits).
    /// Returns the end's pinion angle, its limit, the end's own solution at a worn-zone
    /// edge, the last contact inside (at a profile limit, the bracket's inner end) and
    /// the contacts of the steps taken (for [`Tracker::extend`]).
    fn find_end(
        &self,
        from: &State,
        dir: f64,
        pitch: f64,
        worn: bool,
    ) -> Result<PathEnd, TcaError> {
        let step = pitch / 16.0;
        let mut inside = *from;
        let mut rate = None;
        let mut steps = vec![*from];
        for _ in 0..200 {
            let phi = inside.sol.phi1 + dir * step;
            let (trial, trial_rate) = match self.step(&inside, rate, phi) {
                Ok(t) => t,
                Err(_) if worn => {
                    let (mut a, mut b) = (inside.sol, phi);
                    for _ in 0..30 {
                        let mid = 0.5 * (a.phi1 + b);
                        match self.solve_in(inside.mode, mid, &a.params) {
                            Ok(m) if self.profile_limit(&m).is_none() => a = m,
                            _ => b = mid,
                        }
                    }
                    return Ok(PathEnd {
                        phi: a.phi1,
                        limit: PathLimit::WornZoneEdge,
                        solution: Some(a),
                        inside: State { sol: a, ..inside },
                        steps,
                    });
                }
                Err(e) => return Err(e),
            };
            if let Some(limit) = self.profile_limit_in(&trial.sol, trial.mode) {
                // Bisection between the last point inside and the first outside; on
                // worn flanks a failed solve inside the bracket marks the worn zone's
                // edge there.
                let (mut a, mut b) = (inside, trial.sol.phi1);
                let mut a_rate = rate;
                let mut limit = limit;
                for _ in 0..48 {
                    let mid_phi = 0.5 * (a.sol.phi1 + b);
                    match self.step(&a, a_rate, mid_phi) {
                        Ok((mid, _)) if self.profile_limit_in(&mid.sol, mid.mode).is_some() => {
                            b = mid_phi
                        }
                        Ok((mid, mid_rate)) => {
                            a = mid;
                            a_rate = mid_rate;
                        }
                        Err(_) if worn => {
                            b = mid_phi;
                            limit = PathLimit::WornZoneEdge;
                        }
                        Err(e) => return Err(e),
                    }
                }
                return Ok(match limit {
                    PathLimit::WornZoneEdge => PathEnd {
                        phi: a.sol.phi1,
                        limit,
                        solution: Some(a.sol),
                        inside: a,
                        steps,
                    },
                    _ => PathEnd {
                        phi: 0.5 * (a.sol.phi1 + b),
                        limit,
                        solution: None,
                        inside: a,
                        steps,
                    },
                });
            }
            inside = trial;
            rate = trial_rate;
            steps.push(inside);
        }
        Err(TcaError::NoPath {
            reason: "the contact did not leave the active profile within 12 angular pitches".into(),
        })
    }
}

/// An end of the path ([`Tracker::find_end`]).
struct PathEnd {
    phi: f64,
    limit: PathLimit,
    solution: Option<ContactSolution>,
    inside: State,
    steps: Vec<State>,
}

/// Runs the TCA of a drive with new flanks.
///
/// # Example
/// ```
/// use facegear::samples;
/// use facegear::tca::{TcaOptions, run_tca};
///
/// let drive = samples::face_gear_drive();
/// let r = run_tca(&drive, &TcaOptions::default())?;
/// // Aligned, pinion and face gear are conjugate through the shaper: no transmission
/// // error, and the path runs across the profile on the pitch radius m N2 / 2 = 240 mm.
/// for p in &r.positions {
///     assert!(p.transmission_error.abs() < 1e-9);
///     assert!((p.state.face_gear_radius - 240.0).abs() < 0.24);
/// }
/// // More than one pair in contact at times: the path is longer than a pitch.
/// assert!(r.contact_ratio > 1.0);
/// # Ok::<(), facegear::tca::TcaError>(())
/// ```
pub fn run_tca(drive: &FaceGearDrive, options: &TcaOptions) -> Result<TcaResult, TcaError> {
    run_tca_with_deviation(drive, options, &NewFlanks)
}

/// Runs the TCA of a drive whose flanks deviate from the generated ones (wear):
/// both working flanks are $R - h n$ ([`DeviatedSurface`]), reference tooth 0.
pub fn run_tca_with_deviation(
    drive: &FaceGearDrive,
    options: &TcaOptions,
    deviation: &dyn FlankDeviation,
) -> Result<TcaResult, TcaError> {
    check_options(drive, options)?;
    let side = options.side;
    let pinion_new = drive.pinion_involute_surface(side);
    let face_gear_new = drive.face_gear_involute(side);
    let pinion_worn = DeviatedSurface {
        base: &pinion_new,
        deviation,
        member: Member::Pinion,
        tooth: 0,
        side,
    };
    let face_gear_worn = DeviatedSurface {
        base: &face_gear_new,
        deviation,
        member: Member::FaceGear,
        tooth: 0,
        side,
    };
    let new_surfaces = ContactSurfaces {
        pinion: &pinion_new,
        face_gear: &face_gear_new,
    };
    let surfaces = if deviation.is_zero() {
        new_surfaces
    } else {
        ContactSurfaces {
            pinion: &pinion_worn,
            face_gear: &face_gear_worn,
        }
    };
    let mut edges = face_width_edges(drive);
    let face_widths = edges.len();
    edges.extend(
        deviation
            .slope_breaks(Member::Pinion)
            .into_iter()
            .filter(|b| b.parameter == 1)
            .map(|b| FlankEdge::PinionRoll {
                theta: b.value,
                inward: 0.0,
            }),
    );
    let mut kinds = vec![EdgeKind::FaceWidth; face_widths];
    kinds.resize(edges.len(), EdgeKind::Kink);
    // A designed modification is a smooth flank (its kinks are edges): a failed solve
    // on it is an error, as on new flanks, not the edge of a worn zone.
    let worn = !deviation.is_zero() && !deviation.is_smooth();
    let centre = centre_state(drive, options, &new_surfaces, &surfaces, &edges)
        .map_err(in_stage("the contact at the pitch-point position"))?;
    let tracker = Tracker {
        drive,
        placement: MeshPlacement::new(drive, &options.misalignment),
        surfaces,
        regular_sign: face_gear_area_density(&centre.sol).signum(),
        jump_floor: if worn { WORN_JUMP_FLOOR } else { 0.0 },
        kinks: edges.len() > face_widths,
        edges,
        kinds,
    };
    trace_path(&tracker, options, &centre, worn)
}

/// Most positions along the path of one tooth pair (the work and the tables grow with
/// them; 2001 resolves the path to 1/2000 of its length).
pub const MAX_POSITIONS: usize = 2001;
/// Largest elastic approach of the unloaded contact ellipse (mm): an approach beyond a
/// millimetre is no longer the few-micrometre marking compound it stands for.
pub const MAX_APPROACH: f64 = 1.0;

/// Rejects positions outside 2..=[`MAX_POSITIONS`], an approach outside
/// (0, [`MAX_APPROACH`]] and misalignments that are not finite or beyond their
/// documented ranges ([`super::ranges`]), before any work.
fn check_options(drive: &FaceGearDrive, options: &TcaOptions) -> Result<(), TcaError> {
    if !(2..=MAX_POSITIONS).contains(&options.positions) {
        return Err(TcaError::Positions {
            got: options.positions,
            min: 2,
            max: MAX_POSITIONS,
        });
    }
    if !(options.approach > 0.0 && options.approach <= MAX_APPROACH) {
        return Err(TcaError::Approach {
            value: options.approach,
            max_mm: MAX_APPROACH,
        });
    }
    check_misalignment(drive, &options.misalignment)
}

impl TcaOptions {
    /// Checks the options against their limits for `drive` (the misalignment ranges
    /// scale with its module, [`super::ranges`]); [`run_tca`] does the same first.
    pub fn validate(&self, drive: &FaceGearDrive) -> Result<(), TcaError> {
        check_options(drive, self)
    }
}

/// A failure of the contact solver in `stage` as [`TcaError::Unsolved`] (the stage, the
/// pinion angle, the solver's error as its cause); other errors pass unchanged.
fn in_stage(stage: &'static str) -> impl Fn(TcaError) -> TcaError {
    move |e| {
        let phi1_deg = match &e {
            TcaError::NoConvergence { phi1_deg, .. }
            | TcaError::SingularJacobian { phi1_deg }
            | TcaError::ContinuationJump { phi1_deg, .. }
            | TcaError::OffSurface { phi1_deg, .. } => *phi1_deg,
            _ => return e,
        };
        TcaError::Unsolved {
            stage,
            phi1_deg,
            cause: Box::new(e),
        }
    }
}

/// The pitch-point position $\phi_1^p$ and the aligned contact's guess there.
fn pitch_point_guess(drive: &FaceGearDrive, side: Side) -> (f64, ContactParams) {
    let (n1, n2) = (
        f64::from(drive.pinion.teeth),
        f64::from(drive.pair.face_gear.teeth),
    );
    let phi1_p = -side.sign() * PI / (2.0 * n1);
    let phi2_p = -side.sign() * PI / (2.0 * n2);
    let u_p = drive.shaper.pitch_radius * drive.motion.meshing_ratio();
    let guess = ContactParams::from_column_slice(&[
        u_p,
        drive
            .pinion
            .involute(side)
            .roll_angle_at_radius(drive.pinion.pitch_radius),
        u_p,
        drive
            .shaper
            .involute(side)
            .roll_angle_at_radius(drive.shaper.pitch_radius),
        phi2_p,
    ]);
    (phi1_p, guess)
}

/// The contact at the pitch-point position $\phi_1^p$, solved from the pitch-point
/// guess on the aligned drive with new flanks, then by homotopy (misalignment scaled
/// 0, 1/4, ..., 1) on the misaligned drive with `surfaces`.
fn pitch_point_contact(
    drive: &FaceGearDrive,
    options: &TcaOptions,
    new_surfaces: &ContactSurfaces,
    surfaces: &ContactSurfaces,
) -> Result<ContactSolution, TcaError> {
    let (phi1_p, mut guess) = pitch_point_guess(drive, options.side);
    let mut pitch_solution = None;
    for k in 0..=4 {
        let pl = MeshPlacement::new(drive, &options.misalignment.scaled(f64::from(k) / 4.0));
        let surf = if k == 0 { new_surfaces } else { surfaces };
        let sol = solve_contact(&pl, surf, phi1_p, &guess)?;
        guess = sol.params;
        pitch_solution = Some(sol);
    }
    pitch_solution.ok_or(TcaError::NoPath {
        reason: "no pitch-point contact".into(),
    })
}

/// Steps of the homotopy that follows the pitch-point contact onto an edge.
const EDGE_HOMOTOPY_STEPS: u32 = 64;

/// The contact at the pitch-point position: [`pitch_point_contact`] where its tangency
/// point lies within the face width; else the homotopy in the misalignment's scale
/// $s$ in [`EDGE_HOMOTOPY_STEPS`] steps, the surface contact bisected to the scale
/// where it reaches an end of the face width, then that edge's contact up to $s = 1$.
fn centre_state(
    drive: &FaceGearDrive,
    options: &TcaOptions,
    new_surfaces: &ContactSurfaces,
    surfaces: &ContactSurfaces,
    edges: &[FlankEdge],
) -> Result<State, TcaError> {
    let direct = pitch_point_contact(drive, options, new_surfaces, surfaces);
    if let Ok(sol) = &direct
        && crossed_edge(edges, sol).is_none()
    {
        return Ok(State::surface(*sol));
    }
    let pl_at = |s: f64| MeshPlacement::new(drive, &options.misalignment.scaled(s));
    let (phi1_p, guess) = pitch_point_guess(drive, options.side);
    let mut sol = solve_contact(&pl_at(0.0), new_surfaces, phi1_p, &guess)?;
    let mut mode = Mode::Surface;
    let mut s_inside = 0.0;
    for k in 1..=EDGE_HOMOTOPY_STEPS {
        let sk = f64::from(k) / f64::from(EDGE_HOMOTOPY_STEPS);
        let trial = solve_mode(&pl_at(sk), surfaces, edges, mode, phi1_p, &sol.params);
        if mode != Mode::Surface {
            sol = trial?;
            continue;
        }
        if let Ok(t) = &trial
            && crossed_edge(edges, t).is_none()
        {
            sol = *t;
            s_inside = sk;
            continue;
        }
        // Bisect the scale for the crossing of the face width's end.
        let (mut a, mut b) = (s_inside, sk);
        let mut beyond = trial.ok().and_then(|t| crossed_edge(edges, &t));
        for _ in 0..SWITCH_BISECTIONS {
            let mid = 0.5 * (a + b);
            match solve_contact(&pl_at(mid), surfaces, phi1_p, &sol.params) {
                Ok(m) if crossed_edge(edges, &m).is_none() => {
                    a = mid;
                    sol = m;
                }
                Ok(m) => {
                    beyond = crossed_edge(edges, &m);
                    b = mid;
                }
                Err(_) => b = mid,
            }
        }
        let r = sol.face_gear.point.x.hypot(sol.face_gear.point.y);
        let edge = beyond.unwrap_or(usize::from(
            (r - face_width(edges, 0).radius).abs() > (r - face_width(edges, 1).radius).abs(),
        ));
        mode = Mode::Edge(edge);
        sol = solve_mode(&pl_at(a), surfaces, edges, mode, phi1_p, &sol.params)?;
        sol = solve_mode(&pl_at(sk), surfaces, edges, mode, phi1_p, &sol.params)?;
    }
    let pl = pl_at(1.0);
    Ok(match mode {
        Mode::Surface => State::surface(sol),
        Mode::Edge(k) => State {
            sol,
            mode,
            slope_sign: edge_slope(&pl, &face_width(edges, k), &sol).signum(),
            toward: face_width(edges, k).inward,
        },
    })
}

/// Pitch-angle steps of the search for a contact on the active profile.
const PROFILE_SEARCH_STEPS: usize = 64;

/// `centre` if its contact lies on the active profile; else the first contact on it
/// found by continuing from it in steps of 1/16 pitch (up to [`PROFILE_SEARCH_STEPS`],
/// away from the limit it lies beyond first): a misalignment shifts the path in the
/// pinion angle too, so that the pitch-point position may lie beyond its end.
fn on_profile(tracker: &Tracker, centre: &State, pitch: f64) -> Result<State, TcaError> {
    let Some(limit) = tracker.profile_limit(&centre.sol) else {
        return Ok(*centre);
    };
    let first = match limit {
        PathLimit::PinionTip | PathLimit::FaceGearFillet | PathLimit::FaceGearUndercut => -1.0,
        _ => 1.0,
    };
    for dir in [first, -first] {
        let (mut state, mut rate) = (*centre, None);
        for _ in 0..PROFILE_SEARCH_STEPS {
            match tracker.step(&state, rate, state.sol.phi1 + dir * pitch / 16.0) {
                Ok((s, r)) => (state, rate) = (s, r),
                Err(_) => break,
            }
            if tracker.profile_limit(&state.sol).is_none() {
                return Ok(state);
            }
        }
    }
    Err(TcaError::NoPath {
        reason: format!(
            "the contact lies off the active profile ({}) at the pitch-point position and \
             within {} angular pitches of it: reduce the misalignments (de, dq, dgamma, \
             pinion axial shift)",
            limit.name(),
            PROFILE_SEARCH_STEPS / 16
        ),
    })
}

/// The load of every position: the pair's speed and material, the options' torque
/// (else the pair's) and approach.
fn contact_load(drive: &FaceGearDrive, options: &TcaOptions, ratio: f64) -> ContactLoad {
    ContactLoad {
        pinion_speed: drive.pair.pinion_speed(),
        ratio,
        torque: options.torque.unwrap_or(drive.pair.pinion_torque()),
        contact_modulus: {
            let m = ContactMaterial {
                youngs_modulus: drive.pair.material.youngs_modulus_mpa,
                poisson_ratio: drive.pair.material.poisson_ratio,
            };
            contact_modulus(&m, &m)
        },
        approach: options.approach,
    }
}

/// From the pitch-point contact `centre`: both ends of the path, the positions
/// between them, their TE and the mesh cycle's TE.
fn trace_path(
    tracker: &Tracker,
    options: &TcaOptions,
    centre: &State,
    worn: bool,
) -> Result<TcaResult, TcaError> {
    let drive = tracker.drive;
    let (n1, n2) = (
        f64::from(drive.pinion.teeth),
        f64::from(drive.pair.face_gear.teeth),
    );
    let pitch = 2.0 * PI / n1;
    let ratio = n1 / n2;
    let centre = &on_profile(tracker, centre, pitch)?;
    let start = tracker
        .find_end(centre, -1.0, pitch, worn)
        .map_err(in_stage("the continuation to the start of the path"))?;
    let end = tracker
        .find_end(centre, 1.0, pitch, worn)
        .map_err(in_stage("the continuation to the end of the path"))?;
    // The path's own contacts, ascending in the pinion angle, for the TE of the pair a
    // pitch away.
    let samples: Vec<State> = start
        .steps
        .iter()
        .rev()
        .chain(end.steps.iter().skip(1))
        .copied()
        .collect();
    let surface_span = (start.phi, end.phi);
    let te_of =
        |s: &ContactSolution| (s.phi2() - centre.sol.phi2()) - ratio * (s.phi1 - centre.sol.phi1);
    let takeover = |phi: f64| -> Option<f64> {
        if !(surface_span.0..=surface_span.1).contains(&phi) {
            return None;
        }
        let nearest = samples.iter().min_by(|a, b| {
            (a.sol.phi1 - phi)
                .abs()
                .total_cmp(&(b.sol.phi1 - phi).abs())
        })?;
        let (s, _) = tracker.step(nearest, None, phi).ok()?;
        Some(te_of(&s.sol))
    };
    let extend = |end: &PathEnd, dir: f64| {
        tracker
            .extend(end, dir, pitch, &te_of, &|phi: f64| {
                takeover(phi - dir * pitch)
            })
            .map_err(in_stage(
                "the edge contact past the end of the flanks' tangency",
            ))
    };
    let (start_ext, end_ext) = (extend(&start, -1.0)?, extend(&end, 1.0)?);
    let (phi1_start, start_limit) = start_ext.map_or((start.phi, start.limit), |e| (e.0, e.1));
    let (phi1_end, end_limit) = end_ext.map_or((end.phi, end.limit), |e| (e.0, e.1));
    // The positions' tracker: the tracker with the edges the path was continued on.
    let mut edges = tracker.edges.clone();
    let mut kinds = tracker.kinds.clone();
    for edge in [start_ext, end_ext].into_iter().flatten().map(|e| e.2) {
        edges.push(edge);
        kinds.push(EdgeKind::Boundary);
    }
    let tracker = &Tracker {
        edges,
        kinds,
        ..*tracker
    };
    let load = contact_load(drive, options, ratio);
    // Positions from the start, continued from the solution nearest to it.
    let n = options.positions;
    let phis: Vec<f64> = (0..n)
        .map(|i| phi1_start + (phi1_end - phi1_start) * i as f64 / (n - 1) as f64)
        .collect();
    let positions = tracker
        .positions(centre, &phis, [start.solution, end.solution], pitch, &load)
        .map_err(in_stage("the positions along the path"))?;
    let cycle_te = mesh_cycle_te(&phis, &positions, centre.sol.phi1, pitch);
    let edge_contact = positions.iter().any(|p| p.edge.is_some());
    Ok(TcaResult {
        options: *options,
        positions,
        phi1_start,
        phi1_end,
        start_limit,
        end_limit,
        contact_ratio: (phi1_end - phi1_start) / pitch,
        cycle_te,
        edge_contact,
    })
}

/// A pair's path goes on past the end of its flanks' tangency ([`Tracker::extend`])
/// only where its TE there exceeds the TE of the pair a pitch away by more than this
/// (rad; 5e-8 rad = 0.01 arcsec, far below a measurable TE): on the aligned unmodified
/// pair both are zero to 1e-15 rad; a lead crowning of 30 um tilts the TE by 3e-4
/// arcsec over the path, which would add an edge contact of 0.013 deg at its start.
/// Once on the edge, the contact goes on up to where the TEs meet.
const TRANSFER_TOL: f64 = 5e-8;
/// Steps of 1/16 pitch of an edge contact past the end of the flanks' tangency.
const EXTENSION_STEPS: usize = 64;

impl Tracker<'_> {
    /// Continues the path past its `end` (direction `dir`) as edge contact, where the
    /// flanks' tangency ends at the pinion tip (its tip edge then touches the face-gear
    /// flank) or at the face gear's top land (its edge touching the pinion flank):
    /// Litvin's curve-to-surface tangency ([`super::edge_contact`]), as at the ends of
    /// the face width. Unloaded, the face gear follows the pair of largest TE; the
    /// pair's contact past the tangency's end matters only while it carries the mesh,
    /// i.e. its TE (`te_of`) stays above that of the pair a pitch away (`takeover`,
    /// the path's own TE a pitch back from here: `None` where that lies beyond the
    /// flanks' tangency, when no pair takes over). So the path goes on as edge contact
    /// where, at the end of the tangency, its TE exceeds the other pair's by
    /// [`TRANSFER_TOL`], up to where they meet (bisected; [`PathLimit::PinionTipEdge`]
    /// or [`PathLimit::FaceGearTopLandEdge`]) or where the edge's contact point leaves
    /// the other flank's active profile (that limit). Where the tangency ends on a
    /// face-width edge (the corner of two edges) the path ends as before. Returns the
    /// new end, its limit and the edge, or `None` if the path ends where it did.
    fn extend(
        &self,
        end: &PathEnd,
        dir: f64,
        pitch: f64,
        te_of: &dyn Fn(&ContactSolution) -> f64,
        takeover: &dyn Fn(f64) -> Option<f64>,
    ) -> Result<Option<(f64, PathLimit, FlankEdge)>, TcaError> {
        let (edge, edge_limit) = match end.limit {
            PathLimit::PinionTip => (
                FlankEdge::PinionRoll {
                    theta: self.drive.pinion.theta_tip,
                    inward: -1.0,
                },
                PathLimit::PinionTipEdge,
            ),
            PathLimit::FaceGearTopLand => (
                FlankEdge::FaceGearTopLand {
                    height: self.drive.top_land_height(),
                    shaft_angle: self.drive.motion.shaft_angle,
                },
                PathLimit::FaceGearTopLandEdge,
            ),
            _ => return Ok(None),
        };
        let inside = end.inside;
        if inside.mode != Mode::Surface {
            return Ok(None);
        }
        let leads_by = |s: &ContactSolution, tol: f64| match takeover(s.phi1) {
            Some(t) => te_of(s) > t + tol,
            None => true,
        };
        if !leads_by(&inside.sol, TRANSFER_TOL) {
            return Ok(None);
        }
        let carries = |s: &ContactSolution| leads_by(s, 0.0);
        let mut edges = self.edges.clone();
        edges.push(edge);
        let mut kinds = self.kinds.clone();
        kinds.push(EdgeKind::Boundary);
        let ext = Tracker {
            edges,
            kinds,
            ..*self
        };
        let step = pitch / 16.0;
        // Past the end of the edge contact: its point beyond the other flank's active
        // profile or the face width (a corner), or the pair a pitch away leading.
        let past = |s: &State| {
            ext.profile_limit_in(&s.sol, s.mode)
                .or(crossed_edge(&ext.edges, &s.sol).map(|_| PathLimit::EdgeCorner))
                .or((!carries(&s.sol)).then_some(edge_limit))
        };
        // From the path's last step before its end rather than the end's bisected
        // bracket, whose steps are down to 1e-17 rad.
        let (mut state, mut rate) = (*end.steps.last().unwrap_or(&inside), None);
        for _ in 0..EXTENSION_STEPS {
            let phi = state.sol.phi1 + dir * step;
            let trial = ext.step(&state, rate, phi);
            let stop = match &trial {
                Ok((t, _)) => past(t),
                Err(_) => Some(PathLimit::EdgeCorner),
            };
            if let Some(mut which) = stop {
                // Bisect the first end; a failed step ends it there too.
                let (mut a, mut a_rate, mut b) = (state, rate, phi);
                for _ in 0..48 {
                    let mid = 0.5 * (a.sol.phi1 + b);
                    match ext.step(&a, a_rate, mid) {
                        Ok((m, m_rate)) => match past(&m) {
                            Some(l) => {
                                which = l;
                                b = mid;
                            }
                            None => (a, a_rate) = (m, m_rate),
                        },
                        Err(_) => {
                            which = PathLimit::EdgeCorner;
                            b = mid;
                        }
                    }
                }
                // The last contact of the edge (a failed step may lie just past it);
                // none past the tangency's end: the path ends where it did.
                if a.mode == Mode::Surface {
                    return Ok(None);
                }
                return Ok(Some((a.sol.phi1, which, edge)));
            }
            (state, rate) = trial?;
        }
        Err(TcaError::NoPath {
            reason: format!(
                "the edge contact past the {} went on for {} angular pitches",
                end.limit.name(),
                EXTENSION_STEPS / 16
            ),
        })
    }

    /// The contact state, TE and edge contact at each angle of `phis` (ascending from
    /// the path's start), continued from `centre` after stepping back to the start.
    /// At a worn-zone edge the solve fails just beyond the end, and may fail at the end
    /// itself from another predictor: the end's own solution (`edge_solutions`, from
    /// [`Tracker::find_end`]) is kept for that position.
    fn positions(
        &self,
        centre: &State,
        phis: &[f64],
        edge_solutions: [Option<ContactSolution>; 2],
        pitch: f64,
        load: &ContactLoad,
    ) -> Result<Vec<TcaPosition>, TcaError> {
        let edge_solution = |phi: f64| edge_solutions.into_iter().flatten().find(|s| s.phi1 == phi);
        let phi1_start = phis[0];
        let mut start_guess = *centre;
        let mut rate = None;
        while start_guess.sol.phi1 - phi1_start > pitch / 16.0 {
            (start_guess, rate) =
                self.step(&start_guess, rate, start_guess.sol.phi1 - pitch / 16.0)?;
        }
        // The rate is dx/dphi1, valid in either direction.
        let mut previous = start_guess;
        let mut positions = Vec::with_capacity(phis.len());
        for &phi in phis {
            let (state, r) = match (self.step(&previous, rate, phi), edge_solution(phi)) {
                (Ok(step), _) => step,
                (Err(_), Some(edge)) => (
                    State {
                        sol: edge,
                        ..previous
                    },
                    rate,
                ),
                (Err(e), None) => return Err(e),
            };
            rate = r;
            previous = state;
            let sol = state.sol;
            let te = (sol.phi2() - centre.sol.phi2()) - load.ratio * (phi - centre.sol.phi1);
            positions.push(TcaPosition {
                state: match state.mode {
                    Mode::Surface => contact_state(&self.placement, &sol, load)?,
                    Mode::Edge(_) => edge_contact_state(&self.placement, &sol, load)?,
                },
                transmission_error: te,
                edge: match state.mode {
                    Mode::Surface => self.edge(&sol),
                    Mode::Edge(k) => Some(self.edge_contact(k)),
                },
            });
        }
        Ok(positions)
    }
}

/// TE over one mesh cycle centred on the pitch position: the largest of the pairs'
/// TE at each of 4 x (positions) angles (linear interpolation along the path).
/// The cycle's angles grow, so each pair's bracketing index in `phis` only moves
/// forward: one sweep per pair instead of a binary search per angle (the same index,
/// hence the same result, `tests::cycle_te_sweep_matches_binary_search`).
fn mesh_cycle_te(
    phis: &[f64],
    positions: &[TcaPosition],
    centre: f64,
    pitch: f64,
) -> Vec<(f64, f64)> {
    let n = phis.len();
    let m = 4 * n;
    // For pair k = -4..=4, the first index whose angle exceeds the shifted angle.
    let mut above = [0usize; 9];
    (0..m)
        .filter_map(|j| {
            let phi = centre - pitch / 2.0 + pitch * j as f64 / (m - 1) as f64;
            (-4..=4)
                .zip(above.iter_mut())
                .filter_map(|(k, i)| {
                    let shifted = phi - f64::from(k) * pitch;
                    while *i < n && phis[*i] <= shifted {
                        *i += 1;
                    }
                    te_between(phis, positions, *i, shifted)
                })
                .reduce(f64::max)
                .map(|te| (phi, te))
        })
        .collect()
}

/// The TE at `phi`, linear between positions `i - 1` and `i` (`i` the first index
/// whose angle exceeds `phi`); `None` outside the path, except at its last angle.
fn te_between(phis: &[f64], positions: &[TcaPosition], i: usize, phi: f64) -> Option<f64> {
    let n = phis.len();
    if i == 0 || i >= n {
        return (phi == phis[n - 1]).then(|| positions[n - 1].transmission_error);
    }
    let (a, b) = (phis[i - 1], phis[i]);
    let w = (phi - a) / (b - a);
    Some(positions[i - 1].transmission_error * (1.0 - w) + positions[i].transmission_error * w)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The former TE of the mesh cycle: a binary search of `phis` for each pair at each
    /// angle (the reference of the sweep).
    fn cycle_te_by_search(
        phis: &[f64],
        positions: &[TcaPosition],
        centre: f64,
        pitch: f64,
    ) -> Vec<(f64, f64)> {
        let m = 4 * phis.len();
        (0..m)
            .filter_map(|j| {
                let phi = centre - pitch / 2.0 + pitch * j as f64 / (m - 1) as f64;
                (-4..=4)
                    .filter_map(|k| {
                        let shifted = phi - f64::from(k) * pitch;
                        let i = phis.partition_point(|&p| p <= shifted);
                        te_between(phis, positions, i, shifted)
                    })
                    .reduce(f64::max)
                    .map(|te| (phi, te))
            })
            .collect()
    }

    #[test]
    fn cycle_te_sweep_matches_binary_search() {
        // The default pair, built here (`samples` sits above `tca` in the layout).
        let pair = crate::gear_data::GearPair::default_pair().expect("default pair");
        let drive = FaceGearDrive::try_new(&pair).expect("default drive");
        let options = TcaOptions {
            misalignment: Misalignment {
                offset: 0.06,
                shaft_angle: 0.05f64.to_radians(),
                ..Default::default()
            },
            positions: 57,
            ..Default::default()
        };
        let r = run_tca(&drive, &options).unwrap();
        let phis: Vec<f64> = r.positions.iter().map(|p| p.state.solution.phi1).collect();
        let pitch = 2.0 * PI / f64::from(drive.pinion.teeth);
        let centre = 0.5 * (r.phi1_start + r.phi1_end);
        for c in [centre, r.phi1_start, r.phi1_end, r.phi1_start + 0.3 * pitch] {
            let sweep = mesh_cycle_te(&phis, &r.positions, c, pitch);
            assert_eq!(sweep, cycle_te_by_search(&phis, &r.positions, c, pitch));
            assert!(!sweep.is_empty());
        }
        assert!(!r.cycle_te.is_empty());
    }
}
