#include "subsystems/catenary/catenary_fe.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/SparseCholesky>

#include "hstsim/core/error.hpp"
#include "hstsim/core/modal.hpp"

namespace hstsim::catenary {

namespace {

using Mat4 = Eigen::Matrix4d;

// Hermite cubic element matrices of one bending plane, DOFs (w1, w1', w2, w2').
Mat4 bendingStiffness(double EI, double h) {
  Mat4 k;
  const double h2 = h * h;
  k << 12, 6 * h, -12, 6 * h, 6 * h, 4 * h2, -6 * h, 2 * h2, -12, -6 * h, 12, -6 * h, 6 * h, 2 * h2, -6 * h, 4 * h2;
  return k * (EI / (h2 * h));
}
Mat4 geometricStiffness(double T, double h) {  // T ∫ N'ᵀ N' dx
  Mat4 k;
  const double h2 = h * h;
  k << 36, 3 * h, -36, 3 * h, 3 * h, 4 * h2, -3 * h, -h2, -36, -3 * h, 36, -3 * h, 3 * h, -h2, -3 * h, 4 * h2;
  return k * (T / (30 * h));
}
Mat4 bendingMass(double rho, double h) {
  Mat4 m;
  const double h2 = h * h;
  m << 156, 22 * h, 54, -13 * h, 22 * h, 4 * h2, 13 * h, -3 * h2, 54, 13 * h, 156, -22 * h, -13 * h, -3 * h2, -22 * h, 4 * h2;
  return m * (rho * h / 420);
}
// Hermite shape functions at xi (element length h) and their x-derivatives.
void hermite(double xi, double h, double n[4]) {
  const double x2 = xi * xi, x3 = x2 * xi;
  n[0] = 1 - 3 * x2 + 2 * x3;
  n[1] = h * (xi - 2 * x2 + x3);
  n[2] = 3 * x2 - 2 * x3;
  n[3] = h * (x3 - x2);
}

void addSpring(TripletAssembler& a, Index i, double k) { a.add(i, i, k); }

}  // namespace

CatenaryFe::CatenaryFe(const CatenaryConfig& config, const wind::WindField* wind) : config_(config), wind_(wind) {
  validate(config_);
  spans_ = config_.effectiveSpans();
  buildMesh();
  assemble();
  shapeFinding();
}

void CatenaryFe::buildMesh() {
  const CatenaryConfig& c = config_;
  const double ext = c.anchoring.extension;
  span_start_.clear();
  double x = c.start;
  span_start_.push_back(x);
  for (const SpanConfig& s : spans_) span_start_.push_back(x += s.length);
  const std::size_t nsup = span_start_.size();

  // Key points: anchors, supports, droppers, stitch-wire ends, in chainage order (points that
  // coincide are merged).
  struct Key {
    double x;
    long support = -1;
    long dropper_span = -1;
    std::size_t dropper_index = 0;
  };
  std::vector<Key> keys;
  if (ext > 0) keys.push_back({span_start_.front() - ext});
  for (std::size_t s = 0; s < spans_.size(); ++s) {
    keys.push_back({span_start_[s], static_cast<long>(s)});
    for (std::size_t i = 0; i < spans_[s].droppers.size(); ++i)
      keys.push_back({span_start_[s] + spans_[s].droppers[i], -1, static_cast<long>(s), i});
  }
  keys.push_back({span_start_.back(), static_cast<long>(nsup - 1)});
  if (ext > 0) keys.push_back({span_start_.back() + ext});
  // Stitch wires at the supports with steady arms whose range lies inside the model.
  const double x_lo = keys.front().x, x_hi = keys.back().x, half = 0.5 * c.stitch_wire.length;
  std::vector<std::pair<double, double>> stitch_range(nsup, {0.0, 0.0});
  std::vector<char> has_stitch(nsup, 0);
  for (std::size_t j = 0; j < nsup && half > 0; ++j) {
    const bool arm = (j > 0 && j + 1 < nsup) || ext > 0;
    if (!arm || span_start_[j] - half <= x_lo || span_start_[j] + half >= x_hi) continue;
    has_stitch[j] = 1;
    stitch_range[j] = {span_start_[j] - half, span_start_[j] + half};
    keys.push_back({stitch_range[j].first});
    keys.push_back({stitch_range[j].second});
  }
  std::stable_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.x < b.x; });
  std::vector<Key> merged;
  for (const Key& k : keys) {
    if (!merged.empty() && std::abs(k.x - merged.back().x) < 1e-9) {
      Key& m = merged.back();
      if (k.support >= 0) m.support = k.support;
      if (k.dropper_span >= 0) {
        m.dropper_span = k.dropper_span;
        m.dropper_index = k.dropper_index;
      }
      continue;
    }
    merged.push_back(k);
  }
  keys = std::move(merged);

  node_x_.clear();
  node_support_.clear();
  std::vector<long> node_key;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (k > 0) {
      const double gap = keys[k].x - keys[k - 1].x;
      const int n = std::max(1, static_cast<int>(std::ceil(gap / c.element_length - 1e-9)));
      for (int i = 1; i < n; ++i) {
        node_x_.push_back(keys[k - 1].x + gap * i / n);
        node_support_.push_back(-1);
        node_key.push_back(-1);
      }
    }
    node_x_.push_back(keys[k].x);
    node_support_.push_back(keys[k].support);
    node_key.push_back(static_cast<long>(k));
  }
  const std::size_t nn = node_x_.size();

  // Contact-wire stagger: +s, −s, ... at the supports, linear in between, constant on the
  // anchor extensions.
  support_y_.resize(nsup);
  std::vector<double> hs(nsup), yms(nsup);
  for (std::size_t j = 0; j < nsup; ++j) {
    support_y_[j] = c.support_staggers.empty() ? (j % 2 == 0 ? 1.0 : -1.0) * c.stagger : c.support_staggers[j];
    hs[j] = c.support_system_heights.empty() ? c.system_height : c.support_system_heights[j];
    yms[j] = c.support_messenger_lateral.empty() ? c.messenger_lateral : c.support_messenger_lateral[j];
  }
  // Linear between supports, constant on the anchor extensions.
  auto interpolate = [&](const std::vector<double>& at_support, double xn) {
    if (xn <= span_start_.front()) return at_support.front();
    if (xn >= span_start_.back()) return at_support.back();
    const std::size_t s = static_cast<std::size_t>(std::upper_bound(span_start_.begin(), span_start_.end(), xn) - span_start_.begin()) - 1;
    const double r = (xn - span_start_[s]) / (span_start_[s + 1] - span_start_[s]);
    return (1 - r) * at_support[s] + r * at_support[s + 1];
  };
  // A rise of the contact wire at some support (an overlap's leaving wire): its reference height
  // is linear between supports and continues with the end span's slope to the anchor (the
  // wire heads for its anchor up the mast); the messenger keeps its system height above it.
  has_rise_ = std::any_of(c.support_rise.begin(), c.support_rise.end(), [](double r) { return r != 0.0; });
  std::vector<double> zc(nsup, c.contact_wire_height);
  if (has_rise_)
    for (std::size_t j = 0; j < nsup; ++j) zc[j] = c.contact_wire_height + c.support_rise[j];
  auto riseProfile = [&](double xn) {
    if (xn < span_start_.front()) return zc.front() - (zc[1] - zc[0]) / (span_start_[1] - span_start_[0]) * (span_start_.front() - xn);
    if (xn > span_start_.back())
      return zc.back() + (zc[nsup - 1] - zc[nsup - 2]) / (span_start_[nsup - 1] - span_start_[nsup - 2]) * (xn - span_start_.back());
    return interpolate(zc, xn);
  };
  node_y0_.resize(nn);
  node_zc0_.resize(nn);
  node_zm0_.resize(nn);
  node_ym0_.resize(nn);
  for (std::size_t n = 0; n < nn; ++n) {
    node_y0_[n] = interpolate(support_y_, node_x_[n]);
    node_zc0_[n] = has_rise_ ? riseProfile(node_x_[n]) : c.contact_wire_height;
    node_zm0_[n] = node_zc0_[n] + interpolate(hs, node_x_[n]);
    node_ym0_[n] = interpolate(yms, node_x_[n]);
  }

  // Stitch wire passing each node (ends included).
  node_stitch_.assign(nn, -1);
  for (std::size_t j = 0; j < nsup; ++j) {
    if (!has_stitch[j]) continue;
    for (std::size_t n = 0; n < nn; ++n)
      if (node_x_[n] >= stitch_range[j].first - 1e-9 && node_x_[n] <= stitch_range[j].second + 1e-9) node_stitch_[n] = static_cast<long>(j);
  }

  // DOFs: translations fixed at the two end nodes of each wire. Stitch wires: own DOFs at
  // their interior nodes; their end nodes share the messenger's translations (the clamp)
  // and have their own slopes.
  dofs_.assign(kWires * nn * kNodeDofs, -1);
  ndof_ = 0;
  for (int w = 0; w < 2; ++w) {
    for (std::size_t n = 0; n < nn; ++n) {
      const bool end = n == 0 || n == nn - 1;
      for (int d = 0; d < kNodeDofs; ++d) {
        const bool fixed = (end && (d == kUx || d == kUy || d == kUz)) || (d == kUx && !c.axial_dofs);
        dofs_[(w * nn + n) * kNodeDofs + d] = fixed ? -1 : ndof_++;
      }
    }
  }
  for (std::size_t n = 0; n < nn; ++n) {
    if (node_stitch_[n] < 0) continue;
    const bool end = n == 0 || n + 1 == nn || node_stitch_[n - 1] != node_stitch_[n] || node_stitch_[n + 1] != node_stitch_[n];
    for (int d = 0; d < kNodeDofs; ++d) {
      const bool shared = end && (d == kUx || d == kUy || d == kUz);
      dofs_[(kStitchWire * nn + n) * kNodeDofs + d] = shared ? dof(kMessenger, n, d) : (d == kUx && !c.axial_dofs) ? -1 : ndof_++;
    }
  }

  // Droppers and supports.
  droppers_.clear();
  supports_.assign(nsup, Support{});
  for (std::size_t n = 0; n < nn; ++n) {
    if (node_key[n] < 0) continue;
    const Key& k = keys[static_cast<std::size_t>(node_key[n])];
    if (k.dropper_span >= 0) {
      Dropper d;
      d.x = k.x;
      d.node = n;
      d.cw_uz = dof(kContactWire, n, kUz);
      d.mw_uz = dof(kMessenger, n, kUz);
      // Strictly inside a stitch wire (its end nodes are the messenger's): hangs from it.
      if (node_stitch_[n] >= 0 && dof(kStitchWire, n, kUz) != d.mw_uz) {
        d.mw_uz = dof(kStitchWire, n, kUz);
        d.on_stitch = true;
      }
      const SpanConfig& sp = spans_[static_cast<std::size_t>(k.dropper_span)];
      const double presag = sp.presag.empty() ? 0.0 : sp.presag[k.dropper_index];
      d.design_height = node_zc0_[n] - presag;
      d.h_ref = node_zm0_[n] - node_zc0_[n];
      droppers_.push_back(d);
    }
    if (k.support >= 0) {
      Support& s = supports_[static_cast<std::size_t>(k.support)];
      s.x = k.x;
      s.node = n;
      s.arm = n != 0 && n != nn - 1;
      if (s.arm) {
        s.cw_uz = dof(kContactWire, n, kUz);
        s.cw_uy = dof(kContactWire, n, kUy);
        s.mw_uz = dof(kMessenger, n, kUz);
        s.mw_uy = dof(kMessenger, n, kUy);
      }
    }
  }
  midspan_node_.clear();
  for (std::size_t s = 0; s + 1 < nsup; ++s) {
    const double xm = 0.5 * (span_start_[s] + span_start_[s + 1]);
    std::size_t best = 0;
    for (std::size_t n = 0; n < nn; ++n)
      if (std::abs(node_x_[n] - xm) < std::abs(node_x_[best] - xm)) best = n;
    midspan_node_.push_back(best);
  }
  poles_.assign(nsup, PoleState{});
}

