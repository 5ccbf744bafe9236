#pragma once
// Faster serial N_Vector kernels installed into SUNDIALS' serial vectors. Debian's build of
// the serial vector operations runs 3–12× slower than a plain loop (measured: a weighted RMS
// norm of 2200 entries takes 15 µs against 1.3 µs), and they are a large share of each
// integrator step. The replacements are plain sequential loops: the summation order is
// fixed, so results stay bitwise reproducible. Clones inherit the operations.
#include <nvector/nvector_serial.h>

namespace hstsim::detail {

void installFastSerialOps(N_Vector v);

}  // namespace hstsim::detail
