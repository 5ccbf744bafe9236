// The coupled track window (subsystems/track TrackStructure + Rail, coupling/track): checks
// against independent calculations — a monolithic static solve of rails + slabs + foundation,
// the force balance, the moving-force limit of the sprung masses, and the staggered exchange
// against much smaller steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/SparseLU>

#include "hstsim/core/error.hpp"
#include "hstsim/core/schema_validation.hpp"
#include "track_harness.hpp"

namespace {

using namespace hstsim;
using hstsim::test::TrackRun;

// Σ of both rails' longitudinal fastener forces on their seats (N, +x).
double longitudinalFastenerSum(const track::Rail& rails) {
  double sum = 0;
  std::vector<track::FastenerForce> f(rails.model().supportCount());
  for (int r = 0; r < 2; ++r) {
    rails.fastenerForces(r, f);
    for (const track::FastenerForce& ff : f) sum += ff.longitudinal;
  }
  return sum;
}

// Three slabs on an embankment, loads vertical: small enough for a monolithic reference.
track::TrackConfig embankmentTrack(int slabs = 3) {
  track::TrackConfig c;
  c.foundation = track::Foundation::kEmbankment;
  c.slab_count = slabs;
  c.substructure_interval = 1;
  c.integrator.max_step = 1e-4;
  return c;
}

moving_loads::MovingLoadConfig standingAxle(double x, double load) {
  moving_loads::MovingLoadConfig m;
  m.speed = 0.0;
  m.start = x;
  m.axle_offsets = {0.0};
  m.axle_loads = {load};
  return m;
}

// Monolithic static solution of rails + slabs + foundation with the fasteners as matrix
// couplings: the fastener energy ½k(ρᵀq_r − gᵀq_s)² for every rail, support and direction
// (vertical, lateral, roll, longitudinal), ρ the rail's modal row (sine values; the axial
// cosines), g the seat's work-conjugate load vector (unit force through
// SlabFe::addFastenerForce). Independent of the exchange code of coupling/track. Under a
// vertical load the longitudinal part matters too: the slab's top surface, bending, moves
// along the line (u + t/2·θy) and drags the rails axially (1.8e-4 of the rail deflection here).
struct StaticReference {
  Vector rail_q, structure_q;
};
StaticReference monolithicStatic(const track::TrackConfig& cfg, double x, double axle_load) {
  // The rail with its fasteners in K (k·ΦᵀΦ, the rail tests' validated form), whatever the
  // dynamic run uses.
  track::RailConfig rc = cfg.railConfig();
  rc.fastener_coupling = track::FastenerCoupling::kMatrix;
  const track::RailModal rail(rc);
  const track::TrackStructureModel st(cfg, nullptr);
  const Index nr = rail.dofCount(), ns = st.dofCount(), n = nr + ns;
  TripletAssembler K(n);
  auto addAll = [&](const SparseMatrix& m, Index o) {
    for (int col = 0; col < m.outerSize(); ++col)
      for (SparseMatrix::InnerIterator it(m, col); it; ++it) K.add(o + it.row(), o + it.col(), it.value());
  };
  addAll(rail.stiffness(), 0);
  addAll(st.stiffness(), nr);
  const track::FastenerSet& f = cfg.rail.fasteners;
  const double kd[4] = {f.vertical_stiffness, f.lateral_stiffness, f.roll_stiffness, f.longitudinal_stiffness};
  const track::RailDirection dirs[4] = {track::RailDirection::kVertical, track::RailDirection::kLateral, track::RailDirection::kTorsion,
                                        track::RailDirection::kAxial};
  const int count = cfg.slab.fasteners.count;
  for (int r = 0; r < 2; ++r)
    for (std::size_t j = 0; j < rail.supportCount(); ++j) {
      const slab::SlabFe& s = st.slab(static_cast<int>(j) / count);
      const std::size_t seat = static_cast<std::size_t>(r * count) + j % static_cast<std::size_t>(count);
      const Index so = nr + st.slabOffset(static_cast<int>(j) / count);
      for (int d = 0; d < 4; ++d) {
        std::vector<double> phi(static_cast<std::size_t>(rail.modeCount(dirs[d])));
        rail.modeValues(dirs[d], rail.supportChainage(j), phi);
        const Index ro = rail.dofOffset(r, dirs[d]);
        Vector g = Vector::Zero(s.dofCount());
        slab::FastenerLoad unit;
        (d == 0 ? unit.vertical : d == 1 ? unit.lateral : d == 2 ? unit.moment : unit.longitudinal) = 1.0;
        s.addFastenerForce(seat, unit, g);
        for (Index a = 0; a < g.size(); ++a) {
          if (g(a) == 0.0) continue;
          for (std::size_t k = 0; k < phi.size(); ++k) {
            K.add(ro + static_cast<Index>(k), so + a, -kd[d] * phi[k] * g(a));
            K.add(so + a, ro + static_cast<Index>(k), -kd[d] * phi[k] * g(a));
          }
          for (Index b = 0; b < g.size(); ++b)
            if (g(b) != 0.0) K.add(so + a, so + b, kd[d] * g(a) * g(b));
        }
      }
    }
  Vector load = Vector::Zero(n);
  for (int r = 0; r < 2; ++r) {
    std::vector<double> phi(static_cast<std::size_t>(rail.modeCount(track::RailDirection::kVertical)));
    rail.modeValues(track::RailDirection::kVertical, x, phi);
    for (std::size_t k = 0; k < phi.size(); ++k) load(rail.dofOffset(r, track::RailDirection::kVertical) + static_cast<Index>(k)) = -0.5 * axle_load * phi[k];
  }
  Eigen::SparseLU<SparseMatrix> lu(K.build());
  EXPECT_EQ(lu.info(), Eigen::Success);
  const Vector q = lu.solve(load);
  return {q.head(nr), q.tail(ns)};
}

TEST(TrackCoupled, StandingAxleMatchesMonolithicStaticSolutionAndBalancesForces) {
  const track::TrackConfig cfg = embankmentTrack();
  const double x = cfg.start + 1.5 * cfg.slabPitch() + 0.02;  // mid window, between two seats
  const double P = 140e3;
  const moving_loads::MovingLoadConfig axle = standingAxle(x, P);
  TrackRun run(cfg, nullptr, 1e-4, &axle, nullptr);
  // The slowest mode (slabs + base plates heaving on the subgrade, ≈ 36 Hz, ζ ≈ 0.17) has
  // decayed to e^(−0.17·2π·36·0.25) ≈ 6e-5 of the initial transient after 0.25 s.
  for (int k = 0; k < 2500; ++k) run.scheduler->step();
  const StaticReference ref = monolithicStatic(cfg, x, P);
  const track::RailModal& rm = run.rails->model();
  const auto qr = run.rails->displacement();
  const Vector vr0 = Vector::Zero(qr.size());
  const double w_dyn = rm.railMotion(0, x, qr, vr0).vertical;
  const double w_ref = rm.railMotion(0, x, ref.rail_q, vr0).vertical;
  const auto& sm = run.structure->model();
  const Vector vs0 = Vector::Zero(sm.dofCount());
  const std::size_t seat = 14;  // a seat next to the load (x = 0.3 + 14·0.65 = 9.40 m)
  const double s_dyn = sm.seatMotion(0, seat, run.structure->displacement(), vs0).vertical;
  const double s_ref = sm.seatMotion(0, seat, ref.structure_q, vs0).vertical;
  const double reaction = sm.foundationVerticalReaction(run.structure->displacement(), run.structure->velocity(), run.scheduler->time());
  const double mortar = sm.mortarVerticalForce(run.structure->displacement(), run.structure->velocity());
  std::printf("rail under the load %.6e m (monolithic %.6e), seat %zu %.6e m (monolithic %.6e), mortar %.1f N, subgrade %.1f N, P %.0f N\n",
              w_dyn, w_ref, seat, s_dyn, s_ref, mortar, reaction, P);
  // At rest the staggered exchange's fixed point is the monolithic static solution; what is
  // left is the decayed transient (< 1e-3 relative, above): 0.2 %.
  EXPECT_NEAR(w_dyn, w_ref, 2e-3 * std::abs(w_ref));
  EXPECT_NEAR(s_dyn, s_ref, 2e-3 * std::abs(s_ref));
  // Statics: the mortar layers and the subgrade carry the axle load (0.2 %, the same margin).
  EXPECT_NEAR(mortar, P, 2e-3 * P);
  EXPECT_NEAR(reaction, P, 2e-3 * P);
  // Order of magnitude against a beam on a two-layer foundation: rail on k_f/a over a
  // rigid-body slab + base plate on the subgrade: w ≈ Pβ/(2k) per rail + P/(k_sub A) ≈ 0.65 mm.
  EXPECT_LT(w_dyn, -0.4e-3);
  EXPECT_GT(w_dyn, -1.0e-3);
}

// Braking (issue 14): a standing 140 kN axle pushing the rails forward by 0.2 × its load at the
// running surface, on 3 slabs on an embankment, started in the static state and run for 0.25 s.
// Longitudinal force path: wheels → rails (axial, free window ends) → fasteners → slab seats →
// mortar → base plates → subgrade. At rest every link carries the whole braking force: the
// rails' free ends pass nothing on (the translation is in their basis: exact for any
// truncation), the slabs and base plates are free bodies on their layers. Tolerance 1e-6 of
// the force: the static preload's convergence (1e-10 relative change) and the decayed start
// (the run starts in the static state; the slowest longitudinal mode, the slab row on the
// mortar and subgrade in shear, has decayed many times over in 0.25 s).
TEST(TrackCoupled, BrakingForceOfAStandingAxleReachesTheSubgrade) {
  const track::TrackConfig cfg = embankmentTrack();
  const double x = cfg.start + 1.5 * cfg.slabPitch() + 0.02;  // mid window, between two seats
  const double P = 140e3, mu = 0.2, F = mu * P;
  moving_loads::MovingLoadConfig axle = standingAxle(x, P);
  axle.braking_ratio = mu;
  TrackRun run(cfg, nullptr, 1e-4, &axle, nullptr);
  const track::RailModal& rm = run.rails->model();
  auto fastenerSum = [&] { return longitudinalFastenerSum(*run.rails); };
  const double u0 = run.rails->railMotion(0, x).longitudinal, sum0 = fastenerSum();
  for (int k = 0; k < 2500; ++k) run.scheduler->step();
  const auto& sm = run.structure->model();
  const auto q = run.structure->displacement(), v = run.structure->velocity();
  const double u = run.rails->railMotion(0, x).longitudinal, sum = fastenerSum();
  const double mortar = sm.mortarLongitudinalForce(q, v), subgrade = sm.subgradeLongitudinalReaction(q, v);
  double seat_max = 0, fx_max = 0;
  std::vector<track::FastenerForce> f(rm.supportCount());
  run.rails->fastenerForces(0, f);
  for (std::size_t j = 0; j < rm.supportCount(); ++j) {
    seat_max = std::max(seat_max, sm.seatMotion(0, j, q, v).longitudinal);
    fx_max = std::max(fx_max, std::abs(f[j].longitudinal));
  }
  std::printf("braking %.0f N: rail axial under the axle %.4e m (start %.4e), seats up to %.4e m; fasteners %.4f N (start %.4f), "
              "largest %.1f N; mortar %.4f N, subgrade %.4f N\n",
              F, u, u0, seat_max, sum, sum0, fx_max, mortar, subgrade);
  EXPECT_NEAR(sum0, F, 1e-6 * F);
  EXPECT_NEAR(sum, F, 1e-6 * F);
  EXPECT_NEAR(mortar, F, 1e-6 * F);
  EXPECT_NEAR(subgrade, F, 1e-6 * F);
  // Forward, and the rail moves more than its seats (the fasteners' 9.75 MN/m in series).
  EXPECT_GT(u, 0.0);
  EXPECT_GT(u, seat_max);
  EXPECT_NEAR(u, u0, 1e-6 * std::abs(u0));
}

TEST(TrackCoupled, TinySprungMassesActLikeMovingConstantLoads) {
  track::TrackConfig cfg = embankmentTrack();
  const double v = 80.0, P = 130e3;
  moving_loads::MovingLoadConfig loads = standingAxle(cfg.start + 2.0, P);
  loads.speed = v;
  moving_loads::SprungMassConfig masses;
  masses.speed = v;
  masses.start = cfg.start + 2.0;
  masses.axle_offsets = {0.0};
  // Masses of 1 kg each with "gravity" P/2 kg: the axle load is P while inertia is ~1e-5 of a
  // real vehicle's, so the contact force must equal P (the limit M → 0 of a moving mass).
  masses.axle.wheel_mass = 1.0;
  masses.axle.sprung_mass = 1.0;
  masses.gravity = P / 2.0;
  masses.axle.contact = moving_loads::SprungMassAxle::Contact::kLinearised;
  masses.axle.contact_stiffness = 1.45e9;
  // Start both at static equilibrium on the deflected track: let them stand first (speed 0).
  TrackRun a(cfg, nullptr, 1e-4, &loads, nullptr);
  TrackRun b(cfg, nullptr, 1e-4, nullptr, &masses);
  double peak = 0, diff = 0;
  const double x_probe = cfg.start + 1.5 * cfg.slabPitch();
  const Vector z = Vector::Zero(a.rails->model().dofCount());
  for (int k = 0; k < 1500; ++k) {  // 0.15 s: 12 m at 80 m/s
    a.scheduler->step();
    b.scheduler->step();
    const double wa = a.rails->model().railMotion(0, x_probe, a.rails->displacement(), z).vertical;
    const double wb = b.rails->model().railMotion(0, x_probe, b.rails->displacement(), z).vertical;
    peak = std::max(peak, std::abs(wa));
    diff = std::max(diff, std::abs(wa - wb));
  }
  std::printf("rail deflection at x = %.2f m: peak %.4e m, largest difference moving load vs tiny masses %.3e m (%.3f %%)\n", x_probe,
              peak, diff, 100 * diff / peak);
  // Residual differences: the masses' inertia (2 kg against the rail's ≈ 40 kg per support)
  // and the contact spring's own compliance (P/2k_H rides along); 1 % of the peak.
  EXPECT_LT(diff, 0.01 * peak);
  EXPECT_GT(peak, 3e-4);
}

// The exchanges are staggered: fastener forces / seat motion every substructure_interval
// macro steps, contact forces / rail motion every macro step. A run at 1e-4 s (5 steps per
// substructure exchange) against one at 2.5e-5 s exchanging every step, with the SUNDIALS
// rails: two CRH380A axles entering from the rigid approach at 350 km/h over 0.15 s.
struct StaggeredComparison {
  double fa = 0, fb = 0, wa = 0, wb = 0, dw = 0, sa = 0, sb = 0, ds = 0;  // contact, rail, seat
};
StaggeredComparison againstFineStepReference(track::TrackConfig coarse) {
  coarse.substructure_interval = 5;
  coarse.integrator.max_step = 5e-4;
  track::TrackConfig fine = embankmentTrack();
  fine.rail.stepping = track::RailStepping::kImplicit;  // the reference: SUNDIALS ESDIRK3, 25 µs everywhere
  fine.rail.integrator.table = DirkTable::kEsdirk3;
  fine.integrator.table = DirkTable::kEsdirk3;
  fine.rail.integrator.max_step = 2.5e-5;
  fine.integrator.max_step = 2.5e-5;
  moving_loads::SprungMassConfig m;
  m.speed = 350.0 / 3.6;
  m.start = coarse.start - 1.0;  // enters from the rigid approach
  m.axle_offsets = {0.0, 2.5};
  moving_loads::SprungMassConfig mf = m;
  mf.integrator.max_step = 2.5e-5;
  TrackRun a(coarse, nullptr, 1e-4, nullptr, &m);
  TrackRun b(fine, nullptr, 2.5e-5, nullptr, &mf);
  StaggeredComparison r;
  const double x_probe = coarse.start + 1.5 * coarse.slabPitch();
  const Vector z = Vector::Zero(a.rails->model().dofCount());
  for (int k = 0; k < 1500; ++k) {  // 0.15 s: 14.6 m
    a.scheduler->step();
    for (int i = 0; i < 4; ++i) b.scheduler->step();
    r.fa = std::max(r.fa, std::abs(a.masses->contactForce(0, 0) - 0.5 * a.masses->model().staticAxleLoad()));
    r.fb = std::max(r.fb, std::abs(b.masses->contactForce(0, 0) - 0.5 * b.masses->model().staticAxleLoad()));
    const double xa = a.rails->model().railMotion(0, x_probe, a.rails->displacement(), z).vertical;
    const double xb = b.rails->model().railMotion(0, x_probe, b.rails->displacement(), z).vertical;
    r.wa = std::max(r.wa, std::abs(xa));
    r.wb = std::max(r.wb, std::abs(xb));
    r.dw = std::max(r.dw, std::abs(xa - xb));
    if (k % 5 == 4) {  // a seat of the middle slab, at the substructure's step ends
      const double ya = a.structure->model().seatMotion(0, 12, a.structure->displacement(), a.structure->velocity()).vertical;
      const double yb = b.structure->model().seatMotion(0, 12, b.structure->displacement(), b.structure->velocity()).vertical;
      r.sa = std::max(r.sa, std::abs(ya));
      r.sb = std::max(r.sb, std::abs(yb));
      r.ds = std::max(r.ds, std::abs(ya - yb));
    }
  }
  std::printf("dynamic contact force amplitude %.1f N (1e-4 s, substructure 5e-4 s) vs %.1f N (2.5e-5 s); rail peak %.4e vs %.4e m, "
              "largest difference %.2e m (%.2f %%); seat peak %.4e vs %.4e m, difference %.2e m (%.2f %%)\n",
              r.fa, r.fb, r.wa, r.wb, r.dw, 100 * r.dw / r.wb, r.sa, r.sb, r.ds, 100 * r.ds / r.sb);
  return r;
}

// The SUNDIALS rails (stepping: implicit, the reference scheme) and slabs, both SDIRK2.
TEST(TrackCoupled, StaggeredExchangeConvergesToFineStepReference) {
  track::TrackConfig coarse = embankmentTrack();
  coarse.rail.stepping = track::RailStepping::kImplicit;
  ASSERT_EQ(coarse.rail.integrator.table, DirkTable::kSdirk2);
  ASSERT_EQ(coarse.integrator.table, DirkTable::kSdirk2);
  const StaggeredComparison r = againstFineStepReference(coarse);
  // Bounded (a growing staggered instability would blow up within the 1500 exchanges) and
  // converged: the rail deflection history within 2 % of its peak; the dynamic part of the
  // contact force (entry onto the window, support passing) within 10 % of the fine run's.
  EXPECT_LT(r.dw, 0.02 * r.wb);
  EXPECT_NEAR(r.fa, r.fb, 0.10 * r.fb);
}

// The defaults: the rails by mode groups (rail_stepper.hpp: the fasteners exactly inside each
// group, the rails' table — SDIRK2 — as a fixed linear map at the macro step 0.1 ms), slabs +
// foundation SDIRK2 every 0.5 ms, against the same reference. (This passed with Alexander's SDIRK2 too,
// which diverged in longer runs: the next test.)
TEST(TrackCoupled, ModeGroupRailsConvergeToFineStepReference) {
  const track::TrackConfig coarse = embankmentTrack();
  ASSERT_EQ(coarse.rail.stepping, track::RailStepping::kModeGroups);
  ASSERT_EQ(coarse.rail.integrator.table, DirkTable::kSdirk2);
  ASSERT_EQ(coarse.integrator.table, DirkTable::kSdirk2);
  {
    const track::Rail probe("rail", coarse.railConfig());
    ASSERT_NE(probe.stepper(), nullptr);
    EXPECT_FALSE(probe.stepper()->hasRemainder());  // the rail window is whole support cells
  }
  const StaggeredComparison r = againstFineStepReference(coarse);
  // The bounds of the run above (the same exchange scheme). The seat follows the slabs' 0.5 ms
  // steps and the held fastener forces, not the rails' scheme: within 5 % of its peak (a bound
  // for the exchange, not a physical tolerance; measured 2.65 %).
  EXPECT_LT(r.dw, 0.02 * r.wb);
  EXPECT_NEAR(r.fa, r.fb, 0.10 * r.fb);
  EXPECT_LT(r.ds, 0.05 * r.sb);
}

// The staggered wheel–rail exchange is weakly unstable near the pinned-pinned frequency
// (≈ 960 Hz, ωh ≈ 0.6 at 0.1 ms) and relies on the rail integrator's damping there
// (subsystems/track/README.md). The mode-group stepper once used Alexander's SDIRK2
// (|R(iωh)| = 0.9995 at ωh = 0.6) while the SUNDIALS rails use ARKODE's SDIRK2 (0.970): four
// axles 2.5 m apart on ten slabs at 350 km/h then went 0 … 255 kN within 0.12 s (32 masses
// on the viaduct: 0 … 161 kN in 0.2 s). Four axles at a bogie's wheelbase is a denser load
// than any train [chosen: the smallest set-up found that diverged]. Now the stepper applies
// the rails' own table; the run must stay bounded for 0.25 s (2500 exchanges, 24 m) and give
// the SUNDIALS rails' answer.
TEST(TrackCoupled, ModeGroupRailsStayBoundedUnderCloselySpacedSprungMasses) {
  track::TrackConfig groups = embankmentTrack(10);
  groups.substructure_interval = 5;
  groups.integrator.max_step = 5e-4;
  groups.rail.stepping = track::RailStepping::kModeGroups;
  track::TrackConfig implicit = groups;
  implicit.rail.stepping = track::RailStepping::kImplicit;
  moving_loads::SprungMassConfig m;
  m.speed = 350.0 / 3.6;
  m.start = groups.start + 0.5 * groups.windowLength();
  m.axle_offsets = {0.0, 2.5, 5.0, 7.5};
  TrackRun a(groups, nullptr, 1e-4, nullptr, &m);
  TrackRun b(implicit, nullptr, 1e-4, nullptr, &m);
  ASSERT_NE(a.rails->stepper(), nullptr);
  const double f0 = 0.5 * a.masses->model().staticAxleLoad();
  double fmin = 1e30, fmax = -1e30, amp_a = 0, amp_b = 0, wa = 0, wb = 0, dw = 0;
  const Vector z = Vector::Zero(a.rails->model().dofCount());
  for (int k = 1; k <= 2500; ++k) {
    a.scheduler->step();
    b.scheduler->step();
    const double t = k * 1e-4;
    // The rail under the leading axle, which rides on track the others have not yet loaded.
    const double x = m.start + m.speed * t;
    const double xa = a.rails->model().railMotion(0, x, a.rails->displacement(), z).vertical;
    const double xb = b.rails->model().railMotion(0, x, b.rails->displacement(), z).vertical;
    wa = std::max(wa, std::abs(xa));
    wb = std::max(wb, std::abs(xb));
    dw = std::max(dw, std::abs(xa - xb));
    if (t < 0.05) continue;  // the masses' start (from the undeformed track) settles first
    for (std::size_t i = 0; i < 4; ++i)
      for (int r = 0; r < 2; ++r) {
        const double fa = a.masses->contactForce(i, r), fb = b.masses->contactForce(i, r);
        fmin = std::min(fmin, fa);
        fmax = std::max(fmax, fa);
        amp_a = std::max(amp_a, std::abs(fa - f0));
        amp_b = std::max(amp_b, std::abs(fb - f0));
      }
  }
  std::printf("four sprung masses 2.5 m apart, 0.05-0.25 s: contact forces (mode groups) %.1f .. %.1f kN (static %.1f); dynamic "
              "amplitude %.2f kN vs %.2f kN (SUNDIALS rails); rail under the leading axle: peak %.4e vs %.4e m, largest difference "
              "%.2e m (%.2f %%)\n",
              1e-3 * fmin, 1e-3 * fmax, 1e-3 * f0, 1e-3 * amp_a, 1e-3 * amp_b, wa, wb, dw, 100 * dw / wb);
  // Bounded: within ±30 % of the static wheel load (the SUNDIALS rails stay within −14 … +16 %:
  // the masses' bounce after their start and the support passing; the diverging runs left this
  // band within 0.06 s).
  EXPECT_GT(fmin, 0.7 * f0);
  EXPECT_LT(fmax, 1.3 * f0);
  // And the SUNDIALS rails' answer, within the coupled checks' bounds (above): the rail
  // history within 2 % of its peak, the dynamic part of the contact force within 10 %.
  EXPECT_LT(dw, 0.02 * wb);
  EXPECT_NEAR(amp_a, amp_b, 0.10 * amp_b);
}

TEST(TrackCoupled, BadInputNamesTheKey) {
  track::TrackConfig c = embankmentTrack();
  c.slab_gap = 0.10;
  try {
    schema::validate(c, "track");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("track.slab.fasteners.spacing: the fastener spacing does not fit the slab"), std::string::npos) << e.what();
  }
  track::TrackConfig v = embankmentTrack();
  v.foundation = track::Foundation::kViaduct;
  EXPECT_THROW(track::TrackStructureModel(v, nullptr), InputError);
  bridge::ViaductConfig short_deck;
  short_deck.spans = {10.0};
  EXPECT_THROW(track::TrackStructureModel(v, &short_deck), InputError);
}

}  // namespace

