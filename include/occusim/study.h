/* The design-study engine: design variables, objectives, constraints, an evaluation
 * callback, and the methods that drive it (Sobol design of experiments, the NSGA-II
 * genetic algorithm, NLopt direct search, iterative narrowing of the ranges), with every
 * evaluation stored in an SQLite database as it completes. docs/studies.md explains it.
 *
 * An evaluation is a callback (occ_study_eval_fn): a design vector in, the objective and
 * constraint quantities out. The engine does not know what it evaluates; a simulation
 * evaluation maps the design variables onto scenario keys and computes the quantities
 * from the run's results. */
#ifndef OCCUSIM_STUDY_H
#define OCCUSIM_STUDY_H

#include "occusim/status.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

enum {
  OCC_STUDY_MAX_VARS = 64,        /* design variables per study */
  OCC_STUDY_MAX_OBJECTIVES = 8,   /* objectives per study */
  OCC_STUDY_MAX_CONSTRAINTS = 16, /* constraints per study */
  OCC_STUDY_NAME_SIZE = 64,       /* a name with its terminator */
  OCC_STUDY_MESSAGE_SIZE = 256,   /* an evaluation's message with its terminator */
  OCC_STUDY_SOBOL_MAX_DIM = 40    /* GSL's gsl_qrng_sobol is valid up to 40 dimensions */
};

/* one design variable: a scenario key (or a test problem's coordinate) and its range */
typedef struct occ_study_var {
  char name[OCC_STUDY_NAME_SIZE]; /* e.g. "restraint.load_limit_N" */
  double lo;                      /* lower bound, in the key's unit */
  double hi;                      /* upper bound (> lo), in the key's unit */
} occ_study_var;

/* one objective: a quantity the evaluation computes, minimized or maximized */
typedef struct occ_study_objective {
  char name[OCC_STUDY_NAME_SIZE]; /* e.g. "WBIM" */
  bool minimize;                  /* false: maximized (the engine minimizes its negative) */
} occ_study_objective;

typedef enum occ_study_constraint_kind {
  OCC_CONSTRAINT_LE, /* NAME <= bound */
  OCC_CONSTRAINT_GE  /* NAME >= bound */
} occ_study_constraint_kind;

/* one constraint on a quantity the evaluation computes: "NAME<=VALUE" or "NAME>=VALUE" */
typedef struct occ_study_constraint {
  char name[OCC_STUDY_NAME_SIZE];  /* the quantity */
  occ_study_constraint_kind kind;  /* <= or >= */
  double bound;                    /* the limit, in the quantity's unit */
} occ_study_constraint;

/* the problem: what varies, what is optimized, what is constrained */
typedef struct occ_study_problem {
  size_t n_vars;
  occ_study_var vars[OCC_STUDY_MAX_VARS];
  size_t n_objectives;
  occ_study_objective objectives[OCC_STUDY_MAX_OBJECTIVES];
  size_t n_constraints;
  occ_study_constraint constraints[OCC_STUDY_MAX_CONSTRAINTS];
} occ_study_problem;

typedef enum occ_eval_status {
  OCC_EVAL_OK = 0,      /* the quantities are valid */
  OCC_EVAL_FAILED = 1,  /* this design could not be evaluated (recorded; the study goes on) */
  OCC_EVAL_DIVERGED = 2 /* the simulation of this design diverged (recorded; the study goes on) */
} occ_eval_status;

/* what one evaluation produced */
typedef struct occ_eval_result {
  occ_eval_status status;                        /* ok, failed or diverged */
  double objectives[OCC_STUDY_MAX_OBJECTIVES];   /* objective quantities, as computed (not negated) */
  double constraints[OCC_STUDY_MAX_CONSTRAINTS]; /* the constrained quantities, as computed */
  double wall_time_s;                            /* wall time of the evaluation, s (set by the engine) */
  char message[OCC_STUDY_MESSAGE_SIZE];          /* why it failed; empty when ok */
  /* the belt solver's counts of a simulation with a belt (occ_restraint_summary; stored in
   * the database's belt_* columns, NULL there when has_belt_solver is false: no belt, or a
   * problem that is not a simulation) */
  bool has_belt_solver;
  long belt_active_limit, belt_unconverged; /* -, webbing solves unsettled, unconverged */
  long belt_coupled_ok, belt_coupled_failed; /* -, coupled spool balances used, given up */
} occ_eval_result;

/* Evaluates design x (problem->n_vars values, in the variables' order and units) and fills
 * out->objectives[i] for problem->objectives[i] and out->constraints[j] with the value of
 * the quantity problem->constraints[j].name. Called concurrently from several threads (and
 * processes): it must own all its state and treat user as read-only.
 * Returns, as SUNDIALS callbacks do: 0 evaluated (out->status OCC_EVAL_OK); > 0 this design
 * failed (set out->status to OCC_EVAL_FAILED or OCC_EVAL_DIVERGED and out->message; the
 * study records it and goes on); < 0 a fatal error (out->message says why; the study stops). */
