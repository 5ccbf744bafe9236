#pragma once
// A car type as the vehicle library files describe it: carbody, two bogie frames, four
// wheelsets (6 DOF each), and the primary and secondary suspensions built from the force laws
// of force_elements.hpp. One car type is shared by every car of that type (the train issue):
// it holds parameters only, no state.
//
// Positions of attachment points are given in BOGIE coordinates, for the FRONT bogie and its
// LEFT side: x forward from the bogie centre, y left from the track centre line, z up from the
// top of the rails. The model mirrors them: to the rear bogie (reflection about the car's
// transverse centre plane), to the rear wheelset of a bogie (primary elements: reflection about
// the bogie's transverse centre plane) and to the right side (y → −y, unless mirror_lateral is
// false, e.g. for a centre traction rod). Primary elements are given for the leading wheelset of
// the bogie (at x = +semi_wheelbase). All force laws are odd in the deflection, so a reflected
// element acts the same way.
#include <optional>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"
#include "subsystems/vehicle/flexible_carbody.hpp"
#include "subsystems/vehicle/force_elements.hpp"

namespace hstsim::vehicle {

struct BodyConfig {
  double mass = 1000.0;                 // kg
  std::vector<double> inertia{1, 1, 1};  // kg·m², Ixx (roll), Iyy (pitch / spin), Izz (yaw) about the CoG
  double height = 1.0;                  // m, CoG above the rail top (wheelsets: the axle centre, = wheel radius)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("mass", mass, {"kg", "Mass"}, s::positive());
    v.required("inertia", inertia, {"kg*m^2", "Principal moments of inertia [Ixx, Iyy, Izz] (roll, pitch, yaw) about the centre of mass"}, s::positive());
    v.required("height", height, {"m", "Height of the centre of mass above the rail top"}, s::positive());
    v.check(inertia.size() == 3, "inertia", "needs three values [Ixx, Iyy, Izz]");
  }
};

enum class ElementType { kSpringDamper, kDamper, kSeriesDamper, kAirSpring, kBumpStop, kAntiRollBar, kTorsionSpring };
enum class Axis : int { kX = 0, kY = 1, kZ = 2 };

struct SuspensionElementConfig {
  std::string name;
  ElementType type = ElementType::kSpringDamper;
  std::vector<double> point_lower{0, 0, 0};  // m, bogie coordinates, on the lower body (wheelset / bogie frame)
  std::vector<double> point_upper{0, 0, 0};  // m, on the upper body (bogie frame / carbody)
  bool mirror_lateral = true;
  Axis axis = Axis::kZ;                      // 1-D elements: direction of action
  // spring_damper: stiffness and viscous damping per axis.
  std::vector<double> stiffness{0, 0, 0};    // N/m
  std::vector<double> damping{0, 0, 0};      // N·s/m
  // bump stops carry vertical preload never; springs with vertical stiffness share the static load.
  DamperTable table;                         // damper: force–velocity characteristic (empty: linear `damping` on the axis)
  // The law of the element's type, present exactly for that type.
  std::optional<SeriesSpringDamper> series;  // series_damper
  std::optional<AirSpring> air;              // air_spring (vertical law; shear stiffness in x and y)
  std::optional<BumpStop> stop;              // bump_stop
  std::optional<AntiRollBar> bar;            // anti_roll_bar (relative roll), torsion_spring (relative rotation about axis)

  template <class V>
  void visit(V& v);
};

struct CarTypeConfig;
// "" when the car type has no flexible carbody or its modal file has a point at every carbody
// attachment point and floor point; else what is missing (car_model.cpp).
std::string flexibleCarbodyMismatch(const CarTypeConfig& config);

struct CarTypeConfig {
  std::string name = "car";
  BodyConfig carbody;
  BodyConfig bogie_frame;
  BodyConfig wheelset;
  double bogie_semi_spacing = 8.75;  // m, car centre to bogie centre
  double semi_wheelbase = 1.25;      // m, bogie centre to axle
  double floor_height = 1.3;         // m, above the rail top: the carbody floor points (over the bogie centres and at mid-car) for ride accelerations
  double carbody_length = 0.0;       // m, roof extent along the car (0 = not given)
  double carbody_width = 0.0;        // m, roof extent across the car (0 = not given)
  double carbody_height = 0.0;       // m, roof above the rail top (0 = not given): drawing only (ParaView snapshots)
  std::vector<SuspensionElementConfig> primary;    // between a wheelset (lower) and its bogie frame (upper)
  std::vector<SuspensionElementConfig> secondary;  // between a bogie frame (lower) and the carbody (upper)
  std::optional<FlexibleCarbodyConfig> flexible_carbody;  // absent: rigid carbody

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("name", name, {"-", "Name of the car type"});
    v.section("carbody", carbody, {"", "Carbody (rigid)"}, true);
    v.section("bogie_frame", bogie_frame, {"", "Bogie frame (each of the two)"}, true);
    v.section("wheelset", wheelset, {"", "Wheelset (each of the four); height = the wheel radius; Iyy is the spin inertia"}, true);
    v.required("bogie_semi_spacing", bogie_semi_spacing, {"m", "Half the distance between the bogie centres"}, s::positive());
    v.required("semi_wheelbase", semi_wheelbase, {"m", "Half the bogie wheelbase"}, s::positive());
    v.optional("floor_height", floor_height, {"m", "Height of the carbody floor points (over the bogie centres and at mid-car) for the ride accelerations"}, s::positive());
    v.optional("carbody_length", carbody_length, {"m", "Length of the carbody (its roof), centred on the car centre: the range of a pantograph's mount; 0 = not given (no pantograph on this car type)"}, s::nonNegative());
    v.optional("carbody_width", carbody_width, {"m", "Width of the carbody (its roof), centred on the centre line: the range of a pantograph's mount; 0 = not given"}, s::nonNegative());
    v.optional("carbody_height", carbody_height, {"m", "Height of the carbody's roof above the rail top, for drawing it (output.fields: a box from floor_height to it, carbody_length x carbody_width); 0 = not given"}, s::nonNegative());
    v.list("primary", primary, {"", "Primary suspension of the leading wheelset of the front bogie, left side (mirrored to all axleboxes)"}, 1, true);
    v.list("secondary", secondary, {"", "Secondary suspension of the front bogie, left side (mirrored to both bogies and sides)"}, 1, true);
    v.optionalSection("flexible_carbody", flexible_carbody,
                      {"", "Flexible carbody by modal superposition: the modal file (usually `include: library/carbody_*_modes.yaml`); absent = rigid carbody"});
    v.check(bogie_semi_spacing > semi_wheelbase, "bogie_semi_spacing", "must exceed semi_wheelbase (the bogies may not overlap)");
    if (flexible_carbody) {
      const std::string e = flexibleCarbodyMismatch(*this);
      v.check(e.empty(), "flexible_carbody", e);
    }
  }
};

