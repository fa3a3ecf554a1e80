# filled in by the engine/image work
