# filled in by the tests/samples work
