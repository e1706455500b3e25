/*
 * memcheck_harness: drives RotorDrop.so through the FMI 2.0 co-simulation API from C, the way an
 * importer does, so that valgrind memcheck sees every path an importer takes: instantiate,
 * initialization, steps, FMU state get/set/serialize/deserialize/free, wrong calls, reset, a second
 * instance alive at the same time, terminate, free, dlclose.
 * tests/python/test_native_harness.py compiles it and runs it under valgrind (issue 12).
 *
 * Usage (every argument after the third is key=value, in any order):
 *
 *   memcheck_harness SO RESOURCE_URI GUID real=VR,VR,... [integer=VR,...] [boolean=VR,...]
 *                    [string=VR,...] unknown=VR [steps=20] [h=5e-4] [stale=0|1]
 *
 *   SO            path to binaries/linux64/RotorDrop.so of the unzipped FMU
 *   RESOURCE_URI  file: URI of the FMU's resources folder (as fmpy passes it)
 *   GUID          the guid of modelDescription.xml
 *   real=         Real value references of every output and calculated parameter (read in
 *                 initialization mode and after steps; also set to check that this is refused)
 *   integer=, boolean=, string=   value references of every variable of that type (Integer
 *                 and Enumeration for integer=; read after initialization)
 *   unknown=      a value reference that the model does not have
 *   steps=, h=    communication steps per run and their size [s]
 *   stale=1       also calls the API with a freed FMU state and a freed instance, and frees a
 *                 freed instance again after a new instance got its address, if the allocator
 *                 hands it out again (issue 12 item 5: refused without reading freed memory, and
 *                 the new instance stays alive)
 *
 * The test reads the value references from modelDescription.xml, so nothing here depends on the
 * variable table. All 34 functions must be exported. Each check prints a line on failure; at the
 * end the harness prints how many checks ran and exits 0 if all of them passed, 1 if some failed,
 * 2 on a usage or load error.
 * Log lines of the FMU with a status other than fmi2OK are printed to stderr (the wrong calls
 * below produce some: expected); HARNESS_VERBOSE=1 prints every log line.
 *
 * What this harness shares with reload_harness.c (headers, the function table's loading, the
 * callbacks) is in harness.h.
 */
#include "harness.h"

/* All 25 common and 9 co-simulation functions (FMI 2.0 standard, chapters 2.1 and 4.2). */
#define FMI2_CS_FUNCTIONS(X)                                                                      \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance)          \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate)         \
    X(Reset) X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal) X(SetInteger)        \
    X(SetBoolean) X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate)                     \
    X(SerializedFMUstateSize) X(SerializeFMUstate) X(DeSerializeFMUstate)                        \
    X(GetDirectionalDerivative) X(SetRealInputDerivatives) X(GetRealOutputDerivatives)           \
    X(DoStep) X(CancelStep) X(GetStatus) X(GetRealStatus) X(GetIntegerStatus)                    \
    X(GetBooleanStatus) X(GetStringStatus)

HARNESS_API(FMI2_CS_FUNCTIONS) /* Api, load_api */

static Api fmi;
static int checks, failures;

/* ---- the logger: counts, and prints what is not fmi2OK ---- */

static int logged_errors; /* log lines with status fmi2Error or fmi2Fatal */
static int logged_lines;
static int verbose;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char buf[4096];
    HARNESS_FORMAT_LOG(buf, message, "(null message)");
    logged_lines++;
    if (status == fmi2Error || status == fmi2Fatal) logged_errors++;
    if (category == NULL) {
        printf("FAIL: log line with a NULL category: %s\n", buf);
        failures++;
    }
    if (verbose || status != fmi2OK)
        fprintf(stderr, "  log [%s] %s %s status=%d: %s\n", env ? (const char *)env : "?",
                instance ? instance : "(null)", category ? category : "(null)", (int)status, buf);
}

/* ---- checks ---- */

