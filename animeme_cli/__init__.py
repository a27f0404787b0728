"""The ``animeme`` command line (``animeme_cli.main:main``), on top of every other package."""
