# Aerodynamic loads on the cars and the characteristic wind curve (coupling/aero_car,
# app/cwc_command): table reading, lee-rail identity, mirror, load transfer, rigid-car statics,
# the suspended car's quasi-static unloading, the CWC bisection against the closed forms.
hstsim_add_gtest(test_aero_car
  SOURCES test_aero_car.cpp
  LIBS hstsim_app
  LABELS validation)
