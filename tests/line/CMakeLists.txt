hstsim_add_gtest(test_track_irregularity
  SOURCES test_track_irregularity.cpp
  LIBS hstsim_subsystems hstsim_io
  LABELS unit)

hstsim_add_gtest(test_alignment
  SOURCES test_alignment.cpp
  LIBS hstsim_subsystems hstsim_io
  LABELS unit)

hstsim_add_gtest(test_delayed_fir
  SOURCES test_delayed_fir.cpp
  LIBS hstsim_subsystems hstsim_io
  LABELS unit)

hstsim_add_gtest(test_section_statistics_unit
  SOURCES test_section_statistics_unit.cpp ../catenary/allocation_counter.cpp
  LIBS hstsim_subsystems hstsim_io
  LABELS unit)

hstsim_add_gtest(test_line_sections
  SOURCES test_line_sections.cpp
  LIBS hstsim_subsystems
  LABELS unit)
