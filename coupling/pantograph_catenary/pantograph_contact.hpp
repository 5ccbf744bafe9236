#pragma once
// Pantograph–catenary contact (penalty, no tension): for every collector strip the contact
// point is found inside the contact-wire element at the strip's chainage, the penetration of
// the strip into the wire gives F = k_c·max(0, z_strip − z_wire); F pushes the wire up and
// the strip down, distributed on the wire with the element's shape functions at the moving
// contact point (the wire evaluates x(t) = x_ref + v·(t − t_ref) at every residual call), and
// friction μ·F acts along the wire in the direction of travel. Staggered exchange: the force
// from the states at the start of the macro step is held over the step (numerics.md: the
// contact frequency ≈ 14 Hz allows an exchange every 0.25–1 ms).
#include <array>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/schema.hpp"
#include "subsystems/catenary/catenary.hpp"
#include "subsystems/catenary/section_window.hpp"
#include "subsystems/pantograph/pantograph.hpp"
#include "subsystems/wind/wind_field.hpp"

namespace hstsim::coupling {

struct PantographContactConfig {
  int interval = 1;          // macro steps between exchanges
  double stiffness = 5.0e4;  // N/m, penalty stiffness k_c
  double friction = 0.0;     // -, μ along the wire

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("interval", interval, {"-", "Exchange every this many macro steps"}, s::between(1, 100000));
    v.optional("stiffness", stiffness, {"N/m", "Penalty contact stiffness k_c (force = k_c × penetration, no tension)"}, s::positive());
    v.optional("friction", friction, {"-", "Friction coefficient μ along the wire (force μ F_c in the direction of travel)"},
               s::between(0.0, 1.0));
  }
};

// The reference_height for which a pantograph pressed against a contact wire at
// `working_height` (m above the rail, the same for every strip) has the spring of its lowest
// stage unstressed, so that it presses with static_uplift + aerodynamic uplift (EN 50318's
// static force at the working height).
double workingReferenceHeight(const pantograph::PantographConfig& config, double working_height, double contact_stiffness);
// The working height of a pantograph pressing with `force` over [x0, x1]: the mean height of
// the contact point in static equilibrium under that force (dead load plus the force at the
// point), sampled every `spacing` m — where the pantograph runs on average, the wire's own
// static uplift under the contact force included (it is ~F × elasticity, tens of mm).
double meanWorkingHeight(catenary::Catenary& catenary, double x0, double x1, double force, double spacing = 5.0);
// The same on a line of tension sections: at each sample the force on the section whose contact
// wire hangs lowest there in its static equilibrium (the one the strip meets first).
double meanWorkingHeight(const std::vector<catenary::Catenary*>& sections, double x0, double x1, double force, double spacing = 5.0);

class PantographCatenaryContact final : public Coupling {
 public:
  PantographCatenaryContact(std::string name, const PantographContactConfig& config, catenary::Catenary& catenary,
                            std::vector<pantograph::Pantograph*> pantographs);
  // A line of tension sections (each its own component): every strip touches every contact
  // wire under it, each through its own penalty contact; the strip feels the sum. Where the
  // sections overlap two wires can carry force at once.
  PantographCatenaryContact(std::string name, const PantographContactConfig& config, std::vector<catenary::Catenary*> sections,
                            std::vector<pantograph::Pantograph*> pantographs);
  // A long line as a sliding window of tension sections: the same contact with the sections the
  // window holds at each exchange (in ascending section order, so ties and sums go as with every
  // section built).
  PantographCatenaryContact(std::string name, const PantographContactConfig& config, catenary::SectionWindow& window,
                            std::vector<pantograph::Pantograph*> pantographs);

  void exchange(double t) override;
  std::vector<const Component*> targets() const override;
  std::vector<const Component*> sources() const override { return targets(); }  // reads the strips and the wires

  // Puts every pantograph at rest against the wire's static equilibrium at t0: strips at the
  // wire height plus the penetration of their static contact force, frames in equilibrium,
  // contact forces set. Call before the scheduler's initialize().
  void seatPantographs(double t0);

  // The case's wind for the pantographs' aerodynamic uplift: at every exchange (and when seating)
  // each strip's F_aero(v) gets v = the air speed along its running direction, the running speed
  // plus the along-track head-wind component of `wind` at the strip's chainage and height
  // (rail_height + the strip's height above the rail; rail_height the top of rail above the
  // ground, the catenary wires' catenary.wind.rail_height, so strips and wires see the same air).
  // Without a call the uplift is evaluated at the running speed (still air), bitwise as before.
  void sampleWind(const wind::WindField& wind, double rail_height);

  // Contact force per strip of pantograph p from the latest exchange (all wires), N.
  const std::vector<double>& contactForces(std::size_t p) const { return forces_[p]; }
  // The part of it on section c's contact wire: the latest exchange's loads on that section,
  // strip by strip in pantograph order (N, vertical). With a window c counts the held sections in
  // ascending order.
  double sectionForce(std::size_t c, std::size_t strip) const { return loads_[c][strip].force.z(); }
  std::size_t sectionCount() const { return catenaries_.size(); }

 private:
  // The static contact-wire height at chainage x the strip meets first: the lowest of the
  // sections covering x.
  double lowestStaticWire(double x) const;
  // With a window: catenaries_ = the sections it holds now, ascending, then nullptr (no allocation).
  void refreshSections();

  // The air speed along pantograph p's running direction at its strips (`wind_` set), at height z.
  void setAirSpeeds(std::size_t p, double t, const double* z);

  PantographContactConfig config_;
  const wind::WindField* wind_ = nullptr;
  double rail_height_ = 0;
  std::array<double, pantograph::PantographModel::kMaxStrips> air_{};
  std::vector<catenary::Catenary*> catenaries_;
  catenary::SectionWindow* window_ = nullptr;
  bool sectioned_ = false;  // several contact wires (sections or a window): each strip checks each wire's coverage
  std::vector<pantograph::Pantograph*> pantographs_;
  std::vector<std::vector<double>> forces_, lateral_;
  std::vector<std::vector<catenary::WireLoad>> loads_;  // [section][strip]
  std::vector<double> penetration_, wire_y_;            // per section, scratch of one strip
};

}  // namespace hstsim::coupling
