/* The builder rejects bad input with one clear line; runs report divergence, element
 * failures and recoverable element errors as the header promises. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "mechanics/mbd_models.h"
#include "occusim/mechanics.h"
#include "test_util.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <string.h>

static void builder_rejects_bad_bodies(void **state) {
  (void)state;
  occ_mbd_builder *b = occ_mbd_builder_create();
  occ_error err = {{0}};
  occ_mbd_joint_spec j = occ_mbd_joint_spec_default();
  occ_mbd_body_spec neg = {"thigh", -1.0, 0.1, {0, 0}};
  assert_int_equal(occ_mbd_builder_add_body(b, &neg, &j, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "body 'thigh': key 'mass'"));
  occ_mbd_body_spec nan_i = {"thigh", 1.0, NAN, {0, 0}};
  assert_int_equal(occ_mbd_builder_add_body(b, &nan_i, &j, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "inertia"));
  occ_mbd_body_spec ok = {"thigh", 1.0, 0.1, {0, 0}};
  j.parent = 3;
  assert_int_equal(occ_mbd_builder_add_body(b, &ok, &j, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "parent 3 does not exist"));
  j.parent = -1;
  j.characteristic[0] = 0;
  assert_int_equal(occ_mbd_builder_add_body(b, &ok, &j, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "characteristic 0 does not exist"));
  j.characteristic[0] = -1;
  int idx = -5;
  assert_int_equal(occ_mbd_builder_add_body(b, &ok, &j, &idx, &err), OCC_OK);
  assert_int_equal(idx, 0);
  assert_int_equal(occ_mbd_builder_add_body(b, &ok, &j, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "defined twice"));
  occ_mbd_body_spec noname = {"", 1.0, 0.1, {0, 0}};
  assert_int_equal(occ_mbd_builder_add_body(b, &noname, &j, NULL, &err), OCC_ERR_INVALID);
  j.type = OCC_MBD_JOINT_PRISMATIC;
  j.axis[0] = j.axis[1] = 0.0;
  occ_mbd_body_spec slider = {"slider", 1.0, 0.1, {0, 0}};
  assert_int_equal(occ_mbd_builder_add_body(b, &slider, &j, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "axis is zero"));
  assert_int_equal(occ_mbd_builder_body_index(b, "thigh"), 0);
  assert_int_equal(occ_mbd_builder_body_index(b, "slider"), -1);
  occ_mbd_builder_free(b);
  occ_mbd_builder_free(NULL);
  occ_mbd_model_free(NULL);
  occ_mbd_state_free(NULL);
}

static void builder_rejects_bad_characteristics_sensors_pulses(void **state) {
  (void)state;
  occ_mbd_builder *b = test_chain_builder(2, 0.5, 1.0, NULL);
  occ_error err = {{0}};
  double x[3] = {0.0, 0.2, 0.1}, y[3] = {0.0, 5.0, 7.0};
  occ_mbd_char_spec c = occ_mbd_char_spec_default();
  c.name = "knee";
  c.n = 3, c.x = x, c.y = y;
  assert_int_equal(occ_mbd_builder_add_characteristic(b, &c, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "x does not increase at point 3"));
  x[2] = 0.3;
  c.damping = -1.0;
  assert_int_equal(occ_mbd_builder_add_characteristic(b, &c, NULL, &err), OCC_ERR_INVALID);
  c.damping = 0.0;
  c.lower = 0.5, c.upper = -0.5;
  assert_int_equal(occ_mbd_builder_add_characteristic(b, &c, NULL, &err), OCC_ERR_INVALID);
  c.lower = -INFINITY, c.upper = INFINITY;
  c.friction = 1.0;
  assert_int_equal(occ_mbd_builder_add_characteristic(b, &c, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "friction_velocity"));
  c.friction = 0.0;
  double xn[2] = {-0.1, 0.1}, yn[2] = {3.0, 3.0};
  occ_mbd_char_spec h = occ_mbd_char_spec_default();
  h.name = "bad_hyst";
  h.n = 2, h.x = xn, h.y = yn, h.unload_slope = 100.0;
  assert_int_equal(occ_mbd_builder_add_characteristic(b, &h, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "hysteresis"));
  assert_int_equal(occ_mbd_builder_add_characteristic(b, &c, NULL, &err), OCC_OK);
  assert_int_equal(occ_mbd_builder_char_index(b, "knee"), 0);
  // sensors
  occ_mbd_sensor_spec s = occ_mbd_sensor_spec_default();
  s.name = "x";
  s.type = OCC_MBD_SENSOR_JOINT;
  s.body = 1;
  s.dof = 1;
  assert_int_equal(occ_mbd_builder_add_sensor(b, &s, NULL, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "has no dof 1"));
  s.dof = 0;
  s.body = 7;
  assert_int_equal(occ_mbd_builder_add_sensor(b, &s, NULL, &err), OCC_ERR_INVALID);
  // a pulse whose time goes backwards
  double t[3] = {0.0, 0.1, 0.05}, ax[3] = {0.0, -100.0, 0.0};
  occ_mbd_pulse_spec p = {3, t, ax, NULL};
  assert_int_equal(occ_mbd_builder_set_pulse(b, &p, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "time goes backwards at point 3"));
  occ_mbd_model *m = occ_mbd_builder_finalize(b, &err);
  assert_non_null(m);
  assert_int_equal(occ_mbd_body_index(m, "link2"), 1);
  assert_int_equal(occ_mbd_char_index(m, "knee"), 0);
  assert_int_equal(occ_mbd_sensor_index(m, "x"), -1);
  occ_mbd_model_free(m);
  occ_mbd_builder_free(b);
  // an empty model
  b = occ_mbd_builder_create();
  assert_null(occ_mbd_builder_finalize(b, &err));
  assert_non_null(strstr(err.message, "no bodies"));
  occ_mbd_builder_free(b);
}

/* a force element that pushes a body away ever harder (a runaway), fails on request, or
 * asks for smaller steps when the step is large */
