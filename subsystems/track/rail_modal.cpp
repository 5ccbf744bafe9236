#include "subsystems/track/rail_modal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hstsim/core/error.hpp"

namespace hstsim::track {

namespace {

std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

[[noreturn]] void bad(const std::string& key, const std::string& message) {
  throw InputError("track.rail." + key + ": " + message);
}

// sin(kθ), cos(kθ) for k = 1, 2, ... by rotation (two multiplications per mode instead of a
// sin/cos call; the rounding error grows like k·ε, < 1e-13 for the mode counts used here).
// zero_based: starting at k = 0 (c = 1, s = 0), for the axial family's cosines cos(kθ).
struct Harmonics {
  double c1, s1, c, s;
  explicit Harmonics(double theta, bool zero_based = false)
      : c1(std::cos(theta)), s1(std::sin(theta)), c(zero_based ? 1.0 : c1), s(zero_based ? 0.0 : s1) {}
  void next() {
    const double cn = c * c1 - s * s1;
    s = s * c1 + c * s1;
    c = cn;
  }
};

// Calls f(offset, modes, cosine, zero_based) for every modal field of both rails: w, ψ, v, ψ_l
// (cosine bases cos((k+1)πξ/L) for the rotations ψ), φ, and u (cosines cos(kπξ/L) from k = 0:
// zero_based).
template <class F>
void forEachField(const RailModal& m, F&& f) {
  for (int r = 0; r < 2; ++r)
    for (int d = 0; d < kRailDirections; ++d) {
      const RailDirection dir = static_cast<RailDirection>(d);
      if (dir == RailDirection::kAxial) {
        f(m.dofOffset(r, dir), m.modeCount(dir), true, true);
        continue;
      }
      for (bool rot : {false, true}) {
        if (rot && dir == RailDirection::kTorsion) continue;
        f(m.dofOffset(r, dir, rot), m.modeCount(dir), rot, false);
      }
    }
}

}  // namespace

double RailModal::timoshenkoBendingOmega(double E, double G, double kappa, double rho, double A, double I, double a) {
  const double kGA = kappa * G * A;
  const double c4 = rho * rho * A * I;
  const double b = rho * A * E * I * a * a + rho * A * kGA + rho * I * kGA * a * a;
  const double c0 = kGA * E * I * a * a * a * a;
  // Lower root in the cancellation-free form 2c/(b + sqrt(b² − 4 c4 c)).
  return std::sqrt(2.0 * c0 / (b + std::sqrt(std::max(0.0, b * b - 4.0 * c4 * c0))));
}

double RailModal::timoshenkoShearOmega(double E, double G, double kappa, double rho, double A, double I, double a) {
  const double kGA = kappa * G * A;
  const double c4 = rho * rho * A * I;
  const double b = rho * A * E * I * a * a + rho * A * kGA + rho * I * kGA * a * a;
  const double c0 = kGA * E * I * a * a * a * a;
  return std::sqrt((b + std::sqrt(std::max(0.0, b * b - 4.0 * c4 * c0))) / (2.0 * c4));
}

RailModal::RailModal(const RailConfig& config) : config_(config) {
  checkInput();
  assemble();
}

void RailModal::checkInput() const {
  const RailConfig& c = config_;
  if (!(c.support_spacing > 0)) bad("support_spacing", "must be > 0, got " + num(c.support_spacing));
  if (!(c.window_length > 0)) bad("window_length", "must be > 0, got " + num(c.window_length));
  if (c.window_length < 2 * c.support_spacing)
    bad("window_length", "must be at least two support spacings (2 x " + num(c.support_spacing) + " m), got " +
                             num(c.window_length));
  if (c.supportOffset() >= c.window_length) bad("support_offset", "must be inside the window, got " + num(c.supportOffset()));
  const RailSection& s = c.section;
  const std::pair<const char*, double> positive[] = {
      {"section.youngs_modulus", s.youngs_modulus}, {"section.shear_modulus", s.shear_modulus},
      {"section.mass_per_length", s.mass_per_length}, {"section.area", s.area},
      {"section.vertical_inertia", s.vertical_inertia}, {"section.lateral_inertia", s.lateral_inertia},
      {"section.torsional_rigidity", s.torsional_rigidity}, {"section.polar_inertia_per_length", s.polar_inertia_per_length},
      {"section.shear_coefficient", s.shear_coefficient}, {"section.damping_frequency", s.damping_frequency}};
  for (const auto& [key, value] : positive)
    if (!(value > 0)) bad(key, "must be > 0, got " + num(value));
  const FastenerSet& f = c.fasteners;
  const std::pair<const char*, double> non_negative[] = {
      {"fasteners.vertical_stiffness", f.vertical_stiffness}, {"fasteners.vertical_damping", f.vertical_damping},
      {"fasteners.lateral_stiffness", f.lateral_stiffness}, {"fasteners.lateral_damping", f.lateral_damping},
      {"fasteners.roll_stiffness", f.roll_stiffness}, {"fasteners.roll_damping", f.roll_damping},
      {"fasteners.longitudinal_damping", f.longitudinal_damping}};
  for (const auto& [key, value] : non_negative)
    if (!(value >= 0)) bad(key, "must be >= 0, got " + num(value));
  // The axial window ends are free: without longitudinal fasteners the rail's translation has
  // no stiffness at all (the static preload could not be solved).
  if (!(f.longitudinal_stiffness > 0))
    bad("fasteners.longitudinal_stiffness", "must be > 0 (the rail's axial ends are free; the fasteners hold it), got " + num(f.longitudinal_stiffness));
  if (!(s.damping_ratio >= 0 && s.damping_ratio <= 1)) bad("section.damping_ratio", "must be in [0, 1], got " + num(s.damping_ratio));
  if (c.modes.max_modes < 1) bad("modes.max_modes", "must be >= 1, got " + std::to_string(c.modes.max_modes));
  for (double x : c.output_points)
    if (x < c.start || x > c.start + c.window_length)
      bad("output_points", "chainage " + num(x) + " is outside the window [" + num(c.start) + ", " +
                               num(c.start + c.window_length) + "]");
}

Index RailModal::dofOffset(int rail, RailDirection d, bool rotation) const {
  const Index nv = n_[0], nl = n_[1];
  Index o = rail * per_rail_;
  switch (d) {
    case RailDirection::kVertical: return o + (rotation ? nv : 0);
    case RailDirection::kLateral: return o + 2 * nv + (rotation ? nl : 0);
    case RailDirection::kTorsion: return o + 2 * nv + 2 * nl;
    case RailDirection::kAxial: return o + 2 * nv + 2 * nl + n_[2];
  }
  return o;
}

double railModeFrequency(const RailSection& s, double window_length, int direction, int k) {
  const double pi = std::numbers::pi;
  const double a = k * pi / window_length;
  if (direction == 2) return a * std::sqrt(s.torsional_rigidity / s.polar_inertia_per_length) / (2 * pi);
  if (direction == 3) return a * std::sqrt(s.youngs_modulus * s.area / s.mass_per_length) / (2 * pi);
  return RailModal::timoshenkoBendingOmega(s.youngs_modulus, s.shear_modulus, s.shear_coefficient, s.mass_per_length / s.area, s.area,
                                           direction == 0 ? s.vertical_inertia : s.lateral_inertia, a) /
         (2 * pi);
}

int railModesForCutOff(const RailSection& s, double window_length, int direction, double cut_off_hz, int limit) {
  // Bending and torsion: k = 1, 2, ...; axial: k = 0, 1, ..., the translation (k = 0) always kept.
  // The count stops at `limit`: the Timoshenko bending branch levels off below the shear
  // frequency, so above it every wave number qualifies.
  int n = 0;
  if (direction == 3) {
    n = 1;
    while (n < limit && railModeFrequency(s, window_length, direction, n) <= cut_off_hz) ++n;
    return n;
  }
  while (n < limit && railModeFrequency(s, window_length, direction, n + 1) <= cut_off_hz) ++n;
  return n;
}

std::string railModeLimitMessage(const RailSection& s, double window_length, int direction, double cut_off_hz, int max_modes) {
  const int shown = std::max(max_modes, 1);
  return "cut-off " + num(cut_off_hz) + " Hz needs more than modes.max_modes = " + std::to_string(max_modes) + " modes over the " +
         num(window_length) + " m rail window (" + std::to_string(shown) + " modes reach only " +
         num(railModeFrequency(s, window_length, direction, direction == 3 ? shown - 1 : shown)) +
         " Hz): raise modes.max_modes (at most 4000) or lower the cut-off";
}

void RailModal::assemble() {
  const RailConfig& c = config_;
  const RailSection& s = c.section;
  x0_ = c.start;
  L_ = c.window_length;
  const double rho = s.mass_per_length / s.area;
  const double kGA = s.shear_coefficient * s.shear_modulus * s.area;
  const double pi = std::numbers::pi;

  // Mode counts from the cut-offs. A cut-off that asks for more modes than max_modes is refused,
  // not truncated: a window cut short of its cut-off resolves less than the case says (at 400
  // modes a 247 m window's vertical modes end at 1.0 kHz instead of 2 kHz, and the fastener
  // forces and wheel unloading of the 8-car viaduct case moved by 2 % and 11 %).
  const double fmax[kRailDirections] = {c.modes.max_frequency_vertical, c.modes.max_frequency_lateral, c.modes.max_frequency_torsion,
                                        c.modes.max_frequency_axial};
  const char* fkey[kRailDirections] = {"modes.max_frequency_vertical", "modes.max_frequency_lateral", "modes.max_frequency_torsion",
                                       "modes.max_frequency_axial"};
  for (int d = 0; d < kRailDirections; ++d) {
    const int n = railModesForCutOff(s, L_, d, fmax[d], c.modes.max_modes + 1);
    if (n == 0) bad(fkey[d], "cut-off " + num(fmax[d]) + " Hz is below the first mode (" + num(railModeFrequency(s, L_, d, 1)) + " Hz)");
    if (n > c.modes.max_modes) bad(fkey[d], railModeLimitMessage(s, L_, d, fmax[d], c.modes.max_modes));
    n_[d] = n;
  }
  per_rail_ = 2 * n_[0] + 2 * n_[1] + n_[2] + n_[3];

  for (double x = c.supportOffset(); x < L_; x += c.support_spacing) support_x_.push_back(x0_ + x);
  // x accumulates rounding; recompute exactly from the index.
  for (std::size_t j = 0; j < support_x_.size(); ++j) support_x_[j] = x0_ + c.supportOffset() + static_cast<double>(j) * c.support_spacing;
  while (!support_x_.empty() && support_x_.back() >= x0_ + L_) support_x_.pop_back();
  const Index ns = static_cast<Index>(support_x_.size());
  for (int d = 0; d < kRailDirections; ++d) {
    phi_[d].resize(ns, n_[d]);
    for (Index j = 0; j < ns; ++j)
      for (int k = 0; k < n_[d]; ++k)
        phi_[d](j, k) = d == 3 ? std::cos(k * pi * (support_x_[j] - x0_) / L_) : std::sin((k + 1) * pi * (support_x_[j] - x0_) / L_);
  }
  for (int r = 0; r < 2; ++r) {
    base_[r].assign(support_x_.size(), SupportBaseMotion{});
    base_force_[r] = Vector::Zero(per_rail_);
  }
  for (int d = 0; d < kRailDirections; ++d) sup_u_[d] = sup_v_[d] = sup_f_[d] = Vector::Zero(ns);
  // Supports at ξ_s = a + s·d with L = n_s·d: the sums are DFTs of length 2n_s.
  use_fft_ = ns >= 2 && std::abs(L_ - static_cast<double>(ns) * c.support_spacing) <= 1e-9 * L_;
  if (use_fft_) {
    const double theta0 = pi * (support_x_[0] - x0_) / L_;
    for (int d = 0; d < kRailDirections; ++d) {
      twiddle_[d].resize(static_cast<std::size_t>(n_[d]));
      for (int k = 0; k < n_[d]; ++k) twiddle_[d][static_cast<std::size_t>(k)] = std::polar(1.0, (k + waveShift(d)) * theta0);
    }
    fft_.SetFlag(Eigen::FFT<double>::Unscaled);
    fft_in_.assign(static_cast<std::size_t>(2 * ns), {});
    fft_out_.assign(static_cast<std::size_t>(2 * ns), {});
    fft_real_.assign(static_cast<std::size_t>(2 * ns), 0.0);
    // Plan once (kissfft caches its twiddles per length): no allocation in the runs.
    fft_.inv(fft_out_.data(), fft_in_.data(), 2 * ns);
    fft_.fwd(fft_out_.data(), fft_real_.data(), 2 * ns);
  }

  const Index n = dofCount();
  TripletAssembler M(n), K(n), C(n);
  const double h = 0.5 * L_;
  // Rail material damping: C_rail = β K_rail with β = 2ζ/ω_ref (ζ(ω) = βω/2).
  const double beta_r = 2.0 * s.damping_ratio / (2.0 * pi * s.damping_frequency);
  for (int r = 0; r < 2; ++r) {
    for (int d = 0; d < 2; ++d) {
      const RailDirection dir = d == 0 ? RailDirection::kVertical : RailDirection::kLateral;
      const double I = d == 0 ? s.vertical_inertia : s.lateral_inertia;
      const Index oq = dofOffset(r, dir, false), op = dofOffset(r, dir, true);
      for (int k = 0; k < n_[d]; ++k) {
        const double a = (k + 1) * pi / L_;
        M.add(oq + k, oq + k, h * s.mass_per_length);
        M.add(op + k, op + k, h * rho * I);
        K.add(oq + k, oq + k, h * kGA * a * a);
        K.add(oq + k, op + k, -h * kGA * a);
        K.add(op + k, oq + k, -h * kGA * a);
        K.add(op + k, op + k, h * (s.youngs_modulus * I * a * a + kGA));
        if (beta_r > 0) {
          C.add(oq + k, oq + k, beta_r * h * kGA * a * a);
          C.add(oq + k, op + k, -beta_r * h * kGA * a);
          C.add(op + k, oq + k, -beta_r * h * kGA * a);
          C.add(op + k, op + k, beta_r * h * (s.youngs_modulus * I * a * a + kGA));
        }
      }
    }
    const Index ot = dofOffset(r, RailDirection::kTorsion);
    for (int k = 0; k < n_[2]; ++k) {
      const double a = (k + 1) * pi / L_;
      M.add(ot + k, ot + k, h * s.polar_inertia_per_length);
      K.add(ot + k, ot + k, h * s.torsional_rigidity * a * a);
      if (beta_r > 0) C.add(ot + k, ot + k, beta_r * h * s.torsional_rigidity * a * a);
    }
    // Axial, free ends (N = EA u' = 0): cos(kπξ/L) from k = 0, ∫cos² = L for k = 0, L/2 else.
    const Index oa = dofOffset(r, RailDirection::kAxial);
    const double EA = s.youngs_modulus * s.area;
    for (int k = 0; k < n_[3]; ++k) {
      const double a = k * pi / L_, hk = k == 0 ? L_ : h;
      M.add(oa + k, oa + k, hk * s.mass_per_length);
      K.add(oa + k, oa + k, hk * EA * a * a);
      if (beta_r > 0) C.add(oa + k, oa + k, beta_r * hk * EA * a * a);
    }
  }
  // Fasteners (as sums in the applied load instead, see FastenerCoupling).
  if (c.fastener_coupling == FastenerCoupling::kMatrix) addFastenerBlocks(K, &C, 0.0);
  M_ = M.build();
  K_ = K.build();
  C_ = C.build();
  if (C_.nonZeros() == 0) {
    // Keep a structural pattern (zero values) so the integrator always sees a well-formed matrix.
    std::vector<Triplet> t;
    for (Index i = 0; i < n; ++i) t.emplace_back(i, i, 0.0);
    C_.resize(n, n);
    C_.setFromTriplets(t.begin(), t.end());
    C_.makeCompressed();
  }
}

void RailModal::addFastenerBlocks(TripletAssembler& K, TripletAssembler* C, double drop) const {
  // k·ΦᵀΦ per direction (Gram matrices of the support samples), the lateral spring on the
  // foot v + eφ coupling lateral bending to torsion. With drop > 0 an entry g_ij of a Gram
  // matrix is left out when |g_ij| ≤ drop·√(g_ii g_jj) (the round-off of the DST
  // orthogonality on the track's layout, which leaves only the aliased wave numbers).
  const FastenerSet& fs = config_.fasteners;
  const Matrix gv = phi_[0].transpose() * phi_[0];
  const Matrix gl = phi_[1].transpose() * phi_[1];
  const Matrix gt = phi_[2].transpose() * phi_[2];
  const Matrix glt = phi_[1].transpose() * phi_[2];
  const Matrix ga = phi_[3].transpose() * phi_[3];
  const double e = fs.lateral_force_depth;
  auto addDense = [drop](TripletAssembler* a, Index r0, Index c0, const Matrix& g, const Matrix& gr, const Matrix& gc, double factor,
                         bool mirror) {
    if (a == nullptr || factor == 0.0) return;
    for (Index i = 0; i < g.rows(); ++i)
      for (Index j = 0; j < g.cols(); ++j) {
        if (drop > 0 && std::abs(g(i, j)) <= drop * std::sqrt(std::abs(gr(i, i) * gc(j, j)))) continue;
        a->add(r0 + i, c0 + j, factor * g(i, j));
        if (mirror) a->add(c0 + j, r0 + i, factor * g(i, j));
      }
  };
  for (int r = 0; r < 2; ++r) {
    const Index ov = dofOffset(r, RailDirection::kVertical), ol = dofOffset(r, RailDirection::kLateral);
    const Index ot = dofOffset(r, RailDirection::kTorsion);
    addDense(&K, ov, ov, gv, gv, gv, fs.vertical_stiffness, false);
    addDense(C, ov, ov, gv, gv, gv, fs.vertical_damping, false);
    addDense(&K, ol, ol, gl, gl, gl, fs.lateral_stiffness, false);
    addDense(C, ol, ol, gl, gl, gl, fs.lateral_damping, false);
    addDense(&K, ol, ot, glt, gl, gt, e * fs.lateral_stiffness, true);
    addDense(C, ol, ot, glt, gl, gt, e * fs.lateral_damping, true);
    addDense(&K, ot, ot, gt, gt, gt, fs.roll_stiffness + e * e * fs.lateral_stiffness, false);
    addDense(C, ot, ot, gt, gt, gt, fs.roll_damping + e * e * fs.lateral_damping, false);
    const Index oa = dofOffset(r, RailDirection::kAxial);
    addDense(&K, oa, oa, ga, ga, ga, fs.longitudinal_stiffness, false);
    addDense(C, oa, oa, ga, ga, ga, fs.longitudinal_damping, false);
  }
}

SparseMatrix RailModal::staticStiffness(double drop) const {
  if (config_.fastener_coupling == FastenerCoupling::kMatrix) return K_;
  TripletAssembler K(dofCount());
  for (int col = 0; col < K_.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(K_, col); it; ++it) K.add(it.row(), it.col(), it.value());
  addFastenerBlocks(K, nullptr, drop);
  return K.build();
}

void RailModal::setLoads(std::span<const RailLoad> loads) {
  if (loads.size() > loads_.capacity()) loads_.reserve(loads.size());
  loads_.assign(loads.begin(), loads.end());
}

void RailModal::setSupportBaseMotion(int rail, std::span<const SupportBaseMotion> all) {
  if (rail < 0 || rail > 1) throw std::out_of_range("RailModal::setSupportBaseMotion: rail must be 0 or 1");
  if (all.size() != base_[rail].size())
    throw std::invalid_argument("RailModal::setSupportBaseMotion: " + std::to_string(all.size()) + " supports given, " +
                                std::to_string(base_[rail].size()) + " in the window");
  std::copy(all.begin(), all.end(), base_[rail].begin());
  updateBaseForce(rail);
}

void RailModal::setSupportBaseMotion(int rail, std::size_t support, const SupportBaseMotion& b) {
  if (rail < 0 || rail > 1) throw std::out_of_range("RailModal::setSupportBaseMotion: rail must be 0 or 1");
  base_[rail].at(support) = b;
  updateBaseForce(rail);
}

void RailModal::clearSupportBaseMotion() {
  for (int r = 0; r < 2; ++r) {
    std::fill(base_[r].begin(), base_[r].end(), SupportBaseMotion{});
    base_force_[r].setZero();
    has_base_motion_[r] = false;
  }
}

void RailModal::updateBaseForce(int r) {
  const FastenerSet& fs = config_.fasteners;
  const Index ns = static_cast<Index>(support_x_.size());
  // The support-force scratch of the fastener sums (no allocation per exchange).
  Vector& gv = sup_f_[0];
  Vector& gl = sup_f_[1];
  Vector& gt = sup_f_[2];
  Vector& ga = sup_f_[3];
  bool any = false;
  for (Index j = 0; j < ns; ++j) {
    const SupportBaseMotion& b = base_[r][j];
    gv(j) = fs.vertical_stiffness * b.vertical + fs.vertical_damping * b.vertical_velocity;
    gl(j) = fs.lateral_stiffness * b.lateral + fs.lateral_damping * b.lateral_velocity;
    gt(j) = fs.roll_stiffness * b.roll + fs.roll_damping * b.roll_velocity;
    ga(j) = fs.longitudinal_stiffness * b.longitudinal + fs.longitudinal_damping * b.longitudinal_velocity;
    any = any || b.vertical != 0 || b.lateral != 0 || b.roll != 0 || b.vertical_velocity != 0 ||
          b.lateral_velocity != 0 || b.roll_velocity != 0 || b.longitudinal != 0 || b.longitudinal_velocity != 0;
  }
  // The lateral fastener acts on the foot v + eφ, so its force also loads torsion with e.
  gt += fs.lateral_force_depth * gl;
  Vector& f = base_force_[r];
  f.setZero();
  const Index o = r * per_rail_;
  addModalSums(0, gv, f.data() + dofOffset(r, RailDirection::kVertical) - o);
  addModalSums(1, gl, f.data() + dofOffset(r, RailDirection::kLateral) - o);
  addModalSums(2, gt, f.data() + dofOffset(r, RailDirection::kTorsion) - o);
  addModalSums(3, ga, f.data() + dofOffset(r, RailDirection::kAxial) - o);
  has_base_motion_[r] = any;
}

void RailModal::addFastenerSums(VectorCRef q, VectorCRef v, Vector& f) const {
  // Rail-side fastener forces at every support from the rail's own motion (the base part is in
  // base_force_): −k u − c u̇ on w; on the foot v + eφ laterally (its force also loads torsion
  // with e); −k_r φ − c_r φ̇ on torsion; −k_x u − c_x u̇ on the axial displacement.
  const FastenerSet& fs = config_.fasteners;
  const double e = fs.lateral_force_depth;
  for (int r = 0; r < 2; ++r) {
    for (int d = 0; d < kRailDirections; ++d) {
      const Index o = dofOffset(r, static_cast<RailDirection>(d));
      supportSums(d, q.data() + o, sup_u_[d]);
      supportSums(d, v.data() + o, sup_v_[d]);
    }
    sup_f_[0] = -fs.vertical_stiffness * sup_u_[0] - fs.vertical_damping * sup_v_[0];
    sup_f_[1] = -fs.lateral_stiffness * (sup_u_[1] + e * sup_u_[2]) - fs.lateral_damping * (sup_v_[1] + e * sup_v_[2]);
    sup_f_[2] = -fs.roll_stiffness * sup_u_[2] - fs.roll_damping * sup_v_[2] + e * sup_f_[1];
    sup_f_[3] = -fs.longitudinal_stiffness * sup_u_[3] - fs.longitudinal_damping * sup_v_[3];
    for (int d = 0; d < kRailDirections; ++d) addModalSums(d, sup_f_[d], f.data() + dofOffset(r, static_cast<RailDirection>(d)));
  }
}

void RailModal::setGroundMotion(const ground_motion::GroundMotion* lateral, const ground_motion::GroundMotion* vertical) {
  ground_[0].reset();
  ground_[1].reset();
  if (vertical) ground_[0] = *vertical;
  if (lateral) ground_[1] = *lateral;
  ground_acc_ = Vector::Zero(static_cast<Index>(support_x_.size()));
}

ground_motion::GroundState RailModal::groundState(RailDirection d, double x, double t) const {
  const int i = d == RailDirection::kVertical ? 0 : d == RailDirection::kLateral ? 1 : -1;
  if (i < 0 || !ground_[i]) return {};
  return ground_[i]->at(t, x);
}

void RailModal::appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const {
  for (int r = 0; r < 2; ++r)
    if (has_base_motion_[r]) f.segment(r * per_rail_, per_rail_) += base_force_[r];
  if (config_.fastener_coupling == FastenerCoupling::kSums) addFastenerSums(q, v, f);
  addGroundAndWheelLoads(t, f);
}

void RailModal::inputLoad(double t, Vector& f) const {
  for (int r = 0; r < 2; ++r)
    if (has_base_motion_[r]) f.segment(r * per_rail_, per_rail_) += base_force_[r];
  addGroundAndWheelLoads(t, f);
}

void RailModal::addGroundAndWheelLoads(double t, Vector& f) const {
  const double pi = std::numbers::pi;
  for (int d = 0; d < 2; ++d) {
    if (!ground_[d]) continue;
    // −∫ m a_g(x, t) sin(a_k ξ) dx by the midpoint rule over the supports (one per spacing).
    const double md = config_.section.mass_per_length * config_.support_spacing;
    for (std::size_t s = 0; s < support_x_.size(); ++s) ground_acc_(static_cast<Index>(s)) = -md * ground_[d]->at(t, support_x_[s]).acceleration;
    const RailDirection dir = d == 0 ? RailDirection::kVertical : RailDirection::kLateral;
    for (int r = 0; r < 2; ++r) addModalSums(d, ground_acc_, f.data() + dofOffset(r, dir));
  }
  // The wheel loads, out_k += F·sin(a_k ξ) per load and direction. Every out_k receives the loads
  // in their order, as a load-by-load loop would add them (so the sums are the same bits); the
  // sines are made for a block of modes of all loads at once, the loads side by side (the
  // recurrence of one load is a serial chain; many loads fill the pipeline). Channels: vertical,
  // lateral, moment on the sines of w, v, φ; longitudinal on the cosines of u (from k = 0); the
  // pitch moment on the cosines of the vertical ψ with −1 (ψ = −θ_y, rail_modal.hpp RailLoad).
  constexpr int kBlock = 64;
  auto amplitude = [](const RailLoad& l, int ch) {
    switch (ch) {
      case 0: return l.vertical;
      case 1: return l.lateral;
      case 2: return l.moment;
      case 3: return l.longitudinal;
      default: return -l.pitch_moment;
    }
  };
  for (int ch = 0; ch < 5; ++ch) {
    const int d = ch == 4 ? 0 : ch;
    const bool rotation = ch == 4, cosine = ch >= 3, zero_based = ch == 3;
    pts_index_.clear();
    for (std::size_t i = 0; i < loads_.size(); ++i) {
      const RailLoad& l = loads_[i];
      const double x = l.positionAt(t);
      const double amp = amplitude(l, ch);
      if (!(x > x0_ && x < x0_ + L_) || l.rail < 0 || l.rail > 1 || amp == 0.0) continue;
      pts_index_.push_back(static_cast<int>(i));
    }
    const std::size_t P = pts_index_.size();
    if (P == 0) continue;
    if (pts_.size() < (4 + kBlock) * P) pts_.resize((4 + kBlock) * P);
    double* c1 = pts_.data();
    double* s1 = c1 + P;
    double* c = s1 + P;
    double* s = c + P;
    double* S = s + P;  // kBlock × P
    for (std::size_t p = 0; p < P; ++p) {
      const RailLoad& l = loads_[static_cast<std::size_t>(pts_index_[p])];
      const double theta = pi * (l.positionAt(t) - x0_) / L_;
      c1[p] = std::cos(theta);
      s1[p] = std::sin(theta);
      c[p] = zero_based ? 1.0 : c1[p];
      s[p] = zero_based ? 0.0 : s1[p];
    }
    for (int k0 = 0; k0 < n_[d]; k0 += kBlock) {
      const int kb = std::min(kBlock, n_[d] - k0);
      for (int kk = 0; kk < kb; ++kk) {
        double* Sk = S + static_cast<std::size_t>(kk) * P;
        for (std::size_t p = 0; p < P; ++p) {
          Sk[p] = cosine ? c[p] : s[p];
          const double cn = c[p] * c1[p] - s[p] * s1[p];
          s[p] = s[p] * c1[p] + c[p] * s1[p];
          c[p] = cn;
        }
      }
      for (std::size_t p = 0; p < P; ++p) {
        const RailLoad& l = loads_[static_cast<std::size_t>(pts_index_[p])];
        const double amp = amplitude(l, ch);
        double* out = f.data() + dofOffset(l.rail, static_cast<RailDirection>(d), rotation) + k0;
        for (int kk = 0; kk < kb; ++kk) out[kk] += amp * S[static_cast<std::size_t>(kk) * P + p];
      }
    }
  }
}

RailPointMotion RailModal::railMotion(int rail, double x, VectorCRef q, VectorCRef v) const {
  RailPointMotion m;
  if (!(x > x0_ && x < x0_ + L_) || rail < 0 || rail > 1) return m;
  const double pi = std::numbers::pi;
  const double theta = pi * (x - x0_) / L_;
  double disp[kRailDirections], vel[kRailDirections], slope[kRailDirections];
  {  // ψ = Σ p_k cos((k+1)θ), the vertical rotation (same harmonics as w)
    const Index o = dofOffset(rail, RailDirection::kVertical, true);
    Harmonics hk(theta);
    for (int k = 0; k < n_[0]; ++k, hk.next()) {
      m.vertical_rotation += q(o + k) * hk.c;
      m.vertical_rotation_velocity += v(o + k) * hk.c;
    }
  }
  for (int d = 0; d < kRailDirections; ++d) {
    const Index o = dofOffset(rail, static_cast<RailDirection>(d));
    double u = 0, du = 0, sl = 0;
    if (d == 3) {  // cos(kθ) from k = 0; slope −(π/L) Σ k q_k sin(kθ)
      Harmonics hk(theta, true);
      for (int k = 0; k < n_[d]; ++k, hk.next()) {
        u += q(o + k) * hk.c;
        du += v(o + k) * hk.c;
        sl -= q(o + k) * k * hk.s;
      }
    } else {
      Harmonics hk(theta);
      for (int k = 0; k < n_[d]; ++k, hk.next()) {
        u += q(o + k) * hk.s;
        du += v(o + k) * hk.s;
        sl += q(o + k) * (k + 1) * hk.c;
      }
    }
    disp[d] = u;
    vel[d] = du;
    slope[d] = sl * pi / L_;
  }
  m.vertical = disp[0];
  m.lateral = disp[1];
  m.roll = disp[2];
  m.vertical_velocity = vel[0];
  m.lateral_velocity = vel[1];
  m.roll_velocity = vel[2];
  m.vertical_slope = slope[0];
  m.lateral_slope = slope[1];
  m.roll_slope = slope[2];
  m.longitudinal = disp[3];
  m.longitudinal_velocity = vel[3];
  m.longitudinal_slope = slope[3];
  return m;
}

void RailModal::railMotionBoth(double x, VectorCRef q, VectorCRef v, RailPointMotion out[2]) const {
  out[0] = out[1] = RailPointMotion{};
  if (!(x > x0_ && x < x0_ + L_)) return;
  const double pi = std::numbers::pi;
  const int nmax = std::max({n_[0], n_[1], n_[2]});
  double u[2][kRailDirections] = {}, du[2][kRailDirections] = {}, sl[2][kRailDirections] = {};
  const double* qp[2][kRailDirections];
  const double* vp[2][kRailDirections];
  for (int r = 0; r < 2; ++r)
    for (int d = 0; d < kRailDirections; ++d) {
      const Index o = dofOffset(r, static_cast<RailDirection>(d));
      qp[r][d] = q.data() + o;
      vp[r][d] = v.data() + o;
    }
  Harmonics hk(pi * (x - x0_) / L_);
  for (int k = 0; k < nmax; ++k, hk.next()) {
    for (int d = 0; d < 3; ++d) {
      if (k >= n_[d]) continue;
      for (int r = 0; r < 2; ++r) {
        u[r][d] += qp[r][d][k] * hk.s;
        du[r][d] += vp[r][d][k] * hk.s;
        sl[r][d] += qp[r][d][k] * (k + 1) * hk.c;
      }
    }
  }
  // ψ, as railMotion sums it.
  for (int r = 0; r < 2; ++r) {
    const double* pq = q.data() + dofOffset(r, RailDirection::kVertical, true);
    const double* pv = v.data() + dofOffset(r, RailDirection::kVertical, true);
    Harmonics hp(pi * (x - x0_) / L_);
    for (int k = 0; k < n_[0]; ++k, hp.next()) {
      out[r].vertical_rotation += pq[k] * hp.c;
      out[r].vertical_rotation_velocity += pv[k] * hp.c;
    }
  }
  // The axial cosines from k = 0, as railMotion sums them.
  Harmonics ha(pi * (x - x0_) / L_, true);
  for (int k = 0; k < n_[3]; ++k, ha.next())
    for (int r = 0; r < 2; ++r) {
      u[r][3] += qp[r][3][k] * ha.c;
      du[r][3] += vp[r][3][k] * ha.c;
      sl[r][3] -= qp[r][3][k] * k * ha.s;
    }
  for (int r = 0; r < 2; ++r) {
    RailPointMotion& m = out[r];
    m.vertical = u[r][0], m.lateral = u[r][1], m.roll = u[r][2];
    m.vertical_velocity = du[r][0], m.lateral_velocity = du[r][1], m.roll_velocity = du[r][2];
    m.vertical_slope = sl[r][0] * pi / L_, m.lateral_slope = sl[r][1] * pi / L_, m.roll_slope = sl[r][2] * pi / L_;
    m.longitudinal = u[r][3], m.longitudinal_velocity = du[r][3], m.longitudinal_slope = sl[r][3] * pi / L_;
  }
}

void RailModal::railMotionAt(std::span<const double> xs, VectorCRef q, VectorCRef v, std::span<RailPointMotion> out,
                             bool vertical_only) const {
  if (out.size() != 2 * xs.size())
    throw std::invalid_argument("RailModal::railMotionAt: " + std::to_string(out.size()) + " outputs for " + std::to_string(xs.size()) +
                                " points (two rails each)");
  std::fill(out.begin(), out.end(), RailPointMotion{});
  const double pi = std::numbers::pi;
  pts_index_.clear();
  for (std::size_t i = 0; i < xs.size(); ++i)
    if (xs[i] > x0_ && xs[i] < x0_ + L_) pts_index_.push_back(static_cast<int>(i));
  const std::size_t P = pts_index_.size();
  if (P == 0) return;
  if (pts_.size() < 14 * P) pts_.resize(14 * P);
  double* c1 = pts_.data();
  double* s1 = c1 + P;
  double* c = s1 + P;
  double* s = c + P;
  double* acc = s + P;  // u, du, slope of the left rail, then of the right one
  double* rot = acc + 6 * P;  // ψ, ψ̇ of the left rail, then of the right one (vertical, !vertical_only)
  const int directions = vertical_only ? 1 : kRailDirections;
  for (int d = 0; d < directions; ++d) {
    const bool axial = d == 3;  // cos(kθ) from k = 0, slope −Σ k q_k sin(kθ)
    for (std::size_t p = 0; p < P; ++p) {
      const double theta = pi * (xs[static_cast<std::size_t>(pts_index_[p])] - x0_) / L_;
      c1[p] = std::cos(theta);
      s1[p] = std::sin(theta);
      c[p] = axial ? 1.0 : c1[p];
      s[p] = axial ? 0.0 : s1[p];
    }
    std::fill(acc, acc + 6 * P, 0.0);
    double* u0 = acc;
    double* du0 = u0 + P;
    double* sl0 = du0 + P;
    double* u1 = sl0 + P;
    double* du1 = u1 + P;
    double* sl1 = du1 + P;
    const double* q0 = q.data() + dofOffset(0, static_cast<RailDirection>(d));
    const double* v0 = v.data() + dofOffset(0, static_cast<RailDirection>(d));
    const double* q1 = q.data() + dofOffset(1, static_cast<RailDirection>(d));
    const double* v1 = v.data() + dofOffset(1, static_cast<RailDirection>(d));
    for (int k = 0; axial && k < n_[d]; ++k) {
      const double a0 = q0[k], b0 = v0[k], a0k = q0[k] * k;
      const double a1 = q1[k], b1 = v1[k], a1k = q1[k] * k;
      for (std::size_t p = 0; p < P; ++p) {
        u0[p] += a0 * c[p];
        du0[p] += b0 * c[p];
        sl0[p] -= a0k * s[p];
        u1[p] += a1 * c[p];
        du1[p] += b1 * c[p];
        sl1[p] -= a1k * s[p];
        const double cn = c[p] * c1[p] - s[p] * s1[p];
        s[p] = s[p] * c1[p] + c[p] * s1[p];
        c[p] = cn;
      }
    }
    const bool psi = d == 0 && !vertical_only;
    if (psi) std::fill(rot, rot + 4 * P, 0.0);
    const double* pq0 = q.data() + dofOffset(0, RailDirection::kVertical, true);
    const double* pv0 = v.data() + dofOffset(0, RailDirection::kVertical, true);
    const double* pq1 = q.data() + dofOffset(1, RailDirection::kVertical, true);
    const double* pv1 = v.data() + dofOffset(1, RailDirection::kVertical, true);
    for (int k = 0; !axial && k < n_[d]; ++k) {
      // The same products as railMotion's q(o + k) * (k + 1) * c, left to right.
      const double a0 = q0[k], b0 = v0[k], a0k = q0[k] * (k + 1);
      const double a1 = q1[k], b1 = v1[k], a1k = q1[k] * (k + 1);
      if (psi)
        for (std::size_t p = 0; p < P; ++p) {
          rot[p] += pq0[k] * c[p];
          rot[P + p] += pv0[k] * c[p];
          rot[2 * P + p] += pq1[k] * c[p];
          rot[3 * P + p] += pv1[k] * c[p];
        }
      for (std::size_t p = 0; p < P; ++p) {
        u0[p] += a0 * s[p];
        du0[p] += b0 * s[p];
        sl0[p] += a0k * c[p];
        u1[p] += a1 * s[p];
        du1[p] += b1 * s[p];
        sl1[p] += a1k * c[p];
        const double cn = c[p] * c1[p] - s[p] * s1[p];
        s[p] = s[p] * c1[p] + c[p] * s1[p];
        c[p] = cn;
      }
    }
    for (std::size_t p = 0; p < P; ++p) {
      const std::size_t i = static_cast<std::size_t>(pts_index_[p]);
      const double u[2] = {u0[p], u1[p]}, du[2] = {du0[p], du1[p]}, sl[2] = {sl0[p] * pi / L_, sl1[p] * pi / L_};
      for (int r = 0; r < 2; ++r) {
        RailPointMotion& m = out[2 * i + static_cast<std::size_t>(r)];
        if (d == 0) {
          m.vertical = u[r], m.vertical_velocity = du[r], m.vertical_slope = sl[r];
          if (psi) m.vertical_rotation = rot[2 * r * P + p], m.vertical_rotation_velocity = rot[(2 * r + 1) * P + p];
        }
        else if (d == 1) m.lateral = u[r], m.lateral_velocity = du[r], m.lateral_slope = sl[r];
        else if (d == 2) m.roll = u[r], m.roll_velocity = du[r], m.roll_slope = sl[r];
        else m.longitudinal = u[r], m.longitudinal_velocity = du[r], m.longitudinal_slope = sl[r];
      }
    }
  }
}

void RailModal::modeValues(RailDirection d, double x, std::span<double> out) const {
  const int n = n_[static_cast<int>(d)];
  if (static_cast<int>(out.size()) != n)
    throw std::invalid_argument("RailModal::modeValues: " + std::to_string(out.size()) + " entries for " + std::to_string(n) + " modes");
  std::fill(out.begin(), out.end(), 0.0);
  if (!(x > x0_ && x < x0_ + L_)) return;
  const bool axial = d == RailDirection::kAxial;
  Harmonics hk(std::numbers::pi * (x - x0_) / L_, axial);
  for (int k = 0; k < n; ++k, hk.next()) out[k] = axial ? hk.c : hk.s;
}

double RailModal::highestModeHz(RailDirection d) const {
  const RailSection& s = config_.section;
  const int n = n_[static_cast<int>(d)];
  const double a = n * std::numbers::pi / L_;
  if (d == RailDirection::kTorsion) return a * std::sqrt(s.torsional_rigidity / s.polar_inertia_per_length) / (2 * std::numbers::pi);
  if (d == RailDirection::kAxial)  // modes k = 0 … n − 1
    return (n - 1) * std::numbers::pi / L_ * std::sqrt(s.youngs_modulus * s.area / s.mass_per_length) / (2 * std::numbers::pi);
  return timoshenkoBendingOmega(s.youngs_modulus, s.shear_modulus, s.shear_coefficient, s.mass_per_length / s.area, s.area,
                                d == RailDirection::kVertical ? s.vertical_inertia : s.lateral_inertia, a) /
         (2 * std::numbers::pi);
}

FastenerForce RailModal::fastenerForce(int rail, std::size_t support, VectorCRef q, VectorCRef v) const {
  const FastenerSet& fs = config_.fasteners;
  const Index j = static_cast<Index>(support);
  double u[kRailDirections], du[kRailDirections];
  for (int d = 0; d < kRailDirections; ++d) {
    const Index o = dofOffset(rail, static_cast<RailDirection>(d));
    u[d] = phi_[d].row(j).dot(q.segment(o, n_[d]));
    du[d] = phi_[d].row(j).dot(v.segment(o, n_[d]));
  }
  const SupportBaseMotion& b = base_[rail].at(support);
  const double e = fs.lateral_force_depth;
  FastenerForce f;
  f.vertical = fs.vertical_stiffness * (u[0] - b.vertical) + fs.vertical_damping * (du[0] - b.vertical_velocity);
  f.lateral = fs.lateral_stiffness * (u[1] + e * u[2] - b.lateral) + fs.lateral_damping * (du[1] + e * du[2] - b.lateral_velocity);
  f.moment = fs.roll_stiffness * (u[2] - b.roll) + fs.roll_damping * (du[2] - b.roll_velocity) + e * f.lateral;
  f.longitudinal = fs.longitudinal_stiffness * (u[3] - b.longitudinal) + fs.longitudinal_damping * (du[3] - b.longitudinal_velocity);
  return f;
}

}  // namespace hstsim::track

