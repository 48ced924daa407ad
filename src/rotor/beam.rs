//! Timoshenko shaft element (Nelson, *J. Mech. Des.* 102, 1980; Nelson & McVaugh 1976),
//! uniform annular section, 2 nodes of 6 DOF.
//!
//! Node DOFs in the order [`X`], [`Y`], [`RX`], [`RY`], [`Z`], [`RZ`]: lateral
//! translations $x, y$, rotations $\theta_x, \theta_y$ about those axes, axial $z$
//! (the shaft axis) and torsion $\theta_z$. Right-handed: a bent shaft has
//! $\theta_y = \partial x/\partial z$ and $\theta_x = -\partial y/\partial z$. Each bending
//! plane is written in $(w, w')$ variables, $q_x = (x_1, \theta_{y1}, x_2, \theta_{y2})$,
//! $q_y = (y_1, -\theta_{x1}, y_2, -\theta_{x2})$, with the same plane matrices.
//!
//! With $\phi = 12 E I / (\kappa G A L^2)$ (shear), per plane:
//! - translational mass $\frac{\rho A L}{420 (1+\phi)^2}$ times
//!   $m_1 = 156 + 294\phi + 140\phi^2$, $m_2 = (22 + 38.5\phi + 17.5\phi^2) L$,
//!   $m_3 = 54 + 126\phi + 70\phi^2$, $m_4 = (13 + 31.5\phi + 17.5\phi^2) L$,
//!   $m_5 = (4 + 7\phi + 3.5\phi^2) L^2$, $m_6 = (3 + 7\phi + 3.5\phi^2) L^2$ in
//!   $\begin{bmatrix} m_1 & m_2 & m_3 & -m_4\\ & m_5 & m_4 & -m_6\\ && m_1 & -m_2\\
//!   \text{sym} &&& m_5\end{bmatrix}$;
//! - rotary inertia $R = \frac{\rho I}{30 L (1+\phi)^2}$ times
//!   $\begin{bmatrix} 36 & r_1 & -36 & r_1\\ & r_2 & -r_1 & r_3\\ && 36 & -r_1\\
//!   \text{sym} &&& r_2\end{bmatrix}$, $r_1 = (3 - 15\phi)L$,
//!   $r_2 = (4 + 5\phi + 10\phi^2)L^2$, $r_3 = (-1 - 5\phi + 5\phi^2)L^2$;
//! - stiffness $\frac{E I}{L^3 (1+\phi)}$ times
//!   $\begin{bmatrix} 12 & 6L & -12 & 6L\\ & (4+\phi)L^2 & -6L & (2-\phi)L^2\\ && 12 & -6L\\
//!   \text{sym} &&& (4+\phi)L^2\end{bmatrix}$;
//! - gyroscopic (polar moment $2I$ per length): $\Omega G \dot q$ with
//!   $G_{q_x q_y} = 2R$, $G_{q_y q_x} = -2R$ (skew), from the virtual work
//!   $2\rho I\,\Omega \int (\delta\theta_x \dot\theta_y - \delta\theta_y \dot\theta_x)\,dz$,
//!   the spinning-disk equations $I_d \ddot\theta_x + \Omega I_p \dot\theta_y = M_x$,
//!   $I_d \ddot\theta_y - \Omega I_p \dot\theta_x = M_y$ for spin $\Omega$ about $+z$.
//!
//! Axial and torsion: linear bar elements, $\frac{\rho A L}{6}[2, 1; 1, 2]$,
//! $\frac{E A}{L}[1, -1; -1, 1]$ and $\frac{\rho J L}{6}[2, 1; 1, 2]$,
//! $\frac{G J}{L}[1, -1; -1, 1]$, $J = 2I$.
//! Shear coefficient of the annulus (Cowper, *J. Appl. Mech.* 33, 1966), $r = d_i/d_o$:
//! $\kappa = \frac{6 (1 + \nu)(1 + r^2)^2}{(7 + 6\nu)(1 + r^2)^2 + (20 + 12\nu) r^2}$.
//! These reduce exactly to petrobras/ross `ShaftElement` (Nelson's tapered element)
//! for a uniform section.
//!
//! Units: mm, N, s; density in t/mm^3, moduli in MPa.

use crate::rotor::RotorError;
use nalgebra::{SMatrix, SMatrix as M};

/// DOF offsets within a node.
pub const X: usize = 0;
/// Lateral $y$.
pub const Y: usize = 1;
/// Rotation about $x$.
pub const RX: usize = 2;
/// Rotation about $y$.
pub const RY: usize = 3;
/// Axial $z$.
pub const Z: usize = 4;
/// Torsion about $z$.
pub const RZ: usize = 5;
/// DOFs per node.
pub const NODE_DOFS: usize = 6;

/// A 12 x 12 element matrix.
pub type Mat12 = SMatrix<f64, 12, 12>;
type Mat4 = M<f64, 4, 4>;

/// Isotropic shaft material (MPa, t/mm^3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShaftMaterial {
    /// Young's modulus, MPa.
    pub youngs_modulus: f64,
    /// Shear modulus, MPa.
    pub shear_modulus: f64,
    /// Density, t/mm^3.
    pub density: f64,
}

