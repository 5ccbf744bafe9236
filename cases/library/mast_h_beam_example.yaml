# A catenary mast as a uniform steel H-beam cantilever (subsystems/mast, issue 15). No mast data
# were found in the reference sheets (shared/reference/coupled_system.md §7: "library values are
# [chosen] and documented"); the section is a standard European wide-flange beam whose
# properties are recalled from the steel tables, the height and top mass are chosen. Include it
# inside a case's `masts:` section and set `foundation` there.
#
# HEB 260 [recall: steel section tables]: I_y = 14 920 cm^4 (strong axis), I_z = 5 135 cm^4,
# 93.0 kg/m; E = 2.1e11 Pa [recall]. The strong axis resists bending across the track (the
# cantilever's moment and the lateral pull of the wires bend the mast in the y-z plane).
height: 8.0                          # m [chosen]: deck level to the mast top
attachment_height: 8.0               # m [chosen]: the cantilever hinges near the top
bending_stiffness_lateral: 3.13e7    # N*m^2 = E I_y = 2.1e11 * 1.492e-4 [recall]
bending_stiffness_longitudinal: 1.08e7   # N*m^2 = E I_z = 2.1e11 * 5.135e-5 [recall]
mass_per_length: 93.0                # kg/m [recall]
top_mass: 100.0                      # kg [chosen]: cantilever tubes, registration and steady arm
                                     # (the wires' mass is in the catenary model)
damping_ratio: 0.02                  # [chosen]: bolted steel structure, 1-3 %
lateral_offset: 3.0                  # m [chosen]: mast base from the girder axis (+y)
base_height: 1.5                     # m [chosen]: deck surface above the girder's centroid
# Rayleigh frequencies with these values (3 EI/H^3 on (33/140) m H + M_t): lateral 4.11 Hz,
# longitudinal 2.41 Hz (hstsim validate prints nothing of them; the test
# Masts.RayleighFrequencyIsWithinOnePointFivePercentOfEulerBernoulli prints them).
