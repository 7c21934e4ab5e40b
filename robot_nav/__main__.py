"""``python -m robot_nav`` is ``robot-nav``."""

import sys

from robot_nav.cli import main

sys.exit(main())
