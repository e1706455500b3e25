/*
 * fmi3_harness: drives RotorDrop's FMI 3.0 API from C for valgrind memcheck
 * (tests/python/test_native_harness.py): instantiate, configuration mode, initialization, steps,
 * the node arrays, FMU states (get, set, serialize, deserialize, free), wrong calls, reset, a
 * second instance, free, dlclose. Every status is checked; a mismatch prints "FAIL ...".
 *
 *   fmi3_harness LIB.so TOKEN RESOURCE_DIR/ NODE_COUNT_VR ARRAY_VR RB2_Y_VR
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

static int checks, failures;

#define CHECK(cond, what)                                                                         \
    do {                                                                                          \
        checks++;                                                                                 \
        if (!(cond)) {                                                                            \
            failures++;                                                                           \
            printf("FAIL %s (line %d)\n", what, __LINE__);                                        \
        }                                                                                         \
    } while (0)

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    if (status >= fmi3Error) printf("  log %s status=%d: %s\n", category, (int)status, message);
}

#define LOAD(name) name##TYPE *name = (name##TYPE *)dlsym(lib, #name)

int main(int argc, char **argv) {
    if (argc != 7) {
        fprintf(stderr, "usage: fmi3_harness LIB TOKEN RESOURCES NODE_COUNT_VR ARRAY_VR RB2_Y_VR\n");
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    LOAD(fmi3InstantiateCoSimulation);
    LOAD(fmi3FreeInstance);
    LOAD(fmi3EnterConfigurationMode);
    LOAD(fmi3ExitConfigurationMode);
    LOAD(fmi3EnterInitializationMode);
    LOAD(fmi3ExitInitializationMode);
    LOAD(fmi3DoStep);
    LOAD(fmi3GetFloat64);
    LOAD(fmi3SetInt32);
    LOAD(fmi3GetUInt64);
    LOAD(fmi3SetUInt64);
    LOAD(fmi3GetFMUState);
    LOAD(fmi3SetFMUState);
    LOAD(fmi3FreeFMUState);
    LOAD(fmi3SerializedFMUStateSize);
    LOAD(fmi3SerializeFMUState);
    LOAD(fmi3DeserializeFMUState);
    LOAD(fmi3EnterEventMode);
    LOAD(fmi3Reset);
    LOAD(fmi3Terminate);
    LOAD(fmi3GetString);
    if (!fmi3InstantiateCoSimulation || !fmi3GetString || !fmi3Reset) {
        fprintf(stderr, "missing fmi3 functions\n");
        return 2;
    }
    const char *token = argv[2], *res = argv[3];
    fmi3ValueReference vr_n = (fmi3ValueReference)atoi(argv[4]);
    fmi3ValueReference vr_arr = (fmi3ValueReference)atoi(argv[5]);
    fmi3ValueReference vr_y = (fmi3ValueReference)atoi(argv[6]);
    fmi3ValueReference vr_modes = 1;
    fmi3Int32 modes = 8;

    fmi3Instance bad = fmi3InstantiateCoSimulation("bad", "{nope}", res, fmi3False, fmi3False,
                                                   fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
    CHECK(bad == NULL, "a wrong token is refused");

    for (int round = 0; round < 2; round++) {
        fmi3Instance a = fmi3InstantiateCoSimulation("a", token, res, fmi3False, fmi3False,
                                                     fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
        fmi3Instance b = fmi3InstantiateCoSimulation("b", token, res, fmi3False, fmi3False,
                                                     fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
        CHECK(a && b, "instantiate two");
        if (!a || !b) return 1;
        fmi3UInt64 n = 0;
        CHECK(fmi3EnterConfigurationMode(a) == fmi3OK, "enter configuration mode");
        CHECK(fmi3GetUInt64(a, &vr_n, 1, &n, 1) == fmi3OK && n > 0, "read the node count");
        fmi3UInt64 wrong = n + 1;
        CHECK(fmi3SetUInt64(a, &vr_n, 1, &wrong, 1) == fmi3OK, "set a wrong node count");
        CHECK(fmi3ExitConfigurationMode(a) == fmi3OK, "exit configuration mode");
        CHECK(fmi3SetInt32(a, &vr_modes, 1, &modes, 1) == fmi3OK, "modes.flexible");
        CHECK(fmi3EnterInitializationMode(a, fmi3False, 0, 0, fmi3False, 0) == fmi3OK, "enter init");
        CHECK(fmi3ExitInitializationMode(a) == fmi3Error, "the wrong node count fails at exit");
        CHECK(fmi3Reset(a) == fmi3OK, "reset");
        CHECK(fmi3SetInt32(a, &vr_modes, 1, &modes, 1) == fmi3OK, "modes.flexible again");
        CHECK(fmi3EnterInitializationMode(a, fmi3False, 0, 0, fmi3False, 0) == fmi3OK, "enter init 2");
        CHECK(fmi3ExitInitializationMode(a) == fmi3OK, "exit init");
        CHECK(fmi3EnterInitializationMode(b, fmi3False, 0, 0, fmi3True, 0.01) == fmi3OK, "b init");
        CHECK(fmi3ExitInitializationMode(b) == fmi3OK, "b exit");
        fmi3Boolean ev, term, early;
        fmi3Float64 last, t = 0, h = 1e-4;
        fmi3FMUState s = NULL;
        double *arr = calloc(n, sizeof *arr);
        for (int k = 0; k < 60; k++, t += h) {
            CHECK(fmi3DoStep(a, t, h, fmi3True, &ev, &term, &early, &last) == fmi3OK, "step a");
            CHECK(fmi3DoStep(b, t, h, fmi3True, &ev, &term, &early, &last) == fmi3OK, "step b");
            if (k == 20) CHECK(fmi3GetFMUState(a, &s) == fmi3OK, "get state");
        }
        CHECK(fmi3GetFloat64(a, &vr_arr, 1, arr, n) == fmi3OK, "the node array");
        CHECK(fmi3GetFloat64(a, &vr_arr, 1, arr, n - 1) == fmi3Error, "too few values refused");
        size_t size = 0;
        CHECK(fmi3SerializedFMUStateSize(a, s, &size) == fmi3OK && size > 0, "state size");
        unsigned char *bytes = malloc(size);
        CHECK(fmi3SerializeFMUState(a, s, bytes, size) == fmi3OK, "serialize");
        CHECK(fmi3SerializeFMUState(a, s, bytes, size - 1) == fmi3Error, "short buffer refused");
        fmi3FMUState s2 = NULL;
        CHECK(fmi3DeserializeFMUState(b, bytes, size, &s2) == fmi3OK, "deserialize into b");
        bytes[size / 2] ^= 0xFF;
        fmi3FMUState s3 = NULL;
        fmi3Status st3 = fmi3DeserializeFMUState(b, bytes, size, &s3);
        if (st3 == fmi3OK) CHECK(fmi3FreeFMUState(b, &s3) == fmi3OK, "free a mutated state");
        CHECK(fmi3SetFMUState(a, s) == fmi3OK, "restore a");
        fmi3Float64 y1, y2;
        CHECK(fmi3GetFloat64(a, &vr_y, 1, &y1, 1) == fmi3OK, "rb2.rotor.y after restore");
        CHECK(fmi3SetFMUState(a, s2) == fmi3Error, "another instance's state refused");
        CHECK(fmi3EnterEventMode(a) == fmi3Error, "no event mode");
        fmi3String str = NULL;
        fmi3ValueReference vr_file = 0;
        CHECK(fmi3GetString(a, &vr_file, 1, &str, 1) == fmi3OK && str && strlen(str) > 0,
              "rotor.file");
        t = 21 * h;
        CHECK(fmi3DoStep(a, t, h, fmi3True, &ev, &term, &early, &last) == fmi3OK, "step after restore");
        CHECK(fmi3GetFloat64(a, &vr_y, 1, &y2, 1) == fmi3OK, "rb2.rotor.y");
        CHECK(fmi3Terminate(a) == fmi3OK, "terminate");
        CHECK(fmi3FreeFMUState(a, &s) == fmi3OK && s == NULL, "free state");
        CHECK(fmi3FreeFMUState(b, &s2) == fmi3OK, "free b's state");
        free(bytes);
        free(arr);
        fmi3FreeInstance(a);
        fmi3FreeInstance(b);
    }
    printf("fmi3_harness: %d checks, %d failed\n", checks, failures);
    if (dlclose(lib) != 0) {
        printf("FAIL dlclose\n");
        return 1;
    }
    return failures ? 1 : 0;
}
