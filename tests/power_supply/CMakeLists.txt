hstsim_add_gtest(test_power_supply
  SOURCES test_power_supply.cpp ../catenary/allocation_counter.cpp
  LIBS hstsim_subsystems hstsim_io
  LABELS validation)
