// Catenary masts on the deck (issue 15): the cantilever's modal model against Euler–Bernoulli,
// the exact modal update, the base-excitation transfer of the support point against the closed
// form (deck translation and roll), the chain ground → deck → mast → pole base under El Centro,
// a deck at rest against rigid ground, and bitwise restart / thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>

#include "catenary/catenary_cases.hpp"
#include "coupling/catenary_deck/masts_on_deck.hpp"
#include "subsystems/bridge/viaduct.hpp"
#include "coupling/pantograph_catenary/pantograph_contact.hpp"
#include "masts/catenary_on_masts_run.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/core/state_archive.hpp"
#include "hstsim/io/accelerogram_reader.hpp"
#include "pantograph/pantograph_cases.hpp"

extern std::atomic<long> hstsim_test_allocations;

namespace {

using namespace hstsim;
using mast::MastBase;
using mast::MastConfig;
using mast::Masts;
constexpr double kPi = std::numbers::pi;

// The library mast (cases/library/mast_h_beam_example.yaml): the MastConfig defaults.
MastConfig libraryMast() { return MastConfig{}; }

// Three spans of the EN 50318:2002 catenary from `start` (supports every 60 m).
catenary::CatenaryConfig shortCatenary(double start = 0.0) {
  catenary::CatenaryConfig c = catenary::test::en50318_2002();
  c.span_count = 3;
  c.start = start;
  return c;
}

// A test-only deck: every mast's base moves harmonically, the same at every mast. Lateral
// translation, vertical translation and roll of the girder axis (amplitudes) at angular
// frequency w; the base point sits at (offset, base_height) on the cross-section as on the
// viaduct (DeckMastBases' geometry).
struct HarmonicDeck final : coupling::MastBaseSource {
  double w = 1, lateral = 0, vertical = 0, roll = 0, offset = 0, base_height = 0;
  const double* time = nullptr;
  void sample(std::span<MastBase> out) const override {
    const double t = *time, s = std::sin(w * t), c = std::cos(w * t);
    for (MastBase& b : out) {
      b = MastBase{};
      const double th[3] = {roll * s, roll * w * c, -roll * w * w * s};
      const double uy[3] = {lateral * s, lateral * w * c, -lateral * w * w * s};
      const double uz[3] = {vertical * s, vertical * w * c, -vertical * w * w * s};
      Eigen::Vector3d* u[3] = {&b.u, &b.v, &b.a};
      Eigen::Vector2d* tilt[3] = {&b.tilt, &b.tilt_rate, &b.tilt_acc};
      for (int k = 0; k < 3; ++k) {
        *u[k] = Eigen::Vector3d(0, uy[k] - base_height * th[k], uz[k] + offset * th[k]);
        *tilt[k] = Eigen::Vector2d(0, -th[k]);
      }
    }
  }
};

// Amplitude of the harmonic at w in x(t_k) over a whole number of periods (least squares on
// sin and cos: the projection, exact for a pure harmonic sampled at ≥ 3 points per period).
double amplitude(const std::vector<double>& t, const std::vector<double>& x, double w) {
  double ss = 0, cc = 0, sc = 0, xs = 0, xc = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double s = std::sin(w * t[k]), c = std::cos(w * t[k]);
    ss += s * s;
    cc += c * c;
    sc += s * c;
    xs += x[k] * s;
    xc += x[k] * c;
  }
  const double det = ss * cc - sc * sc, a = (xs * cc - xc * sc) / det, b = (xc * ss - xs * sc) / det;
  return std::hypot(a, b);
}

// Euler–Bernoulli cantilever with a tip mass: the lowest root λ of
// 1 + cos λ cosh λ + λ μ (cos λ sinh λ − sin λ cosh λ) = 0, μ = M_t/(mL); f = λ²/(2π) √(EI/(mL⁴)).
double eulerBernoulliFrequency(double EI, double m, double L, double Mt) {
  const double mu = Mt / (m * L);
  auto f = [&](double l) { return 1 + std::cos(l) * std::cosh(l) + l * mu * (std::cos(l) * std::sinh(l) - std::sin(l) * std::cosh(l)); };
  double a = 0.1, b = 1.8751041;  // f(a) > 0, f(b) ≤ 0 for μ ≥ 0 (the bare root is 1.8751)
  if (f(b) > 0) b += 1e-6;
  for (int i = 0; i < 200; ++i) {
    const double c = 0.5 * (a + b);
    (f(c) > 0 ? a : b) = c;
  }
  const double l = 0.5 * (a + b);
  return l * l / (2 * kPi) * std::sqrt(EI / (m * L * L * L * L));
}

}  // namespace