typedef int (*occ_study_eval_fn)(const occ_study_problem *problem, const double *x,
                                 occ_eval_result *out, void *user);

typedef enum occ_study_method {
  OCC_METHOD_SOBOL,   /* Sobol design of experiments over the ranges */
  OCC_METHOD_GA,      /* NSGA-II, first population from Sobol points */
  OCC_METHOD_DIRECT,  /* NLopt direct search from the centre of the ranges */
  OCC_METHOD_COMBINED /* "sobol+ga+direct": DOE seeds the GA, the GA's best seeds direct search */
} occ_study_method;

typedef enum occ_direct_algorithm {
  OCC_DIRECT_NELDERMEAD, /* NLOPT_LN_NELDERMEAD */
  OCC_DIRECT_BOBYQA,     /* NLOPT_LN_BOBYQA */
  OCC_DIRECT_COBYLA,     /* NLOPT_LN_COBYLA (constraints handled by the algorithm) */
  OCC_DIRECT_SBPLX       /* NLOPT_LN_SBPLX (Rowan's subplex) */
} occ_direct_algorithm;

/* progress as the study runs, for a progress line */
typedef struct occ_study_progress {
  size_t done;        /* designs proposed and answered so far (evaluated or reloaded) */
  size_t total;       /* designs the study plans to propose (its budget) */
  size_t evaluated;   /* of done, evaluated in this run (not reloaded from the database) */
  bool have_best;     /* a feasible design has been found */
  double best;        /* first objective of the best design so far, as computed */
  double elapsed_s;   /* wall time since the study started, s */
} occ_study_progress;

typedef void (*occ_study_progress_fn)(const occ_study_progress *progress, void *user);

/* Evaluates n designs somewhere else (MPI ranks): xs[i] is design i (n_vars values);
 * fills results[i] and the callback's return codes rcs[i], and calls done(ctx, i) on the
 * calling thread as each completes, in any order. Returns OCC_OK or a transport error. */
typedef struct occ_study_executor {
  occ_status (*run)(void *self, const occ_study_problem *problem, size_t n, const double *xs,
                    occ_eval_result *results, int *rcs, void (*done)(void *ctx, size_t i),
                    void *ctx, occ_error *err);
  void *self;
} occ_study_executor;

typedef struct occ_study_options {
  occ_study_method method;
  size_t budget;               /* designs to propose in all (0: the method's default) */
  uint64_t seed;               /* seeds gsl_rng_mt19937 for the GA */
  int threads;                 /* OpenMP threads for evaluation (<= 0: OpenMP's default) */
  size_t population;           /* GA population size (0: 10, as the seed study) */
  size_t generations;          /* GA generations including the first (0: from the budget, or 30) */
  double crossover_prob;       /* SBX probability per pair (0: 0.9) */
  double eta_crossover;        /* SBX distribution index (0: 20) */
  double eta_mutation;         /* polynomial mutation distribution index (0: 20) */
  double mutation_prob;        /* per variable (0: 1/n_vars) */
  occ_direct_algorithm direct; /* the NLopt algorithm of direct search */
  double direct_xtol_rel;      /* NLopt relative x tolerance (0: 1e-8) */
  size_t narrow_rounds;        /* extra rounds on narrowed ranges (0: none) */
  double narrow_factor;        /* each round's range width over the previous one (0: 0.5) */
  const char *db_path;         /* the SQLite database (required) */
  bool resume;                 /* continue the study already in db_path */
  const occ_study_executor *executor; /* NULL: evaluate on this process's OpenMP threads */
  occ_study_progress_fn progress;     /* may be NULL */
  void *progress_user;
  size_t sobol_skip;           /* the DOE starts at this point of the Sobol sequence (0: the
                                  first), so that repeated studies sample different designs */
} occ_study_options;

/* one stored evaluation */
typedef struct occ_study_record {
  int64_t id;                       /* row id in the database, 1, 2, ... in proposal order */
  double x[OCC_STUDY_MAX_VARS];     /* the design */
  occ_eval_result result;           /* what the evaluation produced */
  double violation;                 /* total constraint violation (0 feasible; +inf failed) */
  occ_study_method method;          /* the stage that proposed it: sobol, ga or direct */
  int generation;                   /* GA generation, else 0 */
  int round;                        /* narrowing round, 0 on the full ranges */
} occ_study_record;

