"""wfm_core: titin-based muscle models (winding filament, series-titin, Hill), the
protocols they run, fitting, metrics, sweeps and bag analysis.

Needs numpy, scipy and numba (each model's physics is compiled, wfm_core.physics);
importing it never imports rclpy, mcap or message types (bag analysis brings mcap in
when it is used). The names below are imported when first used: a process that only
reads bags or protocols (the recorder, the protocol node) never loads the compiler.
Units are SI throughout (m, N, s); see wfm_core.units for the edge conversions.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"  # the one version: pyproject.toml reads it, package.xml is tested against it

# name -> the module that defines it
_PUBLIC = {
    "REALTIME_DT": "wfm_core.driver", "Simulation": "wfm_core.driver", "TrialRun": "wfm_core.driver",
    "run_protocol": "wfm_core.driver", "simulate": "wfm_core.driver",
    "MODEL_KINDS": "wfm_core.models", "MuscleModel": "wfm_core.models", "make_model": "wfm_core.models",
    "ParameterFileError": "wfm_core.parameters", "ParameterSet": "wfm_core.parameters",
    "load_parameter_set": "wfm_core.parameters",
    "Protocol": "wfm_core.protocols", "ProtocolFileError": "wfm_core.protocols", "Trial": "wfm_core.protocols",
    "load_protocol": "wfm_core.protocols",
}

if TYPE_CHECKING:
    from wfm_core.driver import REALTIME_DT, Simulation, TrialRun, run_protocol, simulate
    from wfm_core.models import MODEL_KINDS, MuscleModel, make_model
    from wfm_core.parameters import ParameterFileError, ParameterSet, load_parameter_set
    from wfm_core.protocols import Protocol, ProtocolFileError, Trial, load_protocol


def __getattr__(name: str) -> Any:
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'wfm_core' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *_PUBLIC])


__all__ = [
    "MODEL_KINDS", "REALTIME_DT", "MuscleModel", "ParameterFileError", "ParameterSet",
    "Protocol", "ProtocolFileError", "Simulation", "Trial", "TrialRun", "__version__", "load_parameter_set",
    "load_protocol", "make_model", "run_protocol", "simulate",
]
