/**
 * @file CableDyn_CAPI.h
 * @brief The flat C ABI of libcabledyn (an independent C++ implementation of the published
 *        CableDyn design). See docs/capi.md.
 *
 * Conventions (fixed by the original CableDyn ABI):
 *  - every function writes a status to *err_stat (CD_C_OK = 0 on success);
 *  - scalars by value, arrays caller-owned with exact lengths, indices 1-based, matrices
 *    column-major; SI units, global frame, z up;
 *  - the last error text of a handle is read with CableDyn_GetLastError (at most 1024
 *    characters; pass a buffer of 1025); calls without a usable handle keep theirs per thread;
 *  - no exception ever crosses this interface; no NaN is ever written to a caller's array.
 */
#ifndef CABLEDYN_CAPI_H
#define CABLEDYN_CAPI_H

#include <stdbool.h>
#include <stdint.h>

#if defined(_WIN32)
#  if defined(CABLEDYN_BUILDING_LIBRARY)
#    define CABLEDYN_API __declspec(dllexport)
#  else
#    define CABLEDYN_API __declspec(dllimport)
#  endif
#else
#  define CABLEDYN_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

#define CABLEDYN_CAPI_VERSION_MAJOR 0
#define CABLEDYN_CAPI_VERSION_MINOR 1
#define CABLEDYN_CAPI_VERSION_PATCH 0
#define CABLEDYN_CAPI_ABI_VERSION 1
#define CABLEDYN_CAPI_ABI_MINOR 4

/** Status codes written to *err_stat. */
#define CD_C_OK 0              /**< success */
#define CD_C_BAD_HANDLE 1      /**< NULL, closed or foreign handle */
#define CD_C_ALLOC_FAIL 2      /**< allocation failed */
#define CD_C_BAD_INPUT 3       /**< bad argument, size mismatch, non-finite value, bad deck */
#define CD_C_SOLVE_FAIL 4      /**< static solve or step failed */
#define CD_C_NOT_INITIALIZED 5 /**< no successful Init call yet */

/** Maximum length of a last-error text, without the terminating NUL. */
#define CD_C_MESSAGE_MAX 1024

/** Object kinds of CableDyn_NObjects / CableDyn_GetObjectInfo (ABI 1.1). */
#define CD_C_OBJ_LINE 1
#define CD_C_OBJ_POINT 2
#define CD_C_OBJ_BODY 3
#define CD_C_OBJ_ROD 4

/** Quantities of CableDyn_GetLineValues (ABI 1.1). 1, 2, 4: 3 values per node (xyz);
 *  3, 5-8: 1 value per node; 9: 1 value per segment. */
#define CD_C_LINE_POSITION 1
#define CD_C_LINE_VELOCITY 2
#define CD_C_LINE_TENSION 3
#define CD_C_LINE_ACCELERATION 4
#define CD_C_LINE_CURVATURE 5
#define CD_C_LINE_BEND_MOMENT 6
#define CD_C_LINE_DECLINATION 7
#define CD_C_LINE_AZIMUTH 8
#define CD_C_LINE_SEGMENT_TENSION 9

/**
 * Library version.
 * @param major, minor, patch  library version (0, 1, 0)
 * @param abi_version          ABI generation (1); equals the shared library's SOVERSION
 */
CABLEDYN_API void CableDyn_GetVersion(int *major, int *minor, int *patch, int *abi_version);

/**
 * Version text "CableDyn 0.1.0 C-ABI 1", NUL-terminated, truncated to version_len - 1.
 * @param version      caller-owned buffer of version_len bytes (may be NULL if version_len is 0)
 */
CABLEDYN_API void CableDyn_GetVersionString(char *version, int version_len);

/** ABI minor revision (1: object queries; 2: checkpoint and restore; 3: active line control).
 *  Minor revisions only
 *  add functions. */
CABLEDYN_API int CableDyn_GetAbiMinor(void);

/**
 * Creates an empty model and writes its handle to *handle (NULL on failure).
 * Thread-safe. Every handle is released with CableDyn_Close.
 */
CABLEDYN_API void CableDyn_Create(void **handle, int *err_stat);

/**
 * Releases a handle and sets *handle to NULL. Closing NULL is a no-op (CD_C_OK); closing a
 * handle that is not live is CD_C_BAD_HANDLE. Thread-safe: of concurrent closes of copies of
 * one handle, exactly one gets CD_C_OK.
 */
CABLEDYN_API void CableDyn_Close(void **handle, int *err_stat);

/** True once an Init call has succeeded on this handle (false for a bad handle). */
CABLEDYN_API bool CableDyn_IsInitialized(void *handle);

/**
 * Copies the last error text of handle (or, for a NULL or bad handle, of this thread's
 * handle-less calls) into message, NUL-terminated and truncated to message_len - 1.
 * An empty text means no error has been reported.
 */
