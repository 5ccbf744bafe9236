# An 8-car train of moving constant axle loads with CRH380A-like geometry
# (shared/reference/vehicle_wheel_rail.md). Include it inside a case's `train:` section.
formation:
  cars: 8
  car_length: 25.0        # m
  bogie_spacing: 17.5     # m
  wheelbase: 2.5          # m
  axle_load: 140.0e3      # N
