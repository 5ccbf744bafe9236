# CRH380A-like EMU car (CRH2 family), rigid carbody. Parameters from
# shared/reference/vehicle_wheel_rail.md §1, tagged there [seen] (a public MATLAB parameter file
# "after a CRH2-380 SIMPACK model"). Values marked [chosen] are not on the sheet: chosen once
# here, documented, not tuned.
#
# Positions: bogie coordinates of the front bogie, left side, x forward from the bogie centre,
# y left from the track centre, z above the rail top; primary elements for the leading wheelset.
# The model mirrors them to every axlebox, both bogies and the right side (car_type_config.hpp).
name: crh380a
carbody:
  mass: 40840.0                       # kg
  inertia: [1.102e5, 1.666e6, 1.5722e6]  # kg*m^2, Ixx Iyy Izz
  height: 1.52                        # m, CoG above rail
bogie_frame:
  mass: 2280.0
  inertia: [1847.0, 1249.0, 2280.0]
  height: 0.51
wheelset:
  mass: 1901.8
  inertia: [685.0, 76.0, 685.0]       # Iyy: spin inertia as on the sheet
  height: 0.43                        # m: the wheel radius
bogie_semi_spacing: 8.75              # m: bogie centres 17.50 m apart
semi_wheelbase: 1.25                  # m: wheelbase 2.50 m
floor_height: 1.3                     # m [chosen]: floor level of an EMU car over the bogies
carbody_length: 25.0                  # m [seen: car length, as in library/carbody_crh380a_modes.yaml]: the roof a pantograph may stand on
carbody_width: 3.38                   # m [recall: outer width, as in the modal file]
carbody_height: 3.7                   # m [seen: 3700 mm height, traction_power.md §1]: the roof, for drawing the carbody

primary:
  # Coil spring per axlebox over the axle, y = 1.00 m (primary lateral span 2.00 m); acting at
  # the axle-centre height [chosen: the sheet gives no spring height].
  - name: coil_spring
    type: spring_damper
    point_lower: [1.25, 1.0, 0.43]
    point_upper: [1.25, 1.0, 0.43]
    stiffness: [0.98e6, 0.98e6, 1.176e6]   # N/m, Kx Ky Kz
    damping: [0.0, 0.0, 10.0e3]            # N*s/m, Cz
  # Axlebox-arm rubber node, 0.75 m from the bogie centre, at the node height 0.446 m.
  - name: axlebox_arm_node
    type: spring_damper
    point_lower: [0.75, 1.0, 0.446]
    point_upper: [0.75, 1.0, 0.446]
    stiffness: [13.72e6, 5.52e6, 0.0]
  # Primary vertical damper, 1.48 m from the bogie centre, lateral span 2.00 m: 19.6 kN*s/m up to
  # 0.1 m/s, then 14.7 kN*s/m, in series with 4.9 MN/m. End heights [chosen]: axle centre and
  # frame CoG.
  - name: vertical_damper
    type: series_damper
    axis: z
    point_lower: [1.48, 1.0, 0.43]
    point_upper: [1.48, 1.0, 0.51]
    series:
      stiffness: 4.9e6
      velocity: [0.0, 0.1, 1.0]            # m/s
      force: [0.0, 1960.0, 15190.0]        # N: 19.6 kN*s/m x 0.1, then +14.7 kN*s/m x 0.9

secondary:
  # Air spring per side, over the bogie centre [chosen: x = 0], lateral span 2.46 m, between
  # 0.80 m (frame) and 1.00 m (carbody). The sheet gives Kz 260 kN/m and Cz 40 kN*s/m, no
  # reservoir data: reservoir branch off (0), the damping as a parallel viscous element below.
  - name: air_spring
    type: air_spring
    point_lower: [0.0, 1.23, 0.80]
    point_upper: [0.0, 1.23, 1.00]
    air_spring:
      stiffness: 260.0e3
      reservoir_stiffness: 0.0
      orifice_damping: 1.0e4               # N*s/m, inactive with no reservoir stiffness
      shear_stiffness: 168.9e3             # N/m, Kx = Ky
  - name: air_spring_damping
    type: spring_damper
    point_lower: [0.0, 1.23, 0.80]
    point_upper: [0.0, 1.23, 1.00]
    damping: [0.0, 0.0, 40.0e3]
  # Yaw damper per side, lateral span 2.70 m, height 0.415 m: 2.4525 MN*s/m up to 0.004 m/s
  # (9.81 kN), then 49.95 kN*s/m, in series with 8.82 MN/m.
  - name: yaw_damper
    type: series_damper
    axis: x
    point_lower: [0.0, 1.35, 0.415]
    point_upper: [0.0, 1.35, 0.415]
    series:
      stiffness: 8.82e6
      velocity: [0.0, 0.004, 0.1]
      force: [0.0, 9810.0, 14605.2]        # N: 9.81 kN, then +49.95 kN*s/m x 0.096
  # Secondary lateral damper, 0.2 m from the bogie centre, heights 0.797 (frame) / 0.785 m
  # (carbody): 58.8 kN*s/m up to 0.1 m/s, then 24.6 kN*s/m, in series with 17.15 MN/m. One per
  # bogie on the centre line [chosen].
  - name: lateral_damper
    type: series_damper
    axis: y
    mirror_lateral: false
    point_lower: [0.2, 0.0, 0.797]
    point_upper: [0.2, 0.0, 0.785]
    series:
      stiffness: 17.15e6
      velocity: [0.0, 0.1, 1.0]
      force: [0.0, 5880.0, 28020.0]        # N: 5.88 kN, then +24.6 kN*s/m x 0.9
  # Traction rod, 7.882 MN/m, between 0.38 m (frame) and 0.3975 m (carbody); one per bogie on the
  # centre line [chosen].
  - name: traction_rod
    type: spring_damper
    mirror_lateral: false
    point_lower: [0.0, 0.0, 0.38]
    point_upper: [0.0, 0.0, 0.3975]
    stiffness: [7.882e6, 0.0, 0.0]
  - name: anti_roll_bar
    type: anti_roll_bar
    mirror_lateral: false
    bar:
      stiffness: 1.0e6                     # N*m/rad
  # Lateral bump stop at 0.68 m: 20 mm free play, then the sheet's force table.
  - name: lateral_stop
    type: bump_stop
    axis: y
    mirror_lateral: false
    point_lower: [0.0, 0.0, 0.68]
    point_upper: [0.0, 0.0, 0.68]
    stop:
      gap: 0.020
      deflection: [0.026, 0.032, 0.038, 0.044, 0.048]
      force: [2000.0, 5000.0, 11000.0, 25500.0, 49000.0]
