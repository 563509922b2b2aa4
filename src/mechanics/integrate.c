/* Time integration: semi-implicit (symplectic) Euler and classical RK4 with a fixed step,
 * and the GSL odeiv2 error-controlled steppers as the reference (docs/mechanics.md).
 *
 * References: E. Hairer, C. Lubich, G. Wanner, Geometric Numerical Integration, Springer
 * 2006, sec. I.1.2 (symplectic Euler); E. Hairer, S. P. Norsett, G. Wanner, Solving Ordinary
 * Differential Equations I, Springer 1993, sec. II.1 (RK4); GSL reference manual, "Ordinary
 * Differential Equations" (rk8pd, rkf45, evolve). */
#include "mbd_internal.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

/* after an accepted step: the kinematics of the accepted state, the histories of the
 * characteristics and the elements' commits */
occ_status occ_mbd_commit(const occ_mbd_model *m, occ_mbd_state *s, occ_error *err) {
  struct occ_mbd_state_internal *in = s->internal;
  in->eval_time = s->time;
  occ_mbd_kinematics(m, s);
  for (int k = 0; k < m->nv; ++k) {
    int c = m->dof_char[k];
    if (c >= 0 && m->char_unload[c] > 0.0)
      occ_mbd_hyst_update(s->hyst + k, s->q[k] - m->char_neutral[c]);
  }
  for (int e = 0; e < in->nforce; ++e) {
    occ_mbd_force *f = in->force[e];
    if (!f->commit) continue;
    occ_error local; /* only its message is read, when the element failed (as in occ_mbd_rhs) */
    local.message[0] = '\0';
    int rc = f->commit(f, m, s, in->aux + in->force_auxadr[e], &local);
    if (rc < 0)
      return occ_fail(err, OCC_ERR_INTERNAL, "force element '%s' at t = %.6g s: %s",
                      f->name ? f->name : "?", s->time, local.message[0] ? local.message : "failed");
  }
  return OCC_OK;
}

/* index of the first bad value of y (not finite, or beyond the bounds), or -1 */
static int bad_value(const occ_mbd_model *m, const occ_mbd_state *s, const double *y) {
  const struct occ_mbd_state_internal *in = s->internal;
  // a sum of y[k] * 0 is 0 when every y[k] is finite and NaN as soon as one is not (inf * 0
  // and NaN * 0 are NaN): one multiply-add a value and no branch in the common case (session
  // 5: the scan below was 0.5 k instructions a step); the scan then finds the first one
  double z = 0.0;
  for (int k = 0; k < in->ny; ++k) z += y[k] * 0.0;
  if (z != 0.0)
    for (int k = 0; k < in->ny; ++k)
      if (!isfinite(y[k])) return k;
  // the bounds the same way: any beyond, then which first
  const double vmax = in->opt.max_speed, xmax = in->opt.max_position;
  int beyond = 0;
  for (int k = 0; k < m->nv; ++k)
    beyond |= (fabs(y[m->nv + k]) > vmax) | (!in->dof_rot[k] & (fabs(y[k]) > xmax));
  if (beyond)
    for (int k = 0; k < m->nv; ++k) {
      if (fabs(y[m->nv + k]) > vmax) return m->nv + k;
      if (!in->dof_rot[k] && fabs(y[k]) > xmax) return k;
    }
  return -1;
}

static occ_status diverged(const occ_mbd_model *m, occ_mbd_state *s, int k, occ_error *err) {
  struct occ_mbd_state_internal *in = s->internal;
  // keep the last good state
  occ_mbd_unpack(m, s, in->y0);
  occ_mbd_kinematics(m, s);
  s->diverged = true;
  s->diverged_time = s->time;
  int dof = k < 2 * m->nv ? k % m->nv : -1;
  if (dof >= 0)
    return occ_fail(err, OCC_ERR_DIVERGED,
                    "multibody: diverged after t = %.6g s: %s of dof %d (body '%s') not finite or "
                    "beyond bounds",
                    s->time, k < m->nv ? "position" : "velocity", dof,
                    m->body_name[m->dof_body[dof]]);
  return occ_fail(err, OCC_ERR_DIVERGED,
                  "multibody: diverged after t = %.6g s: state %d (element aux or work) not finite",
                  s->time, k);
}