// The Rayleigh frequency of the assumed mode (3ξ² − ξ³)/2 is an upper bound of the exact
// Euler–Bernoulli frequency; for the bare uniform cantilever it is √(140/11)/1.8751² − 1 =
// 1.47 % high, and a tip mass makes the shape exacter (the static tip-load shape), so the bound
// 1.5 % holds for every top mass (checked for 0, the library's 100 kg and a heavy 1 t).
TEST(Masts, RayleighFrequencyIsWithinOnePointFivePercentOfEulerBernoulli) {
  for (double Mt : {0.0, 100.0, 1000.0}) {
    MastConfig c = libraryMast();
    c.top_mass = Mt;
    for (int d : {0, 1}) {
      const double EI = d == 0 ? c.bending_stiffness_longitudinal : c.bending_stiffness_lateral;
      const double exact = eulerBernoulliFrequency(EI, c.mass_per_length, c.height, Mt);
      const double f = mast::mastMode(c, d).frequency();
      std::printf("[mast] top mass %6.0f kg, direction %d: Rayleigh %.4f Hz, Euler-Bernoulli %.4f Hz (%+.3f %%)\n", Mt, d, f, exact,
                  100 * (f / exact - 1));
      EXPECT_GE(f, exact * (1 - 1e-12));
      EXPECT_LT(f / exact - 1, 0.015);
    }
  }
  MastConfig c = libraryMast();
  c.frequency_lateral = 3.0;
  EXPECT_NEAR(mast::mastMode(c, 1).frequency(), 3.0, 1e-12);
}

// The modal update is the exact solution of the damped oscillator under a constant load: free
// vibration from z0 = 1 against e^{−ζω t}(cos ω_d t + ζω/ω_d sin ω_d t) after 5000 steps of 1 ms
// (only round-off accumulates: 1e-12), and the static response b/ω² to a held load.
TEST(Masts, ModalUpdateIsTheExactOscillatorSolution) {
  const mast::MastMode m = mast::mastMode(libraryMast(), 1);
  mast::ModePropagator p;
  p.build(m, 1e-3);
  double z = 1, zd = 0;
  for (int k = 0; k < 5000; ++k) p.step(z, zd, 0.0);
  const double w = m.omega(), zeta = m.damping_ratio, wd = w * std::sqrt(1 - zeta * zeta), t = 5.0;
  EXPECT_NEAR(z, std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t)), 1e-12);
  z = zd = 0;
  for (int k = 0; k < 200000; ++k) p.step(z, zd, 2.0);  // 200 s ≫ 1/(ζω) = 1.9 s
  EXPECT_NEAR(z, 2.0 / (w * w), 1e-12 * 2.0 / (w * w));
}

