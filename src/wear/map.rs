//! Wear depth over a rectangular grid of each flank's surface parameters, interpolated
//! by a shape-preserving bicubic Hermite surface ([`super::pchip::PchipGrid`]): it never
//! rises above the largest nodal depth nor falls below zero.
//!
//! Pinion: $u = z_1$ over the pinion's face width, $t = \theta_1$ from the form circle
//! to the tip. Face gear: $u = u_s$ (shaper axial coordinate) and $t = \theta_s$ (shaper
//! roll angle), over a box that covers the working flank from the inner to the outer
//! radius, in $u_s$, which differs from the radius off 90 deg (`face_gear_axial_box`).
//! Nodes the contact never reaches keep zero depth; outside the box the depth continues
//! linearly (see [`FlankWearGrid::eval`]). Only the flank side in contact wears; all
//! teeth wear alike (no pitch errors in the face-gear chain).

use super::pchip::{GridValue, PchipGrid};
use crate::geometry::FaceGearDrive;
use crate::geometry::curve::Side;
use crate::geometry::deviation::{Depth, FlankDeviation, Member};
use crate::math::linspace;

/// Nodal depths (mm) over one flank.
#[derive(Debug, Clone, PartialEq)]
pub struct FlankWearGrid {
    /// Node coordinates along $u$ and $t$ (uniform).
    pub u: Vec<f64>,
    pub t: Vec<f64>,
    /// `depth[j][i]` at `(u[i], t[j])`.
    pub depth: Vec<Vec<f64>>,
    surface: PchipGrid,
}

impl FlankWearGrid {
    /// A zero-wear grid of `nu x nt` nodes over `[u0, u1] x [t0, t1]` (at least 2 x 2).
    pub fn zero(u: (f64, f64), t: (f64, f64), nu: usize, nt: usize) -> Self {
        let (nu, nt) = (nu.max(2), nt.max(2));
        let depth = vec![vec![0.0; nu]; nt];
        let (uu, tt): (Vec<f64>, Vec<f64>) = (
            linspace(u.0, u.1, nu).collect(),
            linspace(t.0, t.1, nt).collect(),
        );
        let surface = surface_of(&uu, &tt, &depth);
        Self {
            u: uu,
            t: tt,
            depth,
            surface,
        }
    }

    /// Adds `factor * rate[j][i]` to every node and rebuilds the interpolant.
    pub fn add_scaled(&mut self, rate: &[Vec<f64>], factor: f64) {
        for (row, r) in self.depth.iter_mut().zip(rate) {
            for (d, x) in row.iter_mut().zip(r) {
                *d += factor * x;
            }
        }
        self.surface = surface_of(&self.u, &self.t, &self.depth);
    }

    /// Interpolated depth with derivatives. Outside the grid the depth is continued
    /// linearly along the normal to the grid's edge, so the worn surface stays $C^1$
    /// where the contact solver probes past the last node (its second derivative along
    /// that normal is zero outside, as it jumps across the interior grid lines).
    pub fn eval(&self, u: f64, t: f64) -> GridValue {
        let clamp = |x: f64, g: &[f64]| x.clamp(g[0], g[g.len() - 1]);
        let (uc, tc) = (clamp(u, &self.u), clamp(t, &self.t));
        let mut v = self.surface.eval(uc, tc);
        let (du, dt) = (u - uc, t - tc);
        v.v += v.v_u * du + v.v_t * dt;
        v.v_u += v.v_ut * dt;
        v.v_t += v.v_ut * du;
        if du != 0.0 {
            v.v_uu = 0.0;
        }
        if dt != 0.0 {
            v.v_tt = 0.0;
        }
        v
    }

    /// Largest nodal depth (mm).
    pub fn max_depth(&self) -> f64 {
        self.depth.iter().flatten().fold(0.0, |a, &b| a.max(b))
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.u.len() * self.t.len()
    }