CABLEDYN_API void CableDyn_GetLastError(void *handle, char *message, int message_len);


/* ---- Initialisation (docs/capi.md "Initialisation"). Atomic: a failed call keeps the
 * previous model. ---- */

/**
 * Builds a model from a .dat deck and solves its static equilibrium.
 * @param deck_path     deck_path_len bytes (an embedded NUL ends it early; trailing blanks
 *                      are ignored); relative paths resolve against the working directory
 * @param err_stat      CD_C_OK, CD_C_BAD_HANDLE, CD_C_BAD_INPUT (parse, validation or an
 *                      unsupported feature), CD_C_SOLVE_FAIL (static solve), CD_C_ALLOC_FAIL
 */
CABLEDYN_API void CableDyn_InitDeck(void *handle, const char *deck_path, int deck_path_len,
                                    int *err_stat);

/**
 * One structural-only EI = 0 line from caller-meshed arrays (q0, v0: 3 n_nodes; elem_conn:
 * 2 n_elem, 1-based; l0, ea, rho_a: n_elem; fixed_dofs: n_fixed, 1-based). This build refuses
 * it with CD_C_BAD_INPUT after the argument checks (docs/capi.md says why).
 */
CABLEDYN_API void CableDyn_InitLine(void *handle, int n_nodes, int n_elem, const double *q0,
                                    const double *v0, const int *elem_conn, const double *l0,
                                    const double *ea, const double *rho_a,
                                    const int *fixed_dofs, int n_fixed, int tension_only,
                                    double rho_inf, int *err_stat);

/** Several structural-only lines (CableDyn_InitLine arrays concatenated, optional coupled
 *  map of 6 n_lines entries). Refused like CableDyn_InitLine in this build. */
CABLEDYN_API void CableDyn_InitLines(void *handle, int n_lines, const int *n_nodes,
                                     const int *n_elem, const int *n_fixed, const double *q0,
                                     const double *v0, const int *elem_conn, const double *l0,
                                     const double *ea, const double *rho_a,
                                     const int *fixed_dofs, const int *coupled_map,
                                     int n_coupled_map, int tension_only, double rho_inf,
                                     int *err_stat);

/* ---- Stepping. Coupled vectors have CableDyn_NCoupledDOF entries: one xyz block per deck
 * point attached to a line end, in POINTS order; m, m/s, m/s^2, global frame, z up. ---- */

/**
 * Sets the coupled motion without advancing time; interior accelerations are re-solved, so
 * CableDyn_CalcOutput then gives the loads of that motion. Atomic.
 * @param q_coupled, v_coupled, a_coupled  n_coupled_dof values each (NULL only if 0)
 */
CABLEDYN_API void CableDyn_UpdateStates(void *handle, const double *q_coupled,
                                        const double *v_coupled, const double *a_coupled,
                                        int n_coupled_dof, int *err_stat);

/**
 * Fluid kinematics at the deck points (velocity and acceleration: 3 n_point, interleaved xyz;
 * waterline_z: n_point; n_point = CableDyn_NPoints) and one fluid density (>= 0, 0 disables).
 * Stored for the point hydrodynamics of Free/Connect points. Atomic.
 */
CABLEDYN_API void CableDyn_UpdatePointFluidFields(void *handle, const double *fluid_velocity,
                                                  const double *fluid_acceleration,
                                                  const double *waterline_z, int n_point,
                                                  double fluid_density, int *err_stat);

/**
 * Advances one implicit generalised-alpha step t -> t + dt with the coupled motion prescribed
 * at t + dt. converged, stalled and n_iter are cleared on entry and always written.
 * Soft non-convergence: CD_C_OK with converged false, the model HAS advanced. Hard failure:
 * CD_C_SOLVE_FAIL, the model stays at t. Bad input: CD_C_BAD_INPUT, no step.
 * @param dt  step (s), finite and > 0
 */
CABLEDYN_API void CableDyn_Step(void *handle, double dt, const double *q_coupled,
                                const double *v_coupled, const double *a_coupled,
                                int n_coupled_dof, bool *converged, bool *stalled, int *n_iter,
                                int *err_stat);

/**
 * Loads of the current state at the coupled DOFs: the force of the cables on the host (N,
 * global axes), end inertia included. The buffer is zeroed first.
 */
CABLEDYN_API void CableDyn_CalcOutput(void *handle, double *coupled_loads, int n_coupled_dof,
                                      int *err_stat);

/**
 * Sets the state to the supplied operating point (as CableDyn_UpdateStates) and writes the
 * loads and their analytic derivatives, n x n each, column-major (J[i + j n] = dL_i/dx_j):
 * dload_dq (N/m), dload_dv (N s/m), dload_da (kg) and added_mass = -dload_da (kg).
 * @param eps_fd  kept for ABI compatibility: must be >= 0, otherwise unused
 */
