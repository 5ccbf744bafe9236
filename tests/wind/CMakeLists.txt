hstsim_add_gtest(test_wind_field
  SOURCES test_wind_field.cpp test_wind_spectra.cpp test_gust.cpp
  LIBS hstsim_subsystems
  LABELS unit)

hstsim_add_gtest(test_wind_validation
  SOURCES test_turbulent_field.cpp
  LIBS hstsim_subsystems hstsim_core
  LABELS validation)
