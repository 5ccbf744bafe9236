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
#include "subsystems/line/line_sections.hpp"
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
  // Davis running resistance of one car of this type, R = a + b|v| + c v² opposing its carbody's
  // speed (the longitudinal car types' keys and meaning).
  double resistance_a = 0.0;  // N
  double resistance_b = 0.0;  // N·s/m
  double resistance_c = 0.0;  // N·s²/m²

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.required("name", name, {"-", "A car type of multibody_train.car_types"});
    v.choice("kind", kind, {{"trailer", CarKind::kTrailer}, {"motor", CarKind::kMotor}}, {"-", "trailer or motor car"}, true);
    v.optional("motored_axles", motored_axles, {"-", "Motored wheelsets of the car, counted from its front (0 .. 4)"}, s::atLeast(0));
    v.optional("resistance_a", resistance_a, {"N", "Davis running resistance of one car, constant term (on its carbody, opposing its speed)"}, s::nonNegative());
    v.optional("resistance_b", resistance_b, {"N*s/m", "Davis running resistance of one car, linear term"}, s::nonNegative());
    v.optional("resistance_c", resistance_c, {"N*s^2/m^2", "Davis running resistance of one car, aerodynamic term (give it to the lead car's type for a train-level c on the leading car)"}, s::nonNegative());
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
  traction::LimitTable traction_limit{{17.5e3, 19.0e3}, {0.0, 1.0}};      // [chosen §10], as the longitudinal train's
  traction::LimitTable regeneration_limit{{27.5e3, 29.0e3}, {1.0, 0.0}};  // [chosen §10]
  double hysteresis = 200.0;        // V, play on the voltage the limits read [chosen]
  std::vector<traction::PantographPlace> pantographs;
  std::vector<ContactLoss> contact_loss;

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("efficiency", efficiency, {"-", "Efficiency pantograph to wheel (transformer, converters, motor, gear)"}, s::Range{0.0, 1.0, true, false});
    v.optional("auxiliary_power", auxiliary_power, {"W", "Auxiliary power of the train"}, s::nonNegative());
    v.optional("nominal_voltage", nominal_voltage, {"V", "Supply voltage (RMS) at the pantographs while no power-supply network sets it"}, s::positive());
    v.section("traction_limit", traction_limit, {"", "I_max/I_rated vs pantograph voltage when motoring (read with a power-supply network)"});
    v.section("regeneration_limit", regeneration_limit, {"", "I_max/I_rated vs pantograph voltage when regenerating"});
    v.optional("hysteresis", hysteresis, {"V", "Width of the hysteresis (play) on the voltage the limits read"}, s::nonNegative());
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

// The brakes of the multibody train: the longitudinal train's blending (traction::BrakeConfig:
// service and emergency decelerations, the brake cylinders' lag, the electric brake's fade),
// disc brakes on every wheelset whose clamp force the brake control sets from its share of the
// pneumatic demand at the pads' friction, and wheel-slide protection per wheelset on its slip.
struct DiscBrakeConfig {
  double pad_friction = 0.35;    // -, pad on disc [chosen: organic/sintered pads 0.3–0.4]
  double friction_radius = 0.25; // m, mean friction radius of the discs [chosen: Ø 640–670 mm discs]
  int discs = 4;                 // friction faces' pairs per wheelset [chosen: 2 wheel-mounted discs, both faces]

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("pad_friction", pad_friction, {"-", "Friction coefficient of the pads on the discs"}, s::positive());
    v.optional("friction_radius", friction_radius, {"m", "Mean friction radius of the discs"}, s::positive());
    v.optional("discs", discs, {"-", "Friction faces per wheelset (each with its own pad and clamp force)"}, s::atLeast(1));
  }
};

struct MultibodyBrakeConfig : traction::BrakeConfig {
  DiscBrakeConfig disc;
  traction::AntiSlipConfig slide_protection;  // acts on the discs of every wheelset

  template <class V>
  void visit(V& v) {
    traction::BrakeConfig::visit(v);
    v.section("disc", disc, {"", "Disc brakes on every wheelset: pad friction, friction radius, faces"});
    v.section("slide_protection", slide_protection,
              {"", "Wheel-slide protection of the disc brakes per wheelset on its slip (the anti-slip law: cut above slip_speed, ramp back below); "
                   "the electric brake goes through the drives' anti_slip"});
  }
};

// The torque ripple's components (traction/drive.hpp): fixed frequencies and stator harmonics.
using traction::RippleComponent;

