// Catenary masts on the deck of a track's viaduct (issue 15, `track` on `bridge`): the track
// structure's deck query (bridge::DeckMotionSource) against the girder FE's own shape-function
// interpolation of the foundation DOFs, its documented value over unmodelled spans and its
// continuity when a span enters the span window; a deck at rest against the rigid-ground
// catenary (bitwise); the masts' bases under El Centro; restart bitwise.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "catenary/catenary_cases.hpp"
#include "coupling/catenary_deck/masts_on_deck.hpp"
#include "coupling/pantograph_catenary/pantograph_contact.hpp"
#include "masts/catenary_on_masts_run.hpp"
#include "hstsim/core/state_archive.hpp"
#include "hstsim/io/accelerogram_reader.hpp"
#include "pantograph/pantograph_cases.hpp"
#include "subsystems/track/track_structure.hpp"

extern std::atomic<long> hstsim_test_allocations;

namespace {

using namespace hstsim;
using mast::MastBase;
using mast::MastConfig;

ground_motion::GroundMotion elCentro() {
  const io::Accelerogram a = io::readAccelerogram(std::string(HSTSIM_SOURCE_DIR) + "/cases/data/elcentro_1940_S90W_USACA47.035.txt", "caltech_vol2");
  // The first listed sample at −1 s: the run's first second holds the record's 1–2 s pulses.
  const ground_motion::GroundMotion g({a.dt, a.acceleration}, ground_motion::BaselineCorrection{}, -1.0, 0.0, 0.0);
  return g.scaledToPga(1.0);
}

// Twelve 32 m spans (0..384 m) on 10 m beam piers.
bridge::ViaductConfig twelveSpans() {
  bridge::ViaductConfig c;
  c.spans.assign(12, 32.0);
  c.elements_per_span = 8;
  c.piers.model = bridge::PierModel::kBeam;
  return c;
}

// Six slabs (39 m) from x = 100 m with the span window (one boundary span each side): spans
// 2..6 of twelve modelled (64..224 m), the rest not. The slabs + girders step at 1 ms.
track::TrackConfig slidingTrack() {
  track::TrackConfig c;
  c.slab_count = 6;
  c.start = 100.0;
  c.window.sliding = true;
  c.substructure_interval = 1;
  c.integrator.method = IntegrationMethod::kSdirk;
  c.integrator.max_step = 1e-3;
  return c;
}

SchedulerSettings settings() {
  SchedulerSettings s;
  s.macro_step = 1e-3;
  s.segment_steps = 100;
  return s;
}

// The girder FE's own interpolation of the foundation DOFs at a cross-section point (x, y, h):
// u_y − h·r_x and u_z + y·r_x from ViaductModel::deckPointWeights (the shape functions the
// mortar uses), on the state's tail (the viaduct's DOFs). Every deck DOF is free here (elastic
// bearings), so no ground term enters.
Eigen::Vector2d pointByWeights(const track::TrackStructure& s, double x, double y, double h, int derivative) {
  const bridge::ViaductModel& b = *s.model().viaduct();
  const auto state = derivative == 0 ? s.displacement() : derivative == 1 ? s.velocity() : s.acceleration();
  const auto q = state.tail(b.dofCount());
  const bridge::DeckPointWeights w = b.deckPointWeights(x, y, h);
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < 12; ++k)
    if (w.dofs[k] >= 0) u += Eigen::Vector2d(w.wy[k], w.wz[k]) * q(w.dofs[k]);
  return u;
}

Eigen::Vector2d pointByQuery(const track::TrackStructure& s, double x, double y, double h, int derivative) {
  const bridge::DeckMotion d = s.deckMotionAt(x, derivative);
  return {d.displacement.y() - h * d.roll, d.displacement.z() + y * d.roll};
}

}  // namespace