void CatenaryFe::assemble() {
  static_solver_.reset();  // its pattern and positions are those of the matrices built here
  const CatenaryConfig& c = config_;
  const std::size_t nn = node_x_.size();
  TripletAssembler K(ndof_), M(ndof_), Cs(ndof_);
  f_gravity_ = Vector::Zero(ndof_);
  for (int w = 0; w < 2; ++w)
    for (int p = 0; p < 2; ++p) wind_unit_[w][p] = Vector::Zero(ndof_);
  const double g = c.gravity ? c.gravity_acceleration : 0.0;
  const WireConfig stitch{c.stitch_wire.mass_per_length, c.stitch_wire.tension, c.stitch_wire.bending_stiffness,
                          c.stitch_wire.axial_stiffness};
  Vector stitch_wind_sink = Vector::Zero(ndof_);  // wind on stitch wires: not modelled

  for (int w = 0; w < kWires; ++w) {
    const WireConfig& wc = w == kContactWire ? c.contact_wire : w == kMessenger ? c.messenger : stitch;
    for (std::size_t e = 0; e + 1 < nn; ++e) {
      if (w == kStitchWire && (node_stitch_[e] < 0 || node_stitch_[e] != node_stitch_[e + 1])) continue;
      const double h = node_x_[e + 1] - node_x_[e];
      const Mat4 ke = bendingStiffness(wc.bending_stiffness, h) + geometricStiffness(wc.tension, h);
      const Mat4 me = bendingMass(wc.mass_per_length, h);
      const Eigen::Vector4d unit(h / 2, h * h / 12, h / 2, -h * h / 12);  // 1 N/m consistent load
      for (int plane = 0; plane < 2; ++plane) {
        const int lw = plane == 0 ? kUy : kUz, ls = plane == 0 ? kSy : kSz;
        const std::vector<Index> d{dof(w, e, lw), dof(w, e, ls), dof(w, e + 1, lw), dof(w, e + 1, ls)};
        K.addBlock(d, ke);
        M.addBlock(d, me);
        for (int i = 0; i < 4; ++i) {
          if (d[i] < 0) continue;
          (w < 2 ? wind_unit_[w][plane] : stitch_wind_sink)(d[i]) += unit(i);
          if (plane == 1) f_gravity_(d[i]) -= wc.mass_per_length * g * unit(i);
        }
      }
      const std::vector<Index> ax{dof(w, e, kUx), dof(w, e + 1, kUx)};
      Eigen::Matrix2d ka, ma;
      ka << 1, -1, -1, 1;
      ma << 2, 1, 1, 2;
      K.addBlock(ax, ka * (wc.axial_stiffness / h));
      M.addBlock(ax, ma * (wc.mass_per_length * h / 6));
    }
  }

  // Lumped masses: clamps and half of each dropper at its ends (dropper length taken as the
  // reference system height; the difference is a few tens of grams).
  auto lump = [&](int w, std::size_t n, double m) {
    for (int d : {kUx, kUy, kUz}) {
      const Index i = dof(w, n, d);
      if (i < 0) continue;
      M.add(i, i, m);
      if (d == kUz) f_gravity_(i) -= m * g;
    }
  };
  for (const Dropper& d : droppers_) {
    const double half_dropper = 0.5 * c.droppers.mass_per_length * d.h_ref;
    lump(d.on_stitch ? kStitchWire : kMessenger, d.node, c.droppers.clamp_mass_messenger + half_dropper);
    lump(kContactWire, d.node, c.droppers.clamp_mass_contact + half_dropper);
  }

  // With a rise the reference wires are kinked: a wire under tension T pulls each kink node by
  // T·(slope_right − slope_left) vertically, a dead load the droppers, steady arms, messenger
  // supports and anchors carry (the linear model's geometric stiffness acts on displacements
  // only, so this force of the reference shape is added here). Without a rise there are no
  // contact-wire kinks and the messenger's (varying system heights) are left out as before.
  if (has_rise_) {
    for (int w = 0; w < 2; ++w) {
      const double T = w == kContactWire ? c.contact_wire.tension : c.messenger.tension;
      const std::vector<double>& z0 = w == kContactWire ? node_zc0_ : node_zm0_;
      for (std::size_t n = 1; n + 1 < nn; ++n) {
        const Index i = dof(w, n, kUz);
        if (i < 0) continue;
        const double sl = (z0[n] - z0[n - 1]) / (node_x_[n] - node_x_[n - 1]);
        const double sr = (z0[n + 1] - z0[n]) / (node_x_[n + 1] - node_x_[n]);
        f_gravity_(i) += T * (sr - sl);
      }
    }
  }

  // Supports: steady arm (contact wire) and messenger support, springs to the pole base.
  pole_springs_.clear();
  const std::size_t nsup = supports_.size();
  for (std::size_t j = 0; j < nsup; ++j) {
    Support& s = supports_[j];
    if (!s.arm) continue;
    const SteadyArmConfig& a = c.steady_arm;
    double m_z = a.mass, m_y = a.mass;
    if (a.model == SteadyArmModel::kPivotedArm) {
      // Horizontal pull of the stagger kink, H = T (|Δy_prev|/L_prev + |Δy_next|/L_next); the
      // arm is a bar of length L under H: vertical geometric stiffness H/L at its tip. A
      // uniform bar pivoted at one end has the tip-equivalent mass m/3 for vertical motion.
      double H = 0;
      if (j > 0) H += std::abs(support_y_[j] - support_y_[j - 1]) / (span_start_[j] - span_start_[j - 1]);
      if (j + 1 < nsup) H += std::abs(support_y_[j + 1] - support_y_[j]) / (span_start_[j + 1] - span_start_[j]);
      H *= c.contact_wire.tension;
      s.arm_k = H / a.arm_length;
      m_z = a.mass / 3.0;
    } else {
      s.arm_k = a.vertical_stiffness;
    }
    M.add(s.cw_uz, s.cw_uz, m_z);
    M.add(s.cw_uy, s.cw_uy, m_y);
    f_gravity_(s.cw_uz) -= m_z * g;
    auto spring = [&](Index i, int dir, double k, double cc) {
      addSpring(K, i, k);
      addSpring(Cs, i, cc);
      pole_springs_.push_back({i, dir, j, k, cc});
    };
    spring(s.cw_uz, 2, s.arm_k, a.vertical_damping);
    spring(s.cw_uy, 1, a.lateral_stiffness, 0.0);
    spring(s.mw_uz, 2, c.messenger_support.vertical_stiffness, c.messenger_support.vertical_damping);
    spring(s.mw_uy, 1, c.messenger_support.lateral_stiffness, c.messenger_support.lateral_damping);
  }

  K_ = K.build();
  M_ = M.build();
  const SparseMatrix cs = Cs.build();
  double alpha = 0, beta = 0;
  if (c.damping.model == DampingModel::kRayleigh) {
    alpha = c.damping.alpha;
    beta = c.damping.beta;
  } else if (c.damping.model == DampingModel::kRatio) {
    std::tie(alpha, beta) = rayleighCoefficients(c.damping.frequencies[0], c.damping.ratio, c.damping.frequencies[1], c.damping.ratio);
  }
  C_ = rayleighDamping(M_, K_, alpha, beta) + cs;
  // Quasi-steady aerodynamic damping of the wires in the case's wind field (see the header).
  C_aero_.resize(ndof_, ndof_);
  if (wind_ && c.wind.aerodynamic_damping) {
    TripletAssembler Ca(ndof_);
    const WireWindConfig* ww[2] = {&c.wind.contact_wire, &c.wind.messenger};
    for (int w = 0; w < 2; ++w) {
      const double k = 0.5 * c.wind.air_density * ww[w]->diameter * ww[w]->drag_coefficient;
      if (k == 0.0) continue;
      for (std::size_t e = 0; e + 1 < nn; ++e) {
        const double h = node_x_[e + 1] - node_x_[e], xm = 0.5 * (node_x_[e] + node_x_[e + 1]);
        const wind::AirVelocity a = wind_->mean(xm, 0.5 * (windHeight(w, e) + windHeight(w, e + 1)));
        const double W = std::hypot(a.y, a.z);
        if (W == 0.0) continue;
        const double cyy = k * (W + a.y * a.y / W), czz = k * (W + a.z * a.z / W), cyz = k * a.y * a.z / W;
        const std::vector<Index> dy{dof(w, e, kUy), dof(w, e, kSy), dof(w, e + 1, kUy), dof(w, e + 1, kSy)};
        const std::vector<Index> dz{dof(w, e, kUz), dof(w, e, kSz), dof(w, e + 1, kUz), dof(w, e + 1, kSz)};
        const Mat4 n = bendingMass(1.0, h);  // ∫NᵀN dx
        Ca.addBlock(dy, cyy * n);
        Ca.addBlock(dz, czz * n);
        if (cyz != 0.0)
          for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
              Ca.add(dy[i], dz[j], cyz * n(i, j));
              Ca.add(dz[i], dy[j], cyz * n(i, j));
            }
      }
    }
    C_aero_ = Ca.build();
    C_ += C_aero_;
  }
  C_.makeCompressed();

  const auto& wd = c.wind;
  has_wind_ = false;
  for (const WireWindConfig* ww : {&wd.contact_wire, &wd.messenger})
    has_wind_ = has_wind_ || ww->steady_lateral != 0 || ww->steady_vertical != 0 || ww->amplitude_lateral != 0 ||
                ww->amplitude_vertical != 0 || ww->hasTable();
  if (wind_)
    for (const WireWindConfig* ww : {&wd.contact_wire, &wd.messenger})
      if (!(ww->diameter > 0.0))
        throw InputError("catenary.wind.contact_wire.diameter, catenary.wind.messenger.diameter: the case has a wind field: both wires need a diameter > 0");
  has_pole_motion_ = false;
  for (double a : c.pole_motion.amplitude) has_pole_motion_ = has_pole_motion_ || a != 0.0;

  // Tangent pattern of the droppers: (m,m) (m,c) (c,m) (c,c).
  TripletAssembler p(ndof_);
  for (const Dropper& d : droppers_) {
    p.add(d.mw_uz, d.mw_uz, 1.0);
    p.add(d.mw_uz, d.cw_uz, 1.0);
    p.add(d.cw_uz, d.mw_uz, 1.0);
    p.add(d.cw_uz, d.cw_uz, 1.0);
  }
  pattern_ = p.build();
  auto position = [&](Index row, Index col) -> std::size_t {
    const Index* inner = pattern_.innerIndexPtr();
    const Index b = pattern_.outerIndexPtr()[col], e = pattern_.outerIndexPtr()[col + 1];
    const Index* it = std::lower_bound(inner + b, inner + e, row);
    return static_cast<std::size_t>(it - inner);
  };
  for (Dropper& d : droppers_) {
    d.kt_pos[0] = position(d.mw_uz, d.mw_uz);
    d.kt_pos[1] = position(d.mw_uz, d.cw_uz);
    d.kt_pos[2] = position(d.cw_uz, d.mw_uz);
    d.kt_pos[3] = position(d.cw_uz, d.cw_uz);
  }
}