/* one attempt of a fixed step h from y0 into y; returns the worst element code */
static int try_fixed(const occ_mbd_model *m, occ_mbd_state *s, double h, occ_error *err) {
  struct occ_mbd_state_internal *in = s->internal;
  int nv = m->nv, ny = in->ny, rc, worst = 0;
  double t = s->time;
  const double *y0 = in->y0;
  double *y = in->y;
  // the first stage: reuse occ_mbd_forward's evaluation at this very state if there is one
  bool reuse = in->k1_valid && in->k1_time == t &&
               memcmp(in->yk1, y0, (size_t)ny * sizeof *y0) == 0;
  in->k1_valid = false;
  if (in->opt.integrator == OCC_MBD_SYMPLECTIC_EULER) {
    // velocities first with the accelerations at the start, then positions with the new
    // velocities (Hairer, Lubich & Wanner 2006, eq. I.1.9); linearly implicit in velocity for
    // the stiff dampers and stops (docs/mechanics.md, "Implicit springs and dampers")
    const double *d = in->k1;
    bool lin = in->opt.implicit;
    // an implicit evaluation is that of this step when it was solved for h up to rounding:
    // the step of an output interval of dt is dt only to the last bits (t_end - time), and a
    // relative 1e-9 in the added inertias h c + h^2 k is far below the scheme's own error
    bool same_h = lin ? fabs(in->k1_h - h) <= 1e-9 * h : in->k1_h == 0.0;
    if (reuse && same_h) {
      rc = in->k1_rc; /* the evaluation of this very step (explicit or implicit) */
    } else if (reuse && lin && in->k1_h == 0.0) {
      rc = in->k1_rc; /* an explicit one at this state: add the step's implicit part */
      if (rc == 0) {
        occ_mbd_implicit_rates(m, s, h, in->k1, in->ydot);
        d = in->ydot;
      }
    } else if (lin) {
      rc = occ_mbd_rhs_implicit(m, s, t, y0, h, in->ydot, err);
      d = in->ydot;
    } else {
      rc = occ_mbd_rhs(m, s, t, y0, in->k1, err);
    }
    if (rc != 0) return rc;
    for (int k = 0; k < nv; ++k) y[nv + k] = y0[nv + k] + h * d[nv + k];
    for (int k = 0; k < nv; ++k) y[k] = y0[k] + h * y[nv + k];
    for (int k = 2 * nv; k < ny; ++k) y[k] = y0[k] + h * d[k];
    return 0;
  }
  reuse = reuse && in->k1_h == 0.0;
  // classical fourth-order Runge-Kutta
  double *k1 = in->k1, *k2 = in->k2, *k3 = in->k3, *k4 = in->k4, *yt = in->ytmp;
  rc = reuse ? in->k1_rc : occ_mbd_rhs(m, s, t, y0, k1, err);
  if (rc < 0) return rc;
  worst = rc > worst ? rc : worst;
  for (int k = 0; k < ny; ++k) yt[k] = y0[k] + 0.5 * h * k1[k];
  if ((rc = occ_mbd_rhs(m, s, t + 0.5 * h, yt, k2, err)) < 0) return rc;
  worst = rc > worst ? rc : worst;
  for (int k = 0; k < ny; ++k) yt[k] = y0[k] + 0.5 * h * k2[k];
  if ((rc = occ_mbd_rhs(m, s, t + 0.5 * h, yt, k3, err)) < 0) return rc;
  worst = rc > worst ? rc : worst;
  for (int k = 0; k < ny; ++k) yt[k] = y0[k] + h * k3[k];
  if ((rc = occ_mbd_rhs(m, s, t + h, yt, k4, err)) < 0) return rc;
  worst = rc > worst ? rc : worst;
  for (int k = 0; k < ny; ++k) y[k] = y0[k] + h / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k]);
  return worst;
}

static occ_status step_fixed(const occ_mbd_model *m, occ_mbd_state *s, double h, int depth,
                             occ_error *err) {
  struct occ_mbd_state_internal *in = s->internal;
  occ_mbd_pack(m, s, in->y0);
  int rc = try_fixed(m, s, h, err);
  if (rc < 0) {
    occ_mbd_unpack(m, s, in->y0);
    return OCC_ERR_INTERNAL;
  }
  if (rc > 0) {
    // an element asked for a smaller step: two halves, each committed
    occ_mbd_unpack(m, s, in->y0);
    if (depth >= in->opt.max_retries)
      return occ_fail(err, OCC_ERR_NOCONV,
                      "multibody: a force element still asks for a smaller step at t = %.6g s "
                      "after %d halvings", s->time, depth);
    s->nretry++;
    occ_status st = step_fixed(m, s, 0.5 * h, depth + 1, err);
    if (st != OCC_OK) return st;
    return step_fixed(m, s, 0.5 * h, depth + 1, err);
  }
  int k = bad_value(m, s, in->y);
  if (k >= 0) return diverged(m, s, k, err);
  occ_mbd_unpack(m, s, in->y);
  s->time += h;
  s->nstep++;
  return occ_mbd_commit(m, s, err);
}