impl ShaftMaterial {
    /// Steel of the seeds: E 210 GPa, nu 0.3, rho 7.85e-9 t/mm^3 (7850 kg/m^3).
    pub fn steel() -> Self {
        Self::from_poisson(210_000.0, 0.3, 7.85e-9)
    }

    /// From $E$, $\nu$ and $\rho$: $G = E / (2(1+\nu))$.
    pub fn from_poisson(youngs_modulus: f64, poisson: f64, density: f64) -> Self {
        Self {
            youngs_modulus,
            shear_modulus: youngs_modulus / (2.0 * (1.0 + poisson)),
            density,
        }
    }

    /// Poisson's ratio $E/(2G) - 1$.
    pub fn poisson(&self) -> f64 {
        self.youngs_modulus / (2.0 * self.shear_modulus) - 1.0
    }
}

/// Options of the element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamTheory {
    /// Shear deformation ($\phi \ne 0$).
    pub shear: bool,
    /// Rotary inertia (and with it the gyroscopic matrix).
    pub rotary_inertia: bool,
}

impl BeamTheory {
    /// Timoshenko: shear and rotary inertia.
    pub const TIMOSHENKO: Self = Self {
        shear: true,
        rotary_inertia: true,
    };
    /// Euler-Bernoulli: neither.
    pub const EULER_BERNOULLI: Self = Self {
        shear: false,
        rotary_inertia: false,
    };
}

/// A uniform annular shaft element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShaftElement {
    /// Length $L$, mm.
    pub length: f64,
    /// Outer diameter, mm.
    pub outer_diameter: f64,
    /// Inner diameter (0: solid), mm.
    pub inner_diameter: f64,
    /// Material.
    pub material: ShaftMaterial,
    /// Beam theory.
    pub theory: BeamTheory,
}

