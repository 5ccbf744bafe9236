#pragma once
// Two rails (left, right) of a track window as Timoshenko beams by modal superposition, on
// discrete fasteners (the seed's rail equations 15–17: vertical bending, lateral bending and
// torsion of a rail on discrete supports).
//
// Modal form. Over the window [x0, x0 + L] each rail is a simply supported beam. Vertical
// (and, the same way, lateral) bending uses a two-field Timoshenko expansion
//     w(x, t) = Σ_k q_k(t) sin(a_k ξ),   ψ(x, t) = Σ_k p_k(t) cos(a_k ξ),   a_k = kπ/L, ξ = x − x0,
// with ψ the rotation of the cross-section. Both series satisfy the simply supported end
// conditions (w = 0, M = EIψ' = 0). The energies
//     T = ½∫(m ẇ² + ρI ψ̇²),   U = ½∫(EI ψ'² + κGA (w' − ψ)²)
// give per wave number k the 2×2 blocks (times L/2)
//     M_k = diag(m, ρI),   K_k = [[κGA a², −κGA a], [−κGA a, EI a² + κGA]],
// whose eigenvalues are exactly the two roots of the sheet's Timoshenko frequency equation
// (lower: bending mode, upper: shear mode). Both fields are kept as coordinates (q_k, p_k)
// rather than the 2×2 eigenvectors, so no mode selection among branches is needed; the
// shear branch (≥ ≈5 kHz for CHN60) comes along with every bending mode and is stiff, which
// the implicit integrator handles. Torsion: φ = Σ r_k sin(a_k ξ), T = ½∫ρI_p φ̇²,
// U = ½∫GK φ'² (Saint-Venant; warping neglected). Axial (longitudinal) motion of the rail
// axis: u = Σ_{k≥0} s_k cos(kπξ/L), T = ½∫m u̇², U = ½∫EA u'² — free ends (N = EA u' = 0):
// the window's rail passes no axial force to the rigid approach, so every longitudinal wheel
// force reaches the fasteners (statically Σ fastener forces = Σ wheel forces exactly: the
// k = 0 translation is in the basis), where fixed ends would hand e^{−βa} of a force a metres
// from the end to nothing. The support samples of the cosines are the DCT-II basis, so the
// fasteners again couple a wave number only to its aliases 2n_s ± k (rail_stepper.hpp). The
// mode count per direction is set by the cut-off frequency (RailModes).
//
// Fasteners are discrete spring–dampers at every support x_s between the rail and its base:
// vertical k_v on w(x_s), lateral k_l on the foot displacement v(x_s) + e·φ(x_s) (e =
// lateral_force_depth), roll k_r on φ(x_s), longitudinal k_x on u(x_s). In modal coordinates they give
// K_qq += k Φᵀ Φ with Φ_sk = sin(a_k ξ_s): dense in the modes of one direction. Storage: one
// SparseMatrix holding those dense blocks (n ≈ 100s per direction, so the blocks are small);
// directions, fields and rails that do not interact have no entries between them.
//
// DOF layout, per rail r (r = 0 left, 1 right), offset r·dofsPerRail():
//     [vertical q (nv) | vertical p (nv) | lateral q (nl) | lateral p (nl) | torsion r (nt) | axial s (na)].
//
// Axes and signs: x along the line, y lateral (towards the left rail), z up; roll about +x.
// Displacements w (vertical) and v (lateral) are of the rail axis; a wheel pressing down is a
// negative vertical force.
#include <complex>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <unsupported/Eigen/FFT>

#include "hstsim/core/linalg.hpp"
#include "hstsim/core/structural_integrator.hpp"
#include "subsystems/ground_motion/ground_motion.hpp"
#include "subsystems/track/rail_config.hpp"

namespace hstsim::track {

enum class RailDirection { kVertical = 0, kLateral = 1, kTorsion = 2, kAxial = 3 };
inline constexpr int kRailDirections = 4;

// A force moving along one rail: x(t) = x_ref + speed·(t − t_ref) (like bridge::DeckLoad).
// Forces act at the rail axis; `moment` is the moment about the rail axis (+x), so a lateral
// wheel force applied at the rail head contributes its lever arm there (the caller's part);
// `pitch_moment` is the moment about the lateral axis (+y), the caller's h_c·F_x of a
// longitudinal force at the running surface. Modal loads: vertical, lateral, moment and
// longitudinal on the sines of w, v, φ and u; the pitch moment on the cosines of the vertical
// rotation ψ with the sign −1 (ψ is the slope-like rotation, ψ ≈ ∂w/∂x = −θ_y): the virtual work
// F_x·δ(u − h_c ψ) of a force at the head.
struct RailLoad {
  int rail = 0;          // 0 left, 1 right
  double x_ref = 0;      // m
  double t_ref = 0;      // s
  double speed = 0;      // m/s
  double vertical = 0;   // N, +z
  double lateral = 0;    // N, +y
  double moment = 0;     // N·m about +x
  double longitudinal = 0;   // N, +x (at the rail axis)
  double pitch_moment = 0;   // N·m about +y

