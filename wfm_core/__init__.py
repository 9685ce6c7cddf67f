"""wfm_core: titin-based muscle models (winding filament, series-titin, Hill) in numpy.

Pure numpy/scipy: importing it never imports rclpy, mcap or message types.
Units are SI throughout (m, N, s); see wfm_core.units for the edge conversions.
"""

from wfm_core.driver import ACCURATE_DT, REALTIME_DT, Simulation, TrialRun, run_protocol, simulate
from wfm_core.models import MODEL_KINDS, MuscleModel, make_model
from wfm_core.parameters import ParameterFileError, ParameterSet, load_parameter_set
from wfm_core.protocols import Protocol, ProtocolFileError, Trial, load_protocol

__version__ = "0.1.0"

__all__ = [
    "ACCURATE_DT", "MODEL_KINDS", "REALTIME_DT", "MuscleModel", "ParameterFileError", "ParameterSet",
    "Protocol", "ProtocolFileError", "Simulation", "Trial", "TrialRun", "__version__", "load_parameter_set",
    "load_protocol", "make_model", "run_protocol", "simulate",
]