namespace {

// Slabs on the viaduct deck, statically: a train's worth of load on the middle slab of three
// over the midspan of one 32 m girder. The deck deflection against the simply supported beam
// under a load spread over c (w = P(8L³ − 4Lc² + c³)/(384EI)) plus the bearings' compression,
// and the force balance fastener loads = mortar = bearings.
TEST(TrackCoupled, SlabsOnTheDeckCarryTheLoadToTheBearings) {
  bridge::ViaductConfig vc;
  vc.spans = {32.0};
  vc.elements_per_span = 32;
  track::TrackConfig tc;
  tc.foundation = track::Foundation::kViaduct;
  tc.slab_count = 3;
  tc.start = 16.0 - 1.5 * tc.slabPitch();
  track::TrackStructureModel m(tc, &vc);
  const double P = 140e3;
  const int count = tc.slab.fasteners.count;
  for (int r = 0; r < 2; ++r)
    for (int k = 0; k < count; ++k) m.setFastenerLoad(r, static_cast<std::size_t>(count + k), {-P / (2 * count), 0.0, 0.0});
  m.assembleFastenerLoads();
  Vector f = Vector::Zero(m.dofCount());
  const Vector z = Vector::Zero(m.dofCount());
  m.appliedLoad(0.0, z, z, f);
  Eigen::SparseLU<SparseMatrix> lu(m.stiffness());
  ASSERT_EQ(lu.info(), Eigen::Success);
  const Vector q = lu.solve(f);
  const bridge::ViaductModel& b = *m.viaduct();
  const double w = b.deckMotion(16.0, q.tail(b.dofCount())).displacement.z();
  const double L = 32.0, c = (count - 1) * tc.slab.fasteners.spacing + tc.slab.fasteners.spacing;  // 10 seats, 0.65 m each
  const double EI = vc.girder.youngs_modulus * vc.girder.vertical_inertia;
  const double w_ref = -(P * (8 * L * L * L - 4 * L * c * c + c * c * c) / (384 * EI) + 0.5 * P / (2 * vc.bearings.vertical_stiffness));
  const double bearings = m.foundationVerticalReaction(q, z, 0.0), mortar = m.mortarVerticalForce(q, z);
  std::printf("deck midspan %.6e m (beam + bearings %.6e m, %+.3f %%), mortar %.3f N, bearings %.3f N, P %.0f N\n", w, w_ref,
              100 * (w / w_ref - 1), mortar, bearings, P);
  // The discrete seats against a uniform spread over c, and the slab's own stiffness sharing
  // the load with the girder (the slab is ≈ 0.2 % of the girder's EI): 1 %.
  EXPECT_NEAR(w, w_ref, 0.01 * std::abs(w_ref));
  // Statics are exact up to the solver's round-off.
  EXPECT_NEAR(mortar, P, 1e-6 * P);
  EXPECT_NEAR(bearings, P, 1e-6 * P);
}

}  // namespace