namespace hstsim::track {

double RailModal::supportDisplacement(int rail, RailDirection d, std::size_t support, VectorCRef q) const {
  const int i = static_cast<int>(d);
  return phi_[i].row(static_cast<Index>(support)).dot(q.segment(dofOffset(rail, d), n_[i]));
}

}  // namespace hstsim::track

namespace hstsim::track {

Vector RailModal::convectedRate(VectorCRef q, double speed) const {
  const double pi = std::numbers::pi;
  const int nmax = std::max({n_[0], n_[1], n_[2], n_[3]});
  const int nq = 4 * nmax + 8;
  Vector v = Vector::Zero(dofCount());
  if (speed == 0.0) return v;
  // f = Σ c_k sin(kπξ) (or cos): ∂f/∂x = (π/L) Σ c_k k cos(kπξ) (or −sin), k = 1 … n (the axial
  // cosines: k = 0 … n − 1, the k = 0 coefficient projected with weight 1/L instead of 2/L).
  auto convect = [&](const double* c, int n, bool cosine, bool zero_based, double* out) {
    const int shift = zero_based ? 0 : 1;
    for (int j = 0; j < nq; ++j) {
      const double xi = (j + 0.5) / nq;
      Harmonics h(pi * xi, zero_based);
      double df = 0;
      for (int k = 0; k < n; ++k, h.next()) df += c[k] * (k + shift) * (cosine ? -h.s : h.c);
      const double rate = -speed * (pi / L_) * df;
      Harmonics b(pi * xi, zero_based);
      const double w = 2.0 / nq;
      for (int k = 0; k < n; ++k, b.next()) out[k] += (zero_based && k == 0 ? 0.5 * w : w) * rate * (cosine ? b.c : b.s);
    }
  };
  forEachField(*this, [&](Index o, int n, bool rot, bool zero_based) { convect(q.data() + o, n, rot, zero_based, v.data() + o); });
  return v;
}

void RailModal::shiftWindow(int supports, VectorCRef q, VectorCRef v, Vector& q_new, Vector& v_new) {
  const double pi = std::numbers::pi;
  const double shift = supports * config_.support_spacing;
  const double x0_old = x0_, x0_new = x0_ + shift;
  int nmax = std::max({n_[0], n_[1], n_[2], n_[3]});
  const int nq = 4 * nmax + 8;
  const double dx = L_ / nq;
  q_new = Vector::Zero(dofCount());
  v_new = Vector::Zero(dofCount());
  // One field: coefficients c (size n) of basis sin (or cos) on the old window → projection on
  // the new one. sin/cos of k·θ by the same recurrence as everywhere else.
  // The axial cosines start at k = 0, whose coefficient is the mean (weight 1/L, not 2/L).
  auto project = [&](const double* c_q, const double* c_v, int n, bool cosine, bool zero_based, double* out_q, double* out_v) {
    for (int j = 0; j < nq; ++j) {
      const double x = x0_new + (j + 0.5) * dx;
      double fq = 0, fv = 0;
      if (x > x0_old && x < x0_old + L_) {
        Harmonics h(pi * (x - x0_old) / L_, zero_based);
        for (int k = 0; k < n; ++k, h.next()) {
          const double b = cosine ? h.c : h.s;
          fq += c_q[k] * b;
          fv += c_v[k] * b;
        }
      }
      if (fq == 0.0 && fv == 0.0) continue;
      Harmonics h(pi * (j + 0.5) / nq, zero_based);
      for (int k = 0; k < n; ++k, h.next()) {
        const double w = zero_based && k == 0 ? 1.0 / nq : 2.0 / nq;  // (2/L)·dx, (1/L)·dx for the mean
        const double b = cosine ? h.c : h.s;
        out_q[k] += w * fq * b;
        out_v[k] += w * fv * b;
      }
    }
  };
  forEachField(*this, [&](Index o, int n, bool rot, bool zero_based) {
    project(q.data() + o, v.data() + o, n, rot, zero_based, q_new.data() + o, v_new.data() + o);
  });
  x0_ = x0_new;
  config_.start = x0_new;
  for (std::size_t j = 0; j < support_x_.size(); ++j)
    support_x_[j] = x0_ + config_.supportOffset() + static_cast<double>(j) * config_.support_spacing;
  for (int r = 0; r < 2; ++r) {
    std::vector<SupportBaseMotion> shifted(base_[r].size());
    for (std::size_t s = 0; s < shifted.size(); ++s) {
      const long from = static_cast<long>(s) + supports;
      if (from >= 0 && from < static_cast<long>(shifted.size())) shifted[s] = base_[r][static_cast<std::size_t>(from)];
    }
    base_[r] = std::move(shifted);
    updateBaseForce(r);
  }
}

}  // namespace hstsim::track

