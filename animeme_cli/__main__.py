"""``python -m animeme_cli ...``: the ``animeme`` command (the service starts its workers so)."""

import sys

from animeme_cli.main import main

sys.exit(main())
