//! Potential-energy (Yang & Lin 1987; Tian 2004; Chaari et al. 2009) mesh stiffness of
//! a spur pair over the real tooth section.
//!
//! Each tooth is a cantilever on its centre line from the root circle to the load
//! (see [`super::section`] for $y$, $x(y)$ and the load angle $\alpha_1$). With the load
//! $F$ at $(y_k, x_k)$, section area $A = 2xL$, second moment $I = (2x)^3L/12$,
//! $G = E/(2(1+\nu))$ and $c(y)$ the section centroid's offset from the centre line (0
//! unless the flank is worn):
//! $$\frac1{k_b} = \int_{y_r}^{y_k}\frac{[\cos\alpha_1(y_k - y) - (x_k - c)\sin\alpha_1]^2}{E I}dy,
//! \quad \frac1{k_s} = \int_{y_r}^{y_k}\frac{1.2\cos^2\alpha_1}{G A}dy,
//! \quad \frac1{k_a} = \int_{y_r}^{y_k}\frac{\sin^2\alpha_1}{E A}dy,$$
//! over the fillet (rack-round trochoid) and the involute, $y_r$ the fillet's end on the
//! root circle; the same integrals as ROSS's `GearElementTVMS` (which follows Ma et al.
//! 2014), here by Gauss-Legendre in the curves' own parameters. $E$ is used as given
//! (plane stress, as Yang & Lin and ROSS). The body adds Sainsot's $1/k_f$
//! ([`super::foundation`]).
//!
//! Hertz: the linearized line-contact stiffness of Yang & Lin,
//! $k_h = \pi E L/(4(1-\nu^2))$, constant along the path (equal materials; ROSS uses the
//! same; the alternative $4/(\pi E^* L)$ compliance is twice as compliant).
//!
//! A pair at distance $s$ from $T_1$ ([`super::gearing`]):
//! $1/k(s) = 1/k_h + \sum_{i=1,2}(1/k_{b,i} + 1/k_{s,i} + 1/k_{a,i} + 1/k_{f,i})$ at the
//! roll angles $\theta_1(s)$, $\theta_2(s)$. Over the mesh cycle $t\in[0,1)$ the pairs in
//! contact are at $s_j = s_A + (t + j)p_b$, $j = 0, 1, \dots$ while $s_j \le s_E$, so
//! $K(t) = \sum_j k(s_j)$: as many pairs as the real profiles give (2 and 3 for
//! $2 < \varepsilon_\alpha < 3$), each at its own engagement position.

use super::foundation::{FoundationConvention, foundation_compliance, sainsot_coefficients};
use super::gearing::{CylindricalGear, CylindricalGearing};
use super::section::{ToothSection, WearProfile};
use std::f64::consts::PI;

/// The compliances (mm/N) of one tooth under a unit load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothCompliance {
    pub bending: f64,
    pub shear: f64,
    pub axial: f64,
    pub foundation: f64,
}

impl ToothCompliance {
    pub fn total(&self) -> f64 {
        self.bending + self.shear + self.axial + self.foundation
    }
}

/// Elastic data of the pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elastic {
    /// Young's modulus (MPa).
    pub e: f64,
    pub nu: f64,
    /// Face width (mm).
    pub width: f64,
}

impl Elastic {
    pub fn of(g: &CylindricalGearing) -> Self {
        Self {
            e: g.youngs_modulus,
            nu: g.poisson_ratio,
            width: g.face_width,
        }
    }
    /// $k_h = \pi E L / (4(1-\nu^2))$ (N/mm).
    pub fn hertz_stiffness(&self) -> f64 {
        PI * self.e * self.width / (4.0 * (1.0 - self.nu * self.nu))
    }
}

/// The root half angle $\theta_f$ by convention.
pub fn root_half_angle(gear: &CylindricalGear, convention: FoundationConvention) -> f64 {
    match convention {
        FoundationConvention::Sainsot => ToothSection::new(gear).root_half_angle(),
        FoundationConvention::Ross => {
            let p = &gear.profile;
            let m = p.module;
            let ha = (p.tip_radius - p.pitch_radius) / m;
            let rho = p.fillet(crate::geometry::curve::Side::PlusX).tip_radius / m;
            let a = p.pressure_angle;
            (PI / 2.0 + 2.0 * a.tan() * (ha - rho) + 2.0 * rho / a.cos()) / f64::from(gear.teeth)
        }
    }
}

