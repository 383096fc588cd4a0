/* A C99 host of the installed library: drives the OC3-like example (deck without its
 * motionFile) through 600 s of the example's prescribed surge via the core C ABI and compares
 * the fairlead loads of every step with those the C++ core computed driven the same way
 * (oc3_surge_reference, a file of 9 values per step), to 1e-12 relative.
 * usage: oc3_surge_host <deck> <reference file> */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cabledyn/CableDyn_CAPI.h>

#define N_STEPS 6000
#define DT 0.1
#define N_DOF 18

static const int fairlead_blocks[3] = {1, 3, 5}; /* POINTS 2, 4, 6: the Vessel points */

/* x(t) = A r(t) sin(w t) with the quintic ramp r over the first period (make_motion.py). */
static void surge(double t, double *x, double *v, double *a) {
  const double amplitude = 5.0, period = 12.0, w = 2.0 * acos(-1.0) / period;
  double s = t / period, r = 1.0, dr = 0.0, ddr = 0.0, sn, cs;
  if (s < 0.0) s = 0.0;
  if (s < 1.0) {
    r = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    dr = 30.0 * s * s * (1.0 - s) * (1.0 - s) / period;
    ddr = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (period * period);
  }
  sn = sin(w * t);
  cs = cos(w * t);
  *x = amplitude * r * sn;
  *v = amplitude * (dr * sn + r * w * cs);
  *a = amplitude * (ddr * sn + 2.0 * dr * w * cs - r * w * w * sn);
}

static int fail(void *handle, const char *where, int status) {
  char message[CD_C_MESSAGE_MAX + 1];
  CableDyn_GetLastError(handle, message, (int)sizeof message);
  fprintf(stderr, "%s failed (status %d): %s\n", where, status, message);
  return 1;
}

int main(int argc, char **argv) {
  void *handle = NULL;
  int status = CD_C_OK, n, k, b, c, major, minor, patch, abi;
  double q0[N_DOF], q[N_DOF], v[N_DOF], a[N_DOF], loads[N_DOF];
  double worst = 0.0;
  FILE *reference;
  if (argc != 3) {
    fprintf(stderr, "usage: oc3_surge_host <deck> <reference file>\n");
    return 2;
  }
  CableDyn_GetVersion(&major, &minor, &patch, &abi);
  if (abi != CABLEDYN_CAPI_ABI_VERSION || CableDyn_GetAbiMinor() < 2) {
    fprintf(stderr, "library speaks C ABI %d.%d, this host needs %d.2\n", abi, CableDyn_GetAbiMinor(),
            CABLEDYN_CAPI_ABI_VERSION);
    return 1;
  }
  reference = fopen(argv[2], "r");
  if (reference == NULL) {
    fprintf(stderr, "cannot open %s\n", argv[2]);
    return 1;
  }
  CableDyn_Create(&handle, &status);
  if (status != CD_C_OK) return fail(NULL, "CableDyn_Create", status);
  CableDyn_InitDeck(handle, argv[1], (int)strlen(argv[1]), &status);
  if (status != CD_C_OK) return fail(handle, "CableDyn_InitDeck", status);
  n = CableDyn_NCoupledDOF(handle, &status);
  if (status != CD_C_OK || n != N_DOF) return fail(handle, "CableDyn_NCoupledDOF", status);
  CableDyn_GetCoupledMotion(handle, q0, v, a, n, &status);
  if (status != CD_C_OK) return fail(handle, "CableDyn_GetCoupledMotion", status);
  memcpy(q, q0, sizeof q);

  for (k = 1; k <= N_STEPS; ++k) {
    bool converged = false, stalled = false;
    int iterations = 0;
    double x, vx, ax;
    surge(k * DT, &x, &vx, &ax);
    for (b = 0; b < 3; ++b) {
      q[3 * fairlead_blocks[b]] = q0[3 * fairlead_blocks[b]] + x;
      v[3 * fairlead_blocks[b]] = vx;
      a[3 * fairlead_blocks[b]] = ax;
    }
    CableDyn_Step(handle, DT, q, v, a, n, &converged, &stalled, &iterations, &status);
    if (status != CD_C_OK) return fail(handle, "CableDyn_Step", status);
    if (!converged) fprintf(stderr, "t = %.1f s: step not converged\n", k * DT);
    CableDyn_CalcOutput(handle, loads, n, &status);
    if (status != CD_C_OK) return fail(handle, "CableDyn_CalcOutput", status);
    for (b = 0; b < 3; ++b) {
      double expected[3], scale = 0.0;
      for (c = 0; c < 3; ++c) {
        if (fscanf(reference, "%lf", &expected[c]) != 1) {
          fprintf(stderr, "reference file ends at step %d\n", k);
          return 1;
        }
        if (fabs(expected[c]) > scale) scale = fabs(expected[c]);
      }
      for (c = 0; c < 3; ++c) {
        const double difference = fabs(loads[3 * fairlead_blocks[b] + c] - expected[c]) / scale;
        if (difference > worst) worst = difference;
      }
    }
  }
  fclose(reference);
  CableDyn_Close(&handle, &status);
  printf("oc3 surge host: %d steps of %.1f s, largest relative fairlead-load difference from the core %.3g\n",
         N_STEPS, DT, worst);
  return worst <= 1e-12 ? 0 : 1;
}
