#include "coupling/track/track_couplings.hpp"

#include <cmath>
#include <stdexcept>

namespace hstsim::coupling {

RailsOnTrackStructure::RailsOnTrackStructure(std::string name, int interval, track::Rail& rails, track::TrackStructure& structure,
                                             track::RailSeatExchange mode, double step)
    : Coupling(std::move(name), interval), rails_(rails), structure_(structure), mode_(mode), step_(step) {
  if (mode_ != track::RailSeatExchange::kHeld && !(step_ > 0))
    throw std::invalid_argument("RailsOnTrackStructure: the midpoint and secant exchanges need the substructure step");
  const track::RailModal& r = rails_.model();
  const track::TrackStructureModel& s = structure_.model();
  if (r.supportCount() != s.supportCount())
    throw std::invalid_argument("RailsOnTrackStructure: " + std::to_string(r.supportCount()) + " rail supports, " +
                                std::to_string(s.supportCount()) + " slab seats");
  for (std::size_t j = 0; j < r.supportCount(); ++j) {
    const slab::FastenerPoint& p = s.slab(static_cast<int>(j / s.config().slab.fasteners.count))
                                       .fastenerPoint(j % static_cast<std::size_t>(s.config().slab.fasteners.count));
    if (std::abs(p.x - r.supportChainage(j)) > 1e-9 * (1.0 + std::abs(p.x)))
      throw std::invalid_argument("RailsOnTrackStructure: rail support " + std::to_string(j) + " is not on its slab seat");
  }
  base_.resize(r.supportCount());
  forces_.resize(r.supportCount());
}

void RailsOnTrackStructure::exchange(double t) {
  if (mode_ == track::RailSeatExchange::kHeld) {
    transfer(t, rails_.displacement(), rails_.velocity(), structure_.displacement(), structure_.velocity());
    return;
  }
  if (mode_ == track::RailSeatExchange::kSecant) {
    exchangeSecant(t);
    return;
  }
  // Midpoint: what both sides hold over the step is the other's state predicted to the step's
  // middle, so the one-step lag of the held exchange (first order: it damps the girders' slow
  // modes by about k_fasteners × step) becomes second order. Resized only when the structure's
  // span window changes its DOF count.
  const double h = 0.5 * step_;
  if (q_mid_.size() != structure_.displacement().size()) q_mid_.resize(structure_.displacement().size());
  if (rail_q_mid_.size() != rails_.displacement().size()) rail_q_mid_.resize(rails_.displacement().size());
  q_mid_ = structure_.displacement() + h * structure_.velocity();
  rail_q_mid_ = rails_.displacement() + h * rails_.velocity();
  transfer(t + h, rail_q_mid_, rails_.velocity(), q_mid_, structure_.velocity());
}

// Secant: the rate over the step from the last two exchanged displacements,
// q_n + (q_n − q_{n−1})/2, instead of midpoint's q_n + H/2·v_n. Second order like midpoint, but
// the prediction is bounded by the states themselves: a seat mode the step does not resolve
// (ω·H > 4.5 on the ×1000 track) carries ω·H/2 times its displacement in its velocity, which
// midpoint feeds back through the pads; the secant does not (stable to ω_max·H ≈ 8.5,
// scripts/rail_seat_exchange_stability.py). The velocities are handed over as they are (as with
// midpoint: the pads' dampers and the seats' rates). Without a valid previous exchange — the first
// one, after the static preload, after a window shift or a span-window rebuild (another basis) —
// q_{n−1} = q_n − H·v_n: one midpoint prediction.
void RailsOnTrackStructure::exchangeSecant(double t) {
  const double h = 0.5 * step_;
  const auto rq = rails_.displacement();
  const auto sq = structure_.displacement();
  const double rail_start = rails_.model().windowStart(), structure_start = structure_.windowStart();
  const bool valid = history_ && rail_q_prev_.size() == rq.size() && q_prev_.size() == sq.size() &&
                     std::abs(t - step_ - t_prev_) <= 1e-3 * step_ && rail_start == rail_start_prev_ && structure_start == structure_start_prev_;
  if (q_mid_.size() != sq.size()) q_mid_.resize(sq.size());
  if (rail_q_mid_.size() != rq.size()) rail_q_mid_.resize(rq.size());
  if (valid) {
    q_mid_ = 1.5 * sq - 0.5 * q_prev_;
    rail_q_mid_ = 1.5 * rq - 0.5 * rail_q_prev_;
  } else {
    q_mid_ = sq + h * structure_.velocity();
    rail_q_mid_ = rq + h * rails_.velocity();
  }
  transfer(t + h, rail_q_mid_, rails_.velocity(), q_mid_, structure_.velocity());
  if (q_prev_.size() != sq.size()) q_prev_.resize(sq.size());
  if (rail_q_prev_.size() != rq.size()) rail_q_prev_.resize(rq.size());
  q_prev_ = sq;
  rail_q_prev_ = rq;
  t_prev_ = t;
  rail_start_prev_ = rail_start;
  structure_start_prev_ = structure_start;
  history_ = true;
}

void RailsOnTrackStructure::saveState(StateArchive& archive) const {
  if (mode_ != track::RailSeatExchange::kSecant) return;
  const std::string p = "couplings/" + name() + "/";
  archive.putInt(p + "history", history_ ? 1 : 0);
  const double times[3] = {t_prev_, rail_start_prev_, structure_start_prev_};
  archive.putReals(p + "t_prev_window_starts", std::span<const double>(times, 3));
  archive.putReals(p + "rail_q_prev", std::span<const double>(rail_q_prev_.data(), static_cast<std::size_t>(rail_q_prev_.size())));
  archive.putReals(p + "structure_q_prev", std::span<const double>(q_prev_.data(), static_cast<std::size_t>(q_prev_.size())));
}

void RailsOnTrackStructure::loadState(const StateArchive& archive) {
  if (mode_ != track::RailSeatExchange::kSecant) return;
  const std::string p = "couplings/" + name() + "/";
  history_ = archive.integer(p + "history") != 0;
  const std::vector<double>& times = archive.reals(p + "t_prev_window_starts", 3);
  t_prev_ = times[0], rail_start_prev_ = times[1], structure_start_prev_ = times[2];
  const std::vector<double>& r = archive.reals(p + "rail_q_prev");
  const std::vector<double>& q = archive.reals(p + "structure_q_prev");
  rail_q_prev_ = Eigen::Map<const Vector>(r.data(), static_cast<Index>(r.size()));
  q_prev_ = Eigen::Map<const Vector>(q.data(), static_cast<Index>(q.size()));
}

void RailsOnTrackStructure::transfer(double t, VectorCRef rail_q, VectorCRef rail_v, VectorCRef q, VectorCRef v) {
  track::TrackStructureModel& s = structure_.model();
  track::RailModal& rm = rails_.model();
  const bool quake = rm.hasGroundMotion();
  for (int rail = 0; rail < 2; ++rail) {
    for (std::size_t j = 0; j < base_.size(); ++j) {
      const slab::SlabPointMotion m = s.seatMotion(rail, j, q, v);
      base_[j] = {m.vertical,          m.lateral,          m.roll,         m.vertical_velocity,
                  m.lateral_velocity, m.roll_velocity, m.longitudinal, m.longitudinal_velocity};
      if (quake) {  // the rails are relative to the ground
        const double x = rm.supportChainage(j);
        const ground_motion::GroundState gz = rm.groundState(track::RailDirection::kVertical, x, t);
        const ground_motion::GroundState gy = rm.groundState(track::RailDirection::kLateral, x, t);
        base_[j].vertical -= gz.displacement;
        base_[j].vertical_velocity -= gz.velocity;
        base_[j].lateral -= gy.displacement;
        base_[j].lateral_velocity -= gy.velocity;
      }
    }
    rm.setSupportBaseMotion(rail, base_);
    // With the seats' current motion: the rail's FastenerForce is the force on the base, i.e.
    // on the slab seat.
    rm.fastenerForces(rail, rail_q, rail_v, forces_);
    for (std::size_t j = 0; j < base_.size(); ++j)
      s.setFastenerLoad(rail, j, {forces_[j].vertical, forces_[j].lateral, forces_[j].moment, forces_[j].longitudinal});
  }
}

TrackWindow::TrackWindow(std::string name, int interval, track::Rail& rails, track::TrackStructure& structure,
                         std::function<double(double)> last_axle, double rear_boundary, int slabs_per_shift, double limit_end)
    : Coupling(std::move(name), interval), rails_(rails), structure_(structure), last_axle_(std::move(last_axle)),
      rear_(rear_boundary), limit_end_(limit_end), slabs_(slabs_per_shift) {}

void TrackWindow::exchange(double t) {
  // A copy: shiftWindow rebuilds the model (and its config) the loop condition reads.
  const track::TrackConfig c = structure_.model().config();
  const double shift = slabs_ * c.slabPitch();
  while (last_axle_(t) - structure_.windowStart() > rear_ + shift && structure_.windowStart() + shift + c.windowLength() <= limit_end_) {
    rails_.shiftWindow(t, slabs_ * c.slab.fasteners.count);
    structure_.shiftWindow(t, slabs_);
    ++shifts_;
  }
}

AxleLoadsOnRails::AxleLoadsOnRails(std::string name, int interval, const moving_loads::MovingLoadTrain& train, track::Rail& rails)
    : Coupling(std::move(name), interval), train_(train), rails_(rails), head_(rails.model().config().section.head_height),
      loads_(2 * train.axleCount()) {
  rails_.reserveLoads(loads_.size());
}

void AxleLoadsOnRails::exchange(double /*t*/) {
  for (std::size_t i = 0; i < train_.axleCount(); ++i)
    for (int r = 0; r < 2; ++r) {
      track::RailLoad& l = loads_[2 * i + static_cast<std::size_t>(r)];
      // Braking: the wheel pushes the rail forward at the running surface, h above the axis.
      const double fx = 0.5 * train_.brakingRatio() * train_.axleLoad(i);
      l = {r, train_.axlePosition(i), train_.time(), train_.speed(), -0.5 * train_.axleLoad(i), 0.0, 0.0, fx, head_ * fx};
    }
  rails_.setLoads(loads_);
}

SprungMassesOnRails::SprungMassesOnRails(std::string name, int interval, moving_loads::MovingSprungMasses& masses, track::Rail& rails)
    : Coupling(std::move(name), interval), masses_(masses), rails_(rails), loads_(2 * masses.axleCount()),
      inputs_(2 * masses.axleCount()), x_(masses.axleCount()), motion_(2 * masses.axleCount()) {
  rails_.reserveLoads(loads_.size());
}

void SprungMassesOnRails::exchange(double t) {
  const double speed = masses_.speed();
  for (std::size_t i = 0; i < masses_.axleCount(); ++i) x_[i] = masses_.axlePosition(i, t);
  // Outside the window the rail motion is zero: the wheels ride on a rigid approach. The masses
  // move vertically only.
  rails_.railMotionAt(x_, motion_, true);
  for (std::size_t i = 0; i < masses_.axleCount(); ++i) {
    const double x = x_[i];
    for (int r = 0; r < 2; ++r) {
      const std::size_t w = 2 * i + static_cast<std::size_t>(r);
      const track::RailPointMotion& m = motion_[w];
      // Absolute rail motion: the rails are relative to the ground under an earthquake.
      const ground_motion::GroundState g = rails_.model().groundState(track::RailDirection::kVertical, x, t);
      inputs_[w] = {m.vertical + g.displacement, m.vertical_velocity + g.velocity + speed * m.vertical_slope};
    }
  }
  masses_.setRailInput(t, inputs_);
  for (std::size_t i = 0; i < masses_.axleCount(); ++i)
    for (int r = 0; r < 2; ++r)
      loads_[2 * i + static_cast<std::size_t>(r)] = {r, masses_.axlePosition(i, t), t, speed, -masses_.contactForce(i, r), 0.0, 0.0};
  rails_.setLoads(loads_);
}

}  // namespace hstsim::coupling
