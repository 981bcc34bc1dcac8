/* The importer's side of the floor benchmark: an FMI 2.0 co-simulation FMU loaded with
 * dlopen and driven in a tight loop, as a C master would. */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include "floor.h"

typedef void *fmi2Component;
typedef int fmi2Status;
typedef void (*Logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, fmi2Status);
    void *environment;
} Callbacks;

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *,
                                     const Callbacks *, int, int);
typedef fmi2Status (*SetupExperiment)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*Mode)(fmi2Component);
typedef fmi2Status (*SetReal)(fmi2Component, const unsigned *, size_t, const double *);
typedef fmi2Status (*GetReal)(fmi2Component, const unsigned *, size_t, double *);
typedef fmi2Status (*SetInteger)(fmi2Component, const unsigned *, size_t, const int *);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, int);
typedef void (*FreeInstance)(fmi2Component);

struct floor_fmu {
    void *library;
    fmi2Component instance;
    FreeInstance free_instance;
    SetReal set_real;
    GetReal get_real;
    DoStep do_step;
    double time;
};

static void logger(void *env, const char *name, fmi2Status status, const char *category,
                   const char *message, ...) {
    (void)env;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%s %d %s] ", name, status, category);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static const Callbacks CALLBACKS = {logger, calloc, free, NULL, NULL};

floor_fmu *floor_fmu_open(const char *library, const char *guid, const char *resources,
                          int n_int, const unsigned *int_vrs, const int *int_values,
                          int n_bool, const unsigned *bool_vrs, const int *bool_values,
                          int n_real, const unsigned *real_vrs, const double *real_values,
                          char *error) {
    floor_fmu *fmu = calloc(1, sizeof(floor_fmu));
    fmu->library = dlopen(library, RTLD_NOW | RTLD_LOCAL);
    if (fmu->library == NULL) {
        snprintf(error, 256, "dlopen %s: %s", library, dlerror());
        free(fmu);
        return NULL;
    }
#define LOAD(type, field, name)                                                  \
    type field = (type)dlsym(fmu->library, name);                                \
    if (field == NULL) {                                                         \
        snprintf(error, 256, "%s does not export %s", library, name);            \
        dlclose(fmu->library);                                                   \
        free(fmu);                                                               \
        return NULL;                                                             \
    }
    LOAD(Instantiate, instantiate, "fmi2Instantiate")
    LOAD(SetupExperiment, setup, "fmi2SetupExperiment")
    LOAD(Mode, enter, "fmi2EnterInitializationMode")
    LOAD(Mode, exit, "fmi2ExitInitializationMode")
    LOAD(SetInteger, set_integer, "fmi2SetInteger")
    LOAD(SetInteger, set_boolean, "fmi2SetBoolean")
    LOAD(SetReal, set_real, "fmi2SetReal")
    LOAD(GetReal, get_real, "fmi2GetReal")
    LOAD(DoStep, do_step, "fmi2DoStep")
    LOAD(FreeInstance, free_instance, "fmi2FreeInstance")
#undef LOAD
    fmu->set_real = set_real;
    fmu->get_real = get_real;
    fmu->do_step = do_step;
    fmu->free_instance = free_instance;
    fmu->instance = instantiate("floor", 1, guid, resources, &CALLBACKS, 0, 0);
    if (fmu->instance == NULL) {
        snprintf(error, 256, "fmi2Instantiate of %s failed", library);
        dlclose(fmu->library);
        free(fmu);
        return NULL;
    }
    if (setup(fmu->instance, 0, 0.0, 0.0, 0, 0.0) != 0 || enter(fmu->instance) != 0 ||
        set_integer(fmu->instance, int_vrs, (size_t)n_int, int_values) != 0 ||
        set_boolean(fmu->instance, bool_vrs, (size_t)n_bool, bool_values) != 0 ||
        set_real(fmu->instance, real_vrs, (size_t)n_real, real_values) != 0 ||
        exit(fmu->instance) != 0) {
        snprintf(error, 256, "the initialization of %s failed (see its log)", library);
        floor_fmu_close(fmu);
        return NULL;
    }
    return fmu;
}

double floor_fmu_steps(floor_fmu *fmu, long n, double h, int n_in, const unsigned *in_vrs,
                       const double inputs[4], long period, const unsigned out_vrs[2]) {
    double sum = 0.0, y[2];
    for (long k = 0; k < n; k++) {
        const double *u = inputs + 2 * ((k / period) % 2);
        if ((n_in > 0 && fmu->set_real(fmu->instance, in_vrs, (size_t)n_in, u) != 0) ||
            fmu->do_step(fmu->instance, fmu->time, h, 1) != 0 ||
            fmu->get_real(fmu->instance, out_vrs, 2, y) != 0)
            return NAN;
        fmu->time += h;
        sum += y[0];
    }
    return sum;
}

double floor_fmu_calls(floor_fmu *fmu, long n, int set, unsigned vr) {
    double sum = 0.0, value = 0.5;
    for (long k = 0; k < n; k++) {
        fmi2Status status = set ? fmu->set_real(fmu->instance, &vr, 1, &value)
                                : fmu->get_real(fmu->instance, &vr, 1, &value);
        if (status != 0) return NAN;
        sum += value;
    }
    return set ? 0.0 : sum;
}

void floor_fmu_close(floor_fmu *fmu) {
    if (fmu->instance != NULL) fmu->free_instance(fmu->instance);
    dlclose(fmu->library);
    free(fmu);
}