/* the right-hand side as GSL wants it */
int occ_mbd_gsl_func(double t, const double y[], double dydt[], void *params) {
  occ_mbd_state *s = params;
  struct occ_mbd_state_internal *in = s->internal;
  int rc = occ_mbd_rhs(in->m, s, t, y, dydt, in->rhs_err);
  if (rc == 0) return GSL_SUCCESS;
  return rc > 0 ? GSL_FAILURE : GSL_EBADFUNC;
}

/* hard cap on inner steps of one call, so a stiff model cannot hang a run */
enum { OCC_MBD_GSL_MAX_INNER = 10000000 };

static occ_status step_gsl(const occ_mbd_model *m, occ_mbd_state *s, double h, occ_error *err) {
  struct occ_mbd_state_internal *in = s->internal;
  occ_mbd_gsl *g = &in->gsl;
  double t1 = s->time + h;
  occ_error local = {{0}};
  in->rhs_err = &local;
  for (long inner = 0; s->time < t1; ++inner) {
    if (inner >= OCC_MBD_GSL_MAX_INNER)
      return occ_fail(err, OCC_ERR_NOCONV, "multibody: more than %d inner steps before t = %.6g s",
                      OCC_MBD_GSL_MAX_INNER, t1);
    occ_mbd_pack(m, s, in->y0);
    memcpy(in->y, in->y0, (size_t)in->ny * sizeof *in->y);
    double t = s->time;
    int status = gsl_odeiv2_evolve_apply(g->evolve, g->control, g->step, &g->sys, &t, t1, &g->h,
                                         in->y);
    if (status == GSL_EBADFUNC) {
      gsl_odeiv2_evolve_reset(g->evolve);
      gsl_odeiv2_step_reset(g->step);
      occ_mbd_unpack(m, s, in->y0);
      return occ_fail(err, OCC_ERR_INTERNAL, "%s", local.message);
    }
    if (status != GSL_SUCCESS) {
      occ_mbd_unpack(m, s, in->y0);
      return occ_fail(err, OCC_ERR_NOCONV, "multibody: GSL step failed at t = %.6g s: %s",
                      s->time, gsl_strerror(status));
    }
    int k = bad_value(m, s, in->y);
    if (k >= 0) return diverged(m, s, k, err);
    occ_mbd_unpack(m, s, in->y);
    s->time = t;
    s->nstep++;
    occ_status st = occ_mbd_commit(m, s, err);
    if (st != OCC_OK) return st;
  }
  return OCC_OK;
}

static occ_status step_h(const occ_mbd_model *m, occ_mbd_state *s, double h, occ_error *err) {
  struct occ_mbd_state_internal *in = s->internal;
  if (s->diverged)
    return occ_fail(err, OCC_ERR_DIVERGED, "multibody: the run diverged after t = %.6g s",
                    s->diverged_time);
  // the elements see the initial state once before the first step
  if (!in->started) {
    occ_status st = occ_mbd_commit(m, s, err);
    if (st != OCC_OK) return st;
    in->started = true;
  }
  if (in->opt.integrator == OCC_MBD_GSL_RK8PD || in->opt.integrator == OCC_MBD_GSL_RKF45)
    return step_gsl(m, s, h, err);
  return step_fixed(m, s, h, 0, err);
}

occ_status occ_mbd_step(const occ_mbd_model *m, occ_mbd_state *s, occ_error *err) {
  return step_h(m, s, s->internal->opt.dt, err);
}

occ_status occ_mbd_integrate(const occ_mbd_model *m, occ_mbd_state *s, double t_end,
                             occ_error *err) {
  double dt = s->internal->opt.dt;
  double eps = 1e-9 * dt;
  while (t_end - s->time > eps) {
    double h = t_end - s->time;
    // a step of dt, or the remainder (and absorb a sliver left by rounding)
    if (h > dt * (1.0 + 1e-9)) h = dt;
    occ_status st = step_h(m, s, h, err);
    if (st != OCC_OK) return st;
  }
  return OCC_OK;
}
