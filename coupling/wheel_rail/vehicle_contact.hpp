#pragma once
// The vehicle's wheel–rail contact (vehicle::WheelRailContactModel) from this library: rigid
// contact geometry from the precomputed yaw-0 ContactTable, Hertz normal contact at the
// wheels' vertical approach (WheelsetContact::evaluateApproach), creep forces from the chosen
// CreepForceModel. Evaluated inside the car's integration at every right-hand side.
//
// Per wheelset: the table is looked up at the wheelset's lateral position relative to the mean
// of its two rails' lateral positions (alignment irregularity and rail motion); the rigid pose
// z(y), roll(y) of the table, referred to the centred pose, and the rails' vertical positions
// give the height each wheel would have touching its rail, and the difference to the wheel's
// actual height (axle z and roll at the contact point) plus the static approach is the wheel's
// approach δ_w. Rates of the rails enter the creepages (the rail as moving surface).
// Limitations: yaw is in the creepages and in the orientation of the contact frames, not in
// the geometry (the table is for yaw 0); a gauge irregularity does not change the contact
// geometry (only the rails' mean lateral position is used); the rails' own roll is not taken.
#include <string>

#include "coupling/wheel_rail/contact_geometry.hpp"
#include "coupling/wheel_rail/creep_force.hpp"
#include "coupling/wheel_rail/hertz.hpp"
#include "coupling/wheel_rail/wheelset_contact.hpp"
#include "hstsim/core/schema.hpp"
#include "subsystems/vehicle/wheel_rail_interface.hpp"

namespace hstsim::wheel_rail {

enum class VehicleCreepModel { kPolachDry, kPolachWet, kKalker, kShenHedrickElkins, kFastsim };

struct VehicleContactConfig {
  std::string wheel_profile;           // file (SIMPACK .prw or two columns in mm)
  std::string rail_profile;            // file (.prr, two columns, or rail_head_arcs)
  double rail_cant = 0.0;              // -, inclination applied to the rail profile (0 if the file is canted)
  double gauge = 1.435;                // m
  double gauge_depth = 0.014;          // m
  double flange_back = 1.360;          // m
  double rolling_circle_from_flange_back = 0.070;  // m
  double nominal_radius = 0.46;        // m
  VehicleCreepModel creep = VehicleCreepModel::kPolachDry;
  double friction = 0.3;               // -, for the non-Polach models
  double table_range = 0.012;          // m, ± lateral range of the contact table
  double table_step = 5e-4;            // m, table node spacing (refined where needed)
  double creep_speed_floor = 0.0;      // m/s, creepages referred to max(V, this) (0: none)

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("wheel_profile", wheel_profile, {"-", "Wheel profile file (SIMPACK .prw or two columns y z in mm); relative to the case file"});
    v.required("rail_profile", rail_profile, {"-", "Rail profile file (SIMPACK .prr, two columns, or rail_head_arcs); relative to the case file"});
    v.optional("rail_cant", rail_cant, {"-", "Rail inclination applied to the rail profile (e.g. 0.025 for 1:40; 0 when the file is already canted)"}, s::between(0.0, 0.1));
    v.optional("gauge", gauge, {"m", "Track gauge, measured gauge_depth below the rail top"}, s::between(1.0, 2.0));
    v.optional("gauge_depth", gauge_depth, {"m", "Depth below the rail top at which the gauge is measured"}, s::Range{0.0, 0.03, true, false});
    v.optional("flange_back", flange_back, {"m", "Distance between the wheels' flange backs"}, s::between(1.0, 2.0));
    v.optional("rolling_circle_from_flange_back", rolling_circle_from_flange_back, {"m", "Distance from the flange back to the wheel profile's y = 0"}, s::positive());
    v.optional("nominal_radius", nominal_radius, {"m", "Wheel radius at the profile's z = 0 (must equal the car type's wheelset height)"}, s::between(0.1, 1.5));
    v.choice("creep_model", creep,
             {{"polach_dry", VehicleCreepModel::kPolachDry}, {"polach_wet", VehicleCreepModel::kPolachWet}, {"kalker", VehicleCreepModel::kKalker},
              {"shen_hedrick_elkins", VehicleCreepModel::kShenHedrickElkins}, {"fastsim", VehicleCreepModel::kFastsim}},
             {"-", "Creep forces: Polach 2005 dry or wet (falling friction), Kalker linear capped at μN, Shen-Hedrick-Elkins, FASTSIM"});
    v.optional("friction", friction, {"-", "Friction coefficient (kalker, shen_hedrick_elkins, fastsim; Polach takes its own)"}, s::between(0.0, 1.0));
    v.optional("table_range", table_range, {"m", "Lateral range +-y of the precomputed contact table"}, s::Range{0.0, 0.03, true, false});
    v.optional("table_step", table_step, {"m", "Node spacing of the contact table (refined at contact jumps)"}, s::positive());
    v.optional("creep_speed_floor", creep_speed_floor,
               {"m/s", "Creep regularisation near standstill: the creepages are referred to max(V, this), so below it the creep force is a law in the slip "
                       "velocity (f11 dv / floor up to the friction limit) and stays bounded as V -> 0 (a braking stop; an explicit car step h needs "
                       "floor >= 2 f11 r0^2 h / J_spin, README of coupling/wheel_rail); 0: none"}, s::nonNegative());
    v.check(flange_back < gauge, "flange_back", "must be smaller than the gauge");
    v.check(table_step <= table_range, "table_step", "must not exceed table_range");
  }
};