  double positionAt(double t) const { return x_ref + speed * (t - t_ref); }
};

// Rail motion at a chainage: displacement, velocity and slope d/dx of w, v and φ, and of the
// axis' longitudinal displacement u (its slope is the axial strain); the vertical bending
// rotation ψ (the Timoshenko field, ≈ ∂w/∂x) and its rate, so that a point at height h above the
// axis moves along the line by u − h·ψ (headLongitudinalVelocity: the running surface's).
struct RailPointMotion {
  double vertical = 0, lateral = 0, roll = 0;                            // m, m, rad
  double vertical_velocity = 0, lateral_velocity = 0, roll_velocity = 0;  // m/s, m/s, rad/s
  double vertical_slope = 0, lateral_slope = 0, roll_slope = 0;           // -, -, rad/m
  double longitudinal = 0, longitudinal_velocity = 0, longitudinal_slope = 0;  // m, m/s, -
  double vertical_rotation = 0, vertical_rotation_velocity = 0;              // rad, rad/s

  // ∂/∂t (u − h·ψ) at the fixed chainage: the material velocity of the rail at height h, the
  // work conjugate of a longitudinal force there (RailLoad: F_x on u, −h·F_x on ψ).
  double headLongitudinalVelocity(double h) const { return longitudinal_velocity - h * vertical_rotation_velocity; }
};

// Motion of a fastener's base (the slab, or the ground): zero = rigid ground.
struct SupportBaseMotion {
  double vertical = 0, lateral = 0, roll = 0;
  double vertical_velocity = 0, lateral_velocity = 0, roll_velocity = 0;
  double longitudinal = 0, longitudinal_velocity = 0;
};

// Force a fastener carries, on the base (= minus the force on the rail); `moment` about the
// rail axis (roll spring plus the lateral force times its depth).
struct FastenerForce {
  double vertical = 0, lateral = 0, moment = 0;  // N, N, N·m
  double longitudinal = 0;                       // N
};

class RailModal final : public SecondOrderSystem {
 public:
  // Throws InputError naming the key (track.rail.<key>) for bad input.
  explicit RailModal(const RailConfig& config);

  const SparseMatrix& mass() const override { return M_; }
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  // Moving rail loads evaluated at x(t) (loads outside the window are ignored) plus the
  // forces of the fastener bases' motion (held constant between calls of the setter).
  // Does not allocate.
  void appliedLoad(double t, VectorCRef q, VectorCRef v, Vector& f) const override;
  // The part of appliedLoad that does not depend on the rail state: base motion, ground
  // inertia and wheel loads (added to f). For RailModalStepper, which has the fasteners in its
  // own block matrices. Does not allocate.
  void inputLoad(double t, Vector& f) const;
  // Adds the rail-side fastener forces of the state (q, v), −Φᵀ(k·Φq + c·Φq̇) per direction
  // (with the lateral–torsion coupling), through the support sums. Does not allocate.
  void addFastenerSums(VectorCRef q, VectorCRef v, Vector& f) const;
  // The static stiffness with the fastener springs on a rigid base: K plus the fasteners'
  // k·ΦᵀΦ blocks (with fastener_coupling: matrix that is K itself). Gram entries with
  // |g_ij| ≤ drop·√(g_ii g_jj) are left out: on the track's layout (supports half a spacing
  // into whole cells) the fasteners couple only aliased wave numbers exactly, so a small drop
  // leaves the mode groups of rail_stepper.hpp — a matrix that factorises at once. For the
  // coupled static preload (coupling/track/track_statics.hpp), which corrects the dropped
  // round-off by iterative refinement against the full operator.
  SparseMatrix staticStiffness(double drop) const;
  // Support × mode matrix of a direction: Φ_sk = sin(a_k ξ_s), a_k = (k+1)π/L (the axial family:
  // cos(kπξ_s/L)).
  const Matrix& supportModes(RailDirection d) const { return phi_[static_cast<int>(d)]; }

