//! The bilinear quadrilateral of the flank faces: $X(\xi,\eta) = \sum_a N_a X_a$ with
//! $N_a = (1 + \xi_a\xi)(1 + \eta_a\eta)/4$ over the corners $(\xi_a, \eta_a) =
//! (-1,-1), (1,-1), (1,1), (-1,1)$ (Zienkiewicz & Taylor, *The Finite Element Method*,
//! vol. 1, §6.3), its tangents, and its inverse on a plane quadrilateral.

use nalgebra::{Matrix2, Point3, Vector2, Vector3};

/// The reference coordinates of the corners, in the corner order.
pub const CORNERS: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

/// The point $X$ and the tangents $X_\xi$, $X_\eta$ of the face with corners `x` at
/// $(\xi, \eta)$.
pub fn point_and_tangents(
    x: &[Point3<f64>; 4],
    s: &Vector2<f64>,
) -> (Point3<f64>, Vector3<f64>, Vector3<f64>) {
    let mut pt = Vector3::zeros();
    let (mut dx, mut de) = (Vector3::zeros(), Vector3::zeros());
    for (k, (a, b)) in CORNERS.iter().enumerate() {
        let c = x[k].coords;
        pt += c * ((1.0 + a * s.x) * (1.0 + b * s.y) / 4.0);
        dx += c * (a * (1.0 + b * s.y) / 4.0);
        de += c * (b * (1.0 + a * s.x) / 4.0);
    }
    (Point3::from(pt), dx, de)
}

/// Residual of [`inverse_bilinear`], relative to the quadrilateral's longer diagonal,
/// below which Newton stops: well above the round-off of coordinates hundreds of
/// times the quadrilateral's size (flank parameters in mm on a 240 mm face gear), and
/// small enough that the weights are exact to about 1e-10.
pub const INVERSE_BILINEAR_RESIDUAL: f64 = 1e-12;

/// $(\xi, \eta)$ with $\sum_a N_a(\xi,\eta)\,c_a = x$ on a plane quadrilateral: Newton
/// from the centre until the residual is below [`INVERSE_BILINEAR_RESIDUAL`] times the
/// longer diagonal; `None` when it leaves $|\xi|, |\eta| \le 3$ or does not settle.
/// (A bound on the Newton step, 1e-13, could not be met on thin cells far from the
/// origin, whose round-off alone moves $(\xi, \eta)$ by more: Newton then gave up on
/// points well inside, at random.)
pub fn inverse_bilinear(c: &[Vector2<f64>; 4], x: &Vector2<f64>) -> Option<Vector2<f64>> {
    let size = (c[2] - c[0]).norm().max((c[3] - c[1]).norm());
    let mut s = Vector2::zeros();
    for _ in 0..30 {
        let (mut p, mut dx, mut de) = (Vector2::zeros(), Vector2::zeros(), Vector2::zeros());
        for (k, (a, b)) in CORNERS.iter().enumerate() {
            p += c[k] * ((1.0 + a * s.x) * (1.0 + b * s.y) / 4.0);
            dx += c[k] * (a * (1.0 + b * s.y) / 4.0);
            de += c[k] * (b * (1.0 + a * s.x) / 4.0);
        }
        if (p - x).norm() <= INVERSE_BILINEAR_RESIDUAL * size {
            return Some(s);
        }
        s -= Matrix2::from_columns(&[dx, de]).try_inverse()? * (p - x);
        if s.amax() > 3.0 {
            return None;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A wear-lattice cell (pinion face-width position in mm, roll angle in rad) where
    /// the old step bound made Newton give up at random: the point is inside, at
    /// about (-0.05, -0.11).
    #[test]
    fn a_thin_cell_far_from_the_origin_is_inverted() {
        let c = [
            Vector2::new(229.48387096774195, 0.23790605249731736),
            Vector2::new(231.09677419354838, 0.25953826485685993),
            Vector2::new(231.09677419354838, 0.2763950446090913),
            Vector2::new(229.48387096774195, 0.25618914475811133),
        ];
        let x = Vector2::new(230.25, 0.2560108669992771);
        let s = inverse_bilinear(&c, &x).expect("inside");
        assert!(
            (s.x + 0.05).abs() < 1e-6 && (s.y + 0.1106).abs() < 1e-3,
            "{s}"
        );
        let x3 = c.map(|v| Point3::new(v.x, v.y, 0.0));
        let back = point_and_tangents(&x3, &s).0;
        assert!((Vector2::new(back.x, back.y) - x).norm() < 1e-11);
    }

    #[test]
    fn inverse_recovers_reference_coordinates_of_a_skewed_quad() {
        let c = [
            Vector2::new(0.0, 0.0),
            Vector2::new(2.0, 0.1),
            Vector2::new(2.2, 1.3),
            Vector2::new(-0.2, 0.9),
        ];
        let s0 = Vector2::new(0.35, -0.6);
        let x3 = c.map(|v| Point3::new(v.x, v.y, 0.0));
        let (p, dx, de) = point_and_tangents(&x3, &s0);
        let s = inverse_bilinear(&c, &Vector2::new(p.x, p.y)).unwrap();
        assert!((s - s0).norm() < 1e-12);
        // The tangents against central differences.
        let h = 1e-6;
        let fd = |d: Vector2<f64>| {
            (point_and_tangents(&x3, &(s0 + d)).0 - point_and_tangents(&x3, &(s0 - d)).0)
                / (2.0 * h)
        };
        assert!((fd(Vector2::new(h, 0.0)) - dx).norm() < 1e-9);
        assert!((fd(Vector2::new(0.0, h)) - de).norm() < 1e-9);
    }
}
