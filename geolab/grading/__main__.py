"""``python -m geolab.grading``: the same as ``geolab-grade``."""

import sys

from .grade import main

sys.exit(main())
