#include "serial_vector_ops.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>

#ifdef __FAST_MATH__
#error "serial_vector_ops.cpp must keep SUNDIALS' arithmetic: build it without -ffast-math"
#endif

namespace truckopt {
namespace {

long length(N_Vector v) { return static_cast<long>(NV_LENGTH_S(v)); }
double* data(N_Vector v) { return NV_DATA_S(v); }

// z = a x + b y. SUNDIALS scales the sum or the difference once where a = b or a = -b
// (other than +-1, whose products are exact either way).
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const long n = length(x);
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  const bool unit = a == 1.0 || a == -1.0;
  if (a == b && !unit) {
    for (long i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b && !unit) {
    for (long i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (long i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

// Into another vector SUNDIALS copies for c = 1 and negates for c = -1: the same numbers
// as c x, and the same bits for a NaN too.
void scale(realtype c, N_Vector x, N_Vector z) {
  const long n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  if (z != x && c == 1.0) {
    for (long i = 0; i < n; ++i) zd[i] = xd[i];
  } else if (z != x && c == -1.0) {
    for (long i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    for (long i = 0; i < n; ++i) zd[i] = c * xd[i];
  }
}

void constant(realtype c, N_Vector z) {
  const long n = length(z);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = c;
}

void absolute(N_Vector x, N_Vector z) {
  const long n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = std::abs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const long n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  for (long i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

realtype weighted_square_sum(N_Vector x, N_Vector w) {
  const long n = length(x);
  const double *xd = data(x), *wd = data(w);
  double sum = 0.0;
  for (long i = 0; i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

realtype weighted_rms_norm(N_Vector x, N_Vector w) {
  const double mean = weighted_square_sum(x, w) / static_cast<double>(length(x));
  return mean <= 0.0 ? 0.0 : std::sqrt(mean);
}

}  // namespace

void use_compiled_vector_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvscale = scale;
  ops->nvconst = constant;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwrmsnorm = weighted_rms_norm;
}

}  // namespace truckopt
