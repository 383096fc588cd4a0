/**
 * @file Line.h
 * @brief MoorDyn v2.7's line getters and setters over CableDyn's EI = 0 lines. Node i is
 *        counted from AttachA as the deck wrote it (node 0 at AttachA, node N at AttachB),
 *        whatever end CableDyn calls A internally.
 */
#ifndef CABLEDYN_MOORDYN_LINE_H
#define CABLEDYN_MOORDYN_LINE_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A line of a system (from MoorDyn_GetLine); owned by the system. */
typedef struct MoorDynLineOpaque* MoorDynLine;

/** Deck id of the line. */
int DECLDIR MoorDyn_GetLineID(MoorDynLine l, int* id);
/** Number of segments N. */
int DECLDIR MoorDyn_GetLineN(MoorDynLine l, unsigned int* n);
/** Number of nodes, N + 1. */
int DECLDIR MoorDyn_GetLineNumberNodes(MoorDynLine l, unsigned int* n);
/** Unstretched length (m). */
int DECLDIR MoorDyn_GetLineUnstretchedLength(MoorDynLine l, double* ul);
/** After Init: the whole line's unstretched length is ul from now on, every segment ul / N,
 *  at once (the next step starts from the current positions); the rate set before is kept.
 *  Mass per unstretched metre stays. ul not positive and finite: MOORDYN_INVALID_VALUE; a
 *  bending cable: MOORDYN_NON_IMPLEMENTED (docs/capi.md "Line setters"). */
int DECLDIR MoorDyn_SetLineUnstretchedLength(MoorDynLine l, double ul);
/** After Init: L(t) = L + v (t - now) from the current length L on, every segment alike; each
 *  implicit step takes L at its ends, blended at its alpha level. Not finite:
 *  MOORDYN_INVALID_VALUE; a bending cable: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_SetLineUnstretchedLengthVel(MoorDynLine l, double v);
/** 1 when every section of the line has a constant EA. */
int DECLDIR MoorDyn_IsLineConstantEA(MoorDynLine l, int* b);
/** The line's constant EA (N); MOORDYN_INVALID_VALUE if its sections differ. */
int DECLDIR MoorDyn_GetLineConstantEA(MoorDynLine l, double* EA);
/** After Init: every segment's EA from now on (positive and finite, else
 *  MOORDYN_INVALID_VALUE; BA unchanged); a bending cable: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_SetLineConstantEA(MoorDynLine l, double EA);
/** Pressure bending is not modelled: always 0. */
int DECLDIR MoorDyn_IsLinePressBend(MoorDynLine l, int* b);
/** Pressure bending (which MoorDyn applies to EI = 0 lines too) is not built: 0 is
 *  accepted, 1 is MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_SetLinePressBend(MoorDynLine l, int b);
/** Internal pressure is not modelled: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_SetLinePressInt(MoorDynLine l, const double* p);
/** Position (m) of node i. */
int DECLDIR MoorDyn_GetLineNodePos(MoorDynLine l, unsigned int i, double pos[3]);
/** Velocity (m/s) of node i. */
int DECLDIR MoorDyn_GetLineNodeVel(MoorDynLine l, unsigned int i, double vel[3]);
/** Not kept by CableDyn's implicit step (no per-node net force): MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_GetLineNodeForce(MoorDynLine l, unsigned int i, double f[3]);
/** Tension vector (N) at node i, pointing from node i toward AttachB: the adjacent
 *  segment's at an end, the mean of the two adjacent segments inside. */
int DECLDIR MoorDyn_GetLineNodeTen(MoorDynLine l, unsigned int i, double t[3]);
/** Bending force of node i: 0 on an EI = 0 line. */
int DECLDIR MoorDyn_GetLineNodeBendStiff(MoorDynLine l, unsigned int i, double t[3]);
/** Weight less buoyancy (N) of node i's lumped share of the line. */
int DECLDIR MoorDyn_GetLineNodeWeight(MoorDynLine l, unsigned int i, double f[3]);
/** Not separated in CableDyn's node loads: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_GetLineNodeDrag(MoorDynLine l, unsigned int i, double f[3]);
/** Not separated in CableDyn's node loads: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_GetLineNodeFroudeKrilov(MoorDynLine l, unsigned int i, double f[3]);
/** Not separated in CableDyn's node loads: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_GetLineNodeSeabedForce(MoorDynLine l, unsigned int i, double f[3]);
/** Curvature (1/m) at node i from the discrete turning angle of the adjacent segments. */
int DECLDIR MoorDyn_GetLineNodeCurv(MoorDynLine l, unsigned int i, double* c);
/** Not separated in CableDyn's node loads: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_GetLineNodeM(MoorDynLine l, unsigned int i, double m[3][3]);
/** Magnitude (N) of the tension at node N (AttachB). */
int DECLDIR MoorDyn_GetLineFairTen(MoorDynLine l, double* t);
/** Largest node tension magnitude (N) over nodes 0 .. N-1. */
int DECLDIR MoorDyn_GetLineMaxTen(MoorDynLine l, double* t);
/** CableDyn is built without VTK: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_SaveLineVTK(MoorDynLine l, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN_LINE_H */
