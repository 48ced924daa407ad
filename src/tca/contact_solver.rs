//! The contact equations of the pinion and the face gear and their Newton solution.
//!
//! Unknowns $x = (u_1, \theta_1, u_s, \theta_s, \phi_2)$ for a given pinion angle
//! $\phi_1$: the pinion point $P_1 = A_1(\phi_1) r_1(u_1, \theta_1) + c_1$ with normal
//! $N_1 = A_1 n_1(\theta_1)$ and the face-gear point $P_2 = A_2(\phi_2) r_2(u_s,
//! \theta_s) + c_2$ with tangents $T_u = A_2 r_{2,u}$, $T_t = A_2 r_{2,t}$. The five
//! equations
//! $$F = \big(P_1 - P_2,\; N_1\cdot T_u,\; N_1\cdot T_t\big) = 0$$
//! say: equal position vectors, and normals collinear (Litvin et al.,
//! NASA/CR-2000-209909, eqs. 7.1-7.2, written with the tangent plane instead of two
//! normal components so that the system is square). The analytic Jacobian columns are
//! $\partial F/\partial u_1 = (A_1 r_{1,u}, A_1 n_{1,u}\cdot T_u, A_1 n_{1,u}\cdot T_t)$,
//! $\partial F/\partial\theta_1 = (A_1 r_{1,t}, A_1 n_{1,t}\cdot T_u, A_1 n_{1,t}\cdot T_t)$
//! (normal derivatives by the Weingarten equations, so worn flanks work alike),
//! $\partial F/\partial u_s = (-T_u, N_1\cdot A_2 r_{2,uu}, N_1\cdot A_2 r_{2,ut})$,
//! $\partial F/\partial\theta_s = (-T_t, N_1\cdot A_2 r_{2,ut}, N_1\cdot A_2 r_{2,tt})$,
//! $\partial F/\partial\phi_2 = (-A_2' r_2, N_1\cdot A_2' r_{2,u}, N_1\cdot A_2' r_{2,t})$.
//! Newton steps are halved while the residual norm does not decrease.

use super::error::TcaError;
use super::placement::MeshPlacement;
use crate::geometry::ParametricSurface;
use crate::geometry::SurfaceDerivatives;
use crate::geometry::curvature::normal_derivatives;
use nalgebra::{Matrix3, Point3, SMatrix, SVector, Vector3};

/// Unknowns of the contact equations, $(u_1, \theta_1, u_s, \theta_s, \phi_2)$.
pub type ContactParams = SVector<f64, 5>;

/// Residual norm (mm) below which the contact equations count as solved.
pub const CONTACT_RESIDUAL_TOL: f64 = 1e-10;
/// Newton iteration cap.
pub const CONTACT_MAX_ITERATIONS: usize = 100;

/// The two working surfaces in contact (new, or worn through
/// [`crate::geometry::deviation::DeviatedSurface`]).
#[derive(Clone, Copy)]
pub struct ContactSurfaces<'a> {
    /// Pinion flank in S1, parameters $(u_1, \theta_1)$.
    pub pinion: &'a dyn ParametricSurface,
    /// Face-gear flank in S2, parameters $(u_s, \theta_s)$.
    pub face_gear: &'a dyn ParametricSurface,
}

/// A solved contact point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactSolution {
    /// Pinion angle (rad).
    pub phi1: f64,
    /// $(u_1, \theta_1, u_s, \theta_s, \phi_2)$.
    pub params: ContactParams,
    /// Contact point in Sf.
    pub point: Point3<f64>,
    /// Pinion's unit normal (out of the pinion) in Sf.
    pub normal: Vector3<f64>,
    /// Pinion surface derivatives in S1.
    pub pinion: SurfaceDerivatives,
    /// Face-gear surface derivatives in S2.
    pub face_gear: SurfaceDerivatives,
    /// Residual norm at the solution (mm).
    pub residual: f64,
    pub iterations: usize,
}

impl ContactSolution {
    /// Face-gear angle $\phi_2$ (rad).
    pub fn phi2(&self) -> f64 {
        self.params[4]
    }
}

/// What both contact solvers evaluate at one set of unknowns: the residual, the
/// pinion's point and normal in Sf and both surfaces' derivatives.
pub(crate) struct Evaluated {
    pub f: SVector<f64, 5>,
    pub point: Point3<f64>,
    pub normal: Vector3<f64>,
    pub pinion: SurfaceDerivatives,
    pub face_gear: SurfaceDerivatives,
}

/// The surface contact's evaluation with its analytic Jacobian.
struct Evaluation {
    e: Evaluated,
    j: SMatrix<f64, 5, 5>,
}

