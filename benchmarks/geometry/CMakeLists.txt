orrery_add_benchmark(geometry_benchmarks SOURCES bench_geometry.cpp LIBS orrery::geometry)
