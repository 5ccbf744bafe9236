hstsim_add_gtest(test_core
  SOURCES test_frame_element.cpp test_structural_integrator.cpp test_modal.cpp test_cosim.cpp
  LIBS hstsim_core
  LABELS unit)
