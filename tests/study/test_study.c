/* The study engine: parsing, Sobol points, the optimizers on test functions with known
 * optima, constraint handling, failed designs, resume after an interruption, thread-count
 * independence, and the narrowing of the ranges. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "occusim/study.h"
#include "test_util.h"

#include <gsl/gsl_qrng.h>
#include <unistd.h>

/* a fresh database path under $TEST_TMP */
static const char *fresh_db(const char *name) {
  static char path[4096];
  snprintf(path, sizeof path, "%s", test_tmp_path(name));
  char side[4200];
  unlink(path);
  snprintf(side, sizeof side, "%s-wal", path);
  unlink(side);
  snprintf(side, sizeof side, "%s-shm", path);
  unlink(side);
  return path;
}

static void add_vars(occ_study_problem *p, size_t n, double lo, double hi) {
  for (size_t i = 0; i < n; ++i) {
    char name[16];
    snprintf(name, sizeof name, "x%zu", i);
    assert_int_equal(occ_study_add_var(p, name, lo, hi, NULL), OCC_OK);
  }
}

static occ_study_options options(occ_study_method m, size_t budget, const char *db) {
  occ_study_options o;
  memset(&o, 0, sizeof o);
  o.method = m;
  o.budget = budget;
  o.seed = 7;
  o.threads = 1;
  o.db_path = db;
  return o;
}

static occ_study_outcome run(const occ_study_problem *p, const char *test, const occ_study_options *o) {
  occ_study_test_problem t = {.sleep_s = 0.0};
  snprintf(t.name, sizeof t.name, "%s", test);
  occ_error err = {{0}};
  assert_int_equal(occ_study_test_check(&t, p, &err), OCC_OK);
  occ_study_outcome out;
  occ_status s = occ_study_run(p, occ_study_test_eval, &t, o, &out, &err);
  if (s != OCC_OK) print_error("%s\n", err.message);
  assert_int_equal(s, OCC_OK);
  assert_true(out.best >= 0);
  return out;
}

/* ---- parsing ---- */
static void test_parse(void **state) {
  (void)state;
  occ_study_problem p;
  memset(&p, 0, sizeof p);
  occ_error err = {{0}};
  assert_int_equal(occ_study_parse_var(&p, "restraint.load_limit_N=2000:6000", &err), OCC_OK);
  assert_string_equal(p.vars[0].name, "restraint.load_limit_N");
  assert_close(p.vars[0].lo, 2000.0, 0.0);
  assert_close(p.vars[0].hi, 6000.0, 0.0);
  assert_int_not_equal(occ_study_parse_var(&p, "a=3:1", &err), OCC_OK);
  assert_non_null(strstr(err.message, "'a'"));
  assert_int_not_equal(occ_study_parse_var(&p, "a=1:1", &err), OCC_OK);
  assert_int_not_equal(occ_study_parse_var(&p, "a=nan:1", &err), OCC_OK);
  assert_non_null(strstr(err.message, "a=nan:1"));
  assert_int_not_equal(occ_study_parse_var(&p, "a=0", &err), OCC_OK);
  assert_int_not_equal(occ_study_parse_var(&p, "restraint.load_limit_N=0:1", &err), OCC_OK);
  assert_int_equal(occ_study_parse_objective(&p, "WBIM", &err), OCC_OK);
  assert_int_equal(occ_study_parse_objective(&p, "max:margin", &err), OCC_OK);
  assert_false(p.objectives[1].minimize);
  assert_int_equal(occ_study_parse_constraint(&p, "HIC15 <= 700", &err), OCC_OK);
  assert_int_equal(occ_study_parse_constraint(&p, "margin>=-1.5", &err), OCC_OK);
  assert_string_equal(p.constraints[0].name, "HIC15");
  assert_int_equal(p.constraints[1].kind, OCC_CONSTRAINT_GE);
  assert_close(p.constraints[1].bound, -1.5, 0.0);
  assert_int_not_equal(occ_study_parse_constraint(&p, "HIC15=700", &err), OCC_OK);
  assert_non_null(strstr(err.message, "'HIC15=700'"));
  assert_int_not_equal(occ_study_parse_constraint(&p, "HIC15<=lots", &err), OCC_OK);
  assert_non_null(strstr(err.message, "'HIC15<=lots'"));
  assert_int_not_equal(occ_study_parse_constraint(&p, "<=3", &err), OCC_OK);
  assert_int_equal(occ_study_check(&p, &err), OCC_OK);
  occ_study_problem q;
  memset(&q, 0, sizeof q);
  assert_int_not_equal(occ_study_check(&q, &err), OCC_OK); /* no variable */
  assert_int_equal(occ_study_parse_var(&q, "status=0:1", &err), OCC_OK);
  assert_int_equal(occ_study_parse_objective(&q, "f", &err), OCC_OK);
  assert_int_not_equal(occ_study_check(&q, &err), OCC_OK); /* a database column's name */
}

