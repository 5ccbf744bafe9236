hstsim_add_gtest(test_wind_field
  SOURCES test_wind_field.cpp
  LIBS hstsim_subsystems
  LABELS unit)
