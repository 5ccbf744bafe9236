#pragma once
// Traction drives on the multibody train (case key `multibody_train.traction`, issue 17): the
// motored wheelsets of the motor cars carry a drive of subsystems/traction/mounted_drive.hpp —
// motor, flexible coupling, gearbox — whose axle torque acts on the wheelset's spin DOF (its
// pitch DOF, the spin perturbation) and whose reaction acts on the bogie frame the motor and
// gearbox hang on. What the torque achieves is decided by the car's own wheel–rail contact
// (the vehicle's WheelRailContactModel: Polach with falling friction, or the other creep
// laws), and the axle-load transfer by the car's multibody dynamics (bogie pitch on the
// primary suspension). The driver's notch programme and the tractive-effort envelope give the
// torque command; low-adhesion sections scale the contact's friction by chainage.
//
// The drives' states (kMountedStride per motored axle) and their energy integrals advance with
// Zhai's first-order rule, in the cars' step, like the cars' own internal states; they are in
// the train's checkpoint.
#include <optional>
#include <string>
#include <vector>

#include "hstsim/core/cosim.hpp"
#include "hstsim/core/schema.hpp"
#include "hstsim/core/state_archive.hpp"
#include "subsystems/traction/adhesion.hpp"
#include "subsystems/traction/effort.hpp"
#include "subsystems/traction/mounted_drive.hpp"
#include "subsystems/traction/traction_config.hpp"
#include "subsystems/train/longitudinal_train.hpp"
#include "subsystems/vehicle/car.hpp"

namespace hstsim::train {

// A vehicle car type of the formation as a traction unit: motor car with its motored axles, or trailer.
struct DrivenCarType {
  std::string name;
  CarKind kind = CarKind::kTrailer;
  int motored_axles = 0;  // the car's first motored_axles wheelsets from the front

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("name", name, {"-", "A car type of multibody_train.car_types"});
    v.choice("kind", kind, {{"trailer", CarKind::kTrailer}, {"motor", CarKind::kMotor}}, {"-", "trailer or motor car"}, true);
    v.optional("motored_axles", motored_axles, {"-", "Motored wheelsets of the car, counted from its front (0 .. 4)"}, s::atLeast(0));
    v.check(motored_axles <= 4, "motored_axles", "a car has 4 wheelsets");
    v.check(kind == CarKind::kMotor || motored_axles == 0, "motored_axles", "a trailer car cannot carry traction motors (kind: trailer)");
  }
};

// A prescribed loss of contact of one pantograph (an interval of time), e.g. to study the
// current interruption without a catenary model.
struct ContactLoss {
  int pantograph = 0;  // index in electrical.pantographs
  double from = 0.0;   // s
  double to = 0.0;     // s

  template <class V>
  void visit(V& v) {
    v.required("pantograph", pantograph, {"-", "Pantograph index in electrical.pantographs (0 = first)"}, schema::atLeast(0));
    v.required("from", from, {"s", "Start of the loss of contact"});
    v.required("to", to, {"s", "End of the loss of contact"});
    v.check(to > from, "to", "must be greater than from");
  }
};

