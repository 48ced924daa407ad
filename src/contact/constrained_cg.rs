//! The discrete unilateral contact problem by the constrained conjugate gradient of
//! Polonsky & Keer, polished by an exact solve on its active set.
//!
//! The problem, its KKT residual and the equality solve on a set are in
//! [`super::problem`].
//!
//! ## Scaling to the total-load form
//! With $x_i = h_i F_i$ (N mm), $K = D^{-1} A D^{-1}$, $D = \mathrm{diag}(h)$, and
//! $q_i = g^0_i / h_i$, the problem is Polonsky & Keer's: $x \ge 0$, $\sum x_i = T$,
//! $s_i = q_i + (Kx)_i$, $s_i - \theta \ge 0$ with equality where $x_i > 0$. The loaded
//! gap is $g_i = h_i (s_i - \theta)$. $K$ is never formed: $Kx = D^{-1}A(D^{-1}x)$.
//!
//! ## Constrained conjugate gradient (I. A. Polonsky, L. M. Keer, "A numerical method for
//! solving rough contact problems based on the multi-level multi-summation and conjugate
//! gradient techniques", Wear 231 (1999) 206-219, section 3)
//! Start from the uniform $x_i = T/m$, $\delta = 0$, $G_{old} = 1$. Each iteration, with
//! $I_c = \{i: x_i > 0\}$ and $N_c = |I_c|$:
//! 1. $s = q + Kx$, $\theta = \frac{1}{N_c}\sum_{I_c} s_i$, $r_i = s_i - \theta$;
//! 2. $G = \sum_{I_c} r_i^2$; search direction $t_i = r_i + \delta (G/G_{old})\, t_i$ on
//!    $I_c$, $t_i = 0$ elsewhere; $G_{old} = G$;
//! 3. $v = Kt$, minus its mean over $I_c$; step $\tau = \sum_{I_c} r_i t_i / \sum_{I_c} v_i t_i$;
//! 4. $x_i \leftarrow x_i - \tau t_i$ on $I_c$, negative $x_i$ set to 0;
//! 5. $I_{ol} = \{i: x_i = 0,\ r_i < 0\}$ (penetrated open points): if empty, $\delta = 1$
//!    (keep conjugating); else $\delta = 0$ (restart) and $x_i \leftarrow -\tau r_i$ on
//!    $I_{ol}$;
//! 6. rescale $x \leftarrow x\, T / \sum_i x_i$.
//!
//! The iteration stops when the KKT residual (below) of the current iterate is at most
//! [`CgOptions::tolerance`]. Each iteration costs two products with $A$; the solver holds
//! $O(m)$ numbers besides $A$.
//!
//! ## Polish (block principal pivoting)
//! The converged iterate fixes the active set $S = \{i: F_i > 0\}$; the equality problem
//! on it,
//! $$\begin{bmatrix} A_{SS} & -h_S \\ h_S^\top & 0\end{bmatrix}
//!   \begin{bmatrix} F_S \\ \theta\end{bmatrix} = \begin{bmatrix} -g^0_S \\ T\end{bmatrix},$$
//! is solved exactly through the Cholesky factor of $A_{SS}$ and the Schur complement:
//! $y_1 = A_{SS}^{-1}h_S$, $y_2 = -A_{SS}^{-1}g^0_S$,
//! $\theta = (T - h_S^\top y_2)/(h_S^\top y_1)$, $F_S = y_2 + \theta y_1$. Points of $S$
//! with a negative force leave and open points penetrated by more than
//! `tolerance` $\cdot \max_i|(AF)_i|$ join (the block pivoting of Júdice & Pires,
//! Comput. Oper. Res. 21 (1994) 587-596), for at most [`POLISH_ROUNDS`] rounds, until
//! every condition holds. The factorisation is dense in $|S|$ ($8|S|^2$ bytes, $|S|^3/3$
//! flops, sequential). If it does not settle, the CG iterate is returned with its
//! forces rescaled to the exact moment, and its residual reported.
//!
//! ## Warm start ([`solve_constrained_cg_from`])
//! From the forces of a neighbouring problem (the same grid one wear stage earlier),
//! the polish runs first from their support: when it settles, its answer satisfies
//! every condition above, which the problem's one solution alone does, so it is the
//! cold start's answer (the same final set gives the same equality solve, to the
//! bit) without the CG. If it does not settle, the CG starts from those forces,
//! rescaled to the moment, instead of the uniform start.
//!
//! ## Determinism
//! As [`super::problem`]: sequential sums, thread-count independent products.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::{factor, solve};
use faer::{Conj, Mat, Par};
use nalgebra::DMatrix;