    /// Whether the grid has no nodes (never true for a built grid).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The interpolant of the nodal `depth` on the uniform nodes `u` x `t`.
fn surface_of(u: &[f64], t: &[f64], depth: &[Vec<f64>]) -> PchipGrid {
    PchipGrid::new(u[0], u[1] - u[0], t[0], t[1] - t[0], depth)
}

/// The wear of both working flanks.
#[derive(Debug, Clone, PartialEq)]
pub struct WearMap {
    pub side: Side,
    pub pinion: FlankWearGrid,
    pub face_gear: FlankWearGrid,
}

impl WearMap {
    /// Zero wear on grids of `nu x nt` nodes covering both working flanks of `side`.
    pub fn zero(drive: &FaceGearDrive, side: Side, nu: usize, nt: usize) -> Self {
        let p = &drive.pinion;
        let pinion = FlankWearGrid::zero(
            drive.pinion_axial_range(),
            (p.theta_form, p.theta_tip),
            nu,
            nt,
        );
        let fg = &drive.pair.face_gear;
        // The flank's roll angle lies between the top land's (smallest at the outer
        // radius) and the end of the shaper's working involute.
        let radii = [fg.inner_radius_mm, fg.outer_radius_mm];
        let tops: Vec<(f64, f64)> = radii
            .iter()
            .filter_map(|&r| drive.flank_top_at_radius(side, r).ok())
            .collect();
        let theta_top = tops
            .iter()
            .map(|x| x.1)
            .fold(drive.shaper.theta_junction, f64::min);
        let face_gear = FlankWearGrid::zero(
            face_gear_axial_box(drive, side, &tops),
            (0.9 * theta_top, drive.shaper.theta_junction),
            nu,
            nt,
        );
        Self {
            side,
            pinion,
            face_gear,
        }
    }

    /// The grid of one member.
    pub fn grid(&self, member: Member) -> &FlankWearGrid {
        match member {
            Member::Pinion => &self.pinion,
            Member::FaceGear => &self.face_gear,
        }
    }
}

/// The face-gear grid's interval of the shaper axial coordinate $u_s$.
///
/// $u_s$ is not the face-gear radius: at 90 deg it lies within a fraction of a percent
/// of it, but on other shaft angles the flank of the radii $[L_{in}, L_{out}]$ spans
/// other $u_s$ (the default pair: 279 to 330 mm at 120 deg, 512 to 600 mm at 150 deg,
/// 234 to 284 mm at 60 deg, for radii 222 to 266 mm). A box in radius
/// $[L_{in} - 2m, L_{out} + m]$ then missed the contact (no face-gear wear at 120 and
/// 150 deg) or part of the flank. The box is that of the flank's corners (the top land
/// and the end of the shaper's involute at both radii) widened by $2m$ below and $m$
/// above; where the radius box already covers the corners (the orthogonal drive) it
/// is kept, so that those results are unchanged.
fn face_gear_axial_box(drive: &FaceGearDrive, side: Side, tops: &[(f64, f64)]) -> (f64, f64) {
    let fg = &drive.pair.face_gear;
    let m = drive.pair.module();
    let by_radius = (fg.inner_radius_mm - 2.0 * m, fg.outer_radius_mm + m);
    let s = drive.face_gear_involute(side);
    let radii = [fg.inner_radius_mm, fg.outer_radius_mm];
    let mut corners: Vec<f64> = tops.iter().map(|x| x.0).collect();
    for (k, &r) in radii.iter().enumerate() {
        // The top's u_s as the start where both tops were found, else the radius.
        let start = if tops.len() == radii.len() {
            tops[k].0
        } else {
            r
        };
        if let Ok(u) = drive.axial_at_radius(&s, r, drive.shaper.theta_junction, start) {
            corners.push(u);
        }
    }
    let lo = corners.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = corners.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !(lo.is_finite() && hi.is_finite()) || (lo >= by_radius.0 && hi <= by_radius.1) {
        by_radius
    } else {
        (lo - 2.0 * m, hi + m)
    }
}

impl FlankDeviation for WearMap {
    fn depth(&self, member: Member, _tooth: i32, side: Side, u: f64, t: f64) -> f64 {
        if side == self.side {
            self.grid(member).eval(u, t).v
        } else {
            0.0
        }
    }
    fn depth_derivatives(&self, member: Member, _tooth: i32, side: Side, u: f64, t: f64) -> Depth {
        if side != self.side {
            return Depth::default();
        }
        let g = self.grid(member).eval(u, t);
        Depth {
            h: g.v,
            h_u: g.v_u,
            h_v: g.v_t,
            h_uu: g.v_uu,
            h_uv: g.v_ut,
            h_vv: g.v_tt,
        }
    }
    fn is_zero(&self) -> bool {
        self.pinion.max_depth() == 0.0 && self.face_gear.max_depth() == 0.0
    }
}