// The train's electrical side as far as the drives feel it: the pantographs it collects by, the
// DC link that carries the inverters through a loss of contact (shared/reference/
// traction_power.md §11.3: hold-up C(U_dc² − U_min²)/(2P)), and the pantograph power
// P = P_wheel/η + P_aux (the longitudinal train's definition) at the nominal voltage.
struct MultibodyElectricalConfig {
  double efficiency = 0.85;         // -, pantograph to wheel [seen: a planning model's 0.85]
  double auxiliary_power = 2.0e5;   // W [chosen]
  double nominal_voltage = 25.0e3;  // V RMS
  double dc_capacitance = 0.06;     // F, all DC links of the train [chosen: 10 mF per motor car, 6 motor cars]
  double dc_voltage = 3000.0;       // V
  double dc_min_voltage = 2700.0;   // V, the inverters stop below it
  std::vector<traction::PantographPlace> pantographs;
  std::vector<ContactLoss> contact_loss;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("efficiency", efficiency, {"-", "Efficiency pantograph to wheel (transformer, converters, motor, gear)"}, s::Range{0.0, 1.0, true, false});
    v.optional("auxiliary_power", auxiliary_power, {"W", "Auxiliary power of the train"}, s::nonNegative());
    v.optional("nominal_voltage", nominal_voltage, {"V", "Supply voltage (RMS) at the pantographs"}, s::positive());
    v.optional("dc_capacitance", dc_capacitance, {"F", "DC-link capacitance of the train"}, s::positive());
    v.optional("dc_voltage", dc_voltage, {"V", "DC-link voltage while collecting"}, s::positive());
    v.optional("dc_min_voltage", dc_min_voltage, {"V", "DC-link voltage below which traction stops"}, s::positive());
    v.list("pantographs", pantographs, {"", "Collecting pantographs (car, offset)"}, 1);
    v.list("contact_loss", contact_loss, {"", "Prescribed losses of contact (pantograph, from, to): no current, the DC link carries the drives until its minimum voltage"});
    v.check(dc_min_voltage < dc_voltage, "dc_min_voltage", "must be below dc_voltage");
    bool ok = true;
    for (const ContactLoss& c : contact_loss) ok = ok && c.pantograph < static_cast<int>(pantographs.size());
    v.check(ok, "contact_loss", "names a pantograph beyond electrical.pantographs");
  }
};

struct MultibodyTractionConfig {
  std::vector<DrivenCarType> car_types;
  traction::DriveConfig drive;
  traction::EffortEnvelope tractive_effort;
  traction::DriverConfig driver;
  double friction_scale = 1.0;                           // -, on the contact's friction outside the sections
  std::vector<traction::AdhesionSection> low_adhesion;   // friction scales by chainage
  std::optional<MultibodyElectricalConfig> electrical;   // absent: an ideal supply, always collecting

  template <class V>
  void visit(V& v) {
    v.list("car_types", car_types, {"", "Kind and motored axles of the car types (a type not listed is a trailer)"}, 1, true);
    v.section("drive", drive,
              {"", "Drive chain of every motored axle (motor model, torque lag, rotor, coupling, gear ratio and efficiency, motor, anti_slip); "
                   "the wheelset's spin inertia, radius and creep come from the car and its contact, so wheel_radius, wheel_inertia, "
                   "gear_inertia and the axle torsion keys are not used here"});
    v.section("tractive_effort", tractive_effort, {"", "Tractive-effort envelope of the whole train vs speed (shared equally by the motored axles)"}, true);
    v.section("driver", driver, {"", "Driver's notch programme (traction notches 0 .. 1; braking is not modelled on the multibody train)"}, true);
    v.optional("friction_scale", friction_scale, {"-", "Factor on the wheel-rail contact's friction outside the low-adhesion sections"},
               schema::between(0.0, 1.0));
    v.list("low_adhesion", low_adhesion, {"", "Low-adhesion sections: chainage ranges with a factor on the contact's friction (each wheelset reads its own chainage)"});
    v.optionalSection("electrical", electrical, {"", "Pantographs, DC link and losses of contact (absent: an ideal supply)"});
    bool motors = false;
    for (const DrivenCarType& c : car_types) motors = motors || c.motored_axles > 0;
    v.check(motors, "car_types", "no car type has motored_axles > 0");
    bool traction_only = driver.mode != traction::DriverMode::kTargetSpeed;
    for (double n : driver.notch) traction_only = traction_only && n >= 0.0;
    v.check(traction_only, "driver", "the multibody train's driver takes traction notches (>= 0, modes notch_time or notch_chainage): braking and the target-speed controller are not modelled here");
    v.check(driver.emergency_time >= 1e29, "driver.emergency_time", "the multibody train has no brake model");
  }
  double frictionAt(double chainage) const;
};

// The drives of a multibody train: per motored axle its car, wheelset and bogie frame, the
// drive's states with their Zhai history, and the energy integrals.
class MultibodyDrives {
 public:
  // cars: the train's cars (formation order); type_names: each car's type. Throws InputError
  // for a motor car type that is not a car type of the train.
  MultibodyDrives(const MultibodyTractionConfig& config, const std::vector<std::string>& car_types_of_train,
                  const std::vector<std::string>& formation, const std::vector<vehicle::Car*>& cars, double total_mass);

