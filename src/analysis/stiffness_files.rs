//! The stiffness step: `facegear stiffness [PAIR.toml] --out DIR [--positions K]
//! [--worn-cycles N] [--teeth N] [--density WxHxT] [--compare-ccx]`.
//!
//! Both members are meshed (new flanks, and worn after `N` cycles of the staged wear
//! model when `--worn-cycles` is given), factored and condensed one after the other
//! (the factor released before the next member's; both kept with `--compare-ccx`,
//! which solves position 0 again), and the loaded contact is
//! solved by influence coefficients at `K` positions over a mesh cycle
//! ([`crate::stiffness`]); $k_m(t)$ and its Fourier series are written as
//! `stiffness.csv`, `stiffness.png` and `summary.json` (`positions`,
//! `km_mean_n_per_m`, `km_min_n_per_m`, `km_max_n_per_m`, `fourier_k0_n_per_m`,
//! `fourier_a_n_per_m`, `fourier_b_n_per_m`, `fourier_order`, `fourier_fit_rms_rel`,
//! `km_amplitude_rel`, `factor_seconds` (assembly, ordering, factorization),
//! `solve_seconds` (condensation), `contact_seconds` (the positions' contact solves),
//! `curve_seconds` (the curve's wall time, meshing included), `nnz_l`, `factor_peak_memory_mb`,
//! `condensation_peak_memory_mb`, `contact_peak_memory_mb`, `peak_memory_mb`,
//! `equations`, `factorizations` (of both members: 2 unless a released member was
//! needed again), `compliance_nodes` (flank nodes condensed, both members),
//! the same `worn_*` keys for the worn flanks, and with `--compare-ccx`
//! `ccx_km_n_per_m`, `ccx_seconds`, `km_rel_diff_vs_ccx`, `rotation_rel_diff_vs_ccx`,
//! and the same with `worn_` for the worn flanks' deck).
//!
//! With `--compare-ccx` position 0 is also solved by CalculiX from the deck of the
//! same meshes (in a temporary folder), and natively on the same model: the faceted
//! gaps, the deck's penalty law, ccx's C3D8I and ccx's contact integration points. The
//! curve itself uses the exact flank surfaces for the gaps and 2 x 2 Gauss points per
//! pinion face.

use super::{AnalysisError, CurveRun, FaceGearStiffness};
use crate::io::csv_table::CsvTable;
use crate::io::plot::{Series, plot_lines_png};
use crate::io::summary::Summary;
use std::f64::consts::TAU;
use std::path::Path;

impl FaceGearStiffness {
    fn curve_keys(s: &mut Summary, prefix: &str, run: &CurveRun) -> Result<(), AnalysisError> {
        let c = &run.curve;
        let km = c.stats();
        let n_per_m = |v: f64| v * 1e3;
        s.set_f64(format!("{prefix}km_mean_n_per_m"), n_per_m(km.mean))?;
        s.set_f64(format!("{prefix}km_min_n_per_m"), n_per_m(km.min))?;
        s.set_f64(format!("{prefix}km_max_n_per_m"), n_per_m(km.max))?;
        s.set_f64(format!("{prefix}km_amplitude_rel"), c.relative_amplitude())?;
        s.set_f64(format!("{prefix}fourier_k0_n_per_m"), n_per_m(c.fit.mean))?;
        s.set_f64_list(
            format!("{prefix}fourier_a_n_per_m"),
            &c.fit.cos.iter().map(|v| n_per_m(*v)).collect::<Vec<_>>(),
        )?;
        s.set_f64_list(
            format!("{prefix}fourier_b_n_per_m"),
            &c.fit.sin.iter().map(|v| n_per_m(*v)).collect::<Vec<_>>(),
        )?;
        s.set_f64(
            format!("{prefix}fourier_fit_rms_rel"),
            c.fit.residual_rms_rel,
        )?;
        s.set_f64_list(
            format!("{prefix}km_n_per_m"),
            &c.km.iter().map(|v| n_per_m(*v)).collect::<Vec<_>>(),
        )?;
        s.set_f64(format!("{prefix}factor_seconds"), run.factor_seconds)?;
        s.set_f64(format!("{prefix}solve_seconds"), run.solve_seconds)?;
        s.set_f64(format!("{prefix}contact_seconds"), run.contact_seconds)?;
        s.set_f64(format!("{prefix}curve_seconds"), run.curve_seconds)?;
        s.set_u64(format!("{prefix}nnz_l"), run.nnz_l as u64);
        s.set_f64(
            format!("{prefix}factor_peak_memory_mb"),
            run.memory.factor_mb,
        )?;
        s.set_f64(
            format!("{prefix}condensation_peak_memory_mb"),
            run.memory.condensation_mb,
        )?;
        s.set_f64(
            format!("{prefix}contact_peak_memory_mb"),
            run.memory.contact_mb,
        )?;
        s.set_u64(format!("{prefix}equations"), run.equations as u64);
        s.set_u64(format!("{prefix}factorizations"), run.factorizations as u64);
        s.set_u64(
            format!("{prefix}compliance_nodes"),
            run.compliance_nodes as u64,
        );
        let max_p = c
            .positions
            .iter()
            .map(|p| p.max_pressure)
            .fold(0.0, f64::max);
        s.set_f64(format!("{prefix}max_contact_pressure_mpa"), max_p)?;
        Ok(())
    }

