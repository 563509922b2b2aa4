cmake_minimum_required(VERSION 3.25)
project(occusim VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(OCCUSIM_WERROR "Treat warnings as errors" OFF)
option(OCCUSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OCCUSIM_FUZZ "Build the libFuzzer targets of fuzz/ (clang; scripts/fuzz.sh)" OFF)

# warnings as STYLE.md asks; -Werror in CI
set(OCCUSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(OCCUSIM_WERROR)
  list(APPEND OCCUSIM_WARNINGS -Werror)
endif()
if(OCCUSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OCCUSIM_FUZZ)
  # libFuzzer coverage and the sanitizers for everything; fuzz/CMakeLists.txt links the fuzzer's main
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Release builds (the benchmarks, scripts/bench.sh) are linked with link-time optimization: the
# time step calls across files (force elements, point kinematics), and inlining them there is
# 3-5 % of an event's CPU. Results are bit-identical: ISO C mode keeps -ffp-contract=off.
include(CheckIPOSupported)
check_ipo_supported(RESULT OCCUSIM_IPO_SUPPORTED LANGUAGES C)
if(OCCUSIM_IPO_SUPPORTED AND NOT OCCUSIM_SANITIZE AND NOT OCCUSIM_FUZZ)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
endif()

# POSIX (mkstemp, rename, mkdir, strdup) with strict C17
add_compile_definitions(_POSIX_C_SOURCE=200809L)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(CJSON REQUIRED IMPORTED_TARGET libcjson)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(SQLITE REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
find_package(OpenMP REQUIRED COMPONENTS C)
find_package(MPI COMPONENTS C)
option(OCCUSIM_MPI "Evaluate studies across MPI ranks (mpirun -n N occusim optimize)" ${MPI_C_FOUND})

# the data/ folder is read at run time; the build and the install both know where it is
set(OCCUSIM_DATA_DIR "${CMAKE_SOURCE_DIR}/data")
include(GNUInstallDirs)
set(OCCUSIM_INSTALL_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/occusim/data")
configure_file(src/core/config.h.in ${CMAKE_BINARY_DIR}/generated/occusim/config.h @ONLY)

add_subdirectory(src)
add_subdirectory(cli)
include(cmake/install.cmake)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
add_subdirectory(fuzz)