/// Compliances of the tooth of `gear` loaded at involute roll angle `theta_k`.
pub fn tooth_compliance(
    gear: &CylindricalGear,
    elastic: &Elastic,
    theta_k: f64,
    wear: Option<&WearProfile>,
    convention: FoundationConvention,
) -> ToothCompliance {
    let section = ToothSection::new(gear);
    let lp = section.load_point(theta_k, wear);
    let (e, l) = (elastic.e, elastic.width);
    let g = e / (2.0 * (1.0 + elastic.nu));
    let (c, s) = (lp.cos_a1, lp.sin_a1);
    let (mut bending, mut shear, mut axial) = (0.0, 0.0, 0.0);
    for sp in section.sections(theta_k, wear) {
        let area = 2.0 * sp.x * l;
        let inertia = 2.0 / 3.0 * sp.x.powi(3) * l;
        let moment = c * (lp.y - sp.y) - (lp.x - sp.centroid) * s;
        bending += moment * moment / (e * inertia) * sp.dy;
        shear += 1.2 * c * c / (g * area) * sp.dy;
        axial += s * s / (e * area) * sp.dy;
    }
    let rf = gear.profile.root_radius;
    let theta_f = root_half_angle(gear, convention);
    let u_f = match convention {
        FoundationConvention::Sainsot => lp.y - lp.x * s / c - rf,
        FoundationConvention::Ross => lp.y - rf,
    };
    let alpha_m = s.atan2(c);
    let coeffs = sainsot_coefficients(theta_f, rf / gear.bore_radius);
    let foundation = foundation_compliance(coeffs, u_f, 2.0 * rf * theta_f, alpha_m, e, l);
    ToothCompliance {
        bending,
        shear,
        axial,
        foundation,
    }
}

/// The wear of both flanks (`None`: new).
pub type PairWear<'a> = [Option<&'a WearProfile>; 2];

/// Single-pair stiffness (N/mm) at distance `s` from $T_1$.
pub fn pair_stiffness(gearing: &CylindricalGearing, s: f64, wear: PairWear<'_>) -> f64 {
    let el = Elastic::of(gearing);
    let (t1, t2) = gearing.roll_angles(s);
    let conv = FoundationConvention::Sainsot;
    let c1 = tooth_compliance(&gearing.gears[0], &el, t1, wear[0], conv).total();
    let c2 = tooth_compliance(&gearing.gears[1], &el, t2, wear[1], conv).total();
    1.0 / (1.0 / el.hertz_stiffness() + c1 + c2)
}

/// Single-pair stiffness along the whole path: `n` points from $s_A$ to $s_E$.
pub fn single_pair_path(
    gearing: &CylindricalGearing,
    wear: PairWear<'_>,
    n: usize,
) -> Vec<(f64, f64)> {
    let n = n.max(2);
    (0..n)
        .map(|i| {
            let s = gearing.s_start + (gearing.s_end - gearing.s_start) * i as f64 / (n - 1) as f64;
            (s, pair_stiffness(gearing, s, wear))
        })
        .collect()
}

/// $K(t)$ over one mesh cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshStiffness {
    /// Mesh-cycle fraction $t \in [0, 1)$.
    pub t: Vec<f64>,
    /// Total stiffness (N/mm).
    pub k: Vec<f64>,
    /// Pairs in contact.
    pub pairs: Vec<usize>,
}

impl MeshStiffness {
    /// Mean, smallest and largest $K$ over the cycle (N/mm): the samples are uniform
    /// in $t$.
    pub fn stats(&self) -> crate::math::SeriesStats {
        crate::math::SeriesStats::of(&self.k)
    }
}

/// $K(t)$ at `samples` uniform points of one mesh cycle, double-counting nothing: the
/// pair $j$ is at $s_A + (t + j)p_b$.
///
/// # Example
/// ```
/// use facegear::cylindrical::{CylindricalGearing, mesh_stiffness};
/// use facegear::gear_data::CylindricalPair;
///
/// let g = CylindricalGearing::try_new(&CylindricalPair::spur_seed_pair()?)?;
/// let k = mesh_stiffness(&g, [None, None], 400);
/// // The mean number of pairs in contact over a mesh cycle is the contact ratio.
/// let pairs = k.pairs.iter().sum::<usize>() as f64 / k.pairs.len() as f64;
/// assert!((pairs - g.contact_ratio()).abs() <= 1.0 / 400.0);
/// // Two pairs are stiffer than one: K(t) is largest in the double-contact zone.
/// let (one, two) = (k.pairs.iter().position(|&n| n == 1), k.pairs.iter().position(|&n| n == 2));
/// assert!(k.k[two.unwrap()] > k.k[one.unwrap()]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn mesh_stiffness(
    gearing: &CylindricalGearing,
    wear: PairWear<'_>,
    samples: usize,
) -> MeshStiffness {
    let samples = samples.max(1);
    let mut out = MeshStiffness {
        t: Vec::with_capacity(samples),
        k: Vec::with_capacity(samples),
        pairs: Vec::with_capacity(samples),
    };
    let tol = 1e-12 * gearing.base_pitch;
    for i in 0..samples {
        let t = i as f64 / samples as f64;
        let (mut k, mut pairs) = (0.0, 0);
        let mut s = gearing.s_start + t * gearing.base_pitch;
        while s <= gearing.s_end + tol {
            k += pair_stiffness(gearing, s.min(gearing.s_end), wear);
            pairs += 1;
            s += gearing.base_pitch;
        }
        out.t.push(t);
        out.k.push(k);
        out.pairs.push(pairs);
    }
    out
}
