// The train on the flexible line from the command line: a run with cars on the track restarts
// bitwise after kill -9 between checkpoints (the cars' rail inputs are part of their checkpoint,
// the rails' wheel loads are recomputed from the cars' state), gives bitwise the same results on
// 1 and 2 threads, and the cyclic method's partition count changes the results only by its
// documented O(H³) boundary error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <cstdio>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/runner.hpp"
#include "coupling/wheel_rail/vehicle_contact.hpp"
#include "support/cli_run.hpp"

namespace {
namespace fs = std::filesystem;
using hstsim::test::expectIdenticalResults;

hstsim::test::CliResult runHstsim(const std::string& args, const std::string& env = "") {
  return hstsim::test::runCli("hstsim_train_track_cli", HSTSIM_EXE, args, env, HSTSIM_TRAIN_TRACK_DIR);
}
fs::path scratch(const std::string& name) { return hstsim::test::scratchPath("hstsim_train_track_cli", name); }

// Three cars (2 partitions possible), 0.06 s, checkpoints every 0.02 s.
const std::string kCase =
    "cases/two_cars_embankment.yaml --set simulation.duration=0.06 --set checkpoint.interval=0.02 "
    "--set multibody_train.formation=[motor,trailer,motor] --set multibody_train.start=68.0 --set track.slab_count=16";
}  // namespace

