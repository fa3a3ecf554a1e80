# filled in by the reflection/solver work