namespace hstsim::track {

void RailModal::supportSums(int d, const double* c, Vector& out) const {
  const Index ns = static_cast<Index>(support_x_.size());
  if (!use_fft_) {
    out.noalias() = phi_[d] * Eigen::Map<const Vector>(c, n_[d]);
    return;
  }
  // out_s = Im Σ_m C_m e^{iπms/n_s}, C_m = Σ_{k+1 ≡ m mod 2n_s} c_k e^{i(k+1)θ0} (the axial
  // cosines: Re, wave number k).
  const std::size_t M = static_cast<std::size_t>(2 * ns);
  const int w = waveShift(d);
  std::fill(fft_in_.begin(), fft_in_.end(), std::complex<double>{});
  for (int k = 0; k < n_[d]; ++k) fft_in_[static_cast<std::size_t>(k + w) % M] += c[k] * twiddle_[d][static_cast<std::size_t>(k)];
  fft_.inv(fft_out_.data(), fft_in_.data(), static_cast<Index>(M));
  if (w == 0)
    for (Index s = 0; s < ns; ++s) out(s) = fft_out_[static_cast<std::size_t>(s)].real();
  else
    for (Index s = 0; s < ns; ++s) out(s) = fft_out_[static_cast<std::size_t>(s)].imag();
}

void RailModal::addModalSums(int d, const Vector& g, double* out) const {
  const Index ns = static_cast<Index>(support_x_.size());
  if (!use_fft_) {
    Eigen::Map<Vector>(out, n_[d]).noalias() += phi_[d].transpose() * g;
    return;
  }
  // out_k += Im e^{i(k+1)θ0} Σ_s g_s e^{iπ(k+1)s/n_s} = Im e^{i(k+1)θ0} conj(G_{(k+1) mod 2n_s}).
  const std::size_t M = static_cast<std::size_t>(2 * ns);
  std::fill(fft_real_.begin(), fft_real_.end(), 0.0);
  for (Index s = 0; s < ns; ++s) fft_real_[static_cast<std::size_t>(s)] = g(s);
  fft_.fwd(fft_out_.data(), fft_real_.data(), static_cast<Index>(M));
  const int w = waveShift(d);
  for (int k = 0; k < n_[d]; ++k) {
    const std::complex<double> z = twiddle_[d][static_cast<std::size_t>(k)] * std::conj(fft_out_[static_cast<std::size_t>(k + w) % M]);
    out[k] += w == 0 ? z.real() : z.imag();
  }
}

}  // namespace hstsim::track

