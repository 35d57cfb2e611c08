cmake_minimum_required(VERSION 3.22)
# The one place the project's URL is written: SARIF's tool.driver.informationUri,
# and under /blob/main/docs/rules/ each rule's helpUri (its page in this
# repository). A fork or mirror configures its own.
set(TIERLINT_HOMEPAGE_URL "https://github.com/tierlint/tierlint" CACHE STRING
    "The tierlint repository's URL (a GitHub repository: rule pages are <URL>/blob/main/docs/rules/)")
project(tierlint VERSION 0.1.0 HOMEPAGE_URL "${TIERLINT_HOMEPAGE_URL}" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(TIERLINT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TIERLINT_BUILD_BENCH "Build the benchmarks (bench/speed.py, the Google Benchmark stages)" OFF)
option(TIERLINT_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(TIERLINT_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(TIERLINT_MIMALLOC "Link mimalloc (libmimalloc-dev) as the allocator (not with sanitizers)" ON)

# UBSan's vptr check needs the typeinfo of every polymorphic class it sees, and
# the Debian glslang libraries are built without RTTI: it is left out.
if(TIERLINT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TIERLINT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TIERLINT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer plus ASan and UBSan on all of tierlint's code; the
  # Debian glslang/SPIRV-Tools libraries are not instrumented.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr
                      -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# All dependencies are Debian packages found in config mode; nothing is downloaded.
find_package(Threads REQUIRED)  # glslang's exported targets need it
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# libvalijson-dev, or its headers alone, unpacked by scripts/install-deps.sh.
find_package(valijson CONFIG REQUIRED HINTS ${PROJECT_SOURCE_DIR}/.deps/valijson/usr)
# glslang and spirv-opt allocate and free small objects by the million: with
# glibc's malloc, the allocator took a quarter of the CPU of a cold analysis
# (perf, issue #18), and mimalloc cut the analysis' CPU time by ~10%. Linked as
# a shared library ahead of libc, it replaces malloc for the whole process,
# the Debian glslang and SPIRV-Tools code included. The sanitizers bring their
# own allocator.
if(TIERLINT_MIMALLOC AND NOT TIERLINT_SANITIZE AND NOT TIERLINT_FUZZ)
  find_package(mimalloc CONFIG)
  if(NOT mimalloc_FOUND)
    message(FATAL_ERROR "mimalloc not found: scripts/install-deps.sh installs libmimalloc-dev "
                        "(or configure with -DTIERLINT_MIMALLOC=OFF for glibc's allocator)")
  endif()
  set(TIERLINT_ALLOCATOR mimalloc)
endif()

add_subdirectory(analyzer)

# The main job (scripts/demo.sh) needs no GoogleTest; scripts/test.sh installs it
# and reconfigures, and its ctest refuses to pass with no tests.
if(TIERLINT_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  if(GTest_FOUND)
    enable_testing()
    add_subdirectory(tests)
  else()
    message(STATUS "GoogleTest not found: the test suite is not built "
                   "(scripts/install-deps.sh --test installs libgtest-dev)")
  endif()
endif()
if(TIERLINT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TIERLINT_FUZZ)
  add_subdirectory(fuzz)
endif()
