# Fluid–structure co-simulation (coupling/fsi): the split two-mass oscillator's orders of
# accuracy, implicit iterations against the monolithic solution, replay = direct run (unit).
hstsim_add_gtest(test_fsi_coupling
  SOURCES test_fsi_coupling.cpp
  LIBS hstsim_coupling
  LABELS unit)

# From the command line: the crosswind car driven by a replayed force history, restart after
# kill -9, replay of a reduced-order run's loads, a force file that does not cover the run.
hstsim_add_gtest(test_fsi_cli
  SOURCES test_fsi_cli.cpp
  LIBS hstsim_io hdf5::hdf5
  LABELS validation)
target_compile_definitions(test_fsi_cli PRIVATE
  HSTSIM_EXE="$<TARGET_FILE:hstsim>" HSTSIM_FSI_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_fsi_cli hstsim)
target_include_directories(test_fsi_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)
