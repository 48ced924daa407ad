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

/// $(\xi, \eta)$ with $\sum_a N_a(\xi,\eta)\,c_a = x$ on a plane quadrilateral: Newton
/// from the centre; `None` when it leaves $|\xi|, |\eta| \le 3$ or does not settle.
pub fn inverse_bilinear(c: &[Vector2<f64>; 4], x: &Vector2<f64>) -> Option<Vector2<f64>> {
    let mut s = Vector2::zeros();
    for _ in 0..30 {
        let (mut p, mut dx, mut de) = (Vector2::zeros(), Vector2::zeros(), Vector2::zeros());
        for (k, (a, b)) in CORNERS.iter().enumerate() {
            p += c[k] * ((1.0 + a * s.x) * (1.0 + b * s.y) / 4.0);
            dx += c[k] * (a * (1.0 + b * s.y) / 4.0);
            de += c[k] * (b * (1.0 + a * s.x) / 4.0);
        }
        let step = Matrix2::from_columns(&[dx, de]).try_inverse()? * (p - x);
        s -= step;
        if s.amax() > 3.0 {
            return None;
        }
        if step.norm() < 1e-13 {
            return Some(s);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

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
