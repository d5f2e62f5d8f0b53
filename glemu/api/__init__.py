"""Stage 1, the GL API: entry points that validate their arguments, then execute on the
current context or are compiled into the display list being built (see ``command``)."""
