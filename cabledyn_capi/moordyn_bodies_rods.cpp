// The MoorDyn face's rod and body getters (Rod.h, Body.h).
#include <string>

#include "moordyn_objects.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;
using namespace cabledyn::moordyn_face::objects;

// Bodies and rods: no handle exists, so every call meets a handle that is not one.
int no_such_object(const char* function, const char* what) {
  return face::refuse(nullptr, function, std::string("not a ") + what + " handle: this build has no " + what +
                                             "s (a deck with them is refused)",
                      MOORDYN_INVALID_VALUE);
}

}  // namespace

extern "C" {

// ---- rods and bodies: never obtained in this build ----
int MoorDyn_GetRodID(MoorDynRod, int*) { return no_such_object("MoorDyn_GetRodID", "rod"); }
int MoorDyn_GetRodType(MoorDynRod, int*) { return no_such_object("MoorDyn_GetRodType", "rod"); }
int MoorDyn_GetRodForce(MoorDynRod, double[6]) { return no_such_object("MoorDyn_GetRodForce", "rod"); }
int MoorDyn_GetRodM(MoorDynRod, double[6][6]) { return no_such_object("MoorDyn_GetRodM", "rod"); }
int MoorDyn_GetRodN(MoorDynRod, unsigned int*) { return no_such_object("MoorDyn_GetRodN", "rod"); }
int MoorDyn_GetRodNumberNodes(MoorDynRod, unsigned int*) { return no_such_object("MoorDyn_GetRodNumberNodes", "rod"); }
int MoorDyn_GetRodNodePos(MoorDynRod, unsigned int, double[3]) { return no_such_object("MoorDyn_GetRodNodePos", "rod"); }
int MoorDyn_GetRodNodeVel(MoorDynRod, unsigned int, double[3]) { return no_such_object("MoorDyn_GetRodNodeVel", "rod"); }
int MoorDyn_SaveRodVTK(MoorDynRod, const char*) { return no_such_object("MoorDyn_SaveRodVTK", "rod"); }

int MoorDyn_GetBodyID(MoorDynBody, int*) { return no_such_object("MoorDyn_GetBodyID", "body"); }
int MoorDyn_GetBodyType(MoorDynBody, int*) { return no_such_object("MoorDyn_GetBodyType", "body"); }
int MoorDyn_GetBodyState(MoorDynBody, double[6], double[6]) { return no_such_object("MoorDyn_GetBodyState", "body"); }
int MoorDyn_GetBodyPos(MoorDynBody, double[3]) { return no_such_object("MoorDyn_GetBodyPos", "body"); }
int MoorDyn_GetBodyAngle(MoorDynBody, double[3]) { return no_such_object("MoorDyn_GetBodyAngle", "body"); }
int MoorDyn_GetBodyVel(MoorDynBody, double[3]) { return no_such_object("MoorDyn_GetBodyVel", "body"); }
int MoorDyn_GetBodyAngVel(MoorDynBody, double[3]) { return no_such_object("MoorDyn_GetBodyAngVel", "body"); }
int MoorDyn_GetBodyForce(MoorDynBody, double[6]) { return no_such_object("MoorDyn_GetBodyForce", "body"); }
int MoorDyn_GetBodyM(MoorDynBody, double[6][6]) { return no_such_object("MoorDyn_GetBodyM", "body"); }
int MoorDyn_SaveBodyVTK(MoorDynBody, const char*) { return no_such_object("MoorDyn_SaveBodyVTK", "body"); }

}  // extern "C"
