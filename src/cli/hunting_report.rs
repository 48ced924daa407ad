//! `facegear cylindrical hunting --teeth Z1/Z2 --rpm N --out DIR`: the hunting-tooth
//! figures of a pair (`facegear::excitation::hunting`) in `DIR/summary.json`, keys
//! `n_ap`, `c_ht`, `f_m_hz`, `f_ap_hz`, `f_ht_hz` (and `f_s1_hz`, `f_s2_hz`,
//! `meshes_per_period`).

use crate::analysis::options::{ExcitationError, HuntingTooth};
use crate::cli::CliError;
use std::path::{Path, PathBuf};

/// Arguments of `cylindrical hunting`.
#[derive(Debug, clap::Args)]
pub struct HuntingArgs {
    /// Tooth numbers of the driving and the driven gear, `Z1/Z2` (e.g. 28/56).
    #[arg(long, value_parser = parse_teeth)]
    pub teeth: (u32, u32),
    /// Speed of the driving gear, rpm.
    #[arg(long)]
    pub rpm: f64,
    /// Output folder (created if missing).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
}

/// Parses `Z1/Z2` into two positive tooth numbers.
pub fn parse_teeth(s: &str) -> Result<(u32, u32), String> {
    let (a, b) = s
        .split_once('/')
        .ok_or_else(|| format!("expected Z1/Z2 (e.g. 28/56), got `{s}`"))?;
    let z = |t: &str| -> Result<u32, String> {
        match t.trim().parse::<u32>() {
            Ok(z) if z > 0 => Ok(z),
            _ => Err(format!(
                "tooth numbers must be positive integers, got `{t}` in `{s}`"
            )),
        }
    };
    Ok((z(a)?, z(b)?))
}

/// Runs the command: computes, then writes `summary.json` atomically.
pub fn run(
    args: &HuntingArgs,
    create_dir: impl Fn(&Path) -> Result<(), CliError>,
) -> Result<(), CliError> {
    let (z1, z2) = args.teeth;
    let h = HuntingTooth::new(z1, z2, args.rpm).map_err(|e| {
        let option = match &e {
            ExcitationError::Invalid(v) if v.field == "rpm" => "--rpm",
            _ => "--teeth",
        };
        CliError::Check {
            step: "command line",
            reason: format!("{option}: {e}"),
        }
    })?;
    let s = h.summary()?;
    create_dir(&args.out)?;
    s.write(&args.out.join("summary.json"))?;
    super::progress::say!(
        "facegear: hunting-tooth analysis of {z1}/{z2} at {} rpm written to {} (N_ap = {}, f_ht = {:.4} Hz, f_ap = {:.4} Hz)",
        args.rpm,
        crate::cli::shown(&args.out),
        h.n_ap,
        h.f_ht_hz,
        h.f_ap_hz
    );
    Ok(())
}
