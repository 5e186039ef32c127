/* An FMI 2.0 Co-Simulation host in plain C: dlopen()s binaries/linux64/RotorBlade.so from an
 * extracted FMU and drives it through the standard functions only (the fmi2 headers are
 * fmpy's copy of the official ones). Used by `make valgrind` and by tests/python/test_hosts.py.
 *
 *   fmi_host DIR series [STOP [STEP]]  print "t tip.w" after initialization and every step
 *                                       (default: the default experiment, 0-2 s at 1 ms)
 *   fmi_host DIR cycles N [ELEMENTS [FULL]]
 *                                       N x (instantiate, initialize, 10 steps, terminate, free);
 *                                       every FULL-th cycle (default: every one) also does FMU
 *                                       state get/serialize/deserialize/set/free, a tunable
 *                                       change, an illegal call, reset and re-initialization.
 *                                       ELEMENTS > 0 sets solver.elements (a cheaper eigenproblem
 *                                       for valgrind; the code paths are the same)
 *   fmi_host DIR long STOP [STEP]      one run, printing the last tip.w and the step count
 *   fmi_host DIR threads N STOP        N instances on N threads at once; each thread's tip.w
 *                                       series must equal the single-threaded one bit for bit
 *
 * Exit status 0 when every call returned what it should; messages on stderr otherwise. */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"

static struct {
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2SetupExperimentTYPE *setup_experiment;
    fmi2EnterInitializationModeTYPE *enter_init;
    fmi2ExitInitializationModeTYPE *exit_init;
    fmi2TerminateTYPE *terminate;
    fmi2ResetTYPE *reset;
    fmi2GetRealTYPE *get_real;
    fmi2SetRealTYPE *set_real;
    fmi2SetIntegerTYPE *set_integer;
    fmi2GetStringTYPE *get_string;
    fmi2DoStepTYPE *do_step;
    fmi2GetFMUstateTYPE *get_state;
    fmi2SetFMUstateTYPE *set_state;
    fmi2FreeFMUstateTYPE *free_state;
    fmi2SerializedFMUstateSizeTYPE *state_size;
    fmi2SerializeFMUstateTYPE *serialize;
    fmi2DeSerializeFMUstateTYPE *deserialize;
} F;

static char guid[128];
static char resources[4200];
static fmi2ValueReference vr_tip_w, vr_omega, vr_layup, vr_elements;
/* The whole-rotor case (issue 13). */
static fmi2ValueReference vr_blades, vr_velocity, vr_cyclic_sin, vr_v_inf, vr_thrust;

/* Errors the test provokes on purpose are counted, not printed. */
static int expected_errors;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    if (status >= fmi2Error && expected_errors > 0) {
        return;
    }
    char text[2048];
    va_list ap;
    va_start(ap, message);
    vsnprintf(text, sizeof text, message, ap);
    va_end(ap);
    fprintf(stderr, "[%s] %s (%d): %s\n", name, category, (int)status, text);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

static void *lib;

static void *sym(const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "missing symbol %s\n", name);
        exit(2);
    }
    return p;
}

/* The value reference of the ScalarVariable called `name` in modelDescription.xml. */
static fmi2ValueReference find_vr(const char *xml, const char *name) {
    char key[256];
    snprintf(key, sizeof key, "name=\"%s\"", name);
    const char *at = strstr(xml, key);
    const char *ref = at ? strstr(at, "valueReference=\"") : NULL;
    if (!ref) {
        fprintf(stderr, "no variable %s in modelDescription.xml\n", name);
        exit(2);
    }
    return (fmi2ValueReference)strtoul(ref + strlen("valueReference=\""), NULL, 10);
}

static void open_library(const char *dir);

static void load(const char *dir) {
    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    FILE *f = fopen(path, "rb");
    if (!f) {
        perror(path);
        exit(2);
    }
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *xml = malloc((size_t)n + 1);
    if (!xml || fread(xml, 1, (size_t)n, f) != (size_t)n) {
        fprintf(stderr, "cannot read %s\n", path);
        exit(2);
    }
    xml[n] = '\0';
    fclose(f);
    const char *g = strstr(xml, "guid=\"");
    if (!g) {
        fprintf(stderr, "no guid in %s\n", path);
        exit(2);
    }
    g += strlen("guid=\"");
    size_t len = strcspn(g, "\"");
    if (len >= sizeof guid) {
        exit(2);
    }
    memcpy(guid, g, len);
    guid[len] = '\0';
    vr_tip_w = find_vr(xml, "tip.w");
    vr_omega = find_vr(xml, "rotor.omega");
    vr_layup = find_vr(xml, "shell.layup");
    vr_elements = find_vr(xml, "solver.elements");
    vr_blades = find_vr(xml, "rotor.blades");
    vr_velocity = find_vr(xml, "hub.velocity[1]");
    vr_cyclic_sin = find_vr(xml, "rotor.cyclic_sin");
    vr_v_inf = find_vr(xml, "aero.V_inf");
    vr_thrust = find_vr(xml, "rotor.thrust");
    free(xml);

    snprintf(resources, sizeof resources, "file://%s/resources", dir);
    open_library(dir);
}

