hstsim_add_gtest(test_io_config
  SOURCES test_config_tree.cpp test_config_visitors.cpp
  LIBS hstsim_io
  LABELS unit)
target_compile_definitions(test_io_config PRIVATE IO_CONFIG_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
