"""The ``glemu`` command (``python -m glemu.cli``): render, run, compile, conform, bench."""
