#pragma once
// Tractive and braking effort envelopes, running resistance helpers, and the electrical limits
// of the train as a load (shared/reference/traction_power.md §2, §3, §10, §11.3).
//
// Model code without state: whatever changes (the hysteresis memory, the DC-link energy) is
// held by the user (the longitudinal train) and passed in.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "hstsim/core/schema.hpp"

namespace hstsim::traction {

// One piece of an effort envelope, valid for speeds in (previous piece's up_to, up_to]:
// F(v) = a + b·v + c/v.  The §2 CRH380AL table is four such pieces (constant, two lines, a
// hyperbola of constant wheel power).
struct EffortPiece {
  double up_to = 1e30;  // m/s, upper end of the range (last piece: omit; finite so the effective case file reads back)
  double a = 0.0;  // N
  double b = 0.0;  // N*s/m
  double c = 0.0;  // W (F = c/v: constant power)

  template <class V>
  void visit(V& v) {
    v.optional("up_to", up_to, {"m/s", "Upper end of the speed range of this piece (the last piece: unbounded)"}, schema::positive());
    v.optional("a", a, {"N", "Constant term of F = a + b v + c/v"});
    v.optional("b", b, {"N*s/m", "Linear term of F = a + b v + c/v"});
    v.optional("c", c, {"W", "Constant-power term of F = a + b v + c/v"});
  }
};

// Envelope applied piece by piece by speed range — never min() over all pieces (the §2 trap:
// above 62.7 m/s the steep line drops below the hyperbola again, min() gives 172 kN instead of
// 233 kN at 300 km/h).
struct EffortEnvelope {
  std::vector<EffortPiece> pieces;
  double scale = 1.0;  // -, multiplies every piece (e.g. 24/56 motors of the 8-car set from the 16-car curve)

  template <class V>
  void visit(V& v) {
    v.list("pieces", pieces, {"", "Pieces of the envelope by ascending speed range"}, 1, true);
    v.optional("scale", scale, {"-", "Factor on every piece"}, schema::nonNegative());
    bool ascending = true;
    for (std::size_t i = 1; i < pieces.size(); ++i) ascending = ascending && pieces[i].up_to > pieces[i - 1].up_to;
    v.check(ascending, "pieces", "need ascending up_to");
    bool pole = !pieces.empty() && pieces.front().c != 0.0;
    v.check(!pole, "pieces", "the first piece (from standstill) cannot have a c/v term");
  }
  // F (N, >= 0) at speed |v| (m/s), by range.
  double at(double speed) const;
};

// Piecewise-linear factor table f(U) (e.g. I_max/I_rated against the pantograph voltage),
// held constant outside its points.
struct LimitTable {
  std::vector<double> voltage;  // V, ascending
  std::vector<double> factor;   // -, one per voltage

  template <class V>
  void visit(V& v) {
    v.optional("voltage", voltage, {"V", "Pantograph voltages (RMS), ascending"}, schema::positive());
    v.optional("factor", factor, {"-", "Permitted share of the rated current at each voltage"}, schema::fraction());
    bool ok = !voltage.empty() && voltage.size() == factor.size();
    for (std::size_t i = 1; ok && i < voltage.size(); ++i) ok = voltage[i] > voltage[i - 1];
    v.check(ok, "voltage", "needs ascending voltages and one factor per voltage");
  }
  double at(double u) const;
};

// Hysteresis by a play (backlash) operator of width `band` on the voltage the table reads: the
// remembered voltage moves only when the input leaves [memory − band/2, memory + band/2], so a
// falling and a rising voltage give different limits at the same U, and small oscillations of U
// do not chatter the limit. Returns the new memory.
double playOperator(double memory, double input, double band);

// DC-link hold-up time after loss of the input: t = C(U_dc² − U_min²)/(2P) (§11.3).
double dcLinkHoldUp(double capacitance, double voltage, double min_voltage, double power);

}  // namespace hstsim::traction
