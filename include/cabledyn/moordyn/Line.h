/**
 * @file Line.h
 * @brief MoorDyn v2.7's line getters and setters over CableDyn's lines of both kinds, EI = 0
 *        lines and bending cables (EI > 0), numbered together in deck LINES order. Node i is
 *        counted from AttachA as the deck wrote it (node 0 at AttachA, node N at AttachB),
 *        whatever end CableDyn calls A internally. The node loads are defined in docs/capi.md,
 *        "The MoorDyn face".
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
/** Net force (N) on node i at the committed state, after Init: tension + weight + drag +
 *  Froude-Krylov + seabed (no added-mass reaction); a bending cable's f_ext - f_int on the
 *  node's position. */
int DECLDIR MoorDyn_GetLineNodeForce(MoorDynLine l, unsigned int i, double f[3]);
/** Tension vector (N) at node i, pointing from node i toward AttachB: the adjacent
 *  segment's at an end, the mean of the two adjacent segments inside. */
int DECLDIR MoorDyn_GetLineNodeTen(MoorDynLine l, unsigned int i, double t[3]);
/** Bending force (N) on node i, minus the gradient of the bending energy with respect to the
 *  node's position: 0 on an EI = 0 line. */
int DECLDIR MoorDyn_GetLineNodeBendStiff(MoorDynLine l, unsigned int i, double t[3]);
/** Weight less buoyancy (N) of node i's share of the line (half of each adjacent element);
 *  EI = 0 lines after Init: the part above the free surface without buoyancy. */
int DECLDIR MoorDyn_GetLineNodeWeight(MoorDynLine l, unsigned int i, double f[3]);
/** Morison drag (N) on node i (EI = 0 lines after Init; a bending cable: NON_IMPLEMENTED). */
int DECLDIR MoorDyn_GetLineNodeDrag(MoorDynLine l, unsigned int i, double f[3]);
/** Froude-Krylov force (N), (1 + Ca) rho V of the fluid acceleration, on node i (EI = 0 lines
 *  after Init; a bending cable: MOORDYN_NON_IMPLEMENTED). */
int DECLDIR MoorDyn_GetLineNodeFroudeKrilov(MoorDynLine l, unsigned int i, double f[3]);
/** Seabed contact and friction force (N) on node i (EI = 0 lines after Init; a bending cable:
 *  MOORDYN_NON_IMPLEMENTED). */
int DECLDIR MoorDyn_GetLineNodeSeabedForce(MoorDynLine l, unsigned int i, double f[3]);
/** Curvature (1/m) at node i: EI = 0, the discrete turning angle of the adjacent segments;
 *  a bending cable, the larger one-sided centreline curvature. */
int DECLDIR MoorDyn_GetLineNodeCurv(MoorDynLine l, unsigned int i, double* c);
/** Lumped mass matrix (kg) of node i after Init, structural plus added mass: the node's block
 *  row of the consistent mass summed (a bending cable: over the position columns). */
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
