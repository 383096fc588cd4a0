/**
 * @file MoorDyn2.h
 * @brief CableDyn's MoorDyn v2 face: MoorDyn v2.7's system API (same names, signatures and
 *        status codes) implemented over CableDyn's core. A host written for MoorDyn v2
 *        compiles against this header and links libcabledyn unchanged. Where CableDyn means
 *        something different on purpose it is said here and in docs/capi.md.
 *
 * Every int function returns MOORDYN_SUCCESS or a negative MOORDYN_* code; a failure logs
 * a message naming the function, the argument and the value (MoorDyn_SetLogFile,
 * MoorDyn_SetVerbosity). No exception crosses this interface.
 */
#ifndef CABLEDYN_MOORDYN2_H
#define CABLEDYN_MOORDYN2_H

#include "MoorDynAPI.h"
#include "Waves.h"
#include "Seafloor.h"
#include "Point.h"
#include "Rod.h"
#include "Line.h"
#include "Body.h"

#include <stdlib.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** A mooring system: one CableDyn model built from a deck. */
typedef struct MoorDynSystemOpaque* MoorDyn;

/** Reads and validates the deck (MoorDyn v2 or CableDyn format) and builds the model; the
 *  statics wait for MoorDyn_Init. NULL on failure (the reason is printed on stderr). */
MoorDyn DECLDIR MoorDyn_Create(const char* infilename);

/** Number of coupled DOFs: 3 per Coupled/Vessel point, in POINTS order. */
int DECLDIR MoorDyn_NCoupledDOF(MoorDyn system, unsigned int* n);

/** Messages at or above this level go to stderr (MOORDYN_NO_OUTPUT: none). */
int DECLDIR MoorDyn_SetVerbosity(MoorDyn system, int verbosity);
/** Opens (truncates) a log file; NULL or "" closes it. */
int DECLDIR MoorDyn_SetLogFile(MoorDyn system, const char* log_path);
/** Messages at or above this level go to the log file. */
int DECLDIR MoorDyn_SetLogLevel(MoorDyn system, int verbosity);
/** Writes msg at level through the system's logger. */
int DECLDIR MoorDyn_Log(MoorDyn system, int level, const char* msg);

/**
 * Static equilibrium with the coupled points at x (NCoupledDOF values, m), then the initial
 * accelerations with the coupled points moving at xd (m/s). Differs from MoorDyn on purpose:
 * xd is the initial velocity of the dynamics, not a drift applied while the statics relax.
 */
int DECLDIR MoorDyn_Init(MoorDyn system, const double* x, const double* xd);
/** As MoorDyn_Init without the initial-condition solve of the free points: Free/Connect
 *  points start at their deck positions, at rest (each line is still solved statically with
 *  its ends held there). */
int DECLDIR MoorDyn_Init_NoIC(MoorDyn system, const double* x, const double* xd);

/**
 * Advances from *t to *t + *dt with every coupled point moving linearly from x at velocity
 * xd (the start-of-step state, MoorDyn's meaning), its acceleration the change of xd since
 * the previous call over *dt; writes the coupled forces f (N, by the lines on the points)
 * and *t += *dt. The step is CableDyn's implicit step over the whole *dt (halved on a
 * convergence failure), not a CFL-limited explicit sub-stepping. *dt <= 0 only returns the
 * current forces. Each call is committed.
 */
int DECLDIR MoorDyn_Step(MoorDyn system, const double* x, const double* xd, double* f, double* t,
                         double* dt);

/** Releases the system; the handle and every object handle of it become invalid. */
int DECLDIR MoorDyn_Close(MoorDyn system);

/** The system's fluid kinematics (NULL for a bad handle). */
MoorDynWaves DECLDIR MoorDyn_GetWaves(MoorDyn system);
/** The system's seabed (NULL for a bad handle). */
MoorDynSeafloor DECLDIR MoorDyn_GetSeafloor(MoorDyn system);

/** @{ External wave kinematics: the host samples the fluid at the line nodes. */
/** Switches the lines to host-sampled fluid fields (held over each step); *n is the number of
 *  sampling points: every node of every line, lines in deck order, nodes from AttachA. */
int DECLDIR MoorDyn_ExternalWaveKinInit(MoorDyn system, unsigned int* n);
/** Number of sampling points (0 before MoorDyn_ExternalWaveKinInit). */
int DECLDIR MoorDyn_ExternalWaveKinGetN(MoorDyn system, unsigned int* n);
/** The sampling points' coordinates (3 n values, m): the nodes' current positions. */
int DECLDIR MoorDyn_ExternalWaveKinGetCoordinates(MoorDyn system, double* r);
/** Deprecated name of MoorDyn_ExternalWaveKinGetCoordinates. */
static inline int DEPRECATED MoorDyn_GetWaveKinCoordinates(MoorDyn system, double* r)
{
	return MoorDyn_ExternalWaveKinGetCoordinates(system, r);
}
/** Fluid velocity U and acceleration Ud (3 n values each) at the sampling points, taken at
 *  time t and held until the next call. Set after MoorDyn_Init and before the first step,
 *  they are part of the initial condition (the initial accelerations are solved in them). */