use super::problem::{
    ContactProblem, ContactSolution, ContactSolveError, bordered_solution, finish, first_to_touch,
    kkt_residual, loaded_gaps, max_abs, symmetric_matvec, validate_problem,
};

/// Maximum number of exact solves of the polish.
pub const POLISH_ROUNDS: usize = 12;

/// Options of [`solve_constrained_cg`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CgOptions {
    /// Stop the CG when the KKT residual (module doc, dimensionless) is at most this; also
    /// the penetration accepted at open points by the polish, relative to the largest
    /// elastic displacement.
    pub tolerance: f64,
    /// Maximum number of CG iterations.
    pub max_iterations: usize,
}

impl Default for CgOptions {
    /// `tolerance = 1e-8`: the gap violations are then below 1e-8 of the largest elastic
    /// displacement (a nanometre per 0.1 mm), well past where the active set stops
    /// changing, so the polish that follows starts from the right set and makes the
    /// answer exact; tighter values only cost iterations the polish makes unnecessary.
    /// `max_iterations = 2000`: far above what the CG needs on contact problems (4–34
    /// iterations on the tests' random problems, the flat punch and the Hertz sphere up to
    /// 6561 points); the cap stops a non-SPD or badly scaled input in bounded time (2000
    /// iterations of two products with a 10^4 x 10^4 matrix are about 8·10^11 flops).
    fn default() -> Self {
        Self {
            tolerance: 1e-8,
            max_iterations: 2000,
        }
    }
}

/// Checks the tolerance (positive and finite).
fn validate_options(options: &CgOptions) -> Result<(), ContactSolveError> {
    if !(options.tolerance.is_finite() && options.tolerance > 0.0) {
        return Err(ContactSolveError::InvalidOption {
            field: "tolerance",
            value: options.tolerance,
            reason: "must be positive and finite",
        });
    }
    Ok(())
}

/// Solves the contact problem of the module doc by Polonsky & Keer's constrained
/// conjugate gradient followed by an exact polish on its active set.
pub fn solve_constrained_cg(
    problem: &ContactProblem<'_>,
    options: &CgOptions,
) -> Result<ContactSolution, ContactSolveError> {
    validate_problem(problem)?;
    validate_options(options)?;
    run_cg(problem, options, CgState::new(problem))
}

/// [`solve_constrained_cg`] warm-started from the forces `start`, one per point (module
/// doc, "Warm start"): the polish from their support, else the CG from them.
pub fn solve_constrained_cg_from(
    problem: &ContactProblem<'_>,
    options: &CgOptions,
    start: &[f64],
) -> Result<ContactSolution, ContactSolveError> {
    validate_problem(problem)?;
    validate_options(options)?;
    if start.len() != problem.gaps.len() || !start.iter().all(|f| f.is_finite()) {
        return Err(ContactSolveError::InvalidOption {
            field: "start",
            value: start.len() as f64,
            reason: "one finite force per point is needed",
        });
    }
    if start.iter().any(|&f| f > 0.0) {
        let mut ax = vec![0.0; start.len()];
        symmetric_matvec(problem.compliance, start, &mut ax);
        if let Some(solution) = polish(problem, start, options.tolerance * max_abs(&ax), 0) {
            return Ok(solution);
        }
    }
    let mut cg = CgState::new(problem);
    cg.start_from(start);
    run_cg(problem, options, cg)
}

/// The CG iterations from `cg`, then the polish.
fn run_cg(
    problem: &ContactProblem<'_>,
    options: &CgOptions,
    mut cg: CgState,
) -> Result<ContactSolution, ContactSolveError> {
    let mut converged = false;
    let mut iterations = 0;
    loop {
        cg.residual_and_approach();
        if cg.kkt_residual() <= options.tolerance {
            converged = true;
            break;
        }
        if iterations == options.max_iterations {
            break;
        }
        iterations += 1;
        cg.search_direction();
        let Some(tau) = cg.step_length() else {
            break; // no descent left (converged to rounding, or A not SPD)
        };
        cg.update(tau);
    }
    polish_or_fall_back(problem, options, &cg, iterations, converged)
}

