#pragma once
// The vehicle as a co-simulation component: the car type's model (shared, immutable) and the
// cars running on the line, each its own integration unit (car.hpp). This issue runs one car at
// constant speed; the train issue adds formations and inter-car couplings on the same pieces.
#include <memory>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/schema.hpp"
#include "subsystems/vehicle/car.hpp"
#include "subsystems/vehicle/car_outputs.hpp"

namespace hstsim::vehicle {

struct VehicleConfig {
  CarTypeConfig car;
  double speed = 97.2222222222222;  // m/s
  double start = 0.0;               // m, chainage of the car centre at t = 0
  double deceleration = 0.0;        // m/s², ramp-down
  double initial_lateral = 0.0;     // m, initial lateral displacement of every wheelset
  double irregularity_ramp = 20.0;  // m, fade-in of the irregularity
  bool wheelset_spin = true;
  CarIntegratorSettings integrator;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.section("car", car, {"", "Car type (usually an include of a vehicle library file, cases/library/vehicle_*.yaml)"}, true);
    v.required("speed", speed, {"m/s", "Constant running speed"}, s::positive());
    v.optional("start", start, {"m", "Chainage of the car centre at t = 0 (the car is at start + speed * t - deceleration * t^2 / 2)"});
    v.optional("deceleration", deceleration, {"m/s^2", "Constant deceleration from `speed` at t = 0 (the ramp-down method of the nonlinear critical speed); 0 = constant speed"}, s::nonNegative());
    v.optional("irregularity_ramp", irregularity_ramp, {"m", "The track irregularity fades in (half-cosine) over the first this many metres the car runs, so that the car, started in its equilibrium on perfect rails, is not struck by the rails' offsets at t = 0; 0 = none"}, s::nonNegative());
    v.optional("initial_lateral", initial_lateral, {"m", "Initial lateral displacement of every wheelset (a disturbance to start hunting); 0 = the static equilibrium"}, s::between(-0.01, 0.01));
    v.optional("wheelset_spin", wheelset_spin, {"-", "Wheelsets roll freely (spin DOF driven by the creep moments); false: spin locked at V/r0"});
    v.section("integrator", integrator, {"", "Time integration of each car"});
  }
};

class Vehicle final : public Component, public StopSource, public FieldSource {
 public:
  Vehicle(std::string name, const VehicleConfig& config, const WheelRailContactModel& contact, const line::Alignment& alignment,
          const line::TrackIrregularity* irregularity);

  const CarModel& model() const { return *model_; }
  std::size_t carCount() const { return cars_.size(); }
  Car& car(std::size_t i) { return *cars_[i]; }
  const Car& car(std::size_t i) const { return *cars_[i]; }

  void initialize(double t0) override;
  void beginSegment(double t) override;
  void advance(double t, double h) override;
  // Per car, under name()/car_<i>/: the series of car_outputs.hpp.
  void declareOutputs(OutputRecorder& out) override;
  void recordOutputs(OutputRecorder& out) override;
  void saveState(StateArchive& archive) const override;
  void loadState(const StateArchive& archive) override;
  IntegratorStatistics statistics() const override;
  // A derailment of a car ends the run (car_outputs.hpp: derailmentStopRequest).
  // Snapshots (ParaView): the carbodies and wheelsets (vehicle/car_outputs.hpp).
  std::vector<FieldMesh> fieldMeshes() const override { return carFieldMeshes(cars_, t0_); }
  void fieldDisplacement(std::size_t mesh, std::span<double> out) const override { carFieldDisplacement(cars_, t0_, mesh, out); }
  std::optional<StopRequest> stopRequest() const override { return derailmentStopRequest(cars_); }

 private:
  std::unique_ptr<CarModel> model_;
  std::vector<std::unique_ptr<Car>> cars_;
  double t0_ = 0;  // the run's start (initialize), the snapshots' reference
  std::vector<CarSeries> series_;
  std::vector<double> row_;
};

}  // namespace hstsim::vehicle
