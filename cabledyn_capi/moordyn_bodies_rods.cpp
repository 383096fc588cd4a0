// The MoorDyn face's body counts, handles and getters (Body.h) over its Coupled bodies
// (System::coupled_bodies, moordyn_coupled_layout.cpp), and the rod getters (Rod.h), which no
// handle reaches (a deck with rods is refused).
#include <string>
#include <vector>

#include "cabledyn_core/math/band_matrix.hpp"
#include "cabledyn_core/math/euler_angles.hpp"
#include "cabledyn_core/math/rotation.hpp"
#include "moordyn_objects.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::CoupledBody;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using namespace cabledyn::moordyn_face::objects;

// Rods: no handle exists, so every call meets a handle that is not one.
int no_such_object(const char* function, const char* what) {
  return face::refuse(nullptr, function, std::string("not a ") + what + " handle: this build has no " + what +
                                             "s (a deck with them is refused)",
                      MOORDYN_INVALID_VALUE);
}

template <class Body>
int body_call(MoorDynBody b, const char* function, Body&& body) {
  return face::object_entry(b, Kind::kBody, function,
                            [&](System& s, int index) { return body(s, s.coupled_bodies[static_cast<std::size_t>(index)]); });
}

// MoorDyn's angles of the body's attitude: it keeps a quaternion and answers its XYZ Euler
// angles (rx, rz in [-pi, pi], ry in [-pi/2, pi/2]), not the angles the host integrated.
Eigen::Vector3d canonical_angles(const CoupledBody& body) {
  const Eigen::Matrix3d R =
      cabledyn::math::rigid6_rotation(cabledyn::math::Rigid6Angles{body.x[3], body.x[4], body.x[5]});
  const cabledyn::math::Rigid6Angles angles = cabledyn::math::rigid6_angles_from_rotation(R);
  return {angles.rx, angles.ry, angles.rz};
}

// The mass the lines' end nodes put on the body, about its reference point in global axes:
// sum over the EI = 0 line ends on its points of [I; hat(a_r)] M_rc [I, -hat(a_c)], with M_rc
// the end-node blocks of the line's mass matrix (structural and added mass, at the committed
// configuration) and a the points' arms. This is the inertia whose -M a the body's force
// already holds (the lines' end reactions include it). Bending cables are left out: their
// coupled force carries no end inertia either.
Eigen::Matrix<double, 6, 6> end_mass(System& s, const CoupledBody& body) {
  const cabledyn::model::Model& model = s.model();
  Eigen::Matrix<double, 6, 6> out = Eigen::Matrix<double, 6, 6>::Zero();
  const auto on_body = [&](int point) {
    for (const int k : body.points)
      if (k == point) return true;
    return false;
  };
  const Eigen::Vector3d reference = body.x.head<3>();
  for (std::size_t k = 0; k < model.lines().size(); ++k) {
    const cabledyn::model::LineSpec& spec = model.spec().lines[k];
    const int ends[2] = {model.point_index(spec.end_a_point), model.point_index(spec.end_b_point)};
    if (!on_body(ends[0]) && !on_body(ends[1])) continue;
    const cabledyn::line::TensionLine& line = *model.lines()[k].line;
    const Eigen::VectorXd& q = model.lines()[k].state->q;
    std::vector<cabledyn::env::FluidSample> samples(static_cast<std::size_t>(line.node_count()));
    if (model.dynamic_fluid() != nullptr) line.sample_fluid(*model.dynamic_fluid(), q, model.time(), samples);
    const std::vector<int> all = line.all_dofs_map();
    const int width = line.bandwidth(all), n = line.dof_count();
    cabledyn::math::BandMatrix mass(n, width, width);
    line.assemble_mass(q, samples, true, mass, all);
    const int first[2] = {0, n - 3};
    for (int r = 0; r < 2; ++r) {
      if (!on_body(ends[r])) continue;
      const Eigen::Vector3d arm_r = model.points()[ends[r]].motion.position - reference;
      Eigen::Matrix<double, 6, 3> to_load;
      to_load << Eigen::Matrix3d::Identity(), cabledyn::math::hat(arm_r);
      for (int c = 0; c < 2; ++c) {
        if (!on_body(ends[c])) continue;
        const Eigen::Vector3d arm_c = model.points()[ends[c]].motion.position - reference;
        Eigen::Matrix<double, 3, 6> from_motion;
        from_motion << Eigen::Matrix3d::Identity(), -cabledyn::math::hat(arm_c);
        Eigen::Matrix3d block;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) {
            const int row = first[r] + i, col = first[c] + j;
            block(i, j) = mass.in_band(row, col) ? mass.get(row, col) : 0.0;
          }
        out += to_load * block * from_motion;
      }
    }
  }
  return out;
}

}  // namespace