// The driver follows the line's speed profile (line.speed_profile) as an ATP-supervised driver
// (or ATO) does: the permitted speed is the lowest of the profile over the whole train's
// length (a restriction holds until the train's rear has left it; a higher speed ahead is taken
// only then), and ahead of every drop the braking curve at `braking_deceleration` from the point
// the train's front reaches after `reaction_time` at its present speed (the time the applied
// notch and the brake cylinders take to build the brake up), so the train is down at the lower
// speed where the profile says. The driver aims `margin` below the permitted speed with the
// target-speed controller (driver.speed_gain on the speed error, plus the braking curve's own
// deceleration fed forward as a brake notch while the curve binds); the applied notch keeps the
// driver's jerk limit, the emergency brake its time.
struct LineSpeedConfig {
  double margin = 1.0;                 // m/s [chosen: 3.6 km/h, about the P controller's overshoot from its own lag]
  double braking_deceleration = 0.5;   // m/s^2 [chosen: 55 % of the 0.9 m/s^2 full service brake, the rest the controller's headroom]
  double reaction_time = 2.0;          // s [chosen: notch build-up at the jerk limit ~0.9 s + the brake cylinders' 0.8 s lag]

  template <class V>
  void visit(V& v) {
    namespace s = schema;
    v.optional("margin", margin, {"m/s", "The driver aims this far below the permitted speed (the profile over the train's length, the braking curves ahead)"}, s::nonNegative());
    v.optional("braking_deceleration", braking_deceleration, {"m/s^2", "Deceleration of the braking curves ahead of each speed drop (below brake.service_deceleration)"}, s::positive());
    v.optional("reaction_time", reaction_time, {"s", "The braking curve is taken at the point the train's front reaches after this time at its present speed (notch and brake build-up)"}, s::nonNegative());
  }
};

struct MultibodyTractionConfig {
  std::vector<DrivenCarType> car_types;
  traction::DriveConfig drive;
  traction::EffortEnvelope tractive_effort;
  traction::DriverConfig driver;
  std::optional<traction::EffortEnvelope> electric_brake;  // absent: no electric brake (pneumatic only)
  MultibodyBrakeConfig brake;
  double friction_scale = 1.0;                           // -, on the contact's friction outside the sections
  std::vector<traction::AdhesionSection> low_adhesion;   // friction scales by chainage
  std::optional<MultibodyElectricalConfig> electrical;   // absent: an ideal supply, always collecting
  std::vector<RippleComponent> torque_ripple;            // on every motor's air-gap torque (fixed frequencies: the same phase on all; stator harmonics: each motor's own stator angle)
  std::optional<LineSpeedConfig> line_speed;            // present: the driver follows line.speed_profile

  template <class V>
  void visit(V& v) {
    v.list("car_types", car_types, {"", "Kind and motored axles of the car types (a type not listed is a trailer)"}, 1, true);
    v.section("drive", drive,
              {"", "Drive chain of every motored axle (motor model, torque lag, rotor, coupling, gear ratio and efficiency, motor, anti_slip); "
                   "the wheelset's spin inertia, radius and creep come from the car and its contact, so wheel_radius, wheel_inertia, "
                   "gear_inertia and the axle torsion keys are not used here"});
    v.section("tractive_effort", tractive_effort, {"", "Tractive-effort envelope of the whole train vs speed (shared equally by the motored axles)"}, true);
    v.section("driver", driver, {"", "Driver's programme: traction (+) and service-brake (-) notches vs time or chainage, or a target speed; emergency brake"}, true);
    v.optionalSection("electric_brake", electric_brake, {"", "Electric (regenerative) brake envelope of the whole train vs speed (absent: pneumatic brakes only)"});
    v.section("brake", brake, {"", "Brake blending (electric first, disc brakes on all wheelsets for the rest), disc brakes, wheel-slide protection"});
    v.optional("friction_scale", friction_scale, {"-", "Factor on the wheel-rail contact's friction outside the low-adhesion sections"},
               schema::between(0.0, 1.0));
    v.list("low_adhesion", low_adhesion, {"", "Low-adhesion sections: chainage ranges with a factor on the contact's friction (each wheelset reads its own chainage)"});
    v.optionalSection("electrical", electrical, {"", "Pantographs, DC link and losses of contact (absent: an ideal supply)"});
    v.list("torque_ripple", torque_ripple, {"", "Torque ripple on every motor's air-gap torque, T_e (1 + sum a_k sin phi_k), phi_k = 2 pi f_k t + phi0 (fixed frequency) or n_k theta_s + phi0 (a multiple of the stator frequency, theta_s the motor's stator angle): the inverter/4QC harmonics the motor models do not produce"});
    v.optionalSection("line_speed", line_speed,
                      {"", "The driver follows line.speed_profile (ATP-like: the lowest speed over the train's length, braking curves ahead of each drop, a margin below); "
                           "replaces the driver's programme (its speed_gain, jerk_limit and emergency_time still apply)"});
    v.check(!line_speed || line_speed->braking_deceleration < brake.service_deceleration, "line_speed.braking_deceleration",
            "must be below brake.service_deceleration (the full service brake is the controller's headroom to hold the curve)");
    bool motors = false;
    for (const DrivenCarType& c : car_types) motors = motors || c.motored_axles > 0;
    v.check(motors, "car_types", "no car type has motored_axles > 0");
  }
  double frictionAt(double chainage) const;
};

