//! `facegear._facegear`: the compiled half of the Python package `facegear`.
//!
//! A [`pair::PyPair`] holds one checked gear pair (face gear or cylindrical) and its
//! TOML text. Each stage is a function of [`report`] (`tca`, `geometry`, `wear`,
//! `ltca`, `stiffness`, `dynamics`, `pipeline`, `hunting`, `cylindrical_ltca`,
//! `cylindrical_stiffness`, `rotor`, `cylindrical_wear`; `sdof` in [`sdof`]) that maps its Python keywords
//! to the library's options ([`options`]), calls the analysis facade
//! ([`facegear::analysis::FaceGearAnalysis`], the cylindrical reports,
//! [`facegear::analysis::sdof`]) and returns a
//! `#[pyclass]` over the report: `summary()` (the in-memory summary as a dict),
//! `write(folder)` (the report's writers, the command line's files), `arrays()`,
//! `tables()` and `seconds`. Every computation runs with the interpreter detached
//! (`Python::detach`), so Python threads run stages in parallel; no stage runs the
//! command line. [`budget`] sets the process's memory budget (`set_max_memory_gb`, the
//! command line's `--max-memory-gb`). [`relief`] holds the robust relief study's units of work
//! (`ReliefStudy`, prepared once with `designs_at` per misalignment draw,
//! `relief_designs_at`, one draw on its own, and `robust_relief`, the whole study).

mod bench;
mod budget;
mod convert;
mod errors;
mod options;
mod pair;
mod relief;
mod report;
mod sdof;

use pyo3::prelude::*;

#[pymodule]
fn _facegear(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("PairError", py.get_type::<errors::PairError>())?;
    m.add("OptionError", py.get_type::<errors::OptionError>())?;
    m.add("StageError", py.get_type::<errors::StageError>())?;
    m.add_class::<pair::PyPair>()?;
    m.add_class::<sdof::PySdof>()?;
    m.add_class::<report::PyGeometry>()?;
    m.add_class::<report::PyTca>()?;
    m.add_class::<report::PyWear>()?;
    m.add_class::<report::PyLoadedContact>()?;
    m.add_function(wrap_pyfunction!(report::geometry, m)?)?;
    m.add_function(wrap_pyfunction!(report::tca, m)?)?;
    m.add_function(wrap_pyfunction!(report::wear, m)?)?;
    m.add_function(wrap_pyfunction!(report::ltca, m)?)?;
    m.add_class::<report::PyStiffness>()?;
    m.add_class::<report::PyDynamics>()?;
    m.add_class::<report::PyPipeline>()?;
    m.add_class::<report::PyCylindricalStiffness>()?;
    m.add_class::<report::PyCylindricalLtca>()?;
    m.add_class::<report::PyCylindricalRotor>()?;
    m.add_class::<report::PyCylindricalWear>()?;
    m.add_class::<report::PyHunting>()?;
    m.add_function(wrap_pyfunction!(report::stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(report::dynamics, m)?)?;
    m.add_function(wrap_pyfunction!(report::pipeline, m)?)?;
    m.add_function(wrap_pyfunction!(report::cylindrical_stiffness, m)?)?;
    m.add_function(wrap_pyfunction!(report::cylindrical_ltca, m)?)?;
    m.add_function(wrap_pyfunction!(report::rotor, m)?)?;
    m.add_function(wrap_pyfunction!(report::cylindrical_wear, m)?)?;
    m.add_function(wrap_pyfunction!(report::hunting, m)?)?;
    m.add_function(wrap_pyfunction!(sdof::sdof_stage, m)?)?;
    m.add_function(wrap_pyfunction!(report::tca_loop_seconds, m)?)?;
    m.add_function(wrap_pyfunction!(bench::rust_stage_seconds, m)?)?;
    m.add_function(wrap_pyfunction!(budget::set_max_memory_gb, m)?)?;
    m.add_function(wrap_pyfunction!(budget::max_memory_gb, m)?)?;
    m.add_class::<relief::PyReliefStudy>()?;
    m.add_function(wrap_pyfunction!(relief::relief_designs_at, m)?)?;
    m.add_function(wrap_pyfunction!(relief::robust_relief, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
