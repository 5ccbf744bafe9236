hstsim_add_gtest(test_wheel_rail_contact
  SOURCES test_hertz.cpp test_kalker.cpp test_creep_force.cpp allocation_counter.cpp
  LIBS hstsim_coupling
  LABELS unit)
