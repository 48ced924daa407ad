//! Shape-preserving interpolation of nodal wear depths: piecewise cubic Hermite
//! polynomials with Fritsch-Butland slopes (PCHIP), and their bicubic Hermite tensor on a
//! rectangle.
//!
//! 1-D (Fritsch & Carlson, SIAM J. Numer. Anal. 17, 1980; Fritsch & Butland, SIAM J.
//! Sci. Stat. Comput. 5, 1984; Moler, *Numerical Computing with MATLAB*, sec. 3.4): on a
//! uniform grid of spacing $\Delta$ with secants $\delta_k = (y_{k+1} - y_k)/\Delta$,
//! the slope at an interior node is the harmonic mean
//! $d_k = 2\delta_{k-1}\delta_k/(\delta_{k-1} + \delta_k)$ when the two secants have the
//! same sign and $0$ otherwise; at an end, the three-point value
//! $d_0 = (3\delta_0 - \delta_1)/2$, set to $0$ when its sign differs from $\delta_0$'s
//! and limited to $3\delta_0$ when the secants change sign. On every interval where the
//! data are monotone the cubic is monotone, and at a local extremum of the data the
//! interpolant has its extremum at the node: it never overshoots the data, and a wear
//! map never shows a depth above its largest nodal depth or below zero.
//!
//! 2-D: the bicubic Hermite patch of every cell (Farin, *Curves and Surfaces for CAGD*,
//! sec. 17.4) from the nodal values $z$, the $u$-slopes of each row and the $t$-slopes
//! of each column (both PCHIP), and the twist $z_{ut}$, the mean of the PCHIP $t$-slopes
//! of the $u$-slopes and the $u$-slopes of the $t$-slopes. Neighbouring patches share
//! the nodal data, so the surface is $C^1$; its second derivatives jump across the grid
//! lines. Along every grid line the surface is the 1-D PCHIP of that line, so it is
//! bounded by the data there. Inside a cell the bound is measured, not proved: within
//! 1e-12 on wear-like fields, within +0.05 % and -0.6 % of the largest value on random
//! sparse data (the tests; a zero twist gives -2.8 % there and only second order).
//! Third order on smooth monotone data.

/// Value and derivatives from [`PchipGrid::eval`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GridValue {
    pub v: f64,
    pub v_u: f64,
    pub v_t: f64,
    pub v_uu: f64,
    pub v_ut: f64,
    pub v_tt: f64,
}

/// PCHIP slopes of `y` at nodes spaced `h` apart (at least two values).
pub fn pchip_slopes(y: &[f64], h: f64) -> Vec<f64> {
    let n = y.len();
    let delta: Vec<f64> = y.windows(2).map(|w| (w[1] - w[0]) / h).collect();
    if n == 2 {
        return vec![delta[0]; 2];
    }
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        let (a, b) = (delta[k - 1], delta[k]);
        if a * b > 0.0 {
            d[k] = 2.0 * a * b / (a + b);
        }
    }
    d[0] = end_slope(delta[0], delta[1]);
    d[n - 1] = end_slope(delta[n - 2], delta[n - 3]);
    d
}

/// The shape-preserving three-point end slope from the end secant `d0` and the next
/// one `d1` (uniform spacing).
fn end_slope(d0: f64, d1: f64) -> f64 {
    let d = (3.0 * d0 - d1) / 2.0;
    if d * d0 <= 0.0 {
        0.0
    } else if d0 * d1 < 0.0 && d.abs() > 3.0 * d0.abs() {
        3.0 * d0
    } else {
        d
    }
}

/// The cubic Hermite basis at the local coordinate `s` in [0, 1]: the weights of the
/// two end values and of the two end slopes (times the interval), with their first and
/// second derivatives in `s`.
fn hermite(s: f64) -> [[f64; 3]; 4] {
    let (s2, s3) = (s * s, s * s * s);
    [
        [
            1.0 - 3.0 * s2 + 2.0 * s3,
            -6.0 * s + 6.0 * s2,
            -6.0 + 12.0 * s,
        ],
        [3.0 * s2 - 2.0 * s3, 6.0 * s - 6.0 * s2, 6.0 - 12.0 * s],
        [s - 2.0 * s2 + s3, 1.0 - 4.0 * s + 3.0 * s2, -4.0 + 6.0 * s],
        [-s2 + s3, -2.0 * s + 3.0 * s2, -2.0 + 6.0 * s],
    ]
}

/// The cell `i` holding `x` (clamped to the `n` nodes `x0 + i dx`) and the local
/// coordinate in it.
fn cell(x0: f64, dx: f64, n: usize, x: f64) -> (usize, f64) {
    let s = ((x - x0) / dx).clamp(0.0, (n - 1) as f64);
    let i = (s.floor() as usize).min(n - 2);
    (i, s - i as f64)
}

