/* A minimal FMI 2.0 Co-Simulation importer for tests/windows/run: the same source is
 * compiled natively with gcc (dlopen) and for win64 with mingw (LoadLibrary, run under
 * wine64), so the two platforms' binaries of one FMU can be compared number for number.
 *
 *   driver BINARY GUID RESOURCE_URI STEPS STEP_SIZE [options]
 *
 *   --set-real VR=VALUE    fmi2SetReal before initialisation (repeatable; parameters, inputs)
 *   --set-int VR=VALUE     fmi2SetInteger, likewise
 *   --set-bool VR=0|1      fmi2SetBoolean, likewise
 *   --print VR,VR,...      real values printed (one line "t v1 v2 ..." per sample, %.17g)
 *   --print-int VR,VR,...  integer values appended to each line
 *   --every K              a sample every K steps (default 0: after initialisation and at
 *                          the end only); the last step is always printed
 *   --checks               also: FMU state get/set round trip, serialize/deserialize into a
 *                          second instance, wrong value references, error paths (below)
 *
 * Output: stdout has the samples, "check ..." lines and a last "log ..." line with the
 * number of warnings and errors the FMU logged, so the outputs of the two platforms can be
 * compared as text; the FMU's log itself goes to stderr. Exit status 0 when all
 * went well, 1 when a check failed, 2 for a usage error, 3 when the binary or a symbol
 * cannot be loaded, 4 when an FMI call that must succeed did not.
 *
 * The fmi2 types are written out here (FMI 2.0 standard, fmi2TypesPlatform.h and
 * fmi2FunctionTypes.h) rather than taken from downloaded headers. */

#ifdef _WIN32
/* mingw's own printf/strtod (correctly rounded), not msvcrt's, so that %.17g and the
 * parsing of numbers are exactly those of glibc. */
#define __USE_MINGW_ANSI_STDIO 1
#include <windows.h>
#include <fcntl.h>
#include <io.h>
#else
#include <dlfcn.h>
#endif
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- FMI 2.0 types ---------------------------------------------------------------- */

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;

typedef enum {
    fmi2OK,
    fmi2Warning,
    fmi2Discard,
    fmi2Error,
    fmi2Fatal,
    fmi2Pending
} fmi2Status;

typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;

typedef enum {
    fmi2DoStepStatus,
    fmi2PendingStatus,
    fmi2LastSuccessfulTime,
    fmi2Terminated
} fmi2StatusKind;

#define fmi2True 1
#define fmi2False 0

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status,
                                   fmi2String, fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
    fmi2CallbackLogger logger;
    fmi2CallbackAllocateMemory allocateMemory;
    fmi2CallbackFreeMemory freeMemory;
    fmi2StepFinished stepFinished;
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef const char *(*fmi2GetVersionTYPE)(void);
typedef const char *(*fmi2GetTypesPlatformTYPE)(void);
typedef fmi2Component (*fmi2InstantiateTYPE)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                             const fmi2CallbackFunctions *, fmi2Boolean,
                                             fmi2Boolean);
typedef void (*fmi2FreeInstanceTYPE)(fmi2Component);
typedef fmi2Status (*fmi2SetDebugLoggingTYPE)(fmi2Component, fmi2Boolean, size_t,
                                              const fmi2String[]);
typedef fmi2Status (*fmi2SetupExperimentTYPE)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real,
                                              fmi2Boolean, fmi2Real);
typedef fmi2Status (*fmi2ComponentCallTYPE)(fmi2Component);
typedef fmi2Status (*fmi2GetRealTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                      fmi2Real *);
typedef fmi2Status (*fmi2GetIntegerTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                         fmi2Integer *);
typedef fmi2Status (*fmi2SetRealTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                      const fmi2Real *);
typedef fmi2Status (*fmi2SetIntegerTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                         const fmi2Integer *);
typedef fmi2Status (*fmi2SetBooleanTYPE)(fmi2Component, const fmi2ValueReference *, size_t,
                                         const fmi2Boolean *);
