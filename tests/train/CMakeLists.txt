hstsim_add_gtest(test_train
  SOURCES test_train.cpp
  LIBS hstsim_subsystems
  LABELS validation)
hstsim_add_gtest(test_multibody_train
  SOURCES test_multibody_train.cpp
  LIBS hstsim_coupling hstsim_io
  LABELS validation)
hstsim_add_gtest(test_multibody_traction
  SOURCES test_multibody_traction.cpp
  LIBS hstsim_coupling hstsim_io
  LABELS validation)
hstsim_add_gtest(test_line_speed
  SOURCES test_line_speed.cpp
  LIBS hstsim_coupling hstsim_io
  LABELS validation)
