"""``python -m glemu.cli``."""

import sys

from .main import main

sys.exit(main())
