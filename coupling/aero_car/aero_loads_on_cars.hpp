#pragma once
// Quasi-steady aerodynamic loads on the cars (issue 16; shared/reference/aerodynamics.md §1–§2).
// A staggered exchange like the other couplings on the cars: at the start of every exchange
// interval, for every car,
//  - the air velocity of the case's WindField at the car's chainage s (its centre) and at the
//    height ground_height + reference_height above the ground (the wind's reference height: 4 m
//    above the top of rail by default; on a viaduct or embankment ground_height is the top of
//    rail above the surrounding ground), minus the car's velocity: the train speed along x and —
//    `aerodynamic_damping` — the carbody CoG's lateral velocity (quasi-steady aerodynamic damping),
//    give the apparent wind U_rel and the yaw angle ψ (wind::apparentWind);
//  - the car position's coefficient table (head: the lead car or a car on its own; tail: the last
//    car of a train; middle: the others) gives the six loads about the reference point R (track
//    centre line, top of rail, car middle): F_i = ½ρU_rel²A0 C_Fi(ψ), M_i = ½ρU_rel²A0 d0 C_Mi(ψ),
//    converted from the table's `lee` convention to hstsim's axes (x along chainage, y LEFT, z up)
//    for wind from either side (mirror: for wind from the left the lee side is −y, so
//    F_y = −q C_Fy, M_x = +q d0 C_Mx (a positive M_x about +x tips the roof to −y), M_y = −q d0 C_My
//    (nose up), M_z = −q d0 C_Mz (nose to −y); from the right F_y, M_x and M_z change sign);
//  - the loads move to the carbody CoG G, F_G = F, M_G = M_R + (r_R − r_G) × F, with r_G the CoG's
//    displaced position (x0, q_y, height + q_z) in the carbody's track frame, and are rotated into
//    the carbody's own axes (small rotations, v_body = v − θ × v, as the car model's attachments);
//    they are the carbody's attached load in this coupling's own slot ("aerodynamics"), held over
//    the interval; a pantograph's base reaction on the same roof (coupling/pantograph_car) has its
//    slot, and the car adds the two.
// Options: `ramp` (s) fades the loads in with a half-cosine from the start time (a quasi-static
// run: the car settles into its equilibrium under the mean load without a step); `admittance`
// low-passes the relative air velocity per car with a first-order filter of time constant
// τ = L/U_rel (L = the car's carbody length, the spatial averaging of gusts over the car; exact
// discretisation over the exchange interval, each exchange's sample held over the interval before
// it; the state in the checkpoint).
// The coefficients are track-fixed (the table's ψ is the yaw against the track).
// Flexible carbody (vehicle.car.flexible_carbody): the rigid DOFs get the whole six-component load
// as above (in the mean-axis frame the modes do not change the rigid equations), and the modes
// get the generalised forces of a line load. CHOSEN: the quasi-steady side force, lift and
// rolling moment per unit length are uniform over the car's aerodynamic length L (the car type's
// carbody_length, centred on the car middle), on the line through R along the carbody (track
// centre line, top of rail): f_y = F_y/L, f_z = F_z/L, m_x = M_x,R/L, so that the line load's
// resultant about R is (F_y, F_z, M_x) exactly. The drag F_x and the pitch and yaw moments M_y,
// M_z stay on the rigid DOFs only (their spread along the car is not known from the table; a
// linear spread would excite only the antisymmetric bending modes). The generalised force of
// mode k is Q_k = ∫_L (f_y Φ_k,y + f_z Φ_k,z + m_x Ψ_k,x) dx with the shapes on the line
// interpolated along x from the modal file's points that give rotations (modalLineWeights): each
// point's displacement is carried to the line below it by its rotation (rigid cross-section, the
// beam kinematics of the file's modes: u_line = u_P + Ψ_P × (r_line − r_P)); of the points at
// one x (within the file's tolerance) the one nearest the line; a natural cubic spline through
// them and linear beyond the outermost ones (a free end carries no bending moment: no curvature
// there). The loads are in the carbody's axes (as the rigid part), held over the interval, in this
// coupling's own attached modal slot. Per mode, (∫Φ_y, ∫Φ_z, ∫Ψ_x)/L are computed once at
// construction: each exchange is a dot product. Note: for a free-free beam of uniform mass the
// modes are orthogonal to the rigid translation and rotation (∫μΦ dx = 0), so a uniform line load
// excites them only through a non-uniform mass and the interpolation between the file's points.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "coupling/aero_car/aero_coefficients.hpp"
#include "hstsim/core/cosim.hpp"
#include "hstsim/core/schema.hpp"
#include "subsystems/vehicle/car.hpp"
#include "subsystems/wind/wind_field.hpp"

