cmake_minimum_required(VERSION 3.16)
project(dsph VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# ./dsph test --sanitize: the core, the tool and the unit/command-line tests under
# AddressSanitizer (leaks included) and UndefinedBehaviorSanitizer, plus the libFuzzer targets
# of the file readers when the compiler is clang.  LAMMPS is not sanitized, so its plugin and
# tests are left out of this configuration.
option(DSPH_SANITIZE "ASan+UBSan build of the core, the tool and the unit/cli tests (with clang: fuzz targets)" OFF)
if(DSPH_SANITIZE)
  # -fno-sanitize-recover: a UBSan report ends the program, so the test that hit it fails
  # instead of printing and passing.  Line tables only: enough for file:line in the reports'
  # stack traces, and a quarter less compile time than full -g.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-gline-tables-only)
    set(DSPH_FUZZ ON)
  else()
    add_compile_options(-g1)
    message(STATUS "DSPH_SANITIZE with ${CMAKE_CXX_COMPILER_ID}: no fuzz targets (libFuzzer needs clang)")
  endif()
endif()

# The LAMMPS-independent core: kernels, neighbour search, operators.
add_library(dsph_core STATIC
  src/dsph_kernel.cpp
  src/dsph_cell_list.cpp
  src/dsph_operators.cpp
  src/dsph_particle_set.cpp
  src/dsph_materials.cpp
  src/dsph_sph.cpp)
target_include_directories(dsph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(dsph_core PUBLIC Eigen3::Eigen)
target_compile_options(dsph_core PRIVATE -Wall -Wextra)
set_target_properties(dsph_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The standalone operator tool behind `./dsph approx`.
add_library(dsph_csv STATIC src/dsph_particles_csv.cpp)
target_link_libraries(dsph_csv PUBLIC dsph_core)
target_compile_options(dsph_csv PRIVATE -Wall -Wextra)
add_executable(dsph-approx tools/dsph_approx.cpp)
target_link_libraries(dsph-approx PRIVATE dsph_csv)
target_compile_options(dsph-approx PRIVATE -Wall -Wextra)

# The Taylor bar's axisymmetric finite-element model (examples/taylor-bar): the mesh study
# of the benchmark's reference, sharing no code with the SPH.
add_executable(taylor-fe-reference examples/taylor-bar/fe_reference.cpp)
target_compile_options(taylor-fe-reference PRIVATE -Wall -Wextra)

# LAMMPS: the source tree (styles compile against its src/) and an install prefix
# (bin/lmp, lib/liblammps.so).  ./dsph build fills both from its cache.
set(DSPH_LAMMPS_SOURCE_DIR "" CACHE PATH "LAMMPS 4 Feb 2025 source tree root (holds src/ and cmake/)")
set(DSPH_LAMMPS_PREFIX "" CACHE PATH "install prefix of that LAMMPS (bin/lmp, lib/liblammps.so)")
set(DSPH_CACHE_DIR "" CACHE PATH "where ./dsph caches LAMMPS builds (the in-tree test builds there)")
if(DSPH_LAMMPS_SOURCE_DIR AND DSPH_SANITIZE)
  message(STATUS "DSPH_SANITIZE: LAMMPS is not sanitized, so its plugin and tests are not built")
elseif(DSPH_LAMMPS_SOURCE_DIR)
  find_package(LAMMPS CONFIG REQUIRED PATHS ${DSPH_LAMMPS_PREFIX} NO_DEFAULT_PATH)
  add_subdirectory(lammps-package)
else()
  message(STATUS "DSPH_LAMMPS_SOURCE_DIR not set: building the core and the tool only")
endif()

enable_testing()
add_subdirectory(tests)

# Paths for ./dsph (lmp, run, approx).
configure_file(cmake/dsph-paths.sh.in ${CMAKE_BINARY_DIR}/dsph-paths.sh @ONLY)
