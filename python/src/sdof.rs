//! The `sdof` stage: the SDOF backlash model on a cylindrical pair's K(tau), through the
//! library's facade ([`facegear::analysis::sdof`]) with the interpreter detached. The
//! keywords are the command line's options ([`SdofKeywords`]); `summary()` is the
//! report's in-memory summary, `write(folder)` its writers, and `arrays()` the typed
//! fields of the run: the time history and Poincare section of one point (`tau`, `x`,
//! `v`, `poincare_x`, `poincare_v`), the swept values, exponents and section points
//! of a sweep (`values`, `lle`, `section_value`, `section_x`).

use crate::errors::OptionError;
use crate::options::keyword;
use crate::pair::{Checked, PyPair};
use crate::report::{Report, report_class, timed};
use facegear::analysis::options::{BasinGrid, Direction, SdofError, StartBox, StartDesign, Sweep};
use facegear::analysis::{
    AnalysisError, SdofModel, SdofOutcome, SdofReport, SdofSettingError, SdofSettings, sdof,
};
use facegear::io::summary::Summary;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::{Path, PathBuf};

impl Report for SdofReport {
    fn summary(&self) -> Result<Summary, AnalysisError> {
        SdofReport::summary(self)
    }
    fn write(&self, dir: &Path) -> Result<(), AnalysisError> {
        SdofReport::write(self, dir).map(|_| ())
    }
    fn arrays<'py>(&self, py: Python<'py>, d: &Bound<'py, PyDict>) -> PyResult<()> {
        let put = |name: &str, v: Vec<f64>| d.set_item(name, PyArray1::from_vec(py, v));
        match &self.outcome {
            SdofOutcome::Point { run, .. } => {
                put("tau", run.tau.clone())?;
                put("x", run.x.clone())?;
                put("v", run.v.clone())?;
                put("poincare_x", run.poincare.iter().map(|y| y[0]).collect())?;
                put("poincare_v", run.poincare.iter().map(|y| y[1]).collect())?;
            }
            SdofOutcome::Sweep { points, .. } => {
                put("values", points.iter().map(|p| p.value).collect())?;
                let lle = points.iter().map(|p| p.run.lle.unwrap_or(f64::NAN));
                put("lle", lle.collect())?;
                let section = points
                    .iter()
                    .flat_map(|p| p.run.poincare.iter().map(|y| (p.value, y[0])));
                let (value, x): (Vec<f64>, Vec<f64>) = section.unzip();
                put("section_value", value)?;
                put("section_x", x)?;
            }
            _ => {}
        }
        Ok(())
    }
}
report_class!(PySdof, "Sdof", SdofReport);

/// The `sdof` keywords (the command line's options, `None`: its default).
#[derive(Debug, Clone, Default)]
pub struct SdofKeywords {
    pub worn_cycles: Option<f64>,
    pub zeta: Option<f64>,
    pub load: Option<f64>,
    pub backlash: Option<f64>,
    pub omega: Option<f64>,
    pub ste_amplitude: Option<f64>,
    pub stiffness: Option<Vec<f64>>,
    pub ste: Option<Vec<f64>>,
    pub sweep: Option<String>,
    pub transient_periods: Option<usize>,
    pub periods: Option<usize>,
    pub initial: Option<Vec<f64>>,
    pub starts: Option<usize>,
    pub start_box: Option<String>,
    pub design: Option<String>,
    pub seed: Option<u64>,
    pub basin: Option<String>,
    pub continuation: Option<String>,
    pub jump_threshold: Option<f64>,
}

/// A refusal of the settings as an `OptionError` naming the Python keywords.
fn refusal(e: SdofSettingError) -> PyErr {
    match e.renamed(keyword) {
        SdofSettingError::Model(SdofError::Invalid { name, fault }) => {
            OptionError::new_err(format!("{name}: {fault}"))
        }
        e => OptionError::new_err(e.to_string()),
    }
}

/// A parsed text keyword (`sweep`, `box`, `basin`, `continuation`).
fn parsed<T>(
    text: &Option<String>,
    parse: fn(&str) -> Result<T, SdofError>,
) -> PyResult<Option<T>> {
    text.as_deref()
        .map(parse)
        .transpose()
        .map_err(|e| refusal(SdofSettingError::Model(e)))
}