// ---------------------------------------------------------------------------------------

void CatenaryFe::poleMotion(std::size_t pole, double t, Eigen::Vector3d& u, Eigen::Vector3d& v) const {
  const PoleState& p = poles_[pole];
  if (p.external) {
    u = p.u;
    v = p.v;
    return;
  }
  const PoleMotionConfig& pm = config_.pole_motion;
  if (!has_pole_motion_ || t < pm.start) {
    u.setZero();
    v.setZero();
    return;
  }
  const double w = 2 * std::numbers::pi * pm.frequency, ph = w * (t - pm.start);
  const Eigen::Vector3d a(pm.amplitude[0], pm.amplitude[1], pm.amplitude[2]);
  u = a * std::sin(ph);
  v = a * (w * std::cos(ph));
}

void CatenaryFe::setPoleBaseMotion(std::size_t pole, const Eigen::Vector3d& displacement, const Eigen::Vector3d& velocity) {
  PoleState& p = poles_.at(pole);
  p.external = true;
  p.u = displacement;
  p.v = velocity;
}

void CatenaryFe::setContactLoads(std::span<const WireLoad> loads) {
  if (loads.size() > loads_.capacity()) loads_.reserve(loads.size());
  loads_.assign(loads.begin(), loads.end());
}

void CatenaryFe::appliedLoad(double t, VectorCRef, VectorCRef, Vector& f) const {
  f += f_dead_;
  if (has_wind_) {
    const double tw = 2 * std::numbers::pi * t;
    const WireWindConfig* ww[2] = {&config_.wind.contact_wire, &config_.wind.messenger};
    for (int w = 0; w < 2; ++w) {
      const double s = std::sin(tw * ww[w]->frequency);
      const auto [ty, tz] = ww[w]->tableAt(t);
      const double qy = ww[w]->steady_lateral + ww[w]->amplitude_lateral * s + ty;
      const double qz = ww[w]->steady_vertical + ww[w]->amplitude_vertical * s + tz;
      if (qy != 0) f += qy * wind_unit_[w][0];
      if (qz != 0) f += qz * wind_unit_[w][1];
    }
  }
  if (wind_) addFieldDrag(t, false, f);
  bool any_pole = has_pole_motion_;
  for (const PoleState& p : poles_) any_pole = any_pole || p.external;
  if (any_pole) {
    Eigen::Vector3d u, v;
    std::size_t last = static_cast<std::size_t>(-1);
    for (const PoleSpring& s : pole_springs_) {
      if (s.pole != last) {
        poleMotion(s.pole, t, u, v);
        last = s.pole;
      }
      f(s.dof) += s.k * u(s.dir) + s.c * v(s.dir);
    }
  }
  const double lo = xMin(), hi = xMax();
  for (const WireLoad& l : loads_) {
    const double x = l.positionAt(t);
    if (x < lo || x > hi) continue;
    const WirePoint p = locateContactWire(x);
    const std::size_t a = p.element, b = a + 1;
    const double h = node_x_[b] - node_x_[a];
    double n[4];
    hermite(p.xi, h, n);
    const Index dz[4] = {dof(kContactWire, a, kUz), dof(kContactWire, a, kSz), dof(kContactWire, b, kUz), dof(kContactWire, b, kSz)};
    const Index dy[4] = {dof(kContactWire, a, kUy), dof(kContactWire, a, kSy), dof(kContactWire, b, kUy), dof(kContactWire, b, kSy)};
    for (int i = 0; i < 4; ++i) {
      if (dz[i] >= 0) f(dz[i]) += n[i] * l.force.z();
      if (dy[i] >= 0) f(dy[i]) += n[i] * l.force.y();
    }
    const Index xa = dof(kContactWire, a, kUx), xb = dof(kContactWire, b, kUx);
    if (xa >= 0) f(xa) += (1 - p.xi) * l.force.x();
    if (xb >= 0) f(xb) += p.xi * l.force.x();
  }
}

