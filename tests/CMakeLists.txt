find_package(GTest REQUIRED)
include(GoogleTest)

set(DSPH_TEST_WORK_DIR ${CMAKE_BINARY_DIR}/test-work)
file(MAKE_DIRECTORY ${DSPH_TEST_WORK_DIR})

# Unit tests of the core.  NO_PRETTY_VALUES everywhere: a parameterised test is named by its
# suite's name generator (CMake would otherwise append the printed parameter to the name).
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
add_executable(dsph_unit_tests ${UNIT_TEST_SOURCES})
target_link_libraries(dsph_unit_tests PRIVATE dsph_core GTest::gtest_main)
gtest_discover_tests(dsph_unit_tests TEST_PREFIX "unit." NO_PRETTY_VALUES PROPERTIES LABELS unit)

# The command-line tool, driven as a user drives it.
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
add_executable(dsph_cli_tests ${CLI_TEST_SOURCES})
target_link_libraries(dsph_cli_tests PRIVATE dsph_csv GTest::gtest_main)
target_include_directories(dsph_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_compile_definitions(dsph_cli_tests PRIVATE
  DSPH_APPROX_EXE="$<TARGET_FILE:dsph-approx>"
  DSPH_TAYLOR_FE_EXE="$<TARGET_FILE:taylor-fe-reference>"
  DSPH_TEST_WORK_DIR="${DSPH_TEST_WORK_DIR}/cli")
add_dependencies(dsph_cli_tests dsph-approx taylor-fe-reference)
gtest_discover_tests(dsph_cli_tests TEST_PREFIX "cli." NO_PRETTY_VALUES PROPERTIES LABELS cli)

if(TARGET dsphplugin)
  find_program(DSPH_MPIEXEC NAMES mpirun mpiexec REQUIRED)
  set(LAMMPS_TEST_DEFINITIONS
    DSPH_LMP_EXE="${DSPH_LAMMPS_PREFIX}/bin/lmp"
    DSPH_PLUGIN_SO="$<TARGET_FILE:dsphplugin>"
    DSPH_APPROX_EXE="$<TARGET_FILE:dsph-approx>"
    DSPH_MPIEXEC="${DSPH_MPIEXEC}"
    DSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DSPH_TEST_WORK_DIR="${DSPH_TEST_WORK_DIR}/lammps")

  # LAMMPS through its library interface (serial, in process).
  file(GLOB LIBRARY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lammps/test_library_*.cpp)
  add_executable(dsph_lammps_library_tests ${LIBRARY_TEST_SOURCES})
  target_link_libraries(dsph_lammps_library_tests PRIVATE dsph_csv LAMMPS::lammps GTest::gtest_main)
  target_compile_definitions(dsph_lammps_library_tests PRIVATE ${LAMMPS_TEST_DEFINITIONS})
  target_include_directories(dsph_lammps_library_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  add_dependencies(dsph_lammps_library_tests dsphplugin dsph-approx)
  gtest_discover_tests(dsph_lammps_library_tests TEST_PREFIX "lammps.library." NO_PRETTY_VALUES PROPERTIES LABELS lammps)

  # LAMMPS as a user runs it: lmp and mpirun -np 2, with the plugin.
  file(GLOB LMP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lammps/test_lmp_*.cpp)
  add_executable(dsph_lammps_lmp_tests ${LMP_TEST_SOURCES})
  target_link_libraries(dsph_lammps_lmp_tests PRIVATE dsph_csv GTest::gtest_main)
  target_compile_definitions(dsph_lammps_lmp_tests PRIVATE ${LAMMPS_TEST_DEFINITIONS})
  target_include_directories(dsph_lammps_lmp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
  add_dependencies(dsph_lammps_lmp_tests dsphplugin dsph-approx)
  gtest_discover_tests(dsph_lammps_lmp_tests TEST_PREFIX "lammps.lmp." NO_PRETTY_VALUES PROPERTIES LABELS "lammps;mpi")

  add_test(NAME lammps.rpath_loads_our_liblammps
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/test_rpath.sh ${DSPH_LAMMPS_PREFIX}
      ${DSPH_LAMMPS_PREFIX}/bin/lmp $<TARGET_FILE:dsph_lammps_library_tests>)
  set_tests_properties(lammps.rpath_loads_our_liblammps PROPERTIES LABELS lammps)

  # Every style under valgrind memcheck: no uninitialised reads, no invalid accesses.
  add_test(NAME lammps.memcheck_every_style
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps/test_memcheck.sh ${DSPH_LAMMPS_PREFIX}/bin/lmp
      $<TARGET_FILE:dsphplugin> ${PROJECT_SOURCE_DIR}/potentials ${DSPH_TEST_WORK_DIR}/memcheck)
  set_tests_properties(lammps.memcheck_every_style PROPERTIES LABELS lammps TIMEOUT 600)
endif()

# examples/taylor-bar/taylor_python.py through LAMMPS's Python module (installed beside our
# LAMMPS by ./dsph build): drives in.taylor-bar, reads fix dsph's per-atom array with numpy,
# plots, and checks numpy's numbers against LAMMPS's.
if(TARGET dsphplugin)
  add_test(NAME examples.taylor_bar_python
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${DSPH_LAMMPS_PREFIX}/python LAMMPS_PLUGIN_PATH=${DSPH_PLUGIN_DIR}
      LAMMPS_POTENTIALS=${PROJECT_SOURCE_DIR}/potentials
      /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/taylor-bar/taylor_python.py --dx 0.8e-3 --t-end 10e-6
      --out ${DSPH_TEST_WORK_DIR}/examples/taylor-python --check)
  set_tests_properties(examples.taylor_bar_python PROPERTIES LABELS "examples;lammps")
endif()

# The in-tree route (make yes-dsph, then LAMMPS's CMake); its LAMMPS build is cached by
# the package's content, so it costs a LAMMPS build only when the package changes.
if(TARGET dsphplugin AND DSPH_CACHE_DIR)
  add_test(NAME intree.make_yes_dsph_build_and_run
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/intree/test_intree.sh ${DSPH_LAMMPS_SOURCE_DIR} ${DSPH_CACHE_DIR}
      ${DSPH_LAMMPS_PREFIX}/bin/lmp ${DSPH_PLUGIN_DIR} ${DSPH_TEST_WORK_DIR}/intree)
  set_tests_properties(intree.make_yes_dsph_build_and_run PROPERTIES LABELS intree TIMEOUT 3000)
endif()

if(DSPH_FUZZ)
  add_subdirectory(fuzz)
endif()

# examples/fig1 without its figures: asserts the Fig. 1 (2D/3D) and large-deformation numbers
# that examples/fig1/README.md reports (fig1.py --check lists every check).
# Not in the sanitize suite, which is the unit and command-line tests (and the fuzzers).
if(NOT DSPH_SANITIZE)
  add_test(NAME examples.fig1_cases
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/fig1/fig1.py --approx $<TARGET_FILE:dsph-approx>
      --out ${DSPH_TEST_WORK_DIR}/examples/fig1 --quick --check)
  set_tests_properties(examples.fig1_cases PROPERTIES LABELS examples)
endif()
