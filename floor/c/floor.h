/* The C side of the floor benchmark: the plain-C crane and the FMU loop harness. */
#ifndef FLOOR_H
#define FLOOR_H

/* The plain-C crane: parameters, position references, RK4 step and state. */
typedef struct {
    double m_x, m_y, m, l, g;
    double k_p_x, k_d_x, k_p_y, k_d_y, f_max;
    double h_int;
    double x_ref, y_ref;
    double s[8];
} floor_crane;

/* d/dt of the state s of crane c into ds. */
void floor_crane_rhs(const floor_crane *c, const double s[8], double ds[8]);
/* Advance c->s over h with RK4 sub-steps of at most c->h_int. */
void floor_crane_step(floor_crane *c, double h);

/* An FMI 2.0 co-simulation FMU loaded with dlopen, instantiated and initialized. */
typedef struct floor_fmu floor_fmu;

/* Load `library`, instantiate with `guid` and `resources` (a file URI), set the
 * `n_int` Integer, `n_bool` Boolean and `n_real` Real parameters, initialize. NULL on failure, with a
 * message in `error` (at least 256 bytes). */
floor_fmu *floor_fmu_open(const char *library, const char *guid, const char *resources,
                          int n_int, const unsigned *int_vrs, const int *int_values,
                          int n_bool, const unsigned *bool_vrs, const int *bool_values,
                          int n_real, const unsigned *real_vrs, const double *real_values,
                          char *error);

/* `n` co-simulation steps of `h`: set the `n_in` (0 to 2) inputs `in_vrs` (to
 * `inputs[0..n_in]` for `period` steps, then to `inputs[2..2 + n_in]` for `period` steps,
 * and so on), fmi2DoStep, get the 2 outputs `out_vrs`. Returns the sum of the first output over the steps (so the
 * work cannot be optimized away), NaN when a call does not return fmi2OK. */
double floor_fmu_steps(floor_fmu *fmu, long n, double h, int n_in, const unsigned *in_vrs,
                       const double inputs[4], long period, const unsigned out_vrs[2]);

/* `n` calls of fmi2SetReal of one value (`set` != 0) or of fmi2GetReal of one value;
 * returns the sum of the values got (or 0), NaN when a call does not return fmi2OK. */
double floor_fmu_calls(floor_fmu *fmu, long n, int set, unsigned vr);

/* Free the instance and unload the library. */
void floor_fmu_close(floor_fmu *fmu);

#endif