void CatenaryFe::internalForce(double, VectorCRef q, VectorCRef, Vector& g) const {
  for (std::size_t i = 0; i < droppers_.size(); ++i) {
    const Dropper& d = droppers_[i];
    const double F = dropperForce(i, q);
    g(d.mw_uz) += F;  // pulls the messenger down
    g(d.cw_uz) -= F;  // and the contact wire up
  }
}

void CatenaryFe::internalTangent(double, VectorCRef q, VectorCRef, SparseMatrix& kt, SparseMatrix&) const {
  double* val = kt.valuePtr();
  for (std::size_t i = 0; i < droppers_.size(); ++i) {
    const Dropper& d = droppers_[i];
    const double k = dropperSlack(i, q) ? 0.0 : d.k;
    val[d.kt_pos[0]] += k;
    val[d.kt_pos[1]] -= k;
    val[d.kt_pos[2]] -= k;
    val[d.kt_pos[3]] += k;
  }
}

double CatenaryFe::dropperForce(std::size_t i, VectorCRef q) const {
  const Dropper& d = droppers_[i];
  const double L = d.h_ref + q(d.mw_uz) - q(d.cw_uz);
  return d.k * std::max(0.0, L - d.L0);
}

std::uint64_t CatenaryFe::tangentSignature(double, VectorCRef q, VectorCRef) const {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < droppers_.size(); ++i) {
    h ^= dropperSlack(i, q) ? 0x9eULL : 0x35ULL;
    h *= 1099511628211ull;
  }
  return h;
}

