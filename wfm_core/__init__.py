"""wfm_core: titin-based muscle models (winding filament, series-titin, Hill), the
protocols they run, fitting, metrics, sweeps and bag analysis.

Needs numpy, scipy and numba (each model's physics is compiled, wfm_core.physics);
importing it never imports rclpy, mcap or message types (bag analysis brings mcap in
when it is used).
Units are SI throughout (m, N, s); see wfm_core.units for the edge conversions.
"""

from wfm_core.driver import REALTIME_DT, Simulation, TrialRun, run_protocol, simulate
from wfm_core.models import MODEL_KINDS, MuscleModel, make_model
from wfm_core.parameters import ParameterFileError, ParameterSet, load_parameter_set
from wfm_core.protocols import Protocol, ProtocolFileError, Trial, load_protocol

__version__ = "0.1.0"  # the one version: pyproject.toml reads it, package.xml is tested against it

__all__ = [
    "MODEL_KINDS", "REALTIME_DT", "MuscleModel", "ParameterFileError", "ParameterSet",
    "Protocol", "ProtocolFileError", "Simulation", "Trial", "TrialRun", "__version__", "load_parameter_set",
    "load_protocol", "make_model", "run_protocol", "simulate",
]
