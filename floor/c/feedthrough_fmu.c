/* A minimal FMI 2.0 co-simulation FMU written for the floor benchmark: two Real inputs
 * (vr 0, 1) copied to two Real outputs (vr 2, 3) at fmi2DoStep, with the value-reference
 * and state checks any FMU makes. What a shaper step costs at least through the C ABI. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;

enum { INSTANTIATED, INITIALIZATION, STEP_COMPLETE };

typedef struct {
    int state;
    double time;
    double values[4];
} Feedthrough;

#define EXPORT __attribute__((visibility("default")))

EXPORT fmi2Component fmi2Instantiate(fmi2String name, int type, fmi2String guid,
                                     fmi2String resources, const void *functions,
                                     fmi2Boolean visible, fmi2Boolean logging) {
    (void)name; (void)type; (void)guid; (void)resources; (void)functions; (void)visible;
    (void)logging;
    return calloc(1, sizeof(Feedthrough));
}

EXPORT void fmi2FreeInstance(fmi2Component c) { free(c); }

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean tol_defined, fmi2Real tol,
                                      fmi2Real start, fmi2Boolean stop_defined, fmi2Real stop) {
    (void)tol_defined; (void)tol; (void)stop_defined; (void)stop;
    ((Feedthrough *)c)->time = start;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    ((Feedthrough *)c)->state = INITIALIZATION;
    return fmi2OK;
}

EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    ((Feedthrough *)c)->state = STEP_COMPLETE;
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                 const fmi2Integer value[]) {
    (void)c; (void)vr; (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                 const fmi2Boolean value[]) {
    (void)c; (void)vr; (void)value;
    return n == 0 ? fmi2OK : fmi2Error;
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                              const fmi2Real value[]) {
    Feedthrough *f = c;
    if (f == NULL || (n > 0 && (vr == NULL || value == NULL))) return fmi2Error;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] > 1) return fmi2Error;
        f->values[vr[i]] = value[i];
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                              fmi2Real value[]) {
    Feedthrough *f = c;
    if (f == NULL || (n > 0 && (vr == NULL || value == NULL))) return fmi2Error;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] > 3) return fmi2Error;
        value[i] = f->values[vr[i]];
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean no_prior) {
    Feedthrough *f = c;
    (void)no_prior;
    if (f == NULL || f->state != STEP_COMPLETE || !(h > 0.0)) return fmi2Error;
    if (fabs(t - f->time) > 1e-9 * fmax(1.0, fabs(t))) return fmi2Error;
    f->values[2] = f->values[0];
    f->values[3] = f->values[1];
    f->time = t + h;
    return fmi2OK;
}