bool CatenaryFe::dropperSlack(std::size_t i, VectorCRef q) const {
  const Dropper& d = droppers_[i];
  return !(d.h_ref + q(d.mw_uz) - q(d.cw_uz) > d.L0);
}

// ---------------------------------------------------------------------------------------

Eigen::Vector3d CatenaryFe::nodeReferencePosition(int wire, std::size_t node) const {
  if (wire == kContactWire) return {node_x_[node], node_y0_[node], node_zc0_[node]};
  // Messenger and stitch wire (straight at the messenger's height and lateral position).
  return {node_x_[node], node_ym0_[node], node_zm0_[node]};
}

Eigen::Vector3d CatenaryFe::nodePosition(int wire, std::size_t node, VectorCRef q) const {
  Eigen::Vector3d p = nodeReferencePosition(wire, node);
  const int map[3] = {kUx, kUy, kUz};
  for (int k = 0; k < 3; ++k) {
    const Index i = dof(wire, node, map[k]);
    if (i >= 0) p(k) += q(i);
  }
  return p;
}

WirePoint CatenaryFe::locateContactWire(double x) const {
  const std::size_t ne = node_x_.size() - 1;
  const auto it = std::upper_bound(node_x_.begin(), node_x_.end(), x);
  std::size_t e = it == node_x_.begin() ? 0 : static_cast<std::size_t>(it - node_x_.begin()) - 1;
  e = std::min(e, ne - 1);
  const double xi = std::clamp((x - node_x_[e]) / (node_x_[e + 1] - node_x_[e]), 0.0, 1.0);
  return {e, xi};
}

