#!/usr/bin/env python3
"""Writes a SYNTHETIC crosswind force history for the fluid-structure replay case
(cases/crosswind/fsi_replay_car.yaml; format in docs/fsi.md).

Not from CFD or a wind tunnel: a documented stand-in so that the replay path has a realistic
input. One car (the CRH380A-like head car) at v = 350 km/h in a crosswind from the right
(beta_w = 90 deg) whose speed rises from 0 through a smooth gust: U(t) = U_peak * g(t), g a
cos^2 ramp up (t_on .. t_on + rise), a plateau, a cos^2 ramp down, plus a small deterministic
"buffeting" of two sines (labelled: not a turbulence model; subsystems/wind has that).

Loads by the quasi-steady formulas of shared/reference/aerodynamics.md section 2:
  U_rel^2 = v^2 + U^2, psi = atan(U / v), F_i = 1/2 rho U_rel^2 A0 C_Fi(psi), M_i = ... A0 d0 C_Mi,
with rho = 1.225 kg/m^3, A0 = 10 m^2, d0 = 3 m and SYNTHETIC coefficients linear in psi
(C_Fy = 3.0 psi, C_Fz = 1.5 psi, C_Mx,R = 2.0 psi about the reference point, psi in rad;
the order of the "plausible magnitudes" table there at small yaw, not a measured table).
Frame (docs/fsi.md): the car's track frame, right-handed, x forward, y left, z up; the wind from
the right blows towards +y (lee = left); a moment tipping the car to the lee side (left) is a
negative M_x in this frame. Moments about the reference point (car middle, track centre line,
rail-top level). Fx (drag) and My, Mz are left 0 (the synthetic case studies the lateral load).
"""
import argparse
import math


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--output", default="cases/crosswind/fsi_crosswind_forces.csv")
    ap.add_argument("--duration", type=float, default=2.5, help="s, covered time span (from 0)")
    ap.add_argument("--dt", type=float, default=2e-3, help="s, sample interval (the replay interpolates to the macro step)")
    ap.add_argument("--speed", type=float, default=350 / 3.6, help="m/s, train speed")
    ap.add_argument("--wind", type=float, default=25.0, help="m/s, peak crosswind speed")
    ap.add_argument("--t-on", type=float, default=0.3, help="s, gust start")
    ap.add_argument("--rise", type=float, default=0.4, help="s, ramp-up (and ramp-down) time")
    ap.add_argument("--plateau", type=float, default=0.6, help="s, plateau")
    a = ap.parse_args()

    rho, A0, d0 = 1.225, 10.0, 3.0

    def gust(t):
        s = t - a.t_on
        if s <= 0:
            return 0.0
        if s < a.rise:
            return math.sin(0.5 * math.pi * s / a.rise) ** 2
        s -= a.rise
        if s < a.plateau:
            return 1.0
        s -= a.plateau
        if s < a.rise:
            return math.cos(0.5 * math.pi * s / a.rise) ** 2
        return 0.0

    n = int(round(a.duration / a.dt))
    with open(a.output, "w") as f:
        f.write("# SYNTHETIC crosswind force history (scripts/make_fsi_crosswind_forces.py): not CFD, not measured.\n")
        f.write(f"# one car, v = {a.speed:.6g} m/s, crosswind from the right, peak {a.wind:g} m/s, gust at {a.t_on:g} s "
                f"(rise {a.rise:g} s, plateau {a.plateau:g} s); rho = {rho}, A0 = {A0} m^2, d0 = {d0} m;\n")
        f.write("# C_Fy = 3.0 psi, C_Fz = 1.5 psi, C_Mx = -2.0 psi (rad; synthetic). Frame: car track frame x forward, y left, z up;\n")
        f.write("# moments about the car middle on the track centre line at rail-top level. Units: s, N, N*m.\n")
        f.write("t,car0_Fx,car0_Fy,car0_Fz,car0_Mx,car0_My,car0_Mz\n")
        for i in range(n + 1):
            t = i * a.dt
            U = a.wind * (gust(t) * (1.0 + 0.05 * math.sin(2 * math.pi * 1.3 * t) + 0.03 * math.sin(2 * math.pi * 3.7 * t + 1.0)))
            urel2 = a.speed ** 2 + U ** 2
            psi = math.atan2(U, a.speed)
            q = 0.5 * rho * urel2 * A0
            fy, fz, mx = q * 3.0 * psi, q * 1.5 * psi, -q * d0 * 2.0 * psi
            f.write(f"{t:.17g},0,{fy:.17g},{fz:.17g},{mx:.17g},0,0\n")


if __name__ == "__main__":
    main()
