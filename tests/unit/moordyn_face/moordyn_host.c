/* A host written for MoorDyn v2's C API, as MoorDyn's documentation shows it (create from a
 * deck, read the coupled points' positions, Init, a loop of Step with the fairlead motion at
 * the start of each step, read the line tensions, Close), compiled unchanged against
 * CableDyn's MoorDyn face and linked with libcabledyn. It moves the three fairleads of
 * MoorDyn's OC3-Hywind deck (tests/Mooring/lines.txt) in a surge x0 + A (1 - cos(w t)) and compares
 * the coupled forces and fairlead tensions of every call with those of the C++ core driven
 * the same way (moordyn_face_reference), to 1e-12 relative.
 * usage: moordyn_host <deck> <reference file> */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "MoorDyn2.h"

#define MAX_DOF 64
#define MAX_LINES 16
#define DURATION 10.0
#define DT 0.1
#define AMPLITUDE 2.0
#define PERIOD 10.0

int main(int argc, char **argv) {
  MoorDyn system;
  unsigned int n_dof = 0, n_points = 0, n_lines = 0, i, k;
  double x0[MAX_DOF], x[MAX_DOF], xd[MAX_DOF], f[MAX_DOF], tension[MAX_LINES];
  double t = 0.0, dt = DT, worst = 0.0;
  const double w = 2.0 * acos(-1.0) / PERIOD;
  int status, steps = 0;
  FILE *reference;
  if (argc != 3) {
    fprintf(stderr, "usage: moordyn_host <deck> <reference file>\n");
    return 2;
  }
  system = MoorDyn_Create(argv[1]);
  if (!system) {
    fprintf(stderr, "MoorDyn_Create failed\n");
    return 1;
  }
  MoorDyn_SetVerbosity(system, MOORDYN_WRN_LEVEL);
  status = MoorDyn_NCoupledDOF(system, &n_dof);
  if (status != MOORDYN_SUCCESS || n_dof == 0 || n_dof > MAX_DOF) {
    fprintf(stderr, "unexpected coupled DOF count %u (status %d)\n", n_dof, status);
    return 1;
  }
  /* The coupled points' deck positions are the fairleads' initial positions. */
  MoorDyn_GetNumberPoints(system, &n_points);
  k = 0;
  for (i = 1; i <= n_points; ++i) {
    MoorDynPoint point = MoorDyn_GetPoint(system, i);
    int type = 0;
    MoorDyn_GetPointType(point, &type);
    if (type == -1) {
      MoorDyn_GetPointPos(point, x0 + k);
      k += 3;
    }
  }
  if (k != n_dof) {
    fprintf(stderr, "found %u coupled coordinates, NCoupledDOF says %u\n", k, n_dof);
    return 1;
  }
  for (k = 0; k < n_dof; ++k) {
    x[k] = x0[k] + (k % 3 == 0 ? AMPLITUDE * (1.0 - cos(w * t)) : 0.0);
    xd[k] = k % 3 == 0 ? AMPLITUDE * w * sin(w * t) : 0.0;
  }
  status = MoorDyn_Init(system, x, xd);
  if (status != MOORDYN_SUCCESS) {
    fprintf(stderr, "MoorDyn_Init failed (status %d)\n", status);
    return 1;
  }
  MoorDyn_GetNumberLines(system, &n_lines);
  if (n_lines == 0 || n_lines > MAX_LINES) return 1;

  reference = fopen(argv[2], "r");
  if (!reference) {
    fprintf(stderr, "cannot open the reference %s\n", argv[2]);
    return 1;
  }
  while (t < DURATION - 0.5 * DT) {
    for (k = 0; k < n_dof; ++k) {
      x[k] = x0[k] + (k % 3 == 0 ? AMPLITUDE * (1.0 - cos(w * t)) : 0.0);
      xd[k] = k % 3 == 0 ? AMPLITUDE * w * sin(w * t) : 0.0;
    }
    dt = DT;
    status = MoorDyn_Step(system, x, xd, f, &t, &dt);
    if (status != MOORDYN_SUCCESS) {
      fprintf(stderr, "MoorDyn_Step failed at t = %g (status %d)\n", t, status);
      return 1;
    }
    for (i = 0; i < n_lines; ++i) MoorDyn_GetLineFairTen(MoorDyn_GetLine(system, i + 1), tension + i);
    {
      double expected_t, expected, scale = 0.0;
      double values[MAX_DOF + MAX_LINES];
      unsigned int n_values = n_dof + n_lines;
      if (fscanf(reference, "%lf", &expected_t) != 1) {
        fprintf(stderr, "the reference ends before t = %g\n", t);
        return 1;
      }
      if (expected_t != t) {
        fprintf(stderr, "time %.17g differs from the reference's %.17g\n", t, expected_t);
        return 1;
      }
      for (k = 0; k < n_values; ++k) {
        if (fscanf(reference, "%lf", values + k) != 1) return 1;
        if (fabs(values[k]) > scale) scale = fabs(values[k]);
      }
      for (k = 0; k < n_values; ++k) {
        const double got = k < n_dof ? f[k] : tension[k - n_dof];
        const double error = fabs(got - values[k]) / (fabs(values[k]) > 1e-3 * scale ? fabs(values[k]) : scale);
        if (error > worst) worst = error;
        if (!(error <= 1e-12)) {
          fprintf(stderr, "t = %g, value %u: %.17g differs from the core's %.17g\n", t, k, got, values[k]);
          return 1;
        }
      }
      expected = values[n_dof];
      (void)expected;
    }
    ++steps;
  }
  fclose(reference);
  MoorDyn_Close(system);
  printf("moordyn_host: %d calls of %g s, %u coupled DOF, %u lines; worst relative difference to the core %.3g\n",
         steps, DT, n_dof, n_lines, worst);
  return 0;
}
