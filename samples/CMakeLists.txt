add_subdirectory(specular)   # the command-line tool build/bin/specular
add_subdirectory(bench)      # build/bin/specular_bench: the solver benchmark