namespace hstsim::coupling {

struct AeroTablesConfig {
  std::string head, middle, tail;  // coefficient table files (relative to the case file)

  template <class V>
  void visit(V& v) {
    v.optional("head", head, {"-", "Coefficient table of the lead car (and of a car on its own): CSV library file (coupling/aero_car/README.md), relative to the case file"});
    v.optional("middle", middle, {"-", "Coefficient table of the cars between the lead and the last car"});
    v.optional("tail", tail, {"-", "Coefficient table of the last car of a train"});
  }
};

struct AerodynamicsConfig {
  AeroTablesConfig tables;
  std::string ground = "ballast";  // ground configuration every table must be for
  double ground_height = 0.0;      // m, top of rail above the surrounding ground (viaduct deck, embankment)
  double reference_height = 4.0;   // m above the top of rail where each car samples the wind
  double air_density = 1.225;      // kg/m³
  double lee_rail_arm = 0.75;      // m, b0 of C_Mx,lee = C_Mx + (b0/d0) C_Fz
  bool aerodynamic_damping = true; // subtract the carbody's lateral velocity from the air's
  double ramp = 0.0;               // s, half-cosine fade-in of the loads from the start time
  bool admittance = false;         // first-order low-pass of the relative air velocity, τ = L/U_rel
  double admittance_length = 0.0;  // m, L of the filter; 0 = the car type's carbody_length
  int interval = 1;                // macro steps between exchanges

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.section("tables", tables, {"", "Coefficient tables per car position (head, middle, tail)"}, true);
    v.optional("ground", ground, {"-", "Ground configuration: flat, ballast, embankment, viaduct or viaduct_barrier; every table must be for it (its '# ground:' line)"});
    v.check(ground == "flat" || ground == "ballast" || ground == "embankment" || ground == "viaduct" || ground == "viaduct_barrier", "ground",
            "must be flat, ballast, embankment, viaduct or viaduct_barrier");
    v.optional("ground_height", ground_height,
               {"m", "Top of rail above the surrounding ground: on a viaduct the deck height (pier + bearing + girder + track), on an embankment its crest; the wind (whose profile is referred to the ground) is sampled at ground_height + reference_height. Must be > 0 for the viaduct, viaduct_barrier and embankment grounds"},
               s::nonNegative());
    v.optional("reference_height", reference_height, {"m", "Height above the top of rail where each car samples the wind (EN 14067-6 refers its wind to 4 m)"}, s::positive());
    v.optional("air_density", air_density, {"kg/m^3", "Air density rho"}, s::positive());
    v.optional("lee_rail_arm", lee_rail_arm, {"m", "b0, half the distance of the wheel-rail contact points (EN 14067-6: 0.75 m at standard gauge)"}, s::positive());
    v.optional("aerodynamic_damping", aerodynamic_damping, {"-", "Subtract the carbody's lateral velocity from the air's (quasi-steady aerodynamic damping)"});
    v.optional("ramp", ramp, {"s", "Fade the loads in over this time from the start (half-cosine); 0 = at once"}, s::nonNegative());
    v.optional("admittance", admittance, {"-", "First-order low-pass of the relative air velocity per car, time constant admittance_length / U_rel"});
    v.optional("admittance_length", admittance_length, {"m", "Length L of the admittance filter; 0 = the car type's carbody_length"}, s::nonNegative());
    v.optional("interval", interval, {"-", "Exchange the loads every this many macro steps"}, s::between(1, 100000));
  }
};

// The loads on one car at the latest exchange.
struct CarAeroLoad {
  double yaw = 0;                    // rad, ψ
  double speed = 0;                  // m/s, U_rel
  bool from_left = true;             // the relative air comes from the left (lee side right)
  AeroCoefficients c;                // at ψ (table convention)
  double lee_rail_coefficient = 0;   // C_Mx,lee
  std::array<double, 6> at_reference{};  // N, N·m: F, M about R, track axes (y left), ramp included
};

// The six loads about R in track axes (x along, y left, z up) from the apparent wind and the table
// (see the header comment for the signs). Throws InputError when ψ lies outside the table.
CarAeroLoad quasiSteadyLoad(const AeroCoefficientTable& table, const wind::ApparentWind& air, double air_density, double lee_rail_arm);

