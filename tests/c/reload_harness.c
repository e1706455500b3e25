/*
 * reload_harness: loads and unloads RotorDrop.so N times in one process, the way fmpy's
 * simulate_fmu does for every run, and prints the resident set size, so that a leak per load
 * (issue 12 item 4: one-time statics allocated on the heap and never freed) shows as growth.
 * tests/python/test_native_harness.py compiles and runs it.
 *
 * Usage: reload_harness SO RESOURCE_URI N GUID [STEPS [REAL_VR]]
 *
 *   SO            path to binaries/linux64/RotorDrop.so of the unzipped FMU
 *   RESOURCE_URI  file: URI of the FMU's resources folder
 *   N             number of load/unload cycles
 *   GUID          the guid of modelDescription.xml (fmi2Instantiate checks it)
 *   STEPS         communication steps of 1e-4 s per cycle (default 3)
 *   REAL_VR       value reference of a Real output read with fmi2GetReal after the steps (the
 *                 first read builds the variable lookup table: one more one-time static)
 *
 * Each cycle: dlopen(RTLD_NOW | RTLD_LOCAL), dlsym, fmi2Instantiate, fmi2SetupExperiment,
 * fmi2Enter/ExitInitializationMode, STEPS x fmi2DoStep, [fmi2GetReal,] fmi2Terminate,
 * fmi2FreeInstance, dlclose. After dlclose the harness checks whether the library is really gone:
 * dlopen(RTLD_NOLOAD) must fail and /proc/self/maps must not map the file any more. If glibc keeps
 * it (a library marked NODELETE, or one with pending thread-local destructors), a reload test
 * measures nothing, so that is reported, not hidden.
 *
 * Output, one line each, key=value (parsed by the test):
 *   cycle=K rss_bytes=R still_loaded=L still_mapped=M      after cycle 1 and every 100 cycles
 *   summary cycles=N rss_first=R1 rss_100=R100 rss_end=RN growth_100_to_end=G
 *           unloaded_cycles=U loaded_after_dlclose=L mapped_after_dlclose=M
 * (still_loaded/still_mapped: after this cycle's dlclose; U: cycles after which the library was
 * neither loaded nor mapped). Exit 0 if every call returned fmi2OK (whatever the memory does:
 * the test judges the figures), 1 otherwise, 2 on a usage or load error.
 *
 * What this harness shares with memcheck_harness.c (headers, the function table's loading, the
 * callbacks) is in harness.h.
 */
#include "harness.h"

#define USED_FUNCTIONS(X)                                                                         \
    X(Instantiate) X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode)       \
    X(DoStep) X(GetReal) X(Terminate) X(FreeInstance)

HARNESS_API(USED_FUNCTIONS) /* Api, load_api */

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char buf[2048];
    (void)env;
    HARNESS_FORMAT_LOG(buf, message, "(null)");
    if (status != fmi2OK)
        fprintf(stderr, "  log %s %s status=%d: %s\n", instance ? instance : "(null)",
                category ? category : "(null)", (int)status, buf);
}

static long rss_bytes(void) {
    long size = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f) return -1;
    if (fscanf(f, "%ld %ld", &size, &resident) != 2) resident = -1;
    fclose(f);
    return resident < 0 ? -1 : resident * sysconf(_SC_PAGESIZE);
}

/* Does /proc/self/maps map a file whose path is `path`? */
static int mapped(const char *path) {
    char line[4096];
    int found = 0;
    size_t n = strlen(path);
    FILE *f = fopen("/proc/self/maps", "r");
    if (!f) return -1;
    while (fgets(line, sizeof line, f)) {
        char *p = strstr(line, path);
        if (p && (p[n] == '\n' || p[n] == '\0' || p[n] == ' ')) found = 1;
    }
    fclose(f);
    return found;
}

