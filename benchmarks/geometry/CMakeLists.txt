orrery_add_benchmark(bench_geometry SOURCES bench_geometry.cpp LIBS orrery::geometry)