namespace {

struct TransferResult {
  double measured, closed_form, zoh;
  double bound;  // |T_zoh − T| / |T|: bounds |(|T_zoh| − |T|)| / |T| (triangle inequality)
};

// Drives the masts (on a 3-span catenary) through the coupling with a harmonic deck at f and
// measures the steady-state amplitude of the support point's lateral (dir 1) or vertical (dir 2)
// displacement. Only the masts advance: the measurement is of their transfer (the catenary
// receives the pole-base motion, checked separately).
TransferResult harmonicTransfer(double f, double lateral, double vertical, double roll, int dir) {
  const double h = 1e-3, w = 2 * kPi * f;
  const MastConfig c = libraryMast();
  catenary::Catenary cat("catenary", shortCatenary());
  double t = 0;
  HarmonicDeck deck;
  deck.w = w;
  deck.lateral = lateral;
  deck.vertical = vertical;
  deck.roll = roll;
  deck.offset = c.lateral_offset;
  deck.base_height = c.base_height;
  deck.time = &t;
  Masts masts("masts", c, cat.model().supportChainages());
  coupling::MastsOnDeck link("masts_on_deck", deck, masts, cat);
  masts.initialize(0);
  const mast::MastMode& m = masts.mode(1);
  // 40 s: the free transient decays as e^{−ζω_n t} = e^{−0.02·25.8·40} ≈ 1e-9.
  const long settle = 40000, periods = static_cast<long>(std::ceil(3.0 * f)), record = std::lround(periods / f / h);
  std::vector<double> ts, xs;
  for (long k = 0; k < settle + record; ++k) {
    t = static_cast<double>(k) * h;
    link.exchange(t);
    if (k >= settle) {
      ts.push_back(t);
      xs.push_back(masts.supportDisplacement(1)(dir));
    }
    masts.advance(t, h);
  }
  // Closed form: lateral u_b = Y − h_b θ, tilt −θ → support w = T_u (Y − h_b Θ) − T_θ Θ;
  // vertical: the mast is axially rigid, w = Z + y_m Θ.
  const double hb = c.base_height;
  auto transfer = [&](std::complex<double> damp) {
    if (dir == 2) return std::complex<double>(vertical + c.lateral_offset * roll);
    const std::complex<double> r2 = (w / m.omega()) * (w / m.omega());
    const std::complex<double> D = 1.0 - r2 + std::complex<double>(0, 2 * m.damping_ratio * w / m.omega());
    const std::complex<double> flex = damp * r2 / D;
    const std::complex<double> Tu = 1.0 + m.participation_translation * flex, Tt = c.height + m.participation_rotation * flex;
    return Tu * (lateral - hb * roll) - Tt * roll;
  };
  // The macro step's staircase of base accelerations: the harmonic delayed by h/2 with the
  // amplitude sinc(ωh/2) (its images at 2π/h ± ω are filtered by the mast to < 1e-6).
  const double e = w * h / 2;
  const std::complex<double> zoh = std::sin(e) / e * std::exp(std::complex<double>(0, -e));
  const std::complex<double> T = transfer(1.0), Tz = transfer(zoh);
  return {amplitude(ts, xs, w), std::abs(T), std::abs(Tz), std::abs(Tz - T) / std::abs(T)};
}

}  // namespace

// Deck translation (lateral) and roll at 0.5 f_n, f_n and 2 f_n of the mast's lateral mode, and
// the vertical motion: the support point moves by the cantilever's base-excitation transfer.
// Tolerances: against the staircase-corrected closed form 2e-5 (the measurement's own error:
// the transient e^{−ζω_n t} ≈ 1e-9 and the filtered images < 1e-6, times the resonant gain ≈ 40);
// against the continuous closed form the integration error of the macro step's staircase, bounded
// by the complex distance |T_zoh − T|/|T| (≈ (ωh/2)·|flexible part|/|T|; printed) plus the same 2e-5.
TEST(Masts, SupportPointFollowsTheCantileverTransferForDeckTranslationAndRoll) {
  const MastConfig c = libraryMast();
  const double fn = mast::mastMode(c, 1).frequency();
  struct Case {
    const char* name;
    double lateral, vertical, roll;
    int dir;
  };
  for (const Case& k : {Case{"lateral", 1e-3, 0, 0, 1}, Case{"roll", 0, 0, 1e-4, 1}, Case{"vertical+roll", 0, 1e-3, 1e-4, 2}}) {
    for (double ratio : {0.5, 1.0, 2.0}) {
      const TransferResult r = harmonicTransfer(ratio * fn, k.lateral, k.vertical, k.roll, k.dir);
      const double err_zoh = std::abs(r.measured / r.zoh - 1), err = std::abs(r.measured / r.closed_form - 1);
      std::printf("[mast transfer] %-14s f/fn %.1f: support amplitude %.6e m, closed form %.6e m (%+.2e, bound %.2e), staircase-corrected %+.2e\n",
                  k.name, ratio, r.measured, r.closed_form, r.measured / r.closed_form - 1, r.bound, r.measured / r.zoh - 1);
      EXPECT_LT(err_zoh, 2e-5) << k.name << " " << ratio;
      EXPECT_LE(err, r.bound + 2e-5) << k.name << " " << ratio;
    }
  }
}

