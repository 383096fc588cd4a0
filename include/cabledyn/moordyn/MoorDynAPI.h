/**
 * @file MoorDynAPI.h
 * @brief CableDyn's MoorDyn v2 face: the export macro, log levels and status codes of
 *        MoorDyn v2.7's C API (same names and values), so a MoorDyn host compiles unchanged
 *        against libcabledyn. See docs/capi.md, "The MoorDyn face".
 */
#ifndef CABLEDYN_MOORDYN_API_H
#define CABLEDYN_MOORDYN_API_H

/* Exported with default visibility: libcabledyn builds with hidden visibility. */
#ifndef DECLDIR
#  if defined(_WIN32)
#    if defined(CABLEDYN_BUILDING_LIBRARY)
#      define DECLDIR __declspec(dllexport)
#    else
#      define DECLDIR __declspec(dllimport)
#    endif
#  else
#    define DECLDIR __attribute__((visibility("default")))
#  endif
#endif

#ifndef PARAM_UNUSED
#  if defined(__GNUC__) || defined(__clang__)
#    define PARAM_UNUSED __attribute__((__unused__))
#  else
#    define PARAM_UNUSED
#  endif
#endif

#ifndef DEPRECATED
#  if defined(_MSC_VER)
#    define DEPRECATED __declspec(deprecated)
#  elif defined(__GNUC__) || defined(__clang__)
#    define DEPRECATED __attribute__((__deprecated__))
#  else
#    define DEPRECATED
#  endif
#endif

#ifndef XSTR
#  define XSTR(s) STR(s)
#endif
#ifndef STR
#  define STR(s) #s
#endif

/* Message levels of MoorDyn_SetVerbosity / MoorDyn_SetLogLevel / MoorDyn_Log. */
#define MOORDYN_ERR_LEVEL 3
#define MOORDYN_WRN_LEVEL 2
#define MOORDYN_MSG_LEVEL 1
#define MOORDYN_DBG_LEVEL 0
#define MOORDYN_NO_OUTPUT 4096 /* above every level: nothing is printed */

/* Status codes returned by every int function of the face. */
#define MOORDYN_SUCCESS 0
#define MOORDYN_INVALID_INPUT_FILE -1  /* the deck cannot be opened */
#define MOORDYN_INVALID_OUTPUT_FILE -2 /* a file cannot be written */
#define MOORDYN_INVALID_INPUT -3       /* the deck's content is invalid or not supported */
#define MOORDYN_NAN_ERROR -4           /* a value evaluated to NaN or a solve failed */
#define MOORDYN_MEM_ERROR -5           /* an allocation failed */
#define MOORDYN_INVALID_VALUE -6       /* a NULL handle or array, a bad index or value */
#define MOORDYN_NON_IMPLEMENTED -7     /* the feature is not built in CableDyn */
#define MOORDYN_UNHANDLED_ERROR -255   /* any other failure */

#endif /* CABLEDYN_MOORDYN_API_H */
