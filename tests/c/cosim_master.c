/*
 * cosim_master: a plain-C FMI 2.0 co-simulation master for RotorDrop and an AMB controller FMU
 * (AmbController.fmu): levitation with the controller's forces, a power failure at `drop`, the
 * drop onto the retainer bearings. Two exchanges: Gauss-Seidel (the default), the scenario of
 * scripts/amb/amb_cosim.py's run_fmpy, and Jacobi, the one of fmpy.ssp running the SSP of
 * scripts/amb/amb_ssp.py. tests/python/test_cosim_master.py compiles it and compares it with both.
 *
 * Usage:
 *
 *   cosim_master ROTORDROP_DIR CONTROLLER_DIR OUT.csv [stop=0.075] [step=1e-4] [drop=0.05]
 *                [exchange=gauss-seidel|jacobi] [plant:NAME=VALUE ...] [ctrl:NAME=VALUE ...]
 *
 *   ROTORDROP_DIR, CONTROLLER_DIR   unzipped FMU folders (modelDescription.xml,
 *                 binaries/linux64/MODEL_IDENTIFIER.so, resources/)
 *   OUT.csv       the record (below)
 *   stop, step    stop time and communication step [s]; round(stop / step) steps from t = 0
 *   drop          the controller's power failure time [s]: its parameter powerFail.time
 *   plant:NAME=VALUE, ctrl:NAME=VALUE   a start value of RotorDrop's or the controller's
 *                 variable NAME, set before initialization with the call of its type: Real
 *                 fmi2SetReal, Integer and Enumeration fmi2SetInteger (an integer), Boolean
 *                 fmi2SetBoolean (true, false, 1 or 0), String fmi2SetString. The plant's are
 *                 set after the scenario's amb.mode = 2 (forceInputs), drop.time = -1
 *                 (jacobi: = drop), drop.decayTime = 0, so they override them;
 *                 powerFail.time = drop is set after the controller's.
 *
 * The coupling: controller inputs amb1.sensor.x/y, amb2.sensor.x/y <- RotorDrop's outputs of the
 * same names; RotorDrop inputs amb1.Fx/Fy, amb2.Fx/Fy <- the controller's outputs of the same
 * names.
 * - exchange=gauss-seidel: RotorDrop's Boolean input drop <- the controller's Boolean output
 *   failed. Initialization: RotorDrop's sensors to the controller before the controller leaves
 *   initialization mode. Each step k (t = k step): sensors to the controller, controller
 *   fmi2DoStep(t, step), its forces and `failed` to RotorDrop, RotorDrop fmi2DoStep(t, step).
 * - exchange=jacobi, as fmpy.ssp.simulate_ssp: every connection starts at 0 and is copied after
 *   both FMUs stepped (each steps with the other's outputs of the previous point); no exchange
 *   at initialization; the drop is RotorDrop's own, drop.time = drop (as the SSP binds it).
 *
 * CSV: time, amb1.sensor.x, amb1.sensor.y, amb2.sensor.x, amb2.sensor.y, rb2.rotor.x,
 * rb2.rotor.y, rb2.contact.force, rb1.contact.force (RotorDrop), F.amb1.Fx, F.amb1.Fy, F.amb2.Fx,
 * F.amb2.Fy (the forces that acted), dropped (RotorDrop's Boolean output, 0/1). Row 0: t = 0,
 * RotorDrop after initialization, the controller's initial forces, dropped 0; then one row per
 * step at t + step: RotorDrop after the step, the forces of the step. Numbers as %.17g.
 *
 * stdout, one JSON line at the end: simulated_s, wall_s (CLOCK_MONOTONIC from the first
 * fmi2Instantiate to the last fmi2FreeInstance), wall_per_simulated_s, rotordrop_dostep_s and
 * controller_dostep_s (the time spent in each FMU's fmi2DoStep), steps, separate_loads (true when
 * the two fmi2DoStep functions are different: each FMU got its own load of its library).
 *
 * Exit status: 0; 1 when an fmi2 call does not return fmi2OK (fmi2Warning: a line on stderr and
 * the run goes on); 2 on a usage error, an unknown variable name or a bad value, a folder or
 * modelDescription.xml that cannot be read or is not what is expected, a library that does not
 * load, or an output file that cannot be written. Each error is one line on stderr, "cosim_master:
 * ..." naming the call, the variable, the file or the argument. Log lines of the FMUs with a
 * status other than fmi2OK go to stderr; COSIM_MASTER_VERBOSE=1 prints every log line.
 */
#include "harness.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <stdint.h>
#include <sys/stat.h>
#include <time.h>

#define PROG "cosim_master"
#define MAX_XML_BYTES (64L << 20) /* modelDescription.xml */
#define MAX_STEPS 1000000000L
#define PROBLEMS_BYTES 8192

#define MASTER_FUNCTIONS(X)                                                                       \
    X(Instantiate) X(FreeInstance) X(SetupExperiment) X(EnterInitializationMode)                 \
    X(ExitInitializationMode) X(Terminate) X(GetReal) X(GetBoolean) X(SetReal) X(SetInteger)     \
    X(SetBoolean) X(SetString) X(DoStep)

HARNESS_API(MASTER_FUNCTIONS) /* Api, load_api */

/* ---------------------------------------------------------------- the model description */

typedef enum { T_REAL, T_INTEGER, T_ENUMERATION, T_BOOLEAN, T_STRING, T_COUNT } VarType;
static const char *const TYPE_NAMES[T_COUNT] = {"Real", "Integer", "Enumeration", "Boolean",
                                                "String"};
