/* The C reference of bench/bench_step.py: one implicit step of the parallel winding
 * filament model with exponential titin and the force-velocity CE (the benchmark's
 * baseline, wfm-exp (parallel) on the cat soleus set, with no hold mechanism and the
 * papers' series spring), the same equations as wfm_core/physics/wfm.py step_one and
 * the curves it calls, written out in plain C as a compiler would want them: no
 * branches for the mechanisms that are off, the state read and written in place.
 *
 * Not part of the product: bench_step.py compiles it at run time with the system's C
 * compiler, beside a header it generates from the model's parameter record (params.h:
 * `struct params` and `struct decays`, one double per field, in the record's order, so
 * that a record's bytes are the struct), and checks that its trajectory is ours before
 * it times it. */
#include <math.h>
#include <stddef.h>

#include "params.h"

#define EXP_ARGUMENT_CAP 30.0
#define MAX_ITERATIONS 120
#define STEP_XTOL 1e-9
#define TITIN_BINDING_ACTIVATION 0.1
#define UNBOUND_FRACTION 1e-12

static inline double clip(double x, double lo, double hi) { return fmin(fmax(x, lo), hi); }

static inline double capped_exp(double z, double *de) {
    double zc = fmin(z, EXP_ARGUMENT_CAP);
    double e = exp(zc);
    *de = e;
    return e * (1.0 + (z - zc));
}

static inline double smooth_ramp(double z, double h, double *dr) {
    if (z <= -h) { *dr = 0.0; return 0.0; }
    if (z >= h) { *dr = 1.0; return z; }
    *dr = (z + h) / (2.0 * h);
    return (z + h) * (z + h) / (4.0 * h);
}

static inline double active_force_length(double l, const struct params *q, double *slope) {
    double h = q->active_fl_half_width, value = 0.0, s = 0.0, r, dr;
    r = smooth_ramp(l - q->active_fl_zero_short, h, &dr);
    value += q->active_fl_zero_short_slope_change * r; s += q->active_fl_zero_short_slope_change * dr;
    r = smooth_ramp(l - q->active_fl_shallow_start, h, &dr);
    value += q->active_fl_shallow_start_slope_change * r; s += q->active_fl_shallow_start_slope_change * dr;
    r = smooth_ramp(l - q->active_fl_plateau_start, h, &dr);
    value += q->active_fl_plateau_start_slope_change * r; s += q->active_fl_plateau_start_slope_change * dr;
    r = smooth_ramp(l - q->active_fl_plateau_end, h, &dr);
    value += q->active_fl_plateau_end_slope_change * r; s += q->active_fl_plateau_end_slope_change * dr;
    r = smooth_ramp(l - q->active_fl_zero_long, h, &dr);
    value += q->active_fl_zero_long_slope_change * r; s += q->active_fl_zero_long_slope_change * dr;
    if (value > 0.0) { *slope = s; return value; }
    *slope = 0.0;
    return 0.0;
}

static inline double passive_elastic(double length, const struct params *q) {
    double strain = (length - q->series_slack_length) / q->optimal_fiber_length - 1.0, de;
    double e = capped_exp(q->passive_shape * fmax(strain, 0.0) / q->passive_strain_at_one_norm_force, &de);
    return q->max_isometric_force * ((e - 1.0) / q->passive_denominator);
}

static inline double first_order_step(double x_old, double target, double rising, double falling) {
    return target + (x_old - target) * (target > x_old ? rising : falling);
}

