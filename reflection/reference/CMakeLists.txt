# filled in by the reflection/reference work
