// MoorDyn v1's API (MoorDyn.h) over the v2 face. v1 has no handle: its one system is a
// process-wide pointer by the API's design (the only model-holding global of the library,
// and only for hosts that call these functions), guarded by a mutex.
#include <mutex>

#include "cabledyn/moordyn/MoorDyn.h"
#include "cabledyn/moordyn/MoorDyn2.h"
#include "moordyn_system.hpp"

namespace {

namespace face = cabledyn::moordyn_face;

struct V1 {
  std::mutex mutex;
  MoorDyn system{nullptr};
  bool console_disabled{false};
};

V1& v1() {
  static V1 instance;
  return instance;
}

MoorDyn current() {
  std::lock_guard lock(v1().mutex);
  return v1().system;
}

}  // namespace

extern "C" {

int MoorDynInit(const double x[], const double xd[], const char* infilename) {
  std::lock_guard lock(v1().mutex);
  if (v1().system) MoorDyn_Close(v1().system);
  v1().system = MoorDyn_Create(infilename);
  if (!v1().system) return MOORDYN_INVALID_INPUT;
  if (v1().console_disabled) MoorDyn_SetVerbosity(v1().system, MOORDYN_NO_OUTPUT);
  const int status = MoorDyn_Init(v1().system, x, xd);
  if (status != MOORDYN_SUCCESS) {
    MoorDyn_Close(v1().system);
    v1().system = nullptr;
  }
  return status;
}

int MoorDynStep(const double x[], const double xd[], double f[], double* t, double* dt) {
  return MoorDyn_Step(current(), x, xd, f, t, dt);
}

int MoorDynClose(void) {
  std::lock_guard lock(v1().mutex);
  if (!v1().system) return MOORDYN_SUCCESS;
  const int status = MoorDyn_Close(v1().system);
  v1().system = nullptr;
  return status;
}

int externalWaveKinInit(void) {
  unsigned n = 0;
  const int status = MoorDyn_ExternalWaveKinInit(current(), &n);
  return status == MOORDYN_SUCCESS ? static_cast<int>(n) : status;
}

void getWaveKinCoordinates(double r_out[]) { MoorDyn_ExternalWaveKinGetCoordinates(current(), r_out); }

void setWaveKin(const double U_in[], const double Ud_in[], double t_in) {
  MoorDyn_ExternalWaveKinSet(current(), U_in, Ud_in, t_in);
}

double GetFairTen(int l) {
  MoorDynLine line = MoorDyn_GetLine(current(), static_cast<unsigned>(l < 0 ? 0 : l));
  double tension = -1.0;
  if (!line || MoorDyn_GetLineFairTen(line, &tension) != MOORDYN_SUCCESS) return -1.0;
  return tension;
}

int GetFASTtens(int* numLines, float FairHTen[], float FairVTen[], float AnchHTen[], float AnchVTen[]) {
  return MoorDyn_GetFASTtens(current(), numLines, FairHTen, FairVTen, AnchHTen, AnchVTen);
}

int GetPointPos(int l, double pos[3]) {
  MoorDynPoint point = MoorDyn_GetPoint(current(), static_cast<unsigned>(l < 0 ? 0 : l));
  return point ? MoorDyn_GetPointPos(point, pos) : MOORDYN_INVALID_VALUE;
}

int GetPointForce(int l, double force[3]) {
  MoorDynPoint point = MoorDyn_GetPoint(current(), static_cast<unsigned>(l < 0 ? 0 : l));
  return point ? MoorDyn_GetPointForce(point, force) : MOORDYN_INVALID_VALUE;
}

int GetNodePos(int LineNum, int NodeNum, double pos[3]) {
  MoorDynLine line = MoorDyn_GetLine(current(), static_cast<unsigned>(LineNum < 0 ? 0 : LineNum));
  if (!line || NodeNum < 0) return MOORDYN_INVALID_VALUE;
  return MoorDyn_GetLineNodePos(line, static_cast<unsigned>(NodeNum), pos);
}

void AllOutput(double, double) {}

void SetDisableConsole(int disable) {
  std::lock_guard lock(v1().mutex);
  v1().console_disabled = disable != 0;
  if (v1().system) MoorDyn_SetVerbosity(v1().system, disable ? MOORDYN_NO_OUTPUT : MOORDYN_MSG_LEVEL);
}

}  // extern "C"
