/**
 * @file Body.h
 * @brief MoorDyn v2.7's body getters. The MoorDyn face builds no bodies (a deck with BODIES
 *        is refused), so no body handle can be obtained: every call returns
 *        MOORDYN_INVALID_VALUE.
 */
#ifndef CABLEDYN_MOORDYN_BODY_H
#define CABLEDYN_MOORDYN_BODY_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A body of a system (never obtained in CableDyn). */
typedef struct MoorDynBodyOpaque* MoorDynBody;

int DECLDIR MoorDyn_GetBodyID(MoorDynBody b, int* id);
int DECLDIR MoorDyn_GetBodyType(MoorDynBody b, int* t);
int DECLDIR MoorDyn_GetBodyState(MoorDynBody b, double r[6], double rd[6]);
int DECLDIR MoorDyn_GetBodyPos(MoorDynBody b, double r[3]);
int DECLDIR MoorDyn_GetBodyAngle(MoorDynBody b, double r[3]);
int DECLDIR MoorDyn_GetBodyVel(MoorDynBody b, double rd[3]);
int DECLDIR MoorDyn_GetBodyAngVel(MoorDynBody b, double rd[3]);
int DECLDIR MoorDyn_GetBodyForce(MoorDynBody b, double f[6]);
int DECLDIR MoorDyn_GetBodyM(MoorDynBody b, double m[6][6]);
int DECLDIR MoorDyn_SaveBodyVTK(MoorDynBody b, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN_BODY_H */
