/* A MoorDyn v2 host of a Coupled body, compiled unchanged against CableDyn's MoorDyn face: it
 * creates MoorDyn's example/body.txt (OC3-Hywind, one Coupled body carrying the fairleads),
 * reads the body's initial state with MoorDyn_GetBodyState, Inits with it and moves the body
 * in heave and yaw for 20 calls of 0.1 s, as MoorDyn's documentation drives a body. Every call
 * it checks that f equals MoorDyn_GetBodyForce, that the body answers x + xd dt, and at the end
 * that each fairlead sits at r + Rz(yaw) p (closed form; the body neither rolls nor pitches).
 * usage: moordyn_body_host <body.txt> */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "MoorDyn2.h"

#define CALLS 20
#define DT 0.1

static const double kOffsets[3][3] = {{5.2, 0.0, 0.0}, {-2.6, 4.5, 0.0}, {-2.6, -4.5, 0.0}};

static void motion(double t, const double r0[6], double x[6], double xd[6]) {
  const double w = 2.0 * acos(-1.0) / 5.0;
  memcpy(x, r0, 6 * sizeof(double));
  memset(xd, 0, 6 * sizeof(double));
  x[2] += 0.8 * sin(w * t);
  xd[2] = 0.8 * w * cos(w * t);
  x[5] += 0.1 * sin(w * t);
  xd[5] = 0.1 * w * cos(w * t);
}

int main(int argc, char **argv) {
  MoorDyn system;
  MoorDynBody body;
  unsigned int n_dof = 0, n_bodies = 0, k;
  double r0[6], rd0[6], x[6], xd[6], f[6], from_getter[6], r[6], rd[6], t = 0.0, dt;
  int call, c, failures = 0;
  if (argc != 2) {
    fprintf(stderr, "usage: moordyn_body_host <body.txt>\n");
    return 2;
  }
  system = MoorDyn_Create(argv[1]);
  if (!system) return 1;
  MoorDyn_SetVerbosity(system, MOORDYN_WRN_LEVEL);
  if (MoorDyn_NCoupledDOF(system, &n_dof) != MOORDYN_SUCCESS || n_dof != 6 ||
      MoorDyn_GetNumberBodies(system, &n_bodies) != MOORDYN_SUCCESS || n_bodies != 1) {
    fprintf(stderr, "expected 6 coupled DOFs and 1 body, found %u and %u\n", n_dof, n_bodies);
    return 1;
  }
  body = MoorDyn_GetBody(system, 1);
  if (!body || MoorDyn_GetBodyState(body, r0, rd0) != MOORDYN_SUCCESS) return 1;
  motion(0.0, r0, x, xd);
  if (MoorDyn_Init(system, x, xd) != MOORDYN_SUCCESS) return 1;
  for (call = 0; call < CALLS; ++call) {
    motion(t, r0, x, xd);
    dt = DT;
    if (MoorDyn_Step(system, x, xd, f, &t, &dt) != MOORDYN_SUCCESS) return 1;
    if (MoorDyn_GetBodyForce(body, from_getter) != MOORDYN_SUCCESS || MoorDyn_GetBodyState(body, r, rd)) return 1;
    for (c = 0; c < 6; ++c) {
      if (f[c] != from_getter[c]) ++failures;
      if (rd[c] != xd[c]) ++failures;
    }
    for (c = 0; c < 3; ++c)
      if (fabs(r[c] - (x[c] + xd[c] * DT)) > 1e-12) ++failures;
    if (fabs(r[5] - (x[5] + xd[5] * DT)) > 1e-12) ++failures;
  }
  for (k = 0; k < 3; ++k) {
    double pos[3];
    const double yaw = r[5], *p = kOffsets[k];
    const double expected[3] = {r[0] + cos(yaw) * p[0] - sin(yaw) * p[1], r[1] + sin(yaw) * p[0] + cos(yaw) * p[1],
                                r[2] + p[2]};
    if (MoorDyn_GetPointPos(MoorDyn_GetPoint(system, 4 + k), pos) != MOORDYN_SUCCESS) return 1;
    for (c = 0; c < 3; ++c)
      if (fabs(pos[c] - expected[c]) > 1e-12) ++failures;
  }
  printf("body host: %d calls to t = %.2f s, body force (%.6e, %.6e, %.6e) N, moment z %.6e N m, %d failures\n", CALLS,
         t, f[0], f[1], f[2], f[5], failures);
  MoorDyn_Close(system);
  return failures == 0 ? 0 : 1;
}
