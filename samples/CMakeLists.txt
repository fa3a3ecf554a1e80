add_subdirectory(specular)   # the command-line tool build/bin/specular