typedef struct runaway {
  occ_mbd_force base;
  int mode;       /* 0 runaway, 1 fatal at t > 0.01, 2 recoverable while h > limit */
  double last_t;
  int commits;
} runaway;

static int runaway_eval(occ_mbd_force *e, const occ_mbd_model *m, const occ_mbd_state *s,
                        const double *aux, double *aux_dot, occ_mbd_loads *l, occ_error *err) {
  (void)m, (void)aux;
  runaway *r = (runaway *)e;
  double t = occ_mbd_time(s);
  aux_dot[0] = 1.0; /* its own clock */
  if (r->mode == 0) {
    double p[2] = {s->xpos[0], s->xpos[1]}, F[2] = {100.0 * exp(50.0 * t), 0.0};
    occ_mbd_loads_add_force(l, 0, p, F);
  }
  if (r->mode == 1 && t > 0.01) {
    occ_fail(err, OCC_ERR_INTERNAL, "webbing torn");
    return -1;
  }
  if (r->mode == 2 && t - s->time > 0.6e-4) return 1; /* stage beyond 0.6e-4 s: too large */
  return 0;
}

static int runaway_commit(occ_mbd_force *e, const occ_mbd_model *m, const occ_mbd_state *s,
                          double *aux, occ_error *err) {
  (void)m, (void)aux, (void)err;
  runaway *r = (runaway *)e;
  r->last_t = s->time;
  r->commits++;
  return 0;
}