CreepForceModel makeCreepModel(const VehicleContactConfig& config, const Material& material = {});

class TableVehicleContact final : public vehicle::WheelRailContactModel {
 public:
  // Loads the profiles and builds the table (seconds), or reads it from the table cache
  // (table_cache.hpp; TableCache::fromEnvironment()). Throws InputError for bad profiles.
  explicit TableVehicleContact(const VehicleContactConfig& config, const Material& material = {});

  void evaluate(const vehicle::WheelsetMotion& motion, vehicle::WheelsetForces& out) const override;
  double staticApproach(double wheel_load, double speed) const override;
  double nominalRadius() const override { return config_.nominal_radius; }
  double halfSpan() const override { return b0_; }
  double rollingRadius() const override { return r0_; }
  double lateralRange() const override { return config_.table_range; }
  double flangeHeight() const override { return flange_height_; }

  const ContactGeometry& geometry() const { return geometry_; }
  const ContactTable& table() const { return table_; }

 private:
  VehicleContactConfig config_;
  ContactGeometry geometry_;
  ContactTable table_;
  WheelsetContact contact_;
  double z0_ = 0;  // table z at y = 0 (the reference pose)
  double r0_ = 0;  // rolling radius of the centred wheelset
  double b0_ = 0;  // half the lateral distance between its contact points
  double flange_height_ = 0;  // largest z of the wheel profile (flange tip over the rolling circle)
};

// The same contact linearised about the centred wheelset on straight track, for linear
// stability (eigenvalues): the rolling-radius difference from the EN 15302 equivalent conicity,
// Δr = 2 λe y; contact-angle difference and wheelset roll as secants of the rigid contact at the
// same amplitude A, δ_l,r = δ0 ± ε y, roll = ρ y; Kalker's linear longitudinal and lateral creep
// forces f11 ξ, f22 η with the coefficients of the static patch (Hertz at the static wheel load);
// the normal forces linearised (dN/dδ = 1.5 N0/δ0) with their lateral components (the
// gravitational stiffness). Spin creep (f23, f33) is left out, as in the classical linear
// wheelset model (Wickens). Creepages: ξ = (V + ẋ ∓ b0 ψ̇ − Ω r0 (1 ± λe y / r0)) / V,
// η = (ẏ + r0 φ̇) / V − ψ (upper sign left).
class LinearVehicleContact final : public vehicle::WheelRailContactModel {
 public:
  LinearVehicleContact(const TableVehicleContact& contact, double amplitude, const Material& material = {});

  void evaluate(const vehicle::WheelsetMotion& motion, vehicle::WheelsetForces& out) const override;
  // The linear creep law has no spin creep: its centred wheelset has no creep force at any speed.
  double staticApproach(double wheel_load, double) const override { return contact_.staticApproach(wheel_load, 0.0); }
  double nominalRadius() const override { return contact_.nominalRadius(); }
  double rollingRadius() const override { return contact_.rollingRadius(); }
  double halfSpan() const override { return contact_.halfSpan(); }

  double conicity() const { return lambda_; }           // λe at the amplitude
  double contactAngleParameter() const { return eps_; }  // ε, rad/m
  double rollCoefficient() const { return rho_; }        // ρ, rad/m

 private:
  const TableVehicleContact& contact_;
  Material material_;
  double lambda_ = 0, eps_ = 0, rho_ = 0, delta0_ = 0;
  HertzContact hertz_;
};

}  // namespace hstsim::wheel_rail