    /// The summary keys (see the module doc).
    pub fn summary(&self) -> Result<Summary, AnalysisError> {
        let mut s = Summary::new();
        let o = &self.settings;
        s.set_u64("positions", o.options.positions as u64);
        s.set_u64("fourier_order", o.options.fourier_order as u64);
        s.set_u64("stiffness_teeth", o.mesh.teeth as u64);
        let d = o.mesh.density;
        s.set_str(
            "stiffness_density",
            format!("{}x{}x{}", d.width, d.height, d.thickness),
        );
        s.set_f64("stiffness_torque_nm", o.options.contact.torque * 1e-3)?;
        Self::curve_keys(&mut s, "", &self.new)?;
        if let Some(w) = &self.worn {
            s.set_f64("worn_cycles", o.worn_cycles)?;
            Self::curve_keys(&mut s, "worn_", w)?;
        }
        for (prefix, ccx) in [("", &self.ccx), ("worn_", &self.worn_ccx)] {
            let Some(c) = ccx else { continue };
            s.set_f64(format!("{prefix}ccx_km_n_per_m"), c.km_ccx * 1e3)?;
            s.set_f64(format!("{prefix}ccx_native_km_n_per_m"), c.km_native * 1e3)?;
            s.set_f64(format!("{prefix}ccx_seconds"), c.seconds)?;
            s.set_f64(
                format!("{prefix}km_rel_diff_vs_ccx"),
                (c.km_native - c.km_ccx).abs() / c.km_ccx,
            )?;
            s.set_f64(
                format!("{prefix}rotation_rel_diff_vs_ccx"),
                (c.theta_native - c.theta_ccx).abs() / c.theta_ccx,
            )?;
        }
        s.set_f64("peak_memory_mb", self.peak_memory_mb)?;
        Ok(s)
    }

    /// Writes `stiffness.csv`, `stiffness.png` and `summary.json` into `out`.
    pub fn write(&self, out: &Path) -> Result<(), AnalysisError> {
        let runs: Vec<&CurveRun> = std::iter::once(&self.new)
            .chain(self.worn.as_ref())
            .collect();
        let mut header = vec!["position".to_string(), "t_over_tm".into()];
        for r in &runs {
            let p = if r.label == "new" { "" } else { "worn_" };
            for c in [
                "km_n_per_m",
                "fit_n_per_m",
                "theta_rad",
                "theta0_rad",
                "normal_force_n",
                "max_pressure_mpa",
                "active_points",
                "pairs_loaded",
                "largest_pair_share",
            ] {
                header.push(format!("{p}{c}"));
            }
        }
        let mut table = CsvTable::new(header);
        let k = self.settings.options.positions;
        for i in 0..k {
            let mut row = vec![i as f64, i as f64 / k as f64];
            for r in &runs {
                let p = &r.curve.positions[i];
                let loaded = p.pairs.iter().filter(|q| q.force > 0.0).count();
                let largest = p.pairs.iter().map(|q| q.force).fold(0.0, f64::max);
                row.extend([
                    r.curve.km[i] * 1e3,
                    r.curve.fit.at_phase(TAU * i as f64 / k as f64) * 1e3,
                    p.theta,
                    p.theta0,
                    p.total_force,
                    p.max_pressure,
                    p.solution.active() as f64,
                    loaded as f64,
                    largest / p.total_force,
                ]);
            }
            table.push_nums(&row);
        }
        let summary = self.summary()?;
        let mut series = Vec::new();
        for (j, r) in runs.iter().enumerate() {
            let pts: Vec<(f64, f64)> = (0..=k)
                .map(|i| (i as f64 / k as f64, r.curve.km[i % k]))
                .collect();
            series.push(Series::new(format!("{} (FE)", r.label), pts).with_colour(2 * j));
            let fit: Vec<(f64, f64)> = (0..=200)
                .map(|i| {
                    let x = i as f64 / 200.0;
                    (x, r.curve.fit.at_phase(TAU * x))
                })
                .collect();
            series.push(
                Series::new(
                    format!("{} (Fourier, order {})", r.label, r.curve.fit.order()),
                    fit,
                )
                .with_colour(2 * j + 1),
            );
        }
        table.write(&out.join("stiffness.csv"))?;
        plot_lines_png(
            &out.join("stiffness.png"),
            &format!("{}: mesh stiffness over a mesh cycle", self.name),
            "t / T_m",
            "k_m (N/mm)",
            &series,
            false,
        )?;
        summary.write(&out.join("summary.json"))?;
        Ok(())
    }
}
