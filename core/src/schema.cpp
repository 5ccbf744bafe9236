#include "hstsim/core/schema.hpp"

#include <cstdio>

namespace hstsim::schema {

namespace {
std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", x);
  return b;
}
}  // namespace

std::string Range::describe() const {
  const bool has_lo = !std::isinf(lo);
  const bool has_hi = !std::isinf(hi);
  if (has_lo && has_hi) {
    return std::string("must be in ") + (lo_open ? "(" : "[") + num(lo) + ", " + num(hi) + (hi_open ? ")" : "]");
  }
  if (has_lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + num(lo);
  if (has_hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + num(hi);
  return "must be a finite number";
}

}  // namespace hstsim::schema
