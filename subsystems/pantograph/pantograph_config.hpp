#pragma once
// Case-file description of a lumped-mass pantograph (docs/case-format.md, section
// `pantograph`). No parameter set is built in: masses, springs and dampers come from the case
// file (shared/reference/pantograph_catenary.md lists the EN 50318:2002 two-mass, the
// EN 50318:2018-like three-mass and the DSA380 three-mass data).
//
// Chain, from the contact down (z up, displacements from the unstressed reference position):
//
//   two_mass:    contact – head m1 –(k1,c1)– frame m2 –(k2,c2)– base
//   three_mass:  contact – head m1 –(k1,c1)– upper frame m2 –(k2,c2)– lower frame m3 –(k3,c3)– base
//   four_mass:   contact – front/rear strip (ms, ks, cs) – head (m1, pitch J, pitch spring kθ, cθ)
//                –(k1,c1)– upper frame m2 –(k2,c2)– lower frame m3 –(k3,c3)– base
//
// `stages` lists the masses from the head down, each with the spring and damper that connect
// it to the next stage below (the last one to the base). The static uplift acts on the
// lowest stage (the frame driven by the raising mechanism). The aerodynamic uplift
// F_aero(v) = a·v² + b·v + c (v in m/s, F in N) acts on each collector strip (four_mass) or
// on the head (two_mass, three_mass: the head is the single contact body). v is the running
// speed in still air; in a case with wind it is the air speed along the running direction at the
// strip, the running speed plus the along-track head-wind component of the case's WindField there
// (coupling/pantograph_catenary): the standard's F(v) curve is measured in still air, so the
// along-track relative speed is its consistent argument, and a crosswind's lateral component does
// not enter it.
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"
#include "hstsim/core/structural_integrator.hpp"

namespace hstsim::pantograph {

enum class PantographType { kTwoMass, kThreeMass, kFourMass };

// One mass of the chain with the spring/damper below it.
struct PantographStage {
  double mass = 0.0;       // kg
  double stiffness = 0.0;  // N/m, to the next stage below (or the base)
  double damping = 0.0;    // N·s/m, to the next stage below (or the base)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("mass", mass, {"kg", "Mass of the stage"}, s::positive());
    v.required("stiffness", stiffness, {"N/m", "Spring to the next stage below (the lowest stage: to the base)"}, s::nonNegative());
    v.optional("damping", damping, {"N*s/m", "Damper to the next stage below (the lowest stage: to the base)"}, s::nonNegative());
  }
};

// F_aero(v) = a·v² + b·v + c, v in m/s, F in N (upward positive).
struct AeroUplift {
  double a = 0.0;  // N·s²/m²
  double b = 0.0;  // N·s/m
  double c = 0.0;  // N

  double at(double speed) const { return (a * speed + b) * speed + c; }

  template <class V>
  void visit(V& v) {
    v.optional("a", a, {"N*s^2/m^2", "Quadratic coefficient of F_aero = a v^2 + b v + c (v in m/s)"});
    v.optional("b", b, {"N*s/m", "Linear coefficient of F_aero = a v^2 + b v + c (v in m/s)"});
    v.optional("c", c, {"N", "Constant term of F_aero = a v^2 + b v + c"});
  }
};

// four_mass: one collector strip on its suspension to the head.
struct CollectorStrip {
  double mass = 0.0;       // kg
  double stiffness = 0.0;  // N/m, strip suspension to the head
  double damping = 0.0;    // N·s/m
  AeroUplift aero;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("mass", mass, {"kg", "Mass of the collector strip"}, s::positive());
    v.required("stiffness", stiffness, {"N/m", "Strip suspension stiffness to the head"}, s::positive());
    v.optional("damping", damping, {"N*s/m", "Strip suspension damping to the head"}, s::nonNegative());
    v.section("aero", aero, {"", "Aerodynamic uplift on this strip, F = a v^2 + b v + c (v in m/s: the running speed, plus the along-track head-wind component at the strip when the case has wind)"});
  }
};

// Where a pantograph stands on a car's roof (issue 15): in the car's coordinates at rest, x
// forward from the car centre, y left of the car's centre line, height above the rail top
// (the carbody's reference frame has its origin on the track centre line at rail-top level,
// like every attachment point of the vehicle library). The base follows the carbody there
// (coupling/pantograph_car).
struct PantographMount {
  double x = 0.0;       // m
  double y = 0.0;       // m
  double height = 0.0;  // m

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("x", x, {"m", "Mount point on the roof: distance forward of the car centre (rear half: < 0)"});
    v.optional("y", y, {"m", "Mount point: distance left of the car's centre line"});
    v.required("height", height, {"m", "Mount point: height of the pantograph base above the rail top with the car at rest (replaces base_height)"});
  }
};