static inline double binding_target(double a) {
    double t = clip(a / TITIN_BINDING_ACTIVATION, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

/* saturating_force_velocity: Hill's hyperbola shortening, a saturating hyperbola lengthening */
static inline double force_velocity(double v, const struct params *q, double *dfv) {
    if (v > 0.0) {
        double rise = q->fv_eccentric_max - 1.0, v_half = rise / q->fv_eccentric_slope;
        *dfv = rise * v_half / ((v + v_half) * (v + v_half));
        return 1.0 + rise * v / (v + v_half);
    }
    double c = q->fv_curvature, vc = clip(v, -1.0, 0.0), denom = 1.0 - vc / c;
    *dfv = v > -1.0 ? (1.0 + 1.0 / c) / (denom * denom) : 0.0;
    return (1.0 + vc) / denom;
}

struct solve { double bound, rest, fl_old, dfl_old, ce_old, c_dt, a_f, inv_v_dt, length; };

/* Force balance on the CE at CE length x, and its slope (wfm._parallel_residual). */
static inline double residual(double x, const struct solve *s, const struct params *q, double *dg) {
    double rho = q->titin_radius_ratio, l_opt = q->optimal_fiber_length;
    double stretch = rho * (x - s->rest), de;
    double e = capped_exp(q->titin_exp_rate * fmax(stretch, 0.0), &de);
    double f = s->bound * (q->titin_exp_force_scale * (e - 1.0));
    double df = s->bound * (stretch > 0.0 ? q->titin_exp_force_scale * q->titin_exp_rate * de : 0.0);
    double rising = fmax(s->dfl_old, 0.0), fl = s->fl_old + rising * ((x - s->ce_old) / l_opt), dfl = rising;
    if (!(fl > 0.0)) { fl = 0.0; dfl = 0.0; }
    double dfv, fv = force_velocity((x - s->ce_old) * s->inv_v_dt, q, &dfv);
    double active = s->a_f * fl * fv, d_active = s->a_f * (dfl / l_opt * fv + fl * dfv * s->inv_v_dt);
    double series = q->series_stiffness * (s->length - x - q->series_slack_length);
    *dg = s->c_dt + d_active + rho * df + q->series_stiffness;
    return s->c_dt * (x - s->ce_old) + active + f - series;
}

/* The safeguarded Newton iteration of physics/solver.py; returns -1 without a bracket. */
static inline int solve(const struct solve *s, const struct params *q, double guess, double width, double xtol,
                        double *root) {
    double x = guess, lo = -INFINITY, hi = INFINITY;
    for (int i = 0; i < MAX_ITERATIONS; i++) {
        double dg, g = residual(x, s, q, &dg);
        if (g <= 0.0) lo = x;
        if (g >= 0.0) hi = x;
        double newton = x - g / dg;
        int safe = isfinite(newton) && lo < newton && newton < hi && dg > 0.0;
        if (fabs(newton - x) <= xtol) { *root = safe ? newton : x; return 0; }
        if (hi - lo <= xtol || g == 0.0) { *root = x; return 0; }
        if (safe) x = newton;
        else if (isfinite(lo) && isfinite(hi)) x = 0.5 * (lo + hi);
        else if (isfinite(lo)) { x = lo + width; width *= 4.0; }
        else { x = hi - width; width *= 4.0; }
    }
    *root = x;
    return isfinite(lo) && isfinite(hi) ? 0 : -1;
}

/* n muscles sharing one parameter record, state (10, n) row-major as the model's
 * (activation, CE length, titin rest, titin stretch, bound, passive relaxation, CE
 * velocity, memory, shift, slow pool), stepped in place. Returns the muscles whose
 * solve found no bracket (0 when all went well). */
int wfm_exp_parallel_step(double *state, const double *activation, const double *length_in, double dt, size_t n,
                          const struct params *q, const struct decays *d) {
    double *a_s = state, *ce_s = state + n, *rest_s = state + 2 * n, *stretch_s = state + 3 * n;
    double *bound_s = state + 4 * n, *relax_s = state + 5 * n, *vel_s = state + 6 * n;
    double l_opt = q->optimal_fiber_length, rho = q->titin_radius_ratio;
    double c_dt = q->ce_damping / dt, inv_v_dt = 1.0 / (dt * q->max_contraction_velocity * l_opt);
    double shortest = q->active_fl_zero_short * l_opt, g = q->passive_relaxation_fraction;
    int failed = 0;
    for (size_t i = 0; i < n; i++) {
        double length = clip(length_in[i], q->length_min, q->length_max);
        double a_old = a_s[i], ce_old = ce_s[i], rest_old = rest_s[i], bound_old = bound_s[i];
        double a = first_order_step(a_old, clip(activation[i], 0.0, 1.0), d->activation_time_constant,
                                    d->deactivation_time_constant);
        double dfl_old, fl_old = active_force_length(ce_old / l_opt, q, &dfl_old);
        double bound = first_order_step(bound_old, binding_target(a), d->titin_binding_time_constant,
                                        d->titin_release_time_constant);
        double uptake = bound > UNBOUND_FRACTION ? fmax(bound - bound_old, 0.0) / bound : 1.0;
        double elastic = passive_elastic(length, q);
        double relaxation = elastic + (relax_s[i] - elastic) * d->passive_relaxation_time_constant;
        if (relaxation * g > elastic) relaxation = elastic / g;
        struct solve s = {bound, rest_old + (ce_old - rest_old) * uptake, fl_old, dfl_old, ce_old, c_dt,
                          a * q->f_ce_max, inv_v_dt, length};
        double ce;
        if (solve(&s, q, ce_old + vel_s[i] * dt, 1e-3 * l_opt, STEP_XTOL * l_opt, &ce) != 0) failed++;
        ce = fmax(ce, shortest);
        a_s[i] = a; ce_s[i] = ce; rest_s[i] = s.rest; stretch_s[i] = rho * (ce - s.rest);
        bound_s[i] = bound; relax_s[i] = relaxation; vel_s[i] = (ce - ce_old) / dt;
    }
    return failed;
}
