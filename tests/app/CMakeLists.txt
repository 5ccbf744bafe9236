hstsim_add_gtest(test_cli
  SOURCES test_cli.cpp test_report.cpp test_line.cpp test_section_statistics.cpp
  LIBS hstsim_app
  LABELS unit)
target_compile_definitions(test_cli PRIVATE
  HSTSIM_EXE="$<TARGET_FILE:hstsim>" HSTSIM_APP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_cli hstsim)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# ~20 min: the sliding window's memory over 1 km and 20 km.
hstsim_add_gtest(test_cli_long
  SOURCES test_cli_long.cpp
  LIBS hstsim_app
  LABELS long)
target_compile_definitions(test_cli_long PRIVATE
  HSTSIM_EXE="$<TARGET_FILE:hstsim>" HSTSIM_APP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_cli_long hstsim)
target_include_directories(test_cli_long PRIVATE ${PROJECT_SOURCE_DIR}/tests)
