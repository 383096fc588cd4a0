/* The OpenFAST MoorDyn C-binding face (MD_C_*) from a C99 host, replaying the sequence of
 * OpenFAST's drivers: MD_C_Init; MD_C_CalcOutput at t0; then per step MD_C_UpdateStates
 * (t -> t + dt) with a predictor, the same step repeated with corrected inputs, and
 * MD_C_CalcOutput. The independent path is the core C ABI (CableDyn_*) driven with the same
 * motion: its point loads are summed, and their moment about the node taken, here in C.
 *
 * usage: md_c_face_test <case> <host deck> <example deck with its motionFile>
 * cases: surge_matches_core_abi, rotation_matches_core_abi, correction_is_bit_identical,
 *        interp_orders, deck_path_and_text, soft_nonconvergence_warns, bad_calls */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cabledyn/CableDyn_CAPI.h>
#include <cabledyn/moordyn/MoorDyn_C.h>

#define DT 0.1
#define N_DOF 18
#define N_CHANNELS 6
#define MAX_STEPS 400

static const int vessel_blocks[3] = {1, 3, 5}; /* POINTS 2, 4, 6 of the example */
static const char *channel_tokens[N_CHANNELS] = {"FairTen1", "FairTen2", "FairTen3",
                                                 "AnchTen1", "FairIncl1", "Point2Fx"};
static int failures = 0;

#define CHECK(condition, ...)                                  \
  do {                                                         \
    if (!(condition)) {                                        \
      fprintf(stderr, "%s:%d: check failed: ", __FILE__, __LINE__); \
      fprintf(stderr, __VA_ARGS__);                            \
      fprintf(stderr, "\n");                                   \
      ++failures;                                              \
    }                                                          \
  } while (0)

/* ---- the deck -------------------------------------------------------------------------- */

static char *read_file(const char *path, int *length) {
  FILE *file = fopen(path, "rb");
  char *text;
  long n;
  if (file == NULL) {
    fprintf(stderr, "cannot open %s\n", path);
    exit(2);
  }
  fseek(file, 0, SEEK_END);
  n = ftell(file);
  fseek(file, 0, SEEK_SET);
  text = malloc((size_t)n + 1);
  if (text == NULL || fread(text, 1, (size_t)n, file) != (size_t)n) exit(2);
  text[n] = '\0';
  fclose(file);
  *length = (int)n;
  return text;
}

/* The deck as the Python layer passes it: its lines joined by NUL characters. */
static char *nul_separated(const char *text, int *length) {
  char *out = malloc(strlen(text) + 1);
  size_t i, n = strlen(text);
  if (out == NULL) exit(2);
  for (i = 0; i < n; ++i) out[i] = text[i] == '\n' ? '\0' : text[i];
  out[n] = '\0';
  *length = (int)n;
  return out;
}

/* ---- motion ---------------------------------------------------------------------------- */