// (a) Inside the span window the query is the girder FE's interpolation of the foundation DOFs
// (displacement, velocity, acceleration; several chainages and cross-section points): the two
// are different sums of the same 12 products, so they agree to round-off (1e-12 of the peak).
// Over a configured span outside the window it is the ground's rigid motion at that chainage
// (exact), and a span entering the window starts from that motion: under uniform excitation
// its quasi-static state is the rigid translation, so the base of a mast there moves on
// continuously (displacement and velocity to 1e-9 of the motion: the sparse LU's round-off on
// a 10⁴ condition-number system; the acceleration is reported, not bounded — the consistent
// acceleration of the re-started window differs by the neighbours' dynamic forces).
TEST(MastsOnTrack, DeckQueryIsTheGirderInterpolationInsideAndTheGroundOutside) {
  const bridge::ViaductConfig vc = twelveSpans();
  track::TrackStructure s("track_structure", slidingTrack(), &vc);
  ASSERT_TRUE(s.hasDeck());
  const ground_motion::GroundMotion g = elCentro();
  bridge::GroundExcitation e;
  e.lateral = g;
  s.setGroundMotion(e);
  s.initialize(0.0);
  const bridge::ViaductModel& b0 = *s.model().viaduct();
  std::printf("[track deck] span window %zu..%zu: [%.0f, %.0f] m of [0, 384] m\n", s.spanRange().first, s.spanRange().first + s.spanRange().count - 1,
              b0.deckStart(), b0.deckEnd());
  ASSERT_GT(b0.deckStart(), 0.0);
  ASSERT_LT(b0.deckEnd(), 384.0);
  double err[3] = {0, 0, 0}, peak[3] = {0, 0, 0}, out_err = 0;
  const double xs[] = {b0.deckStart(), b0.deckStart() + 13.7, 101.3, 150.0, 171.9, b0.deckEnd()};
  const double points[][2] = {{0.0, 0.0}, {3.1, -1.2}, {-3.1, 2.0}};
  for (int k = 0; k < 300; ++k) {
    s.advance(s.time(), 1e-3);
    if (k % 10 != 9) continue;
    for (double x : xs)
      for (const auto& p : points)
        for (int d = 0; d < 3; ++d) {
          const Eigen::Vector2d a = pointByQuery(s, x, p[0], p[1], d), w = pointByWeights(s, x, p[0], p[1], d);
          err[d] = std::max(err[d], (a - w).cwiseAbs().maxCoeff());
          peak[d] = std::max(peak[d], w.cwiseAbs().maxCoeff());
        }
    // Unmodelled spans (and the window's neighbourhood just outside it).
    for (double x : {10.0, 40.0, b0.deckStart() - 0.5, b0.deckEnd() + 0.5, 300.0, 384.0})
      for (int d = 0; d < 3; ++d) {
        const bridge::DeckMotion m = s.deckMotionAt(x, d);
        const ground_motion::GroundState gs = g.at(s.time(), x);
        const double ref = d == 0 ? gs.displacement : d == 1 ? gs.velocity : gs.acceleration;
        out_err = std::max({out_err, std::abs(m.displacement.y() - ref), std::abs(m.displacement.x()), std::abs(m.displacement.z()),
                            std::abs(m.roll), std::abs(m.pitch)});
      }
  }
  std::printf("[track deck] query vs shape functions: max difference u %.2e of %.3e m, v %.2e of %.3e m/s, a %.2e of %.3e m/s^2; "
              "unmodelled spans vs ground %.1e\n",
              err[0], peak[0], err[1], peak[1], err[2], peak[2], out_err);
  EXPECT_GT(peak[0], 1e-3);
  for (int d = 0; d < 3; ++d) EXPECT_LT(err[d], 1e-12 * peak[d]) << "derivative " << d;
  EXPECT_EQ(out_err, 0.0);

  // Slide the slabs until a span enters ahead; the mast point at its midspan before (the ground)
  // and after (the entering span's quasi-static state).
  const std::size_t first = s.spanRange().first, count = s.spanRange().count;
  const double x_in = vc.start + 32.0 * static_cast<double>(first + count) + 16.0;  // midspan of the next span ahead
  const double t = s.time();
  Eigen::Vector2d before[2], after[2];
  for (int d = 0; d < 2; ++d) before[d] = pointByQuery(s, x_in, 3.1, -1.2, d);
  const Eigen::Vector2d acc_before = pointByQuery(s, x_in, 3.1, -1.2, 2);
  int shifts = 0;
  while (s.spanRange().first + s.spanRange().count == first + count) {
    s.shiftWindow(t, 1);
    ++shifts;
  }
  ASSERT_TRUE(x_in >= s.model().viaduct()->deckStart() && x_in <= s.model().viaduct()->deckEnd());
  for (int d = 0; d < 2; ++d) after[d] = pointByQuery(s, x_in, 3.1, -1.2, d);
  const Eigen::Vector2d acc_after = pointByQuery(s, x_in, 3.1, -1.2, 2);
  const double ju = (after[0] - before[0]).norm(), jv = (after[1] - before[1]).norm();
  std::printf("[track deck] span entering after %d slab shifts at t = %.3f s, mast point at %.0f m: u %.6e -> %.6e m (jump %.1e), "
              "v %.6e -> %.6e m/s (jump %.1e), a %.4e -> %.4e m/s^2\n",
              shifts, t, x_in, before[0].x(), after[0].x(), ju, before[1].x(), after[1].x(), jv, acc_before.x(), acc_after.x());
  EXPECT_GT(std::abs(before[0].x()), 1e-3);
  EXPECT_LT(ju, 1e-9 * before[0].norm());
  EXPECT_LT(jv, 1e-9 * std::max(before[1].norm(), 1e-3));
}