#define M_REAL (1u << T_REAL)
#define M_BOOLEAN (1u << T_BOOLEAN)
#define M_INTEGERS ((1u << T_INTEGER) | (1u << T_ENUMERATION))

typedef enum { C_PARAMETER, C_CALCULATED, C_INPUT, C_OUTPUT, C_LOCAL, C_INDEPENDENT, C_COUNT } Causality;
static const char *const CAUSALITY_NAMES[C_COUNT] = {
    "parameter", "calculatedParameter", "input", "output", "local", "independent"};

typedef struct {
    char *name;
    fmi2ValueReference vr;
    VarType type;
    Causality causality;
    long line; /* in modelDescription.xml */
} Var;

typedef struct {
    const char *role; /* "RotorDrop" or "controller": names the FMU in messages, its instance name */
    const char *arg;  /* the folder as given */
    char dir[PATH_MAX];
    char xml_path[PATH_MAX + 32];
    char *guid, *model_identifier;
    Var *vars;
    size_t nvars;
    void *lib;
    Api api;
    fmi2Component c;
    fmi2CallbackFunctions cb;
    double dostep_s;
} Fmu;

/* ---------------------------------------------------------------- errors and cleanup */

static Fmu *g_fmus[2];
static int g_fatal; /* an fmi2Fatal: no further call into either FMU */
static int g_verbose;

static void cleanup(void) {
    for (int i = 0; i < 2; i++) {
        Fmu *f = g_fmus[i];
        if (!f) continue;
        if (f->c && !g_fatal) f->api.FreeInstance(f->c);
        f->c = NULL;
        if (f->lib && !g_fatal) dlclose(f->lib);
        f->lib = NULL;
    }
}

/* Both instances freed, both libraries closed, exit(code). */
__attribute__((noreturn)) static void quit(int code) {
    cleanup();
    exit(code);
}

/* "cosim_master: MESSAGE" on stderr, then quit(code). */
__attribute__((noreturn, format(printf, 2, 3))) static void die(int code, const char *fmt, ...) {
    va_list ap;
    fprintf(stderr, PROG ": ");
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    quit(code);
}

/* A list of problems (unknown names, bad values) collected to be reported together. */
typedef struct {
    char text[PROBLEMS_BYTES];
    size_t len;
    int count, listed;
} Problems;

__attribute__((format(printf, 2, 3))) static void problem(Problems *p, const char *fmt, ...) {
    va_list ap;
    int n;
    p->count++;
    if (p->len + 600 >= sizeof p->text) return; /* full: the count still says how many */
    p->len += (size_t)snprintf(p->text + p->len, sizeof p->text - p->len, "\n  ");
    va_start(ap, fmt);
    n = vsnprintf(p->text + p->len, sizeof p->text - p->len, fmt, ap);
    va_end(ap);
    if (n > 0) p->len += (size_t)n;
    if (p->len >= sizeof p->text) p->len = sizeof p->text - 1;
    p->listed++;
}

static void die_on_problems(const Problems *p, const char *what) {
    if (p->count)
        die(2, "%s (%d):%s%s", what, p->count, p->text,
            p->listed < p->count ? "\n  ... (more not listed)" : "");
}

/* The status of an fmi2 call: fmi2OK passes, fmi2Warning is reported and passes, anything else
 * ends the run (exit 1), naming the call, the FMU and `detail` (may be NULL). */
static void check(const Fmu *f, fmi2Status s, const char *call, const char *detail) {
    if (s == fmi2OK) return;
    if (s == fmi2Warning) {
        fprintf(stderr, PROG ": warning: %s(%s%s%s) returned fmi2Warning; going on\n", call,
                f->role, detail ? ", " : "", detail ? detail : "");
        return;
    }
    if (s == fmi2Fatal) g_fatal = 1;
    die(1, "%s(%s%s%s) returned %s", call, f->role, detail ? ", " : "", detail ? detail : "",
        harness_status_name(s));
}