int DECLDIR MoorDyn_ExternalWaveKinSet(MoorDyn system, const double* U, const double* Ud, double t);
/** Deprecated name of MoorDyn_ExternalWaveKinSet. */
static inline int DEPRECATED MoorDyn_SetWaveKin(MoorDyn system, const double* U, const double* Ud,
                                                double t)
{
	return MoorDyn_ExternalWaveKinSet(system, U, Ud, t);
}
/** @} */

/** Objects: counts, and handles by 1-based index (NULL and a message when out of range). */
int DECLDIR MoorDyn_GetNumberBodies(MoorDyn system, unsigned int* n);
MoorDynBody DECLDIR MoorDyn_GetBody(MoorDyn system, unsigned int b);
int DECLDIR MoorDyn_GetNumberRods(MoorDyn system, unsigned int* n);
MoorDynRod DECLDIR MoorDyn_GetRod(MoorDyn system, unsigned int r);
int DECLDIR MoorDyn_GetNumberPoints(MoorDyn system, unsigned int* n);
MoorDynPoint DECLDIR MoorDyn_GetPoint(MoorDyn system, unsigned int c);
int DECLDIR MoorDyn_GetNumberLines(MoorDyn system, unsigned int* n);
MoorDynLine DECLDIR MoorDyn_GetLine(MoorDyn system, unsigned int l);

/** Horizontal and vertical tensions at AttachB ("fairlead") and AttachA ("anchor") of the
 *  first *numLines lines (FAST v7's interface), from the force of the line on each end point:
 *  the horizontal magnitude, and the vertical part positive when the line pulls AttachB down
 *  and AttachA up. MoorDyn subtracts the end node's lumped weight; CableDyn does not. */
int DECLDIR MoorDyn_GetFASTtens(MoorDyn system, const int* numLines, float FairHTen[],
                                float FairVTen[], float AnchHTen[], float AnchVTen[]);

/** After Init: detaches the line's end attached to that point onto a new massless free point
 *  at the point's current motion (MoorDyn's copy keeps the point's mass). Not attached there, a
 *  NULL or foreign handle: MOORDYN_INVALID_VALUE; a bending cable: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_BreakLine(MoorDyn system, MoorDynPoint point, MoorDynLine line);

/** The largest step CableDyn takes in one go: the deck's dtM (or dtOut, or 0.01 s); a
 *  MoorDyn_Step longer than it is split into equal steps no longer than it. */
int DECLDIR MoorDyn_GetDt(MoorDyn system, double* dt);
/** Sets that step (> 0, finite). */
int DECLDIR MoorDyn_SetDt(MoorDyn system, double dt);
/** CableDyn's implicit step has no CFL limit: the value is stored and answered, unused. */
int DECLDIR MoorDyn_GetCFL(MoorDyn system, double* cfl);
int DECLDIR MoorDyn_SetCFL(MoorDyn system, double cfl);
/** The scheme's name, "generalised-alpha"; *name_len (if not NULL) gets its size with the
 *  NUL; name (if not NULL) must hold that many bytes. */
int DECLDIR MoorDyn_GetTimeScheme(MoorDyn system, char* name, size_t* name_len);
/** Only CableDyn's scheme is built: its name (or "generalized-alpha") is accepted, any
 *  other (MoorDyn's "RK4", "Euler", ...) is MOORDYN_INVALID_VALUE with a message. */
int DECLDIR MoorDyn_SetTimeScheme(MoorDyn system, const char* name);

/** The committed state (the core checkpoint record) to / from a file. */
int DECLDIR MoorDyn_SaveState(MoorDyn system, const char* filepath);
int DECLDIR MoorDyn_LoadState(MoorDyn system, const char* filepath);
/** The committed state as 64-bit words: *size (if not NULL) gets the byte count, data (if
 *  not NULL) must hold *size bytes. */
int DECLDIR MoorDyn_Serialize(MoorDyn system, size_t* size, uint64_t* data);
/** Restores a MoorDyn_Serialize record (validated: size, checksum, model fingerprint). */
int DECLDIR MoorDyn_Deserialize(MoorDyn system, const uint64_t* data);
/** As SaveState / LoadState: the whole state of a CableDyn system is its checkpoint. */
int DECLDIR MoorDyn_Save(MoorDyn system, const char* filepath);
int DECLDIR MoorDyn_Load(MoorDyn system, const char* filepath);

/** CableDyn is built without VTK: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_SaveVTK(MoorDyn system, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN2_H */
