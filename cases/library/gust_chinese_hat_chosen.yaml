# The "Chinese hat" gust of EN 14067-6 (shared/reference/aerodynamics.md §4) as data:
#   Δu(τ, s) = A σ_u exp(−√((C_t 2π f_c τ)² + (C_s 2π f_c s/ū)²)),  σ_u = I_u ū,
# τ time from the peak, s distance from the gust centre, ū = wind.mean.speed (at 4 m).
# CHOSEN — NOT EN 14067-6 ANNEX VALUES. The standard's normative annex was not available; the
# reference sheet gives only ranges [recall]: A ≈ 2.8–3.5, I_u ≈ 0.12–0.2 at 4 m, and nothing
# for f_c, C_t, C_s. The values below are the middle of those ranges and round numbers; replace
# them with the Annex values before any assessment. These are also the defaults of
# hstsim::wind::ChineseHatConfig, and every results file records them (wind_gust_chinese_hat).
# Include it inside a case's `wind.gust:` section and give the centre there, e.g.
#   wind:
#     mean: {speed: 20.0, direction: 90.0}
#     gust: {include: ../library/gust_chinese_hat_chosen.yaml, centre: 300.0}
# With ū = 20 m/s the peak increment is A I_u ū = 9 m/s and the length scale
# ℓ_g = ū/(2π f_c C_s) = 31.8 m (the gust exceeds 1 % of its peak over 2 ln(100) ℓ_g = 293 m).
shape: chinese_hat
stationary: true          # the CEN reading: fixed in space, the train runs through it
amplitude: 0.0            # m/s; 0 = A I_u ū
chinese_hat:
  peak_factor: 3.0               # A    [chosen — not an EN 14067-6 Annex value]
  intensity: 0.15                # I_u  [chosen — not an EN 14067-6 Annex value]
  characteristic_frequency: 0.1  # f_c, Hz [chosen — not an EN 14067-6 Annex value]
  time_decay: 1.0                # C_t  [chosen — not an EN 14067-6 Annex value]
  space_decay: 1.0               # C_s  [chosen — not an EN 14067-6 Annex value]