// The drives and brakes of a multibody train: per motored axle its car, wheelset and bogie
// frame, the drive's states with their Zhai history; per wheelset its disc brake and its
// wheel-slide protection; per car its Davis resistance; the energy integrals.
class MultibodyDrives {
 public:
  // cars: the train's cars (formation order); type_names: each car's type. Throws InputError
  // for a motor car type that is not a car type of the train.
  MultibodyDrives(const MultibodyTractionConfig& config, const std::vector<std::string>& car_types_of_train,
                  const std::vector<std::string>& formation, const std::vector<vehicle::Car*>& cars, double total_mass);

  std::size_t axleCount() const { return axles_.size(); }
  std::size_t wheelsetCount() const { return wheelsets_.size(); }
  const MultibodyTractionConfig& config() const { return config_; }
  // The per-axle torque command (motor side) from the notch and the speed (the envelope shared equally).
  double torqueCommand(double notch, double speed) const;
  double notchRate() const { return notch_rate_; }
  // The driver's notch target at time t (lead car at `chainage`, train at `speed`): the
  // programme, or the target-speed controller's clamp(gain (v* − v), −1, 1).
  double notchTarget(double t, double chainage, double speed) const;
  // The notch target of the driver following a speed profile (config().line_speed), the train's
  // front and rear at `front`, `rear`, its speed `speed`: the permitted speed (into *permitted)
  // and the target (into *target), the notch clamp(gain (target - v) + feed-forward, -1, 1).
  double lineSpeedNotch(const line::SpeedProfile& profile, double front, double rear, double speed, double* permitted, double* target) const;
  // Once per macro step from t to t + h, after updateSupply: the blending of the applied notch
  // (traction, or service brake: electric first up to its envelope × fade × regeneration limit,
  // the pneumatic demand for the rest; emergency: pneumatic only), the brake cylinders' lag over
  // the step (exact for the step's constant demand; the discs take its mean over the step).
  // Returns the per-axle motor torque command (< 0: electric brake).
  double command(double t, double h, double notch, double speed);

  void initialize(double speed);
  // Friction scales at the wheelsets of car i (its frames at time t), into the car's input.
  void setFriction(std::size_t car, double t);
  // Zhai's first-order rule for car i's axles and its energy integrals (first: no history).
  void predict(std::size_t car, double dt, bool first);
  // The drives' and disc brakes' torques of car i from their states and the car's current spin:
  // wheelset and bogie-frame moments into the car's external loads (those bodies carry nothing
  // else there); the car's Davis resistance at its carbody's speed (carbodyForce).
  void applyLoads(std::size_t car, double torque_command);
  double carbodyForce(std::size_t car) const { return resistance_force_[car]; }  // N along the track (−R)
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
  struct Wheelset {
    std::size_t car = 0;
    int wheelset = 0, body = 0, bogie = 0;
    double clamp_force = 0;  // N per friction face
    double disc_torque = 0;  // N·m braking the wheelset (its reaction on the bogie frame)
    double slip_speed = 0;   // m/s
  };
  const Wheelset& wheelset(std::size_t w) const { return wheelsets_[w]; }
  double slideFactor(std::size_t w) const { return b_[w]; }
  // Energy integrals (J): per axle airgap work, gear + coupling losses, work on the wheelset and
  // bogie (∫T_axle(ω_w − θ̇_bogie)); per car the creep dissipation of all its wheels; per
  // wheelset the discs' dissipation ∫T_b(ω_w − θ̇_bogie); per car the resistance's ∫R v.
  enum Energy { kAirgap = 0, kLosses, kWheelWork, kEnergyStride };
  double energy(std::size_t a, Energy e) const { return e_[a * kEnergyStride + e]; }
  double creepDissipation(std::size_t car) const { return e_[axles_.size() * kEnergyStride + car]; }
  double discDissipation(std::size_t w) const { return e_[discIndex(w)]; }
  double resistanceWork(std::size_t car) const { return e_[resistanceIndex(car)]; }
  double storedEnergy() const;  // Σ ½J_mω_m² + ½k_cφ²