namespace {

// The static preload (track.static_preload, coupling/track/track_statics.hpp): a standing
// axle on 3 slabs on an embankment starts in the coupled static state — the monolithic static
// solve above — and so does not move; without the preload the rail first settles under it.
// Returns the largest |w(t) − w(0)| of the rail under the axle over 30 ms (the settling time
// of the undeflected start), and w(0).
struct StandingStart {
  double w0 = 0, increment = 0, force_deviation = 0;
};
StandingStart standingStart(track::TrackConfig cfg, bool preload, const moving_loads::MovingLoadConfig* loads,
                            const moving_loads::SprungMassConfig* masses, double x) {
  cfg.static_preload = preload;
  TrackRun run(cfg, nullptr, 1e-4, loads, masses);
  const Vector z = Vector::Zero(run.rails->model().dofCount());
  StandingStart s;
  s.w0 = run.rails->railMotion(0, x).vertical;
  for (int k = 0; k < 300; ++k) {
    run.scheduler->step();
    s.increment = std::max(s.increment, std::abs(run.rails->railMotion(0, x).vertical - s.w0));
    if (run.masses)
      for (int r = 0; r < 2; ++r)
        s.force_deviation = std::max(s.force_deviation, std::abs(run.masses->contactForce(0, r) - 0.5 * run.masses->model().staticAxleLoad()));
  }
  return s;
}

// The rail's vertical displacement at x: the run's (after its preload) and the monolithic
// reference's.
std::pair<double, double> railAt(const TrackRun& run, const StaticReference& ref, double x) {
  const Vector vr0 = Vector::Zero(run.rails->model().dofCount());
  return {run.rails->railMotion(0, x).vertical, run.rails->model().railMotion(0, x, ref.rail_q, vr0).vertical};
}

TEST(TrackCoupled, StaticPreloadStartsAStandingAxleInTheMonolithicStaticState) {
  const track::TrackConfig cfg = embankmentTrack();
  const double x = cfg.start + 1.5 * cfg.slabPitch() + 0.02;  // as the settled run above
  const double P = 140e3;
  const moving_loads::MovingLoadConfig axle = standingAxle(x, P);
  const StaticReference ref = monolithicStatic(cfg, x, P);
  TrackRun run(cfg, nullptr, 1e-4, &axle, nullptr);
  const auto [w0, w_ref] = railAt(run, ref, x);
  const auto& sm = run.structure->model();
  const Vector vs0 = Vector::Zero(sm.dofCount());
  const double s0 = sm.seatMotion(0, 14, run.structure->displacement(), vs0).vertical;
  const double s_ref = sm.seatMotion(0, 14, ref.structure_q, vs0).vertical;
  const double mortar = sm.mortarVerticalForce(run.structure->displacement(), vs0);
  const double reaction = sm.foundationVerticalReaction(run.structure->displacement(), vs0, 0.0);
  std::printf("preload: rail under the load %.9e m (monolithic %.9e, %.2e rel), seat %.9e m (monolithic %.9e), %d sweeps, change %.2e; mortar %.3f N, subgrade %.3f N\n",
              w0, w_ref, w0 / w_ref - 1, s0, s_ref, run.staticState().sweeps, run.staticState().change, mortar, reaction);
  // The same linear statics (rails with the fasteners, slabs, base plates, subgrade): the
  // sweeps stop at a relative change of 1e-10 after contracting by ≈ 0.05 each, so the
  // remaining error is ≈ 1e-10·0.05/0.95; the two factorisations add round-off of ≈ cond·ε
  // (≈ 1e-9 for these stiffness ratios): 1e-7 relative is a margin of 100 over both.
  EXPECT_NEAR(w0, w_ref, 1e-7 * std::abs(w_ref));
  EXPECT_NEAR(s0, s_ref, 1e-7 * std::abs(s_ref));
  // Statics: mortar and subgrade carry the same force (round-off), the axle load less what the
  // rail window's simply supported ends 9.75 m away carry (measured 1.7 N, 1.2e-5 of P): 1e-4.
  EXPECT_NEAR(mortar, reaction, 1e-9 * P);
  EXPECT_NEAR(mortar, P, 1e-4 * P);
}

// The layout of the long sliding run (tests/app/cases/track_long_run.yaml: 8 slabs on the
// embankment, cut-offs 400 / 100 / 100 Hz), where the plain Gauss–Seidel sweeps contract by
// ≈ 0.85 and did not converge in 60 sweeps: with Aitken's relaxation the preload converges and
// is the monolithic static state.
TEST(TrackCoupled, StaticPreloadConvergesOnASoftCoarseWindow) {
  track::TrackConfig cfg = embankmentTrack(8);
  cfg.rail.modes.max_frequency_vertical = 400.0;
  cfg.rail.modes.max_frequency_lateral = 100.0;
  cfg.rail.modes.max_frequency_torsion = 100.0;
  const double x = cfg.start + 3.5 * cfg.slabPitch() + 0.02;
  const double P = 140e3;
  const moving_loads::MovingLoadConfig axle = standingAxle(x, P);
  const StaticReference ref = monolithicStatic(cfg, x, P);
  TrackRun run(cfg, nullptr, 1e-4, &axle, nullptr);
  const auto [w0, w_ref] = railAt(run, ref, x);
  std::printf("soft coarse window: rail under the load %.9e m (monolithic %.9e), %d sweeps, change %.2e\n", w0, w_ref,
              run.staticState().sweeps, run.staticState().change);
  // As above: the sweeps' tolerance 1e-10 and the factorisations' round-off, with margin.
  EXPECT_NEAR(w0, w_ref, 1e-7 * std::abs(w_ref));
  EXPECT_LE(run.staticState().sweeps, 60);
}

TEST(TrackCoupled, StaticPreloadRemovesTheStartTransientOfStandingLoadsAndMasses) {
  const track::TrackConfig cfg = embankmentTrack();
  const double x = cfg.start + 1.5 * cfg.slabPitch() + 0.02;
  const moving_loads::MovingLoadConfig axle = standingAxle(x, 140e3);
  moving_loads::SprungMassConfig masses;  // one CRH380A axle (≈ 129.2 kN), Hertz contact, standing
  masses.speed = 0.0;
  masses.start = x;
  masses.axle_offsets = {0.0};
  const StandingStart with = standingStart(cfg, true, &axle, nullptr, x), without = standingStart(cfg, false, &axle, nullptr, x);
  const StandingStart mass_with = standingStart(cfg, true, nullptr, &masses, x), mass_without = standingStart(cfg, false, nullptr, &masses, x);
  std::printf("standing axle: dynamic increment %.3e m of static %.6e m with the preload (%.2e), %.3e m without (%.2f)\n", with.increment,
              with.w0, with.increment / std::abs(with.w0), without.increment, without.increment / std::abs(with.w0));
  std::printf("standing sprung masses: increment %.3e m of %.6e m (%.2e), contact force within %.3e N of P0/2 with the preload; "
              "without %.3e m (%.2f), %.3e N\n",
              mass_with.increment, mass_with.w0, mass_with.increment / std::abs(mass_with.w0), mass_with.force_deviation,
              mass_without.increment, mass_without.increment / std::abs(mass_with.w0), mass_without.force_deviation);
  // Starting in the fixed point of the staggered scheme at rest, nothing moves: the increment
  // is round-off and the tolerance of the sweeps (1e-10). The brief's bound is ≪ the static
  // deflection (1 %); 1e-4 keeps a factor ≫ 100 to what is left and ≫ 1e3 below the start
  // transient without the preload, which is of the order of the static deflection itself
  // (the track settles from zero: ≥ 50 % checked, so the check tells the two apart).
  EXPECT_LT(with.increment, 1e-4 * std::abs(with.w0));
  EXPECT_GT(without.increment, 0.5 * std::abs(with.w0));
  EXPECT_LT(mass_with.increment, 1e-4 * std::abs(mass_with.w0));
  EXPECT_GT(mass_without.increment, 0.5 * std::abs(mass_with.w0));
  // The masses stand on the deflected rail in their own equilibrium: each wheel keeps P0/2
  // (the Hertz law at δ0) to the same 1e-4.
  const double p0 = 0.5 * (masses.axle.wheel_mass + masses.axle.sprung_mass) * masses.gravity;
  EXPECT_LT(mass_with.force_deviation, 1e-4 * p0);
}

// The preload on a viaduct: a standing 140 kN axle over the midspan of the middle girder of
// three 32 m spans, the slab row over all three (so the rail window's simply supported ends,
// which carry a share of the load when they are near it, are 45 m away). The girder's static
// midspan deflection relative to its ends (the bearings' tops) against the simply supported
// beam under a point load, PL³/(48EI) — the beam part of the beam + bearings reference of the
// static row above; and the force balance axle = mortar = bearings.
TEST(TrackCoupled, StaticPreloadOnTheViaductMatchesTheBeam) {
  bridge::ViaductConfig vc;
  vc.spans = {32.0, 32.0, 32.0};
  vc.elements_per_span = 32;
  track::TrackConfig tc;
  tc.foundation = track::Foundation::kViaduct;
  tc.slab_count = 14;
  tc.start = 48.0 - 7 * tc.slabPitch();
  const double P = 140e3;
  const moving_loads::MovingLoadConfig axle = standingAxle(48.0, P);
  TrackRun run(tc, &vc, 1e-4, &axle, nullptr);
  const auto& m = run.structure->model();
  const Vector z = Vector::Zero(m.dofCount());
  const auto q = run.structure->displacement();
  const bridge::ViaductModel& b = *m.viaduct();
  auto deck = [&](double x) { return b.deckMotion(x, q.tail(b.dofCount())).displacement.z(); };
  const double w = deck(48.0) - 0.5 * (deck(32.0 + 1e-9) + deck(64.0 - 1e-9));
  const double L = 32.0, EI = vc.girder.youngs_modulus * vc.girder.vertical_inertia;
  const double w_ref = -P * L * L * L / (48 * EI);
  const double bearings = m.foundationVerticalReaction(q, z, 0.0), mortar = m.mortarVerticalForce(q, z);
  std::printf("preload on the viaduct: middle girder midspan %.6e m relative to its ends (beam %.6e m, %+.3f %%), mortar %.3f N, bearings %.3f N, %d sweeps\n",
              w, w_ref, 100 * (w / w_ref - 1), mortar, bearings, run.staticState().sweeps);
  // The rails and slabs spread the axle over a few metres (c ≲ 4 m), which lowers the midspan
  // deflection of the point-load formula by ≈ c²/(2L²) ≲ 0.8 %; the slabs share ≈ 0.2 % of the
  // bending and tie the girders over the piers (static row above: −0.05 % with a spread
  // load): 1.5 %.
  EXPECT_NEAR(w, w_ref, 0.015 * std::abs(w_ref));
  // Statics: mortar and bearings carry the same force (round-off); the axle load less what the
  // rail window's ends carry — they are held at zero (the rigid approach) while the deck
  // near the abutments sits lower by the bearings' compression (measured 9.1 N, 6.5e-5 of P): 1e-4.
  EXPECT_NEAR(mortar, bearings, 1e-9 * P);
  EXPECT_NEAR(mortar, P, 1e-4 * P);
}

}  // namespace

