#!/usr/bin/env python3
"""Spectral radius per step of the rails-structure exchange of coupling/track RailsOnTrackStructure
(track.rail_seat_exchange: held / midpoint) on a two-DOF model: the rail's share of one support
(mass m_r on the pad k_p, c_p) on the slab's share of one seat (mass m_s on its seat stiffness k_s,
damping c_s) on rigid ground - the model of coupled_system.md §2 with the seat in place of the
wheel. The stability argument and its conclusions: coupling/track/README.md.

Scheme per substructure step H (what the code does; both sides by ARKODE's SDIRK_2_1_2, the
track's default table, with the exchanged quantities held over the step):
  held:     the rail's fastener base = the seat's (u_s, v_s) at t_n; the slab's load = the fastener
            force k_p (w_r - u_s) + c_p (v_r - v_s) at t_n
  midpoint: both predicted to t_n + H/2 with their rates: u -> u + H/2 v (velocities as they are)
  secant:   the same, with the rate taken from the last two exchanged displacements,
            u -> u + (u_n - u_n-1)/2 (a damped predictor: bounded by the state at any omega H)
The rail treats its pad implicitly against the held base; the slab treats its seat spring
implicitly under the held force. Amplification matrix column by column from unit states.
Usage: python3 scripts/rail_seat_exchange_stability.py
"""
import numpy as np

# CRTS II values (the library's): one rail support, 0.65 m of CHN60 (60.64 kg/m), WJ-8 pad; the
# seat: 1.2e9 N/m (the slab's local stiffness on the mortar, subsystems/track README) with the
# mass that puts its heave at the slab's 213 Hz, and the mortar's damping per seat
# (83 kN s/m3 x 16.4 m2 / 20 seats).
m_r = 60.64 * 0.65
k_p, c_p = 6.0e7, 4.77e4
k_s = 1.2e9
m_s = k_s / (2 * np.pi * 213.0) ** 2
c_s = 8.3e4 * 16.4 / 20

A_TAB, B_TAB = [[1.0, 0.0], [-1.0, 1.0]], [0.5, 0.5]   # ARKODE SDIRK_2_1_2


def dirk(y, h, m, c, k, g):
    """One step of m x'' + c x' + k x = g (g held) by the DIRK table."""
    J = np.array([[0.0, 1.0], [-k / m, -c / m]])
    f = np.array([0.0, g / m])
    K = []
    for i in range(len(B_TAB)):
        rhs = y + h * sum(A_TAB[i][j] * K[j] for j in range(i))
        K.append(np.linalg.solve(np.eye(2) - h * A_TAB[i][i] * J, J @ rhs + f))
    return y + h * sum(B_TAB[i] * K[i] for i in range(len(B_TAB)))


def step(x, h, mode, scale):
    # x = [w_r, v_r, w_s, v_s, w_r_prev, w_s_prev] (the previous exchange's displacements)
    wr, vr, ws, vs, wr0, ws0 = x
    kp, ks = k_p * scale, k_s * scale
    if mode == "held":
        pr, ps = wr, ws
    elif mode == "midpoint":
        pr, ps = wr + 0.5 * h * vr, ws + 0.5 * h * vs
    else:  # secant
        pr, ps = wr + 0.5 * (wr - wr0), ws + 0.5 * (ws - ws0)
    # Rail: pad implicit against the held base (ps, vs): m w'' + c w' + k w = k ps + c vs.
    r1 = dirk(np.array([wr, vr]), h, m_r, c_p, kp, kp * ps + c_p * vs)
    # Slab: under the fastener force of the exchanged states.
    F = kp * (pr - ps) + c_p * (vr - vs)
    s1 = dirk(np.array([ws, vs]), h, m_s, c_s, ks, F)
    return np.array([r1[0], r1[1], s1[0], s1[1], wr, ws])


def radius(h, mode, scale=1.0):
    T = np.column_stack([step(e, h, mode, scale) for e in np.eye(6)])
    return max(abs(np.linalg.eigvals(T)))


def omega(scale):
    """Natural frequencies (rad/s) of the coupled two-DOF, undamped."""
    M = np.diag([m_r, m_s])
    K = scale * np.array([[k_p, -k_p], [-k_p, k_p + k_s * 1.0]])
    return np.sqrt(np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real))


if __name__ == "__main__":
    print(f"model: m_r {m_r:.1f} kg, k_p {k_p:.2e} N/m, m_s {m_s:.0f} kg, k_s {k_s:.2e} N/m (k_p/k_s = {k_p / k_s:.3f})")
    for scale in (1.0, 1000.0):
        w = omega(scale)
        print(f"\nstiffnesses x {scale:g}: coupled frequencies {w[0] / 2 / np.pi:.0f} / {w[1] / 2 / np.pi:.0f} Hz")
        print("   H [s]   omega_max*H   held      midpoint  secant")
        for h in (2.5e-5, 5e-5, 1e-4, 2e-4, 5e-4):
            print(f"  {h:.1e}   {w[1] * h:8.2f}   {radius(h, 'held', scale):.5f}   {radius(h, 'midpoint', scale):.5f}   {radius(h, 'secant', scale):.5f}")
    # Stability limit of midpoint in omega*H: scan the stiffness scale at H = 1e-4 s.
    print("\nmidpoint / secant at H = 1e-4 s against the scale of every stiffness (omega: the pad-on-seat mode):")
    for scale in (1, 3, 10, 30, 100, 300, 1000):
        w = omega(scale)
        print(f"  x{scale:5g}: omega_max*H {w[1] * 1e-4:6.2f}  held {radius(1e-4, 'held', scale):.5f}  "
              f"midpoint {radius(1e-4, 'midpoint', scale):.5f}  secant {radius(1e-4, 'secant', scale):.5f}")
