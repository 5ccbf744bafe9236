hstsim_add_gtest(test_viaduct_validation
  SOURCES test_viaduct_validation.cpp
  LIBS hstsim_coupling
  LABELS validation)
target_include_directories(test_viaduct_validation PRIVATE ${PROJECT_SOURCE_DIR}/tests)

hstsim_add_gtest(test_quickstart_integrators
  SOURCES test_quickstart_integrators.cpp
  LIBS hstsim_app
  LABELS validation)
target_include_directories(test_quickstart_integrators PRIVATE ${PROJECT_SOURCE_DIR}/tests)

hstsim_add_gtest(test_yang_yau
  SOURCES test_yang_yau.cpp
  LIBS hstsim_app
  LABELS validation)
target_include_directories(test_yang_yau PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_yang_yau PRIVATE HSTSIM_EXE="$<TARGET_FILE:hstsim>")
add_dependencies(test_yang_yau hstsim)
