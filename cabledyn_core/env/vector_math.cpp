#include "cabledyn_core/env/vector_math.hpp"

#include <cmath>

#if defined(CABLEDYN_HAVE_LIBMVEC) && defined(__x86_64__)
#include <immintrin.h>

// libmvec's 4-wide AVX2 variants (the vector-function ABI names glibc exports).
extern "C" __m256d _ZGVdN4v_cos(__m256d);
extern "C" __m256d _ZGVdN4v_sin(__m256d);
extern "C" __m256d _ZGVdN4v_exp(__m256d);
#define CABLEDYN_VECTOR_MATH 1
#endif

namespace cabledyn::env {
namespace {

void cos_sin_scalar(const double* theta, double* c, double* s, std::size_t first, std::size_t n) noexcept {
  for (std::size_t i = first; i < n; ++i) {
    const double angle = theta[i];  // read before c or s (which may alias theta) is written
    c[i] = std::cos(angle);
    s[i] = std::sin(angle);
  }
}

void exp_scalar(const double* x, double* out, std::size_t first, std::size_t n) noexcept {
  for (std::size_t i = first; i < n; ++i) out[i] = std::exp(x[i]);
}

#ifdef CABLEDYN_VECTOR_MATH
// Checked once: the AVX2 kernels may only run on a CPU that has AVX2.
const bool kAvx2 = __builtin_cpu_supports("avx2");

__attribute__((target("avx2"))) std::size_t cos_sin_avx2(const double* theta, double* c, double* s,
                                                         std::size_t n) noexcept {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d angle = _mm256_loadu_pd(theta + i);
    const __m256d cosine = _ZGVdN4v_cos(angle);
    const __m256d sine = _ZGVdN4v_sin(angle);
    _mm256_storeu_pd(c + i, cosine);
    _mm256_storeu_pd(s + i, sine);
  }
  return i;
}

__attribute__((target("avx2"))) std::size_t exp_avx2(const double* x, double* out, std::size_t n) noexcept {
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) _mm256_storeu_pd(out + i, _ZGVdN4v_exp(_mm256_loadu_pd(x + i)));
  return i;
}
#endif

}  // namespace

void cos_sin(const double* theta, double* c, double* s, std::size_t n) noexcept {
  std::size_t done = 0;
#ifdef CABLEDYN_VECTOR_MATH
  if (kAvx2) done = cos_sin_avx2(theta, c, s, n);
#endif
  cos_sin_scalar(theta, c, s, done, n);
}

void exp_all(const double* x, double* out, std::size_t n) noexcept {
  std::size_t done = 0;
#ifdef CABLEDYN_VECTOR_MATH
  if (kAvx2) done = exp_avx2(x, out, n);
#endif
  exp_scalar(x, out, done, n);
}

bool vector_math_active() noexcept {
#ifdef CABLEDYN_VECTOR_MATH
  return kAvx2;
#else
  return false;
#endif
}

}  // namespace cabledyn::env