/* dlopen() the FMU's binary and look the functions up. */
static void open_library(const char *dir) {
    char path[4096];
    snprintf(path, sizeof path, "%s/binaries/linux64/RotorBlade.so", dir);
    lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        exit(2);
    }
    /* POSIX guarantees that a void * from dlsym converts to a function pointer. */
#define LOAD(field, name) *(void **)(&F.field) = sym(name)
    LOAD(instantiate, "fmi2Instantiate");
    LOAD(free_instance, "fmi2FreeInstance");
    LOAD(setup_experiment, "fmi2SetupExperiment");
    LOAD(enter_init, "fmi2EnterInitializationMode");
    LOAD(exit_init, "fmi2ExitInitializationMode");
    LOAD(terminate, "fmi2Terminate");
    LOAD(reset, "fmi2Reset");
    LOAD(get_real, "fmi2GetReal");
    LOAD(set_real, "fmi2SetReal");
    LOAD(set_integer, "fmi2SetInteger");
    LOAD(get_string, "fmi2GetString");
    LOAD(do_step, "fmi2DoStep");
    LOAD(get_state, "fmi2GetFMUstate");
    LOAD(set_state, "fmi2SetFMUstate");
    LOAD(free_state, "fmi2FreeFMUstate");
    LOAD(state_size, "fmi2SerializedFMUstateSize");
    LOAD(serialize, "fmi2SerializeFMUstate");
    LOAD(deserialize, "fmi2DeSerializeFMUstate");
#undef LOAD
}

#define CHECK(call)                                                                 \
    do {                                                                            \
        fmi2Status s_ = (call);                                                     \
        if (s_ != fmi2OK) {                                                         \
            fprintf(stderr, "%s:%d: %s returned %d\n", __FILE__, __LINE__, #call,   \
                    (int)s_);                                                       \
            return 1;                                                               \
        }                                                                           \
    } while (0)

/* Instantiate and initialize; elements > 0 sets solver.elements first. */
static fmi2Component start(const char *name, int elements) {
    fmi2Component c =
        F.instantiate(name, fmi2CoSimulation, guid, resources, &callbacks, fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        return NULL;
    }
    if ((elements > 0 && F.set_integer(c, &vr_elements, 1, &elements) != fmi2OK) ||
        F.setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
        F.enter_init(c) != fmi2OK || F.exit_init(c) != fmi2OK) {
        fprintf(stderr, "initialization failed\n");
        F.free_instance(c);
        return NULL;
    }
    return c;
}

/* tip.w after initialization and after each of `n` steps of `h` into `w` (n + 1 values).
 * Time is the step count times h, as a host that avoids accumulating round-off does. */
static int run(const char *name, long n, double h, double *w) {
    fmi2Component c = start(name, 0);
    if (!c) {
        return 1;
    }
    CHECK(F.get_real(c, &vr_tip_w, 1, &w[0]));
    for (long k = 0; k < n; ++k) {
        CHECK(F.do_step(c, (double)k * h, h, fmi2True));
        CHECK(F.get_real(c, &vr_tip_w, 1, &w[k + 1]));
    }
    CHECK(F.terminate(c));
    F.free_instance(c);
    return 0;
}

static long steps(double stop, double h) {
    return lround(stop / h);
}

static int series(double stop, double h) {
    long n = steps(stop, h);
    double *w = malloc(sizeof(double) * (size_t)(n + 1));
    if (!w || run("blade", n, h, w)) {
        return 1;
    }
    for (long k = 0; k <= n; ++k) {
        printf("%.17g %.17g\n", (double)k * h, w[k]);
    }
    free(w);
    return 0;
}

/* The whole rotor in one instance: rotor.blades, hub.velocity[1] and rotor.cyclic_sin set
 * before initialization (aero.V_inf = 0), then rotor.thrust after initialization and after
 * each step of h, one "t value" line each. */
