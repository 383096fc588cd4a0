/**
 * @file Point.h
 * @brief MoorDyn v2.7's point getters over CableDyn's points (Fixed, Coupled/Vessel, Free).
 */
#ifndef CABLEDYN_MOORDYN_POINT_H
#define CABLEDYN_MOORDYN_POINT_H

#include "MoorDynAPI.h"
#include "Line.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A point of a system (from MoorDyn_GetPoint); owned by the system. */
typedef struct MoorDynPointOpaque* MoorDynPoint;

/** Deck id of the point. */
int DECLDIR MoorDyn_GetPointID(MoorDynPoint point, int* id);
/** MoorDyn's type code: -1 coupled (Coupled, Vessel), 0 free (Free, Connect), 1 fixed. */
int DECLDIR MoorDyn_GetPointType(MoorDynPoint point, int* t);
/** Position (m). */
int DECLDIR MoorDyn_GetPointPos(MoorDynPoint point, double pos[3]);
/** Velocity (m/s). */
int DECLDIR MoorDyn_GetPointVel(MoorDynPoint point, double v[3]);
/** Resultant force (N) of the attached line ends on the point. */
int DECLDIR MoorDyn_GetPointForce(MoorDynPoint point, double f[3]);
/** Mass matrix (kg) after Init: (m + rho V Ca) I plus the GetLineNodeM of each attached
 *  line's end node. */
int DECLDIR MoorDyn_GetPointM(MoorDynPoint point, double m[3][3]);
/** Number of line ends attached. */
int DECLDIR MoorDyn_GetPointNAttached(MoorDynPoint point, unsigned int* n);
/** Attachment i (0-based), lines of both kinds in deck order: the line and its end (0: AttachA,
 *  1: AttachB, as in the deck). */
int DECLDIR MoorDyn_GetPointAttached(MoorDynPoint point, unsigned int i, MoorDynLine* l, int* e);
/** CableDyn is built without VTK: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_SavePointVTK(MoorDynPoint point, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN_POINT_H */