/* ---- Sobol points: the known start of the sequence, GSL's own points, the ranges ---- */
static void test_sobol(void **state) {
  (void)state;
  occ_study_problem p;
  memset(&p, 0, sizeof p);
  add_vars(&p, 2, 0.0, 1.0);
  double x[2 * 5];
  assert_int_equal(occ_study_sobol(&p, 0, 5, x, NULL), OCC_OK);
  /* the first Sobol points in two dimensions (Gray-code order of Antonov and Saleev):
   * (1/2, 1/2), (3/4, 1/4), (1/4, 3/4), (3/8, 3/8), (7/8, 7/8) */
  const double known[] = {0.5, 0.5, 0.75, 0.25, 0.25, 0.75, 0.375, 0.375, 0.875, 0.875};
  for (size_t i = 0; i < 10; ++i) assert_close(x[i], known[i], 1e-15);

  occ_study_problem q;
  memset(&q, 0, sizeof q);
  for (size_t i = 0; i < 5; ++i) {
    char name[8];
    snprintf(name, sizeof name, "v%zu", i);
    assert_int_equal(occ_study_add_var(&q, name, -1.0 - (double)i, 2.0 + 3.0 * (double)i, NULL), OCC_OK);
  }
  enum { N = 100 };
  double *y = malloc(N * 5 * sizeof *y);
  assert_int_equal(occ_study_sobol(&q, 3, N, y, NULL), OCC_OK);
  gsl_qrng *g = gsl_qrng_alloc(gsl_qrng_sobol, 5);
  double u[5];
  for (size_t k = 0; k < 3 + N; ++k) {
    gsl_qrng_get(g, u);
    if (k < 3) continue;
    for (size_t i = 0; i < 5; ++i) {
      double v = y[(k - 3) * 5 + i];
      assert_true(v >= q.vars[i].lo && v <= q.vars[i].hi);
      assert_close(v, q.vars[i].lo + u[i] * (q.vars[i].hi - q.vars[i].lo), 1e-15);
    }
  }
  gsl_qrng_free(g);
  free(y);

  occ_study_problem big;
  memset(&big, 0, sizeof big);
  add_vars(&big, 41, 0.0, 1.0);
  occ_error err = {{0}};
  double z[41];
  assert_int_equal(occ_study_sobol(&big, 0, 1, z, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "40"));
}

static double sphere_centre(size_t i) { return 0.3 + 0.1 * (double)i; }

