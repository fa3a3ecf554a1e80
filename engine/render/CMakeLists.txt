# filled in by the engine/render work
