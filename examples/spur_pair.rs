//! The spur-pair pipeline from a program on seed 000's 28/56 pair: path of contact,
//! potential-energy and ISO 6336 stiffness, the LTCA over the hunting-tooth period with
//! the pair file's pitch errors, and the wear life on it.
//!
//! `cargo run --release --example spur_pair` (about half a minute).

use facegear::cylindrical::ltca::SpurLtcaOptions;
use facegear::cylindrical::spur_life::SpurLife;
use facegear::cylindrical::{CylindricalGearing, iso6336_stiffness, mesh_stiffness};
use facegear::gear_data::CylindricalPair;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let pair = CylindricalPair::spur_seed_pair()?;
    let gearing = CylindricalGearing::try_new(&pair)?;
    let eps = gearing.contact_ratio();
    println!("{}: contact ratio {eps:.4}", pair.name);

    let b = pair.pair.face_width_mm;
    let pe = mesh_stiffness(&gearing, [None, None], 400);
    let iso = iso6336_stiffness(&pair, eps);
    println!(
        "k_m mean: potential energy {:.4e} N/m, ISO 6336 c_gamma_alpha b {:.4e} N/m",
        pe.stats().mean * 1e3,
        iso.c_gamma_alpha * b * 1e6
    );

    // The LTCA over the hunting period: 10 positions per mesh cycle, pitch errors at
    // the pair file's scale (1).
    let life = SpurLife::new(&pair, &SpurLtcaOptions::default(), 10, 1.0)?;
    let ltca = life
        .setup
        .solve(&life.model, &life.gaps, life.setup.meshes)?;
    println!(
        "LTCA over {} mesh cycles: k_m mean {:.4e} N/m, STE {:.2} um p-p",
        life.setup.meshes,
        ltca.stats().mean * 1e3,
        ltca.ste_peak_to_peak() * 1e3
    );

    // The wear life on the LTCA, staged, to 1e8 cycles.
    let wear = life.life(&pair, &[5e7, 1e8], |_| {})?;
    for r in &wear.reports {
        let root = r.root_depth[0].iter().copied().fold(0.0, f64::max);
        println!(
            "after {:e} cycles ({} stages): root wear of the driving gear up to {:.2} um, c_wear {:.4}",
            r.cycles,
            r.stages,
            root * 1e3,
            r.c_wear[0]
        );
    }
    Ok(())
}
