"""`python -m wfm_core.cli`: the `wfm` command."""

import sys

from wfm_core.cli import main

sys.exit(main())
