# geoik_bench: ns per call of the subproblems and the UR solver, with Google Benchmark.
find_package(benchmark REQUIRED)
add_executable(geoik_bench bench.cpp bench_general_6r.cpp bench_sew_search.cpp)
# One translation unit (CMake's unity build): the three files share the benchmark library's
# and the core's templates, compiled once so (measured here: 81 CPU-s against 94 apart). The
# set-up builds it beside pip's modules, so the three files need not build side by side.
set_target_properties(geoik_bench PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_link_libraries(geoik_bench PRIVATE geoik::geoik benchmark::benchmark)
target_compile_options(geoik_bench PRIVATE ${GEOIK_ARCH_FLAGS})
