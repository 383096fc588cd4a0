// cos, sin and exp of many arguments at once: the inner loops of the linear wave field, where
// a JONSWAP sea of 200 components costs one sin/cos and one exp per component and sample, and
// a bending cable samples thousands of points per Newton iteration (85 % of a lazy-wave run in
// irregular waves was spent there). On x86-64 with glibc's libmvec and a CPU with AVX2 the
// arguments go four at a time through libmvec's vector kernels; otherwise through std::cos,
// std::sin and std::exp. The vector kernels agree with the scalar ones to a few ulp (glibc
// documents at most 4 ulp; 3.3e-16 measured on [-5e3, 5e3]), so results may differ from a
// scalar build in the last bits, never more.
#pragma once

#include <cstddef>

namespace cabledyn::env {

/// c[i] = cos(theta[i]), s[i] = sin(theta[i]) for i < n. theta may alias c or s.
void cos_sin(const double* theta, double* c, double* s, std::size_t n) noexcept;

/// out[i] = exp(x[i]) for i < n. x may alias out.
void exp_all(const double* x, double* out, std::size_t n) noexcept;

/// True when the vector kernels are in use (libmvec linked and the CPU has AVX2).
bool vector_math_active() noexcept;

}  // namespace cabledyn::env