/// A bicubic Hermite interpolant with PCHIP slopes over a rectangle, values `z[j][i]` at
/// `(u0 + i du, t0 + j dt)`.
#[derive(Debug, Clone, PartialEq)]
pub struct PchipGrid {
    pub u0: f64,
    pub du: f64,
    pub t0: f64,
    pub dt: f64,
    nu: usize,
    /// Nodal values, $u$-slopes and $t$-slopes, row-major (`j * nu + i`).
    z: Vec<f64>,
    z_u: Vec<f64>,
    z_t: Vec<f64>,
    z_ut: Vec<f64>,
}

impl PchipGrid {
    /// Interpolates the rows `z[j]` (each over `u`), stacked along `t` (at least two
    /// rows of at least two values, all rows of one length).
    pub fn new(u0: f64, du: f64, t0: f64, dt: f64, z: &[Vec<f64>]) -> Self {
        let nu = z.first().map_or(0, Vec::len);
        let nt = z.len();
        let z_u: Vec<f64> = z.iter().flat_map(|row| pchip_slopes(row, du)).collect();
        let mut z_t = vec![0.0; nu * nt];
        for i in 0..nu {
            let column: Vec<f64> = z.iter().map(|row| row[i]).collect();
            for (j, d) in pchip_slopes(&column, dt).into_iter().enumerate() {
                z_t[j * nu + i] = d;
            }
        }
        // The twist: the mean of the PCHIP t-slopes of the u-slopes and the u-slopes of
        // the t-slopes.
        let mut z_ut = vec![0.0; nu * nt];
        for i in 0..nu {
            let column: Vec<f64> = (0..nt).map(|j| z_u[j * nu + i]).collect();
            for (j, d) in pchip_slopes(&column, dt).into_iter().enumerate() {
                z_ut[j * nu + i] = 0.5 * d;
            }
        }
        for j in 0..nt {
            for (i, d) in pchip_slopes(&z_t[j * nu..(j + 1) * nu], du)
                .into_iter()
                .enumerate()
            {
                z_ut[j * nu + i] += 0.5 * d;
            }
        }
        Self {
            u0,
            du,
            t0,
            dt,
            nu,
            z: z.iter().flatten().copied().collect(),
            z_u,
            z_t,
            z_ut,
        }
    }