int main(int argc, char **argv) {
    const char *so, *uri, *guid;
    char real_so[4096];
    long n, k, rss_first = -1, rss_100 = -1, rss;
    long unloaded = 0, loaded_after = 0, mapped_after = 0;
    int steps = 3, failures = 0, have_vr = 0;
    fmi2ValueReference vr = 0;

    if (argc < 5) {
        fprintf(stderr, "usage: %s SO RESOURCE_URI N GUID [STEPS]\n", argv[0]);
        return 2;
    }
    so = argv[1];
    uri = argv[2];
    n = atol(argv[3]);
    guid = argv[4];
    if (argc > 5) steps = atoi(argv[5]);
    if (argc > 6) {
        vr = (fmi2ValueReference)strtoul(argv[6], NULL, 10);
        have_vr = 1;
    }
    if (n < 1 || steps < 0) {
        fprintf(stderr, "reload_harness: N >= 1, STEPS >= 0\n");
        return 2;
    }
    /* /proc/self/maps shows the canonical path. */
    if (!realpath(so, real_so)) {
        perror(so);
        return 2;
    }

    for (k = 1; k <= n; k++) {
        Api fmi;
        fmi2CallbackFunctions cb;
        fmi2Component c;
        fmi2Real x, t = 0.0;
        int s, loaded, in_maps;
        void *lib = harness_dlopen(real_so, "reload_harness: cycle %ld: dlopen", k);
        if (!lib || !load_api(lib, "reload_harness", &fmi)) return 2;
        harness_callbacks(&cb, logger, NULL);
        c = fmi.Instantiate("reload", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
        if (!c) {
            fprintf(stderr, "reload_harness: cycle %ld: fmi2Instantiate returned NULL\n", k);
            return 1;
        }
        if (fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
            fmi.EnterInitializationMode(c) != fmi2OK || fmi.ExitInitializationMode(c) != fmi2OK) {
            fprintf(stderr, "reload_harness: cycle %ld: initialization failed\n", k);
            failures++;
        }
        for (s = 0; s < steps; s++, t += 1e-4) {
            if (fmi.DoStep(c, t, 1e-4, fmi2True) != fmi2OK) {
                fprintf(stderr, "reload_harness: cycle %ld: fmi2DoStep failed\n", k);
                failures++;
                break;
            }
        }
        if (have_vr && fmi.GetReal(c, &vr, 1, &x) != fmi2OK) {
            fprintf(stderr, "reload_harness: cycle %ld: fmi2GetReal failed\n", k);
            failures++;
        }
        if (fmi.Terminate(c) != fmi2OK) failures++;
        fmi.FreeInstance(c);
        if (dlclose(lib) != 0) {
            fprintf(stderr, "reload_harness: cycle %ld: dlclose: %s\n", k, dlerror());
            return 2;
        }

        /* Is the library really unloaded? */
        lib = dlopen(real_so, RTLD_NOW | RTLD_LOCAL | RTLD_NOLOAD);
        loaded = lib != NULL;
        if (lib) dlclose(lib); /* drop the reference NOLOAD took */
        in_maps = mapped(real_so);
        loaded_after += loaded;
        mapped_after += in_maps == 1;
        unloaded += !loaded && in_maps == 0;

        if (k == 1 || k % 100 == 0 || k == n) {
            rss = rss_bytes();
            if (k == 1) rss_first = rss;
            if (k == 100) rss_100 = rss;
            printf("cycle=%ld rss_bytes=%ld still_loaded=%d still_mapped=%d\n", k, rss, loaded,
                   in_maps);
            fflush(stdout);
        }
    }
    rss = rss_bytes();
    printf("summary cycles=%ld rss_first=%ld rss_100=%ld rss_end=%ld growth_100_to_end=%ld "
           "unloaded_cycles=%ld loaded_after_dlclose=%ld mapped_after_dlclose=%ld failures=%d\n",
           n, rss_first, rss_100, rss, rss_100 >= 0 ? rss - rss_100 : -1, unloaded, loaded_after,
           mapped_after, failures);
    return failures ? 1 : 0;
}
