# geoik_bench: ns per call of the subproblems and the UR solver, with Google Benchmark.
find_package(benchmark REQUIRED)
add_executable(geoik_bench bench.cpp bench_general_6r.cpp bench_sew_search.cpp)
target_link_libraries(geoik_bench PRIVATE geoik::geoik benchmark::benchmark)
target_compile_options(geoik_bench PRIVATE ${GEOIK_ARCH_FLAGS})