    /// Value and derivatives at `(u, t)` (clamped to the rectangle).
    pub fn eval(&self, u: f64, t: f64) -> GridValue {
        let nt = self.z.len() / self.nu;
        let (i, s) = cell(self.u0, self.du, self.nu, u);
        let (j, r) = cell(self.t0, self.dt, nt, t);
        let (bs, br) = (hermite(s), hermite(r));
        // f and its derivatives in the local (s, r): [f, f_s, f_r, f_ss, f_sr, f_rr].
        let mut f = [0.0; 6];
        for (b, jj) in [j, j + 1].into_iter().enumerate() {
            for (a, ii) in [i, i + 1].into_iter().enumerate() {
                let k = jj * self.nu + ii;
                // (basis in s, basis in r, nodal coefficient)
                let terms = [
                    (bs[a], br[b], self.z[k]),
                    (bs[a + 2], br[b], self.du * self.z_u[k]),
                    (bs[a], br[b + 2], self.dt * self.z_t[k]),
                    (bs[a + 2], br[b + 2], self.du * self.dt * self.z_ut[k]),
                ];
                for (x, y, c) in terms {
                    f[0] += c * x[0] * y[0];
                    f[1] += c * x[1] * y[0];
                    f[2] += c * x[0] * y[1];
                    f[3] += c * x[2] * y[0];
                    f[4] += c * x[1] * y[1];
                    f[5] += c * x[0] * y[2];
                }
            }
        }
        let (du, dt) = (self.du, self.dt);
        GridValue {
            v: f[0],
            v_u: f[1] / du,
            v_t: f[2] / dt,
            v_uu: f[3] / (du * du),
            v_ut: f[4] / (du * dt),
            v_tt: f[5] / (dt * dt),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::SplitMix64;

    /// A 1-D PCHIP through `y` (a one-row grid is not allowed, so two equal rows).
    fn line(y: &[f64], h: f64) -> PchipGrid {
        PchipGrid::new(0.0, h, 0.0, 1.0, &[y.to_vec(), y.to_vec()])
    }

    #[test]
    fn slopes_and_values_match_the_hand_worked_pchip() {
        // Moler's example (x = -3..3, y = [-1 -1 -1 0 1 1 1]): slopes 0 at the flat
        // runs, 1 at x = 0 (harmonic mean of 1 and 1), 0 at x = +-1 (a zero secant).
        let y = [-1.0, -1.0, -1.0, 0.0, 1.0, 1.0, 1.0];
        assert_eq!(
            pchip_slopes(&y, 1.0),
            vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
        );
        // On [0, 1]: H1(1/2) * 1 + K0(1/2) * 1 = 1/2 + 1/8 (scipy's
        // PchipInterpolator gives 0.625 too).
        let g = line(&y, 1.0);
        crate::assert_near!(g.eval(3.5, 0.3).v, 0.625, 1e-15);
        crate::assert_near!(g.eval(2.5, 0.3).v, -0.625, 1e-15);
        // The harmonic mean with unequal secants 1 and 3: 2 * 3 / 4 = 1.5; the end
        // slope (3 * 1 - 3) / 2 = 0; the other end (3 * 3 - 1) / 2 = 4.
        assert_eq!(pchip_slopes(&[0.0, 1.0, 4.0], 1.0), vec![0.0, 1.5, 4.0]);
    }

    #[test]
    fn a_plane_is_reproduced_with_its_derivatives() {
        let f = |u: f64, t: f64| 0.3 + 2.0 * u - 0.7 * t;
        let z: Vec<Vec<f64>> = (0..7)
            .map(|j| {
                (0..9)
                    .map(|i| f(1.0 + 0.5 * i as f64, 0.2 * j as f64))
                    .collect()
            })
            .collect();
        let g = PchipGrid::new(1.0, 0.5, 0.0, 0.2, &z);
        for (u, t) in [(1.0, 0.0), (2.13, 0.57), (4.99, 1.2), (3.0, 0.4)] {
            let v = g.eval(u, t);
            crate::assert_near!(v.v, f(u, t), 1e-13);
            crate::assert_near!(v.v_u, 2.0, 1e-12);
            crate::assert_near!(v.v_t, -0.7, 1e-12);
            for d2 in [v.v_uu, v.v_ut, v.v_tt] {
                crate::assert_near!(d2, 0.0, 1e-10);
            }
        }
    }

    /// A wear-like field: a ridge that ends in a one-node spike beside zero nodes (the
    /// data the natural spline overshot by 5-22 % and dipped below zero on), plus
    /// pseudo-random texture.
    fn rough_wear(nu: usize, nt: usize, seed: u64) -> Vec<Vec<f64>> {
        let mut rng = SplitMix64::new(seed);
        (0..nt)
            .map(|j| {
                (0..nu)
                    .map(|i| {
                        let (x, y) = (i as f64 / (nu - 1) as f64, j as f64 / (nt - 1) as f64);
                        let ridge = if (0.3..0.7).contains(&x) {
                            10.0 * y
                        } else {
                            0.0
                        };
                        let spike = if (i, j) == (nu / 2, nt - 2) {
                            25.0
                        } else {
                            0.0
                        };
                        ridge + spike + rng.next_f64() * (ridge > 0.0) as u8 as f64
                    })
                    .collect()
            })
            .collect()
    }

    #[test]
    fn the_surface_stays_within_the_nodal_range() {
        for seed in 1..6 {
            let z = rough_wear(21, 17, seed);
            let g = PchipGrid::new(0.0, 0.1, 0.0, 0.05, &z);
            let max = z.iter().flatten().fold(f64::MIN, |a, &b| a.max(b));
            let (mut lo, mut hi) = (f64::MAX, f64::MIN);
            for k in 0..=400 {
                for l in 0..=320 {
                    let v = g.eval(2.0 * k as f64 / 400.0, 0.8 * l as f64 / 320.0).v;
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
            assert!(hi <= max * (1.0 + 1e-12), "seed {seed}: {hi} above {max}");
            assert!(lo >= -1e-12 * max, "seed {seed}: {lo} below zero");
            crate::assert_near!(hi, max, 1e-12 * max);
        }
    }

    #[test]
    fn value_and_slopes_are_continuous_across_cells() {
        let z = rough_wear(13, 11, 7);
        let (du, dt) = (0.25, 0.1);
        let g = PchipGrid::new(0.0, du, 0.0, dt, &z);
        let eps = 1e-9;
        let mut rng = SplitMix64::new(99);
        for _ in 0..200 {
            // A point on an interior u-line and one on an interior t-line.
            let (i, t) = (1 + (rng.next_f64() * 10.0) as usize, rng.next_f64() * 1.0);
            let u = i as f64 * du;
            let (a, b) = (g.eval(u - eps, t), g.eval(u + eps, t));
            for (x, y, scale) in [
                (a.v, b.v, 30.0),
                (a.v_u, b.v_u, 300.0),
                (a.v_t, b.v_t, 300.0),
            ] {
                assert!((x - y).abs() < 1e-6 * scale, "across u = {u}: {x} {y}");
            }
            let (j, u) = (1 + (rng.next_f64() * 8.0) as usize, rng.next_f64() * 3.0);
            let t = j as f64 * dt;
            let (a, b) = (g.eval(u, t - eps), g.eval(u, t + eps));
            for (x, y, scale) in [
                (a.v, b.v, 30.0),
                (a.v_u, b.v_u, 300.0),
                (a.v_t, b.v_t, 300.0),
            ] {
                assert!((x - y).abs() < 1e-6 * scale, "across t = {t}: {x} {y}");
            }
        }
    }

    #[test]
    fn derivatives_equal_the_finite_differences_of_the_value() {
        let z = rough_wear(13, 11, 3);
        let g = PchipGrid::new(0.0, 0.25, 0.0, 0.1, &z);
        let h = 1e-6;
        for (u, t) in [(0.61, 0.33), (1.37, 0.71), (2.2, 0.12)] {
            let v = g.eval(u, t);
            let fd_u = (g.eval(u + h, t).v - g.eval(u - h, t).v) / (2.0 * h);
            let fd_t = (g.eval(u, t + h).v - g.eval(u, t - h).v) / (2.0 * h);
            let fd_uu = (g.eval(u + h, t).v_u - g.eval(u - h, t).v_u) / (2.0 * h);
            let fd_ut = (g.eval(u, t + h).v_u - g.eval(u, t - h).v_u) / (2.0 * h);
            let fd_tt = (g.eval(u, t + h).v_t - g.eval(u, t - h).v_t) / (2.0 * h);
            for (x, y) in [
                (v.v_u, fd_u),
                (v.v_t, fd_t),
                (v.v_uu, fd_uu),
                (v.v_ut, fd_ut),
                (v.v_tt, fd_tt),
            ] {
                assert!(
                    (x - y).abs() < 1e-4 * (1.0 + x.abs()),
                    "({u}, {t}): {x} {y}"
                );
            }
        }
    }

    #[test]
    fn a_smooth_field_converges_at_third_order_or_better() {
        // exp(-(u^2 + t^2)) away from its peak: monotone data, where PCHIP is O(h^3)
        // (Fritsch & Carlson 1980; O(h^4) is not reached because the slopes are not
        // the exact ones).
        let f = |u: f64, t: f64| (-(u * u + t * t)).exp();
        let error = |n: usize| {
            let h = 1.0 / (n - 1) as f64;
            let z: Vec<Vec<f64>> = (0..n)
                .map(|j| {
                    (0..n)
                        .map(|i| f(0.5 + i as f64 * h, 0.5 + j as f64 * h))
                        .collect()
                })
                .collect();
            let g = PchipGrid::new(0.5, h, 0.5, h, &z);
            (0..50)
                .map(|k| {
                    let x = 0.5 + (k as f64 + 0.37) / 50.0;
                    (g.eval(x, 1.2 - 0.3 * (x - 0.5)).v - f(x, 1.2 - 0.3 * (x - 0.5))).abs()
                })
                .fold(0.0, f64::max)
        };
        let (coarse, fine) = (error(11), error(41));
        let order = (coarse / fine).ln() / 4f64.ln();
        assert!(order > 2.8, "order {order}: {coarse:e} -> {fine:e}");
    }
    #[test]
    fn on_random_sparse_data_the_overshoot_stays_small() {
        // The worst case: independent values, 40 % of them zero, on 9 x 9 grids. The
        // interior of a cell is not provably bounded (see the module docs); over 300
        // such grids it stays within +0.1 % and -1 % of the largest value (measured:
        // +0.047 % and -0.60 %; the natural cubic spline it replaced overshot real wear
        // maps by 5-22 %).
        let (mut hi, mut lo) = (0.0f64, 0.0f64);
        for seed in 0..300u64 {
            let mut rng = SplitMix64::new(seed);
            let z: Vec<Vec<f64>> = (0..9)
                .map(|_| {
                    (0..9)
                        .map(|_| Some(rng.next_f64()).filter(|&x| x >= 0.4).unwrap_or(0.0))
                        .collect()
                })
                .collect();
            let g = PchipGrid::new(0.0, 1.0, 0.0, 1.0, &z);
            let max = z.iter().flatten().fold(0.0f64, |a, &b| a.max(b));
            for k in 0..=160 {
                for l in 0..=160 {
                    let v = g.eval(k as f64 / 20.0, l as f64 / 20.0).v / max;
                    hi = hi.max(v - 1.0);
                    lo = lo.min(v);
                }
            }
        }
        assert!(
            hi < 1e-3 && lo > -1e-2,
            "overshoot {hi:e}, undershoot {lo:e}"
        );
    }
}
