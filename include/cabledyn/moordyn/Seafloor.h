/**
 * @file Seafloor.h
 * @brief MoorDyn v2.7's seafloor queries over CableDyn's seabed (flat or bathymetry).
 *        Depths are positive numbers (m below still water).
 */
#ifndef CABLEDYN_MOORDYN_SEAFLOOR_H
#define CABLEDYN_MOORDYN_SEAFLOOR_H

#include "MoorDynAPI.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifndef CABLEDYN_MOORDYN_SEAFLOOR_TYPE
#define CABLEDYN_MOORDYN_SEAFLOOR_TYPE
/** The seabed of a system (from MoorDyn_GetSeafloor); owned by the system. */
typedef struct MoorDynSeafloorOpaque* MoorDynSeafloor;
#endif

/** Water depth (m, positive) of the seabed below (x, y). */
int DECLDIR MoorDyn_GetDepthAt(MoorDynSeafloor seafloor, double x, double y, double* depth);
/** Mean water depth (m) over the bathymetry grid nodes (the flat depth without a grid). */
int DECLDIR MoorDyn_GetAverageDepth(MoorDynSeafloor seafloor, double* avgDepth);
/** Smallest water depth (m) of the seabed (the flat depth without a grid). */
int DECLDIR MoorDyn_GetMinDepth(MoorDynSeafloor seafloor, double* minDepth);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN_SEAFLOOR_H */
