"""Where the project's own files live: `config/` (parameter sets, protocols, node files)
and `data/` (the third-party recordings it validates against, data/README.md).

In a checkout or an editable install they sit beside the packages; in an ament_python
install (colcon) setup.py puts them under <prefix>/share/wfm_ros/.
"""

from __future__ import annotations

from pathlib import Path

PACKAGE_ROOT = Path(__file__).resolve().parents[1]


def resource_dir(name: str) -> Path:
    """`config` or `data`: the checkout's folder if there is one, else the install's."""
    beside = PACKAGE_ROOT / name
    if beside.is_dir():
        return beside
    # <prefix>/lib/pythonX.Y/site-packages/wfm_core/resources.py -> <prefix>/share/wfm_ros/<name>
    return Path(__file__).resolve().parents[4] / "share" / "wfm_ros" / name


CONFIG_DIR = resource_dir("config")
DATA_DIR = resource_dir("data")
HERZOG_LEONARD_DIR = DATA_DIR / "herzog_leonard_2002"
# Herzog & Leonard (2002) Fig. 7A (3 mm/s) and 7C (27 mm/s): what `wfm fit` and
# `wfm evaluate` read when no --data is given.
HERZOG_LEONARD_FILES = (HERZOG_LEONARD_DIR / "dataHerzogLeonard2002Figure7A.csv",
                        HERZOG_LEONARD_DIR / "dataHerzogLeonard2002Figure7C.csv")
KIRSCH_DIR = DATA_DIR / "kirsch_1994"
CAT_SOLEUS_SET = CONFIG_DIR / "parameter_sets" / "herzog_leonard2002_cat_soleus.yaml"

# The product's default muscle: the validation study's first choice held out
# (docs/validation.md, "The choice of model"; tests/ros/test_defaults.py keeps it so),
# for the nodes (wfm_ros.runtime.settings), the main job and the gymnasium environments.
DEFAULT_MODEL = "wfm-linear"
DEFAULT_PARAMETER_SET = ("parameter_sets/fitted/wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_"
                         "viscoelastic_tendon_per_session_fitted_fv_curvature_impedance_w2.yaml")
