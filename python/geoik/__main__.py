"""`python -m geoik`: the command line. The entry point, not part of the library: nothing
imports it, so the library still never imports geoik.evaluation."""

import sys

from geoik.evaluation.cli import main

sys.exit(main())