/* ---- a shifted sphere: direct search to 1e-4, the GA to 0.05, in each coordinate ---- */
static void test_sphere(void **state) {
  (void)state;
  occ_study_problem p;
  memset(&p, 0, sizeof p);
  add_vars(&p, 4, -2.0, 2.0);
  assert_int_equal(occ_study_parse_objective(&p, "f", NULL), OCC_OK);
  for (int alg = OCC_DIRECT_NELDERMEAD; alg <= OCC_DIRECT_SBPLX; ++alg) {
    occ_study_options o = options(OCC_METHOD_DIRECT, 2000, fresh_db("sphere_direct.db"));
    o.direct = (occ_direct_algorithm)alg;
    occ_study_outcome out = run(&p, "sphere", &o);
    const occ_study_record *b = &out.records[out.best];
    for (size_t i = 0; i < 4; ++i) assert_true(fabs(b->x[i] - sphere_centre(i)) < 1e-4);
    assert_true(b->result.objectives[0] < 1e-8);
    occ_study_outcome_free(&out);
  }
  occ_study_options o = options(OCC_METHOD_GA, 0, fresh_db("sphere_ga.db"));
  o.population = 20;
  o.generations = 100;
  occ_study_outcome out = run(&p, "sphere", &o);
  const occ_study_record *b = &out.records[out.best];
  for (size_t i = 0; i < 4; ++i) assert_true(fabs(b->x[i] - sphere_centre(i)) < 0.05);
  assert_true(out.n_proposed == 20 * 100);
  occ_study_outcome_free(&out);
}

/* ---- Rosenbrock in three dimensions: the minimum at (1, 1, 1) to 1e-4 ---- */
static void test_rosenbrock(void **state) {
  (void)state;
  occ_study_problem p;
  memset(&p, 0, sizeof p);
  add_vars(&p, 3, -2.0, 2.0);
  assert_int_equal(occ_study_parse_objective(&p, "f", NULL), OCC_OK);
  const occ_direct_algorithm algs[] = {OCC_DIRECT_NELDERMEAD, OCC_DIRECT_BOBYQA};
  for (size_t a = 0; a < 2; ++a) {
    occ_study_options o = options(OCC_METHOD_DIRECT, 3000, fresh_db("rosenbrock.db"));
    o.direct = algs[a];
    occ_study_outcome out = run(&p, "rosenbrock", &o);
    const occ_study_record *b = &out.records[out.best];
    for (size_t i = 0; i < 3; ++i) assert_true(fabs(b->x[i] - 1.0) < 1e-4);
    occ_study_outcome_free(&out);
  }
  /* the combined method: DOE, GA, then direct search from the GA's best */
  occ_study_options o = options(OCC_METHOD_COMBINED, 1500, fresh_db("rosenbrock_combined.db"));
  o.population = 20;
  occ_study_outcome out = run(&p, "rosenbrock", &o);
  const occ_study_record *b = &out.records[out.best];
  for (size_t i = 0; i < 3; ++i) assert_true(fabs(b->x[i] - 1.0) < 1e-3);
  assert_int_equal(b->method, OCC_METHOD_DIRECT);
  occ_study_outcome_free(&out);
}

/* ---- ZDT1: every point of the returned front within 0.02 of f2 = 1 - sqrt(f1) ---- */
static void test_zdt1(void **state) {
  (void)state;
  occ_study_problem p;
  memset(&p, 0, sizeof p);
  add_vars(&p, 8, 0.0, 1.0);
  assert_int_equal(occ_study_parse_objective(&p, "f1", NULL), OCC_OK);
  assert_int_equal(occ_study_parse_objective(&p, "f2", NULL), OCC_OK);
  occ_study_options o = options(OCC_METHOD_GA, 0, fresh_db("zdt1.db"));
  o.population = 40;
  o.generations = 120;
  occ_study_outcome out = run(&p, "zdt1", &o);
  assert_true(out.n_pareto >= 20);
  double lo = 1.0, hi = 0.0;
  for (size_t k = 0; k < out.n_pareto; ++k) {
    const occ_study_record *r = &out.records[out.pareto[k]];
    double f1 = r->result.objectives[0], f2 = r->result.objectives[1];
    assert_true(fabs(f2 - (1.0 - sqrt(f1))) < 0.02);
    lo = fmin(lo, f1);
    hi = fmax(hi, f1);
    if (k > 0) /* ordered by f1, and non-dominated: f2 falls */
      assert_true(f2 <= out.records[out.pareto[k - 1]].result.objectives[1]);
  }
  assert_true(lo < 0.05 && hi > 0.9); /* the front is covered end to end */
  occ_study_outcome_free(&out);
}