TEST(TrainTrackCli, RestartThreadsAndPartitions) {
  const fs::path ref = scratch("ref"), killed = scratch("killed"), two = scratch("two"), p1 = scratch("p1");
  const std::string p2 = " --set multibody_train.partitions=2";
  const auto r = runHstsim("run " + kCase + p2 + " -q --threads 1 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  // kill -9 at step 350, between the checkpoints at 200 and 400: the restart redoes 200 … 350.
  EXPECT_EQ(runHstsim("run " + kCase + p2 + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=350").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  ASSERT_EQ(runHstsim("run " + kCase + p2 + " -q --threads 2 -o '" + two.string() + "'").code, 0);
  expectIdenticalResults(ref / "results.h5", two / "results.h5");
  // One partition against two: the partition boundary is a Jacobi exchange with second-order
  // extrapolation, O(H³) per step (subsystems/train README); on the coupled line the wheel forces
  // of the boundary cars agree within 0.5 % of their peak (a tenth of the convergence bound of
  // the exchange itself, TrainTrack.HalvingTheExchangeInterval…).
  ASSERT_EQ(runHstsim("run " + kCase + " --set multibody_train.partitions=1 -q --threads 1 -o '" + p1.string() + "'").code, 0);
  const hstsim::io::ResultsReader a(ref / "results.h5"), b(p1 / "results.h5");
  for (const std::string s : {"multibody_train/car_1/wheel_vertical_force", "multibody_train/car_2/wheel_vertical_force"}) {
    const Eigen::MatrixXd x = a.read(s), y = b.read(s);
    ASSERT_EQ(x.rows(), y.rows());
    const double peak = x.cwiseAbs().maxCoeff(), diff = (x - y).cwiseAbs().maxCoeff();
    EXPECT_LT(diff, 5e-3 * peak) << s << ": " << diff << " of " << peak;
  }
}

// Consistency with the moving sprung masses: one car whose vertical dynamics are the sprung
// masses' (cases/car_sprung_mass_equivalent.yaml: same wheelset and sprung masses, primary
// stiffness and damping per axle; the masses' Hertz constant G set to the car's contact,
// G = δ0 / P0^(2/3) from its static approach δ0 at the wheel load P0) gives the same rail, slab,
// mortar and deck maxima on the same track within 3 % (the bound). What differs: the
// car's 400 kg carbody on soft air springs (100 kg per axle of the 11 350 kg) and the car's
// full wheel–rail contact (contact angle, creep) against the masses' vertical Hertz spring.
TEST(TrainTrackCli, OneCarEqualsTheSprungMasses) {
  const hstsim::app::CaseConfig car = hstsim::app::loadCase(std::string(HSTSIM_TRAIN_TRACK_DIR) + "/cases/equivalent_car_viaduct.yaml", {});
  const hstsim::wheel_rail::TableVehicleContact contact(*car.wheel_rail);
  const double P0 = (11350.0 + 1901.8) * 9.81 / 2;  // N per wheel: the masses' weight
  const double G = contact.staticApproach(P0, 0.0) / std::pow(P0, 2.0 / 3.0);
  std::printf("the car's Hertz constant G = %.6e m/N^(2/3) (the masses' default 4.253e-8)\n", G);
  const fs::path a = scratch("equivalent_car"), b = scratch("equivalent_masses");
  ASSERT_EQ(runHstsim("run cases/equivalent_car_viaduct.yaml -q -o '" + a.string() + "'").code, 0);
  char set[96];
  std::snprintf(set, sizeof set, " --set sprung_masses.axle.hertz_coefficient=%.9e", G);
  ASSERT_EQ(runHstsim("run cases/equivalent_masses_viaduct.yaml" + std::string(set) + " -q -o '" + b.string() + "'").code, 0);
  const auto ra = runHstsim("report '" + (a / "results.h5").string() + "' --json"), rb = runHstsim("report '" + (b / "results.h5").string() + "' --json");
  ASSERT_EQ(ra.code, 0);
  ASSERT_EQ(rb.code, 0);
  const auto ja = nlohmann::json::parse(ra.out)["track"], jb = nlohmann::json::parse(rb.out)["track"];
  for (const auto& [group, key] : std::vector<std::pair<std::string, std::string>>{{"rail", "max_deflection_at_supports_m"},
                                                                                  {"rail", "max_fastener_force_N"},
                                                                                  {"slab", "max_seat_deflection_m"},
                                                                                  {"mortar", "max_pressure_Pa"},
                                                                                  {"bridge", "max_midspan_deflection_m"}}) {
    const double x = ja[group][key].get<double>(), y = jb[group][key].get<double>();
    std::printf("%s.%s: car %.6e, sprung masses %.6e (%.3f %%)\n", group.c_str(), key.c_str(), x, y, 100 * (x / y - 1));
    EXPECT_NEAR(x, y, 0.03 * std::abs(y)) << group << "." << key;
  }
}

// The sliding windows follow the whole train (the rear wheelset of the last car, across the
// cyclic method's two partitions): a kill -9 at step 1450, after the shift at ≈ 0.137 s that
// follows the checkpoint at 0.1 s, and a restart give bitwise the uninterrupted run — the
// restart rebuilds the windows where the checkpoint left them and shifts them again at the same
// segment boundary. The rail window's position series shows the shifts.
TEST(TrainTrackCli, SlidingWindowsFollowTheTrainAndRestartBitwise) {
  const std::string c = "cases/two_cars_viaduct_sliding.yaml";
  const fs::path ref = scratch("sliding_ref"), killed = scratch("sliding_killed");
  const auto r = runHstsim("run " + c + " -q --threads 1 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=1450").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  const hstsim::io::ResultsReader rr(ref / "results.h5");
  const Eigen::MatrixXd start = rr.read("rail/window_start");
  // Two shifts of one slab (6.5 m) each: from 2.225 m to 15.225 m.
  EXPECT_NEAR(start(0, 0), 2.225, 1e-9);
  EXPECT_NEAR(start(start.rows() - 1, 0), 2.225 + 2 * 6.5, 1e-9);
}

// A coefficient table for another ground configuration than the case's (an embankment table on
// the viaduct): an input error naming the table file (line 1, its '# ground:' metadata) and the
// key, exit 1, nothing written.
TEST(TrainTrackCli, AViaductCaseWithAnEmbankmentTableIsAnInputError) {
  const fs::path dir = scratch("aero_wrong_ground");
  const auto r = runHstsim("run cases/two_cars_viaduct_crosswind.yaml --set aerodynamics.tables.head=../../../cases/library/aero/head_embankment.csv -q -o '" +
                           dir.string() + "'");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("head_embankment.csv:1:1: aerodynamics.tables.head: the table is for ground 'embankment', the case's aerodynamics.ground is 'viaduct'"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "results.h5"));
}

// A run whose integration diverges fails at once, naming the series and the subsystem, instead
// of writing overflowing values and then NaN to the end with exit code 0: the light slabs of
// cases/diverging_light_slabs.yaml bounce at ≈ 675 Hz, beyond what the rails–slabs exchange every
// 0.5 ms can carry, and the exchange amplifies it by orders of magnitude within a few tenths of a
// second. The run ends with the solver-failure exit code 2, its results up to the failure kept
// (every row before it within 1e15) and the checkpoints before it intact.
TEST(TrainTrackCli, ADivergedRunFailsNamingTheSeriesInsteadOfWritingNaN) {
  const fs::path out = scratch("diverged");
  const auto r = runHstsim("run cases/diverging_light_slabs.yaml -q -o '" + out.string() + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("solver failure in subsystem"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("beyond 1e15"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the last checkpoint is intact"), std::string::npos) << r.err;
  const hstsim::io::ResultsReader res(out / "results.h5");
  EXPECT_TRUE(res.hasAttribute("failed_at"));
  const double failed_at = res.numericAttribute("failed_at");
  EXPECT_GT(failed_at, 0.0);
  EXPECT_LT(failed_at, 0.6);  // before the case's end
  const Eigen::MatrixXd md = res.read("track_structure/midspan_displacement");
  ASSERT_GT(md.rows(), 2);
  // Every row before the failing one is finite and within the bound; the failing row is written.
  for (Eigen::Index k = 0; k + 1 < md.rows(); ++k) EXPECT_TRUE(std::abs(md(k, 0)) <= 1e15) << "row " << k;
}

namespace {
// cases/girder_free_vibration.yaml with the given rails–structure exchange and every step h: the
// girder's midspan displacement with the track's own modes (rails on pads ≈ 200 Hz and up)
// averaged out over 5 ms (0 in the first and last 2.4 ms), and the output times.
std::pair<Eigen::MatrixXd, std::vector<double>> girderMidspan(const std::string& mode, double h, const std::string& extra = "") {
  const fs::path out = scratch("girder_" + mode + std::to_string(h) + std::to_string(std::hash<std::string>{}(extra)));
  const std::string step = std::to_string(h);
  const auto r = runHstsim("run cases/girder_free_vibration.yaml --set track.rail_seat_exchange=" + mode + " --set simulation.macro_step=" + step +
                           " --set track.integrator.max_step=" + step + " --set track.rail.integrator.max_step=" + step + " " + extra + " -q -o '" +
                           out.string() + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  const hstsim::io::ResultsReader res(out / "results.h5");
  const Eigen::MatrixXd t = res.read("time"), w = res.read("track_structure/midspan_displacement");
  const Eigen::Index n = w.rows(), half = 12;
  std::vector<double> s(static_cast<std::size_t>(n), 0.0);
  for (Eigen::Index k = half; k + half < n; ++k) s[static_cast<std::size_t>(k)] = w.col(0).segment(k - half, 2 * half + 1).mean();
  return {t, s};
}

// The first mode's damping ratio of the girder in that run (the tests below).
double girderDamping(const std::string& mode, double h) {
  const auto [t, s] = girderMidspan(mode, h);
  // The girder mode's extrema after the first 10 ms.
  const Eigen::Index n = t.rows(), half = 12;
  std::vector<double> ext;
  for (Eigen::Index k = half + 1; k + half + 1 < n; ++k) {
    const double a = s[static_cast<std::size_t>(k - 1)], b = s[static_cast<std::size_t>(k)], c = s[static_cast<std::size_t>(k + 1)];
    if (t(k, 0) > 0.01 && ((b > a && b >= c) || (b < a && b <= c))) ext.push_back(b);
  }
  EXPECT_GE(ext.size(), 7u);
  // Half-swings about the static deflection, and ζ = ln(A_i / A_{i+2}) / 2π averaged.
  double sum = 0;
  int count = 0;
  for (std::size_t i = 0; i + 3 < ext.size(); ++i) {
    const double a0 = std::abs(ext[i + 1] - ext[i]), a2 = std::abs(ext[i + 3] - ext[i + 2]);
    sum += std::log(a0 / a2) / (2.0 * M_PI);
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}
}  // namespace

// The rails–structure exchange's damping of the girders' modes (coupling/track/README.md): the
// first mode of a 32 m girder under the track rings after an axle is set down at midspan, with
// no bridge damping (cases/girder_free_vibration.yaml). The held exchange lags one substructure
// step both ways and so adds a first-order damper of order k_fasteners·H; the midpoint exchange
// predicts both sides to the step's middle and is second order. Checked:
//  - the held exchange's ζ changes with the step at first order (0.1 → 0.05 ms: by more than
//    0.15 %, measured 0.75 → 0.53 %), the midpoint's at second order (by less than 0.05 %,
//    measured 0.34 → 0.32 %);
//  - at 0.1 ms the held exchange damps more than twice the midpoint one (difference > 0.25 %);
//  - the midpoint ζ is at least what the track physically adds for certain: the slabs'
//    mass-proportional Rayleigh term on their rigid motion with the girder, α·m_slab/(2·m·ω)
//    with α = 2ζ_s ω1ω2/(ω1+ω2) of the slabs' 2 % at 20 and 500 Hz (0.23 %; the pads' and
//    mortar's dampers add an uncomputed rest).
// The secant exchange (the rate from the last two exchanged displacements) is second order too and
// must not damp the girder as held does: the same bounds as midpoint (step change < 0.05 %, held's
// excess > 0.25 %, at least the slabs' share), and within 0.05 % of midpoint's ζ at 0.05 ms (two
// second-order schemes converging to the same ζ).
TEST(TrainTrackCli, TheMidpointExchangeRemovesTheHeldExchangesDampingOfTheGirder) {
  const auto zeta = girderDamping;
  const double pi = M_PI, w1 = 2 * pi * 20.0, w2 = 2 * pi * 500.0, alpha = 2 * 0.02 * w1 * w2 / (w1 + w2);
  const double m_slab = 2500.0 * 2.55 * 0.2 * 4 * 6.45 / 32.0, m = 2.8324e4 + m_slab + 2 * 60.64;
  const double f1 = 1.0 / (2 * pi) * std::pow(pi / 32.0, 2) * std::sqrt(3.45e10 * 12.744 / m);
  const double slabs = alpha * m_slab / (2 * m * 2 * pi * f1);
  const double mid = zeta("midpoint", 1e-4), mid2 = zeta("midpoint", 5e-5), held = zeta("held", 1e-4), held2 = zeta("held", 5e-5);
  std::printf("girder first mode (%.2f Hz): damping ratio at 0.1 / 0.05 ms: midpoint %.4f / %.4f %%, held %.4f / %.4f %%; "
              "the slabs' Rayleigh share %.4f %%\n", f1, 100 * mid, 100 * mid2, 100 * held, 100 * held2, 100 * slabs);
  EXPECT_GT(held - held2, 0.0015);
  EXPECT_LT(std::abs(mid - mid2), 0.0005);
  EXPECT_GT(held - mid, 0.0025);
  EXPECT_GE(mid2, slabs);
  const double sec = zeta("secant", 1e-4), sec2 = zeta("secant", 5e-5);
  std::printf("[figure] girder first mode: damping ratio secant %.4f / %.4f %% at 0.1 / 0.05 ms\n", 100 * sec, 100 * sec2);
  EXPECT_LT(std::abs(sec - sec2), 0.0005);
  EXPECT_GT(held - sec, 0.0025);
  EXPECT_GE(sec2, slabs);
  EXPECT_LT(std::abs(sec2 - mid2), 0.0005);
}

// The order of the exchange in its interval: the same girder with the rails, the slabs + girder and
// the macro step at 0.1 ms throughout, exchanging every n = 1, 2, 5, 10 steps (only the exchange's
// interval H_s = n·0.1 ms changes; the structure's own step stays). The error against n = 1 of a
// scheme of order p grows as C·(n^p − 1), so e(10)/e(5) = (10^p − 1)/(5^p − 1): 2.25 for p = 1,
// 4.13 for p = 2. The error: the largest difference of the girder's (5 ms averaged) midspan
// history over 0.3 s. Bounds halfway between, in the exponent: held below p = 1.5 (3.06), secant
// above it.
TEST(TrainTrackCli, TheSecantExchangeIsSecondOrderInTheExchangeInterval) {
  auto errors = [&](const std::string& mode) {
    std::vector<std::vector<double>> runs;
    for (int n : {1, 2, 5, 10})
      runs.push_back(girderMidspan(mode, 1e-4, "--set simulation.duration=0.3 --set track.substructure_interval=" + std::to_string(n)).second);
    std::vector<double> e;
    for (std::size_t i = 1; i < runs.size(); ++i) {
      double d = 0;
      EXPECT_EQ(runs[i].size(), runs[0].size());
      for (std::size_t k = 0; k < std::min(runs[i].size(), runs[0].size()); ++k) d = std::max(d, std::abs(runs[i][k] - runs[0][k]));
      e.push_back(d);
    }
    return e;
  };
  const std::vector<double> held = errors("held"), secant = errors("secant");
  const double bound = (std::pow(10.0, 1.5) - 1) / (std::pow(5.0, 1.5) - 1);
  std::printf("[figure] exchange interval 0.2 / 0.5 / 1 ms against 0.1 ms, girder midspan: held %.3e / %.3e / %.3e m (e10/e5 %.2f), "
              "secant %.3e / %.3e / %.3e m (e10/e5 %.2f)\n", held[0], held[1], held[2], held[2] / held[1], secant[0], secant[1], secant[2],
              secant[2] / secant[1]);
  EXPECT_LT(held[2] / held[1], bound);
  EXPECT_GT(secant[2] / secant[1], bound);
  EXPECT_LT(secant[2], held[2]);
}

// The secant exchange keeps the previous exchange's displacements: they are in the checkpoint, so a
// run killed between checkpoints and restarted, and a run on 2 threads, give bitwise the
// uninterrupted 1-thread run (the cars on the embankment case of RestartThreadsAndPartitions,
// substructure interval 5: the checkpoint at step 200 holds the exchange at step 195).
TEST(TrainTrackCli, TheSecantExchangeRestartsBitwiseOnAnyThreadCount) {
  const fs::path ref = scratch("secant_ref"), killed = scratch("secant_killed"), two = scratch("secant_two");
  const std::string c = kCase + " --set track.rail_seat_exchange=secant";
  const auto r = runHstsim("run " + c + " -q --threads 1 -o '" + ref.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(runHstsim("run " + c + " -q --threads 1 -o '" + killed.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=350").code, 137);
  const auto kr = runHstsim("restart '" + killed.string() + "' -q");
  ASSERT_EQ(kr.code, 0) << kr.err;
  expectIdenticalResults(ref / "results.h5", killed / "results.h5");
  ASSERT_EQ(runHstsim("run " + c + " -q --threads 2 -o '" + two.string() + "'").code, 0);
  expectIdenticalResults(ref / "results.h5", two / "results.h5");
  // Across the sliding windows' shifts (the case of SlidingWindowsFollowTheTrainAndRestartBitwise:
  // the kill follows the shift at ≈ 0.137 s, after the checkpoint at 0.1 s): the exchange after a
  // shift predicts from the rates once (another basis), the same in the restarted run.
  const std::string sliding = "cases/two_cars_viaduct_sliding.yaml --set track.rail_seat_exchange=secant";
  const fs::path sref = scratch("secant_sliding_ref"), skilled = scratch("secant_sliding_killed");
  ASSERT_EQ(runHstsim("run " + sliding + " -q --threads 1 -o '" + sref.string() + "'").code, 0);
  EXPECT_EQ(runHstsim("run " + sliding + " -q --threads 1 -o '" + skilled.string() + "'", "HSTSIM_TEST_KILL_AT_STEP=1450").code, 137);
  ASSERT_EQ(runHstsim("restart '" + skilled.string() + "' -q").code, 0);
  expectIdenticalResults(sref / "results.h5", skilled / "results.h5");
  const Eigen::MatrixXd start = hstsim::io::ResultsReader(sref / "results.h5").read("rail/window_start");
  EXPECT_NEAR(start(start.rows() - 1, 0), 2.225 + 2 * 6.5, 1e-9);
}