static void divergence_is_reported_with_time(void **state) {
  (void)state;
  occ_mbd_builder *b = occ_mbd_builder_create();
  occ_mbd_body_spec body = {"ball", 1.0, 0.1, {0, 0}};
  occ_mbd_joint_spec j = occ_mbd_joint_spec_default();
  j.type = OCC_MBD_JOINT_FREE;
  occ_mbd_builder_add_body(b, &body, &j, NULL, NULL);
  occ_mbd_model *m = occ_mbd_builder_finalize(b, NULL);
  occ_mbd_builder_free(b);
  occ_mbd_options o = occ_mbd_options_default();
  o.dt = 1e-3;
  occ_mbd_state *s = occ_mbd_state_create(m, &o, NULL);
  runaway r = {{"runaway", 1, NULL, runaway_eval, runaway_commit}, 0, 0.0, 0};
  assert_int_equal(occ_mbd_state_add_force(s, &r.base, NULL), OCC_OK);
  occ_error err = {{0}};
  assert_int_equal(occ_mbd_integrate(m, s, 1.0, &err), OCC_ERR_DIVERGED);
  assert_true(s->diverged);
  assert_true(s->diverged_time > 0.0 && s->diverged_time < 1.0);
  assert_true(isfinite(s->q[0]) && isfinite(s->qd[0]));
  assert_non_null(strstr(err.message, "diverged after t ="));
  assert_close(r.last_t, s->diverged_time, 1e-12); /* the last committed state is kept */
  // the element's own clock was integrated with the state
  assert_close(occ_mbd_force_aux(s, 0)[0], s->diverged_time, 1e-9);
  assert_int_equal(occ_mbd_step(m, s, &err), OCC_ERR_DIVERGED);
  occ_mbd_state_free(s);
  occ_mbd_model_free(m);
}

static void element_failures(void **state) {
  (void)state;
  occ_mbd_model *m = test_chain(1, 0.5, 1.0, NULL);
  occ_mbd_options o = occ_mbd_options_default();
  occ_error err = {{0}};
  // fatal: stops with the element's message, for the fixed and the GSL integrators
  for (int integ = 0; integ < 2; ++integ) {
    o.integrator = integ ? OCC_MBD_GSL_RKF45 : OCC_MBD_RK4;
    o.rtol = 1e-8, o.atol = 1e-10;
    occ_mbd_state *s = occ_mbd_state_create(m, &o, NULL);
    runaway r = {{"belt", 1, NULL, runaway_eval, NULL}, 1, 0.0, 0};
    occ_mbd_state_add_force(s, &r.base, NULL);
    assert_int_equal(occ_mbd_integrate(m, s, 0.1, &err), OCC_ERR_INTERNAL);
    assert_non_null(strstr(err.message, "force element 'belt'"));
    assert_non_null(strstr(err.message, "webbing torn"));
    assert_true(s->time <= 0.01 + 1e-4);
    occ_mbd_state_free(s);
  }
  // recoverable: the fixed step 1e-4 is halved (stages at 0.5 h are fine, at h are not)
  o.integrator = OCC_MBD_RK4;
  o.dt = 1e-4;
  occ_mbd_state *s = occ_mbd_state_create(m, &o, NULL);
  runaway r = {{"airbag", 1, NULL, runaway_eval, runaway_commit}, 2, 0.0, 0};
  occ_mbd_state_add_force(s, &r.base, NULL);
  assert_int_equal(occ_mbd_integrate(m, s, 1e-3, &err), OCC_OK);
  assert_int_equal(s->nstep, 20);
  assert_int_equal(s->nretry, 10);
  assert_int_equal(r.commits, 21); /* the initial state and every accepted step */
  // with no halvings allowed it fails with a message
  occ_mbd_state_free(s);
  o.max_retries = 0;
  s = occ_mbd_state_create(m, &o, NULL);
  r.commits = 0;
  occ_mbd_state_add_force(s, &r.base, NULL);
  assert_int_equal(occ_mbd_integrate(m, s, 1e-3, &err), OCC_ERR_NOCONV);
  assert_non_null(strstr(err.message, "smaller step"));
  occ_mbd_state_free(s);
  // bad options
  o = occ_mbd_options_default();
  o.dt = -1.0;
  assert_null(occ_mbd_state_create(m, &o, &err));
  occ_mbd_model_free(m);
}


