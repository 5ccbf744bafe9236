// Tension sections with overlaps (catenary.sections): each section's static shape against its
// shape-finding targets and the overlap geometry, the vertical force balance of each section
// with its anchors, a quasi-static pantograph passing the overlap (contact transferred from
// one wire to the other without a jump or a loss of contact), the strip's force as the sum of
// the wires' penalty forces, and the input rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "catenary/catenary_cases.hpp"
#include "coupling/pantograph_catenary/pantograph_contact.hpp"
#include "hstsim/core/error.hpp"
#include "hstsim/io/config_tree.hpp"
#include "hstsim/io/config_visitors.hpp"
#include "pantograph/pantograph_cases.hpp"

using namespace hstsim;
namespace cat = hstsim::catenary;
namespace hc = hstsim::coupling;
namespace pan = hstsim::pantograph;

namespace {

// Two sections of the EN 50318:2002 catenary sharing a 3-span overlap (120–300 m): section 1
// spans 0–300 m, section 2 120–420 m, anchors 30 m beyond the end supports; no axial DOFs
// (no friction here). Overlap offset 0.4 m, rise 0.5 m (the OverlapConfig defaults).
cat::CatenaryConfig twoSections() {
  cat::CatenaryConfig c = cat::test::en50318_2002();
  c.axial_dofs = false;
  c.anchoring.extension = 30.0;
  cat::TensionSectionConfig a, b;
  a.start = 0.0;
  a.span_count = 5;
  a.overlap.spans = 3;
  b.start = 120.0;
  b.span_count = 5;
  c.sections = {a, b};
  return c;
}

Vector pointForce(cat::CatenaryFe& m, double x, double fz) {
  cat::WireLoad l;
  l.x_ref = x;
  l.force = {0.0, 0.0, fz};
  const Vector z = Vector::Zero(m.dofCount());
  Vector f0 = Vector::Zero(m.dofCount()), f1 = Vector::Zero(m.dofCount());
  m.setContactLoads({});
  m.appliedLoad(0.0, z, z, f0);
  m.setContactLoads(std::span(&l, 1));
  m.appliedLoad(0.0, z, z, f1);
  m.setContactLoads({});
  return f1 - f0;
}

struct Case {
  cat::CatenaryConfig catenary;
  template <class V>
  void visit(V& v) {
    v.section("catenary", catenary, {"", "Catenary"});
  }
};

std::string yamlErrorOf(const std::string& text) {
  Case c;
  try {
    io::readConfig(io::ConfigTree::parse(text, "case.yaml"), c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TensionSections, EachSectionIsShapeFoundToItsDesignHeightsAndTheOverlapGeometry) {
  const cat::CatenaryConfig c = twoSections();
  const std::vector<cat::CatenaryConfig> sc = cat::sectionConfigs(c);
  ASSERT_EQ(sc.size(), 2u);
  // The shape-finding solves the linear wires exactly; the static Newton stops at a step of
  // 0.1 nm, so the design heights are met to round-off: 1e-8 m.
  const double tol = 1e-8, h = c.contact_wire_height, hs = c.system_height, r = 0.5;
  // Expected contact-wire heights (above h) and staggers at the overlap supports O_0 … O_3
  // (120, 180, 240, 300 m): leaving wire (section 1) 0, 0, r/3, r; entering wire (section 2)
  // r, r/3, 0, 0. Laterally the leaving wire comes from −0.2 m at O_0, runs at +0.2 m at the inner
  // supports and heads out at +0.4 m at O_3; the entering wire mirrors it (−0.4, −0.2, −0.2, +0.2).
  const double rise[2][4] = {{0, 0, r / 3, r}, {r, r / 3, 0, 0}};
  const double y[2][4] = {{-0.2, 0.2, 0.2, 0.4}, {-0.4, -0.2, -0.2, 0.2}};
  for (int k = 0; k < 2; ++k) {
    cat::CatenaryFe m(sc[static_cast<std::size_t>(k)]);
    const Vector q = m.staticEquilibrium();
    double worst = 0;
    for (std::size_t i = 0; i < m.dropperCount(); ++i) {
      EXPECT_FALSE(m.dropperSlack(i, q));
      worst = std::max(worst, std::abs(m.contactWirePosition(m.dropperChainage(i), q).z() - m.dropperDesignHeight(i)));
    }
    const auto& xs = m.supportChainages();
    for (std::size_t j = 0; j < xs.size(); ++j) {
      const double design = h + (sc[static_cast<std::size_t>(k)].support_rise.empty() ? 0.0 : sc[static_cast<std::size_t>(k)].support_rise[j]);
      worst = std::max(worst, std::abs(m.contactWirePosition(xs[j], q).z() - design));
      const Index mw = m.messengerSupportDof(j);
      if (mw >= 0) worst = std::max(worst, std::abs(m.nodePosition(cat::kMessenger, m.supportNode(j), q).z() - (design + hs)));
    }
    std::printf("section %d: %zu supports, %lld DOFs, worst height error %.2e m\n", k + 1, xs.size(), static_cast<long long>(m.dofCount()), worst);
    // Every wire has a stagger kink at every support, so every pivoted arm has its pull: the
    // smallest is one 0.2 m kink over one 60 m span, H = T·0.2/60 = 66.7 N (66.7 N/m on a 1 m arm).
    for (std::size_t j = 0; j < xs.size(); ++j) {
      if (m.supportHasSteadyArm(j)) {
        EXPECT_GE(m.steadyArmStiffness(j), 20000.0 * 0.2 / 60.0 - 1e-9) << "section " << k + 1 << " support " << j;
      }
    }
    EXPECT_LT(worst, tol);
    // The overlap supports and their prescribed heights and staggers.
    for (int o = 0; o < 4; ++o) {
      const double xo = 120.0 + 60.0 * o;
      const auto it = std::find_if(xs.begin(), xs.end(), [&](double x) { return std::abs(x - xo) < 1e-9; });
      ASSERT_NE(it, xs.end());
      const Eigen::Vector3d p = m.contactWirePosition(xo, q);
      EXPECT_NEAR(p.z(), h + rise[k][o], tol) << "section " << k + 1 << " at O_" << o;
      EXPECT_NEAR(p.y(), y[k][o], 1e-12) << "section " << k + 1 << " at O_" << o;
    }
  }
}

TEST(TensionSections, EachSectionCarriesItsWeightOnItsSupportsAndAnchors) {
  // Vertical force balance of a whole section in its static equilibrium: the weight of wires,
  // clamps and steady arms equals the support springs' forces (preload − k·u) plus the anchors'
  // reactions. An anchor's reaction is the end force of its element (bending + tension,
  // recomputed here from the element matrices) less its share of the element's weight, plus the
  // tension's vertical component along the reference wire (T·s0: the rising wire's anchor holds
  // it up). Round-off only: 1e-6 relative. Each anchor's reaction is also T times the wire's
  // slope at the anchor up to the shear of bending and the element's own weight (ρ g h, 3.3 N).
  const cat::CatenaryConfig c = twoSections();
  for (const cat::CatenaryConfig& s : cat::sectionConfigs(c)) {
    cat::CatenaryFe m(s);
    const Vector q = m.staticEquilibrium();
    const double g = s.gravity_acceleration;
    double weight = 0, supports = 0;
    for (int w : {cat::kContactWire, cat::kMessenger}) {
      const cat::WireConfig& wc = w == cat::kContactWire ? s.contact_wire : s.messenger;
      weight += wc.mass_per_length * g * (m.xMax() - m.xMin());
    }
    weight += m.dropperCount() * (s.droppers.clamp_mass_contact + s.droppers.clamp_mass_messenger) * g;
    for (std::size_t j = 0; j < m.supportCount(); ++j) {
      if (!m.supportHasSteadyArm(j)) continue;
      weight += s.steady_arm.mass / 3.0 * g;
      supports += m.steadyArmPreload(j) - m.steadyArmStiffness(j) * q(m.steadyArmDof(j));
      supports += m.messengerSupportPreload(j) - s.messenger_support.vertical_stiffness * q(m.messengerSupportDof(j));
    }
    double anchors = 0;
    const std::size_t n = m.nodeCount();
    for (int w : {cat::kContactWire, cat::kMessenger}) {
      const cat::WireConfig& wc = w == cat::kContactWire ? s.contact_wire : s.messenger;
      for (int end = 0; end < 2; ++end) {
        const std::size_t a = end == 0 ? 0 : n - 2, b = a + 1;
        const double he = m.nodeChainage(b) - m.nodeChainage(a), h2 = he * he;
        Eigen::Matrix4d k;
        k << 12, 6 * he, -12, 6 * he, 6 * he, 4 * h2, -6 * he, 2 * h2, -12, -6 * he, 12, -6 * he, 6 * he, 2 * h2, -6 * he, 4 * h2;
        Eigen::Matrix4d kg;
        kg << 36, 3 * he, -36, 3 * he, 3 * he, 4 * h2, -3 * he, -h2, -36, -3 * he, 36, -3 * he, 3 * he, -h2, -3 * he, 4 * h2;
        const Eigen::Matrix4d ke = k * (wc.bending_stiffness / (h2 * he)) + kg * (wc.tension / (30 * he));
        Eigen::Vector4d d;
        const Index dofs[4] = {m.dof(w, a, cat::kUz), m.dof(w, a, cat::kSz), m.dof(w, b, cat::kUz), m.dof(w, b, cat::kSz)};
        for (int i = 0; i < 4; ++i) d(i) = dofs[i] >= 0 ? q(dofs[i]) : 0.0;
        const int row = end == 0 ? 0 : 2;
        const double s0 = (m.nodeReferencePosition(w, b).z() - m.nodeReferencePosition(w, a).z()) / he;
        const double share = wc.mass_per_length * g * he / 2;
        const double R = (ke * d)(row) + share + (end == 0 ? -wc.tension * s0 : wc.tension * s0);
        anchors += R;
        // The wire's slope at the anchor: reference plus the slope DOF.
        const double slope = s0 + d(end == 0 ? 1 : 3);
        const double expected = end == 0 ? -wc.tension * slope : wc.tension * slope;
        std::printf("  wire %d anchor %d: reaction %.2f N, T x slope %.2f N\n", w, end, R, expected);
        EXPECT_NEAR(R, expected, wc.mass_per_length * g * he);
      }
    }
    std::printf("section from %.0f m: weight %.3f N, supports %.3f N, anchors %.3f N\n", m.supportChainages().front(), weight, supports, anchors);
    EXPECT_NEAR(supports + anchors, weight, 1e-6 * weight);
  }
}

TEST(TensionSections, QuasiStaticPantographPassesTheOverlapWithoutAJumpOrLossOfContact) {
  // A pantograph pressing with F0 = 120 N at a reference height, static stiffness k_p (its head
  // and frame springs in series, 4200 and 50 N/m: 49.4 N/m), moved slowly through the overlap:
  // at each chainage the static equilibrium of the strip with every wire under it (penalty
  // k_c per wire, each wire's static solve under its own force). Newton on the wires' forces,
  // the wires' elasticity e_i by a 1 N finite difference.
  const cat::CatenaryConfig c = twoSections();
  std::vector<cat::CatenaryFe> sections;
  for (const auto& s : cat::sectionConfigs(c)) sections.emplace_back(s);
  std::vector<Vector> q0;
  for (auto& m : sections) q0.push_back(m.staticEquilibrium());
  const double F0 = 120.0, kp = 1.0 / (1.0 / 4200.0 + 1.0 / 50.0), kc = 5e4, z_ref = c.contact_wire_height;
  auto height = [&](std::size_t i, double x, double F) {
    cat::CatenaryFe& m = sections[i];
    const Vector q = F == 0.0 ? q0[i] : m.staticEquilibrium(pointForce(m, x, F));
    return m.contactWirePosition(x, q).z();
  };
  std::vector<double> xs, total, share[2], lowest0, elast;
  double F[2] = {F0, 0.0};
  for (double x = 100.0; x <= 320.0 + 1e-9; x += 2.5) {
    double e[2] = {0, 0}, z[2] = {0, 0};
    bool covered[2];
    for (std::size_t i = 0; i < 2; ++i) covered[i] = sections[i].coversContactWire(x);
    for (int it = 0; it < 30; ++it) {
      double a[2], w[2];
      for (std::size_t i = 0; i < 2; ++i) {
        if (!covered[i]) continue;
        z[i] = height(i, x, F[i]);
        if (it == 0) e[i] = height(i, x, F[i] + 1.0) - z[i];
        a[i] = z[i] - e[i] * F[i];  // z_i(F) ≈ a_i + e_i F
        w[i] = 1.0 / (1.0 / kc + e[i]);
      }
      // F0 − kp (zs − z_ref) = Σ w_i max(0, zs − a_i): piecewise linear in zs, solved over the
      // active sets (the lowest wires first).
      double zs = 0;
      std::vector<std::size_t> order;
      for (std::size_t i = 0; i < 2; ++i)
        if (covered[i]) order.push_back(i);
      std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t r) { return a[p] < a[r]; });
      double num = F0 + kp * z_ref, den = kp;
      for (std::size_t k = 0; k < order.size(); ++k) {
        num += w[order[k]] * a[order[k]];
        den += w[order[k]];
        zs = num / den;
        if (k + 1 == order.size() || zs <= a[order[k + 1]]) break;
      }
      double change = 0;
      for (std::size_t i = 0; i < 2; ++i) {
        const double Fn = covered[i] ? w[i] * std::max(0.0, zs - a[i]) : 0.0;
        change = std::max(change, std::abs(Fn - F[i]));
        F[i] = Fn;
      }
      if (change < 1e-6) break;
    }
    xs.push_back(x);
    share[0].push_back(F[0]);
    share[1].push_back(F[1]);
    total.push_back(F[0] + F[1]);
    double z_low = 1e9, e_low = 0;
    for (std::size_t i = 0; i < 2; ++i)
      if (covered[i]) {
        const double zi = height(i, x, 0.0);
        if (zi < z_low) {
          z_low = zi;
          e_low = e[i];
        }
      }
    lowest0.push_back(z_low);
    elast.push_back(e_low);
  }
  // The strip follows the wire it presses on: F = F0 − k_p (z_s − z_ref), so between two
  // samples |ΔF| = k_p |Δz_s|, and z_s moves with the lowest wire's unloaded height and its
  // static uplift F·e: |Δz_s| ≤ |Δz_0| + F_max |Δe| + e_max |ΔF|, hence
  //   |ΔF| ≤ k_p (max|Δz_0| + F_max max|Δe|) / (1 − k_p e_max).
  // A jump at the transfer (the strip meeting the other wire at a finite height difference)
  // would break that bound by k_p × that difference.
  double dz = 0, de = 0, emax = 0, fmax = 0, jump = 0, fmin = 1e9;
  bool both = false;
  for (std::size_t k = 0; k < xs.size(); ++k) {
    emax = std::max(emax, elast[k]);
    fmax = std::max(fmax, total[k]);
    fmin = std::min(fmin, total[k]);
    both = both || (share[0][k] > 1.0 && share[1][k] > 1.0);
    if (k == 0) continue;
    dz = std::max(dz, std::abs(lowest0[k] - lowest0[k - 1]));
    de = std::max(de, std::abs(elast[k] - elast[k - 1]));
    jump = std::max(jump, std::abs(total[k] - total[k - 1]));
  }
  const double bound = kp * (dz + fmax * de) / (1.0 - kp * emax);
  std::printf("[figure] quasi-static overlap passage: force %.2f - %.2f N, largest step %.3f N (bound %.3f N)\n", fmin, fmax, jump, bound);
  for (std::size_t k = 0; k < xs.size(); k += 4) std::printf("  x %.1f: %.2f + %.2f N\n", xs[k], share[0][k], share[1][k]);
  EXPECT_LE(jump, bound);
  EXPECT_GT(fmin, 0.0);  // no loss of contact
  EXPECT_TRUE(both);     // a stretch where both wires carry force
  // Before the overlap only the leaving wire carries the force, after it only the entering one.
  EXPECT_EQ(share[1].front(), 0.0);
  EXPECT_EQ(share[0].back(), 0.0);
}

TEST(TensionSections, StripForceIsTheSumOfThePenaltyForcesOfTheWiresUnderIt) {
  // Coupled contact with two sections: a pantograph seated at rest in the central span of the
  // overlap (x = 210 m, where both wires hang at their working height ± rise/3·(1/2)) and one
  // outside it. The strip's force is Σ k_c max(0, z_strip − z_wire_i) over the wires, each
  // wire loaded with its own part: the same formula, so round-off (1e-12 relative).
  const cat::CatenaryConfig c = twoSections();
  std::vector<std::unique_ptr<cat::Catenary>> cats;
  std::vector<cat::Catenary*> ptr;
  const auto sc = cat::sectionConfigs(c);
  for (std::size_t k = 0; k < sc.size(); ++k) {
    cats.push_back(std::make_unique<cat::Catenary>("catenary_" + std::to_string(k + 1), sc[k]));
    ptr.push_back(cats.back().get());
  }
  for (double x : {210.0, 60.0, 360.0}) {
    pan::PantographConfig p = hstsim::test::en50318TwoMass();
    p.name = "pantograph";
    p.x0 = x;
    p.speed = 0.0;
    p.base_height = 4.0;
    p.reference_height = 1.35;  // strip top 5 cm above the working height at q = 0: pressed well into both wires at 210 m
    pan::Pantograph pg(p);
    hc::PantographCatenaryContact contact("contact", {}, ptr, {&pg});
    contact.seatPantographs(0.0);
    for (auto& cc : cats) cc->initialize(0.0);
    pg.initialize(0.0);
    contact.exchange(0.0);
    const double zs = pg.model().stripHeight(0, pg.displacement());
    double sum = 0;
    int touching = 0;
    for (std::size_t k = 0; k < cats.size(); ++k) {
      double f = 0;
      if (cats[k]->model().coversContactWire(x)) f = 5e4 * std::max(0.0, zs - cats[k]->model().contactWirePosition(x, cats[k]->displacement()).z());
      EXPECT_NEAR(contact.sectionForce(k, 0), f, 1e-12 * 120.0);
      touching += f > 0;
      sum += f;
    }
    std::printf("x = %.0f m: strip force %.3f N on %d wire(s)\n", x, contact.contactForces(0)[0], touching);
    EXPECT_NEAR(contact.contactForces(0)[0], sum, 1e-12 * 120.0);
    EXPECT_EQ(touching, x == 210.0 ? 2 : 1);
  }
}

TEST(TensionSections, BadSectionsNameTheirKeyWithFileAndLine) {
  const std::string base =
      "catenary:\n  anchoring: {extension: 30}\n  sections:\n"
      "    - {start: 0, span_count: 5, overlap: {spans: 3}}\n";
  EXPECT_EQ(yamlErrorOf(base + "    - {start: 120, span_count: 5}\n"), "");
  // Overlap spans that do not coincide in chainage.
  std::string e = yamlErrorOf(base + "    - {start: 150, span_count: 5}\n");
  EXPECT_TRUE(std::regex_search(e, std::regex("case\\.yaml:[0-9]+:[0-9]+: catenary\\.sections"))) << e;
  EXPECT_NE(e.find("catenary.sections"), std::string::npos) << e;
  EXPECT_NE(e.find("coincide"), std::string::npos) << e;
  // A section shorter than its overlap.
  e = yamlErrorOf(base + "    - {start: 120, span_count: 2}\n");
  EXPECT_NE(e.find("shorter than its overlaps"), std::string::npos) << e;
  // Anchors beyond the next support after the overlap, inside the other section's spans.
  e = yamlErrorOf("catenary:\n  anchoring: {extension: 90}\n  sections:\n"
                  "    - {start: 0, span_count: 5, overlap: {spans: 3}}\n    - {start: 120, span_count: 5}\n");
  EXPECT_NE(e.find("anchor"), std::string::npos) << e;
  // The last section cannot overlap a next one.
  e = yamlErrorOf(base + "    - {start: 120, span_count: 5, overlap: {spans: 1}}\n");
  EXPECT_NE(e.find("last section"), std::string::npos) << e;
}