template <class V>
void SuspensionElementConfig::visit(V& v) {
  namespace s = schema;
  v.required("name", name, {"-", "Element name (unique within its suspension stage)"});
  v.choice("type", type,
           {{"spring_damper", ElementType::kSpringDamper}, {"damper", ElementType::kDamper}, {"series_damper", ElementType::kSeriesDamper},
            {"air_spring", ElementType::kAirSpring}, {"bump_stop", ElementType::kBumpStop}, {"anti_roll_bar", ElementType::kAntiRollBar},
            {"torsion_spring", ElementType::kTorsionSpring}},
           {"-", "spring_damper (linear, per axis); damper (force-velocity table along axis); series_damper (damper in series with a stiffness, along axis); air_spring (vertical with reservoir, shear in x and y); bump_stop (gap + force table along axis); anti_roll_bar (relative roll); torsion_spring (relative rotation about axis, e.g. z: a secondary yaw stiffness)"},
           true);
  v.optional("point_lower", point_lower, {"m", "Attachment on the lower body [x, y, z] in bogie coordinates (x from the bogie centre, y from the track centre, z above the rail top)"});
  v.optional("point_upper", point_upper, {"m", "Attachment on the upper body [x, y, z] in bogie coordinates"});
  v.optional("mirror_lateral", mirror_lateral, {"-", "Also place the element mirrored to the right side (y -> -y)"});
  v.choice("axis", axis, {{"x", Axis::kX}, {"y", Axis::kY}, {"z", Axis::kZ}}, {"-", "damper, series_damper, bump_stop: direction of action (track-frame axis); torsion_spring: axis of the rotation"});
  v.optional("stiffness", stiffness, {"N/m", "spring_damper: stiffness [kx, ky, kz]"}, s::nonNegative());
  v.optional("damping", damping, {"N*s/m", "spring_damper: damping [cx, cy, cz]; damper without a table: damping[axis]"}, s::nonNegative());
  v.optional("velocity", table.velocity, {"m/s", "damper: velocities of the force-velocity characteristic (ascending, >= 0: odd-symmetric)"});
  v.optional("force", table.force, {"N", "damper: forces of the characteristic"});
  v.optionalSection("series", series, {"", "series_damper (required there, only there): the damper and its series stiffness"});
  v.optionalSection("air_spring", air, {"", "air_spring (required there, only there): vertical law with reservoir, shear stiffness"});
  v.optionalSection("stop", stop, {"", "bump_stop (required there, only there): free play and force table"});
  v.optionalSection("bar", bar, {"", "anti_roll_bar and torsion_spring (required there, only there): torsional stiffness"});
  v.check(series.has_value() == (type == ElementType::kSeriesDamper), "series", "belongs to (and is required by) type series_damper");
  v.check(air.has_value() == (type == ElementType::kAirSpring), "air_spring", "belongs to (and is required by) type air_spring");
  v.check(stop.has_value() == (type == ElementType::kBumpStop), "stop", "belongs to (and is required by) type bump_stop");
  v.check(bar.has_value() == (type == ElementType::kAntiRollBar || type == ElementType::kTorsionSpring), "bar",
          "belongs to (and is required by) types anti_roll_bar and torsion_spring");
  v.check(point_lower.size() == 3 && point_upper.size() == 3, "point_lower", "points need three coordinates [x, y, z]");
  v.check(stiffness.size() == 3 && damping.size() == 3, "stiffness", "stiffness and damping need three values [x, y, z]");
  v.check(table.velocity.size() == table.force.size(), "force", "needs one force per velocity");
  bool ascending = true;
  for (std::size_t i = 1; i < table.velocity.size(); ++i) ascending = ascending && table.velocity[i] > table.velocity[i - 1];
  v.check(ascending && (table.velocity.empty() || table.velocity.size() >= 2), "velocity", "needs >= 2 strictly ascending velocities");
  v.check(type != ElementType::kDamper || !table.velocity.empty() || damping.size() != 3 || damping[static_cast<int>(axis)] > 0, "damping",
          "a damper needs a force-velocity table or damping on its axis");
}

}  // namespace hstsim::vehicle