CABLEDYN_API void CableDyn_CalcOutputDerivatives(void *handle, const double *q_coupled,
                                                 const double *v_coupled,
                                                 const double *a_coupled, int n_coupled_dof,
                                                 double eps_fd, double *coupled_loads,
                                                 double *dload_dq, double *dload_dv,
                                                 double *dload_da, double *added_mass,
                                                 int *err_stat);

/** The current coupled motion (after CableDyn_InitDeck: the deck coordinates, zero v, a). */
CABLEDYN_API void CableDyn_GetCoupledMotion(void *handle, double *q_coupled, double *v_coupled,
                                            double *a_coupled, int n_coupled_dof,
                                            int *err_stat);

/* ---- Size queries: return 0 whenever *err_stat is not CD_C_OK. ---- */
CABLEDYN_API int CableDyn_NCoupledDOF(void *handle, int *err_stat);
/** Deck points (POINTS rows, attached or not): the n_point of UpdatePointFluidFields. */
CABLEDYN_API int CableDyn_NPoints(void *handle, int *err_stat);
CABLEDYN_API int CableDyn_NLines(void *handle, int *err_stat);

/* ---- Object queries (ABI 1.1; check CableDyn_GetAbiMinor() >= 1). Indices 0-based: lines in
 * ascending deck id, points in POINTS order. ---- */

/** Number of objects of kind (CD_C_OBJ_*); bodies and rods: 0 in this build. */
CABLEDYN_API int CableDyn_NObjects(void *handle, int kind, int *err_stat);
/** id: deck id; n_nodes: node count (points 1); subtype: lines 0 (EI = 0), points 1 Fixed,
 *  2 Coupled (and Vessel). Any output may be NULL (skipped). */
CABLEDYN_API void CableDyn_GetObjectInfo(void *handle, int kind, int index, int *id,
                                         int *n_nodes, int *subtype, int *err_stat);
/** One CD_C_LINE_* quantity along line index, End A first; n_out must equal its count. */
CABLEDYN_API void CableDyn_GetLineValues(void *handle, int index, int quantity, double *out,
                                         int n_out, int *err_stat);
/** Position, velocity and resultant attached-line force of point index, 3 each (NULL skips). */
CABLEDYN_API void CableDyn_GetPointState(void *handle, int index, double *pos, double *vel,
                                         double *force, int *err_stat);
/** Body state (6 each); this build has no bodies: every index is out of range. */
CABLEDYN_API void CableDyn_GetBodyState(void *handle, int index, double *pose, double *vel,
                                        double *acc, double *wrench, int *err_stat);
/** Rod state; this build has no rods: every index is out of range. */
CABLEDYN_API void CableDyn_GetRodState(void *handle, int index, double *nodes, int n_nodes,
                                       double *pose, double *vel, double *wrench,
                                       int *err_stat);
/** The value of one OUTPUTS token (at most 64 characters), e.g. "FairTen1", "Point2Fx". */
CABLEDYN_API void CableDyn_EvalChannel(void *handle, const char *token, int token_len,
                                       double *value, int *err_stat);

/* ---- Checkpoint and restore (ABI 1.2; check CableDyn_GetAbiMinor() >= 2). The record is the
 * whole committed state: format version, model fingerprint, sizes, checksum. ---- */

/** Size in bytes of the handle's checkpoint record. */
CABLEDYN_API void CableDyn_CheckpointSize(void *handle, int64_t *n_bytes, int *err_stat);
/** Writes the committed state into buffer; buffer_len must equal CableDyn_CheckpointSize. */
CABLEDYN_API void CableDyn_Checkpoint(void *handle, unsigned char *buffer, int64_t buffer_len,
                                      int *err_stat);
/**
 * Replaces the committed state by a record of CableDyn_Checkpoint from a model of the same
 * deck. A corrupted, truncated or foreign record is refused with CD_C_BAD_INPUT (the model is
 * unchanged). Restoring and continuing is bit-identical to not stopping.
 */
CABLEDYN_API void CableDyn_Restore(void *handle, const unsigned char *buffer, int64_t buffer_len,
                                   int *err_stat);

/* ---- Output channels (ABI 1.3; check CableDyn_GetAbiMinor() >= 3). The deck's OUTPUTS
 * channels in deck order, as a host writes them beside its own (OpenFAST's WriteOutput).
 * Raw-array handles have none. ---- */

/** Number of OUTPUTS channels of the deck. */
CABLEDYN_API int CableDyn_NOutputChannels(void *handle, int *err_stat);
/** Channel index (0-based): its token as written in the deck and its unit as OpenFAST writes
 *  units, e.g. "(N)", "(m/s2)"; both NUL-terminated, truncated to len - 1 (NULL skips). */