// The pole base of the catenary is the mast's support point: the applied load at a steady arm's
// vertical DOF and at a messenger support's lateral DOF changes by k·u + c·v of the support
// point's motion (the catenary's spring law).
TEST(Masts, CatenaryPoleBaseIsTheMastSupportPoint) {
  const MastConfig c = libraryMast();
  catenary::Catenary cat("catenary", shortCatenary());
  double t = 0.123;
  HarmonicDeck deck;
  deck.w = 2 * kPi * 3.0;
  deck.lateral = 2e-3;
  deck.vertical = 1e-3;
  deck.roll = 1e-4;
  deck.offset = c.lateral_offset;
  deck.base_height = c.base_height;
  deck.time = &t;
  Masts masts("masts", c, cat.model().supportChainages());
  coupling::MastsOnDeck link("masts_on_deck", deck, masts, cat);
  const auto& fe = cat.model();
  const Index n = fe.dofCount();
  Vector q = Vector::Zero(n), v = Vector::Zero(n), f0 = Vector::Zero(n), f1 = Vector::Zero(n);
  fe.appliedLoad(t, q, v, f0);
  link.exchange(t);
  fe.appliedLoad(t, q, v, f1);
  const std::size_t j = 1;  // an inner support: steady arm and messenger support
  const Eigen::Vector3d u = masts.supportDisplacement(j), ud = masts.supportVelocity(j);
  const auto& sc = fe.config();
  const double k_arm = fe.steadyArmStiffness(j), c_arm = sc.steady_arm.vertical_damping;
  EXPECT_NEAR(f1(fe.steadyArmDof(j)) - f0(fe.steadyArmDof(j)), k_arm * u.z() + c_arm * ud.z(), 1e-9 * std::abs(k_arm * u.z()));
  // The expected support point from the deck directly: lateral Y − (h_b + H)θ, vertical Z + y_m θ
  // (masts at rest relative to their base: z = 0 before any advance).
  const double th = deck.roll * std::sin(deck.w * t);
  EXPECT_NEAR(u.y(), deck.lateral * std::sin(deck.w * t) - (c.base_height + c.height) * th, 1e-15);
  EXPECT_NEAR(u.z(), deck.vertical * std::sin(deck.w * t) + c.lateral_offset * th, 1e-15);
}

