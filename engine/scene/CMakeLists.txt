# filled in by the engine/scene work