/* ---- a constrained problem: min (x0-2)^2 + (x1-1)^2 with x0 + x1 <= 2 at (1.5, 0.5) ---- */
static void test_constrained(void **state) {
  (void)state;
  occ_study_problem p;
  memset(&p, 0, sizeof p);
  add_vars(&p, 2, -3.0, 3.0);
  assert_int_equal(occ_study_parse_objective(&p, "f", NULL), OCC_OK);
  assert_int_equal(occ_study_parse_constraint(&p, "g<=2", NULL), OCC_OK);
  const occ_direct_algorithm algs[] = {OCC_DIRECT_COBYLA, OCC_DIRECT_NELDERMEAD};
  for (size_t a = 0; a < 2; ++a) {
    occ_study_options o = options(OCC_METHOD_DIRECT, 1000, fresh_db("constrained.db"));
    o.direct = algs[a];
    occ_study_outcome out = run(&p, "constrained", &o);
    const occ_study_record *b = &out.records[out.best];
    assert_true(out.best_feasible);
    assert_true(fabs(b->x[0] - 1.5) < 1e-3 && fabs(b->x[1] - 0.5) < 1e-3);
    assert_true(fabs(b->result.objectives[0] - 0.5) < 1e-3);
    occ_study_outcome_free(&out);
  }
  occ_study_options o = options(OCC_METHOD_GA, 0, fresh_db("constrained_ga.db"));
  o.population = 20;
  o.generations = 60;
  occ_study_outcome out = run(&p, "constrained", &o);
  const occ_study_record *b = &out.records[out.best];
  assert_true(out.best_feasible);
  assert_true(b->result.constraints[0] <= 2.0);
  assert_true(fabs(b->result.objectives[0] - 0.5) < 0.03);
  /* the unconstrained optimum (2, 1) has f = 0 but g = 3: never the best */
  occ_study_outcome_free(&out);
}

/* ---- failed and fatal evaluations ---- */
typedef struct flaky {
  occ_study_test_problem test;
  long fatal_after; /* return a fatal code from this call on (-1: never); one thread only */
  long calls;
} flaky;

static int flaky_eval(const occ_study_problem *p, const double *x, occ_eval_result *out, void *user) {
  flaky *f = user;
  if (f->fatal_after >= 0 && f->calls++ >= f->fatal_after) {
    snprintf(out->message, sizeof out->message, "the solver crashed");
    return -1;
  }
  if (x[0] < -1.0) { /* a region where the "simulation" diverges */
    out->status = OCC_EVAL_DIVERGED;
    snprintf(out->message, sizeof out->message, "diverged at t = 0.1 s");
    return 1;
  }
  if (x[1] > 0) { /* a "simulation" with a belt: its solver's counts, for the database */
    out->has_belt_solver = true;
    out->belt_active_limit = (long)(10 * x[1]);
    out->belt_unconverged = 1;
    out->belt_coupled_ok = 1000 + (long)(100 * x[2]);
    out->belt_coupled_failed = 2;
  }
  return occ_study_test_eval(p, x, out, &f->test);
}

static void sphere_problem(occ_study_problem *p) {
  memset(p, 0, sizeof *p);
  add_vars(p, 3, -2.0, 2.0);
  assert_int_equal(occ_study_parse_objective(p, "f", NULL), OCC_OK);
}