/* a force element that gives a load to a body that does not exist */
static int bad_body_eval(occ_mbd_force *e, const occ_mbd_model *m, const occ_mbd_state *s,
                         const double *aux, double *aux_dot, occ_mbd_loads *l, occ_error *err) {
  (void)e, (void)m, (void)s, (void)aux, (void)aux_dot, (void)err;
  double p[2] = {0.0, 0.0}, F[2] = {1.0, 0.0};
  occ_mbd_loads_add_force(l, 99, p, F);
  occ_mbd_loads_add_dof(l, -1, 1.0);
  return 0;
}

static void options_change_mid_run(void **state) {
  (void)state;
  double q0[2] = {1.0, -0.5};
  occ_mbd_model *m = test_chain(2, 0.5, 1.0, q0);
  occ_mbd_options o = occ_mbd_options_default();
  o.integrator = OCC_MBD_GSL_RK8PD;
  o.dt = 1e-3;
  o.rtol = 1e-12, o.atol = 1e-14;
  occ_mbd_state *ref = occ_mbd_state_create(m, &o, NULL);
  assert_int_equal(occ_mbd_integrate(m, ref, 0.5, NULL), OCC_OK);
  // RK4 first, then the reference integrator on the same state
  occ_mbd_options r = o;
  r.integrator = OCC_MBD_RK4;
  r.dt = 1e-4;
  occ_mbd_state *s = occ_mbd_state_create(m, &r, NULL);
  occ_mbd_force bad = {"bad", 0, NULL, bad_body_eval, NULL};
  assert_int_equal(occ_mbd_state_add_force(s, &bad, NULL), OCC_OK);
  assert_int_equal(occ_mbd_integrate(m, s, 0.25, NULL), OCC_OK);
  assert_true(occ_mbd_nbad_loads(s) > 0); /* counted, ignored */
  assert_int_equal(occ_mbd_state_set_options(s, &o, NULL), OCC_OK);
  assert_int_equal(occ_mbd_state_options(s).integrator, OCC_MBD_GSL_RK8PD);
  assert_int_equal(occ_mbd_integrate(m, s, 0.5, NULL), OCC_OK);
  for (int k = 0; k < 2; ++k) assert_true(fabs(s->q[k] - ref->q[k]) < 1e-8);
  occ_error err = {{0}};
  o.rtol = 0.0;
  assert_int_equal(occ_mbd_state_set_options(s, &o, &err), OCC_ERR_INVALID);
  occ_mbd_state_free(s);
  occ_mbd_state_free(ref);
  occ_mbd_model_free(m);
}

/* occ_mbd_kinematics_epoch changes exactly when the kinematics is recomputed: not for a
 * call with the same q and qd bits, always when q or qd changed (the contact element keys
 * its cached geometry and forces on it) */
static void kinematics_epoch(void **state) {
  (void)state;
  occ_mbd_model *m = test_chain(3, 0.4, 1.0, NULL);
  assert_non_null(m);
  occ_mbd_state *s = occ_mbd_state_create(m, NULL, NULL);
  assert_non_null(s);
  unsigned long e0 = occ_mbd_kinematics_epoch(s);
  occ_mbd_kinematics(m, s);
  assert_true(occ_mbd_kinematics_epoch(s) == e0);
  double x0 = s->xpos[4];
  s->q[1] += 0.2;
  occ_mbd_kinematics(m, s);
  unsigned long e1 = occ_mbd_kinematics_epoch(s);
  assert_true(e1 != e0);
  assert_true(s->xpos[4] != x0);
  occ_mbd_kinematics(m, s);
  assert_true(occ_mbd_kinematics_epoch(s) == e1);
  s->qd[2] = 1.5;
  occ_mbd_kinematics(m, s);
  assert_true(occ_mbd_kinematics_epoch(s) != e1);
  occ_mbd_state_free(s);
  occ_mbd_model_free(m);
}

int main(void) {
  gsl_set_error_handler_off();
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(builder_rejects_bad_bodies),
      cmocka_unit_test(kinematics_epoch),
      cmocka_unit_test(builder_rejects_bad_characteristics_sensors_pulses),
      cmocka_unit_test(divergence_is_reported_with_time),
      cmocka_unit_test(element_failures),
      cmocka_unit_test(options_change_mid_run),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
