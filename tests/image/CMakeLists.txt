# filled in by the tests/image work