void CatenaryFe::gatherPlane(const WirePoint& p, int wire, int lw, int ls, VectorCRef q, double out[4], double& h) const {
  const std::size_t a = p.element, b = a + 1;
  h = node_x_[b] - node_x_[a];
  const Index d[4] = {dof(wire, a, lw), dof(wire, a, ls), dof(wire, b, lw), dof(wire, b, ls)};
  for (int i = 0; i < 4; ++i) out[i] = d[i] >= 0 ? q(d[i]) : 0.0;
}

namespace {
double interpolate(const double d[4], double xi, double h) {
  double n[4];
  hermite(xi, h, n);
  return n[0] * d[0] + n[1] * d[1] + n[2] * d[2] + n[3] * d[3];
}
}  // namespace

Eigen::Vector3d CatenaryFe::contactWireVelocity(double x, VectorCRef v) const {
  const WirePoint p = locateContactWire(x);
  double d[4], h;
  Eigen::Vector3d out;
  gatherPlane(p, kContactWire, kUy, kSy, v, d, h);
  out.y() = interpolate(d, p.xi, h);
  gatherPlane(p, kContactWire, kUz, kSz, v, d, h);
  out.z() = interpolate(d, p.xi, h);
  const Index xa = dof(kContactWire, p.element, kUx), xb = dof(kContactWire, p.element + 1, kUx);
  out.x() = (1 - p.xi) * (xa >= 0 ? v(xa) : 0.0) + p.xi * (xb >= 0 ? v(xb) : 0.0);
  return out;
}