/* The example's surge: x(t) = A r(t) sin(w t) with a quintic ramp over the first period. */
static void surge(double t, double *x, double *v, double *a) {
  const double amplitude = 5.0, period = 12.0, w = 2.0 * acos(-1.0) / period;
  double s = t / period, r = 1.0, dr = 0.0, ddr = 0.0, sn, cs;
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

/* The node's float arrays at time t: surge (and, with rotate, a pitch swing of 2 deg about
 * the initial pose, whose angular velocity is pitch' Rz(yaw) e_y since roll and yaw hold). */
typedef struct {
  float position[6], velocity[6], acceleration[6];
} NodeInput;

static const float kPtfmInit[6] = {1.5f, -0.75f, 0.25f, 0.01f, -0.02f, 0.05f};

static NodeInput node_input(double t, bool rotate, double error) {
  NodeInput in;
  double x, v, a;
  int c;
  memset(&in, 0, sizeof in);
  surge(t, &x, &v, &a);
  in.position[0] = (float)(x + error);
  in.velocity[0] = (float)v;
  in.acceleration[0] = (float)a;
  if (rotate) {
    /* the ramped surge shape, scaled to a 2 deg pitch swing */
    const double amp = 2.0 * acos(-1.0) / 180.0;
    const double psi = kPtfmInit[5];
    double r, dr, ddr;
    surge(t, &r, &dr, &ddr);
    r /= 5.0, dr /= 5.0, ddr /= 5.0;
    for (c = 0; c < 6; ++c) in.position[c] += kPtfmInit[c];
    in.position[4] = (float)(kPtfmInit[4] + amp * r);
    in.velocity[3] = (float)(-sin(psi) * amp * dr);
    in.velocity[4] = (float)(cos(psi) * amp * dr);
    in.acceleration[3] = (float)(-sin(psi) * amp * ddr);
    in.acceleration[4] = (float)(cos(psi) * amp * ddr);
  }
  return in;
}

/* R = Rz(z) Ry(y) Rx(x), column-major. */
static void zyx_rotation(const double angles[3], double R[9]) {
  const double cx = cos(angles[0]), sx = sin(angles[0]), cy = cos(angles[1]), sy = sin(angles[1]),
               cz = cos(angles[2]), sz = sin(angles[2]);
  R[0] = cz * cy, R[3] = cz * sy * sx - sz * cx, R[6] = cz * sy * cx + sz * sx;
  R[1] = sz * cy, R[4] = sz * sy * sx + cz * cx, R[7] = sz * sy * cx - cz * sx;
  R[2] = -sy, R[5] = cy * sx, R[8] = cy * cx;
}

static void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/* The coupled vectors of the core ABI for the node input: the vessel blocks carried rigidly
 * (offsets p in the platform frame), the anchors where GetCoupledMotion put them. */
static void core_motion(const NodeInput *in, double offsets[3][3], const double q_seed[N_DOF], double q[N_DOF],
                        double v[N_DOF], double a[N_DOF]) {
  double r[3], angles[3], w[3], alpha[3], vr[3], ar[3], R[9];
  int b, c;
  for (c = 0; c < 3; ++c) {
    r[c] = in->position[c], angles[c] = in->position[3 + c];
    vr[c] = in->velocity[c], w[c] = in->velocity[3 + c];
    ar[c] = in->acceleration[c], alpha[c] = in->acceleration[3 + c];
  }
  zyx_rotation(angles, R);
  memcpy(q, q_seed, sizeof(double) * N_DOF);
  memset(v, 0, sizeof(double) * N_DOF);
  memset(a, 0, sizeof(double) * N_DOF);
  for (b = 0; b < 3; ++b) {
    const int k = 3 * vessel_blocks[b];
    double arm[3], wxarm[3], wxwxarm[3], axarm[3];
    for (c = 0; c < 3; ++c)
      arm[c] = R[c] * offsets[b][0] + R[c + 3] * offsets[b][1] + R[c + 6] * offsets[b][2];
    cross(w, arm, wxarm);
    cross(w, wxarm, wxwxarm);
    cross(alpha, arm, axarm);
    for (c = 0; c < 3; ++c) {
      q[k + c] = r[c] + arm[c];
      v[k + c] = vr[c] + wxarm[c];
      a[k + c] = ar[c] + axarm[c] + wxwxarm[c];
    }
  }
}

/* Force and moment about the node from the core ABI's loads at the vessel blocks. */
static void core_node_loads(const double loads[N_DOF], const double q[N_DOF], const NodeInput *in, double out[6]) {
  int b, c;
  memset(out, 0, 6 * sizeof(double));
  for (b = 0; b < 3; ++b) {
    const int k = 3 * vessel_blocks[b];
    double arm[3], m[3];
    for (c = 0; c < 3; ++c) arm[c] = q[k + c] - (double)in->position[c];
    cross(arm, loads + k, m);
    for (c = 0; c < 3; ++c) out[c] += loads[k + c], out[3 + c] += m[c];
  }
}

/* ---- the binding ----------------------------------------------------------------------- */

typedef struct {
  int status;
  char message[MD_C_ERRMSG_LEN];
} Status;

static void md_init_text(const char *deck, int interp_order, const float ptfm[6], int *n_channels, char *names,
                         char *units, Status *s) {
  int length, passed = 1;
  char *joined = nul_separated(deck, &length);
  const char *pointer = joined;
  const double dt = DT;
  const float g = 9.80665f, rho = 1025.0f, depth = 320.0f;
  MD_C_Init(&passed, &pointer, &length, &dt, &g, &rho, &depth, ptfm, &interp_order, n_channels, names, units,
            &s->status, s->message);
  free(joined);
}

static void md_init_path(const char *path, int interp_order, int *n_channels, Status *s) {
  static char names[MD_C_CHANNEL_BUFFER_LEN], units[MD_C_CHANNEL_BUFFER_LEN];
  static const float zero[6] = {0, 0, 0, 0, 0, 0};
  int length = (int)strlen(path), passed = 0;
  const double dt = DT;
  const float g = 9.80665f, rho = 1025.0f, depth = 320.0f;
  MD_C_Init(&passed, &path, &length, &dt, &g, &rho, &depth, zero, &interp_order, n_channels, names, units,
            &s->status, s->message);
}

static bool ok(const Status *s, const char *where) {
  if (s->status == MD_C_ERRID_NONE) return true;
  fprintf(stderr, "%s: status %d: %s\n", where, s->status, s->message);
  ++failures;
  return false;
}

/* One run of the binding: forces and channels at t0 and after every step, with `corrections`
 * predictor calls (inputs off by predictor_error m) before the final one. */
typedef struct {
  float forces[MAX_STEPS + 1][6];
  float outputs[MAX_STEPS + 1][N_CHANNELS];
} Record;

static void md_run(const char *deck, int interp_order, bool rotate, int steps, int corrections,
                   double predictor_error, bool finish_with_exact, Record *record) {
  static char names[MD_C_CHANNEL_BUFFER_LEN], units[MD_C_CHANNEL_BUFFER_LEN];
  Status s;
  int n_channels = 0, n, k;
  const float *ptfm = rotate ? kPtfmInit : (const float[6]){0, 0, 0, 0, 0, 0};
  NodeInput in = node_input(0.0, rotate, 0.0);
  double t = 0.0;
  memset(record, 0, sizeof *record);
  md_init_text(deck, interp_order, ptfm, &n_channels, names, units, &s);
  if (!ok(&s, "MD_C_Init") || n_channels != N_CHANNELS) {
    CHECK(n_channels == N_CHANNELS, "MD_C_Init reported %d channels", n_channels);
    return;
  }
  MD_C_CalcOutput(&t, in.position, in.velocity, in.acceleration, record->forces[0], record->outputs[0], &s.status,
                  s.message);
  ok(&s, "MD_C_CalcOutput at t0");
  for (n = 0; n < steps; ++n) {
    double t_next = (n + 1) * DT;
    t = n * DT;
    for (k = 0; k < corrections; ++k) {
      float forces[6], outputs[N_CHANNELS];
      NodeInput guess = node_input(t_next, rotate, predictor_error * (k + 1));
      MD_C_UpdateStates(&t, &t_next, guess.position, guess.velocity, guess.acceleration, &s.status, s.message);
      ok(&s, "MD_C_UpdateStates (predictor)");
      MD_C_CalcOutput(&t_next, guess.position, guess.velocity, guess.acceleration, forces, outputs, &s.status,
                      s.message);
      ok(&s, "MD_C_CalcOutput (predictor)");
    }
    in = node_input(t_next, rotate, 0.0);
    if (finish_with_exact || corrections == 0) {
      MD_C_UpdateStates(&t, &t_next, in.position, in.velocity, in.acceleration, &s.status, s.message);
      ok(&s, "MD_C_UpdateStates");
    }
    if (corrections > 0) {
      /* outputs at another motion leave the state untouched */
      float forces[6], outputs[N_CHANNELS];
      NodeInput off = node_input(t_next, rotate, 0.5);
      MD_C_CalcOutput(&t_next, off.position, off.velocity, off.acceleration, forces, outputs, &s.status, s.message);
      ok(&s, "MD_C_CalcOutput (another motion)");
    }
    MD_C_CalcOutput(&t_next, in.position, in.velocity, in.acceleration, record->forces[n + 1],
                    record->outputs[n + 1], &s.status, s.message);
    ok(&s, "MD_C_CalcOutput");
  }
  MD_C_End(&s.status, s.message);
  ok(&s, "MD_C_End");
}

/* ---- cases ----------------------------------------------------------------------------- */

/* float rounding of the reference plus 1e-12 of its scale */
static int compared = 0, bit_equal = 0;
static bool close_to(float got, double want, double scale, double *worst) {
  const double error = fabs((double)got - want), allowed = fabs(want) * ldexp(1.0, -24) + 1e-12 * scale;
  const double relative = error / scale;
  if (relative > *worst) *worst = relative;
  ++compared;
  if (got == (float)want) ++bit_equal;
  return error <= allowed;
}

/* The binding against the core ABI for the same motion, with one correction per step. */
static void matches_core_abi(const char *deck_path, const char *deck_text, bool rotate, int steps) {
  static char names[MD_C_CHANNEL_BUFFER_LEN], units[MD_C_CHANNEL_BUFFER_LEN];
  double offsets[3][3], q_seed[N_DOF], q[N_DOF], v[N_DOF], a[N_DOF], loads[N_DOF], reference[6];
  double worst_force = 0.0, worst_channel = 0.0, R0[9], r0[3], angles0[3];
  float forces[6], outputs[N_CHANNELS];
  void *core = NULL;
  Status s;
  int status = 0, n, b, c, n_channels = 0;
  const float *ptfm = rotate ? kPtfmInit : (const float[6]){0, 0, 0, 0, 0, 0};
  double t = 0.0;
  NodeInput in = node_input(0.0, rotate, 0.0);

  /* The binding's map (OpenFAST's motion mesh): a vessel point is at its deck position p with
   * the node at PtfmInit (r0, R0), so its platform-frame offset is R0^T (p - r0). The core
   * model is the same deck: its statics hold the points at p too. */
  for (c = 0; c < 3; ++c) r0[c] = ptfm[c], angles0[c] = ptfm[3 + c];
  zyx_rotation(angles0, R0);
  CableDyn_Create(&core, &status);
  CableDyn_InitDeck(core, deck_path, (int)strlen(deck_path), &status);
  CHECK(status == CD_C_OK, "CableDyn_InitDeck: status %d", status);
  if (status != CD_C_OK) return;
  CableDyn_GetCoupledMotion(core, q_seed, v, a, N_DOF, &status);
  for (b = 0; b < 3; ++b) {
    const int k = 3 * vessel_blocks[b];
    for (c = 0; c < 3; ++c)
      offsets[b][c] = R0[3 * c] * (q_seed[k] - r0[0]) + R0[3 * c + 1] * (q_seed[k + 1] - r0[1]) +
                      R0[3 * c + 2] * (q_seed[k + 2] - r0[2]);
  }

  md_init_text(deck_text, 2, ptfm, &n_channels, names, units, &s);
  if (!ok(&s, "MD_C_Init")) return;
  CHECK(n_channels == N_CHANNELS, "MD_C_Init: %d channels", n_channels);
  for (c = 0; c < N_CHANNELS; ++c) {
    char field[MD_C_CHANNEL_LEN + 1];
    memset(field, ' ', MD_C_CHANNEL_LEN);
    memcpy(field, channel_tokens[c], strlen(channel_tokens[c]));
    field[MD_C_CHANNEL_LEN] = '\0';
    CHECK(strncmp(names + MD_C_CHANNEL_LEN * c, field, MD_C_CHANNEL_LEN) == 0, "channel %d name field", c);
  }
  CHECK(names[MD_C_CHANNEL_LEN * N_CHANNELS] == '\0', "channel names end with a NUL");
  CHECK(strncmp(units, "(N)                 ", MD_C_CHANNEL_LEN) == 0, "FairTen1 unit field is \"(N)\" padded");
  CHECK(strncmp(units + 4 * MD_C_CHANNEL_LEN, "(deg)", 5) == 0, "FairIncl1 unit is (deg)");

  for (n = 0; n <= steps; ++n) {
    const double t_next = n * DT;
    if (n > 0) {
      bool converged, stalled;
      int iterations;
      NodeInput guess = node_input(t_next, rotate, 0.02);
      t = (n - 1) * DT;
      /* predictor, its outputs, then the correction with the final inputs */
      MD_C_UpdateStates(&t, &t_next, guess.position, guess.velocity, guess.acceleration, &s.status, s.message);
      ok(&s, "MD_C_UpdateStates (predictor)");
      MD_C_CalcOutput(&t_next, guess.position, guess.velocity, guess.acceleration, forces, outputs, &s.status,
                      s.message);
      in = node_input(t_next, rotate, 0.0);
      MD_C_UpdateStates(&t, &t_next, in.position, in.velocity, in.acceleration, &s.status, s.message);
      ok(&s, "MD_C_UpdateStates (correction)");
      core_motion(&in, offsets, q_seed, q, v, a);
      CableDyn_Step(core, DT, q, v, a, N_DOF, &converged, &stalled, &iterations, &status);
      CHECK(status == CD_C_OK && converged, "CableDyn_Step at t = %g", t_next);
    }
    if (n % 50 == 25) {
      /* CalcOutput at another motion: the loads with the ends moved there (the core ABI's
       * UpdateStates, bracketed by a checkpoint), and the state left as it was */
      NodeInput off = node_input(t_next, rotate, 0.3);
      double off_reference[6];
      int64_t size = 0;
      unsigned char *record;
      CableDyn_CheckpointSize(core, &size, &status);
      record = malloc((size_t)size);
      CableDyn_Checkpoint(core, record, size, &status);
      MD_C_CalcOutput(&t_next, off.position, off.velocity, off.acceleration, forces, outputs, &s.status, s.message);
      ok(&s, "MD_C_CalcOutput (another motion)");
      core_motion(&off, offsets, q_seed, q, v, a);
      CableDyn_UpdateStates(core, q, v, a, N_DOF, &status);
      CableDyn_CalcOutput(core, loads, N_DOF, &status);
      CHECK(status == CD_C_OK, "core UpdateStates/CalcOutput at another motion");
      core_node_loads(loads, q, &off, off_reference);
      for (c = 0; c < 3; ++c)
        CHECK(close_to(forces[c], off_reference[c], fabs(off_reference[2]), &worst_force),
              "t = %g: load %d at another motion: binding %.9g core %.17g", t_next, c, forces[c], off_reference[c]);
      CableDyn_Restore(core, record, size, &status);
      CHECK(status == CD_C_OK, "core restore");
      free(record);
    }
    MD_C_CalcOutput(&t_next, in.position, in.velocity, in.acceleration, forces, outputs, &s.status, s.message);
    ok(&s, "MD_C_CalcOutput");
    core_motion(&in, offsets, q_seed, q, v, a);
    if (n == 0) {
      /* at t0 the core ABI's ends are where its statics held them */
      for (b = 0; b < N_DOF; ++b) CHECK(fabs(q[b] - q_seed[b]) <= 1e-12 * (1.0 + fabs(q[b])), "t0 dof %d", b);
    }
    CableDyn_CalcOutput(core, loads, N_DOF, &status);
    CHECK(status == CD_C_OK, "CableDyn_CalcOutput");
    core_node_loads(loads, q, &in, reference);
    {
      const double force_scale = sqrt(reference[0] * reference[0] + reference[1] * reference[1] +
                                      reference[2] * reference[2]);
      const double moment_scale = sqrt(reference[3] * reference[3] + reference[4] * reference[4] +
                                       reference[5] * reference[5]);
      for (c = 0; c < 6; ++c)
        CHECK(close_to(forces[c], reference[c], c < 3 ? force_scale : moment_scale, &worst_force),
              "t = %g: load %d binding %.9g core %.17g", t_next, c, forces[c], reference[c]);
    }
    for (c = 0; c < N_CHANNELS; ++c) {
      double value = 0.0;
      CableDyn_EvalChannel(core, channel_tokens[c], (int)strlen(channel_tokens[c]), &value, &status);
      CHECK(status == CD_C_OK, "CableDyn_EvalChannel %s", channel_tokens[c]);
      CHECK(close_to(outputs[c], value, fabs(value) > 1.0 ? fabs(value) : 1.0, &worst_channel),
            "t = %g: channel %s binding %.9g core %.17g", t_next, channel_tokens[c], outputs[c], value);
    }
  }
  printf("%d steps with a correction each: worst load difference %.3g, worst channel %.3g of scale "
         "(float rounding allows 6e-8); %d of %d floats equal the core's double rounded to float; "
         "last force [%.6g, %.6g, %.6g] N, moment [%.6g, %.6g, %.6g] N m\n",
         steps, worst_force, worst_channel, bit_equal, compared, forces[0], forces[1], forces[2], forces[3],
         forces[4], forces[5]);
  MD_C_End(&s.status, s.message);
  CableDyn_Close(&core, &status);
}

static void correction_is_bit_identical(const char *deck_text) {
  static Record single, corrected, uncorrected;
  const int steps = 120;
  md_run(deck_text, 2, false, steps, 0, 0.0, true, &single);
  md_run(deck_text, 2, false, steps, 2, 0.05, true, &corrected);
  md_run(deck_text, 2, false, steps, 1, 0.05, false, &uncorrected);
  CHECK(memcmp(&single, &corrected, sizeof single) == 0,
        "two corrections per step (and outputs at another motion) differ from single steps with the final inputs");
  /* the test can fail: the predictor inputs alone give other results */
  CHECK(memcmp(&single, &uncorrected, sizeof single) != 0, "predictor-only run equals the corrected one");
  printf("%d steps, two corrections each: memcmp-identical to single steps; predictor-only FairTen1 at the end "
         "%.9g N vs %.9g N\n",
         steps, uncorrected.outputs[steps][0], single.outputs[steps][0]);
}

static void interp_orders(const char *deck_text) {
  static Record linear, quadratic;
  static char names[MD_C_CHANNEL_BUFFER_LEN], units[MD_C_CHANNEL_BUFFER_LEN];
  static const float zero[6] = {0, 0, 0, 0, 0, 0};
  Status s;
  int bad[3] = {0, 3, -1}, k, n = -1;
  md_run(deck_text, 1, false, 60, 1, 0.05, true, &linear);
  md_run(deck_text, 2, false, 60, 1, 0.05, true, &quadratic);
  /* our implicit step is driven by the end-of-step motion alone (docs/capi.md) */
  CHECK(memcmp(&linear, &quadratic, sizeof linear) == 0, "InterpOrder 1 and 2 differ");
  CHECK(linear.forces[60][0] != 0.0f, "the run produced loads");
  for (k = 0; k < 3; ++k) {
    md_init_text(deck_text, bad[k], zero, &n, names, units, &s);
    CHECK(s.status == MD_C_ERRID_FATAL && strstr(s.message, "InterpOrder") != NULL &&
              strstr(s.message, "must be 1 (linear) or 2 (quadratic)") != NULL,
          "InterpOrder %d: status %d, message \"%s\"", bad[k], s.status, s.message);
    CHECK(n == 0, "NumChannels is 0 after a failed Init (%d)", n);
  }
  printf("InterpOrder 1 and 2 identical over 60 steps; 0, 3, -1 refused: %s\n", s.message);
}

static void deck_path_and_text(const char *deck_path, const char *deck_text) {
  static char names[MD_C_CHANNEL_BUFFER_LEN], units[MD_C_CHANNEL_BUFFER_LEN];
  static const float zero[6] = {0, 0, 0, 0, 0, 0};
  Status s;
  float f_text[6], f_path[6], o_text[N_CHANNELS], o_path[N_CHANNELS];
  int n = 0;
  double t = 0.0;
  NodeInput in = node_input(0.0, false, 0.0);
  md_init_text(deck_text, 1, zero, &n, names, units, &s);
  ok(&s, "MD_C_Init (text)");
  MD_C_CalcOutput(&t, in.position, in.velocity, in.acceleration, f_text, o_text, &s.status, s.message);
  ok(&s, "MD_C_CalcOutput (text)");
  md_init_path(deck_path, 1, &n, &s); /* a second Init replaces the first */
  ok(&s, "MD_C_Init (path)");
  MD_C_CalcOutput(&t, in.position, in.velocity, in.acceleration, f_path, o_path, &s.status, s.message);
  ok(&s, "MD_C_CalcOutput (path)");
  CHECK(memcmp(f_text, f_path, sizeof f_text) == 0 && memcmp(o_text, o_path, sizeof o_text) == 0,
        "the deck as text and as a path give other loads");
  CHECK(f_text[0] == 0.0f || fabsf(f_text[1]) < 1e-3f * fabsf(f_text[2]), "symmetric spread: Fy ~ 0");
  printf("t0 loads from text and path identical: F = [%.7g, %.7g, %.7g] N, FairTen1 %.7g N\n", f_text[0],
         f_text[1], f_text[2], o_text[0]);
  MD_C_End(&s.status, s.message);
}

static void expect_fatal(const Status *s, const char *function, const char *needle) {
  CHECK(s->status == MD_C_ERRID_FATAL, "%s: status %d (expected 4) for \"%s\"", function, s->status, needle);
  CHECK(strncmp(s->message, function, strlen(function)) == 0, "message \"%s\" names %s", s->message, function);
  CHECK(strstr(s->message, needle) != NULL, "message \"%s\" names \"%s\"", s->message, needle);
  CHECK(memchr(s->message, '\0', MD_C_ERRMSG_LEN) != NULL, "message is NUL-terminated");
  printf("  %d: %s\n", s->status, s->message);
}

static void bad_calls(const char *deck_path, const char *deck_text, const char *example_path) {
  static char names[MD_C_CHANNEL_BUFFER_LEN], units[MD_C_CHANNEL_BUFFER_LEN];
  static const float zero[6] = {0, 0, 0, 0, 0, 0};
  Status s;
  float forces[6], outputs[N_CHANNELS];
  int n = 0, passed = 1, length, order = 1;
  double t = 0.0, t_next = DT, dt = DT;
  const float g = 9.80665f, rho = 1025.0f, depth = 320.0f;
  NodeInput in = node_input(0.0, false, 0.0);
  const float nan_position[6] = {NAN, 0, 0, 0, 0, 0};
  const char *pointer;
  char *broken;

  MD_C_End(&s.status, s.message);
  CHECK(s.status == MD_C_ERRID_NONE && s.message[0] == '\0', "MD_C_End without a model succeeds");
  MD_C_UpdateStates(&t, &t_next, in.position, in.velocity, in.acceleration, &s.status, s.message);
  expect_fatal(&s, "MD_C_UpdateStates", "not initialised");
  MD_C_CalcOutput(&t, in.position, in.velocity, in.acceleration, forces, outputs, &s.status, s.message);
  expect_fatal(&s, "MD_C_CalcOutput", "not initialised");
  md_init_path("no/such/deck.dat", 1, &n, &s);
  expect_fatal(&s, "MD_C_Init", "no/such/deck.dat");
  md_init_path(example_path, 1, &n, &s);
  expect_fatal(&s, "MD_C_Init", "motionFile");
  /* a LINES row naming a point that does not exist */
  broken = malloc(strlen(deck_text) + 1);
  strcpy(broken, deck_text);
  {
    char *row = strstr(broken, "\n3     6       5");
    if (row) row[7] = '9';
    CHECK(row != NULL, "the example has its third LINES row");
  }
  md_init_text(broken, 1, zero, &n, names, units, &s);
  expect_fatal(&s, "MD_C_Init", "deck line");
  free(broken);
  pointer = deck_text;
  length = 0;
  MD_C_Init(&passed, &pointer, &length, &dt, &g, &rho, &depth, zero, &order, &n, names, units, &s.status, s.message);
  expect_fatal(&s, "MD_C_Init", "InputFileStringLength");
  dt = 0.0;
  length = (int)strlen(deck_text);
  MD_C_Init(&passed, &pointer, &length, &dt, &g, &rho, &depth, zero, &order, &n, names, units, &s.status, s.message);
  expect_fatal(&s, "MD_C_Init", "DT");
  MD_C_Init(&passed, NULL, &length, &dt, &g, &rho, &depth, zero, &order, &n, names, units, &s.status, s.message);
  expect_fatal(&s, "MD_C_Init", "InputFileString");

  md_init_path(deck_path, 1, &n, &s);
  if (!ok(&s, "MD_C_Init")) return;
  MD_C_UpdateStates(&t, &t_next, nan_position, in.velocity, in.acceleration, &s.status, s.message);
  expect_fatal(&s, "MD_C_UpdateStates", "positions[0]");
  t_next = 2 * DT;
  MD_C_UpdateStates(&t, &t_next, in.position, in.velocity, in.acceleration, &s.status, s.message);
  expect_fatal(&s, "MD_C_UpdateStates", "TimeNext - Time");
  MD_C_UpdateStates(&t, &t_next, in.position, NULL, in.acceleration, &s.status, s.message);
  expect_fatal(&s, "MD_C_UpdateStates", "velocities");
  MD_C_CalcOutput(&t, in.position, in.velocity, in.acceleration, NULL, outputs, &s.status, s.message);
  expect_fatal(&s, "MD_C_CalcOutput", "FORCES");
  MD_C_CalcOutput(&t, in.position, in.velocity, in.acceleration, forces, NULL, &s.status, s.message);
  expect_fatal(&s, "MD_C_CalcOutput", "OUTPUTS");
  {
    /* a fairlead pushed 2 km away: the statics-free jump is refused or fails, never a NaN */
    float far[6] = {2000.0f, 0, 0, 0, 0, 0};
    int c;
    t_next = DT;
    MD_C_UpdateStates(&t, &t_next, far, in.velocity, in.acceleration, &s.status, s.message);
    if (s.status == MD_C_ERRID_NONE || s.status == MD_C_ERRID_WARN) {
      MD_C_CalcOutput(&t_next, far, in.velocity, in.acceleration, forces, outputs, &s.status, s.message);
      for (c = 0; c < 6; ++c) CHECK(isfinite(forces[c]), "force %d is finite", c);
    }
    printf("  2 km jump: status %d %s\n", s.status, s.message);
  }
  /* after the failures the binding still steps from its state at t */
  md_init_path(deck_path, 1, &n, &s);
  ok(&s, "MD_C_Init again");
  t = 0.0, t_next = DT;
  MD_C_UpdateStates(&t, &t_next, in.position, in.velocity, in.acceleration, &s.status, s.message);
  ok(&s, "MD_C_UpdateStates after the bad calls");
  MD_C_CalcOutput(&t_next, in.position, in.velocity, in.acceleration, forces, outputs, &s.status, s.message);
  ok(&s, "MD_C_CalcOutput after the bad calls");
  CHECK(s.message[0] == '\0', "a success clears the message");
  MD_C_End(&s.status, s.message);
  ok(&s, "MD_C_End");
}

/* A step that cannot converge (one Newton iteration at an unreachable tolerance) commits its
 * best iterate and says so with ErrID_Warn; the loads stay finite. */
static void soft_nonconvergence_warns(const char *deck_text) {
  static char names[MD_C_CHANNEL_BUFFER_LEN], units[MD_C_CHANNEL_BUFFER_LEN];
  static const float zero[6] = {0, 0, 0, 0, 0, 0};
  const char *anchor = strstr(deck_text, "\n0.4                rhoInf");
  char *deck = malloc(strlen(deck_text) + 64);
  float forces[6], outputs[N_CHANNELS];
  double t = 0.0, t_next = DT;
  int n = 0, c;
  Status s;
  NodeInput in = node_input(2.0, false, 0.0);
  CHECK(anchor != NULL, "the example has its rhoInf row");
  if (anchor == NULL || deck == NULL) return;
  memcpy(deck, deck_text, (size_t)(anchor - deck_text) + 1);
  strcpy(deck + (anchor - deck_text) + 1, "dynamic_solver 1e-30 1e-300 1 0\n");
  strcat(deck, anchor + 1);
  md_init_text(deck, 1, zero, &n, names, units, &s);
  free(deck);
  if (!ok(&s, "MD_C_Init")) return;
  MD_C_UpdateStates(&t, &t_next, in.position, in.velocity, in.acceleration, &s.status, s.message);
  CHECK(s.status == MD_C_ERRID_WARN && strstr(s.message, "did not converge") != NULL, "status %d, message \"%s\"",
        s.status, s.message);
  printf("  %d: %s\n", s.status, s.message);
  MD_C_CalcOutput(&t_next, in.position, in.velocity, in.acceleration, forces, outputs, &s.status, s.message);
  ok(&s, "MD_C_CalcOutput after the unconverged step");
  for (c = 0; c < 6; ++c) CHECK(isfinite(forces[c]), "force %d is finite", c);
  MD_C_End(&s.status, s.message);
}

/* MD_C_SetWaveFieldData: a deck that does not ask for SeaState kinematics never reads the
 * field (loads bit-identical to a run without it); a deck that does (WaterKin SEASTATE) is
 * refused by name, since the field is a Fortran object this library cannot sample. */
static void wave_field_handover(const char *deck_text) {
  static char names[MD_C_CHANNEL_BUFFER_LEN], units[MD_C_CHANNEL_BUFFER_LEN];
  static const float zero[6] = {0, 0, 0, 0, 0, 0};
  static const char option[] = "SEASTATE           WaterKin    - SeaState kinematics\n";
  Status s;
  float without[6], with[6], outputs[N_CHANNELS];
  int n = 0, dummy_field = 0;
  double t = 0.0;
  const char *after_rho = strstr(deck_text, "rhoW");
  const char *line_end = after_rho ? strchr(after_rho, '\n') : NULL;
  char *sea_deck;
  size_t head;
  NodeInput in = node_input(0.0, false, 0.0);
  CHECK(line_end != NULL, "the host deck has a rhoW line");
  if (line_end == NULL) return;
  md_init_text(deck_text, 1, zero, &n, names, units, &s);
  ok(&s, "MD_C_Init");
  MD_C_CalcOutput(&t, in.position, in.velocity, in.acceleration, without, outputs, &s.status, s.message);
  ok(&s, "MD_C_CalcOutput");
  MD_C_SetWaveFieldData(&dummy_field); /* never dereferenced */
  md_init_text(deck_text, 1, zero, &n, names, units, &s);
  ok(&s, "MD_C_Init with a wave field handed over");
  MD_C_CalcOutput(&t, in.position, in.velocity, in.acceleration, with, outputs, &s.status, s.message);
  ok(&s, "MD_C_CalcOutput with a wave field handed over");
  CHECK(memcmp(without, with, sizeof with) == 0, "an unread wave field changed the loads");

  head = (size_t)(line_end + 1 - deck_text);
  sea_deck = malloc(strlen(deck_text) + sizeof option);
  memcpy(sea_deck, deck_text, head);
  memcpy(sea_deck + head, option, sizeof option - 1);
  strcpy(sea_deck + head + sizeof option - 1, deck_text + head);
  md_init_text(sea_deck, 1, zero, &n, names, units, &s);
  expect_fatal(&s, "MD_C_Init", "WaterKin SEASTATE reads the SeaState wave field given by MD_C_SetWaveFieldData");
  MD_C_SetWaveFieldData(NULL);
  md_init_text(sea_deck, 1, zero, &n, names, units, &s);
  expect_fatal(&s, "MD_C_Init", "needs a SeaState wave field");
  free(sea_deck);
  MD_C_End(&s.status, s.message);
}

int main(int argc, char **argv) {
  int length;
  char *deck_text;
  if (argc != 4) {
    fprintf(stderr, "usage: md_c_face_test <case> <host deck> <example deck>\n");
    return 2;
  }
  deck_text = read_file(argv[2], &length);
  if (strcmp(argv[1], "surge_matches_core_abi") == 0)
    matches_core_abi(argv[2], deck_text, false, 300);
  else if (strcmp(argv[1], "rotation_matches_core_abi") == 0)
    matches_core_abi(argv[2], deck_text, true, 200);
  else if (strcmp(argv[1], "correction_is_bit_identical") == 0)
    correction_is_bit_identical(deck_text);
  else if (strcmp(argv[1], "interp_orders") == 0)
    interp_orders(deck_text);
  else if (strcmp(argv[1], "deck_path_and_text") == 0)
    deck_path_and_text(argv[2], deck_text);
  else if (strcmp(argv[1], "soft_nonconvergence_warns") == 0)
    soft_nonconvergence_warns(deck_text);
  else if (strcmp(argv[1], "wave_field_handover") == 0)
    wave_field_handover(deck_text);
  else if (strcmp(argv[1], "bad_calls") == 0)
    bad_calls(argv[2], deck_text, argv[3]);
  else {
    fprintf(stderr, "unknown case %s\n", argv[1]);
    return 2;
  }
  free(deck_text);
  if (failures) fprintf(stderr, "%d check(s) failed\n", failures);
  return failures ? 1 : 0;
}
