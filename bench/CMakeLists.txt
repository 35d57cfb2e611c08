# Benchmarks (TIERLINT_BUILD_BENCH=ON). bench/speed.py drives them.
# The yardstick: glslang alone, compiling to SPIR-V in one process.
add_executable(glslang_baseline glslang_baseline.cpp)
target_link_libraries(glslang_baseline PRIVATE glslang::glslang glslang::SPIRV
                                               glslang::glslang-default-resource-limits)
# Google Benchmark for the pipeline's stages, when libbenchmark-dev is installed.
find_package(benchmark CONFIG QUIET)
if(benchmark_FOUND)
  add_executable(tierlint_bench stages_bench.cpp)
  target_link_libraries(tierlint_bench PRIVATE tierlint_lib benchmark::benchmark_main)
  target_compile_definitions(tierlint_bench PRIVATE TIERLINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "Google Benchmark not found: bench/stages_bench.cpp is not built")
endif()
