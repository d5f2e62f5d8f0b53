"""The differential tester: random GL call sequences run on glemu and on Mesa, compared.

See ``campaign.py`` for the loop, ``generator.py`` for what is generated, ``runner.py`` for
what is observed, and ``conformance/mesa_deviations.toml`` for the known deviations.
"""
