hstsim_add_gtest(test_traction
  SOURCES test_traction.cpp
  LIBS hstsim_subsystems
  LABELS validation)
