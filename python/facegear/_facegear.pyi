"""Stubs of the compiled module `facegear._facegear` (PyO3)."""

import os
from typing import Any

__version__: str

class PairError(ValueError):
    """A rejected gear pair; `field` is the dotted field name (None for a syntax error
    that names no key), `value` the rejected value as text (or None)."""

    field: str | None
    value: str | None

class OptionError(ValueError):
    """A stage option out of range: the library's limit, naming the keyword."""

class StageError(RuntimeError):
    """A stage that failed (or was asked of the wrong kind of pair)."""

class _Pair:
    toml: str
    """The pair file's text."""
    @property
    def kind(self) -> str: ...
    @property
    def name(self) -> str: ...
    @staticmethod
    def from_toml(text: str, origin: str = "<string>") -> _Pair: ...
    @staticmethod
    def from_file(path: str | os.PathLike[str]) -> _Pair: ...
    @staticmethod
    def default() -> _Pair: ...
    @staticmethod
    def spur_default() -> _Pair: ...
    @staticmethod
    def cylindrical_default() -> _Pair: ...
    def with_fields(self, fields: dict[str, Any]) -> _Pair: ...

class _Report:
    """A stage's report (the classes Tca, Geometry, Wear, LoadedContact, Stiffness,
    Dynamics, Pipeline, Hunting, CylindricalLtca, CylindricalStiffness,
    CylindricalRotor, CylindricalWear, Sdof)."""

    seconds: float
    """Wall time of the computation, s."""
    def summary(self) -> dict[str, Any]:
        """The summary (the keys and values of the stage's summary.json)."""
    def write(self, folder: str | os.PathLike[str]) -> None:
        """Writes the stage's files (the command line's writers), all or nothing."""
    def arrays(self) -> dict[str, Any]: ...
    def tables(self) -> dict[str, dict[str, Any]]: ...

def set_max_memory_gb(gb: float | None = None) -> None: ...
def max_memory_gb() -> float: ...
def geometry(pair: _Pair, **keywords: Any) -> _Report: ...
def tca(pair: _Pair, **keywords: Any) -> _Report: ...
def wear(pair: _Pair, **keywords: Any) -> _Report: ...
def ltca(pair: _Pair, **keywords: Any) -> _Report: ...
def stiffness(pair: _Pair, **keywords: Any) -> _Report: ...
def dynamics(pair: _Pair, **keywords: Any) -> _Report: ...
def pipeline(pair: _Pair, **keywords: Any) -> _Report: ...
def hunting(teeth: str, rpm: float) -> _Report: ...
def cylindrical_ltca(pair: _Pair, **keywords: Any) -> _Report: ...
def cylindrical_stiffness(pair: _Pair, **keywords: Any) -> _Report: ...
def rotor(pair: _Pair, **keywords: Any) -> _Report: ...
def cylindrical_wear(pair: _Pair, **keywords: Any) -> _Report: ...
def sdof(pair: _Pair, **keywords: Any) -> _Report: ...

class ReliefStudy:
    """The robust relief study prepared once (both members meshed and factorized, every
    design checked); share it between threads. ``designs_at`` gives the figures of every
    design (tip relief major) at one misalignment, as ``relief_designs_at`` does."""

    def __init__(
        self,
        pair: _Pair,
        *,
        tip_relief_um: list[float],
        lead_crowning_um: list[float],
        tip_relief_start_roll_deg: float | None = None,
        positions: int | None = None,
        torque_nm: float | None = None,
        grid: str | None = None,
        teeth: int | None = None,
        density: str | None = None,
    ) -> None: ...
    def designs_at(
        self,
        *,
        de: float = 0.0,
        dq: float = 0.0,
        dgamma_deg: float = 0.0,
        pinion_axial: float = 0.0,
    ) -> list[dict[str, Any]]:
        """Every design's figures at one misalignment (mm, mm, deg, mm); the GIL is
        released."""

def relief_designs_at(
    pair: _Pair,
    *,
    tip_relief_um: list[float],
    lead_crowning_um: list[float],
    tip_relief_start_roll_deg: float | None = None,
    de: float = 0.0,
    dq: float = 0.0,
    dgamma_deg: float = 0.0,
    pinion_axial: float = 0.0,
    positions: int | None = None,
    torque_nm: float | None = None,
    grid: str | None = None,
    teeth: int | None = None,
    density: str | None = None,
) -> list[dict[str, Any]]:
    """The loaded contact of every tip-relief x lead-crowning design (tip relief
    major) at one misalignment: per design ``loaded_te_peak_to_peak_arcsec``,
    ``interior_max_pressure_mpa``, ``max_pressure_mpa``, ``max_edge_force_fraction``,
    ``max_edge_force_n``, ``edge_positions``, ``edges``, ``pattern_centre_mm``,
    ``km_mean_n_per_m``. The GIL is released."""

def robust_relief(
    pair: _Pair,
    *,
    tip_relief_um: list[float],
    lead_crowning_um: list[float],
    misalignments: list[tuple[float, float, float, float]],
    tip_relief_start_roll_deg: float | None = None,
    percentile: float = 0.95,
    positions: int | None = None,
    torque_nm: float | None = None,
    grid: str | None = None,
    teeth: int | None = None,
    density: str | None = None,
) -> tuple[float, dict[str, Any], dict[str, Any]]:
    """The whole robust relief study in Rust over the misalignments (de mm, dq mm,
    dgamma deg, pinion axial mm): its wall time (s), the per-design percentile table
    and every (draw, design) row, as columns."""

def tca_loop_seconds(
    pair: _Pair, points: list[tuple[float, float, float]]
) -> tuple[float, list[str]]:
    """The TCA at each (de mm, dq mm, dgamma deg), one after the other in Rust: the
    wall time (s) and each summary.json text."""