typedef fmi2Status (*fmi2GetFMUstateTYPE)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*fmi2SetFMUstateTYPE)(fmi2Component, fmi2FMUstate);
typedef fmi2Status (*fmi2FreeFMUstateTYPE)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*fmi2SerializedFMUstateSizeTYPE)(fmi2Component, fmi2FMUstate, size_t *);
typedef fmi2Status (*fmi2SerializeFMUstateTYPE)(fmi2Component, fmi2FMUstate, fmi2Byte *,
                                                size_t);
typedef fmi2Status (*fmi2DeSerializeFMUstateTYPE)(fmi2Component, const fmi2Byte *, size_t,
                                                  fmi2FMUstate *);
typedef fmi2Status (*fmi2DoStepTYPE)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
typedef fmi2Status (*fmi2GetRealStatusTYPE)(fmi2Component, fmi2StatusKind, fmi2Real *);

static struct {
    fmi2GetVersionTYPE GetVersion;
    fmi2GetTypesPlatformTYPE GetTypesPlatform;
    fmi2InstantiateTYPE Instantiate;
    fmi2FreeInstanceTYPE FreeInstance;
    fmi2SetDebugLoggingTYPE SetDebugLogging;
    fmi2SetupExperimentTYPE SetupExperiment;
    fmi2ComponentCallTYPE EnterInitializationMode;
    fmi2ComponentCallTYPE ExitInitializationMode;
    fmi2ComponentCallTYPE Terminate;
    fmi2ComponentCallTYPE Reset;
    fmi2GetRealTYPE GetReal;
    fmi2GetIntegerTYPE GetInteger;
    fmi2SetRealTYPE SetReal;
    fmi2SetIntegerTYPE SetInteger;
    fmi2SetBooleanTYPE SetBoolean;
    fmi2GetFMUstateTYPE GetFMUstate;
    fmi2SetFMUstateTYPE SetFMUstate;
    fmi2FreeFMUstateTYPE FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE DeSerializeFMUstate;
    fmi2DoStepTYPE DoStep;
    fmi2GetRealStatusTYPE GetRealStatus;
} fmi;

/* ---- loading ---------------------------------------------------------------------- */

#ifdef _WIN32
static HMODULE library;

static int load_library(const char *path)
{
    /* The standard search order for the DLL's own dependencies: the directory of this
     * .exe first, where tests/windows/run puts the stand-ins (see stand-ins/). */
    library = LoadLibraryA(path);
    if (!library) {
        fprintf(stderr, "driver: LoadLibrary(%s) failed: error %lu\n", path,
                (unsigned long)GetLastError());
        return 0;
    }
    return 1;
}

static void *symbol(const char *name)
{
    return (void *)GetProcAddress(library, name);
}

static void unload_library(void)
{
    FreeLibrary(library);
}
#else
static void *library;

static int load_library(const char *path)
{
    library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "driver: dlopen(%s) failed: %s\n", path, dlerror());
        return 0;
    }
    return 1;
}

static void *symbol(const char *name)
{
    return dlsym(library, name);
}

static void unload_library(void)
{
    dlclose(library);
}
#endif

static int load_symbols(void)
{
    int ok = 1;
#define LOAD(field)                                                                        \
    do {                                                                                   \
        *(void **)&fmi.field = symbol("fmi2" #field);                                      \
        if (!fmi.field) {                                                                  \
            fprintf(stderr, "driver: the binary exports no fmi2" #field "\n");             \
            ok = 0;                                                                        \
        }                                                                                  \
    } while (0)
    LOAD(GetVersion);
    LOAD(GetTypesPlatform);
    LOAD(Instantiate);
    LOAD(FreeInstance);
    LOAD(SetDebugLogging);
    LOAD(SetupExperiment);
    LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode);
    LOAD(Terminate);
    LOAD(Reset);
    LOAD(GetReal);
    LOAD(GetInteger);
    LOAD(SetReal);
    LOAD(SetInteger);
    LOAD(SetBoolean);
    LOAD(GetFMUstate);
    LOAD(SetFMUstate);
    LOAD(FreeFMUstate);
    LOAD(SerializedFMUstateSize);
    LOAD(SerializeFMUstate);
    LOAD(DeSerializeFMUstate);
    LOAD(DoStep);
    LOAD(GetRealStatus);
#undef LOAD
    return ok;
}

/* ---- logger ----------------------------------------------------------------------- */

static const char *status_name(fmi2Status s)
{
    static const char *names[] = {"OK", "Warning", "Discard", "Error", "Fatal", "Pending"};
    return (unsigned)s < 6 ? names[s] : "?";
}

/* Messages logged per status, for the checks of the error paths. */
static int logged[6];

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...)
{
    va_list args;
    (void)env;
    if ((unsigned)status < 6)
        logged[status]++;
    fprintf(stderr, "[%s] %s %s: ", instance ? instance : "(null)", status_name(status),
            category ? category : "(null)");
    va_start(args, message);
    if (message)
        vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

static const fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};