  // Train totals of the last command: the pneumatic demand after the cylinders' lag (N, ≥ 0),
  // the electric brake commanded (N, ≥ 0), whether the emergency brake is on.
  double pneumaticForce() const { return pneumatic_; }
  double electricBrakeCommand() const { return electric_command_; }
  double resistanceForce() const;  // N, Σ R over the cars now

  // The electrical side, once per macro step from t to t + h (no electrical section: always
  // 1): which pantographs collect (the coupling's flag and the prescribed losses of contact),
  // the DC link's energy (full while any collects, drawn down by the pantograph power while
  // none does), the time each has been without contact; the traction and regeneration limits
  // of the voltages the network set. Returns the factor on the traction torque command (0 once
  // the DC link is below its minimum voltage).
  double updateSupply(double t, double h);
  // Set by a coupling from the pantograph–catenary contact (contact force > 0); default true.
  void setCollecting(std::size_t pantograph, bool on) { contact_[pantograph] = on ? 1.0 : 0.0; }
  // Set by the power-supply coupling (RMS V, held until the next); default the nominal voltage.
  void setSupplyVoltage(std::size_t pantograph, double volts);
  std::size_t pantographCount() const { return collecting_.size(); }
  bool collecting(std::size_t k) const { return collecting_[k] != 0.0; }
  double pantographCurrent(std::size_t k) const;  // A RMS at the held voltage, 0 without contact
  // W drawn by the train now: P_wheel/η + P_aux motoring, P_wheel η + P_aux regenerating
  // (P_wheel = Σ T_e ω_m η_gear < 0), 0 while no pantograph collects.
  double pantographPower() const;
  double pantographPower(std::size_t k) const;   // its share (equal over the collecting ones)
  double supplyVoltage(std::size_t k) const { return voltage_[k]; }
  double dcVoltage() const;                       // V, from the DC link's energy
  double contactLossTime(std::size_t k) const { return lost_[k]; }  // s without contact since the start
  double tractionFactor() const { return traction_factor_; }
  double regenerationFactor() const { return regeneration_factor_; }

  void saveState(StateArchive& a, const std::string& prefix) const;
  void loadState(const StateArchive& a, const std::string& prefix);

 private:
  std::vector<double> contact_, collecting_, lost_;  // per pantograph: coupling flag, collecting now, time lost (s)
  std::vector<double> voltage_, memory_;             // per pantograph: held voltage, the limits' play memory (V)
  double dc_energy_ = 0, traction_factor_ = 1, regeneration_factor_ = 1, supply_factor_ = 1;
  double pneumatic_ = 0, pneumatic_mean_ = 0, electric_command_ = 0;
  MultibodyTractionConfig config_;
  std::vector<vehicle::Car*> cars_;
  std::vector<Axle> axles_;
  std::vector<std::vector<std::size_t>> axles_of_car_;
  std::vector<Wheelset> wheelsets_;
  std::vector<std::vector<std::size_t>> wheelsets_of_car_;
  std::vector<double> car_mass_, resistance_force_, resistance_power_;
  std::vector<const DrivenCarType*> car_type_;  // null: not listed (no resistance)
  double total_mass_ = 0;
  double r0_ = 0, notch_rate_ = 0;
  // States, rates now and one step back; energies likewise (axles × kEnergyStride, cars, wheelsets, cars).
  std::vector<double> y_, dy_, dy_prev_, e_, de_, de_prev_;
  std::vector<double> b_, db_, db_prev_;  // per wheelset: the slide protection's factor on its disc torque
  std::size_t discIndex(std::size_t w) const { return axles_.size() * kEnergyStride + cars_.size() + w; }
  std::size_t resistanceIndex(std::size_t car) const { return axles_.size() * kEnergyStride + cars_.size() + wheelsets_.size() + car; }
  double wheelsetSpin(const vehicle::Car& c, int body) const;  // ω_w, absolute (rad/s)
  void evaluateAxle(std::size_t a, double torque_command, double* dy);
};

}  // namespace hstsim::train