impl ShaftElement {
    /// A Timoshenko element, checked.
    ///
    /// # Errors
    /// [`RotorError::Invalid`] naming the field when a dimension or constant is not
    /// positive, [`RotorError::NotInside`] when the bore is not smaller than the outer
    /// diameter.
    pub fn new(
        length: f64,
        outer_diameter: f64,
        inner_diameter: f64,
        material: ShaftMaterial,
    ) -> Result<Self, RotorError> {
        let bad = |field: &'static str, value: f64| {
            RotorError::Invalid(crate::math::InvalidValue {
                part: "shaft element",
                field,
                value,
                expected: "positive and finite",
            })
        };
        for (field, v) in [
            ("length", length),
            ("outer_diameter", outer_diameter),
            ("youngs_modulus", material.youngs_modulus),
            ("shear_modulus", material.shear_modulus),
            ("density", material.density),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(bad(field, v));
            }
        }
        if !(inner_diameter.is_finite() && inner_diameter >= 0.0 && inner_diameter < outer_diameter)
        {
            return Err(RotorError::NotInside {
                part: "shaft element",
                field: "inner_diameter",
                value: inner_diameter,
                limit_field: "outer_diameter",
                limit: outer_diameter,
            });
        }
        Ok(Self {
            length,
            outer_diameter,
            inner_diameter,
            material,
            theory: BeamTheory::TIMOSHENKO,
        })
    }

    /// Section area $A$, mm^2.
    pub fn area(&self) -> f64 {
        std::f64::consts::PI / 4.0 * (self.outer_diameter.powi(2) - self.inner_diameter.powi(2))
    }

    /// Second moment of area $I$, mm^4.
    pub fn second_moment(&self) -> f64 {
        std::f64::consts::PI / 64.0 * (self.outer_diameter.powi(4) - self.inner_diameter.powi(4))
    }

    /// Cowper's shear coefficient of the annulus.
    pub fn shear_coefficient(&self) -> f64 {
        let nu = self.material.poisson();
        let r2 = (self.inner_diameter / self.outer_diameter).powi(2);
        let s = (1.0 + r2).powi(2);
        6.0 * (1.0 + nu) * s / ((7.0 + 6.0 * nu) * s + (20.0 + 12.0 * nu) * r2)
    }

    /// Shear parameter $\phi = 12EI/(\kappa G A L^2)$ (0 without shear).
    pub fn phi(&self) -> f64 {
        if !self.theory.shear {
            return 0.0;
        }
        12.0 * self.material.youngs_modulus * self.second_moment()
            / (self.shear_coefficient()
                * self.material.shear_modulus
                * self.area()
                * self.length.powi(2))
    }

    fn plane_mass(&self) -> Mat4 {
        let (p, l) = (self.phi(), self.length);
        let m1 = 156.0 + 294.0 * p + 140.0 * p * p;
        let m2 = (22.0 + 38.5 * p + 17.5 * p * p) * l;
        let m3 = 54.0 + 126.0 * p + 70.0 * p * p;
        let m4 = (13.0 + 31.5 * p + 17.5 * p * p) * l;
        let m5 = (4.0 + 7.0 * p + 3.5 * p * p) * l * l;
        let m6 = (3.0 + 7.0 * p + 3.5 * p * p) * l * l;
        let t = Mat4::new(
            m1, m2, m3, -m4, //
            m2, m5, m4, -m6, //
            m3, m4, m1, -m2, //
            -m4, -m6, -m2, m5,
        );
        t * (self.material.density * self.area() * l / (420.0 * (1.0 + p).powi(2)))
    }

    /// The plane rotary-inertia matrix $R$ (zero without rotary inertia).
    fn plane_rotary(&self) -> Mat4 {
        if !self.theory.rotary_inertia {
            return Mat4::zeros();
        }
        let (p, l) = (self.phi(), self.length);
        let r1 = (3.0 - 15.0 * p) * l;
        let r2 = (4.0 + 5.0 * p + 10.0 * p * p) * l * l;
        let r3 = (-1.0 - 5.0 * p + 5.0 * p * p) * l * l;
        let t = Mat4::new(
            36.0, r1, -36.0, r1, //
            r1, r2, -r1, r3, //
            -36.0, -r1, 36.0, -r1, //
            r1, r3, -r1, r2,
        );
        t * (self.material.density * self.second_moment() / (30.0 * l * (1.0 + p).powi(2)))
    }

    fn plane_stiffness(&self) -> Mat4 {
        let (p, l) = (self.phi(), self.length);
        let t = Mat4::new(
            12.0,
            6.0 * l,
            -12.0,
            6.0 * l,
            6.0 * l,
            (4.0 + p) * l * l,
            -6.0 * l,
            (2.0 - p) * l * l,
            -12.0,
            -6.0 * l,
            12.0,
            -6.0 * l,
            6.0 * l,
            (2.0 - p) * l * l,
            -6.0 * l,
            (4.0 + p) * l * l,
        );
        t * (self.material.youngs_modulus * self.second_moment() / (l.powi(3) * (1.0 + p)))
    }

    /// Mass matrix (translational + rotary + axial + torsional).
    pub fn mass(&self) -> Mat12 {
        let plane = self.plane_mass() + self.plane_rotary();
        let mut m = planes(&plane, &plane, &Mat4::zeros(), &Mat4::zeros());
        let rho_l6 = self.material.density * self.length / 6.0;
        bar(&mut m, Z, rho_l6 * self.area());
        bar(&mut m, RZ, rho_l6 * 2.0 * self.second_moment());
        m
    }

    /// Stiffness matrix (bending, axial, torsion).
    pub fn stiffness(&self) -> Mat12 {
        let plane = self.plane_stiffness();
        let mut k = planes(&plane, &plane, &Mat4::zeros(), &Mat4::zeros());
        let e = &self.material;
        axial_spring(&mut k, Z, e.youngs_modulus * self.area() / self.length);
        axial_spring(
            &mut k,
            RZ,
            e.shear_modulus * 2.0 * self.second_moment() / self.length,
        );
        k
    }

    /// Gyroscopic matrix $G$ (per unit spin speed, rad/s), skew-symmetric; the
    /// equations of motion carry $\Omega G \dot q$.
    pub fn gyroscopic(&self) -> Mat12 {
        let r2 = self.plane_rotary() * 2.0;
        planes(&Mat4::zeros(), &Mat4::zeros(), &r2, &(-r2))
    }
}

/// Index of plane variable `i` (0..4) in the element's 12 DOFs and its sign.
fn plane_dof(plane_x: bool, i: usize) -> (usize, f64) {
    let node = (i / 2) * NODE_DOFS;
    match (plane_x, i % 2) {
        (true, 0) => (node + X, 1.0),
        (true, _) => (node + RY, 1.0),
        (false, 0) => (node + Y, 1.0),
        (false, _) => (node + RX, -1.0),
    }
}

/// Scatters plane blocks: `xx` on $q_x$, `yy` on $q_y$, `xy` coupling rows $q_x$ to
/// columns $q_y$, `yx` the reverse.
fn planes(xx: &Mat4, yy: &Mat4, xy: &Mat4, yx: &Mat4) -> Mat12 {
    let mut out = Mat12::zeros();
    for i in 0..4 {
        for j in 0..4 {
            for (px, py, blk) in [
                (true, true, xx),
                (false, false, yy),
                (true, false, xy),
                (false, true, yx),
            ] {
                let (r, sr) = plane_dof(px, i);
                let (c, sc) = plane_dof(py, j);
                out[(r, c)] += sr * sc * blk[(i, j)];
            }
        }
    }
    out
}

fn bar(m: &mut Mat12, dof: usize, c: f64) {
    let (a, b) = (dof, NODE_DOFS + dof);
    m[(a, a)] += 2.0 * c;
    m[(b, b)] += 2.0 * c;
    m[(a, b)] += c;
    m[(b, a)] += c;
}

fn axial_spring(k: &mut Mat12, dof: usize, c: f64) {
    let (a, b) = (dof, NODE_DOFS + dof);
    k[(a, a)] += c;
    k[(b, b)] += c;
    k[(a, b)] -= c;
    k[(b, a)] -= c;
}
