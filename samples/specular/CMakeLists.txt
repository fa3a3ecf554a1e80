# filled in by the samples/specular work