extern "C" {

// ---- counts and handles ----
int MoorDyn_GetNumberBodies(MoorDyn system, unsigned int* n) {
  return face::system_entry(system, "MoorDyn_GetNumberBodies", [&](System& s) {
    face::require_pointer(n, "MoorDyn_GetNumberBodies", "n");
    *n = static_cast<unsigned>(s.bodies.size());
    return MOORDYN_SUCCESS;
  });
}
MoorDynBody MoorDyn_GetBody(MoorDyn system, unsigned int b) {
  const char* const function = "MoorDyn_GetBody";
  MoorDynBody found = nullptr;
  face::system_entry(system, function, [&](System& s) {
    if (b < 1 || b > s.bodies.size())
      return face::refuse(&s, function, "there is no body " + std::to_string(b) + " (1-based; the system has " +
                                            std::to_string(s.bodies.size()) + ")",
                          MOORDYN_INVALID_VALUE);
    found = reinterpret_cast<MoorDynBody>(&s.bodies[b - 1]);
    return MOORDYN_SUCCESS;
  });
  return found;
}

// ---- body getters ----
int MoorDyn_GetBodyID(MoorDynBody b, int* id) {
  return body_call(b, "MoorDyn_GetBodyID", [&](System&, const CoupledBody& body) {
    face::require_pointer(id, "MoorDyn_GetBodyID", "id");
    *id = body.id;
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetBodyType(MoorDynBody b, int* t) {
  return body_call(b, "MoorDyn_GetBodyType", [&](System&, const CoupledBody&) {
    face::require_pointer(t, "MoorDyn_GetBodyType", "t");
    *t = -1;  // MoorDyn's Body::COUPLED: the only kind the face builds
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetBodyState(MoorDynBody b, double r[6], double rd[6]) {
  return body_call(b, "MoorDyn_GetBodyState", [&](System&, const CoupledBody& body) {
    face::require_pointer(r, "MoorDyn_GetBodyState", "r");
    face::require_pointer(rd, "MoorDyn_GetBodyState", "rd");
    write3(body.x.head<3>(), r);
    write3(canonical_angles(body), r + 3);
    for (int c = 0; c < 6; ++c) rd[c] = body.xd[c];
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetBodyPos(MoorDynBody b, double r[3]) {
  return body_call(b, "MoorDyn_GetBodyPos", [&](System&, const CoupledBody& body) {
    face::require_pointer(r, "MoorDyn_GetBodyPos", "r");
    write3(body.x.head<3>(), r);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetBodyAngle(MoorDynBody b, double r[3]) {
  return body_call(b, "MoorDyn_GetBodyAngle", [&](System&, const CoupledBody& body) {
    face::require_pointer(r, "MoorDyn_GetBodyAngle", "r");
    write3(canonical_angles(body), r);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetBodyVel(MoorDynBody b, double rd[3]) {
  return body_call(b, "MoorDyn_GetBodyVel", [&](System&, const CoupledBody& body) {
    face::require_pointer(rd, "MoorDyn_GetBodyVel", "rd");
    write3(body.xd.head<3>(), rd);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetBodyAngVel(MoorDynBody b, double rd[3]) {
  return body_call(b, "MoorDyn_GetBodyAngVel", [&](System&, const CoupledBody& body) {
    face::require_pointer(rd, "MoorDyn_GetBodyAngVel", "rd");
    write3(body.xd.tail<3>(), rd);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetBodyForce(MoorDynBody b, double f[6]) {
  const char* const function = "MoorDyn_GetBodyForce";
  return face::object_entry(b, Kind::kBody, function, [&](System& s, int index) {
    face::require_pointer(f, function, "f");
    face::require_initialized(s, function);
    const CoupledBody::Vector6d loads = face::body_loads(s, static_cast<std::size_t>(index));
    for (int c = 0; c < 6; ++c) f[c] = loads[c];
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_GetBodyM(MoorDynBody b, double m[6][6]) {
  const char* const function = "MoorDyn_GetBodyM";
  return body_call(b, function, [&](System& s, const CoupledBody& body) {
    face::require_pointer(m, function, "m");
    face::require_initialized(s, function);
    const Eigen::Matrix<double, 6, 6> mass = end_mass(s, body);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) m[i][j] = mass(i, j);
    return MOORDYN_SUCCESS;
  });
}
int MoorDyn_SaveBodyVTK(MoorDynBody b, const char* filename) {
  (void)filename;
  return not_built(b, Kind::kBody, "MoorDyn_SaveBodyVTK", "VTK output");
}

// ---- rods: never obtained in this build ----
int MoorDyn_GetRodID(MoorDynRod, int*) { return no_such_object("MoorDyn_GetRodID", "rod"); }
int MoorDyn_GetRodType(MoorDynRod, int*) { return no_such_object("MoorDyn_GetRodType", "rod"); }
int MoorDyn_GetRodForce(MoorDynRod, double[6]) { return no_such_object("MoorDyn_GetRodForce", "rod"); }
int MoorDyn_GetRodM(MoorDynRod, double[6][6]) { return no_such_object("MoorDyn_GetRodM", "rod"); }
int MoorDyn_GetRodN(MoorDynRod, unsigned int*) { return no_such_object("MoorDyn_GetRodN", "rod"); }
int MoorDyn_GetRodNumberNodes(MoorDynRod, unsigned int*) { return no_such_object("MoorDyn_GetRodNumberNodes", "rod"); }
int MoorDyn_GetRodNodePos(MoorDynRod, unsigned int, double[3]) { return no_such_object("MoorDyn_GetRodNodePos", "rod"); }
int MoorDyn_GetRodNodeVel(MoorDynRod, unsigned int, double[3]) { return no_such_object("MoorDyn_GetRodNodeVel", "rod"); }
int MoorDyn_SaveRodVTK(MoorDynRod, const char*) { return no_such_object("MoorDyn_SaveRodVTK", "rod"); }

}  // extern "C"
