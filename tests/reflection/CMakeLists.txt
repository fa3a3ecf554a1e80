# filled in by the tests/reflection work