/* ---- arguments -------------------------------------------------------------------- */

#define MAX_ITEMS 256

typedef struct {
    fmi2ValueReference vr[MAX_ITEMS];
    double real[MAX_ITEMS];
    int integer[MAX_ITEMS];
    size_t n;
} Items;

static void usage(void)
{
    fprintf(stderr,
            "usage: driver BINARY GUID RESOURCE_URI STEPS STEP_SIZE [--set-real VR=V]... "
            "[--set-int VR=V]... [--set-bool VR=0|1]... [--print VR,...] "
            "[--print-int VR,...] [--every K] [--checks]\n");
    exit(2);
}

static unsigned long parse_ulong(const char *s)
{
    char *end;
    unsigned long v = strtoul(s, &end, 10);
    if (end == s || *end)
        usage();
    return v;
}

static double parse_double(const char *s)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end)
        usage();
    return v;
}

/* "VR=VALUE" into the next slot of `items`; `real` says how VALUE is read. */
static void parse_assignment(Items *items, const char *arg, int real)
{
    char buf[128];
    char *eq;
    if (items->n == MAX_ITEMS || strlen(arg) >= sizeof buf)
        usage();
    strcpy(buf, arg);
    eq = strchr(buf, '=');
    if (!eq)
        usage();
    *eq = 0;
    items->vr[items->n] = (fmi2ValueReference)parse_ulong(buf);
    if (real)
        items->real[items->n] = parse_double(eq + 1);
    else
        items->integer[items->n] = (int)strtol(eq + 1, NULL, 10);
    items->n++;
}

/* "VR,VR,..." appended to `items`. */
static void parse_list(Items *items, const char *arg)
{
    char buf[4096];
    char *tok;
    if (strlen(arg) >= sizeof buf)
        usage();
    strcpy(buf, arg);
    for (tok = strtok(buf, ","); tok; tok = strtok(NULL, ",")) {
        if (items->n == MAX_ITEMS)
            usage();
        items->vr[items->n++] = (fmi2ValueReference)parse_ulong(tok);
    }
}

/* ---- helpers ---------------------------------------------------------------------- */

static Items set_real, set_int, set_bool, print_real, print_int;
static int failures;

static void must(fmi2Status s, const char *what)
{
    if (s != fmi2OK) {
        fprintf(stderr, "driver: %s returned %d (%s)\n", what, (int)s, status_name(s));
        exit(4);
    }
}

static void check(int ok, const char *name, const char *detail)
{
    printf("check %s %s%s%s\n", name, ok ? "ok" : "FAILED", detail ? ": " : "",
           detail ? detail : "");
    if (!ok)
        failures++;
}

/* The values to print, read into `real` and `integer`. */
static void read_values(fmi2Component c, double *real, int *integer)
{
    if (print_real.n)
        must(fmi.GetReal(c, print_real.vr, print_real.n, real), "fmi2GetReal");
    if (print_int.n)
        must(fmi.GetInteger(c, print_int.vr, print_int.n, integer), "fmi2GetInteger");
}

