# The benchmark profiles live with the geometry tests; referenced, not copied.
set(HSTSIM_WHEEL_RAIL_PROFILES "${CMAKE_CURRENT_SOURCE_DIR}/../wheel_rail_geometry/data")

hstsim_add_gtest(test_wheel_rail_wheelset
  SOURCES test_wheelset_contact.cpp ../wheel_rail_contact/allocation_counter.cpp
  LIBS hstsim_coupling
  LABELS unit)
target_compile_definitions(test_wheel_rail_wheelset PRIVATE HSTSIM_WHEEL_RAIL_PROFILES="${HSTSIM_WHEEL_RAIL_PROFILES}")

# Manchester contact benchmark A-2.2 (S1002 / UIC60 1:40): prints the results table and, if the
# environment variable HSTSIM_MANCHESTER_TABLE names a file, writes it there as Markdown.
hstsim_add_gtest(test_wheel_rail_manchester
  SOURCES test_manchester_a22.cpp
  LIBS hstsim_coupling
  LABELS validation)
target_compile_definitions(test_wheel_rail_manchester PRIVATE HSTSIM_WHEEL_RAIL_PROFILES="${HSTSIM_WHEEL_RAIL_PROFILES}")