// (F, M_R) about R to (F, M_G) about G: M_G = M_R + d × F with d = r_R − r_G.
std::array<double, 6> transferLoad(const std::array<double, 6>& at_r, const vehicle::Vec3& d);

// The line load's weights on the modes of a flexible carbody (see the header comment): per mode k
// (∫Φ_k,y dx, ∫Φ_k,z dx, ∫Ψ_k,x dx) / (x_end − x_begin) over [x_begin, x_end] on the line
// y = 0, z = line_z (carbody axes, from the CoG), three per mode; and the modal file's points used
// as stations (ordered by x). Throws InputError (naming `car`) when fewer than two stations lie
// in [x_begin, x_end] (within the file's tolerance).
struct ModalLineWeights {
  std::vector<double> weights;  // 3 per mode: y, z, roll; 1/m·(shape unit)
  std::vector<int> stations;    // point indices of the modal data
};
ModalLineWeights modalLineWeights(const vehicle::FlexibleCarbody& flex, double x_begin, double x_end, double line_z, const std::string& car);

class AerodynamicLoadsOnCars;

// The coupling for the cars of a case (the composition root's one call): reads each position's
// table once into `tables` (shared when two positions name the same file), checks that every
// table is for the case's ground configuration and its car position (InputError
// "file:1:1: aerodynamics.tables.<position>: …"), and gives car i the head table (i = 0), the
// tail table (the last car of a train) or the middle table. The cars' component may be on rigid
// track or added by the track assembly: the scheduler runs the coupling before the cars advance
// either way (its target is the cars' component).
std::unique_ptr<AerodynamicLoadsOnCars> makeAerodynamicLoadsOnCars(const AerodynamicsConfig& config, const wind::WindField& wind,
                                                                   const Component& cars_component, std::vector<vehicle::Car*> cars,
                                                                   std::vector<double> lengths, double start_time,
                                                                   std::vector<std::unique_ptr<AeroCoefficientTable>>& tables);

class AerodynamicLoadsOnCars final : public Coupling {
 public:
  // tables: one per car (the car's position's table; not owned, must outlive the coupling);
  // lengths: the carbody length of each car (admittance); start_time: where the ramp starts.
  // Throws InputError for a flexible carbody without a carbody length or points to integrate
  // the line load over (modalLineWeights), and (rangeError) when the mean wind at the cars'
  // speeds needs a yaw angle outside a car's table.
  AerodynamicLoadsOnCars(std::string name, const AerodynamicsConfig& config, const wind::WindField& wind, const Component& cars_component,
                         std::vector<vehicle::Car*> cars, std::vector<const AeroCoefficientTable*> tables, std::vector<double> lengths,
                         double start_time);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override { return {&cars_component_}; }
  std::vector<const Component*> sources() const override { return {&cars_component_}; }
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;

  // Outputs under aerodynamics/<car name>/ (e.g. aerodynamics/vehicle/car_1/): yaw_angle (rad), apparent_wind_speed (m/s),
  // aerodynamic_force (N) and aerodynamic_moment (N m) about R in track axes (y left),
  // lee_rail_moment_coefficient (-), of the latest exchange.
  void declareOutputs(OutputRecorder& out);
  void recordOutputs(OutputRecorder& out);

  std::size_t carCount() const { return cars_.size(); }
  const CarAeroLoad& load(std::size_t i) const { return loads_[i]; }
  // Car i's line-load weights (empty for a rigid carbody).
  const ModalLineWeights& modalWeights(std::size_t i) const { return modal_[i]; }

 private:
  AerodynamicsConfig config_;
  const wind::WindField& wind_;
  const Component& cars_component_;
  std::vector<vehicle::Car*> cars_;
  std::vector<const AeroCoefficientTable*> tables_;
  std::vector<double> lengths_;
  std::vector<int> slots_;  // each car's attached-load slot of this coupling
  double start_time_;
  std::vector<CarAeroLoad> loads_;
  std::vector<ModalLineWeights> modal_;  // per car (a flexible carbody's)
  std::vector<double> filtered_;  // admittance: per car (w_x, w_y), and a flag row
  bool filter_started_ = false;
  double last_exchange_ = 0;
  struct Ids {
    int yaw = -1, speed = -1, force = -1, moment = -1, lee = -1;
  };
  std::vector<Ids> ids_;
};

}  // namespace hstsim::coupling