  // Inputs. setLoads copies into storage reserved by reserveLoads (no allocation once reserved).
  void reserveLoads(std::size_t n) { loads_.reserve(n); }
  void setLoads(std::span<const RailLoad> loads);
  // Base motion of the fasteners; held until the next call (a coupling sets it at each
  // exchange). The modal forces are recomputed from all supports of that rail at every call
  // (O(supports × modes)), so the result does not depend on the order of the calls (bitwise
  // restarts): set a whole rail at once with the span overload.
  void setSupportBaseMotion(int rail, std::span<const SupportBaseMotion> all_supports);
  void setSupportBaseMotion(int rail, std::size_t support, const SupportBaseMotion& base);
  void setSupportBaseMotion(int rail, std::size_t support, double vertical, double lateral, double roll,
                            double vertical_velocity, double lateral_velocity, double roll_velocity) {
    setSupportBaseMotion(rail, support, {vertical, lateral, roll, vertical_velocity, lateral_velocity, roll_velocity});
  }
  void clearSupportBaseMotion();

  // Earthquake: the rails' coordinates become relative to the ground motion u_g(x, t) (the
  // window's simply supported ends then move with the ground, as a rail continuing onto the
  // ground does, instead of staying fixed in space). The equations get the inertia load
  // −m·a_g(x, t) (midpoint quadrature over the supports, O(supports·modes) per call); the base
  // motion set above must then be relative too (base − u_g), and a wheel's absolute rail
  // motion is railMotion + groundState. Lateral and/or vertical; nullptr = none.
  void setGroundMotion(const ground_motion::GroundMotion* lateral, const ground_motion::GroundMotion* vertical);
  bool hasGroundMotion() const { return ground_[0].has_value() || ground_[1].has_value(); }
  // Ground motion at chainage x in direction d (kLateral or kVertical; zero without one).
  ground_motion::GroundState groundState(RailDirection d, double x, double t) const;

  // Outputs.
  RailPointMotion railMotion(int rail, double x, VectorCRef q, VectorCRef v) const;
  // Both rails at x at once (out[0] left, out[1] right): one sweep of the mode shapes for the six
  // fields instead of six (the same sums in the same order as railMotion, so the same values).
  void railMotionBoth(double x, VectorCRef q, VectorCRef v, RailPointMotion out[2]) const;
  // Both rails at many chainages at once: out[2i + r] = railMotion(r, x[i], q, v), bitwise (each
  // point runs the same recurrence and sums in the same order), but the points advance side by
  // side through the modes, so the loop vectorises across them instead of waiting on one
  // recurrence. vertical_only fills the vertical fields only (moving sprung masses). Allocates
  // scratch only when called with more points than before.
  void railMotionAt(std::span<const double> x, VectorCRef q, VectorCRef v, std::span<RailPointMotion> out,
                    bool vertical_only = false) const;
  FastenerForce fastenerForce(int rail, std::size_t support, VectorCRef q, VectorCRef v) const;
  // All supports of a rail at once (out.size() == supportCount()), through the support sums:
  // what a coupling uses at every exchange. No allocation.
  void fastenerForces(int rail, VectorCRef q, VectorCRef v, std::span<FastenerForce> out) const;
  // Displacement of a rail at a support in one direction (w, v or φ), O(modes).
  double supportDisplacement(int rail, RailDirection d, std::size_t support, VectorCRef q) const;

