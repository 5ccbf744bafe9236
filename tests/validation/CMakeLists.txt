hstsim_add_gtest(test_viaduct_validation
  SOURCES test_viaduct_validation.cpp
  LIBS hstsim_coupling
  LABELS validation)
target_include_directories(test_viaduct_validation PRIVATE ${PROJECT_SOURCE_DIR}/tests)
