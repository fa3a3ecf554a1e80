# filled in by the tests/render work