  std::size_t axleCount() const { return axles_.size(); }
  const MultibodyTractionConfig& config() const { return config_; }
  // The per-axle torque command (motor side) from the notch and the speed (the envelope shared equally).
  double torqueCommand(double notch, double speed) const;
  double notchRate() const { return notch_rate_; }

  void initialize(double speed);
  // Friction scales at the wheelsets of car i (its frames at time t), into the car's input.
  void setFriction(std::size_t car, double t);
  // Zhai's first-order rule for car i's axles and its energy integrals (first: no history).
  void predict(std::size_t car, double dt, bool first);
  // The drives' torques of car i from their states and the car's current spin: wheelset and
  // bogie-frame moments into the car's external loads (those bodies carry nothing else there).
  void applyLoads(std::size_t car, double torque_command);
  // After the car's step: the rates of its axles' states and energies (slip from its contact).
  void rates(std::size_t car, double torque_command);

  struct Axle {
    std::size_t car = 0;
    int wheelset = 0;  // index in the car model's wheelsets()
    int body = 0, bogie = 0;
    traction::MountedDriveOutputs out{};
    double slip_speed = 0, creep_force = 0;  // m/s, N (both wheels, along x)
  };
  const Axle& axle(std::size_t a) const { return axles_[a]; }
  const double* state(std::size_t a) const { return y_.data() + a * traction::kMountedStride; }
  // Energy integrals (J): per axle airgap work, gear + coupling losses, work on the wheelset and
  // bogie (∫T_axle(ω_w − θ̇_bogie)); per car the creep dissipation of all its wheels.
  enum Energy { kAirgap = 0, kLosses, kWheelWork, kEnergyStride };
  double energy(std::size_t a, Energy e) const { return e_[a * kEnergyStride + e]; }
  double creepDissipation(std::size_t car) const { return e_[axles_.size() * kEnergyStride + car]; }
  double storedEnergy() const;  // Σ ½J_mω_m² + ½k_cφ²

  // The electrical side, once per macro step from t to t + h (no electrical section: always
  // 1): which pantographs collect (the coupling's flag and the prescribed losses of contact),
  // the DC link's energy (full while any collects, drawn down by the pantograph power while
  // none does), the time each has been without contact. Returns the factor on the torque
  // command (0 once the DC link is below its minimum voltage).
  double updateSupply(double t, double h);
  // Set by a coupling from the pantograph–catenary contact (contact force > 0); default true.
  void setCollecting(std::size_t pantograph, bool on) { contact_[pantograph] = on ? 1.0 : 0.0; }
  std::size_t pantographCount() const { return collecting_.size(); }
  bool collecting(std::size_t k) const { return collecting_[k] != 0.0; }
  double pantographCurrent(std::size_t k) const;  // A RMS, 0 without contact
  double pantographPower() const;                 // W drawn by the train now (P_wheel/η + P_aux)
  double dcVoltage() const;                       // V, from the DC link's energy
  double contactLossTime(std::size_t k) const { return lost_[k]; }  // s without contact since the start
  double tractionFactor() const { return traction_factor_; }

  void saveState(StateArchive& a, const std::string& prefix) const;
  void loadState(const StateArchive& a, const std::string& prefix);

 private:
  std::vector<double> contact_, collecting_, lost_;  // per pantograph: coupling flag, collecting now, time lost (s)
  double dc_energy_ = 0, traction_factor_ = 1;
  MultibodyTractionConfig config_;
  std::vector<vehicle::Car*> cars_;
  std::vector<Axle> axles_;
  std::vector<std::vector<std::size_t>> axles_of_car_;
  double r0_ = 0, notch_rate_ = 0;
  // States, rates now and one step back; energies likewise (axles × kEnergyStride, then cars).
  std::vector<double> y_, dy_, dy_prev_, e_, de_, de_prev_;
  void evaluateAxle(std::size_t a, double torque_command, double* dy);
};

}  // namespace hstsim::train
