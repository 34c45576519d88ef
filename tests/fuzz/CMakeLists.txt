# libFuzzer targets of the two file readers (DSPH_SANITIZE with clang only).  Each CTest test
# replays the committed corpus, then fuzzes for DSPH_FUZZ_SECONDS; new inputs and crash
# artifacts go under the build's fuzz/ directory, never into the committed corpus.
set(DSPH_FUZZ_SECONDS 20 CACHE STRING "how long each fuzz test fuzzes after replaying its corpus")

# The reader's source is compiled into its target with -fsanitize=fuzzer, which adds the
# coverage feedback libFuzzer steers by; the libraries stay without it, because its
# comparison tracing would slow the unit tests' 3D operator loops many times over.  The same
# source and entry point as in the libraries, compiled once more.
function(dsph_fuzz_target name reader library)
  add_executable(fuzz_${name} fuzz_${name}.cpp ${PROJECT_SOURCE_DIR}/src/${reader})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_compile_options(fuzz_${name} PRIVATE -Wall -Wextra -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${name}>
      ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict
      ${CMAKE_BINARY_DIR}/fuzz/${name} ${DSPH_FUZZ_SECONDS})
  math(EXPR timeout "${DSPH_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endfunction()

# What else a reader needs: Eigen (header only) for the materials; dsph_core, which does not
# hold the CSV reader (that is dsph_csv), for ParticleSet.
dsph_fuzz_target(materials dsph_materials.cpp Eigen3::Eigen)
dsph_fuzz_target(particles_csv dsph_particles_csv.cpp dsph_core)