namespace {

// Braking on the viaduct: a standing 140 kN axle over the middle girder of three 32 m spans (the
// slab row over all three) pushing the rails forward by 0.2 × its load. Statically the whole
// force goes rails → fasteners → slabs → mortar → girders → the girders' fixed bearings → piers:
// the rails' window ends are free axially (the translation is in their basis), the slabs and the
// girders are free bodies along the line except for their layers and bearings, and the sliding
// bearings are frictionless. So Σ fastener = mortar = Σ bearing forces = F. Tolerance 1e-6 of the
// force, as on the embankment (the static preload's 1e-10 relative change; the run starts in the
// static state and stays). The split between the three fixed bearings is UIC 774-3's question
// (the share of a span's braking force its own fixed bearing takes; the rest reaches the
// neighbours through the slab row, the mortar and the rails): printed, and checked only for its
// sign and that the loaded span's fixed bearing takes the largest share.
TEST(TrackCoupled, BrakingForceOfAStandingAxleOnTheViaductReachesTheFixedBearings) {
  bridge::ViaductConfig vc;
  vc.spans = {32.0, 32.0, 32.0};
  vc.elements_per_span = 16;
  track::TrackConfig tc;
  tc.foundation = track::Foundation::kViaduct;
  tc.slab_count = 14;
  tc.start = 48.0 - 7 * tc.slabPitch();
  const double P = 140e3, mu = 0.2, F = mu * P;
  moving_loads::MovingLoadConfig axle = standingAxle(48.02, P);
  axle.braking_ratio = mu;
  TrackRun run(tc, &vc, 1e-4, &axle, nullptr);
  auto fastenerSum = [&] { return longitudinalFastenerSum(*run.rails); };
  const auto& sm = run.structure->model();
  const bridge::ViaductModel& b = *sm.viaduct();
  auto bearings = [&](std::vector<double>* per_support) {
    const auto q = run.structure->displacement();
    double sum = 0;
    if (per_support) per_support->assign(b.spanCount() + 1, 0.0);
    for (std::size_t k = 0; k < b.bearingCount(); ++k) {
      const double f = b.bearingLongitudinalForce(k, q.tail(b.dofCount()));
      if (!b.bearingFixed(k)) {
        EXPECT_EQ(f, 0.0);  // sliding: frictionless
      }
      sum += f;
      if (per_support) (*per_support)[b.bearingSupport(k)] += f;
    }
    return sum;
  };
  const double b0 = bearings(nullptr);
  for (int k = 0; k < 2500; ++k) run.scheduler->step();
  const auto q = run.structure->displacement(), v = run.structure->velocity();
  std::vector<double> per_support;
  const double sum = fastenerSum(), mortar = sm.mortarLongitudinalForce(q, v), bearing = bearings(&per_support);
  const double reaction = sm.foundationLongitudinalReaction(q, v);
  std::printf("braking %.0f N on the viaduct: fasteners %.4f N, mortar %.4f N, bearings %.4f N (start %.4f N); per support (fixed bearings of spans 1..3 on supports 0..2):",
              F, sum, mortar, bearing, b0);
  for (double f : per_support) std::printf(" %.1f", f);
  std::printf(" N; the loaded span's own fixed bearing %.1f %%\n", 100 * per_support[1] / F);
  EXPECT_NEAR(b0, F, 1e-6 * F);
  EXPECT_NEAR(sum, F, 1e-6 * F);
  EXPECT_NEAR(mortar, F, 1e-6 * F);
  EXPECT_NEAR(bearing, F, 1e-6 * F);
  EXPECT_EQ(reaction, bearing);
  // The middle span's fixed bearing is on support 1; the last support carries only sliding ones.
  EXPECT_EQ(per_support[3], 0.0);
  for (std::size_t j = 0; j < 3; ++j) EXPECT_GT(per_support[j], 0.0);
  EXPECT_GT(per_support[1], std::max(per_support[0], per_support[2]));
}

}  // namespace