/// The CG iterate in $x = h F$ (module doc, "Constrained conjugate gradient") and its
/// work vectors.
struct CgState<'a> {
    a: &'a DMatrix<f64>,
    h: &'a [f64],
    moment: f64,
    /// Scaled unloaded gaps $q_i = g^0_i / h_i$.
    q: Vec<f64>,
    x: Vec<f64>,
    /// Search direction.
    t: Vec<f64>,
    /// $F = x / h$, then $t / h$.
    work: Vec<f64>,
    /// $A F$.
    ax: Vec<f64>,
    /// Scaled gaps $s = q + Kx$, then the residual $r = s - \theta$.
    s: Vec<f64>,
    /// $K t$.
    v: Vec<f64>,
    delta: f64,
    g_old: f64,
    /// $N_c$, the number of loaded points.
    count: usize,
    theta: f64,
}

impl<'a> CgState<'a> {
    /// The uniform start $x_i = T/m$, $\delta = 0$, $G_{old} = 1$.
    fn new(problem: &ContactProblem<'a>) -> Self {
        let &ContactProblem {
            compliance: a,
            gaps: g0,
            levers: h,
            moment,
        } = problem;
        let m = g0.len();
        Self {
            a,
            h,
            moment,
            q: (0..m).map(|i| g0[i] / h[i]).collect(),
            x: vec![moment / m as f64; m],
            t: vec![0.0; m],
            work: vec![0.0; m],
            ax: vec![0.0; m],
            s: vec![0.0; m],
            v: vec![0.0; m],
            delta: 0.0,
            g_old: 1.0,
            count: 0,
            theta: 0.0,
        }
    }

    /// The start $x_i = h_i F_i$ from the forces `forces` (negative ones taken as 0),
    /// rescaled to the moment; the uniform start kept when they carry none.
    fn start_from(&mut self, forces: &[f64]) {
        let x: Vec<f64> = forces
            .iter()
            .zip(self.h)
            .map(|(f, h)| (h * f).max(0.0))
            .collect();
        let total: f64 = x.iter().sum();
        if total > 0.0 && total.is_finite() {
            let scale = self.moment / total;
            self.x = x.iter().map(|xi| xi * scale).collect();
        }
    }

    /// Step 1: the scaled gaps of the current iterate, the approach $\theta$ (their
    /// mean over the loaded points) and the residual $r = s - \theta$ (left in `s`).
    fn residual_and_approach(&mut self) {
        let (m, h, x, s) = (self.x.len(), self.h, &self.x, &mut self.s);
        for i in 0..m {
            self.work[i] = x[i] / h[i];
        }
        symmetric_matvec(self.a, &self.work, &mut self.ax);
        let (mut sum, mut count) = (0.0, 0usize);
        for i in 0..m {
            s[i] = self.q[i] + self.ax[i] / h[i];
            if x[i] > 0.0 {
                sum += s[i];
                count += 1;
            }
        }
        let theta = sum / count as f64;
        for si in s.iter_mut() {
            *si -= theta; // s is now the residual r = g / h
        }
        self.count = count;
        self.theta = theta;
    }

    /// The KKT residual of the current iterate (module doc).
    fn kkt_residual(&self) -> f64 {
        kkt_residual(&self.x, &self.s, self.h, &self.ax, self.moment)
    }

    /// Step 2: the search direction $t_i = r_i + \delta (G/G_{old})\, t_i$ on the
    /// loaded points, 0 elsewhere.
    fn search_direction(&mut self) {
        let (m, x, s) = (self.x.len(), &self.x, &self.s);
        let g: f64 = (0..m).filter(|&i| x[i] > 0.0).map(|i| s[i] * s[i]).sum();
        let beta = self.delta * g / self.g_old;
        for i in 0..m {
            self.t[i] = if x[i] > 0.0 {
                s[i] + beta * self.t[i]
            } else {
                0.0
            };
        }
        self.g_old = g;
    }

