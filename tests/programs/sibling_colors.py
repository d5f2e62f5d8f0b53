"""A module beside the programs: found because a program's folder is on sys.path."""

BACKGROUNDS = [(0.2, 0.0, 0.0), (0.0, 0.2, 0.0), (0.0, 0.0, 0.2), (0.2, 0.2, 0.0)]
