"""The Mesa reference harness: Mesa drawing the same scenes in worker processes, the one
rule images are judged by, the conformance suite and the benchmarks. Only the commands and
tests that compare with Mesa import it; rendering never does."""