    /// Step 3: the step length $\tau = \sum r_i t_i / \sum v_i t_i$ over the loaded
    /// points, $v = Kt$ minus its mean there; `None` when there is no descent.
    fn step_length(&mut self) -> Option<f64> {
        let (m, h, x, t, v) = (self.x.len(), self.h, &self.x, &self.t, &mut self.v);
        for i in 0..m {
            self.work[i] = t[i] / h[i];
        }
        symmetric_matvec(self.a, &self.work, v);
        let mut v_mean = 0.0;
        for i in 0..m {
            v[i] /= h[i];
            if x[i] > 0.0 {
                v_mean += v[i];
            }
        }
        v_mean /= self.count as f64;
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..m {
            if x[i] > 0.0 {
                num += self.s[i] * t[i];
                den += (v[i] - v_mean) * t[i];
            }
        }
        if !(den > 0.0 && num.is_finite()) {
            return None;
        }
        Some(num / den)
    }

    /// Steps 4 to 6: the update projected on $x \ge 0$, the penetrated open points
    /// reactivated (restarting the conjugation), and the moment balance.
    fn update(&mut self, tau: f64) {
        let (m, x, s, t) = (self.x.len(), &mut self.x, &self.s, &self.t);
        for i in 0..m {
            if x[i] > 0.0 {
                x[i] = (x[i] - tau * t[i]).max(0.0);
            }
        }
        let mut overlap = false;
        for i in 0..m {
            if x[i] == 0.0 && s[i] < 0.0 {
                x[i] = -tau * s[i];
                overlap = true;
            }
        }
        self.delta = if overlap { 0.0 } else { 1.0 };
        let total: f64 = x.iter().sum();
        if total > 0.0 {
            let scale = self.moment / total;
            x.iter_mut().for_each(|xi| *xi *= scale);
        } else {
            // Everything released: restart from the first point to touch.
            let first = first_to_touch(&self.q);
            x[first] = self.moment;
            self.delta = 0.0;
        }
    }
}

/// The exact polish from the CG iterate's support; if it does not settle, the
/// converged CG iterate with its moment made exact, else
/// [`ContactSolveError::NoConvergence`].
fn polish_or_fall_back(
    problem: &ContactProblem<'_>,
    options: &CgOptions,
    cg: &CgState,
    iterations: usize,
    converged: bool,
) -> Result<ContactSolution, ContactSolveError> {
    let (h, moment, x) = (cg.h, cg.moment, &cg.x);
    let m = x.len();
    let forces: Vec<f64> = (0..m).map(|i| x[i] / h[i]).collect();
    let cg_residual = cg.kkt_residual();
    let displacement_scale = max_abs(&cg.ax);
    if let Some(solution) = polish(
        problem,
        &forces,
        options.tolerance * displacement_scale,
        iterations,
    ) {
        return Ok(solution);
    }
    if !converged {
        return Err(ContactSolveError::NoConvergence {
            iterations,
            residual: cg_residual,
        });
    }
    // Fallback: the CG answer with the moment made exact.
    let mut forces = forces;
    let total: f64 = (0..m).map(|i| h[i] * forces[i]).sum();
    let scale = moment / total;
    forces.iter_mut().for_each(|f| *f *= scale);
    Ok(finish(problem, forces, cg.theta, iterations))
}

/// Block principal pivoting from the support of `forces`; `None` if it does not settle.
fn polish(
    problem: &ContactProblem<'_>,
    forces: &[f64],
    gap_tol: f64,
    iterations: usize,
) -> Option<ContactSolution> {
    let &ContactProblem {
        compliance: a,
        gaps: g0,
        levers: h,
        moment,
    } = problem;
    let m = g0.len();
    let mut in_set: Vec<bool> = forces.iter().map(|f| *f > 0.0).collect();
    let mut f = vec![0.0; m];
    let mut gaps = vec![0.0; m];
    for _ in 0..POLISH_ROUNDS {
        let set: Vec<usize> = (0..m).filter(|&i| in_set[i]).collect();
        if set.is_empty() {
            return None;
        }
        let (fs, theta) = equality_solve(a, g0, h, moment, &set)?;
        f.iter_mut().for_each(|v| *v = 0.0);
        for (p, &i) in set.iter().enumerate() {
            f[i] = fs[p];
        }
        loaded_gaps(a, g0, h, &f, theta, &mut gaps);
        let mut changed = false;
        for i in 0..m {
            if in_set[i] && f[i] < 0.0 {
                in_set[i] = false;
                changed = true;
            } else if !in_set[i] && gaps[i] < -gap_tol {
                in_set[i] = true;
                changed = true;
            }
        }
        if !changed {
            return Some(finish(problem, f, theta, iterations));
        }
    }
    None
}

