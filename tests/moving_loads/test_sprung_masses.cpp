// Moving sprung masses (subsystems/moving_loads): the nonlinear Hertz contact with loss of
// contact against its closed form and an independent integration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hstsim/core/error.hpp"
#include "subsystems/moving_loads/moving_sprung_masses.hpp"

namespace {

using namespace hstsim;
using moving_loads::MovingSprungMasses;
using moving_loads::SprungMassAxle;
using moving_loads::SprungMassConfig;
using moving_loads::WheelRailInput;

SprungMassConfig standingAxle(SprungMassAxle::Contact contact) {
  SprungMassConfig c;
  c.speed = 0.0;
  c.axle_offsets = {0.0};
  c.axle.contact = contact;
  return c;
}

TEST(SprungMasses, HertzStaticCompressionIsTheClosedForm) {
  const SprungMassConfig c = standingAxle(SprungMassAxle::Contact::kHertz);
  MovingSprungMasses m("masses", c);
  const double p0 = 0.5 * (c.axle.wheel_mass + c.axle.sprung_mass) * c.gravity;  // static wheel load
  const double delta0 = c.axle.hertz_coefficient * std::pow(p0, 2.0 / 3.0);          // P = (δ/G)^1.5
  EXPECT_NEAR(m.model().staticCompression(), delta0, 1e-15);
  // The linearisation is the Hertz tangent at P0: dP/dδ = 1.5·δ^{1/2}/G^{3/2} = 1.5·P0^{1/3}/G.
  EXPECT_NEAR(m.model().contactStiffness(), 1.5 * std::sqrt(delta0) / std::pow(c.axle.hertz_coefficient, 1.5), 1e-6 * m.model().contactStiffness());
  m.initialize(0.0);
  const std::vector<WheelRailInput> rigid(2);
  m.setRailInput(0.0, rigid);
  EXPECT_NEAR(m.contactForce(0, 0), p0, 1e-9 * p0);
  // Standing on a rigid rail for 0.2 s: it stays in equilibrium (nothing drifts).
  for (int k = 0; k < 2000; ++k) m.advance(k * 1e-4, 1e-4);
  std::printf("Hertz static compression %.6e m (closed form %.6e m), wheel after 0.2 s at %.6e m, contact force %.3f N of %.3f N\n",
              m.model().staticCompression(), delta0, m.displacement()(0), m.contactForce(0, 0), p0);
  EXPECT_NEAR(m.displacement()(0), -delta0, 1e-12);
  EXPECT_NEAR(m.contactForce(0, 0), p0, 1e-6 * p0);
}

// At t = 0 the rail under both wheels drops by 2 mm (30 × the static compression) and stays:
// the wheelset lifts off, falls under its weight and the suspension preload, lands and
// bounces. Reference: the same two masses and contact law integrated independently (RK4 at
// 1 µs); the model runs at its default 0.1 ms.
TEST(SprungMasses, HertzContactIsLostUnderARailDropWithoutTension) {
  const double drop = 2e-3, h = 1e-4, T = 0.03;
  auto run = [&](SprungMassAxle::Contact contact, std::vector<double>& force, std::vector<double>& wheel) {
    const SprungMassConfig c = standingAxle(contact);
    MovingSprungMasses m("masses", c);
    m.initialize(0.0);
    const std::vector<WheelRailInput> dropped(2, WheelRailInput{-drop, 0.0});
    m.setRailInput(0.0, dropped);
    const int steps = static_cast<int>(std::lround(T / h));
    for (int k = 0; k < steps; ++k) {
      m.advance(k * h, h);
      force.push_back(m.contactForce(0, 0));
      wheel.push_back(m.displacement()(0));
    }
    return c;
  };
  std::vector<double> f, z, fl, zl;
  const SprungMassConfig c = run(SprungMassAxle::Contact::kHertz, f, z);
  run(SprungMassAxle::Contact::kLinearised, fl, zl);

  // Reference: y = (z_w, v_w, z_s, v_s), contact on both wheels.
  const SprungMassAxle& a = c.axle;
  const double G = a.hertz_coefficient, g = c.gravity;
  auto contactForce = [&](double zw) {
    const double d = -drop - zw;
    return d > 0 ? std::pow(d / G, 1.5) : 0.0;
  };
  auto rhs = [&](const double* s, double* d) {
    const double fs = a.suspension_stiffness * (s[2] - s[0]) + a.suspension_damping * (s[3] - s[1]);
    d[0] = s[1];
    d[1] = (fs + 2 * contactForce(s[0]) - a.wheel_mass * g) / a.wheel_mass;
    d[2] = s[3];
    d[3] = (-fs - a.sprung_mass * g) / a.sprung_mass;
  };
  const double p0 = 0.5 * (a.wheel_mass + a.sprung_mass) * g;
  const double d0 = G * std::pow(p0, 2.0 / 3.0);
  double y[4] = {-d0, 0.0, -d0 - a.sprung_mass * g / a.suspension_stiffness, 0.0};
  const double dt = 1e-6;
  std::vector<double> zref, fref;
  for (int k = 0, every = static_cast<int>(std::lround(h / dt)); k < static_cast<int>(std::lround(T / dt)); ++k) {
    double k1[4], k2[4], k3[4], k4[4], t[4];
    rhs(y, k1);
    for (int i = 0; i < 4; ++i) t[i] = y[i] + 0.5 * dt * k1[i];
    rhs(t, k2);
    for (int i = 0; i < 4; ++i) t[i] = y[i] + 0.5 * dt * k2[i];
    rhs(t, k3);
    for (int i = 0; i < 4; ++i) t[i] = y[i] + dt * k3[i];
    rhs(t, k4);
    for (int i = 0; i < 4; ++i) y[i] += dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if ((k + 1) % every == 0) {
      zref.push_back(y[0]);
      fref.push_back(contactForce(y[0]));
    }
  }
  auto firstContact = [](const std::vector<double>& F) {
    for (std::size_t k = 0; k < F.size(); ++k)
      if (F[k] > 0) return static_cast<long>(k);
    return -1L;
  };
  const long land = firstContact(f), land_ref = firstContact(fref);
  double zmax = 0, dz_flight = 0;
  for (long k = 0; k < land_ref; ++k) {
    zmax = std::max(zmax, std::abs(zref[static_cast<std::size_t>(k)] + d0));
    dz_flight = std::max(dz_flight, std::abs(z[static_cast<std::size_t>(k)] - zref[static_cast<std::size_t>(k)]));
  }
  const double fmin = *std::min_element(f.begin(), f.end()), fmin_lin = *std::min_element(fl.begin(), fl.end());
  const double fmax = *std::max_element(f.begin(), f.end()), fmax_ref = *std::max_element(fref.begin(), fref.end());
  std::printf("rail drop %.1f mm: contact lost for %.1f ms (reference %.1f ms); wheel in flight within %.2e m of the reference (fall %.3e m); "
              "landing peak %.1f kN (reference %.1f kN); smallest force %.3f N (linearised spring: %.1f kN, i.e. tension)\n",
              drop * 1e3, land * h * 1e3, land_ref * h * 1e3, dz_flight, zmax, fmax * 1e-3, fmax_ref * 1e-3, fmin, fmin_lin * 1e-3);
  ASSERT_GT(land_ref, 5);  // the reference does lose contact for more than half a millisecond
  // Loss of contact: no force at all in flight, never tension; the linear spring pulls.
  for (long k = 0; k + 1 < land; ++k) EXPECT_EQ(f[static_cast<std::size_t>(k)], 0.0) << k;
  EXPECT_GE(fmin, 0.0);
  EXPECT_LT(fmin_lin, -0.5 * p0);
  // Flight: a smooth fall integrated at 0.1 ms: landing within one step, the trajectory
  // within 1 % of the fall; the landing impact (contact stiffness ≈ 2e9 N/m, ωh ≈ 1) within 10 %.
  EXPECT_LE(std::abs(land - land_ref), 1);
  EXPECT_LT(dz_flight, 0.01 * zmax);
  EXPECT_NEAR(fmax, fmax_ref, 0.10 * fmax_ref);
}

TEST(SprungMasses, ContactStiffnessOnlyWithTheLinearisedContact) {
  SprungMassConfig c = standingAxle(SprungMassAxle::Contact::kHertz);
  c.axle.contact_stiffness = 1.4e9;
  try {
    MovingSprungMasses m("masses", c);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sprung_masses.axle.contact_stiffness: applies to contact: linearised only"), std::string::npos) << e.what();
  }
}

}  // namespace