/// `a1` is $A_1(\phi_1)$, the same at every Newton iterate of one pinion angle (so
/// computed once per solve).
fn evaluate(
    pl: &MeshPlacement,
    s: &ContactSurfaces,
    phi1: f64,
    a1: &Matrix3<f64>,
    x: &ContactParams,
) -> Result<Evaluation, TcaError> {
    let (u1, t1, us, ts, phi2) = (x[0], x[1], x[2], x[3], x[4]);
    let d1 = s.pinion.derivatives(u1, t1)?;
    let (n1_u, n1_t) = normal_derivatives(&d1);
    let d2 = s.face_gear.derivatives(us, ts).map_err(|e| match e {
        crate::geometry::GeometryError::NoSurface { reason, .. } => TcaError::OffSurface {
            phi1_deg: phi1.to_degrees(),
            reason,
        },
        other => other.into(),
    })?;
    let (a2, a2p) = pl.face_gear_rotation(phi2);
    let p1 = a1 * d1.point.coords + pl.pinion_centre.coords;
    let p2 = a2 * d2.point.coords + pl.face_gear_centre.coords;
    let n1 = a1 * d1.normal;
    let n1u = a1 * n1_u;
    let n1t = a1 * n1_t;
    let tu = a2 * d2.r_u;
    let tt = a2 * d2.r_v;
    let dp = p1 - p2;
    let f = SVector::<f64, 5>::from_column_slice(&[dp.x, dp.y, dp.z, n1.dot(&tu), n1.dot(&tt)]);
    let mut j = SMatrix::<f64, 5, 5>::zeros();
    let cols: [(Vector3<f64>, f64, f64); 5] = [
        (a1 * d1.r_u, n1u.dot(&tu), n1u.dot(&tt)),
        (a1 * d1.r_v, n1t.dot(&tu), n1t.dot(&tt)),
        (-tu, n1.dot(&(a2 * d2.r_uu)), n1.dot(&(a2 * d2.r_uv))),
        (-tt, n1.dot(&(a2 * d2.r_uv)), n1.dot(&(a2 * d2.r_vv))),
        (
            -(a2p * d2.point.coords),
            n1.dot(&(a2p * d2.r_u)),
            n1.dot(&(a2p * d2.r_v)),
        ),
    ];
    for (c, (v, g4, g5)) in cols.iter().enumerate() {
        j[(0, c)] = v.x;
        j[(1, c)] = v.y;
        j[(2, c)] = v.z;
        j[(3, c)] = *g4;
        j[(4, c)] = *g5;
    }
    Ok(Evaluation {
        e: Evaluated {
            f,
            point: Point3::from(p1),
            normal: n1,
            pinion: d1,
            face_gear: d2,
        },
        j,
    })
}

/// Residual vector and Jacobian of the contact equations at `x` (for tests and
/// diagnostics).
pub fn contact_equations(
    pl: &MeshPlacement,
    s: &ContactSurfaces,
    phi1: f64,
    x: &ContactParams,
) -> Result<(SVector<f64, 5>, SMatrix<f64, 5, 5>), TcaError> {
    let e = evaluate(pl, s, phi1, &pl.pinion_rotation(phi1), x)?;
    Ok((e.e.f, e.j))
}

/// Solves the contact equations at pinion angle `phi1` from the guess `x0`.
pub fn solve_contact(
    pl: &MeshPlacement,
    s: &ContactSurfaces,
    phi1: f64,
    x0: &ContactParams,
) -> Result<ContactSolution, TcaError> {
    let a1 = pl.pinion_rotation(phi1);
    damped_newton(
        phi1,
        x0,
        CONTACT_RESIDUAL_TOL,
        CONTACT_MAX_ITERATIONS,
        |x| evaluate(pl, s, phi1, &a1, x),
        |e| &e.e,
        |_, e| Ok(e.j.lu().solve(&e.e.f)),
    )
}