/// Exact solution of the equality problem on `set` (module doc), `None` if $A_{SS}$ is
/// not positive definite or the result is not finite.
fn equality_solve(
    a: &DMatrix<f64>,
    g0: &[f64],
    h: &[f64],
    moment: f64,
    set: &[usize],
) -> Option<(Vec<f64>, f64)> {
    let n = set.len();
    let par = Par::Seq;
    let mut l = Mat::<f64>::from_fn(n, n, |p, q| a[(set[p], set[q])]);
    let mut mem = MemBuffer::try_new(factor::cholesky_in_place_scratch::<f64>(
        n,
        par,
        Default::default(),
    ))
    .ok()?;
    factor::cholesky_in_place(
        l.as_mut(),
        Default::default(),
        par,
        MemStack::new(&mut mem),
        Default::default(),
    )
    .ok()?;
    let mut rhs = Mat::<f64>::from_fn(n, 2, |p, c| if c == 0 { h[set[p]] } else { -g0[set[p]] });
    let mut mem = MemBuffer::try_new(solve::solve_in_place_scratch::<f64>(n, 2, par)).ok()?;
    solve::solve_in_place_with_conj(
        l.as_ref(),
        Conj::No,
        rhs.as_mut(),
        par,
        MemStack::new(&mut mem),
    );
    let y1: Vec<f64> = (0..n).map(|p| rhs[(p, 0)]).collect();
    let y2: Vec<f64> = (0..n).map(|p| rhs[(p, 1)]).collect();
    bordered_solution(set, h, &y1, &y2, moment)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{ActiveSetOptions, solve_active_set};

    /// xorshift64*: a reproducible stream of uniform numbers in [0, 1).
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
        }
        fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
    }

    struct Random {
        a: DMatrix<f64>,
        g0: Vec<f64>,
        h: Vec<f64>,
        moment: f64,
    }

    /// A random SPD problem: either a dense random Gram matrix or a positive
    /// exponential kernel over random points in the plane (like a compliance), both
    /// about 1e-4 mm/N; gaps in [-lo, hi] mm; levers 20..40 mm.
    fn random_problem(rng: &mut Rng, m: usize, kind: usize) -> Random {
        let a = if kind.is_multiple_of(2) {
            let b = DMatrix::from_fn(m, m, |_, _| rng.range(-1.0, 1.0));
            (&b * b.transpose() / m as f64 + DMatrix::identity(m, m) * 0.3) * 1e-4
        } else {
            let p: Vec<(f64, f64)> = (0..m).map(|_| (rng.next(), rng.next())).collect();
            let len = rng.range(0.1, 0.5);
            DMatrix::from_fn(m, m, |i, j| {
                let d = (p[i].0 - p[j].0).hypot(p[i].1 - p[j].1);
                1e-4 * ((-d / len).exp() + if i == j { 0.05 } else { 0.0 })
            })
        };
        // kind / 2: 0 no interference, 1 some interference.
        let lo = if (kind / 2) % 2 == 1 { -0.002 } else { 0.0 };
        let g0 = (0..m).map(|_| rng.range(lo, 0.01)).collect();
        let h = (0..m).map(|_| rng.range(20.0, 40.0)).collect();
        let moment = rng.range(5e3, 5e4);
        Random { a, g0, h, moment }
    }

    fn check_kkt(p: &ContactProblem<'_>, s: &ContactSolution) {
        let m = p.gaps.len();
        let moment: f64 = (0..m).map(|i| p.levers[i] * s.forces[i]).sum();
        crate::assert_near!(moment, p.moment, rel = 1e-10);
        let fmax = s.forces.iter().fold(0.0f64, |a, b| a.max(*b));
        let wmax = (p.compliance * DVectorF::from_column_slice(&s.forces)).amax();
        for i in 0..m {
            assert!(s.forces[i] >= 0.0, "F[{i}] = {}", s.forces[i]);
            assert!(s.gaps[i] >= -1e-10 * wmax, "g[{i}] = {}", s.gaps[i]);
            assert!(
                (s.forces[i] * s.gaps[i]).abs() <= 1e-10 * fmax * wmax,
                "F g [{i}] = {}",
                s.forces[i] * s.gaps[i]
            );
        }
        assert!(s.residual < 1e-10, "residual {}", s.residual);
    }

    type DVectorF = nalgebra::DVector<f64>;

    #[test]
    fn warm_starts_give_the_cold_answer() {
        // Each random problem is solved cold, then again with its gaps worn by up to
        // 0.5 um (a wear stage): warm from the cold answer of the unworn problem, from a
        // poor start (all the load on the last point), and cold; all three must agree
        // with the primal active-set method on the worn problem.
        let mut rng = Rng(0x2f6b_1d3a_95c4_e807);
        let (mut polished, mut fell_back) = (0, 0);
        for case in 0..16 {
            let m = 8 + (case * 52) / 15;
            let r = random_problem(&mut rng, m, 2 + case % 2);
            let p = ContactProblem {
                compliance: &r.a,
                gaps: &r.g0,
                levers: &r.h,
                moment: r.moment,
            };
            let options = CgOptions::default();
            let before = solve_constrained_cg(&p, &options).unwrap();
            let again = solve_constrained_cg_from(&p, &options, &before.forces).unwrap();
            assert_eq!(again.forces, before.forces, "case {case}: the same problem");
            let worn: Vec<f64> = r.g0.iter().map(|g| g + rng.range(0.0, 5e-4)).collect();
            let q = ContactProblem { gaps: &worn, ..p };
            let cold = solve_constrained_cg(&q, &options).unwrap();
            let mut poor = vec![0.0; m];
            poor[m - 1] = 1.0;
            let reference = solve_active_set(
                &q,
                &ActiveSetOptions {
                    gap_tolerance: 1e-14,
                },
            )
            .unwrap();
            let fmax = reference.forces.iter().fold(0.0f64, |a, b| a.max(*b));
            for start in [&before.forces, &poor] {
                let warm = solve_constrained_cg_from(&q, &options, start).unwrap();
                check_kkt(&q, &warm);
                if warm.iterations == 0 {
                    polished += 1;
                } else {
                    fell_back += 1;
                }
                for i in 0..m {
                    crate::assert_near!(warm.forces[i], cold.forces[i], 1e-12 * fmax);
                    crate::assert_near!(warm.forces[i], reference.forces[i], 1e-8 * fmax);
                }
                crate::assert_near!(warm.theta, reference.theta, rel = 1e-8);
            }
        }
        eprintln!("{polished} warm solves settled by the polish, {fell_back} ran the CG");
        assert!(
            polished >= 8,
            "only {polished} warm starts settled by the polish"
        );
        let bad = ContactProblem {
            compliance: &DMatrix::identity(2, 2),
            gaps: &[0.0, 0.0],
            levers: &[1.0, 1.0],
            moment: 1.0,
        };
        let err = solve_constrained_cg_from(&bad, &CgOptions::default(), &[1.0]).unwrap_err();
        assert!(err.to_string().contains("start"), "{err}");
    }

    #[test]
    fn random_problems_match_the_primal_active_set_method() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let mut open_seen = 0;
        for case in 0..24 {
            let m = 5 + (case * 55) / 23; // 5 ..= 60
            let r = random_problem(&mut rng, m, case % 4);
            let p = ContactProblem {
                compliance: &r.a,
                gaps: &r.g0,
                levers: &r.h,
                moment: r.moment,
            };
            let s = solve_constrained_cg(&p, &CgOptions::default()).unwrap();
            check_kkt(&p, &s);
            let reference = solve_active_set(
                &p,
                &ActiveSetOptions {
                    gap_tolerance: 1e-14,
                },
            )
            .unwrap();
            let fmax = reference.forces.iter().fold(0.0f64, |a, b| a.max(*b));
            let worst = (0..m)
                .map(|i| (s.forces[i] - reference.forces[i]).abs() / fmax)
                .fold(0.0f64, f64::max);
            eprintln!(
                "case {case}: m = {m}, {} active, {} CG iterations, forces within {worst:.1e} \
                 of the largest, theta within {:.1e}",
                s.active(),
                s.iterations,
                (s.theta - reference.theta).abs() / reference.theta.abs()
            );
            for i in 0..m {
                crate::assert_near!(s.forces[i], reference.forces[i], 1e-8 * fmax);
            }
            crate::assert_near!(s.theta, reference.theta, rel = 1e-8);
            assert_eq!(s.active(), reference.active(), "case {case}");
            if s.active() < m {
                open_seen += 1;
            }
        }
        assert!(open_seen >= 12, "only {open_seen} cases with open points");
    }

    #[test]
    fn interference_everywhere_loads_every_point() {
        // Uniform interference, uncoupled equal springs, unit levers: F = T/m each and
        // theta = c T/m - g0... g = g0 - theta + c F = 0 gives theta = g0 + c T/m.
        let m = 8;
        let c = 1e-3;
        let a = DMatrix::identity(m, m) * c;
        let (g0, h) = (vec![-0.01; m], vec![1.0; m]);
        let p = ContactProblem {
            compliance: &a,
            gaps: &g0,
            levers: &h,
            moment: 80.0,
        };
        let s = solve_constrained_cg(&p, &CgOptions::default()).unwrap();
        for f in &s.forces {
            crate::assert_near!(*f, 10.0, rel = 1e-13);
        }
        crate::assert_near!(s.theta, -0.01 + c * 10.0, 1e-15);
    }

    #[test]
    fn result_does_not_depend_on_the_thread_count() {
        let mut rng = Rng(42);
        let r = random_problem(&mut rng, 300, 3);
        let p = ContactProblem {
            compliance: &r.a,
            gaps: &r.g0,
            levers: &r.h,
            moment: r.moment,
        };
        let run = |threads: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| solve_constrained_cg(&p, &CgOptions::default()).unwrap())
        };
        let one = run(1);
        assert_eq!(one, run(2));
        assert_eq!(one, run(3));
    }

    #[test]
    fn bad_inputs_name_the_field() {
        let a = DMatrix::identity(2, 2) * 1e-3;
        let (g0, h) = ([0.0, 0.01], [1.0, 1.0]);
        let p = ContactProblem {
            compliance: &a,
            gaps: &g0,
            levers: &h,
            moment: 10.0,
        };
        let opt = CgOptions::default();
        for moment in [0.0, -5.0, f64::NAN, f64::INFINITY] {
            let err = solve_constrained_cg(&ContactProblem { moment, ..p }, &opt).unwrap_err();
            assert!(
                matches!(err, ContactSolveError::InvalidMoment { value } if value.to_bits() == moment.to_bits()),
                "{err:?}"
            );
            assert!(err.to_string().contains("`moment`"), "{err}");
        }
        for bad in [0.0, -2.0, f64::NAN] {
            let levers = [1.0, bad];
            let err = solve_constrained_cg(
                &ContactProblem {
                    levers: &levers,
                    ..p
                },
                &opt,
            )
            .unwrap_err();
            assert!(
                matches!(
                    err,
                    ContactSolveError::InvalidEntry {
                        field: "levers",
                        index: 1,
                        ..
                    }
                ),
                "{err:?}"
            );
            assert!(err.to_string().contains("`levers`[1]"), "{err}");
        }
        let short = [1.0];
        let err = solve_constrained_cg(
            &ContactProblem {
                levers: &short,
                ..p
            },
            &opt,
        )
        .unwrap_err();
        assert_eq!(
            err,
            ContactSolveError::SizeMismatch {
                field: "levers",
                expected: 2,
                found: 1
            }
        );
        let big = DMatrix::identity(3, 3);
        let err = solve_constrained_cg(
            &ContactProblem {
                compliance: &big,
                ..p
            },
            &opt,
        )
        .unwrap_err();
        assert!(err.to_string().contains("compliance rows"), "{err}");
        let err = solve_constrained_cg(
            &p,
            &CgOptions {
                tolerance: 0.0,
                ..opt
            },
        )
        .unwrap_err();
        assert!(err.to_string().contains("`tolerance`"), "{err}");
    }

    #[test]
    fn indefinite_compliance_is_reported_as_no_convergence() {
        // Not positive definite: the CG finds no descent from the uniform start (whose
        // gaps differ), and the Cholesky of the polish fails.
        let a = DMatrix::from_row_slice(2, 2, &[1e-3, 2e-3, 2e-3, 1e-3]);
        let (g0, h) = ([0.0, 0.001], [1.0, 1.0]);
        let p = ContactProblem {
            compliance: &a,
            gaps: &g0,
            levers: &h,
            moment: 10.0,
        };
        let err = solve_constrained_cg(
            &p,
            &CgOptions {
                tolerance: 1e-12,
                max_iterations: 5,
            },
        );
        match err {
            Err(ContactSolveError::NoConvergence {
                iterations,
                residual,
            }) => {
                assert!(
                    iterations <= 5 && residual.is_finite(),
                    "{iterations} {residual}"
                );
            }
            other => panic!("{other:?}"),
        }
    }
}