typedef struct occ_study_outcome {
  size_t n_records;        /* unique designs evaluated in this study (rows in the database) */
  occ_study_record *records; /* in id order; owned, freed by occ_study_outcome_free */
  size_t n_proposed;       /* designs proposed (repeats of an earlier design are answered from memory) */
  size_t n_evaluated;      /* evaluated in this run (the rest were reloaded from the database) */
  long best;               /* index into records of the best design, -1 when none is ok */
  bool best_feasible;      /* the best design satisfies every constraint */
  size_t n_pareto;         /* the non-dominated feasible designs (several objectives) */
  size_t *pareto;          /* indices into records, ordered by the first objective */
} occ_study_outcome;

/* The problem: a variable "KEY=LO:HI" (name up to 63 characters), an objective "NAME",
 * "min:NAME" or "max:NAME", a constraint "NAME<=VALUE" or "NAME>=VALUE". Each rejects a
 * bad text with a message naming it: lo >= hi, NaN, a missing bound, a duplicate name. */
occ_status occ_study_add_var(occ_study_problem *p, const char *name, double lo, double hi,
                             occ_error *err);
occ_status occ_study_parse_var(occ_study_problem *p, const char *text, occ_error *err);
occ_status occ_study_parse_objective(occ_study_problem *p, const char *text, occ_error *err);
occ_status occ_study_parse_constraint(occ_study_problem *p, const char *text, occ_error *err);
/* checks a whole problem: at least one variable and one objective, names usable as columns */
occ_status occ_study_check(const occ_study_problem *p, occ_error *err);

/* Sobol design of experiments: the points skip+0 .. skip+n-1 of GSL's gsl_qrng_sobol in
 * problem->n_vars dimensions (at most 40), scaled to [lo, hi] of each variable; out holds
 * n * n_vars values, design after design. */
occ_status occ_study_sobol(const occ_study_problem *p, size_t skip, size_t n, double *out,
                           occ_error *err);

/* Runs (or resumes) the study and fills outcome. Each evaluation is committed to the
 * database as it completes. Returns OCC_OK when the study ran to its budget (failed designs
 * included); an error when the database cannot be used, the resumed database holds a
 * different study, or an evaluation returned a fatal code. */
occ_status occ_study_run(const occ_study_problem *p, occ_study_eval_fn eval, void *user,
                         const occ_study_options *opts, occ_study_outcome *outcome,
                         occ_error *err);
void occ_study_outcome_free(occ_study_outcome *outcome);

/* names: "sobol", "ga", "direct", "sobol+ga+direct"; "neldermead", "bobyqa", "cobyla", "sbplx" */
const char *occ_study_method_name(occ_study_method m);
bool occ_study_method_parse(const char *name, occ_study_method *out);
const char *occ_direct_algorithm_name(occ_direct_algorithm a);
bool occ_direct_algorithm_parse(const char *name, occ_direct_algorithm *out);
const char *occ_eval_status_name(occ_eval_status s);

/* constrained domination (Deb 2000, used by NSGA-II): does record a dominate record b? */
bool occ_study_dominates(const occ_study_problem *p, const occ_study_record *a,
                         const occ_study_record *b);

/* ---- built-in test problems (a testing aid until the simulation evaluation lands) ----
 * sphere:      f = sum (x_i - c_i)^2, c_i = 0.3 + 0.1 i (i from 0); minimum 0 at x = c
 * rosenbrock:  f = sum_{i<n-1} 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2; minimum 0 at x = 1
 * zdt1:        f1 = x_0, g = 1 + 9/(n-1) sum_{i>0} x_i, f2 = g (1 - sqrt(f1/g)), x in [0,1];
 *              Pareto front f2 = 1 - sqrt(f1) (Zitzler, Deb and Thiele 2000, Evol. Comput. 8(2):173)
 * constrained: f = (x_0 - 2)^2 + (x_1 - 1)^2 and g = x_0 + x_1; with g <= 2 the optimum is
 *              x = (1.5, 0.5), f = 0.5 (projection of (2, 1) onto the line x_0 + x_1 = 2)
 * Each computes the named quantities listed by occ_study_test_outputs; sleep_s > 0 makes
 * each evaluation sleep that long (to test interruption). */
typedef struct occ_study_test_problem {
  char name[OCC_STUDY_NAME_SIZE]; /* sphere, rosenbrock, zdt1, constrained */
  double sleep_s;                 /* wall time added to each evaluation, s */
} occ_study_test_problem;

/* the quantities a test problem computes, comma separated ("f" or "f1,f2" or "f,g"), or NULL
 * when name is not a test problem */
const char *occ_study_test_outputs(const char *name);
/* checks that the problem's objectives and constraints name quantities the test problem
 * computes and that it has the variables it needs */
occ_status occ_study_test_check(const occ_study_test_problem *t, const occ_study_problem *p,
                                occ_error *err);
/* the evaluation callback of the test problems; user is an occ_study_test_problem */
int occ_study_test_eval(const occ_study_problem *problem, const double *x, occ_eval_result *out,
                        void *user);

#endif
