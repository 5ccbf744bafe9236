# Aerodynamic loads on the cars and the characteristic wind curve (coupling/aero_car,
# app/cwc_command): table reading, lee-rail identity, mirror, load transfer, rigid-car statics,
# the suspended car's quasi-static unloading, the CWC bisection against the closed forms; the line
# load on a flexible carbody's modes (closed form, independent quadrature, rigid part unchanged).
hstsim_add_gtest(test_aero_car
  SOURCES test_aero_car.cpp ${PROJECT_SOURCE_DIR}/tests/catenary/allocation_counter.cpp
  LIBS hstsim_app
  LABELS validation)
target_include_directories(test_aero_car PRIVATE ${PROJECT_SOURCE_DIR}/tests)