static void print_sample(double t, const double *real, const int *integer)
{
    size_t i;
    printf("%.17g", t);
    for (i = 0; i < print_real.n; i++)
        printf(" %.17g", real[i]);
    for (i = 0; i < print_int.n; i++)
        printf(" %d", integer[i]);
    putchar('\n');
}

static int same_values(const double *a, const int *ai, const double *b, const int *bi)
{
    /* Bit for bit: a restored state must reproduce the run exactly. */
    return memcmp(a, b, print_real.n * sizeof *a) == 0 &&
           memcmp(ai, bi, print_int.n * sizeof *ai) == 0;
}

/* With logging on, so that warnings at instantiation (a resource location that is no
 * folder, say) reach the log and the counts compared; the per-call log is switched off. */
static fmi2Component instantiate(const char *name, const char *guid, const char *uri)
{
    static const fmi2String calls[] = {"logCalls"};
    fmi2Component c =
        fmi.Instantiate(name, fmi2CoSimulation, guid, uri, &callbacks, fmi2False, fmi2True);
    if (c)
        must(fmi.SetDebugLogging(c, fmi2False, 1, calls), "fmi2SetDebugLogging");
    return c;
}

/* An instantiated (or reset) instance set up, given the values, initialised. */
static void initialise(fmi2Component c, double stop_time)
{
    must(fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, stop_time),
         "fmi2SetupExperiment");
    if (set_real.n)
        must(fmi.SetReal(c, set_real.vr, set_real.n, set_real.real), "fmi2SetReal");
    if (set_int.n)
        must(fmi.SetInteger(c, set_int.vr, set_int.n, set_int.integer), "fmi2SetInteger");
    if (set_bool.n)
        must(fmi.SetBoolean(c, set_bool.vr, set_bool.n, set_bool.integer), "fmi2SetBoolean");
    must(fmi.EnterInitializationMode(c), "fmi2EnterInitializationMode");
    must(fmi.ExitInitializationMode(c), "fmi2ExitInitializationMode");
}

/* Instantiate and initialise: an instance at the start time. */
static fmi2Component start(const char *name, const char *guid, const char *uri,
                           double stop_time)
{
    fmi2Component c = instantiate(name, guid, uri);
    if (!c) {
        fprintf(stderr, "driver: fmi2Instantiate(%s) returned NULL\n", name);
        exit(4);
    }
    initialise(c, stop_time);
    return c;
}

/* Steps from `*t` (updated) to step `to`, starting after step `from`. */
static void run_steps(fmi2Component c, double *t, double h, unsigned long from,
                      unsigned long to)
{
    unsigned long k;
    for (k = from; k < to; k++) {
        must(fmi.DoStep(c, *t, h, fmi2True), "fmi2DoStep");
        *t += h;
    }
}

/* ---- main ------------------------------------------------------------------------- */

/* The last line of the output (what the FMU logged), then the library unloaded. */
static int finish(int status)
{
    printf("log warnings %d errors %d fatal %d\n", logged[fmi2Warning], logged[fmi2Error],
           logged[fmi2Fatal]);
    unload_library();
    fflush(stdout);
    return status;
}

