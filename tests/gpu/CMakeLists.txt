# filled in by the tests/gpu work
