"""facegear: tooth contact analysis of face-gear drives and cylindrical spur pairs.

The Python face of the Rust engine ``facegear``: a :class:`Pair` (face-gear or
cylindrical, read and checked as the command line reads it), one method per stage of
the command line with its options as keywords and its defaults, results with NumPy
arrays, ``to_dict()`` equal to the command's ``summary.json`` and ``write(folder)``
writing the command's files; :func:`sweep` evaluates many parameter sets on the local
cores or on a Dask cluster.

Units are those of the command line: mm, N, MPa, s inside; degrees, rpm and N m where
the name says so (``dgamma_deg``, ``torque_nm``).

Example::

    import facegear
    pair = facegear.Pair.default()
    tca = pair.tca(de=0.05, dgamma_deg=0.02)
    print(tca.to_dict()["te_peak_to_peak_arcsec"])
    table = facegear.sweep(pair, [{"de": d} for d in (0.0, 0.05, 0.1)])
    table.write_csv("sweep.csv")

The memory budget is the process's, as ``--max-memory-gb`` is the command's:
``facegear.set_max_memory_gb(2.0)`` makes every later stage refuse (``OptionError``
naming ``max_memory_gb``, with the estimate) a model estimated above 2 GB before any
work; ``facegear.max_memory_gb()`` reads it.
"""

from ._facegear import (
    OptionError,
    PairError,
    StageError,
    __version__,
    max_memory_gb,
    set_max_memory_gb,
)
from ._pair import Pair, Result
from ._relief import relief_study
from ._sweep import Sweep, sweep

__all__ = [
    "OptionError",
    "Pair",
    "PairError",
    "Result",
    "StageError",
    "Sweep",
    "__version__",
    "max_memory_gb",
    "relief_study",
    "set_max_memory_gb",
    "sweep",
]
