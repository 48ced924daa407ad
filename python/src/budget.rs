//! The process's memory budget from Python: `set_max_memory_gb(gb)` is the command
//! line's `--max-memory-gb` (one budget for every later stage of the process,
//! [`facegear::analysis::budget`]), `max_memory_gb()` reads it. Each stage's options
//! check their estimate against it before any work, as on the command line.

use crate::options::refusal;
use facegear::analysis::budget;
use pyo3::prelude::*;

/// Sets the memory (GB) a stage of this process may plan to use, 0.001 to 4096
/// (`None`: half of the physical memory, the command line's default).
#[pyfunction]
#[pyo3(signature = (gb=None))]
pub fn set_max_memory_gb(gb: Option<f64>) -> PyResult<()> {
    budget::set_max_memory_gb(gb).map_err(refusal)
}

/// The memory budget of this process's stages (GB).
#[pyfunction]
pub fn max_memory_gb() -> f64 {
    budget::budget_bytes() / 1e9
}
