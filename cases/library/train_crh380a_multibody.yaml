# CRH380A-like EMU for the multibody train (include it inside a case's `multibody_train:` section
# and add the formation, speed and scheme). Car types from the vehicle library; car ends from the
# longitudinal library's laws plus their attachment points. [seen]/[computed]/[chosen] as in
# shared/reference.
car_types:
  # shared/reference/vehicle_wheel_rail.md §1 gives one car's parameters; the motors' extra mass
  # and inertia are not on the sheet, so the motor and trailer types carry the same data under
  # their two names (the formation and the per-type model sharing are what they exercise).
  - {include: vehicle_crh380a.yaml, name: motor}
  - {include: vehicle_crh380a.yaml, name: trailer}
car_spacing: 25.0             # m [seen: "car length ~ 25 m"]
connection:
  coupler:                    # dense (tight-lock) coupler with elastomer draft gear
    stiffness: 1.0e7          # N/m [chosen: ~0.1 m draft-gear stroke at 1 MN]
    damping: 5.0e4            # N*s/m [chosen]
    slack: 0.002              # m total [chosen: tight-lock couplers have ~1-2 mm play]
  damper:                     # longitudinal end dampers, spring-damper-spring
    end_stiffness_1: 1.0e7    # N/m [chosen, rubber end mountings]
    end_stiffness_2: 1.0e7    # N/m [chosen]
    damping: 1.5e5            # N*s/m [chosen]
  damper_count: 2
  windshield:
    bending_stiffness: 5.0e4  # N*m/rad [chosen]
    friction_moment: 2.0e3    # N*m [chosen]
attachment:
  coupler_height: 1.0         # m [chosen: the usual 1000 mm coupler height of EMU dense couplers]
  coupler_pivot: 0.6          # m [chosen: pivots 1.2 m apart across the car gap]
  damper_height: 3.3          # m [chosen: CRH2-family end dampers sit high on the end walls]
  damper_lateral: 1.0         # m [chosen]
  damper_end: 0.3             # m [chosen]
