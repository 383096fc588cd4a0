/**
 * @file Waves.h
 * @brief MoorDyn v2.7's wave-kinematics queries over CableDyn's fluid field.
 */
#ifndef CABLEDYN_MOORDYN_WAVES_H
#define CABLEDYN_MOORDYN_WAVES_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifndef CABLEDYN_MOORDYN_SEAFLOOR_TYPE
#define CABLEDYN_MOORDYN_SEAFLOOR_TYPE
typedef struct MoorDynSeafloorOpaque* MoorDynSeafloor;
#endif

/** The fluid kinematics of a system (from MoorDyn_GetWaves); owned by the system. */
typedef struct MoorDynWavesOpaque* MoorDynWaves;

/**
 * Fluid velocity U (m/s), acceleration Ud (m/s^2), surface elevation zeta (m) and dynamic
 * pressure PDyn (Pa) at (x, y, z) and the system's current time: the steady current of the
 * deck, or the host's samples (MoorDyn_ExternalWaveKinSet) at the nearest published node.
 * seafloor may be NULL. Any output pointer may be NULL.
 */
int DECLDIR MoorDyn_GetWavesKin(MoorDynWaves waves, double x, double y, double z, double U[3],
                                double Ud[3], double* zeta, double* PDyn, MoorDynSeafloor seafloor);

/** Wave number k (rad/m) of the linear dispersion relation omega^2 = g k tanh(k h). A
 *  non-positive or non-finite argument gives 0. */
double DECLDIR WaveNumber(double Omega, double g, double h);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN_WAVES_H */
