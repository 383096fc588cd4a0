// Readers of the MoorDyn face's node getters as Eigen values, status checked: for the checks
// built beside the C++ core (cabledyn_moordyn_face_core_checks), which have Eigen; the face's
// own tests stay plain C API consumers.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "cabledyn/moordyn/MoorDyn2.h"

namespace cabledyn::moordyn_test {

/// A node vector getter's value (MoorDyn_GetLineNodePos, ...), with its status checked.
using NodeGetter = int (*)(MoorDynLine, unsigned, double*);
inline Eigen::Vector3d get3(NodeGetter getter, MoorDynLine line, unsigned i) {
  double v[3] = {NAN, NAN, NAN};
  EXPECT_EQ(getter(line, i, v), MOORDYN_SUCCESS) << "node " << i;
  return {v[0], v[1], v[2]};
}
/// MoorDyn_GetLineNodeM, with its status checked.
inline Eigen::Matrix3d node_mass(MoorDynLine line, unsigned i) {
  double m[3][3];
  EXPECT_EQ(MoorDyn_GetLineNodeM(line, i, m), MOORDYN_SUCCESS) << "node " << i;
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m[r][c];
  return out;
}

}  // namespace cabledyn::moordyn_test