static void check(int ok, const char *what, int line) {
    checks++;
    if (!ok) {
        failures++;
        printf("FAIL (line %d): %s\n", line, what);
    }
}
#define CHECK(cond, what) check((cond) != 0, (what), __LINE__)

static void expect_status(fmi2Status got, fmi2Status want, const char *call, int errors_before,
                          int need_log, int line) {
    checks++;
    if (got != want) {
        failures++;
        printf("FAIL (line %d): %s returned %s, expected %s\n", line, call,
               harness_status_name(got), harness_status_name(want));
        return;
    }
    /* Every fmi2Error must say why in a log line (status categories are on by default). */
    if (want == fmi2Error && need_log && logged_errors == errors_before) {
        failures++;
        printf("FAIL (line %d): %s returned fmi2Error without an error log line\n", line, call);
    }
}
/* EXPECT(want, call): runs `call` (an fmi2Status expression) and checks its status, and that an
 * fmi2Error was logged. EXPECT_NOLOG: the same without the log line (a call on a freed instance
 * has no logger to report to). */
#define EXPECT_(want, call, need_log)                                                             \
    do {                                                                                          \
        int errors_before_ = logged_errors;                                                       \
        fmi2Status got_ = (call);                                                                 \
        expect_status(got_, (want), #call, errors_before_, (need_log), __LINE__);                 \
    } while (0)
#define EXPECT(want, call) EXPECT_(want, call, 1)
#define EXPECT_NOLOG(want, call) EXPECT_(want, call, 0)

/* ---- arguments ---- */

typedef struct {
    fmi2ValueReference *vr;
    size_t n;
} VrList;

static int parse_list(const char *s, VrList *out) {
    size_t cap = 1;
    const char *p;
    for (p = s; *p; p++)
        if (*p == ',') cap++;
    out->vr = calloc(cap, sizeof *out->vr);
    out->n = 0;
    if (!out->vr) return 0;
    p = s;
    while (*p) {
        char *end;
        unsigned long v = strtoul(p, &end, 10);
        if (end == p || (*end != ',' && *end != '\0')) return 0;
        out->vr[out->n++] = (fmi2ValueReference)v;
        p = *end == ',' ? end + 1 : end;
    }
    return 1;
}

static int is_finite_all(const fmi2Real *x, size_t n) {
    size_t i;
    for (i = 0; i < n; i++)
        if (!isfinite(x[i])) return 0;
    return 1;
}

/* ---- the scenario ---- */

static VrList reals, integers, booleans, strings;
static fmi2ValueReference unknown_vr;
static int steps = 20;
static double h = 5e-4;

/* Reads every variable given on the command line (all types); checks that the Reals are finite. */
static void read_all(fmi2Component c, fmi2Real *r) {
    fmi2Integer *iv = calloc(integers.n + 1, sizeof *iv);
    fmi2Boolean *bv = calloc(booleans.n + 1, sizeof *bv);
    fmi2String *sv = calloc(strings.n + 1, sizeof *sv);
    size_t k;
    EXPECT(fmi2OK, fmi.GetReal(c, reals.vr, reals.n, r));
    CHECK(is_finite_all(r, reals.n), "every Real output and calculated parameter is finite");
    if (integers.n) EXPECT(fmi2OK, fmi.GetInteger(c, integers.vr, integers.n, iv));
    if (booleans.n) {
        EXPECT(fmi2OK, fmi.GetBoolean(c, booleans.vr, booleans.n, bv));
        for (k = 0; k < booleans.n; k++)
            CHECK(bv[k] == fmi2True || bv[k] == fmi2False, "a Boolean is fmi2True or fmi2False");
    }
    if (strings.n) {
        EXPECT(fmi2OK, fmi.GetString(c, strings.vr, strings.n, sv));
        for (k = 0; k < strings.n; k++) {
            CHECK(sv[k] != NULL, "fmi2GetString returns no NULL string");
            if (sv[k]) (void)strlen(sv[k]); /* memcheck: the string is readable */
        }
    }
    free(iv);
    free(bv);
    free(sv);
}

/* `n` communication steps from `*t`; every one must return fmi2OK. */
static void run(fmi2Component c, double *t, int n) {
    int k;
    for (k = 0; k < n; k++) {
        EXPECT(fmi2OK, fmi.DoStep(c, *t, h, fmi2True));
        *t += h;
    }
}

static void same_reals(const fmi2Real *a, const fmi2Real *b, const char *what, int line) {
    size_t k;
    checks++;
    for (k = 0; k < reals.n; k++) {
        if (memcmp(&a[k], &b[k], sizeof a[k]) != 0) {
            failures++;
            printf("FAIL (line %d): %s: value reference %u is %.17g, expected %.17g\n", line, what,
                   (unsigned)reals.vr[k], b[k], a[k]);
            return;
        }
    }
}
#define SAME(a, b, what) same_reals((a), (b), (what), __LINE__)

/* Restores `s`, a state taken at `t0`, runs the `n` steps after it again into `out` and checks
 * that the values are `ref`, those of the first time (bit for bit). */
static void rerun_from(fmi2Component c, fmi2FMUstate s, double t0, double *t, int n, fmi2Real *out,
                       const fmi2Real *ref, const char *what, int line) {
    EXPECT(fmi2OK, fmi.SetFMUstate(c, s));
    *t = t0;
    run(c, t, n);
    read_all(c, out);
    same_reals(out, ref, what, line);
}
#define RERUN_FROM(c, s, t0, t, n, out, ref, what)                                                \
    rerun_from((c), (s), (t0), (t), (n), (out), (ref), (what), __LINE__)

static fmi2Component instantiate(const char *name, const char *guid, const char *uri,
                                 fmi2CallbackFunctions *cb) {
    harness_callbacks(cb, logger, (fmi2ComponentEnvironment)name);
    return fmi.Instantiate(name, fmi2CoSimulation, guid, uri, cb, fmi2False, fmi2False);
}

static void setup_and_initialize(fmi2Component c, fmi2Real *r) {
    EXPECT(fmi2OK, fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
    EXPECT(fmi2OK, fmi.EnterInitializationMode(c));
    /* In initialization mode: outputs and calculated parameters (initial unknowns) may be read. */
    EXPECT(fmi2OK, fmi.GetReal(c, reals.vr, reals.n, r));
    CHECK(is_finite_all(r, reals.n), "initial unknowns are finite");
    EXPECT(fmi2OK, fmi.ExitInitializationMode(c));
}

int main(int argc, char **argv) {
    const char *so, *uri, *guid;
    int stale = 0, have_unknown = 0, i;
    void *lib;
    fmi2CallbackFunctions cb_a, cb_b, cb_bad;
    fmi2Component a, b, bad;
    fmi2FMUstate s1 = NULL, s2 = NULL, s3 = NULL, freed_state;
    fmi2Real *r, *first, *ref, *again, *rb;
    fmi2Real t, t1, tb, x;
    fmi2Status st;
    fmi2Boolean terminated;
    fmi2Byte *buf, *corrupt;
    size_t size = 0;

    verbose = getenv("HARNESS_VERBOSE") && strcmp(getenv("HARNESS_VERBOSE"), "0") != 0;
    if (argc < 4) {
        fprintf(stderr, "usage: %s SO RESOURCE_URI GUID real=VR,... unknown=VR [integer=...] "
                        "[boolean=...] [string=...] [steps=N] [h=H] [stale=0|1]\n", argv[0]);
        return 2;
    }
    so = argv[1];
    uri = argv[2];
    guid = argv[3];
    for (i = 4; i < argc; i++) {
        const char *arg = argv[i];
        int ok = 1;
        if (strncmp(arg, "real=", 5) == 0) ok = parse_list(arg + 5, &reals);
        else if (strncmp(arg, "integer=", 8) == 0) ok = parse_list(arg + 8, &integers);
        else if (strncmp(arg, "boolean=", 8) == 0) ok = parse_list(arg + 8, &booleans);
        else if (strncmp(arg, "string=", 7) == 0) ok = parse_list(arg + 7, &strings);
        else if (strncmp(arg, "unknown=", 8) == 0) {
            unknown_vr = (fmi2ValueReference)strtoul(arg + 8, NULL, 10);
            have_unknown = 1;
        } else if (strncmp(arg, "steps=", 6) == 0) steps = atoi(arg + 6);
        else if (strncmp(arg, "h=", 2) == 0) h = strtod(arg + 2, NULL);
        else if (strncmp(arg, "stale=", 6) == 0) stale = atoi(arg + 6);
        else ok = 0;
        if (!ok) {
            fprintf(stderr, "memcheck_harness: bad argument '%s'\n", arg);
            return 2;
        }
    }
    if (reals.n == 0 || !have_unknown || steps < 1 || !(h > 0)) {
        fprintf(stderr, "memcheck_harness: real=, unknown= are required; steps >= 1, h > 0\n");
        return 2;
    }

    lib = harness_dlopen(so, "memcheck_harness: dlopen %s", so);
    if (!lib || !load_api(lib, "memcheck_harness", &fmi)) return 2;

    r = calloc(reals.n, sizeof *r);
    first = calloc(reals.n, sizeof *r);
    ref = calloc(reals.n, sizeof *r);
    again = calloc(reals.n, sizeof *r);
    rb = calloc(reals.n, sizeof *r);

    CHECK(strcmp(fmi.GetTypesPlatform(), fmi2TypesPlatform) == 0, "fmi2GetTypesPlatform");
    CHECK(strcmp(fmi.GetVersion(), fmi2Version) == 0, "fmi2GetVersion is 2.0");

    /* Instantiation failures: NULL with a log line, nothing allocated left behind. */
    i = logged_errors;
    bad = instantiate("bad-guid", "{00000000-0000-0000-0000-000000000000}", uri, &cb_bad);
    CHECK(bad == NULL && logged_errors > i, "a wrong GUID: NULL and a log line");
    i = logged_errors;
    bad = fmi.Instantiate("bad-type", fmi2ModelExchange, guid, uri, &cb_bad, fmi2False, fmi2False);
    CHECK(bad == NULL && logged_errors > i, "fmi2ModelExchange: NULL and a log line");

    /* ---- instance A: initialization, steps ---- */
    a = instantiate("A", guid, uri, &cb_a);
    CHECK(a != NULL, "fmi2Instantiate A");
    if (!a) goto done;
    /* All categories on: the logCalls and logEvents paths run too. */
    EXPECT(fmi2OK, fmi.SetDebugLogging(a, fmi2True, 0, NULL));
    /* Wrong call sequence: no reading before initialization. */
    EXPECT(fmi2Error, fmi.GetReal(a, reals.vr, 1, r));
    setup_and_initialize(a, r);
    read_all(a, r);
    t = 0.0;
    run(a, &t, steps);
    read_all(a, first); /* the reference run: `steps` steps from t = 0 */
    EXPECT(fmi2OK, fmi.GetStatus(a, fmi2DoStepStatus, &st));
    CHECK(st == fmi2OK, "fmi2DoStepStatus is fmi2OK");
    EXPECT(fmi2OK, fmi.GetRealStatus(a, fmi2LastSuccessfulTime, &x));
    CHECK(fabs(x - t) < 1e-12, "fmi2LastSuccessfulTime is the current time");
    EXPECT(fmi2OK, fmi.GetBooleanStatus(a, fmi2Terminated, &terminated));
    CHECK(terminated == fmi2False, "fmi2Terminated is false");

    /* ---- FMU states: get, step, set, step again: the same values, bit for bit ---- */
    EXPECT(fmi2OK, fmi.GetFMUstate(a, &s1));
    CHECK(s1 != NULL, "fmi2GetFMUstate gives a state");
    t1 = t;
    {
        run(a, &t, steps / 2 + 1);
        read_all(a, ref);
        RERUN_FROM(a, s1, t1, &t, steps / 2 + 1, again, ref,
                   "after fmi2SetFMUstate the same steps give the same values");

        /* Serialize s1, deserialize into a new state, restore it: the same values again. */
        EXPECT(fmi2OK, fmi.SerializedFMUstateSize(a, s1, &size));
        CHECK(size > 20, "fmi2SerializedFMUstateSize gives a size");
        buf = calloc(size + 16, 1);
        corrupt = calloc(size + 16, 1);
        EXPECT(fmi2OK, fmi.SerializeFMUstate(a, s1, buf, size));
        EXPECT(fmi2Error, fmi.SerializeFMUstate(a, s1, corrupt, size - 1)); /* buffer too small */
        EXPECT(fmi2OK, fmi.DeSerializeFMUstate(a, buf, size, &s2));
        CHECK(s2 != NULL && s2 != s1, "fmi2DeSerializeFMUstate gives a new state");
        RERUN_FROM(a, s2, t1, &t, steps / 2 + 1, again, ref,
                   "after restoring the deserialized state the same steps give the same values");
        /* fmi2GetFMUstate into an existing state (the reuse path) */
        EXPECT(fmi2OK, fmi.GetFMUstate(a, &s2));

        /* Corrupt serialized states: refused, no state made. */
        memcpy(corrupt, buf, size);
        corrupt[0] ^= 0x5a; /* the magic */
        EXPECT(fmi2Error, fmi.DeSerializeFMUstate(a, corrupt, size, &s3));
        CHECK(s3 == NULL, "a corrupt state gives no state");
        EXPECT(fmi2Error, fmi.DeSerializeFMUstate(a, buf, size - 1, &s3)); /* truncated */
        CHECK(s3 == NULL, "a truncated state gives no state");
        EXPECT(fmi2Error, fmi.DeSerializeFMUstate(a, buf, 5, &s3)); /* shorter than a header */
        CHECK(s3 == NULL, "a 5-byte state gives no state");
        memcpy(corrupt, buf, size);
        memset(corrupt + 20, 0xff, 4); /* the first length field of the payload */
        EXPECT(fmi2Error, fmi.DeSerializeFMUstate(a, corrupt, size, &s3));
        CHECK(s3 == NULL, "a state with a huge length field gives no state");
        free(buf);
        free(corrupt);
    }

    /* ---- wrong calls: fmi2Error with a log line ---- */
    EXPECT(fmi2Error, fmi.GetReal(a, &unknown_vr, 1, r));
    EXPECT(fmi2Error, fmi.SetReal(a, reals.vr, 1, r)); /* an output or calculated parameter */
    EXPECT(fmi2Error, fmi.DoStep(a, t, 0.0, fmi2True));
    EXPECT(fmi2Error, fmi.DoStep(a, t, -h, fmi2True));
    /* not the current communication point */
    EXPECT(fmi2Error, fmi.DoStep(a, t + 1.0, h, fmi2True));
    EXPECT(fmi2Error, fmi.DoStep(a, t, NAN, fmi2True));
    EXPECT(fmi2Error, fmi.GetDirectionalDerivative(a, reals.vr, 1, reals.vr, 1, r, again));
    {
        fmi2Integer order = 1;
        EXPECT(fmi2Error, fmi.GetRealOutputDerivatives(a, reals.vr, 1, &order, again));
    }
    EXPECT(fmi2Error, fmi.CancelStep(a)); /* no step in progress */
    EXPECT(fmi2Error, fmi.SetupExperiment(a, fmi2False, 0.0, 0.0, fmi2False, 0.0));
    /* Recovery by restoring a state (allowed after fmi2Error), then stepping on. */
    EXPECT(fmi2OK, fmi.SetFMUstate(a, s1));
    t = t1;
    run(a, &t, 1);

    /* ---- fmi2Reset, and a second instance B alive at the same time ---- */
    b = instantiate("B", guid, uri, &cb_b);
    CHECK(b != NULL, "fmi2Instantiate B while A is alive");
    if (!b) goto free_a;
    EXPECT(fmi2OK, fmi.Reset(a));
    setup_and_initialize(a, r);
    setup_and_initialize(b, rb);
    SAME(rb, r, "B's initial values are A's after fmi2Reset");
    t = tb = 0.0;
    for (i = 0; i < steps; i++) { /* interleaved */
        run(a, &t, 1);
        run(b, &tb, 1);
    }
    read_all(a, r);
    read_all(b, rb);
    SAME(r, first, "A after fmi2Reset repeats the first run");
    SAME(rb, first, "B, run beside A, gives the first run's values");

    EXPECT(fmi2OK, fmi.Terminate(b));
    read_all(b, rb); /* reading is allowed after terminate */
    EXPECT(fmi2Error, fmi.DoStep(b, tb, h, fmi2True));
    EXPECT(fmi2OK, fmi.Terminate(a));

    /* ---- free the states ---- */
    EXPECT(fmi2OK, fmi.FreeFMUstate(a, &s1));
    CHECK(s1 == NULL, "fmi2FreeFMUstate sets the state to NULL");
    freed_state = s2;
    EXPECT(fmi2OK, fmi.FreeFMUstate(a, &s2));
    CHECK(s2 == NULL, "fmi2FreeFMUstate sets the state to NULL");
    EXPECT(fmi2OK, fmi.FreeFMUstate(a, &s3)); /* a NULL state: nothing to do */
    if (stale) {
        /* Issue 12 item 5: a freed state and a freed instance are refused, without reading the
         * freed memory (memcheck reports "Invalid read" if they are dereferenced). */
        EXPECT(fmi2Error, fmi.SetFMUstate(a, freed_state));
        EXPECT(fmi2Error, fmi.FreeFMUstate(a, &freed_state));
    }

    fmi.FreeInstance(b);
    if (stale) {
        fmi2Component others[8];
        int n_others = 0, reused = 0, j;
        EXPECT_NOLOG(fmi2Error, fmi.DoStep(b, tb, h, fmi2True));
        fmi.FreeInstance(b); /* a second free: must be ignored */
        /* A new instance may get B's freed address: a stale free of B must not destroy it. Up to
         * 8 instances are made until one does (natively glibc's malloc hands the block back soon;
         * under valgrind, whose allocator holds freed blocks back, none does: then only the
         * reads above are checked). */
        for (j = 0; j < 8 && !reused; j++) {
            fmi2Component c = instantiate("C", guid, uri, &cb_b);
            CHECK(c != NULL, "fmi2Instantiate C");
            if (!c) break;
            others[n_others++] = c;
            reused = c == b;
        }
        printf("memcheck_harness: %s (%d new instances)\n",
               reused ? "a new instance got B's freed address"
                      : "no new instance got B's freed address",
               n_others);
        if (verbose)
            for (j = 0; j < n_others; j++) printf("  B %p, new %p\n", (void *)b, (void *)others[j]);
        if (reused) {
            fmi.FreeInstance(b); /* stale: must leave the new instance alone */
            EXPECT(fmi2OK, fmi.SetupExperiment(others[n_others - 1], fmi2False, 0.0, 0.0, fmi2False,
                                               0.0));
        }
        for (j = 0; j < n_others; j++) fmi.FreeInstance(others[j]);
    }
free_a:
    fmi.FreeInstance(a);
    fmi.FreeInstance(NULL); /* does nothing */

done:
    CHECK(dlclose(lib) == 0, "dlclose");
    free(r);
    free(first);
    free(ref);
    free(again);
    free(rb);
    free(reals.vr);
    free(integers.vr);
    free(booleans.vr);
    free(strings.vr);
    printf("memcheck_harness: %d checks, %d failed; %d log lines (%d with fmi2Error)\n", checks,
           failures, logged_lines, logged_errors);
    return failures ? 1 : 0;
}
