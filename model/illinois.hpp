// A root of a continuous f inside a bracket, by regula falsi in the Illinois form: the end
// kept twice running has its value halved, so the bracket shrinks from both sides
// (superlinear, never leaving it; safe where f kinks). Used for the linear critical speed
// (analysis/stability.cpp) and the Hertz ellipse (contact/hertz.cpp).
#pragma once

#include <cmath>

namespace truckopt {

struct Bracket {
  double lo, hi;  // lo == hi: f vanished there
};

// f(lo) = f_lo and f(hi) = f_hi of opposite signs. Ends when the bracket is at most
// `width` wide, when |f| <= `value` at a trial (the bracket collapses onto it), or after
// `passes` trials.
template <class F>
Bracket illinois(F&& f, double lo, double hi, double f_lo, double f_hi, double width, double value, int passes) {
  int replaced = 0;  // +1: hi replaced last, -1: lo
  for (int pass = 0; pass < passes && hi - lo > width; ++pass) {
    double x = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    const double fx = f(x);
    if (std::abs(fx) <= value) return {x, x};
    if ((fx > 0.0) == (f_lo > 0.0)) {
      lo = x;
      f_lo = fx;
      if (replaced == -1) f_hi *= 0.5;
      replaced = -1;
    } else {
      hi = x;
      f_hi = fx;
      if (replaced == 1) f_lo *= 0.5;
      replaced = 1;
    }
  }
  return {lo, hi};
}

}  // namespace truckopt
