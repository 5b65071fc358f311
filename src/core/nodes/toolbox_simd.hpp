// SIMD row kernels shared by toolbox nodes (Highway, runtime dispatch; implemented in filters_blur.cpp).
// Every target gives bit-identical results (separate Mul/Add/Div/Sqrt, no MulAdd, lanes independent).
#pragma once

namespace orogen::nodes::toolbox {

// out[x] = atan(sqrt(s[x])) in degrees for s[x] >= 0, x in [0, n); |error| < 0.001 degrees.
void atanDegreesOfSqrt(const float* s, float* out, int n);

}  // namespace orogen::nodes::toolbox