static void test_failed_designs(void **state) {
  (void)state;
  occ_study_problem p;
  sphere_problem(&p);
  flaky f = {.test = {.name = "sphere"}, .fatal_after = -1};
  occ_study_options o = options(OCC_METHOD_COMBINED, 200, fresh_db("flaky.db"));
  occ_study_outcome out;
  occ_error err = {{0}};
  assert_int_equal(occ_study_run(&p, flaky_eval, &f, &o, &out, &err), OCC_OK);
  size_t diverged = 0;
  for (size_t i = 0; i < out.n_records; ++i)
    if (out.records[i].result.status == OCC_EVAL_DIVERGED) {
      diverged++;
      assert_true(out.records[i].x[0] < -1.0);
      assert_true(isinf(out.records[i].violation));
    }
  assert_true(diverged > 0);
  assert_true(fabs(out.records[out.best].x[0] - 0.3) < 1e-3);
  occ_study_outcome_free(&out);

  /* a fatal code stops the study with the callback's message */
  f.fatal_after = 5;
  f.calls = 0;
  o.db_path = fresh_db("fatal.db");
  assert_int_not_equal(occ_study_run(&p, flaky_eval, &f, &o, &out, &err), OCC_OK);
  assert_non_null(strstr(err.message, "the solver crashed"));
}

/* two outcomes hold the same evaluations, apart from wall times */
static void assert_same_records(const occ_study_problem *p, const occ_study_outcome *a,
                                const occ_study_outcome *b) {
  assert_int_equal(a->n_records, b->n_records);
  assert_int_equal(a->n_proposed, b->n_proposed);
  assert_int_equal(a->best, b->best);
  for (size_t i = 0; i < a->n_records; ++i) {
    const occ_study_record *r = &a->records[i], *s = &b->records[i];
    assert_int_equal(r->id, s->id);
    assert_memory_equal(r->x, s->x, p->n_vars * sizeof r->x[0]);
    assert_int_equal(r->result.status, s->result.status);
    for (size_t k = 0; k < p->n_objectives; ++k)
      if (r->result.status == OCC_EVAL_OK)
        assert_true(r->result.objectives[k] == s->result.objectives[k]);
    assert_int_equal(r->method, s->method);
    assert_int_equal(r->generation, s->generation);
    assert_int_equal(r->round, s->round);
    /* the belt solver's counts (the database's belt_* columns, NULL without) */
    assert_int_equal(r->result.has_belt_solver, s->result.has_belt_solver);
    if (r->result.has_belt_solver) {
      assert_int_equal(r->result.belt_active_limit, s->result.belt_active_limit);
      assert_int_equal(r->result.belt_unconverged, s->result.belt_unconverged);
      assert_int_equal(r->result.belt_coupled_ok, s->result.belt_coupled_ok);
      assert_int_equal(r->result.belt_coupled_failed, s->result.belt_coupled_failed);
    }
  }
}

/* ---- resume: an interrupted study continues without losing or repeating evaluations ---- */
static void test_resume(void **state) {
  (void)state;
  occ_study_problem p;
  sphere_problem(&p);
  occ_error err = {{0}};
  flaky f = {.test = {.name = "sphere"}, .fatal_after = -1};
  occ_study_options o = options(OCC_METHOD_COMBINED, 240, fresh_db("straight.db"));
  o.narrow_rounds = 1;
  occ_study_outcome straight;
  assert_int_equal(occ_study_run(&p, flaky_eval, &f, &o, &straight, &err), OCC_OK);

  /* the same study stopped after 97 evaluations (in the GA), then resumed */
  o.db_path = fresh_db("interrupted.db");
  f.fatal_after = 97;
  f.calls = 0;
  occ_study_outcome out;
  assert_int_not_equal(occ_study_run(&p, flaky_eval, &f, &o, &out, &err), OCC_OK);
  f.fatal_after = -1;
  f.calls = 0;
  /* without --resume the database is refused */
  assert_int_equal(occ_study_run(&p, flaky_eval, &f, &o, &out, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "--resume"));
  o.resume = true;
  flaky counting = {.test = {.name = "sphere"}, .fatal_after = 100000};
  occ_study_outcome resumed;
  assert_int_equal(occ_study_run(&p, flaky_eval, &counting, &o, &resumed, &err), OCC_OK);
  assert_same_records(&p, &straight, &resumed);
  assert_int_equal(resumed.n_evaluated, straight.n_records - 97); /* none run twice */
  assert_int_equal(counting.calls, (long)(straight.n_records - 97));

  /* a resumed study must be the same study */
  occ_study_options other = o;
  other.seed = 8;
  assert_int_equal(occ_study_run(&p, flaky_eval, &f, &other, &out, &err), OCC_ERR_INVALID);
  assert_non_null(strstr(err.message, "seed"));
  occ_study_outcome_free(&straight);
  occ_study_outcome_free(&resumed);
}

