# filled in by the tests/scene work