CABLEDYN_API void CableDyn_GetOutputChannelInfo(void *handle, int index, char *name,
                                                int name_len, char *unit, int unit_len,
                                                int *err_stat);
/** Every channel's value at the committed state; n_values must equal CableDyn_NOutputChannels.
 *  A non-finite value is CD_C_SOLVE_FAIL (values zeroed). */
CABLEDYN_API void CableDyn_CalcOutputChannels(void *handle, double *values, int n_values,
                                              int *err_stat);

/* ---- Active line control (ABI 1.3; check CableDyn_GetAbiMinor() >= 3). The deck's CONTROL
 * rows assign channels (ChannelID >= 1) to EI = 0 lines; a channel commands Delta L and its rate
 * for the End-A element of each of its lines, L0 = L0_base + Delta L (docs/capi.md "Active line
 * control"). OpenFAST's ServoDyn CableDeltaL / CableDeltaLdot arrays map onto these. */

/** Number of control channels: the highest ChannelID of the deck's CONTROL rows (0: none).
 *  The command arrays of CableDyn_SetLineControl hold this many values, channel c at index
 *  c - 1 (values of ids no CONTROL row assigns are checked and unused). */
CABLEDYN_API void CableDyn_NControlChannels(void *handle, int *n_channels, int *err_stat);

/**
 * Sets the control commands at the end of the next CableDyn_Step (t + dt): delta_l (m, positive
 * pays out: the element longer) and delta_l_dot (m/s), n_channels values each, caller-owned.
 * Within the step the commands are blended linearly from the committed ones; a successful
 * Step commits them, a failed one drops them. Without a new call a Step holds the last
 * commands. Call before each CableDyn_Step, as OpenFAST re-sends its inputs.
 * CD_C_BAD_INPUT (nothing changes) when n_channels differs from CableDyn_NControlChannels, an
 * array is NULL, a value is not finite, or a Delta L makes an End-A element length
 * non-positive (the last error names the line, the channel and the value).
 */
CABLEDYN_API void CableDyn_SetLineControl(void *handle, int n_channels, const double *delta_l,
                                          const double *delta_l_dot, int *err_stat);

/* ---- Host-sampled fluid at the line nodes (ABI 1.4; check CableDyn_GetAbiMinor() >= 4).
 * In a coupled run the host (OpenFAST SeaState, a CFD code) may supply the fluid velocity,
 * acceleration and local free-surface height at the line nodes; the model publishes the
 * node positions it needs sampled, and the lines read the samples, held, over each step
 * (MoorDyn's external wave kinematics). Nodes are numbered line by line in ascending deck id
 * (the object-query order), End A first, 0-based; a point shared by two line ends appears
 * once per line. A line reads at each of its load points the sample of the nearest published
 * node. Raw-array handles and decks with finite-EI lines (the aggregate route, still water)
 * have no host fluid: EnableNodeFluidFields is CD_C_BAD_INPUT there. */

/**
 * Makes the host's node samples the fluid of every line's dynamics (still water until the
 * first CableDyn_UpdateNodeFluidFields) and writes the node count to *n_nodes. Call after
 * CableDyn_InitDeck, before the first CableDyn_Step; a second call only writes the count.
 * The statics are not re-solved. CD_C_BAD_INPUT when the deck has its own current or WaterKin
 * kinematics (the fluid would be counted twice) or the model has stepped.
 */
CABLEDYN_API void CableDyn_EnableNodeFluidFields(void *handle, int *n_nodes, int *err_stat);
/** Number of sampling nodes (0 until CableDyn_EnableNodeFluidFields). */
CABLEDYN_API int CableDyn_NFluidNodes(void *handle, int *err_stat);
/** Where to sample: r[3 i + c], the committed position of node i (m, global); n_nodes must
 *  equal CableDyn_NFluidNodes. Call after each Step to sample for the next one. */
CABLEDYN_API void CableDyn_GetFluidNodeCoordinates(void *handle, double *r, int n_nodes,
                                                   int *err_stat);
/**
 * The samples at the published nodes, held over the following Steps until replaced: fluid
 * velocity (m/s, current plus waves) and local acceleration (m/s2), 3 per node, and the
 * height of the free surface above node i, waterline_z[i] (m, global z; a node or load point
 * above it is dry). Atomic: a NULL array, a wrong n_nodes or a non-finite value is
 * CD_C_BAD_INPUT and the held samples stay. Before the first Step the samples are part of
 * the initial condition (the initial accelerations are re-solved in them).
 */
CABLEDYN_API void CableDyn_UpdateNodeFluidFields(void *handle, const double *fluid_velocity,
                                                 const double *fluid_acceleration,
                                                 const double *waterline_z, int n_nodes,
                                                 int *err_stat);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_CAPI_H */