/* ---- 1 and 4 threads propose, evaluate and store the same designs ---- */
static void test_threads(void **state) {
  (void)state;
  occ_study_problem p;
  memset(&p, 0, sizeof p);
  add_vars(&p, 4, 0.0, 1.0);
  assert_int_equal(occ_study_parse_objective(&p, "f1", NULL), OCC_OK);
  assert_int_equal(occ_study_parse_objective(&p, "f2", NULL), OCC_OK);
  occ_study_options o = options(OCC_METHOD_GA, 0, fresh_db("threads1.db"));
  o.population = 16;
  o.generations = 20;
  occ_study_outcome one = run(&p, "zdt1", &o);
  o.threads = 4;
  o.db_path = fresh_db("threads4.db");
  occ_study_outcome four = run(&p, "zdt1", &o);
  assert_same_records(&p, &one, &four);
  assert_int_equal(one.n_pareto, four.n_pareto);
  /* the front against a brute-force check: a record is on it exactly when no record
   * dominates it (Pareto dominance written out here, independently of the engine) */
  size_t on_front = 0;
  for (size_t i = 0; i < one.n_records; ++i) {
    const occ_study_record *r = &one.records[i];
    bool dominated = false;
    for (size_t j = 0; j < one.n_records && !dominated; ++j) {
      const double *a = one.records[j].result.objectives, *b = r->result.objectives;
      dominated = a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1]);
    }
    bool listed = false;
    for (size_t k = 0; k < one.n_pareto; ++k) listed = listed || one.pareto[k] == i;
    assert_int_equal(listed, !dominated);
    on_front += !dominated;
  }
  assert_int_equal(on_front, one.n_pareto);
  occ_study_outcome_free(&one);
  occ_study_outcome_free(&four);
}

/* ---- narrowing: round r's designs lie in ranges factor^r as wide, around the best ---- */
static void test_narrowing(void **state) {
  (void)state;
  occ_study_problem p;
  sphere_problem(&p);
  occ_study_options o = options(OCC_METHOD_SOBOL, 4 * 64, fresh_db("narrow.db"));
  o.narrow_rounds = 3;
  o.narrow_factor = 0.25;
  occ_study_outcome out = run(&p, "sphere", &o);
  double best_plain = INFINITY;
  for (int r = 0; r <= 3; ++r) {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    size_t n = 0;
    for (size_t i = 0; i < out.n_records; ++i) {
      const occ_study_record *rec = &out.records[i];
      if (rec->round != r) continue;
      n++;
      if (r == 0) best_plain = fmin(best_plain, rec->result.objectives[0]);
      for (size_t k = 0; k < 3; ++k) {
        lo[k] = fmin(lo[k], rec->x[k]);
        hi[k] = fmax(hi[k], rec->x[k]);
      }
    }
    assert_true(n > 0);
    for (size_t k = 0; k < 3; ++k) assert_true(hi[k] - lo[k] <= 4.0 * pow(0.25, r) + 1e-12);
  }
  /* the narrowed rounds find a better design than the first round alone */
  assert_true(out.records[out.best].result.objectives[0] < best_plain);
  assert_true(out.records[out.best].round > 0);
  occ_study_outcome_free(&out);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_parse),      cmocka_unit_test(test_sobol),
      cmocka_unit_test(test_sphere),     cmocka_unit_test(test_rosenbrock),
      cmocka_unit_test(test_zdt1),       cmocka_unit_test(test_constrained),
      cmocka_unit_test(test_failed_designs), cmocka_unit_test(test_resume),
      cmocka_unit_test(test_threads),    cmocka_unit_test(test_narrowing),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