namespace {

ground_motion::GroundMotion elCentro() {
  const io::Accelerogram a = io::readAccelerogram(std::string(HSTSIM_SOURCE_DIR) + "/cases/data/elcentro_1940_S90W_USACA47.035.txt", "caltech_vol2");
  // The first listed sample at −1 s: the run's first second holds the record's 1–2 s pulses.
  const ground_motion::GroundMotion g({a.dt, a.acceleration}, ground_motion::BaselineCorrection{}, -1.0, 0.0, 0.0);
  return g.scaledToPga(1.0);
}

// Three 32 m spans on 10 m beam piers (the earthquake tests' viaduct), fixed-step ESDIRK3 at 1 ms.
bridge::ViaductConfig threeSpans() {
  bridge::ViaductConfig c;
  c.spans = {32, 32, 32};
  c.elements_per_span = 8;
  c.piers.model = bridge::PierModel::kBeam;
  c.integrator.method = IntegrationMethod::kSdirk;
  c.integrator.max_step = 1e-3;
  return c;
}

// Viaduct under El Centro (lateral, uniform, absolute), a 3-span catenary from x = −30 m (poles
// at −30 and 150 m on the ground, 30 and 90 m on the deck), its masts and the coupling, in the
// production order (deck, masts, catenary).
struct QuakeRig {
  bridge::Viaduct deck;
  catenary::Catenary cat;
  coupling::MastsAssembly masts;
  Scheduler sch;
  QuakeRig(const MastConfig& mc, SchedulerSettings s, bool with_catenary = true)
      : deck("bridge", threeSpans()), cat("catenary", shortCatenary(-30.0)), sch(s) {
    bridge::GroundExcitation e;
    e.lateral = elCentro();
    deck.setGroundMotion(e);
    masts = coupling::buildMastsOnDeck(mc, cat, &deck);
    sch.add(deck);
    if (with_catenary) {
      sch.add(*masts.masts);
      sch.add(*masts.coupling);
      sch.add(cat);
    }
    manual_ = !with_catenary;
  }
  // Without the catenary in the scheduler (cheap): the deck through the scheduler, then the
  // Gauss–Seidel exchange and the masts' advance by hand, as the scheduler would run them.
  void initialize() {
    sch.initialize();
    if (manual_) {
      masts.masts->initialize(sch.time());
      masts.coupling->exchange(sch.time());
    }
  }
  void step() {
    const double t = sch.time(), h = sch.settings().macro_step;
    if (manual_) {
      sch.step();
      masts.coupling->exchange(t);
      masts.masts->advance(t, h);
    } else {
      sch.step();
    }
  }
  bool manual_ = false;
};

SchedulerSettings settings(double H = 1e-3) {
  SchedulerSettings s;
  s.macro_step = H;
  s.segment_steps = 100;
  return s;
}

// RK4 of z̈ + 2ζω ż + ω² z = b with b held over the step, in n substeps (an independent
// integration of the same staircase input as the exact update).
void rk4(const mast::MastMode& m, double& z, double& zd, double b, double h, int n) {
  const double w = m.omega(), c = 2 * m.damping_ratio * w, dt = h / n;
  auto acc = [&](double x, double v) { return b - c * v - w * w * x; };
  for (int i = 0; i < n; ++i) {
    const double k1x = zd, k1v = acc(z, zd);
    const double k2x = zd + 0.5 * dt * k1v, k2v = acc(z + 0.5 * dt * k1x, zd + 0.5 * dt * k1v);
    const double k3x = zd + 0.5 * dt * k2v, k3v = acc(z + 0.5 * dt * k2x, zd + 0.5 * dt * k2v);
    const double k4x = zd + dt * k3v, k4v = acc(z + dt * k3x, zd + dt * k3v);
    z += dt / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    zd += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
}

}  // namespace

// Earthquake chain ground → piers → deck → masts → pole bases: each deck mast's base is the
// deck's cross-section point at (lateral_offset, base_height) — checked with the viaduct's own
// DeckPointWeights, an independent interpolation of the state (1e-12 of the peak: round-off) —,
// each ground mast's base the record's ground motion at its chainage (exact), and each mast's
// elastic deflection the independent RK4 integration (20 substeps: (ω h/20)⁴ ≈ 4e-13) of its
// base accelerations as exchanged (1e-9 of the peak). The support point's lateral motion then
// follows the deck's and the mast's transfer (printed: the peak amplification at a deck mast).
TEST(Masts, EarthquakeMovesTheSupportPointsByTheDeckAndTheMastTransfer) {
  const MastConfig mc = libraryMast();
  QuakeRig r(mc, settings(), false);
  r.initialize();
  const std::vector<double> x = r.cat.model().supportChainages();
  ASSERT_EQ(x.size(), 4u);
  const auto& deckModel = r.deck.model();
  const ground_motion::GroundMotion& g = *deckModel.groundExcitation().lateral;
  std::vector<std::array<double, 2>> z(x.size(), {0, 0}), zd(x.size(), {0, 0});
  double base_err = 0, base_peak = 0, ground_err = 0, z_err = 0, z_peak = 0, sup_peak = 0, deck_peak = 0;
  for (int k = 0; k < 3000; ++k) {
    r.step();
    // After the step: the exchange of step k used the deck at t_k + H (Gauss–Seidel: the deck
    // advances first); the masts have advanced with those accelerations.
    const double t = r.deck.time();
    for (std::size_t i = 0; i < x.size(); ++i) {
      const MastBase& b = r.masts.masts->base(i);
      for (int d = 0; d < 2; ++d) {
        rk4(r.masts.masts->mode(d), z[i][static_cast<std::size_t>(d)], zd[i][static_cast<std::size_t>(d)],
            -r.masts.masts->mode(d).participation_translation * b.a(d) - r.masts.masts->mode(d).participation_rotation * b.tilt_acc(d), 1e-3, 20);
        z_err = std::max(z_err, std::abs(z[i][static_cast<std::size_t>(d)] - r.masts.masts->tipDeflection(i, d)));
        z_peak = std::max(z_peak, std::abs(r.masts.masts->tipDeflection(i, d)));
      }
    }
    // The bases were sampled at the exchange, i.e. at the deck's time before this step's
    // advance; compare on the deck's state after the next exchange: sample now by hand.
    const bool deck_mast[4] = {false, true, true, false};
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (deck_mast[i]) {
        const bridge::DeckPointWeights w = deckModel.deckPointWeights(x[i], mc.lateral_offset, mc.base_height);
        double uy = 0, uz = 0;
        for (int j = 0; j < 12; ++j)
          if (w.dofs[static_cast<std::size_t>(j)] >= 0) {
            uy += w.wy[static_cast<std::size_t>(j)] * r.deck.displacement()(w.dofs[static_cast<std::size_t>(j)]);
            uz += w.wz[static_cast<std::size_t>(j)] * r.deck.displacement()(w.dofs[static_cast<std::size_t>(j)]);
          }
        MastBase now[4];
        r.masts.source->sample(now);
        base_err = std::max({base_err, std::abs(now[i].u.y() - uy), std::abs(now[i].u.z() - uz)});
        base_peak = std::max(base_peak, std::abs(uy));
        sup_peak = std::max(sup_peak, std::abs(r.masts.masts->supportDisplacement(i).y() - g.displacement(t)));
        deck_peak = std::max(deck_peak, std::abs(uy - g.displacement(t)));
      } else {
        MastBase now[4];
        r.masts.source->sample(now);
        ground_err = std::max({ground_err, std::abs(now[i].u.y() - g.at(t, x[i]).displacement), std::abs(now[i].a.y() - g.at(t, x[i]).acceleration)});
      }
    }
  }
  std::printf("[mast quake] deck-mast base vs DeckPointWeights %.2e of %.4f m; ground masts %.1e; deflection vs RK4 %.2e of %.3e m; "
              "peak relative-to-ground lateral: deck point %.3e m, support point %.3e m\n",
              base_err, base_peak, ground_err, z_err, z_peak, deck_peak, sup_peak);
  EXPECT_LT(base_err, 1e-12 * base_peak);
  EXPECT_EQ(ground_err, 0.0);
  EXPECT_LT(z_err, 1e-9 * z_peak);
  EXPECT_GT(z_peak, 0.0);
}