namespace {

// The EN 50318:2002 catenary over 3 spans from x = 5 m (poles 5..185 m over the viaduct's
// 0..384 m) with the reference pantograph at 300 km/h in contact; optionally its poles on masts
// on the track structure's deck, which has no load on it (the deck stays at rest).
std::vector<double> contactForces(const MastConfig* masts, double duration) {
  catenary::CatenaryConfig cc = catenary::test::en50318_2002();
  cc.span_count = 3;
  cc.start = 5.0;
  catenary::Catenary cat("catenary", cc);
  const bridge::ViaductConfig vc = twelveSpans();
  track::TrackStructure deck("track_structure", slidingTrack(), &vc);
  return test::contactForcesOnMasts(cat, deck, &deck, masts, 10.0, duration);
}

}  // namespace

// (b) The track structure integrated with nothing on it stays exactly at rest (zero load, zero
// state: every implicit step returns zero), so its masts — rigid or flexible — see zero base
// motion and the catenary runs bitwise as on rigid ground (the coupling is one-way; README).
TEST(MastsOnTrack, DeckAtRestReproducesTheRigidGroundCatenaryBitwise) {
  const double duration = 0.3;
  const std::vector<double> ref = contactForces(nullptr, duration);
  MastConfig rigid, flexible;
  rigid.rigid = true;
  rigid.foundation = flexible.foundation = mast::MastFoundation::kDeck;
  const std::vector<double> a = contactForces(&rigid, duration), b = contactForces(&flexible, duration);
  double mean = 0;
  for (double x : ref) mean += x / static_cast<double>(ref.size());
  std::printf("[track mast at rest] %zu contact-force samples, mean %.2f N: rigid masts %s, flexible masts %s\n", ref.size(), mean,
              a == ref ? "bitwise equal" : "differ", b == ref ? "bitwise equal" : "differ");
  EXPECT_GT(mean, 50.0);
  EXPECT_EQ(a, ref);
  EXPECT_EQ(b, ref);
}

namespace {

// El Centro (lateral, uniform, absolute) at the track's viaduct; a 6-span catenary from x = −30 m:
// poles at −30 m (ground, off the deck), 30 m (span 0, not modelled), 90, 150, 210 m (in the
// span window), 270 and 330 m (not modelled). Production order: deck, masts, coupling, catenary.
struct TrackQuakeRig {
  bridge::ViaductConfig vc = twelveSpans();
  track::TrackStructure deck;
  catenary::Catenary cat;
  coupling::MastsAssembly masts;
  Scheduler sch;
  static catenary::CatenaryConfig catenaryConfig() {
    catenary::CatenaryConfig c = catenary::test::en50318_2002();
    c.span_count = 6;
    c.start = -30.0;
    return c;
  }
  explicit TrackQuakeRig(SchedulerSettings s) : deck("track_structure", slidingTrack(), &vc), cat("catenary", catenaryConfig()), sch(s) {
    bridge::GroundExcitation e;
    e.lateral = elCentro();
    deck.setGroundMotion(e);
    MastConfig mc;
    mc.foundation = mast::MastFoundation::kDeckAndGround;
    masts = coupling::buildMastsOnDeck(mc, cat, &deck);
    sch.add(deck);
    sch.add(*masts.masts);
    sch.add(*masts.coupling);
    sch.add(cat);
  }
};

}  // namespace

