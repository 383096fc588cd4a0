// Unit: the batched cos/sin/exp of env/vector_math against std::cos/std::sin/std::exp. The
// vector kernels (libmvec, AVX2) are documented to 4 ulp; the test allows 4 ulp of the result's
// magnitude (cos/sin: of 1), over the phase range of a 3-hour sea, lengths that are and are not
// multiples of the vector width, and arguments that alias the outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "cabledyn_core/env/vector_math.hpp"

namespace cabledyn::env {
namespace {

constexpr double kUlp = std::numeric_limits<double>::epsilon();

TEST(VectorMath, CosSinAgreeWithTheScalarFunctionsToFourUlp) {
  for (std::size_t n : {0u, 1u, 3u, 4u, 7u, 200u, 1027u}) {
    std::vector<double> theta(n), c(n), s(n);
    for (std::size_t i = 0; i < n; ++i) theta[i] = -2.0e4 + 40000.0 * std::sin(0.7 * static_cast<double>(i) + 0.3) * std::cos(1.3 * static_cast<double>(i));
    cos_sin(theta.data(), c.data(), s.data(), n);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(c[i], std::cos(theta[i]), 4.0 * kUlp) << theta[i];
      EXPECT_NEAR(s[i], std::sin(theta[i]), 4.0 * kUlp) << theta[i];
    }
    // theta may be the cosine output (the wave field's use).
    std::vector<double> alias = theta;
    cos_sin(alias.data(), alias.data(), s.data(), n);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(alias[i], c[i]);
  }
}

TEST(VectorMath, ExpAgreesWithTheScalarFunctionToFourUlp) {
  const std::size_t n = 203;
  std::vector<double> x(n), out(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = -700.0 + 3.5 * static_cast<double>(i);  // the depth decay's range
  exp_all(x.data(), out.data(), n);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(out[i], std::exp(x[i]), 4.0 * kUlp * std::exp(x[i])) << x[i];
  exp_all(x.data(), x.data(), n);  // in place
  EXPECT_EQ(x, out);
  // At the bed the decay is e^0 = 1 exactly (u_z = 0 there rests on it).
  double zero = 0.0, one = 0.0;
  exp_all(&zero, &one, 1);
  EXPECT_EQ(one, 1.0);
  std::vector<double> zeros{0.0, -0.0, 0.0, -0.0, -0.0, 0.0, -0.0, 0.0, -0.0};
  exp_all(zeros.data(), zeros.data(), zeros.size());
  for (double value : zeros) EXPECT_EQ(value, 1.0);
}

}  // namespace
}  // namespace cabledyn::env
