#include "app/wheelrail_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "coupling/wheel_rail/conicity.hpp"
#include "coupling/wheel_rail/contact_geometry.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/io/results_file.hpp"

namespace hstsim::app {

namespace {

wheel_rail::ContactGeometry makePair(const WheelRailPairOptions& o) {
  if (!(o.gauge > 1.0 && o.gauge < 2.0)) throw InputError("--gauge: must be in (1, 2) m, got " + std::to_string(o.gauge));
  if (!(o.flange_back > 1.0 && o.flange_back < o.gauge)) throw InputError("--flange-back: must be in (1 m, gauge)");
  if (!(o.radius > 0.1 && o.radius < 1.5)) throw InputError("--radius: must be in (0.1, 1.5) m");
  wheel_rail::TrackWheelsetGeometry g;
  g.gauge = o.gauge;
  g.flangeBack = o.flange_back;
  g.nominalRadius = o.radius;
  return wheel_rail::ContactGeometry(wheel_rail::loadProfile(o.wheel), wheel_rail::loadProfile(o.rail, o.cant), g);
}

}  // namespace

int wheelRailGeometry(const WheelRailGeometryOptions& o) {
  if (o.output.empty()) throw InputError("wheelrail geometry: give the output file with -o FILE.h5");
  if (!(o.y_max > 0 && o.y_max <= 0.03)) throw InputError("--ymax: must be in (0, 0.03] m");
  if (!(o.step > 0 && o.step <= o.y_max)) throw InputError("--step: must be in (0, ymax]");
  const wheel_rail::ContactGeometry pair = makePair(o.pair);
  const wheel_rail::ContactTable table(pair, o.y_max, o.step);

  // Everything is computed before the file is created: bad input leaves nothing behind.
  const std::vector<double>& y = table.nodes();
  std::vector<wheel_rail::ContactState> states;
  std::vector<wheel_rail::KinematicPoint> kin;
  for (double yi : y) {
    states.push_back(table.lookup(yi));
    kin.push_back(wheel_rail::kinematicAt(table, yi));
  }
  std::vector<double> amplitudes, conicity;
  for (int a = 1; a <= 10; ++a) {
    amplitudes.push_back(a * 1e-3);
    conicity.push_back(a * 1e-3 <= o.y_max ? wheel_rail::equivalentConicity(table, a * 1e-3) : NAN);
  }
  // Flange contact: the left wheel's contact reaches the flange flank, i.e. its contact angle
  // passes 1.0 rad (57°). Flange flanks stand at 65–70° (S1002: 1.22 rad), while tread and
  // flange-root contacts stay below ~40°; rigid geometry jumps from one to the other, so the
  // onset does not depend on the exact threshold. Located by bisection on the online search.
  constexpr double kFlangeAngle = 1.0;
  double flange_onset = NAN;
  for (std::size_t i = 1; i < y.size(); ++i) {
    if (y[i] > 0 && states[i].wheel[0].points[0].angle > kFlangeAngle && states[i - 1].wheel[0].points[0].angle <= kFlangeAngle) {
      double lo = y[i - 1], hi = y[i];
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (pair.solve(mid).wheel[0].points[0].angle > kFlangeAngle ? hi : lo) = mid;
      }
      flange_onset = hi;
      break;
    }
  }

  auto file = io::ResultsFile::create(o.output, io::ResultsOptions{});
  const int geo = file->declare({"wheel_rail/contact_table", "m, rad",
                                 "Rigid contact per node: y, z, roll; per wheel (left, right) yWheel, yRail, angle, radius",
                                 {"y", "z", "roll", "l_y_wheel", "l_y_rail", "l_angle", "l_radius", "r_y_wheel", "r_y_rail",
                                  "r_angle", "r_radius"}});
  const int kc = file->declare({"wheel_rail/kinematics", "m, rad, -",
                                "Rolling-radius difference, contact-angle difference, roll angle and roll coefficient",
                                {"y", "delta_r", "delta_angle", "roll", "roll_coefficient"}});
  const int cn = file->declare({"wheel_rail/equivalent_conicity", "m, -", "EN 15302 equivalent conicity per amplitude",
                                {"amplitude", "tan_gamma_e"}});
  for (std::size_t i = 0; i < y.size(); ++i) {
    const auto& s = states[i];
    const auto& l = s.wheel[0].points[0];
    const auto& r = s.wheel[1].points[0];
    const double row[] = {y[i], s.pose.z, s.pose.roll, l.yWheel, l.yRail, l.angle, l.radius, r.yWheel, r.yRail, r.angle, r.radius};
    file->record(geo, row);
    const double krow[] = {kin[i].y, kin[i].deltaRadius, kin[i].deltaAngle, kin[i].roll, kin[i].rollCoefficient};
    file->record(kc, krow);
  }
  for (std::size_t i = 0; i < amplitudes.size(); ++i) {
    const double row[] = {amplitudes[i], conicity[i]};
    file->record(cn, row);
  }
  file->setAttribute("wheel_profile", o.pair.wheel);
  file->setAttribute("rail_profile", o.pair.rail);
  file->setAttribute("rail_cant_applied", o.pair.cant);
  file->setAttribute("gauge_m", o.pair.gauge);
  file->setAttribute("flange_back_m", o.pair.flange_back);
  file->setAttribute("nominal_radius_m", o.pair.radius);
  file->setAttribute("flange_contact_onset_m", flange_onset);
  std::string jumps;
  for (double j : table.jumps()) jumps += (jumps.empty() ? "" : ", ") + std::to_string(j);
  file->setAttribute("contact_point_jumps_m", jumps);
  file->close();

  if (!o.csv.empty()) {
    std::ofstream csv(o.csv);
    if (!csv) throw IoError("cannot write " + o.csv);
    csv << "y_m,delta_r_m,delta_angle_rad,roll_rad,roll_coefficient\n";
    csv.precision(10);
    for (const auto& k : kin) csv << k.y << ',' << k.deltaRadius << ',' << k.deltaAngle << ',' << k.roll << ',' << k.rollCoefficient << '\n';
    if (!csv) throw IoError("cannot write " + o.csv);
  }

  if (o.json) {
    nlohmann::json j = {{"output", o.output}, {"nodes", y.size()}, {"flange_contact_onset_m", flange_onset},
                        {"contact_point_jumps_m", table.jumps()}};
    for (std::size_t i = 0; i < amplitudes.size(); ++i)
      if (!std::isnan(conicity[i])) j["equivalent_conicity"].push_back({{"amplitude_m", amplitudes[i]}, {"tan_gamma_e", conicity[i]}});
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("contact-geometry table: %zu nodes over ±%.1f mm; flange contact (angle > %.1f rad) from y = %.3f mm\n",
                y.size(), 1e3 * o.y_max, kFlangeAngle, 1e3 * flange_onset);
    std::printf("contact-point jumps at y [mm]:");
    for (double j : table.jumps()) std::printf(" %.3f", 1e3 * j);
    std::printf("\n");
    std::printf("equivalent conicity (EN 15302):");
    for (std::size_t i = 0; i < amplitudes.size(); ++i)
      if (!std::isnan(conicity[i])) std::printf(" %g mm: %.4f;", 1e3 * amplitudes[i], conicity[i]);
    std::printf("\nwritten: %s%s%s\n", o.output.c_str(), o.csv.empty() ? "" : ", ", o.csv.c_str());
  }
  return 0;
}

}  // namespace hstsim::app
