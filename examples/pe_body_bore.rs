//! The fillet-foundation (body) compliance of Sainsot et al. (2004) against the bore:
//! prints, for gear 2 of the spur pair 19/48 of issue 23 (or of a pair file given as the
//! first argument), $h_f = r_f/r_{int}$, Sainsot's $L^*, M^*, P^*, Q^*$, the foundation
//! compliance at the pitch point, the closed-form torsion of the annulus
//! $r_{int}..r_f$ about its clamped bore, the pair's mean $K_m$, and whether the pair
//! file would be accepted (bores outside the fit's domain are refused at load).
//!
//! `cargo run --release --example pe_body_bore [pair.toml]`

use facegear::cylindrical::foundation::{annulus_torsion_compliance, sainsot_coefficients};
use facegear::cylindrical::potential_energy::{Elastic, root_half_angle, tooth_compliance};
use facegear::cylindrical::{CylindricalGearing, FoundationConvention, mesh_stiffness};
use facegear::gear_data::CylindricalPair;

const ISSUE_23: &str = r#"
name = "issue-23-19-48"
[pair]
module_mm = 3.2
pressure_angle_deg = 20.0
face_width_mm = 16.0
[gear1]
teeth = 19
addendum_coefficient = 1.0
dedendum_coefficient = 1.25
rack_tip_radius_coefficient = 0.38
bore_radius_mm = 13.2
[gear2]
teeth = 48
addendum_coefficient = 1.0
dedendum_coefficient = 1.25
rack_tip_radius_coefficient = 0.38
bore_radius_mm = 36.4
[material]
youngs_modulus_mpa = 206800.0
poisson_ratio = 0.3
[operating]
at = "gear1"
speed_rpm = 1000.0
torque_nm = 100.0
"#;

fn main() {
    let base = match std::env::args().nth(1) {
        Some(path) => CylindricalPair::from_file(std::path::Path::new(&path)).unwrap(),
        None => CylindricalPair::from_toml_str(ISSUE_23, "issue 23").unwrap(),
    };
    let rf = CylindricalGearing::try_new(&base).unwrap().gears[1]
        .profile
        .root_radius;
    println!("gear 2 root radius {rf:.4} mm");
    println!(
        "{:>8} {:>6} {:>8} {:>8} {:>8} {:>8} {:>12} {:>12} {:>12} {:>12}  pair file",
        "bore", "h_f", "L*", "M*", "P*", "Q*", "c_f mm/N", "c_tors mm/N", "c_f-c_tors", "K_m N/m"
    );
    for frac in [0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.137, 0.1] {
        let mut pair = base.clone();
        pair.gear2.bore_radius_mm = frac * rf;
        let g = CylindricalGearing::try_new(&pair).unwrap();
        let gear = &g.gears[1];
        let el = Elastic::of(&g);
        let theta_f = root_half_angle(gear, FoundationConvention::Sainsot);
        let h = rf / gear.bore_radius;
        let [l, m, p, q] = sainsot_coefficients(theta_f, h);
        let theta_pitch = g.operating_pressure_angle.tan();
        let c = tooth_compliance(gear, &el, theta_pitch, None, FoundationConvention::Sainsot);
        let tors = annulus_torsion_compliance(gear.profile.base_radius, rf, gear.bore_radius, &el);
        let k = mesh_stiffness(&g, [None, None], 200).stats().mean * 1e3;
        // Outside the fit's domain the pair file is refused (the row shows the raw fit).
        let file = if pair.validate().is_ok() {
            "accepted"
        } else {
            "refused"
        };
        println!(
            "{:8.3} {h:6.3} {l:8.4} {m:8.4} {p:8.4} {q:8.4} {:12.4e} {tors:12.4e} {:12.4e} {k:12.4e}  {file}",
            gear.bore_radius,
            c.foundation,
            c.foundation - tors
        );
    }
}