namespace hstsim::track {

void RailModal::fastenerForces(int rail, VectorCRef q, VectorCRef v, std::span<FastenerForce> out) const {
  if (out.size() != support_x_.size()) throw std::invalid_argument("RailModal::fastenerForces: one entry per support");
  for (int d = 0; d < kRailDirections; ++d) {
    const Index o = dofOffset(rail, static_cast<RailDirection>(d));
    supportSums(d, q.data() + o, sup_u_[d]);
    supportSums(d, v.data() + o, sup_v_[d]);
  }
  const FastenerSet& fs = config_.fasteners;
  const double e = fs.lateral_force_depth;
  for (std::size_t s = 0; s < out.size(); ++s) {
    const Index j = static_cast<Index>(s);
    const SupportBaseMotion& b = base_[rail][s];
    FastenerForce& f = out[s];
    f.vertical = fs.vertical_stiffness * (sup_u_[0](j) - b.vertical) + fs.vertical_damping * (sup_v_[0](j) - b.vertical_velocity);
    f.lateral = fs.lateral_stiffness * (sup_u_[1](j) + e * sup_u_[2](j) - b.lateral) +
                fs.lateral_damping * (sup_v_[1](j) + e * sup_v_[2](j) - b.lateral_velocity);
    f.moment = fs.roll_stiffness * (sup_u_[2](j) - b.roll) + fs.roll_damping * (sup_v_[2](j) - b.roll_velocity) + e * f.lateral;
    f.longitudinal = fs.longitudinal_stiffness * (sup_u_[3](j) - b.longitudinal) +
                     fs.longitudinal_damping * (sup_v_[3](j) - b.longitudinal_velocity);
  }
}

}  // namespace hstsim::track