int main(int argc, char **argv)
{
    const char *binary, *guid, *uri;
    unsigned long steps, every = 0, k, half;
    double h, t = 0.0, stop;
    int checks = 0, i;
    static double values[MAX_ITEMS], again[MAX_ITEMS];
    static int ivalues[MAX_ITEMS], iagain[MAX_ITEMS];
    fmi2Component c;

#ifdef _WIN32
    /* "\n", not "\r\n": the outputs of both platforms are compared as text. */
    _setmode(_fileno(stdout), _O_BINARY);
    _setmode(_fileno(stderr), _O_BINARY);
#endif
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);

    if (argc < 6)
        usage();
    binary = argv[1];
    guid = argv[2];
    uri = argv[3];
    steps = parse_ulong(argv[4]);
    h = parse_double(argv[5]);
    for (i = 6; i < argc; i++) {
        const char *a = argv[i];
        const char *next = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(a, "--checks")) {
            checks = 1;
            continue;
        }
        if (!next)
            usage();
        i++;
        if (!strcmp(a, "--set-real"))
            parse_assignment(&set_real, next, 1);
        else if (!strcmp(a, "--set-int"))
            parse_assignment(&set_int, next, 0);
        else if (!strcmp(a, "--set-bool"))
            parse_assignment(&set_bool, next, 0);
        else if (!strcmp(a, "--print"))
            parse_list(&print_real, next);
        else if (!strcmp(a, "--print-int"))
            parse_list(&print_int, next);
        else if (!strcmp(a, "--every"))
            every = parse_ulong(next);
        else
            usage();
    }

    if (!load_library(binary))
        return 3;
    if (!load_symbols())
        return 3;
    if (strcmp(fmi.GetVersion(), "2.0") != 0 || strcmp(fmi.GetTypesPlatform(), "default")) {
        fprintf(stderr, "driver: fmi2GetVersion %s, fmi2GetTypesPlatform %s\n",
                fmi.GetVersion(), fmi.GetTypesPlatform());
        return 4;
    }

    /* The stop time is where one more step than asked for ends (the checks take it),
     * with room for rounding. */
    stop = (double)(steps + 1) * h * (1.0 + 1e-12);
    c = start("main", guid, uri, stop);
    read_values(c, values, ivalues);
    print_sample(t, values, ivalues);

    half = steps / 2;
    {
        fmi2FMUstate mid = NULL, restored = NULL;
        fmi2Byte *bytes = NULL;
        size_t size = 0;
        fmi2Component c2;
        double t_mid = 0.0, t2;
        char detail[160];
        fmi2ValueReference bad[2];
        fmi2Real out[2];
        fmi2Integer iout[2];
        int errors;

        for (k = 0; k <= steps; k++) {
            if (checks && k == half) {
                /* The state after half the steps (the start for a single step). */
                must(fmi.GetFMUstate(c, &mid), "fmi2GetFMUstate");
                must(fmi.SerializedFMUstateSize(c, mid, &size), "fmi2SerializedFMUstateSize");
                bytes = malloc(size ? size : 1);
                if (!bytes) {
                    fprintf(stderr, "driver: out of memory\n");
                    return 4;
                }
                must(fmi.SerializeFMUstate(c, mid, bytes, size), "fmi2SerializeFMUstate");
                t_mid = t;
            }
            if (k == steps)
                break;
            must(fmi.DoStep(c, t, h, fmi2True), "fmi2DoStep");
            t += h;
            if ((every && (k + 1) % every == 0) || k + 1 == steps) {
                read_values(c, values, ivalues);
                print_sample(t, values, ivalues);
            }
        }
        read_values(c, values, ivalues);
        if (!checks) {
            must(fmi.Terminate(c), "fmi2Terminate");
            fmi.FreeInstance(c);
            return finish(0);
        }
        printf("check serialized-size %lu\n", (unsigned long)size);

        /* 1. fmi2GetFMUstate/SetFMUstate: back to mid-run, the second half again. */
        must(fmi.SetFMUstate(c, mid), "fmi2SetFMUstate");
        t2 = t_mid;
        run_steps(c, &t2, h, half, steps);
        read_values(c, again, iagain);
        check(t2 == t && same_values(values, ivalues, again, iagain), "get-set-state", NULL);

        /* 2. fmi2SerializeFMUstate/DeSerializeFMUstate into a second instance. */
        c2 = start("second", guid, uri, stop);
        must(fmi.DeSerializeFMUstate(c2, bytes, size, &restored), "fmi2DeSerializeFMUstate");
        must(fmi.SetFMUstate(c2, restored), "fmi2SetFMUstate (deserialized)");
        t2 = t_mid;
        run_steps(c2, &t2, h, half, steps);
        read_values(c2, again, iagain);
        check(same_values(values, ivalues, again, iagain), "serialize-deserialize", NULL);
        must(fmi.FreeFMUstate(c2, &restored), "fmi2FreeFMUstate");
        check(restored == NULL, "free-state-nulls-pointer", NULL);

        /* 3. Wrong value references: fmi2Error (3), a logged error, nothing changed. */
        bad[0] = print_real.n ? print_real.vr[0] : 0;
        bad[1] = 1000000u;
        errors = logged[fmi2Error];
        out[0] = out[1] = -1.0;
        {
            fmi2Status s1 = fmi.GetReal(c, bad, 2, out);
            fmi2Status s2 = fmi.SetReal(c, &bad[1], 1, out);
            fmi2Status s3 = fmi.GetInteger(c, &bad[1], 1, iout);
            fmi2Status s4 = fmi.GetReal(c, NULL, 1, out); /* null with nvr = 1 */
            snprintf(detail, sizeof detail, "statuses %d %d %d %d, errors logged %d", (int)s1,
                     (int)s2, (int)s3, (int)s4, logged[fmi2Error] - errors);
            check(s1 == fmi2Error && s2 == fmi2Error && s3 == fmi2Error && s4 == fmi2Error &&
                      logged[fmi2Error] - errors == 4 && out[0] == -1.0 && out[1] == -1.0,
                  "wrong-value-reference", detail);
        }
        /* ... and the instance still works: the same values as before the bad calls. */
        read_values(c, again, iagain);
        check(same_values(values, ivalues, again, iagain), "usable-after-wrong-vr", NULL);

        /* 4. Error paths that must be refused without a crash (or panic): a step from the
         * wrong time, a non-positive step, a corrupted state, a wrong GUID, a state of one
         * instance freed through a null pointer; then the instance steps on normally. */
        errors = logged[fmi2Error];
        {
            fmi2Status s1 = fmi.DoStep(c, t + 1.0, h, fmi2True);
            fmi2Status s2 = fmi.DoStep(c, t, -h, fmi2True);
            fmi2Status s3, s4;
            fmi2FMUstate junk = NULL;
            fmi2Component c3;
            bytes[size / 2] ^= 0x5a;
            s3 = fmi.DeSerializeFMUstate(c, bytes, size, &junk);
            s4 = fmi.SetFMUstate(c, NULL);
            c3 = instantiate("wrong-guid", "{00000000-0000-0000-0000-000000000000}", uri);
            snprintf(detail, sizeof detail,
                     "statuses %d %d %d %d, wrong GUID %s, errors logged %d", (int)s1, (int)s2,
                     (int)s3, (int)s4, c3 ? "accepted" : "refused",
                     logged[fmi2Error] - errors);
            check(s1 == fmi2Error && s2 == fmi2Error && s3 == fmi2Error && s4 == fmi2Error &&
                      junk == NULL && c3 == NULL && logged[fmi2Error] - errors == 5,
                  "error-paths", detail);
            if (c3)
                fmi.FreeInstance(c3);
        }
        {
            /* The instance is not in the error state: one more step from where it is. */
            fmi2Status s = fmi.DoStep(c, t, h, fmi2True);
            fmi2Real last = -1.0;
            fmi2Status s2 = fmi.GetRealStatus(c, fmi2LastSuccessfulTime, &last);
            snprintf(detail, sizeof detail, "step %d, last successful time %.17g", (int)s,
                     last);
            check(s == fmi2OK && s2 == fmi2OK && last == t + h, "usable-after-errors", detail);
        }
        /* 5. fmi2Reset and a second run from the start reproduce the end of the first. */
        must(fmi.Reset(c2), "fmi2Reset");
        initialise(c2, stop);
        t2 = 0.0;
        run_steps(c2, &t2, h, 0, steps);
        read_values(c2, again, iagain);
        check(same_values(values, ivalues, again, iagain), "reset-rerun", NULL);

        must(fmi.FreeFMUstate(c, &mid), "fmi2FreeFMUstate");
        free(bytes);
        must(fmi.Terminate(c2), "fmi2Terminate");
        fmi.FreeInstance(c2);
        must(fmi.Terminate(c), "fmi2Terminate");
        fmi.FreeInstance(c);
    }
    return finish(failures ? 1 : 0);
}
