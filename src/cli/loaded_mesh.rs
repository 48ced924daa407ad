//! The options of the loaded FE meshes that `facegear stiffness` and `facegear stress`
//! share (flattened into both): positions over a mesh cycle, worn cycles, teeth and
//! elements per tooth. The limits are the analysis API's
//! ([`crate::analysis::StiffnessSettings::validate`]).

use crate::analysis::StiffnessSettings;
use crate::analysis::options::MeshDensity;

/// `--positions`, `--worn-cycles`, `--teeth`, `--density`.
#[derive(Debug, Clone, clap::Args)]
pub struct LoadedMeshArgs {
    /// Mesh positions across one mesh cycle.
    #[arg(long, default_value_t = 20)]
    pub positions: usize,
    /// Wear cycles of the worn flanks compared with the new ones (0: new only; default:
    /// the stage's, 0 for `stiffness`, 1.5e8 for `stress`).
    #[arg(long = "worn-cycles")]
    pub worn_cycles: Option<f64>,
    /// Consecutive teeth per member.
    #[arg(long, default_value_t = 5)]
    pub teeth: usize,
    /// Elements per tooth: face width x tooth height x tooth thickness (seed: 51x81x4).
    #[arg(long, default_value = "51x81x4")]
    pub density: MeshDensity,
}

impl LoadedMeshArgs {
    /// `settings` (the stage's defaults for the drive) with these options.
    pub fn apply(&self, mut settings: StiffnessSettings) -> StiffnessSettings {
        settings.options.positions = self.positions;
        if let Some(c) = self.worn_cycles {
            settings.worn_cycles = c;
        }
        settings.mesh.teeth = self.teeth;
        settings.mesh.density = self.density;
        settings
    }
}
