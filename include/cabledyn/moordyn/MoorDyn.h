/**
 * @file MoorDyn.h
 * @brief MoorDyn v1's API (the FAST v7 coupling) over the v2 face: one process-wide system,
 *        created by MoorDynInit and released by MoorDynClose. A v1 host compiles unchanged.
 *        Indices are MoorDyn v1's: lines and points 1-based in deck order.
 */
#ifndef CABLEDYN_MOORDYN_H
#define CABLEDYN_MOORDYN_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Creates the system from the deck (NULL: "Mooring/lines.txt") and initialises it with the
 *  coupled positions x and velocities xd (MoorDyn_Init). Replaces a system still open. */
int DECLDIR MoorDynInit(const double x[], const double xd[], const char* infilename);
/** MoorDyn_Step on the v1 system. */
int DECLDIR MoorDynStep(const double x[], const double xd[], double f[], double* t, double* dt);
/** MoorDyn_Close on the v1 system. */
int DECLDIR MoorDynClose(void);
/** MoorDyn_ExternalWaveKinInit: the number of sampling points (negative: error code). */
int DECLDIR externalWaveKinInit(void);
/** MoorDyn_ExternalWaveKinGetCoordinates. */
void DECLDIR getWaveKinCoordinates(double r_out[]);
/** MoorDyn_ExternalWaveKinSet. */
void DECLDIR setWaveKin(const double U_in[], const double Ud_in[], double t_in);
/** Tension magnitude at AttachB of line l (1-based); negative on error. */
double DECLDIR GetFairTen(int);
/** MoorDyn_GetFASTtens. */
int DECLDIR GetFASTtens(int* numLines, float FairHTen[], float FairVTen[], float AnchHTen[],
                        float AnchVTen[]);
/** Position and force of point l (1-based). */
int DECLDIR GetPointPos(int l, double pos[3]);
int DECLDIR GetPointForce(int l, double force[3]);
/** Position of node NodeNum (0 at AttachA) of line LineNum (1-based). */
int DECLDIR GetNodePos(int LineNum, int NodeNum, double pos[3]);
/** MoorDyn v1's output hook: CableDyn's face writes no output files, so it does nothing. */
void DECLDIR AllOutput(double, double);
/** Non-zero: the v1 system prints nothing on the console (verbosity MOORDYN_NO_OUTPUT). */
void DECLDIR SetDisableConsole(int disable);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN_H */