  // Mode shapes at chainage x for one direction: out[k] = sin(a_k (x − x0)) (the w, v, φ or u
  // field; the ψ field of bending is cos). `out` must have modeCount(d) entries; zero
  // outside the window. For the sliding window's collocation projection.
  void modeValues(RailDirection d, double x, std::span<double> out) const;
  // Sliding window (track_bridge.md §5): moves the window by `supports` whole support spacings
  // (the support pattern relative to the window, hence every matrix, stays the same) and
  // returns in (q_new, v_new) the state of the shifted window whose fields — w, ψ, v, ψ_l, φ, u
  // and their rates — are the L2 projection of the current ones onto the new modes: midpoint
  // quadrature at 4 points per half-wave of the highest mode, exact for the discrete sine and
  // cosine bases (DST/DCT orthogonality); the track entering the window is taken at rest.
  // The base motion of the supports shifts with them (entering ones get zero).
  void shiftWindow(int supports, VectorCRef q, VectorCRef v, Vector& q_new, Vector& v_new);
  // The modal rates of the fields of q translating along the window at `speed` (a deflection
  // bowl travelling with its loads, the quasi-static moving-load state): every field f gets
  // ∂f/∂t = −speed·∂f/∂x, L2-projected onto the window's modes by the same midpoint quadrature.
  // A static state started with these rates meets its loads moving (the static preload of
  // moving wheels); zero speed gives zero.
  Vector convectedRate(VectorCRef q, double speed) const;
  // The support sums of direction d: out_s = Σ_k c_k Φ_sk, and out_k += Σ_s g_s Φ_sk. With
  // evenly spaced supports filling the window (L = n_s·d, as on slabs) both are one FFT of
  // length 2n_s (Φ_sk = Im e^{i(k+1)(θ0 + πs/n_s)}): O(n log n) instead of O(modes·supports).
  // `out` of supportSums has supportCount() entries; usesFft() tells which form is used.
  void supportSums(int d, const double* c, Vector& out) const;
  void addModalSums(int d, const Vector& g, double* out) const;
  bool usesFft() const { return use_fft_; }
  // Highest kept free-rail mode frequency of a direction (the effective cut-off), Hz.
  double highestModeHz(RailDirection d) const;

  // Geometry and layout.
  const RailConfig& config() const { return config_; }
  double windowStart() const { return x0_; }
  double windowEnd() const { return x0_ + L_; }
  std::size_t supportCount() const { return support_x_.size(); }
  double supportChainage(std::size_t s) const { return support_x_.at(s); }
  int modeCount(RailDirection d) const { return n_[static_cast<int>(d)]; }
  Index dofsPerRail() const { return per_rail_; }
  Index dofCount() const { return 2 * per_rail_; }
  // First DOF of the displacement coefficients (q_k, or r_k for torsion) of a direction on a
  // rail; `rotation` = the ψ coefficients p_k of a bending direction.
  Index dofOffset(int rail, RailDirection d, bool rotation = false) const;

  // Closed forms used for the modal cut-off (and by the tests): the bending (lower) root of
  // the simply supported Timoshenko frequency equation for wave number a = kπ/L, rad/s, and
  // the shear (upper) root.
  static double timoshenkoBendingOmega(double E, double G, double kappa, double rho, double A, double I, double a);
  static double timoshenkoShearOmega(double E, double G, double kappa, double rho, double A, double I, double a);

 private:
  void assemble();
  // Adds the fastener blocks k·ΦᵀΦ to K (and the dampers' to C if given); see staticStiffness.
  void addFastenerBlocks(TripletAssembler& K, TripletAssembler* C, double drop) const;
  void updateBaseForce(int rail);
  void addGroundAndWheelLoads(double t, Vector& f) const;
  void checkInput() const;
  // Wave number of mode index k is k + waveShift(d): the sines of w, v, φ from 1, the axial
  // cosines from 0.
  static int waveShift(int d) { return d == 3 ? 0 : 1; }

  RailConfig config_;
  double x0_ = 0, L_ = 0;
  int n_[kRailDirections] = {0, 0, 0, 0};
  Index per_rail_ = 0;
  std::vector<double> support_x_;
  Matrix phi_[kRailDirections];  // supports × modes: sin(a_k ξ_s), per direction
  SparseMatrix M_, C_, K_;
  std::vector<RailLoad> loads_;
  // Base motion per rail and support, and the modal forces it produces (updated by the setter).
  std::vector<SupportBaseMotion> base_[2];
  Vector base_force_[2];
  bool has_base_motion_[2] = {false, false};
  std::optional<ground_motion::GroundMotion> ground_[2];  // vertical, lateral
  mutable Vector ground_acc_;                             // scratch: m·d·a_g per support
  mutable Vector sup_u_[kRailDirections], sup_v_[kRailDirections], sup_f_[kRailDirections];         // scratch: per-support motion and force (sums)
  // FFT form of the support sums (uniform supports), see supportSums.
  bool use_fft_ = false;
  std::vector<std::complex<double>> twiddle_[kRailDirections];  // e^{i(k+1)θ0}
  mutable Eigen::FFT<double> fft_;
  mutable std::vector<std::complex<double>> fft_in_, fft_out_;
  mutable std::vector<double> fft_real_;
  // Scratch of the batched point evaluations (railMotionAt, the wheel loads): per point the
  // harmonic recurrence state and the sums, and a block of sines (points × modes).
  mutable std::vector<double> pts_;
  mutable std::vector<int> pts_index_;
};

}  // namespace hstsim::track
