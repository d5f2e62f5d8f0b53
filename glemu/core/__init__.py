"""The state every stage reads: the context, its state groups, GL's enums and errors, and
the process-wide helpers under them (files written whole, Ctrl-C held back)."""
