// The serial N_Vector's operations that CVODE spends its time in, compiled here and put in
// place of SUNDIALS' own on a vector (and on the vectors CVODE clones from it).
//
// Debian 12's SUNDIALS 6.4.1 is built without optimisation: its N_VLinearSum_Serial keeps
// every local on the stack, 21 instructions an element, and these operations were 7 % of a
// default curve entry's instructions (bench/README.md, twelfth pass). Each one here does
// the arithmetic of SUNDIALS' own in the same order (N_VLinearSum's cases a = b and a = -b
// as a (x + y) and a (x - y), N_VWrmsNorm's sum term by term), compiled without
// contraction into fused multiply-adds, so the results are bit for bit the same
// (tests/model/integrators/serial_vector_ops_test.cpp compares them with SUNDIALS').
#pragma once

#include <sundials/sundials_nvector.h>

namespace truckopt {

// v must be a serial vector (N_VNew_Serial).
void use_compiled_vector_ops(N_Vector v);

}  // namespace truckopt