namespace {

// The EN 50318:2002 reference pantograph at 300 km/h on the 3-span catenary from x = 5 m, in
// contact through the production coupling; optionally the catenary's poles on masts standing on
// a viaduct at rest under the whole catenary.
std::vector<double> contactForces(const MastConfig* masts, double duration) {
  catenary::Catenary cat("catenary", shortCatenary());
  bridge::ViaductConfig vc = threeSpans();
  vc.spans = {32, 32, 32, 32, 32, 32};  // 0..192 m: under every pole (0, 60, 120, 180 m)
  const bridge::Viaduct deck("bridge", vc);  // never advanced: at rest
  return test::contactForcesOnMasts(cat, deck, nullptr, masts, 5.0, duration);
}

}  // namespace

// A deck at rest (never advanced: the masts see zero base motion) reproduces the rigid-ground
// catenary run bitwise, with rigid and with flexible masts: the coupling is one-way, so an
// unexcited mast stays undeflected and the pole bases are exactly zero (the catenary adds
// k·0 + c·0). The change a flexible mast would bring under the wires' own support forces is
// the feedback the README estimates (< 0.5 % of the uplift) and does not model.
TEST(Masts, DeckAtRestReproducesTheRigidGroundCatenaryBitwise) {
  const double duration = 0.4;  // 33 m of travel under five droppers of the first span
  const std::vector<double> ref = contactForces(nullptr, duration);
  MastConfig rigid = libraryMast(), flexible = libraryMast();
  rigid.rigid = true;
  rigid.foundation = mast::MastFoundation::kDeck;
  flexible.foundation = mast::MastFoundation::kDeck;
  const std::vector<double> a = contactForces(&rigid, duration), b = contactForces(&flexible, duration);
  double mean = 0;
  for (double x : ref) mean += x / static_cast<double>(ref.size());
  std::printf("[mast at rest] %zu contact-force samples, mean %.2f N: rigid masts %s, flexible masts %s\n", ref.size(), mean,
              a == ref ? "bitwise equal" : "differ", b == ref ? "bitwise equal" : "differ");
  EXPECT_GT(mean, 50.0);
  EXPECT_EQ(a, ref);
  EXPECT_EQ(b, ref);
}

