/*
 * harness.h: what the C programs in tests/c (memcheck_harness.c, reload_harness.c, cosim_master.c)
 * share: the system and FMI 2 headers, STR, the formatting of a log message, the name of an
 * fmi2Status, the callback functions handed to fmi2Instantiate, dlopen, and the loading of a table
 * of FMI 2 functions with dlsym.
 * Include it first, before any system header (it defines _GNU_SOURCE), as "harness.h": the folder
 * of the including .c file is searched first, so no -I is needed for it.
 *
 * The FMI headers are fmi-sys's copy of the standard's; FMI2_FUNCTION_PREFIX must be unset so
 * that the names looked up with dlsym are the plain fmi2... ones a shared-library FMU exports.
 */
#ifndef ROTORDROP_TESTS_C_HARNESS_H
#define ROTORDROP_TESTS_C_HARNESS_H

#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifdef FMI2_FUNCTION_PREFIX
#error "compile without FMI2_FUNCTION_PREFIX: the FMU exports unprefixed fmi2... names"
#endif
#include "fmi2Functions.h"

/* STR(fmi2Name): "fmi2Name" (fmi2Functions.h defines fmi2Name as a macro: it is expanded first,
 * to itself since FMI2_FUNCTION_PREFIX is unset). */
#define STR_(x) #x
#define STR(x) STR_(x)

/* In a logger (an fmi2CallbackLogger: variadic after `message`): formats the message and its
 * arguments into the char array `buf` (truncated to its size); a NULL message reads `null_text`. */
#define HARNESS_FORMAT_LOG(buf, message, null_text)                                               \
    do {                                                                                          \
        va_list ap_;                                                                              \
        va_start(ap_, message);                                                                   \
        vsnprintf((buf), sizeof(buf), (message) ? (message) : (null_text), ap_);                  \
        va_end(ap_);                                                                              \
    } while (0)

/* "fmi2OK", "fmi2Warning", ... for a status; "(unknown status)" for a value outside the enum. */
static inline const char *harness_status_name(fmi2Status s) {
    switch (s) {
    case fmi2OK: return "fmi2OK";
    case fmi2Warning: return "fmi2Warning";
    case fmi2Discard: return "fmi2Discard";
    case fmi2Error: return "fmi2Error";
    case fmi2Fatal: return "fmi2Fatal";
    case fmi2Pending: return "fmi2Pending";
    }
    return "(unknown status)";
}

/* The callback functions for fmi2Instantiate: `logger`, calloc and free, no stepFinished (the
 * steps are synchronous), `env` as the component environment (passed back to the logger). */
static inline void harness_callbacks(fmi2CallbackFunctions *cb, fmi2CallbackLogger logger,
                                     fmi2ComponentEnvironment env) {
    cb->logger = logger;
    cb->allocateMemory = calloc;
    cb->freeMemory = free;
    cb->stepFinished = NULL;
    cb->componentEnvironment = env;
}

/* dlopen(path, RTLD_NOW | RTLD_LOCAL), as an importer loads an FMU's library. When that fails:
 * NULL, after a line on stderr: `what` (a printf format, with its arguments) and ": DLERROR". */
__attribute__((format(printf, 2, 3)))
static inline void *harness_dlopen(const char *path, const char *what, ...) {
    void *lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        const char *error = dlerror();
        va_list ap;
        va_start(ap, what);
        vfprintf(stderr, what, ap);
        va_end(ap);
        fprintf(stderr, ": %s\n", error);
    }
    return lib;
}

/* Looks `name` up in `lib` and stores it in the function pointer at `slot`. ISO C has no
 * conversion from void * to a function pointer, so the bits are copied (POSIX makes them the
 * same). A missing symbol: "PROG: NAME is not exported" on stderr, and 0. */
static inline int harness_resolve(void *lib, const char *prog, const char *name, void *slot) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "%s: %s is not exported\n", prog, name);
        return 0;
    }
    memcpy(slot, &p, sizeof p);
    return 1;
}

/*
 * HARNESS_API(LIST): the function table of a harness. LIST is an X-macro list of the FMI 2
 * functions it calls, without the fmi2 prefix: #define LIST(X) X(Instantiate) X(DoStep) ...
 * Defines
 *   typedef struct { fmi2InstantiateTYPE *Instantiate; ... } Api;
 *   static int load_api(void *lib, const char *prog, Api *api);
 * load_api resolves every function of LIST in `lib` (a dlopen handle) into `*api`, in LIST's
 * order; at the first one missing it prints "PROG: fmi2NAME is not exported" to stderr and
 * returns 0 (1 when all are there).
 */
#define HARNESS_API_FIELD_(name) fmi2##name##TYPE *name;
#define HARNESS_API_RESOLVE_(name)                                                                \
    if (!harness_resolve(lib, prog, STR(fmi2##name), &api->name)) return 0;
#define HARNESS_API(LIST)                                                                         \
    typedef struct {                                                                              \
        LIST(HARNESS_API_FIELD_)                                                                  \
    } Api;                                                                                        \
    static int load_api(void *lib, const char *prog, Api *api) {                                  \
        LIST(HARNESS_API_RESOLVE_)                                                                \
        return 1;                                                                                 \
    }

#endif /* ROTORDROP_TESTS_C_HARNESS_H */
