/**
 * @file Rod.h
 * @brief MoorDyn v2.7's rod getters. CableDyn builds no rods (a deck with RODS is refused),
 *        so no rod handle can be obtained: every call returns MOORDYN_INVALID_VALUE.
 */
#ifndef CABLEDYN_MOORDYN_ROD_H
#define CABLEDYN_MOORDYN_ROD_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A rod of a system (never obtained in CableDyn). */
typedef struct MoorDynRodOpaque* MoorDynRod;

int DECLDIR MoorDyn_GetRodID(MoorDynRod l, int* id);
int DECLDIR MoorDyn_GetRodType(MoorDynRod l, int* t);
int DECLDIR MoorDyn_GetRodForce(MoorDynRod l, double f[6]);
int DECLDIR MoorDyn_GetRodM(MoorDynRod l, double m[6][6]);
int DECLDIR MoorDyn_GetRodN(MoorDynRod l, unsigned int* n);
int DECLDIR MoorDyn_GetRodNumberNodes(MoorDynRod l, unsigned int* n);
int DECLDIR MoorDyn_GetRodNodePos(MoorDynRod l, unsigned int i, double pos[3]);
int DECLDIR MoorDyn_GetRodNodeVel(MoorDynRod l, unsigned int i, double vel[3]);
int DECLDIR MoorDyn_SaveRodVTK(MoorDynRod l, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN_ROD_H */
