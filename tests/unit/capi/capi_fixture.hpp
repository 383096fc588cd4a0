// Shared pieces of the C ABI tests: the OC3-like example deck as a host runs it (its
// motionFile removed: the host prescribes the surge), the example's surge motion (the formula
// of examples/oc3_spar_surge/make_motion.py) and a handle that closes itself.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cabledyn/CableDyn_CAPI.h"

namespace cabledyn::capi_test {

inline const std::string kOc3HostDeck = CABLEDYN_OC3_HOST_DECK;
inline const std::string kSingleCatenaryDeck = CABLEDYN_SINGLE_CATENARY_DECK;

/// Surge x(t) = A r(t) sin(w t) with the quintic ramp r over the first period, and its
/// first two derivatives (make_motion.py).
struct Surge {
  double x, v, a;
};
inline Surge oc3_surge(double t) {
  const double amplitude = 5.0, period = 12.0, w = 2.0 * M_PI / period;
  const double s = std::min(std::max(t / period, 0.0), 1.0);
  double r = 1.0, dr = 0.0, ddr = 0.0;
  if (s < 1.0) {
    r = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    dr = 30.0 * s * s * (1.0 - s) * (1.0 - s) / period;
    ddr = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (period * period);
  }
  const double sn = std::sin(w * t), cs = std::cos(w * t);
  return {amplitude * r * sn, amplitude * (dr * sn + r * w * cs),
          amplitude * (ddr * sn + 2.0 * dr * w * cs - r * w * w * sn)};
}

/// The handle's checkpoint record (CableDyn_CheckpointSize, then CableDyn_Checkpoint).
inline std::vector<unsigned char> checkpoint(void* handle) {
  int64_t size = 0;
  int status = -1;
  CableDyn_CheckpointSize(handle, &size, &status);
  EXPECT_EQ(status, CD_C_OK);
  std::vector<unsigned char> record(static_cast<std::size_t>(size));
  CableDyn_Checkpoint(handle, record.data(), size, &status);
  EXPECT_EQ(status, CD_C_OK);
  return record;
}

class HandleGuard {
 public:
  HandleGuard() {
    int status = -1;
    CableDyn_Create(&handle_, &status);
    EXPECT_EQ(status, CD_C_OK);
  }
  ~HandleGuard() {
    int status = -1;
    CableDyn_Close(&handle_, &status);
  }
  HandleGuard(const HandleGuard&) = delete;
  HandleGuard& operator=(const HandleGuard&) = delete;
  void* get() const { return handle_; }
  std::string last_error() const {
    char text[CD_C_MESSAGE_MAX + 1];
    CableDyn_GetLastError(handle_, text, static_cast<int>(sizeof text));
    return text;
  }

 private:
  void* handle_{nullptr};
};

/// A host's coupled vectors seeded from CableDyn_GetCoupledMotion: q0 the initial positions,
/// q, v, a what the host sends (q = q0 at rest until a derived host moves them).
struct CoupledVectors {
  std::vector<double> q0, q, v, a;
  explicit CoupledVectors(void* handle) {
    int status = -1;
    const int n = CableDyn_NCoupledDOF(handle, &status);
    q0.assign(n, 0.0);
    v.assign(n, 0.0);
    a.assign(n, 0.0);
    CableDyn_GetCoupledMotion(handle, q0.data(), v.data(), a.data(), n, &status);
    q = q0;
  }
};

/// The host's coupled vectors of the OC3 example: the deck's blocks (anchors held) with the
/// Vessel blocks (points 2, 4, 6: blocks 1, 3, 5) surged by x(t).
struct Oc3Host : CoupledVectors {
  using CoupledVectors::CoupledVectors;
  void at(double t) {
    const Surge s = oc3_surge(t);
    for (int block : {1, 3, 5}) {
      q[3 * block] = q0[3 * block] + s.x;
      v[3 * block] = s.v;
      a[3 * block] = s.a;
    }
  }
  int n() const { return static_cast<int>(q.size()); }
};

/// Initialises handle from a deck; fails the test with the last error otherwise.
inline void init_deck(void* handle, const std::string& path) {
  int status = -1;
  CableDyn_InitDeck(handle, path.c_str(), static_cast<int>(path.size()), &status);
  char text[CD_C_MESSAGE_MAX + 1];
  CableDyn_GetLastError(handle, text, static_cast<int>(sizeof text));
  ASSERT_EQ(status, CD_C_OK) << text;
}

/// Steps the OC3 host from step first to last (1-based, dt each), appending the loads after
/// each step to loads.
inline void run_oc3(void* handle, Oc3Host& host, int first, int last, double dt, std::vector<double>& loads) {
  std::vector<double> step_loads(host.q.size());
  for (int k = first; k <= last; ++k) {
    host.at(k * dt);
    bool converged = false, stalled = false;
    int iterations = 0, status = -1;
    CableDyn_Step(handle, dt, host.q.data(), host.v.data(), host.a.data(), host.n(), &converged, &stalled,
                  &iterations, &status);
    ASSERT_EQ(status, CD_C_OK);
    ASSERT_TRUE(converged) << "step " << k;
    CableDyn_CalcOutput(handle, step_loads.data(), host.n(), &status);
    ASSERT_EQ(status, CD_C_OK);
    loads.insert(loads.end(), step_loads.begin(), step_loads.end());
  }
}

}  // namespace cabledyn::capi_test