impl SdofKeywords {
    /// The settings, checked ([`SdofSettings::validate`]) for a pair's K(tau).
    pub fn settings(&self) -> PyResult<SdofSettings> {
        let d = SdofSettings::default();
        let ste = match (self.ste_amplitude, &self.ste) {
            (Some(_), Some(_)) => {
                return Err(OptionError::new_err(
                    "ste_amplitude and ste both given: use one",
                ));
            }
            (Some(f), None) => Some(vec![f]),
            (None, ste) => ste.clone(),
        };
        let initial = match self.initial.as_deref() {
            None => None,
            Some([x, v]) => Some([*x, *v]),
            Some(other) => {
                return Err(OptionError::new_err(format!(
                    "initial: needs [x, v] (two numbers), got {} values",
                    other.len()
                )));
            }
        };
        let design = match self.design.as_deref().map(str::trim) {
            None | Some("lhs") => StartDesign::LatinHypercube {
                seed: self.seed.unwrap_or(1),
            },
            Some("grid") => StartDesign::Grid,
            Some(other) => {
                return Err(OptionError::new_err(format!(
                    "design: `{other}`: expected lhs or grid"
                )));
            }
        };
        let s = SdofSettings {
            model: SdofModel {
                zeta: self.zeta.unwrap_or(d.model.zeta),
                load: self.load.unwrap_or(d.model.load),
                backlash: self.backlash.unwrap_or(d.model.backlash),
                omega: self.omega.unwrap_or(d.model.omega),
                stiffness: self.stiffness.clone(),
                ste,
            },
            worn_cycles: self.worn_cycles.unwrap_or(0.0),
            transient_periods: self.transient_periods,
            periods: self.periods,
            initial,
            sweep: parsed(&self.sweep, Sweep::parse)?,
            continuation: parsed(&self.continuation, Direction::parse)?,
            jump_threshold: self.jump_threshold.unwrap_or(d.jump_threshold),
            starts: self.starts,
            start_box: parsed(&self.start_box, StartBox::parse)?,
            design,
            basin: parsed(&self.basin, BasinGrid::parse)?,
        };
        s.validate(true).map_err(refusal)?;
        Ok(s)
    }
}

/// SDOF backlash dynamics on a cylindrical pair's K(tau) (`facegear sdof PAIR`).
#[pyfunction(name = "sdof")]
#[pyo3(signature = (pair, *, worn_cycles = None, zeta = None, load = None, backlash = None,
                    omega = None, ste_amplitude = None, stiffness = None, ste = None,
                    sweep = None, transient_periods = None, periods = None, initial = None,
                    starts = None, r#box = None, design = None, seed = None, basin = None,
                    continuation = None, jump_threshold = None))]
#[allow(clippy::too_many_arguments)]
pub fn sdof_stage(
    py: Python<'_>,
    pair: &PyPair,
    worn_cycles: Option<f64>,
    zeta: Option<f64>,
    load: Option<f64>,
    backlash: Option<f64>,
    omega: Option<f64>,
    ste_amplitude: Option<f64>,
    stiffness: Option<Vec<f64>>,
    ste: Option<Vec<f64>>,
    sweep: Option<String>,
    transient_periods: Option<usize>,
    periods: Option<usize>,
    initial: Option<Vec<f64>>,
    starts: Option<usize>,
    r#box: Option<String>,
    design: Option<String>,
    seed: Option<u64>,
    basin: Option<String>,
    continuation: Option<String>,
    jump_threshold: Option<f64>,
) -> PyResult<PySdof> {
    let Checked::Cylindrical(p) = &pair.checked else {
        return Err(crate::errors::StageError::new_err(
            "sdof needs a cylindrical pair; this one is a face-gear pair",
        ));
    };
    let settings = SdofKeywords {
        worn_cycles,
        zeta,
        load,
        backlash,
        omega,
        ste_amplitude,
        stiffness,
        ste,
        sweep,
        transient_periods,
        periods,
        initial,
        starts,
        start_box: r#box,
        design,
        seed,
        basin,
        continuation,
        jump_threshold,
    }
    .settings()?;
    let (report, seconds) = timed(py, || sdof(&settings, Some(p), &|_| {}))?;
    Ok(PySdof { report, seconds })
}