struct PantographConfig {
  std::string name = "pantograph";
  PantographType model = PantographType::kTwoMass;
  std::vector<PantographStage> stages;  // head first, lowest frame last
  double static_uplift = 0.0;           // N, on the lowest stage
  AeroUplift aero;                      // two_mass / three_mass: on the head
  // four_mass only
  std::vector<CollectorStrip> strips;   // front, rear
  double strip_spacing = 0.0;           // m, between the strips along the line (at ±spacing/2)
  double head_pitch_inertia = 0.0;      // kg·m², about the head's transverse axis
  double head_pitch_stiffness = 0.0;    // N·m/rad, head pitch to the upper frame
  double head_pitch_damping = 0.0;      // N·m·s/rad
  // all models
  double strip_half_width = 0.0;        // m, lateral half-length of the usable strip (contact zone)
  double speed = 0.0;                   // m/s, along the line
  double x0 = 0.0;                      // m, chainage of the pantograph (head centre) at t = 0
  double base_height = 0.0;             // m, height of the pantograph base above the rail
  double reference_height = 0.0;        // m, height of the strip top above the base at q = 0
  // EN 50318's static force is the contact force at the working height: with this set the run
  // replaces reference_height by the one for which the pantograph, pressed against the wire at
  // the working height (the mean static contact-wire height over the evaluation window), has
  // its spring to the base unstressed and presses with static uplift + aero.
  bool static_force_at_working_height = true;
  IntegratorSettings integrator;
  // On a car (issue 15): the car's index (vehicle: 0; multibody_train: 0 = the lead car), −1 =
  // a fixed base on the ground at base_height. On a car the base follows the carbody at `mount`,
  // base_height is mount.height, and speed and x0 follow the car (case_config.hpp).
  int car = -1;
  PantographMount mount;

  std::size_t expectedStages() const { return model == PantographType::kTwoMass ? 2 : 3; }

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("name", name, {"-", "Component name (output group and checkpoint prefix)"});
    v.choice("model", model,
             {{"two_mass", PantographType::kTwoMass}, {"three_mass", PantographType::kThreeMass},
              {"four_mass", PantographType::kFourMass}},
             {"-", "two_mass: head + frame (EN 50318:2002); three_mass: head + upper + lower frame; four_mass: "
                   "three_mass with two collector strips on a pitching head"},
             true);
    v.list("stages", stages, {"", "Masses from the head down, each with its spring/damper to the stage below"}, 2, true);
    v.check(stages.size() == expectedStages(), "stages",
            model == PantographType::kTwoMass ? "two_mass needs exactly 2 stages (head, frame)"
                                              : "three_mass and four_mass need exactly 3 stages (head, upper frame, lower frame)");
    v.optional("static_uplift", static_uplift, {"N", "Static uplift force of the raising mechanism, on the lowest stage"}, s::nonNegative());
    v.section("aero", aero, {"", "two_mass/three_mass: aerodynamic uplift on the head, F = a v^2 + b v + c (v in m/s: the running speed, plus the along-track head-wind component at the strip when the case has wind; a crosswind's lateral component does not enter)"});
    v.list("strips", strips, {"", "four_mass: the front and the rear collector strip"});
    v.check(model == PantographType::kFourMass ? strips.size() == 2 : strips.empty(), "strips",
            model == PantographType::kFourMass ? "four_mass needs exactly 2 strips (front, rear)"
                                               : "only the four_mass model has collector strips");
    v.optional("strip_spacing", strip_spacing, {"m", "four_mass: distance between the two strips along the line"}, s::nonNegative());
    v.optional("head_pitch_inertia", head_pitch_inertia, {"kg*m^2", "four_mass: pitch inertia of the head"}, s::nonNegative());
    v.optional("head_pitch_stiffness", head_pitch_stiffness, {"N*m/rad", "four_mass: pitch stiffness of the head to the upper frame"}, s::nonNegative());
    v.optional("head_pitch_damping", head_pitch_damping, {"N*m*s/rad", "four_mass: pitch damping of the head to the upper frame"}, s::nonNegative());
    v.check(model != PantographType::kFourMass || strip_spacing > 0, "strip_spacing", "four_mass needs strip_spacing > 0");
    v.check(model != PantographType::kFourMass || head_pitch_inertia > 0, "head_pitch_inertia", "four_mass needs head_pitch_inertia > 0");
    v.required("strip_half_width", strip_half_width, {"m", "Lateral half-length of the usable strip: the contact wire must stay within ±this"}, s::positive());
    v.optional("speed", speed, {"m/s", "Running speed (constant)"}, s::nonNegative());
    v.optional("x0", x0, {"m", "Chainage of the head centre at t = 0"});
    v.optional("base_height", base_height, {"m", "Height of the pantograph base (car roof) above the rail; on a car (car) mount.height replaces it"});
    v.optional("reference_height", reference_height, {"m", "Height of the strip top above the base in the reference position q = 0 (see static_force_at_working_height)"});
    v.optional("static_force_at_working_height", static_force_at_working_height,
               {"-", "true: reference_height is set so that, pressed against the wire at the working height (the mean static contact-wire height over the evaluation window), the spring to the base is unstressed and the contact force is static_uplift + aerodynamic uplift (the standard's static force); false: reference_height as given"});
    v.section("integrator", integrator, {"", "SUNDIALS integrator settings"});
    v.optional("car", car,
               {"-", "The car the pantograph stands on (vehicle: 0; multibody_train: index in the formation, 0 = the lead car); absent or -1: a fixed base on the ground at base_height. On a car its base follows the carbody at mount, and speed and x0 follow the car"});
    v.check(car >= -1, "car", "must be a car index (>= 0), or -1 for a fixed base");
    v.section("mount", mount, {"", "With car: the mount point on the roof, in car coordinates at rest (x forward of the car centre, y left, height above the rail top)"});
    v.check(car >= 0 || (mount.x == 0.0 && mount.y == 0.0 && mount.height == 0.0), "mount", "belongs to a pantograph on a car (give car)");
    v.check(car < 0 || mount.height > 0.0, "mount", "a pantograph on a car needs its mount point {x, y, height}");
    // On a car the base stands at the mount's height (the effective case shows it).
    if (car >= 0 && mount.height > 0.0) base_height = mount.height;
  }
};

}  // namespace hstsim::pantograph
