hstsim_add_gtest(test_subsystems
  SOURCES test_viaduct_model.cpp test_moving_load_train.cpp
  LIBS hstsim_subsystems
  LABELS unit)
target_include_directories(test_subsystems PRIVATE ${PROJECT_SOURCE_DIR}/tests)