/// The damped Newton iteration of both contact solvers (the flanks' tangency here, an
/// edge on a flank in [`super::edge_contact`]): from `x0`, the step $J^{-1}F$ (`step`,
/// `None` where $J$ is singular) is halved while the residual norm does not decrease
/// or the trial point leaves the surfaces' domain, the last halving (below 1e-3)
/// accepted whatever; converged when the norm of `residual` falls below `tol`.
/// `base` gives an evaluation's [`Evaluated`] part.
pub(crate) fn damped_newton<E>(
    phi1: f64,
    x0: &ContactParams,
    tol: f64,
    max_iterations: usize,
    eval: impl Fn(&ContactParams) -> Result<E, TcaError>,
    base: impl Fn(&E) -> &Evaluated,
    step: impl Fn(&ContactParams, &E) -> Result<Option<SVector<f64, 5>>, TcaError>,
) -> Result<ContactSolution, TcaError> {
    let residual = |e: &E| base(e).f;
    let phi1_deg = phi1.to_degrees();
    let mut x = *x0;
    let mut e = eval(&x)?;
    let mut norm = residual(&e).norm();
    for iter in 0..=max_iterations {
        if norm < tol {
            let b = base(&e);
            return Ok(ContactSolution {
                phi1,
                params: x,
                point: b.point,
                normal: b.normal,
                pinion: b.pinion,
                face_gear: b.face_gear,
                residual: norm,
                iterations: iter,
            });
        }
        if iter == max_iterations {
            break;
        }
        let Some(dx) = step(&x, &e)? else {
            return Err(TcaError::SingularJacobian { phi1_deg });
        };
        // Halve the step while the residual does not decrease (or the point leaves the
        // domain of the generated surface).
        let mut lambda = 1.0;
        loop {
            let trial = x - dx * lambda;
            let last_try = lambda < 1e-3;
            let accepted = match eval(&trial) {
                Ok(te) if residual(&te).norm() < norm || last_try => Some(te),
                Ok(_) => None,
                Err(err) if last_try => return Err(err),
                Err(_) => None,
            };
            if let Some(te) = accepted {
                x = trial;
                norm = residual(&te).norm();
                e = te;
                break;
            }
            lambda *= 0.5;
        }
    }
    Err(TcaError::NoConvergence {
        phi1_deg,
        iters: max_iterations,
        residual: norm,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gear_data::GearPair;
    use crate::geometry::FaceGearDrive;
    use crate::geometry::curve::Side;
    use crate::geometry::deviation::{DeviatedSurface, FlankDeviation, Member};
    use crate::tca::placement::Misalignment;

    #[test]
    fn analytic_jacobian_matches_finite_differences() {
        let drive = FaceGearDrive::try_new(&GearPair::default_pair().unwrap()).unwrap();
        let mis = Misalignment {
            offset: 0.06,
            face_gear_axial: 0.15,
            shaft_angle: 0.05f64.to_radians(),
            pinion_axial: 0.1,
        };
        let pl = MeshPlacement::new(&drive, &mis);
        let pinion = drive.pinion_involute_surface(Side::MinusX);
        let face_gear = drive.face_gear_involute(Side::MinusX);
        let s = ContactSurfaces {
            pinion: &pinion,
            face_gear: &face_gear,
        };
        let x = ContactParams::from_column_slice(&[241.0, 0.47, 240.5, 0.46, 0.01]);
        check_jacobian(&pl, &s, &x, 1e-6);
        // Worn flanks (a smooth dent of a few micrometres on both members).
        let wp = DeviatedSurface {
            base: &pinion,
            deviation: &Dent,
            member: Member::Pinion,
            tooth: 0,
            side: Side::MinusX,
        };
        let wg = DeviatedSurface {
            base: &face_gear,
            deviation: &Dent,
            member: Member::FaceGear,
            tooth: 0,
            side: Side::MinusX,
        };
        let worn = ContactSurfaces {
            pinion: &wp,
            face_gear: &wg,
        };
        check_jacobian(&pl, &worn, &x, 1e-4);
    }

    struct Dent;
    impl FlankDeviation for Dent {
        fn depth(&self, _: Member, _: i32, _: Side, u: f64, t: f64) -> f64 {
            0.005 * (-((u - 241.0) / 8.0).powi(2) - ((t - 0.46) / 0.08).powi(2)).exp()
        }
    }

    fn check_jacobian(pl: &MeshPlacement, s: &ContactSurfaces, x: &ContactParams, tol: f64) {
        let (_, j) = contact_equations(pl, s, 0.06, x).unwrap();
        let h = 1e-6;
        for c in 0..5 {
            let mut xp = *x;
            let mut xm = *x;
            xp[c] += h;
            xm[c] -= h;
            let fd = (contact_equations(pl, s, 0.06, &xp).unwrap().0
                - contact_equations(pl, s, 0.06, &xm).unwrap().0)
                / (2.0 * h);
            let err = (fd - j.column(c)).norm() / j.column(c).norm().max(1.0);
            assert!(
                err < tol,
                "column {c}: {err}\nfd {fd}\nanalytic {}",
                j.column(c)
            );
        }
    }
}