static int rotor(double stop, double h, int blades, double velocity, double cyclic_sin) {
    long n = steps(stop, h);
    fmi2Component c =
        F.instantiate("rotor", fmi2CoSimulation, guid, resources, &callbacks, fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate failed\n");
        return 1;
    }
    fmi2Integer nb = blades;
    fmi2Real v_inf = 0.0;
    CHECK(F.set_integer(c, &vr_blades, 1, &nb));
    CHECK(F.set_real(c, &vr_velocity, 1, &velocity));
    CHECK(F.set_real(c, &vr_cyclic_sin, 1, &cyclic_sin));
    CHECK(F.set_real(c, &vr_v_inf, 1, &v_inf));
    CHECK(F.setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
    CHECK(F.enter_init(c));
    CHECK(F.exit_init(c));
    fmi2Real y;
    CHECK(F.get_real(c, &vr_thrust, 1, &y));
    printf("%.17g %.17g\n", 0.0, y);
    for (long k = 0; k < n; ++k) {
        CHECK(F.do_step(c, (double)k * h, h, fmi2True));
        CHECK(F.get_real(c, &vr_thrust, 1, &y));
        printf("%.17g %.17g\n", (double)(k + 1) * h, y);
    }
    CHECK(F.terminate(c));
    F.free_instance(c);
    return 0;
}

/* One instantiate/initialize/step/free cycle; every `full`-th cycle also exercises the FMU
 * state functions, a tunable change, an illegal call and reset + re-initialization. */
static int cycle(int i, int elements, int full) {
    char name[32];
    snprintf(name, sizeof name, "blade%d", i);
    fmi2Component c = start(name, elements);
    if (!c) {
        return 1;
    }
    const double h = 1e-3;
    double w;
    for (int k = 0; k < 10; ++k) {
        CHECK(F.do_step(c, k * h, h, fmi2True));
    }
    if (full <= 0 || i % full != 0) {
        CHECK(F.get_real(c, &vr_tip_w, 1, &w));
        CHECK(F.terminate(c));
        F.free_instance(c);
        return isfinite(w) ? 0 : 1;
    }
    /* FMU state: snapshot, serialize, deserialize, restore, free. */
    fmi2FMUstate state = NULL, back = NULL;
    size_t size = 0;
    CHECK(F.get_state(c, &state));
    CHECK(F.state_size(c, state, &size));
    fmi2Byte *bytes = malloc(size);
    if (!bytes) {
        return 1;
    }
    CHECK(F.serialize(c, state, bytes, size));
    CHECK(F.deserialize(c, bytes, size, &back));
    free(bytes);
    CHECK(F.set_state(c, back));
    CHECK(F.free_state(c, &back));
    CHECK(F.free_state(c, &state));
    /* A tunable change, a string read, and an illegal call that must fail cleanly. */
    const double omega = 40.0;
    CHECK(F.set_real(c, &vr_omega, 1, &omega));
    fmi2String layup = NULL;
    CHECK(F.get_string(c, &vr_layup, 1, &layup));
    if (!layup || strcmp(layup, "[45/-45]s") != 0) {
        fprintf(stderr, "shell.layup = %s\n", layup ? layup : "(NULL)");
        return 1;
    }
    expected_errors = 1;
    fmi2Status s = F.do_step(c, 99.0, h, fmi2True);
    expected_errors = 0;
    if (s != fmi2Error) {
        fprintf(stderr, "fmi2DoStep at a wrong communication point returned %d\n", (int)s);
        return 1;
    }
    CHECK(F.do_step(c, 10 * h, h, fmi2True));
    CHECK(F.get_real(c, &vr_tip_w, 1, &w));
    if (!isfinite(w)) {
        return 1;
    }
    /* Reset from StepComplete, a second short run, terminate, free. */
    CHECK(F.reset(c));
    if (elements > 0) {
        CHECK(F.set_integer(c, &vr_elements, 1, &elements));
    }
    CHECK(F.setup_experiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
    CHECK(F.enter_init(c));
    CHECK(F.exit_init(c));
    CHECK(F.do_step(c, 0.0, h, fmi2True));
    CHECK(F.terminate(c));
    F.free_instance(c);
    return 0;
}

struct job {
    int index;
    long n;
    double h;
    double *w;
    int status;
};

static void *thread_main(void *arg) {
    struct job *j = arg;
    char name[32];
    snprintf(name, sizeof name, "thread%d", j->index);
    j->status = run(name, j->n, j->h, j->w);
    return NULL;
}

static int threads(int count, double stop) {
    const double h = 1e-3;
    long n = steps(stop, h);
    double *reference = malloc(sizeof(double) * (size_t)(n + 1));
    if (!reference || run("single", n, h, reference)) {
        return 1;
    }
    struct job *jobs = calloc((size_t)count, sizeof *jobs);
    pthread_t *ids = calloc((size_t)count, sizeof *ids);
    if (!jobs || !ids) {
        return 1;
    }
    for (int i = 0; i < count; ++i) {
        jobs[i] = (struct job){i, n, h, malloc(sizeof(double) * (size_t)(n + 1)), 1};
        if (!jobs[i].w || pthread_create(&ids[i], NULL, thread_main, &jobs[i]) != 0) {
            return 1;
        }
    }
    int bad = 0;
    for (int i = 0; i < count; ++i) {
        pthread_join(ids[i], NULL);
        if (jobs[i].status != 0 ||
            memcmp(jobs[i].w, reference, sizeof(double) * (size_t)(n + 1)) != 0) {
            fprintf(stderr, "thread %d differs from the single-threaded run\n", i);
            bad = 1;
        }
        free(jobs[i].w);
    }
    printf("threads %d steps %ld identical %s\n", count, n, bad ? "no" : "yes");
    free(jobs);
    free(ids);
    free(reference);
    return bad;
}

/* Resident set size, kB (Linux: /proc/self/statm, pages). */
static long rss_kb(void) {
    long size = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f || fscanf(f, "%ld %ld", &size, &resident) != 2) {
        if (f) {
            fclose(f);
        }
        return -1;
    }
    fclose(f);
    return resident * 4;
}

/* `n` cycles of dlclose + dlopen, each with a full simulation (2 s at 1 ms) in between, as a
 * parameter study in one process does (fmpy's simulate_fmu loads the FMU every call). Prints
 * the resident-set growth from cycle `warm` (allocator arenas settled) to the end. */
static int reload(const char *dir, int n, int warm) {
    long n_steps = steps(2.0, 1e-3);
    double *w = malloc(sizeof(double) * (size_t)(n_steps + 1));
    long before = 0;
    int rc = !w;
    for (int i = 0; i < n && rc == 0; ++i) {
        if (i == warm) {
            before = rss_kb();
        }
        rc = run("reload", n_steps, 1e-3, w);
        if (dlclose(lib) != 0) {
            fprintf(stderr, "dlclose: %s\n", dlerror());
            rc = 1;
        }
        open_library(dir);
    }
    long after = rss_kb();
    if (rc == 0) {
        printf("reload cycles %d rss_growth_kb %ld tip.w %.17g\n", n, after - before,
               w[n_steps]);
    }
    free(w);
    return rc;
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s DIR series|cycles|long|threads|reload|rotor ...\n", argv[0]);
        return 2;
    }
    load(argv[1]);
    const char *mode = argv[2];
    int rc;
    if (strcmp(mode, "series") == 0) {
        rc = series(argc > 3 ? atof(argv[3]) : 2.0, argc > 4 ? atof(argv[4]) : 1e-3);
    } else if (strcmp(mode, "cycles") == 0) {
        int n = argc > 3 ? atoi(argv[3]) : 1000;
        int elements = argc > 4 ? atoi(argv[4]) : 0;
        int full = argc > 5 ? atoi(argv[5]) : 1;
        rc = 0;
        for (int i = 0; i < n && rc == 0; ++i) {
            rc = cycle(i, elements, full);
        }
        if (rc == 0) {
            printf("cycles %d ok\n", n);
        }
    } else if (strcmp(mode, "long") == 0) {
        double stop = argc > 3 ? atof(argv[3]) : 20.0;
        double h = argc > 4 ? atof(argv[4]) : 1e-3;
        long n = steps(stop, h);
        double *w = malloc(sizeof(double) * (size_t)(n + 1));
        rc = !w || run("long", n, h, w);
        if (rc == 0) {
            printf("long steps %ld tip.w %.17g\n", n, w[n]);
        }
        free(w);
    } else if (strcmp(mode, "rotor") == 0 && argc > 7) {
        rc = rotor(atof(argv[3]), atof(argv[4]), atoi(argv[5]), atof(argv[6]), atof(argv[7]));
    } else if (strcmp(mode, "reload") == 0) {
        rc = reload(argv[1], argc > 3 ? atoi(argv[3]) : 1000, argc > 4 ? atoi(argv[4]) : 20);
    } else if (strcmp(mode, "threads") == 0) {
        rc = threads(argc > 3 ? atoi(argv[3]) : 4, argc > 4 ? atof(argv[4]) : 0.5);
    } else {
        fprintf(stderr, "unknown mode %s\n", mode);
        rc = 2;
    }
    /* Unloaded, as a host does: the library gives its one-time variable table back at
     * unload (a fini hook), so nothing it allocated outlives it. */
    dlclose(lib);
    return rc;
}
