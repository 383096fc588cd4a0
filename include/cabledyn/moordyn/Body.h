/**
 * @file Body.h
 * @brief MoorDyn v2.7's body getters over the MoorDyn face's Coupled bodies.
 *
 * A deck's `Coupled` (or `Vessel`) BODIES rows are the face's bodies; free and `CoupledPinned`
 * bodies are refused by MoorDyn_Create with their deck line. The host moves a Coupled body
 * through 6 entries of MoorDyn_Init / MoorDyn_Step's x and xd (the bodies come first in x,
 * BODIES order, then the Coupled/Vessel points): x y z (m) and MoorDyn's angles rx ry rz
 * (rad, R = Rx(rx) Ry(ry) Rz(rz)); xd the velocity and the angular velocity (global axes),
 * the angles moving linearly at xd[3..5] over the step, as MoorDyn does. It takes 6 loads in f:
 * the force and the moment about its reference point of the lines on its `Body<N>` points.
 */
#ifndef CABLEDYN_MOORDYN_BODY_H
#define CABLEDYN_MOORDYN_BODY_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C" {
#endif

/** A body of a system (from MoorDyn_GetBody); owned by the system. */
typedef struct MoorDynBodyOpaque* MoorDynBody;

/** Deck id of the body. */
int DECLDIR MoorDyn_GetBodyID(MoorDynBody b, int* id);
/** MoorDyn's type code: -1 (coupled), the only kind the face builds. */
int DECLDIR MoorDyn_GetBodyType(MoorDynBody b, int* t);
/** Pose (x y z, m; rx ry rz, rad, MoorDyn's XYZ Euler angles of the attitude: rx, rz in
 *  [-pi, pi], ry in [-pi/2, pi/2]) and rates (velocity, angular velocity) at the system time:
 *  the deck pose at rest before MoorDyn_Init, the host's x + xd dt and xd after a step. */
int DECLDIR MoorDyn_GetBodyState(MoorDynBody b, double r[6], double rd[6]);
/** Position of the reference point (m). */
int DECLDIR MoorDyn_GetBodyPos(MoorDynBody b, double r[3]);
/** Attitude angles rx ry rz (rad), as in MoorDyn_GetBodyState. */
int DECLDIR MoorDyn_GetBodyAngle(MoorDynBody b, double r[3]);
/** Velocity of the reference point (m/s). */
int DECLDIR MoorDyn_GetBodyVel(MoorDynBody b, double rd[3]);
/** Angular velocity (rad/s, global axes): the host's xd[3..5]. */
int DECLDIR MoorDyn_GetBodyAngVel(MoorDynBody b, double rd[3]);
/** Force (N) and moment (N m, about the reference point, global axes) of the lines on the
 *  body's points, their end inertia included: the body's 6 entries of MoorDyn_Step's f.
 *  After MoorDyn_Init only. */
int DECLDIR MoorDyn_GetBodyForce(MoorDynBody b, double f[6]);
/** Mass matrix (global axes, about the reference point) of the EI = 0 lines' end nodes on the
 *  body's points: the end-node blocks of each line's mass matrix (structural and added mass,
 *  cross blocks of a line with both ends on the body included), each moved to the reference
 *  point as [I; hat(a)] M [I, -hat(a)]. The body itself is massless (a Coupled body), and the
 *  points' Mass/Volume columns are not used. Bending cables' ends are not included (their
 *  force in f has no end inertia either). After MoorDyn_Init only. */
int DECLDIR MoorDyn_GetBodyM(MoorDynBody b, double m[6][6]);
/** CableDyn is built without VTK: MOORDYN_NON_IMPLEMENTED. */
int DECLDIR MoorDyn_SaveBodyVTK(MoorDynBody b, const char* filename);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN_BODY_H */