// (c) Under El Centro each mast's base, as the coupling hands it to the masts, is: in the span
// window the deck query's cross-section point — checked against the girder FE's interpolation
// (1e-12 of the peak, round-off) —; over unmodelled spans and beyond the deck the ground's
// motion at its chainage (exact); the tilt is the deck's roll there and zero on the ground.
TEST(MastsOnTrack, EarthquakeBasesAreTheDeckQueryAndTheGroundBeyond) {
  TrackQuakeRig r(settings());
  const ground_motion::GroundMotion g = elCentro();
  const MastConfig mc;
  r.sch.initialize();
  const std::vector<double>& x = r.cat.model().supportChainages();
  ASSERT_EQ(x.size(), 7u);
  const bridge::ViaductModel& b = *r.deck.model().viaduct();
  int in_window = 0, unmodelled = 0, ground = 0;
  for (double xi : x) {
    if (xi < 0 || xi > 384) ++ground;
    else if (xi >= b.deckStart() && xi <= b.deckEnd()) ++in_window;
    else ++unmodelled;
  }
  ASSERT_GT(in_window, 0);
  ASSERT_GT(unmodelled, 0);
  ASSERT_GT(ground, 0);
  std::vector<MastBase> now(x.size());
  double err = 0, peak = 0, ground_err = 0, rel_peak = 0;
  for (int k = 0; k < 600; ++k) {
    r.sch.step();
    r.masts.source->sample(now);
    const double t = r.deck.time();
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (x[i] >= b.deckStart() && x[i] <= b.deckEnd()) {
        for (int d = 0; d < 3; ++d) {
          const Eigen::Vector2d w = pointByWeights(r.deck, x[i], mc.lateral_offset, mc.base_height, d);
          const Eigen::Vector3d& u = d == 0 ? now[i].u : d == 1 ? now[i].v : now[i].a;
          err = std::max({err, std::abs(u.y() - w.x()), std::abs(u.z() - w.y())});
          if (d == 0) peak = std::max(peak, std::abs(w.x()));
          if (d == 0) rel_peak = std::max(rel_peak, std::abs(w.x() - g.at(t, x[i]).displacement));
        }
        const bridge::DeckMotion dm = r.deck.deckMotionAt(x[i], 0);
        err = std::max(err, std::abs(now[i].tilt.y() + dm.roll));
      } else {
        const ground_motion::GroundState gs = g.at(t, x[i]);
        ground_err = std::max({ground_err, std::abs(now[i].u.y() - gs.displacement), std::abs(now[i].v.y() - gs.velocity),
                               std::abs(now[i].a.y() - gs.acceleration), now[i].tilt.cwiseAbs().maxCoeff(), std::abs(now[i].u.z())});
      }
    }
  }
  std::printf("[track mast quake] %d masts in the span window, %d over unmodelled spans, %d on the ground: window bases vs the girder "
              "interpolation %.2e of %.4f m (deck relative to the ground up to %.3e m); others vs the ground %.1e\n",
              in_window, unmodelled, ground, err, peak, rel_peak, ground_err);
  EXPECT_GT(rel_peak, 0.0);
  EXPECT_LT(err, 1e-12 * std::max(peak, 1.0));
  EXPECT_EQ(ground_err, 0.0);
}

// (d) Restart from a checkpoint at a segment boundary continues bitwise (track structure,
// masts, catenary).
TEST(MastsOnTrack, RestartIsBitwise) {
  auto finalState = [&](int stop_at, bool restart) {
    TrackQuakeRig r(settings());
    r.sch.initialize();
    for (int k = 0; k < stop_at; ++k) r.sch.step();
    TrackQuakeRig* run = &r;
    std::unique_ptr<TrackQuakeRig> again;
    if (restart) {
      StateArchive a;
      r.sch.save(a);
      again = std::make_unique<TrackQuakeRig>(settings());
      again->sch.initialize();
      again->sch.restore(a);
      run = again.get();
    }
    for (int k = stop_at; k < 300; ++k) run->sch.step();
    StateArchive out;
    run->sch.save(out);
    return std::tuple{std::vector<double>(run->cat.displacement().begin(), run->cat.displacement().end()), out.reals("masts/state"),
                      std::vector<double>(run->deck.displacement().begin(), run->deck.displacement().end())};
  };
  const auto straight = finalState(200, false);
  const auto restarted = finalState(200, true);
  EXPECT_EQ(std::get<0>(straight), std::get<0>(restarted));
  EXPECT_EQ(std::get<1>(straight), std::get<1>(restarted));
  EXPECT_EQ(std::get<2>(straight), std::get<2>(restarted));
  double peak = 0;
  for (double v : std::get<1>(straight)) peak = std::max(peak, std::abs(v));
  std::printf("[track mast restart] %zu catenary, %zu mast, %zu track-structure values bitwise after restart at 0.2 s (mast state max %.3e)\n",
              std::get<0>(straight).size(), std::get<1>(straight).size(), std::get<2>(straight).size(), peak);
  EXPECT_GT(peak, 0.0);
}

// The per-step sampling (the track deck's query in and outside the span window, the ground
// beyond, the masts' base update and the pole bases) does not allocate.
TEST(MastsOnTrack, StepPathDoesNotAllocate) {
  TrackQuakeRig r(settings());
  r.sch.initialize();
  for (int k = 0; k < 3; ++k) r.sch.step();
  const long before = hstsim_test_allocations.load();
  for (int k = 0; k < 5; ++k) r.masts.coupling->exchange(r.sch.time());
  EXPECT_EQ(hstsim_test_allocations.load() - before, 0);
}