// Restart from a checkpoint at a segment boundary continues bitwise (masts, catenary, deck),
// and the Jacobi order gives the same bits with 1 and 2 threads.
TEST(Masts, RestartAndThreadCountAreBitwise) {
  const MastConfig mc = libraryMast();
  auto finalState = [&](SchedulerSettings s, int stop_at, bool restart) {
    QuakeRig r(mc, s);
    r.sch.initialize();
    for (int k = 0; k < stop_at; ++k) r.sch.step();
    StateArchive a;
    if (restart) {
      r.sch.save(a);
      QuakeRig again(mc, s);
      again.sch.initialize();
      again.sch.restore(a);
      for (int k = stop_at; k < 300; ++k) again.sch.step();
      StateArchive out;
      again.sch.save(out);
      return std::pair{std::vector<double>(again.cat.displacement().begin(), again.cat.displacement().end()), out.reals("masts/state")};
    }
    for (int k = stop_at; k < 300; ++k) r.sch.step();
    StateArchive out;
    r.sch.save(out);
    return std::pair{std::vector<double>(r.cat.displacement().begin(), r.cat.displacement().end()), out.reals("masts/state")};
  };
  const auto straight = finalState(settings(), 200, false);
  const auto restarted = finalState(settings(), 200, true);
  EXPECT_EQ(straight.first, restarted.first);
  EXPECT_EQ(straight.second, restarted.second);
  double peak = 0;
  for (std::size_t i = 0; i < straight.second.size(); i += 19) peak = std::max(peak, std::abs(straight.second[i + 1]));
  std::printf("[mast restart] %zu catenary DOFs and %zu mast values bitwise after restart at 0.2 s; lateral tip deflection max %.3e m\n",
              straight.first.size(), straight.second.size(), peak);
  EXPECT_GT(peak, 0.0);
  SchedulerSettings j1 = settings(), j2 = settings();
  j1.order = j2.order = SchedulerOrder::kJacobi;
  j1.threads = 1;
  j2.threads = 2;
  EXPECT_EQ(finalState(j1, 300, false), finalState(j2, 300, false));
}

// The per-step path (exchange: deck sampling, masts, pole bases; the masts' advance) does not
// allocate.
TEST(Masts, StepPathDoesNotAllocate) {
  QuakeRig r(libraryMast(), settings(), false);
  r.initialize();
  for (int k = 0; k < 5; ++k) r.step();
  const long before = hstsim_test_allocations.load();
  for (int k = 0; k < 5; ++k) {
    r.masts.coupling->exchange(0.005);
    r.masts.masts->advance(0.005, 1e-3);
  }
  EXPECT_EQ(hstsim_test_allocations.load() - before, 0);
}

// Bad input from code: a mast that must stand on the deck and does not; a mast with a
// non-positive height.
TEST(Masts, MastOffTheDeckIsAnInputError) {
  bridge::Viaduct deck("bridge", threeSpans());
  catenary::Catenary cat("catenary", shortCatenary(-30.0));
  MastConfig mc = libraryMast();
  mc.foundation = mast::MastFoundation::kDeck;
  EXPECT_THROW(coupling::buildMastsOnDeck(mc, cat, &deck), InputError);
  mc.foundation = mast::MastFoundation::kDeckAndGround;
  EXPECT_THROW(coupling::buildMastsOnDeck(mc, cat, nullptr), InputError);
  mc.height = 0;
  EXPECT_THROW(mast::Masts("masts", mc, {0.0}), InputError);
}

// The strip–wire lateral output: the strip rides on the deck at the head's chainage at the
// strip's height (rail top load_height above the centroid + contact_wire_height), u_y − h·r_x —
// checked against the viaduct's DeckPointWeights at (0, h), round-off —, and the wire at rest
// (the catenary's static equilibrium, not advanced) keeps its reference lateral position: gravity
// and the vertical preloads do not move it sideways (1e-12 m).
TEST(Masts, StripFollowsTheDeckAtTheHeadAndTheWireAtRestIsZero) {
  QuakeRig r(libraryMast(), settings(), false);
  pantograph::PantographConfig p = test::en50318TwoMass();
  p.name = "pantograph";
  p.x0 = 41.0;
  p.speed = 0.0;
  pantograph::Pantograph pan(p);
  coupling::StripWireLateral out("strip_wire", r.cat, &r.deck, {&pan});
  r.initialize();
  r.cat.initialize(0.0);
  pan.initialize(0.0);
  const double h = r.deck.model().config().load_height + r.cat.model().config().contact_wire_height;
  double err = 0, peak = 0;
  for (int k = 0; k < 1500; ++k) {
    r.step();
    const bridge::DeckPointWeights w = r.deck.model().deckPointWeights(41.0, 0.0, h);
    double uy = 0;
    for (std::size_t j = 0; j < 12; ++j)
      if (w.dofs[j] >= 0) uy += w.wy[j] * r.deck.displacement()(w.dofs[j]);
    err = std::max(err, std::abs(out.stripLateral(0) - uy));
    peak = std::max(peak, std::abs(uy));
    EXPECT_NEAR(out.wireLateral(0), 0.0, 1e-12);
  }
  EXPECT_LT(err, 1e-12 * peak);
  EXPECT_GT(peak, 1e-3);
}
