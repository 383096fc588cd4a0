/**
 * @file MoorDyn_C.h
 * @brief OpenFAST's MoorDyn C-binding face of libcabledyn: MD_C_Init, MD_C_UpdateStates,
 *        MD_C_CalcOutput, MD_C_End and MD_C_SetWaveFieldData with the argument lists of OpenFAST's
 *        modules/moordyn/src/MoorDyn_C_Binding.f90 (ISO_C_BINDING), so a host written for
 *        that library (OpenFAST's pyOpenFAST.moordyn ctypes layer, a C program) runs CableDyn
 *        by loading libcabledyn instead. See docs/capi.md, "The OpenFAST MoorDyn C binding".
 *
 * Conventions (fixed by the Fortran binding):
 *  - every argument is passed by reference (Fortran without VALUE), including scalars;
 *  - kinematics, loads and output channels are float; times and the time step double;
 *  - one 6-DOF interface node: position x, y, z (m) and ZYX Euler angles Rx, Ry, Rz (rad),
 *    translational and angular velocity (global frame, m/s, rad/s) and acceleration;
 *  - error status ErrID_None (0) ... ErrID_Fatal (4); the message buffer holds
 *    MD_C_ERRMSG_LEN (8197) characters and receives a NUL-terminated text ("" on success);
 *  - the binding is one process-wide instance, as the Fortran module's global data is: a
 *    second MD_C_Init replaces the first; calls are serialised by a lock.
 */
#ifndef CABLEDYN_MOORDYN_C_H
#define CABLEDYN_MOORDYN_C_H

#if defined(_WIN32)
#  if defined(CABLEDYN_BUILDING_LIBRARY)
#    define CABLEDYN_MD_C_API __declspec(dllexport)
#  else
#    define CABLEDYN_MD_C_API __declspec(dllimport)
#  endif
#else
#  define CABLEDYN_MD_C_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/** OpenFAST's error levels (NWTC_Base ErrID_*); ErrID_Fatal is OpenFAST's AbortErrLev. */
#define MD_C_ERRID_NONE 0
#define MD_C_ERRID_INFO 1
#define MD_C_ERRID_WARN 2
#define MD_C_ERRID_SEVERE 3
#define MD_C_ERRID_FATAL 4

/** Error message buffer: ErrMsgLen (8196) characters plus the NUL (ErrMsgLen_C). */
#define MD_C_ERRMSG_LEN 8197
/** Width of one channel name or unit field (ChanLen), blank-padded, not NUL-terminated. */
#define MD_C_CHANNEL_LEN 20
/** Channel name and unit buffers: ChanLen * 1000 characters, as the binding declares them;
 *  the names of n channels take 20 n + 1 characters, so at most 999 channels fit. */
#define MD_C_CHANNEL_BUFFER_LEN 20000
#define MD_C_MAX_CHANNELS 999

/**
 * Reads the deck, builds the model with its coupled points carried by the interface node at
 * its initial pose, and solves the static equilibrium.
 * @param input_file_passed        1: *input_file_string is the deck's text, lines separated by
 *                                 NUL characters; otherwise it is the deck's path
 * @param input_file_string        pointer to the text or path (a char* passed by reference)
 * @param input_file_string_length its length in bytes (>= 1)
 * @param dt                       coupling time step (s), > 0; every MD_C_UpdateStates steps dt
 * @param g, rho, depth            gravity (m/s^2), water density (kg/m^3), water depth (m, > 0);
 *                                 used where the deck does not set g, rhoW, WtrDpth
 * @param ptfm_init                initial pose x, y, z (m), Rx, Ry, Rz (rad, ZYX Euler)
 * @param interp_order             1 (linear) or 2 (quadratic)
 * @param num_channels             out: the number of OUTPUTS channels
 * @param channel_names, channel_units out: MD_C_CHANNEL_BUFFER_LEN characters each: 20 per
 *                                 channel, blank-padded, then one NUL
 * @param err_stat, err_msg        out: MD_C_ERRID_*; MD_C_ERRMSG_LEN characters
 */
CABLEDYN_MD_C_API void MD_C_Init(const int *input_file_passed, const char *const *input_file_string,
                                 const int *input_file_string_length, const double *dt, const float *g,
                                 const float *rho, const float *depth, const float ptfm_init[6],
                                 const int *interp_order, int *num_channels, char *channel_names,
                                 char *channel_units, int *err_stat, char *err_msg);

/**
 * Advances the state from time to time_next with the node's motion at time_next. A call
 * whose time equals the previous call's is a correction: the state is first restored to
 * what it was at time, then stepped again with the new motion.
 * @param time, time_next          s; time_next - time must equal the dt given to MD_C_Init
 * @param positions, velocities, accelerations  6 each: x, y, z, Rx, Ry, Rz; their velocities
 *                                 (m/s, angular velocity rad/s); their accelerations
 */
CABLEDYN_MD_C_API void MD_C_UpdateStates(const double *time, const double *time_next, const float positions[6],
                                         const float velocities[6], const float accelerations[6], int *err_stat,
                                         char *err_msg);

/**
 * Loads of the current state with the node at the given motion: forces[0..2] the force of
 * the lines on the node (N), forces[3..5] their moment about the node's position (N m);
 * outputs[num_channels] the OUTPUTS channels (SI, angles in degrees). Does not change the
 * state.
 */
CABLEDYN_MD_C_API void MD_C_CalcOutput(const double *time, const float positions[6], const float velocities[6],
                                       const float accelerations[6], float forces[6], float *outputs, int *err_stat,
                                       char *err_msg);

/**
 * OpenFAST's hand-over of a SeaState wave field (the c_ptr of SeaSt_C_GetWaveFieldPointer),
 * called before MD_C_Init; no status, as in the binding. The field is a Fortran object of
 * OpenFAST's SeaState module, which this library cannot sample: a deck asking for it
 * (WaterKin SEASTATE) is refused by MD_C_Init with ErrID_Fatal and a message, and a deck that
 * does not ask for it never reads it. NULL withdraws it.
 */
CABLEDYN_MD_C_API void MD_C_SetWaveFieldData(const void *wave_field);

/** Releases the model. Without a model it does nothing and succeeds. */
CABLEDYN_MD_C_API void MD_C_End(int *err_stat, char *err_msg);

#ifdef __cplusplus
}
#endif

#endif /* CABLEDYN_MOORDYN_C_H */