static void *xmalloc(size_t n) {
    void *p = malloc(n ? n : 1);
    if (!p) die(2, "out of memory (%zu bytes)", n);
    return p;
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ---------------------------------------------------------------- a small XML scanner
 *
 * Enough of XML for modelDescription.xml: start tags with their attributes (single or double
 * quotes, the five predefined entities), end tags, comments, processing instructions and CDATA
 * skipped; a DOCTYPE or any other markup is refused. Every read is bounded by the end of the
 * buffer, which holds no NUL byte. */

typedef struct {
    const char *path;
    const char *buf, *p, *end;
    const char *line_at; /* line_of's cache: the line of line_at is line */
    long line;
} Xml;

typedef struct {
    const char *at; /* the '<' */
    const char *name;
    size_t name_len;
    const char *attrs, *attrs_end; /* between the name and '>' or "/>" */
    int empty;                     /* "<.../>" */
} Tag;

/* The line of `at` (counted on from the last position asked for when `at` is past it). */
static long line_of(Xml *x, const char *at) {
    if (!x->line_at || at < x->line_at) {
        x->line_at = x->buf;
        x->line = 1;
    }
    for (; x->line_at < at && x->line_at < x->end; x->line_at++) x->line += *x->line_at == '\n';
    return x->line;
}

__attribute__((noreturn, format(printf, 3, 4))) static void xml_fail(Xml *x, const char *at,
                                                                     const char *fmt, ...) {
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    die(2, "%s:%ld: %s", x->path, line_of(x, at), msg);
}

static int is_name_char(char c) {
    return isalnum((unsigned char)c) || c == '_' || c == ':' || c == '-' || c == '.' ||
           (unsigned char)c >= 0x80;
}

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

static int starts_with(const char *p, const char *end, const char *s) {
    size_t n = strlen(s);
    return (size_t)(end - p) >= n && memcmp(p, s, n) == 0;
}

/* The first occurrence of `s` in [p, end), or NULL. */
static const char *find(const char *p, const char *end, const char *s) {
    size_t n = strlen(s);
    for (; (size_t)(end - p) >= n; p++)
        if (memcmp(p, s, n) == 0) return p;
    return NULL;
}

static int tag_is(const Tag *t, const char *name) {
    return t->name_len == strlen(name) && memcmp(t->name, name, t->name_len) == 0;
}

/* The next start tag: 1, or 0 at the end of the document. */
static int next_start_tag(Xml *x, Tag *t) {
    for (;;) {
        const char *lt = memchr(x->p, '<', (size_t)(x->end - x->p)), *e;
        if (!lt) return 0;
        if (starts_with(lt, x->end, "<!--")) {
            if (!(e = find(lt + 4, x->end, "-->"))) xml_fail(x, lt, "unterminated comment");
            x->p = e + 3;
        } else if (starts_with(lt, x->end, "<![CDATA[")) {
            if (!(e = find(lt + 9, x->end, "]]>"))) xml_fail(x, lt, "unterminated CDATA section");
            x->p = e + 3;
        } else if (starts_with(lt, x->end, "<?")) {
            if (!(e = find(lt + 2, x->end, "?>")))
                xml_fail(x, lt, "unterminated processing instruction");
            x->p = e + 2;
        } else if (starts_with(lt, x->end, "<!")) {
            xml_fail(x, lt, "unsupported markup (<!DOCTYPE or similar)");
        } else if (starts_with(lt, x->end, "</")) {
            if (!(e = memchr(lt, '>', (size_t)(x->end - lt)))) xml_fail(x, lt, "unterminated end tag");
            x->p = e + 1;
        } else {
            const char *q = lt + 1;
            char quote = 0;
            while (q < x->end && is_name_char(*q)) q++;
            if (q == lt + 1) xml_fail(x, lt, "'<' not followed by an element name");
            t->at = lt;
            t->name = lt + 1;
            t->name_len = (size_t)(q - t->name);
            t->attrs = q;
            for (; q < x->end; q++) {
                if (*q == '<') xml_fail(x, q, "'<' inside the tag <%.*s", (int)t->name_len, t->name);
                if (quote) {
                    if (*q == quote) quote = 0;
                } else if (*q == '"' || *q == '\'') {
                    quote = *q;
                } else if (*q == '>') {
                    break;
                }
            }
            if (q == x->end) xml_fail(x, lt, "unterminated tag <%.*s", (int)t->name_len, t->name);
            t->empty = q > t->attrs && q[-1] == '/';
            t->attrs_end = t->empty ? q - 1 : q;
            x->p = q + 1;
            return 1;
        }
    }
}

/* [v0, v1) with the predefined entities replaced, as a new string. */
static char *unescape(Xml *x, const char *v0, const char *v1) {
    static const struct {
        const char *entity;
        char c;
    } ENTITIES[] = {{"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
    char *out = xmalloc((size_t)(v1 - v0) + 1), *o = out;
    for (const char *p = v0; p < v1;) {
        if (*p != '&') {
            *o++ = *p++;
            continue;
        }
        size_t k, n = sizeof ENTITIES / sizeof ENTITIES[0];
        for (k = 0; k < n; k++)
            if (starts_with(p, v1, ENTITIES[k].entity)) break;
        if (k == n) xml_fail(x, p, "unsupported character reference or entity in an attribute value");
        *o++ = ENTITIES[k].c;
        p += strlen(ENTITIES[k].entity);
    }
    *o = '\0';
    return out;
}

/* The value of attribute `name` of `t` (a new string), or NULL when `t` has none. */
static char *attr(Xml *x, const Tag *t, const char *name) {
    const char *p = t->attrs, *e = t->attrs_end;
    size_t want = strlen(name);
    for (;;) {
        const char *n0, *v0, *v1;
        size_t nlen;
        char quote;
        int had_space = p == t->attrs ? 1 : 0;
        while (p < e && is_space(*p)) p++, had_space = 1;
        if (p == e) return NULL;
        n0 = p;
        while (p < e && is_name_char(*p)) p++;
        nlen = (size_t)(p - n0);
        if (!nlen || !had_space)
            xml_fail(x, n0, "malformed attributes in <%.*s>", (int)t->name_len, t->name);
        while (p < e && is_space(*p)) p++;
        if (p == e || *p != '=')
            xml_fail(x, n0, "attribute %.*s without '=' in <%.*s>", (int)nlen, n0, (int)t->name_len,
                     t->name);
        p++;
        while (p < e && is_space(*p)) p++;
        if (p == e || (*p != '"' && *p != '\''))
            xml_fail(x, n0, "attribute %.*s without a quoted value", (int)nlen, n0);
        quote = *p++;
        v0 = p;
        if (!(v1 = memchr(p, quote, (size_t)(e - p))))
            xml_fail(x, n0, "attribute %.*s: unterminated value", (int)nlen, n0);
        p = v1 + 1;
        if (nlen == want && memcmp(n0, name, nlen) == 0) return unescape(x, v0, v1);
    }
}

static char *required_attr(Xml *x, const Tag *t, const char *name) {
    char *v = attr(x, t, name);
    if (!v) xml_fail(x, t->at, "<%.*s> without the attribute %s", (int)t->name_len, t->name, name);
    return v;
}

static int compare_vars(const void *a, const void *b) {
    return strcmp(((const Var *)a)->name, ((const Var *)b)->name);
}

/* The contents of the regular file `path` (at most MAX_XML_BYTES), NUL-terminated, `len` bytes. */
static char *read_file(const char *path, size_t *len) {
    struct stat st;
    FILE *in = fopen(path, "rb");
    size_t n;
    char *buf;
    if (!in) die(2, "%s: %s", path, strerror(errno));
    if (fstat(fileno(in), &st) != 0 || !S_ISREG(st.st_mode)) {
        fclose(in);
        die(2, "%s: not a regular file", path);
    }
    if (st.st_size > MAX_XML_BYTES) {
        fclose(in);
        die(2, "%s: larger than %ld bytes", path, MAX_XML_BYTES);
    }
    buf = xmalloc((size_t)st.st_size + 2);
    n = fread(buf, 1, (size_t)st.st_size + 1, in); /* one more: a file that grew shows */
    if (ferror(in) || n != (size_t)st.st_size) {
        fclose(in);
        die(2, "%s: read error (or the file changed while read)", path);
    }
    fclose(in);
    buf[n] = '\0';
    if (memchr(buf, '\0', n)) die(2, "%s: contains a NUL byte", path);
    *len = n;
    return buf;
}

static fmi2ValueReference parse_vr(Xml *x, const Tag *t, const char *text) {
    char *end;
    unsigned long v;
    errno = 0;
    v = strtoul(text, &end, 10);
    if (!isdigit((unsigned char)text[0]) || *end || errno || v > UINT_MAX)
        xml_fail(x, t->at, "valueReference \"%s\" is not an unsigned 32-bit integer", text);
    return (fmi2ValueReference)v;
}

static Causality parse_causality(Xml *x, const Tag *t, const char *text) {
    for (int c = 0; c < C_COUNT; c++)
        if (strcmp(text, CAUSALITY_NAMES[c]) == 0) return (Causality)c;
    xml_fail(x, t->at, "unknown causality \"%s\"", text);
}

/* guid, the CoSimulation modelIdentifier and the ScalarVariables of f->xml_path. */
static void read_model_description(Fmu *f) {
    size_t len, cap = 0;
    char *buf = read_file(f->xml_path, &len);
    Xml x = {.path = f->xml_path, .buf = buf, .p = buf, .end = buf + len};
    Tag t;
    Var pending = {0};
    int first = 1;

    while (next_start_tag(&x, &t)) {
        if (first) {
            char *version;
            if (!tag_is(&t, "fmiModelDescription"))
                xml_fail(&x, t.at, "the root element is <%.*s>, not <fmiModelDescription>",
                         (int)t.name_len, t.name);
            version = required_attr(&x, &t, "fmiVersion");
            if (strncmp(version, "2.", 2) != 0)
                xml_fail(&x, t.at, "fmiVersion \"%s\": this master imports FMI 2.0", version);
            free(version);
            f->guid = required_attr(&x, &t, "guid");
            first = 0;
        } else if (pending.name) {
            int type;
            for (type = 0; type < T_COUNT; type++)
                if (tag_is(&t, TYPE_NAMES[type])) break;
            if (type == T_COUNT)
                xml_fail(&x, t.at,
                         "ScalarVariable \"%s\": expected its type element (<Real>, <Integer>, "
                         "<Enumeration>, <Boolean> or <String>), found <%.*s>",
                         pending.name, (int)t.name_len, t.name);
            pending.type = (VarType)type;
            if (f->nvars == cap) {
                Var *bigger;
                cap = cap ? 2 * cap : 256;
                if (!(bigger = realloc(f->vars, cap * sizeof *f->vars))) die(2, "out of memory");
                f->vars = bigger;
            }
            f->vars[f->nvars++] = pending;
            pending.name = NULL;
        } else if (tag_is(&t, "CoSimulation")) {
            if (f->model_identifier) xml_fail(&x, t.at, "a second <CoSimulation> element");
            f->model_identifier = required_attr(&x, &t, "modelIdentifier");
        } else if (tag_is(&t, "ScalarVariable")) {
            char *vr = required_attr(&x, &t, "valueReference");
            char *causality = attr(&x, &t, "causality");
            pending.name = required_attr(&x, &t, "name");
            pending.vr = parse_vr(&x, &t, vr);
            pending.causality = causality ? parse_causality(&x, &t, causality) : C_LOCAL;
            pending.line = line_of(&x, t.at);
            free(vr);
            free(causality);
            if (t.empty) xml_fail(&x, t.at, "ScalarVariable \"%s\" has no type element", pending.name);
        }
    }
    if (first) die(2, "%s: no element", f->xml_path);
    if (pending.name)
        die(2, "%s: ScalarVariable \"%s\" (line %ld) has no type element", f->xml_path,
            pending.name, pending.line);
    if (!f->model_identifier)
        die(2, "%s: no <CoSimulation> element: not a co-simulation FMU", f->xml_path);
    if (!f->model_identifier[0] || strchr(f->model_identifier, '/') ||
        strlen(f->model_identifier) > 200)
        die(2, "%s: modelIdentifier \"%s\" is not a file name", f->xml_path, f->model_identifier);
    if (!f->nvars) die(2, "%s: no ScalarVariable", f->xml_path);
    qsort(f->vars, f->nvars, sizeof *f->vars, compare_vars);
    for (size_t i = 1; i < f->nvars; i++)
        if (strcmp(f->vars[i - 1].name, f->vars[i].name) == 0)
            die(2, "%s: two ScalarVariables named \"%s\" (lines %ld and %ld)", f->xml_path,
                f->vars[i].name, f->vars[i - 1].line, f->vars[i].line);
    free(buf);
}

static const Var *find_var(const Fmu *f, const char *name) {
    Var key = {0};
    key.name = (char *)(uintptr_t)name;
    return bsearch(&key, f->vars, f->nvars, sizeof *f->vars, compare_vars);
}

/* The folder: absolute, a directory; its modelDescription.xml read. */
static void open_folder(Fmu *f) {
    struct stat st;
    if (!realpath(f->arg, f->dir))
        die(2, "%s folder %s: %s", f->role, f->arg, strerror(errno));
    if (stat(f->dir, &st) != 0 || !S_ISDIR(st.st_mode))
        die(2, "%s folder %s: not a directory (give the unzipped FMU)", f->role, f->arg);
    snprintf(f->xml_path, sizeof f->xml_path, "%s/modelDescription.xml", f->dir);
    read_model_description(f);
}

/* ---------------------------------------------------------------- the variables used */

/* The value reference of `name` in `f`, which must have one of the types of `types` (a mask of
 * 1 << VarType) and the causality `causality` (C_COUNT: any); a problem otherwise. */
static fmi2ValueReference resolve(const Fmu *f, const char *name, unsigned types, Causality causality,
                                  Problems *p) {
    const Var *v = find_var(f, name);
    if (!v) {
        problem(p, "%s (%s): no variable %s", f->role, f->arg, name);
        return 0;
    }
    if (!(types & (1u << v->type)))
        problem(p, "%s (%s): %s is %s %s (modelDescription.xml line %ld), not of the type this "
                   "master exchanges",
                f->role, f->arg, name, v->type == T_INTEGER ? "an" : "a", TYPE_NAMES[v->type],
                v->line);
    if (causality != C_COUNT && v->causality != causality)
        problem(p, "%s (%s): %s has causality %s (modelDescription.xml line %ld), expected %s",
                f->role, f->arg, name, CAUSALITY_NAMES[v->causality], v->line,
                CAUSALITY_NAMES[causality]);
    return v->vr;
}

static void resolve_all(const Fmu *f, const char *const *names, size_t n, unsigned types,
                        Causality causality, fmi2ValueReference *out, Problems *p) {
    for (size_t i = 0; i < n; i++) out[i] = resolve(f, names[i], types, causality, p);
}

/* A start value to set before initialization. */
typedef struct {
    Fmu *f;
    const char *prefix; /* "plant:" or "ctrl:" for one of the command line, "" for the scenario's */
    char name[256];
    const char *text;
    const Var *var;
    fmi2Real real;
    fmi2Integer integer;
    fmi2Boolean boolean;
} Param;

/* p->var and the value parsed by its type; a problem when the name is unknown or the value does
 * not parse. */
static void resolve_param(Param *p, Problems *pb) {
    const char *s = p->text;
    char *end;
    p->var = find_var(p->f, p->name);
    if (!p->var) {
        problem(pb, "unknown variable %s%s: %s has no variable of that name", p->prefix, p->name,
                p->f->xml_path);
        return;
    }
    errno = 0;
    switch (p->var->type) {
    case T_REAL:
        p->real = strtod(s, &end);
        if (!*s || *end || is_space(*s) || errno == ERANGE || !isfinite(p->real))
            problem(pb, "%s%s=%s: not a finite Real", p->prefix, p->name, s);
        break;
    case T_INTEGER:
    case T_ENUMERATION: {
        long v = strtol(s, &end, 10);
        if (!*s || *end || is_space(*s) || errno == ERANGE || v < INT_MIN || v > INT_MAX)
            problem(pb, "%s%s=%s: not an %s (a 32-bit integer)", p->prefix, p->name, s,
                    TYPE_NAMES[p->var->type]);
        p->integer = (fmi2Integer)v;
        break;
    }
    case T_BOOLEAN:
        if (!strcmp(s, "true") || !strcmp(s, "1"))
            p->boolean = fmi2True;
        else if (!strcmp(s, "false") || !strcmp(s, "0"))
            p->boolean = fmi2False;
        else
            problem(pb, "%s%s=%s: not a Boolean (true, false, 1 or 0)", p->prefix, p->name, s);
        break;
    case T_STRING:
    case T_COUNT:
        break;
    }
}

static void set_param(const Param *p) {
    const Fmu *f = p->f;
    fmi2ValueReference vr = p->var->vr;
    char detail[600];
    fmi2Status s = fmi2Error;
    const char *call = "";
    snprintf(detail, sizeof detail, "%s=%s", p->name, p->text);
    switch (p->var->type) {
    case T_REAL:
        call = "fmi2SetReal";
        s = f->api.SetReal(f->c, &vr, 1, &p->real);
        break;
    case T_INTEGER:
    case T_ENUMERATION:
        call = "fmi2SetInteger";
        s = f->api.SetInteger(f->c, &vr, 1, &p->integer);
        break;
    case T_BOOLEAN:
        call = "fmi2SetBoolean";
        s = f->api.SetBoolean(f->c, &vr, 1, &p->boolean);
        break;
    case T_STRING:
    case T_COUNT:
        call = "fmi2SetString";
        s = f->api.SetString(f->c, &vr, 1, &p->text);
        break;
    }
    check(f, s, call, detail);
}

/* ---------------------------------------------------------------- loading and calling */

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    char buf[4096];
    const Fmu *f = env;
    HARNESS_FORMAT_LOG(buf, message, "(null message)");
    if (g_verbose || status != fmi2OK)
        fprintf(stderr, "  log %s [%s] %s %s: %s\n", f ? f->role : "?", instance ? instance : "(null)",
                harness_status_name(status), category ? category : "(null)", buf);
}

static void load_library(Fmu *f) {
    char so[PATH_MAX + 256], prog[PATH_MAX + 300];
    snprintf(so, sizeof so, "%s/binaries/linux64/%s.so", f->dir, f->model_identifier);
    snprintf(prog, sizeof prog, PROG ": %s: %s", f->role, so);
    /* on failure these print the line that says why */
    f->lib = harness_dlopen(so, "%s: dlopen", prog);
    if (!f->lib || !load_api(f->lib, prog, &f->api)) quit(2);
}

/* "file://" + the percent-encoded absolute path of DIR/resources. */
static void resource_uri(const Fmu *f, char *out, size_t size) {
    static const char HEX[] = "0123456789ABCDEF";
    char path[PATH_MAX + 16];
    size_t o;
    snprintf(path, sizeof path, "%s/resources", f->dir);
    o = (size_t)snprintf(out, size, "file://");
    for (const char *p = path; *p && o + 4 < size; p++) {
        unsigned char c = (unsigned char)*p;
        if (isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~') {
            out[o++] = (char)c;
        } else {
            out[o++] = '%';
            out[o++] = HEX[c >> 4];
            out[o++] = HEX[c & 15];
        }
    }
    out[o] = '\0';
}

static void instantiate(Fmu *f) {
    char uri[3 * PATH_MAX + 64];
    resource_uri(f, uri, sizeof uri);
    harness_callbacks(&f->cb, logger, f);
    f->c = f->api.Instantiate(f->role, fmi2CoSimulation, f->guid, uri, &f->cb, fmi2False, fmi2False);
    if (!f->c)
        die(1, "fmi2Instantiate(%s, GUID %s, resources %s) returned NULL", f->role, f->guid, uri);
    check(f, f->api.SetupExperiment(f->c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
          "fmi2SetupExperiment", "start 0, no stop time");
}

static void get_real(const Fmu *f, const fmi2ValueReference *vr, size_t n, fmi2Real *v) {
    check(f, f->api.GetReal(f->c, vr, n, v), "fmi2GetReal", NULL);
}

static void set_real(const Fmu *f, const fmi2ValueReference *vr, size_t n, const fmi2Real *v) {
    check(f, f->api.SetReal(f->c, vr, n, v), "fmi2SetReal", NULL);
}

static void do_step(Fmu *f, double t, double h) {
    char detail[96];
    double t0 = now();
    fmi2Status s = f->api.DoStep(f->c, t, h, fmi2True);
    f->dostep_s += now() - t0;
    if (s != fmi2OK) {
        snprintf(detail, sizeof detail, "t=%.17g, h=%.17g", t, h);
        check(f, s, "fmi2DoStep", detail);
    }
}

/* ---------------------------------------------------------------- the run */

static const char *const SENSORS[] = {"amb1.sensor.x", "amb1.sensor.y", "amb2.sensor.x",
                                      "amb2.sensor.y"};
static const char *const FORCES[] = {"amb1.Fx", "amb1.Fy", "amb2.Fx", "amb2.Fy"};
static const char *const RECORD[] = {"amb1.sensor.x", "amb1.sensor.y", "amb2.sensor.x",
                                     "amb2.sensor.y", "rb2.rotor.x",   "rb2.rotor.y",
                                     "rb2.contact.force", "rb1.contact.force"};
/* RotorDrop's parameters of the scenario (amb_cosim.PLANT_PARAMS): the AMB force inputs hold the
 * rotor (amb.mode 2 = forceInputs), no timed drop (only the input drop triggers it), no decay. */
static const char *const PLANT_SCENARIO[][2] = {
    {"amb.mode", "2"}, {"drop.time", "-1"}, {"drop.decayTime", "0"}};
#define N_SENSORS 4
#define N_FORCES 4
#define N_RECORD 8

static void usage(void) {
    fprintf(stderr,
            "usage: " PROG " ROTORDROP_DIR CONTROLLER_DIR OUT.csv [stop=0.075] [step=1e-4] "
            "[drop=0.05] [exchange=gauss-seidel|jacobi] [plant:NAME=VALUE ...] "
            "[ctrl:NAME=VALUE ...]\n");
    exit(2);
}

static double parse_double_option(const char *arg, const char *value) {
    char *end;
    double v;
    errno = 0;
    v = strtod(value, &end);
    if (!*value || *end || is_space(*value) || errno == ERANGE || !isfinite(v))
        die(2, "%s: not a finite number", arg);
    return v;
}

static void write_row(FILE *out, double t, const fmi2Real *rec, const fmi2Real *forces, int dropped) {
    fprintf(out, "%.17g", t);
    for (int i = 0; i < N_RECORD; i++) fprintf(out, ",%.17g", rec[i]);
    for (int i = 0; i < N_FORCES; i++) fprintf(out, ",%.17g", forces[i]);
    fprintf(out, ",%d\n", dropped ? 1 : 0);
}

int main(int argc, char **argv) {
    static Fmu plant = {.role = "RotorDrop"}, ctrl = {.role = "controller"};
    double stop = 0.075, step = 1e-4, drop = 0.05, wall0, wall, ratio;
    const char *csv_path;
    char drop_text[64];
    Param *params;
    size_t nparams = 0;
    long n;
    Problems pb = {.len = 0};
    fmi2ValueReference p_sens[N_SENSORS], p_rec[N_RECORD], p_forces[N_FORCES], p_drop, p_dropped;
    fmi2ValueReference c_sens[N_SENSORS], c_forces[N_FORCES], c_failed;
    fmi2Real sens[N_SENSORS], forces[N_FORCES], rec[N_RECORD];
    fmi2Boolean failed, dropped;
    FILE *out;
    int separate, jacobi = 0;

    const char *verbose = getenv("COSIM_MASTER_VERBOSE");
    g_verbose = verbose && *verbose && strcmp(verbose, "0") != 0;
    if (argc < 4) usage();
    plant.arg = argv[1];
    ctrl.arg = argv[2];
    csv_path = argv[3];
    g_fmus[0] = &plant;
    g_fmus[1] = &ctrl;

    for (int i = 4; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "exchange=jacobi"))
            jacobi = 1;
        else if (!strcmp(a, "exchange=gauss-seidel"))
            jacobi = 0;
        else if (!strncmp(a, "exchange=", 9))
            die(2, "%s: the exchange is gauss-seidel or jacobi", a);
        else if (!strncmp(a, "drop=", 5))
            drop = parse_double_option(a, a + 5);
    }
    snprintf(drop_text, sizeof drop_text, "%.17g", drop);

    /* the scenario's RotorDrop parameters, the command line's, then powerFail.time */
    params = xmalloc((size_t)(argc + 4) * sizeof *params);
    for (size_t i = 0; i < sizeof PLANT_SCENARIO / sizeof PLANT_SCENARIO[0]; i++, nparams++) {
        int timed = jacobi && !strcmp(PLANT_SCENARIO[i][0], "drop.time");
        params[nparams] =
            (Param){.f = &plant, .prefix = "", .text = timed ? drop_text : PLANT_SCENARIO[i][1]};
        snprintf(params[nparams].name, sizeof params[0].name, "%s", PLANT_SCENARIO[i][0]);
    }
    for (int pass = 0; pass < 2; pass++) { /* plant: first, then ctrl: (argument order within) */
        const char *prefix = pass ? "ctrl:" : "plant:";
        for (int i = 4; i < argc; i++) {
            const char *a = argv[i], *eq;
            size_t np = strlen(prefix);
            if (strncmp(a, prefix, np) != 0) continue;
            eq = strchr(a + np, '=');
            if (!eq || eq == a + np) die(2, "%s: expected %sNAME=VALUE", a, prefix);
            if ((size_t)(eq - (a + np)) >= sizeof params[0].name)
                die(2, "%s: the name is too long", a);
            params[nparams] = (Param){.f = pass ? &ctrl : &plant, .prefix = prefix, .text = eq + 1};
            memcpy(params[nparams].name, a + np, (size_t)(eq - (a + np)));
            params[nparams].name[eq - (a + np)] = '\0';
            nparams++;
        }
    }
    for (int i = 4; i < argc; i++) {
        const char *a = argv[i];
        if (!strncmp(a, "plant:", 6) || !strncmp(a, "ctrl:", 5)) continue;
        if (!strncmp(a, "stop=", 5))
            stop = parse_double_option(a, a + 5);
        else if (!strncmp(a, "step=", 5))
            step = parse_double_option(a, a + 5);
        else if (!strncmp(a, "drop=", 5) || !strncmp(a, "exchange=", 9))
            continue; /* read above */
        else
            die(2, "unknown argument %s (expected stop=, step=, drop=, exchange=, "
                   "plant:NAME=VALUE or ctrl:NAME=VALUE)", a);
    }
    if (!(step > 0.0) || !(stop > 0.0)) die(2, "stop and step must be positive (stop=%g step=%g)", stop, step);
    if (!(stop / step <= (double)MAX_STEPS) || llround(stop / step) < 1)
        die(2, "stop / step = %g: between 1 and %ld steps", stop / step, MAX_STEPS);
    n = (long)llround(stop / step);
    params[nparams] = (Param){.f = &ctrl, .prefix = "", .text = drop_text};
    snprintf(params[nparams].name, sizeof params[0].name, "powerFail.time");
    nparams++;

    /* both model descriptions; every name resolved before anything is loaded */
    open_folder(&plant);
    open_folder(&ctrl);
    resolve_all(&plant, SENSORS, N_SENSORS, M_REAL, C_OUTPUT, p_sens, &pb);
    resolve_all(&plant, RECORD, N_RECORD, M_REAL, C_OUTPUT, p_rec, &pb);
    resolve_all(&plant, FORCES, N_FORCES, M_REAL, C_INPUT, p_forces, &pb);
    p_drop = resolve(&plant, "drop", M_BOOLEAN, C_INPUT, &pb);
    p_dropped = resolve(&plant, "dropped", M_BOOLEAN, C_OUTPUT, &pb);
    resolve_all(&ctrl, SENSORS, N_SENSORS, M_REAL, C_INPUT, c_sens, &pb);
    resolve_all(&ctrl, FORCES, N_FORCES, M_REAL, C_OUTPUT, c_forces, &pb);
    c_failed = resolve(&ctrl, "failed", M_BOOLEAN, C_OUTPUT, &pb);
    for (size_t i = 0; i < nparams; i++) {
        if (!params[i].prefix[0] && !find_var(params[i].f, params[i].name)) {
            problem(&pb, "%s (%s): no variable %s (a parameter of the scenario)", params[i].f->role,
                    params[i].f->arg, params[i].name);
            continue;
        }
        resolve_param(&params[i], &pb);
    }
    die_on_problems(&pb, "the FMUs do not fit the scenario or the command line");

    load_library(&plant);
    load_library(&ctrl);
    separate = plant.api.DoStep != ctrl.api.DoStep;

    if (!(out = fopen(csv_path, "w"))) die(2, "%s: %s", csv_path, strerror(errno));
    setvbuf(out, NULL, _IOFBF, 1 << 16);
    fprintf(out, "time");
    for (int i = 0; i < N_RECORD; i++) fprintf(out, ",%s", RECORD[i]);
    for (int i = 0; i < N_FORCES; i++) fprintf(out, ",F.%s", FORCES[i]);
    fprintf(out, ",dropped\n");

    /* ---- instantiate to free: the wall time */
    wall0 = now();
    instantiate(&plant);
    instantiate(&ctrl);
    for (size_t i = 0; i < nparams; i++) set_param(&params[i]);
    check(&plant, plant.api.EnterInitializationMode(plant.c), "fmi2EnterInitializationMode", NULL);
    check(&ctrl, ctrl.api.EnterInitializationMode(ctrl.c), "fmi2EnterInitializationMode", NULL);
    check(&plant, plant.api.ExitInitializationMode(plant.c), "fmi2ExitInitializationMode", NULL);
    if (!jacobi) {
        get_real(&plant, p_sens, N_SENSORS, sens);
        set_real(&ctrl, c_sens, N_SENSORS, sens);
    }
    check(&ctrl, ctrl.api.ExitInitializationMode(ctrl.c), "fmi2ExitInitializationMode", NULL);
    if (jacobi) {
        /* the connections start at 0 (fmpy.ssp) */
        memset(sens, 0, sizeof sens);
        memset(forces, 0, sizeof forces);
    } else {
        get_real(&ctrl, c_forces, N_FORCES, forces);
    }
    get_real(&plant, p_rec, N_RECORD, rec);
    write_row(out, 0.0, rec, forces, 0);

    for (long k = 0; jacobi && k < n; k++) {
        double t = (double)k * step;
        fmi2Real next_sens[N_SENSORS], next_forces[N_FORCES];
        set_real(&ctrl, c_sens, N_SENSORS, sens);
        do_step(&ctrl, t, step);
        get_real(&ctrl, c_forces, N_FORCES, next_forces);
        set_real(&plant, p_forces, N_FORCES, forces);
        do_step(&plant, t, step);
        get_real(&plant, p_sens, N_SENSORS, next_sens);
        get_real(&plant, p_rec, N_RECORD, rec);
        check(&plant, plant.api.GetBoolean(plant.c, &p_dropped, 1, &dropped), "fmi2GetBoolean",
              "dropped");
        write_row(out, t + step, rec, forces, dropped);
        memcpy(sens, next_sens, sizeof sens);
        memcpy(forces, next_forces, sizeof forces);
    }
    for (long k = 0; !jacobi && k < n; k++) {
        double t = (double)k * step;
        get_real(&plant, p_sens, N_SENSORS, sens);
        set_real(&ctrl, c_sens, N_SENSORS, sens);
        do_step(&ctrl, t, step);
        get_real(&ctrl, c_forces, N_FORCES, forces);
        check(&ctrl, ctrl.api.GetBoolean(ctrl.c, &c_failed, 1, &failed), "fmi2GetBoolean", "failed");
        set_real(&plant, p_forces, N_FORCES, forces);
        check(&plant, plant.api.SetBoolean(plant.c, &p_drop, 1, &failed), "fmi2SetBoolean", "drop");
        do_step(&plant, t, step);
        get_real(&plant, p_rec, N_RECORD, rec);
        check(&plant, plant.api.GetBoolean(plant.c, &p_dropped, 1, &dropped), "fmi2GetBoolean",
              "dropped");
        write_row(out, t + step, rec, forces, dropped);
    }

    check(&plant, plant.api.Terminate(plant.c), "fmi2Terminate", NULL);
    check(&ctrl, ctrl.api.Terminate(ctrl.c), "fmi2Terminate", NULL);
    plant.api.FreeInstance(plant.c);
    plant.c = NULL;
    ctrl.api.FreeInstance(ctrl.c);
    ctrl.c = NULL;
    wall = now() - wall0;

    for (int i = 0; i < 2; i++) {
        if (dlclose(g_fmus[i]->lib) != 0)
            fprintf(stderr, PROG ": warning: dlclose(%s): %s\n", g_fmus[i]->role, dlerror());
        g_fmus[i]->lib = NULL;
    }
    if (ferror(out) | fclose(out)) die(2, "%s: write error", csv_path);

    {
        double simulated = (double)(n - 1) * step + step;
        ratio = wall / simulated;
        printf("{\"simulated_s\": %.17g, \"wall_s\": %.17g, \"wall_per_simulated_s\": %.17g, "
               "\"rotordrop_dostep_s\": %.17g, \"controller_dostep_s\": %.17g, \"steps\": %ld, "
               "\"separate_loads\": %s}\n",
               simulated, wall, ratio, plant.dostep_s, ctrl.dostep_s, n,
               separate ? "true" : "false");
    }
    for (int i = 0; i < 2; i++) {
        for (size_t v = 0; v < g_fmus[i]->nvars; v++) free(g_fmus[i]->vars[v].name);
        free(g_fmus[i]->vars);
        free(g_fmus[i]->guid);
        free(g_fmus[i]->model_identifier);
    }
    free(params);
    return 0;
}