Eigen::Vector3d CatenaryFe::contactWirePosition(double x, VectorCRef q) const {
  const WirePoint p = locateContactWire(x);
  const Eigen::Vector3d u = contactWireVelocity(x, q);  // same interpolation of a DOF vector
  const double y0 = (1 - p.xi) * node_y0_[p.element] + p.xi * node_y0_[p.element + 1];
  const double xr = (1 - p.xi) * node_x_[p.element] + p.xi * node_x_[p.element + 1];
  const double z0 = has_rise_ ? (1 - p.xi) * node_zc0_[p.element] + p.xi * node_zc0_[p.element + 1] : config_.contact_wire_height;
  return {xr + u.x(), y0 + u.y(), z0 + u.z()};
}

// ---------------------------------------------------------------------------------------

Vector CatenaryFe::staticEquilibrium() const { return staticEquilibrium(Vector::Zero(ndof_)); }

Vector CatenaryFe::staticEquilibrium(const Vector& extra_load) const {
  Vector load = f_dead_ + extra_load;
  const WireWindConfig* ww[2] = {&config_.wind.contact_wire, &config_.wind.messenger};
  for (int w = 0; w < 2; ++w) {
    if (ww[w]->steady_lateral != 0) load += ww[w]->steady_lateral * wind_unit_[w][0];
    if (ww[w]->steady_vertical != 0) load += ww[w]->steady_vertical * wind_unit_[w][1];
  }
  if (wind_) addFieldDrag(0.0, true, load);
  return solveStatic(load, q_shape_);
}

double CatenaryFe::windHeight(int wire, std::size_t node) const {
  return config_.wind.rail_height + (wire == kContactWire ? node_zc0_[node] : node_zm0_[node]);
}

