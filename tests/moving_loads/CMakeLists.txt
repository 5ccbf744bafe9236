hstsim_add_gtest(test_moving_loads
  SOURCES test_sprung_masses.cpp
  LIBS hstsim_subsystems hstsim_io
  LABELS validation)