void CatenaryFe::addFieldDrag(double t, bool mean, Vector& f) const {
  if (!wind_) return;
  const WireWindConfig* ww[2] = {&config_.wind.contact_wire, &config_.wind.messenger};
  const std::size_t nn = node_x_.size();
  for (int w = 0; w < 2; ++w) {
    const double k = 0.5 * config_.wind.air_density * ww[w]->diameter * ww[w]->drag_coefficient;
    if (k == 0.0) continue;
    auto drag = [&](std::size_t n, double& qy, double& qz) {
      const double z = windHeight(w, n);
      const wind::AirVelocity a = mean ? wind_->mean(node_x_[n], z) : wind_->velocity(t, node_x_[n], z);
      const double W = std::hypot(a.y, a.z);
      qy = k * W * a.y;
      qz = k * W * a.z;
    };
    double y1, z1, y2, z2;
    drag(0, y1, z1);
    for (std::size_t e = 0; e + 1 < nn; ++e) {
      drag(e + 1, y2, z2);
      // Consistent Hermite load of q linear over the element: h[(7q1+3q2)/20, h(3q1+2q2)/60,
      // (3q1+7q2)/20, −h(2q1+3q2)/60].
      const double h = node_x_[e + 1] - node_x_[e];
      for (int plane = 0; plane < 2; ++plane) {
        const double q1 = plane == 0 ? y1 : z1, q2 = plane == 0 ? y2 : z2;
        if (q1 == 0.0 && q2 == 0.0) continue;
        const int lw = plane == 0 ? kUy : kUz, ls = plane == 0 ? kSy : kSz;
        const Index d[4] = {dof(w, e, lw), dof(w, e, ls), dof(w, e + 1, lw), dof(w, e + 1, ls)};
        const double v[4] = {h * (7 * q1 + 3 * q2) / 20, h * h * (3 * q1 + 2 * q2) / 60, h * (3 * q1 + 7 * q2) / 20, -h * h * (2 * q1 + 3 * q2) / 60};
        for (int i = 0; i < 4; ++i)
          if (d[i] >= 0) f(d[i]) += v[i];
      }
      y1 = y2;
      z1 = z2;
    }
  }
}

struct CatenaryFe::StaticSolver {
  SparseMatrix J;                        // the pattern of K + Kt (kt keeps its zeros)
  std::vector<Index> k_pos, kt_pos;      // where each stored entry of K and of Kt sits in J
  Eigen::SimplicialLDLT<SparseMatrix> ldlt;  // analysed once on J's pattern
};

Vector CatenaryFe::solveStatic(const Vector& load, const Vector& start) const {
  // K q + g(q) = load is piecewise linear (droppers taut or slack): Newton converges in a
  // finite number of steps once the slack set is right.
  if (!static_solver_) {
    auto s = std::make_shared<StaticSolver>();
    s->J = K_ + pattern_;
    s->J.makeCompressed();
    auto positions = [&](const SparseMatrix& A, std::vector<Index>& pos) {
      for (Index c = 0; c < A.outerSize(); ++c)
        for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
          const Index* b = s->J.innerIndexPtr() + s->J.outerIndexPtr()[c];
          const Index* e = s->J.innerIndexPtr() + s->J.outerIndexPtr()[c + 1];
          pos.push_back(static_cast<Index>(std::lower_bound(b, e, it.row()) - s->J.innerIndexPtr()));
        }
    };
    positions(K_, s->k_pos);
    positions(pattern_, s->kt_pos);
    s->ldlt.analyzePattern(s->J);  // the AMD ordering once for the model
    static_solver_ = std::move(s);
  }
  StaticSolver& ss = *static_solver_;
  Vector q = start, g(ndof_), dq;
  SparseMatrix kt = pattern_;
  const Vector zero = Vector::Zero(ndof_);
  for (int it = 0; it < 100; ++it) {
    g.setZero();
    internalForce(0.0, q, zero, g);
    const Vector r = load - K_ * q - g;
    std::fill(kt.valuePtr(), kt.valuePtr() + kt.nonZeros(), 0.0);
    internalTangent(0.0, q, zero, kt, kt);
    // J = K + Kt on the fixed pattern, entry by entry in the order K_ + kt would add them.
    double* jv = ss.J.valuePtr();
    std::fill(jv, jv + ss.J.nonZeros(), 0.0);
    for (std::size_t k = 0; k < ss.k_pos.size(); ++k) jv[ss.k_pos[k]] += K_.valuePtr()[k];
    for (std::size_t k = 0; k < ss.kt_pos.size(); ++k) jv[ss.kt_pos[k]] += kt.valuePtr()[k];
    Eigen::SimplicialLDLT<SparseMatrix>& ldlt = ss.ldlt;
    ldlt.factorize(ss.J);
    if (ldlt.info() != Eigen::Success) throw SolverError("catenary", 0.0, 0, "static equilibrium: singular tangent stiffness");
    dq = ldlt.solve(r);
    q += dq;
    if (dq.lpNorm<Eigen::Infinity>() < 1e-10) return q;  // 0.1 nm
  }
  throw SolverError("catenary", 0.0, 0, "static equilibrium: Newton did not converge in 100 iterations");
}

}  // namespace hstsim::catenary
