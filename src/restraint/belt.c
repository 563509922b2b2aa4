/* Seat belt: webbing characteristic with hysteresis, capstan friction at wrap points,
 * quasi-static redistribution of the webbing each step, forces on the body points.
 * Equations in include/occusim/belt.h and docs/restraints.md. */
#include "occusim/belt.h"

#include "occusim/datapath.h"
#include "occusim/table.h"

#include "../core/minmax.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const double MIN_LENGTH = 1e-9; /* m, shortest segment or rest length considered */

/* ---- webbing ----------------------------------------------------------------------- */

/* piecewise-linear y(x) with linear extrapolation beyond the ends */
static double pwl(const double *x, const double *y, size_t n, double v) {
  if (n == 1) return y[0];
  size_t i = 0;
  if (v <= x[0])
    i = 0;
  else if (v >= x[n - 1])
    i = n - 2;
  else
    while (i + 2 < n && v > x[i + 1]) ++i;
  return y[i] + (y[i + 1] - y[i]) * (v - x[i]) / (x[i + 1] - x[i]);
}

/* y(v) and dy/dv of a piecewise-linear table, extrapolated linearly. The segment i is the
 * one with x[i] < v <= x[i+1] (the first for v <= x[0], the last for v >= x[n-1]); the search
 * starts from *seg, the segment of the last call (a strain moves little in a step), and
 * leaves the one found there. */
static inline double pwl_slope_from(const double *x, const double *y, size_t n, double v, size_t *seg,
                             double *dy) {
  if (n == 1) return *dy = 0.0, y[0];
  size_t i = *seg < n - 1 ? *seg : n - 2;
  while (i > 0 && v <= x[i]) --i;
  while (i + 2 < n && v > x[i + 1]) ++i;
  *seg = i;
  *dy = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
  return y[i] + *dy * (v - x[i]);
}

/* pwl with the segment search started from *seg (left at the segment found): the same
 * segment as pwl's search from the first (x[i] < v <= x[i+1], the first for v <= x[0], the
 * last for v >= x[n-1]) and the same arithmetic, so the same value */
static inline double pwl_from(const double *x, const double *y, size_t n, double v, size_t *seg) {
  if (n == 1) return y[0];
  size_t i = *seg < n - 1 ? *seg : n - 2;
  while (i > 0 && v <= x[i]) --i;
  while (i + 2 < n && v > x[i + 1]) ++i;
  *seg = i;
  return y[i] + (y[i + 1] - y[i]) * (v - x[i]) / (x[i + 1] - x[i]);
}

/* the strain shift of the unloading curve for largest strain eps_max: the unloading curve
 * shifted by d passes through the loading curve there, F_u(eps_max - d) = F_l(eps_max)
 * (LS-DYNA *MAT_SEATBELT convention); seg[0], seg[1]: where the searches of the loading and
 * unloading curves start (the same index serves the unloading curve as a function of force) */
static double unload_shift_from(const occ_webbing *w, double eps_max, size_t seg[2]) {
  if (w->nunload < 2) return 0.0;
  double fmax_l = pwl_from(w->load_strain, w->load_force, w->nload, eps_max, &seg[0]);
  return eps_max - pwl_from(w->unload_force, w->unload_strain, w->nunload, fmax_l, &seg[1]);
}

static double unload_shift(const occ_webbing *w, double eps_max) {
  size_t seg[2] = {0, 0};
  return unload_shift_from(w, eps_max, seg);
}

/* tension and dT/deps at eps, with largest strain eps_max and its shift d; seg[0] and seg[1]
 * are the segments of the loading and unloading curves to start the search from */
static inline double force_slope(const occ_webbing *w, double eps, double eps_max, double d,
                          size_t seg[2], double *slope) {
  *slope = 0.0;
  if (eps <= 0) return 0.0;
  double sl, fl = pwl_slope_from(w->load_strain, w->load_force, w->nload, eps, &seg[0], &sl);
  if (eps >= eps_max || w->nunload < 2) {
    *slope = fl > 0 ? sl : 0.0;
    return fl > 0 ? fl : 0.0; /* fmax(fl, 0) without the call */
  }
  double x = eps - d, su = 0.0;
  double fu = x > 0 ? pwl_slope_from(w->unload_strain, w->unload_force, w->nunload, x, &seg[1],
                                     &su)
                    : 0.0;
  if (fl <= fu) {
    *slope = fl > 0 ? sl : 0.0;
    return fl > 0 ? fl : 0.0; /* fmax(fl, 0) without the call */
  }
  *slope = fu > 0 ? su : 0.0;
  return fu > 0 ? fu : 0.0;
}

double occ_webbing_force(const occ_webbing *w, double eps, double eps_max) {
  double slope;
  size_t seg[2] = {0, 0};
  return force_slope(w, eps, eps_max, unload_shift(w, eps_max), seg, &slope);
}

double occ_webbing_strain_at(const occ_webbing *w, double force) {
  if (force <= 0) return 0.0;
  return pwl(w->load_force, w->load_strain, w->nload, force);
}

static occ_status check_curve(const char *what, const double *x, const double *y, size_t n,
                              occ_error *err) {
  if (n < 2) return occ_fail(err, OCC_ERR_INVALID, "webbing %s curve: fewer than 2 points", what);
  for (size_t i = 0; i < n; ++i) {
    if (!isfinite(x[i]) || !isfinite(y[i]) || x[i] < 0 || y[i] < 0)
      return occ_fail(err, OCC_ERR_INVALID, "webbing %s curve: point %zu: bad value", what, i + 1);
    if (i > 0 && !(x[i] > x[i - 1] && y[i] > y[i - 1]))
      return occ_fail(err, OCC_ERR_INVALID,
                      "webbing %s curve: point %zu: strain and force must increase", what, i + 1);
  }
  return OCC_OK;
}

occ_status occ_webbing_read(const char *path, occ_webbing *w, occ_error *err) {
  static const char *const required[] = {"curve", "strain", "force_N", NULL};
  occ_csv_options o = {.required = required};
  occ_table t;
  occ_status s = occ_table_read_csv(path, &o, &t, err);
  if (s != OCC_OK) return s;
  memset(w, 0, sizeof *w);
  const double *c = occ_table_column(&t, (size_t)occ_table_find(&t, "curve"));
  const double *e = occ_table_column(&t, (size_t)occ_table_find(&t, "strain"));
  const double *f = occ_table_column(&t, (size_t)occ_table_find(&t, "force_N"));
  for (size_t i = 0; i < t.nrows; ++i) {
    bool load = c[i] == 0.0;
    if (!load && c[i] != 1.0) {
      occ_table_free(&t);
      return occ_fail(err, OCC_ERR_PARSE, "%s: row %zu: column 'curve': must be 0 or 1", path,
                      i + 1);
    }
    size_t *n = load ? &w->nload : &w->nunload;
    if (*n >= OCC_WEBBING_MAX_ROWS) {
      occ_table_free(&t);
      return occ_fail(err, OCC_ERR_PARSE, "%s: row %zu: more than %d points in a curve", path,
                      i + 1, (int)OCC_WEBBING_MAX_ROWS);
    }
    (load ? w->load_strain : w->unload_strain)[*n] = e[i];
    (load ? w->load_force : w->unload_force)[*n] = f[i];
    ++*n;
  }
  occ_table_free(&t);
  s = check_curve("loading", w->load_strain, w->load_force, w->nload, err);
  if (s == OCC_OK && w->nunload > 0)
    s = check_curve("unloading", w->unload_strain, w->unload_force, w->nunload, err);
  if (s != OCC_OK) {
    char msg[OCC_ERROR_MESSAGE_SIZE];
    snprintf(msg, sizeof msg, "%s", err ? err->message : "");
    return occ_fail(err, s, "%s: %s", path, msg);
  }
  return OCC_OK;
}

occ_status occ_webbing_default(occ_webbing *w, occ_error *err) {
  char path[4096];
  occ_status s = occ_data_path("webbing-force-strain.csv", path, sizeof path, err);
  if (s != OCC_OK) return s;
  return occ_webbing_read(path, w, err);
}

/* ---- geometry ---------------------------------------------------------------------- */

double occ_capstan_ratio(double mu, double phi) {
  /* capstan equation (Euler 1762; Eytelwein 1808): T_load = T_hold exp(mu phi) */
  return exp(mu * phi);
}

static double dist3(const double a[3], const double b[3]) {
  double dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  return sqrt(dx * dx + dy * dy + dz * dz);
}

/* positions, segment lengths, wrap angles; u[i] receives segment i's unit vector (point i to
 * i + 1; 0 for a segment shorter than MIN_LENGTH) */
static void set_geometry(const occ_belt_params *p, occ_belt_state *s, const double pos[][3],
                         double u[][3]) {
  size_t n = p->npoints;
  for (size_t j = 0; j < n; ++j)
    for (int k = 0; k < 3; ++k)
      s->pos[j][k] = p->point[j].kind == OCC_BELT_BODY ? pos[j][k] : p->point[j].pos[k];
  for (size_t i = 0; i + 1 < n; ++i) {
    /* (to - from) / L, the reverse direction being exactly its negative */
    double L = dist3(s->pos[i], s->pos[i + 1]);
    for (int k = 0; k < 3; ++k)
      u[i][k] = L > MIN_LENGTH ? (s->pos[i + 1][k] - s->pos[i][k]) / L : 0.0;
    s->length[i] = occ_max(L, MIN_LENGTH);
  }
  s->wrap[0] = s->wrap[n - 1] = 0.0;
  for (size_t j = 1; j + 1 < n; ++j) {
    const double *a = u[j - 1], *b = u[j];
    double c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    s->wrap[j] = acos(occ_max(-1.0, occ_min(1.0, c))); /* angle the belt turns through at point j */
  }
}

/* ---- checks and positioning -------------------------------------------------------- */

occ_status occ_belt_check(const occ_belt_params *p, occ_error *err) {
  size_t n = p->npoints;
  if (n < 3 || n > OCC_BELT_MAX_POINTS)
    return occ_fail(err, OCC_ERR_INVALID, "key 'belt.points': %zu points (3 to %d allowed)", n,
                    (int)OCC_BELT_MAX_POINTS);
  if (p->point[0].kind != OCC_BELT_RETRACTOR)
    return occ_fail(err, OCC_ERR_INVALID, "key 'belt.points': point 1 must be the retractor");
  if (p->point[n - 1].kind != OCC_BELT_ANCHOR)
    return occ_fail(err, OCC_ERR_INVALID, "key 'belt.points': the last point must be the anchor");
  for (size_t j = 0; j < n; ++j) {
    const occ_belt_point *q = &p->point[j];
    if ((j > 0 && j + 1 < n) && q->kind != OCC_BELT_RING && q->kind != OCC_BELT_BODY)
      return occ_fail(err, OCC_ERR_INVALID, "key 'belt.points': point %zu (%s) must be a ring or "
                      "a body point", j + 1, q->name);
    if (!isfinite(q->mu) || q->mu < 0)
      return occ_fail(err, OCC_ERR_INVALID, "key 'belt.points': point %zu (%s): friction must "
                      "be >= 0", j + 1, q->name);
    for (int k = 0; k < 3; ++k)
      if (!isfinite(q->pos[k]))
        return occ_fail(err, OCC_ERR_INVALID, "key 'belt.points': point %zu (%s): position not "
                        "a number", j + 1, q->name);
  }
  if (p->shoulder_segment >= n - 1 || p->lap_segment >= n - 1)
    return occ_fail(err, OCC_ERR_INVALID, "key 'belt.segments': shoulder or lap segment beyond "
                    "the %zu segments", n - 1);
  if (!isfinite(p->pretension) || p->pretension < 0)
    return occ_fail(err, OCC_ERR_INVALID, "key 'belt.pretension_N': must be >= 0");
  occ_status s = check_curve("loading", p->webbing.load_strain, p->webbing.load_force,
                             p->webbing.nload, err);
  if (s != OCC_OK) return s;
  if (p->has_retractor) return occ_retractor_check(&p->retractor, err);
  return OCC_OK;
}

occ_status occ_belt_position(const occ_belt_params *p, occ_belt_state *s, const double pos[][3],
                             occ_error *err) {
  occ_status st = occ_belt_check(p, err);
  if (st != OCC_OK) return st;
  memset(s, 0, sizeof *s);
  double u[OCC_BELT_MAX_POINTS][3];
  set_geometry(p, s, pos, u);
  /* seed 001: "pre-tensioning the belt until the tensile force in the shoulder segment of
   * the belt was 10 N"; settled without friction the tension is uniform along the belt */
  double eps = occ_webbing_strain_at(&p->webbing, p->pretension);
  for (size_t i = 0; i + 1 < p->npoints; ++i) {
    s->rest[i] = s->length[i] / (1.0 + eps);
    s->strain_max[i] = eps;
    s->tension[i] = occ_webbing_force(&p->webbing, eps, eps);
    s->webbing_total += s->rest[i];
  }
  occ_retractor_init(&p->retractor, &s->retractor, s->tension[0]);
  s->peak_shoulder = s->tension[p->shoulder_segment];
  s->peak_lap = s->tension[p->lap_segment];
  return OCC_OK;
}

/* ---- the step ---------------------------------------------------------------------- */


/* The webbing of one step. Unknowns: f_j, the webbing that passes node j (belt point j,
 * 1 <= j <= m-1, m segments) into segment j during the step; f_0 = spool payout of the step,
 * f_m = 0 at the anchor. Segment i then holds rest_i = R_i + f_i - f_(i+1), R its webbing at
 * the step's start. Each node either sticks (f_j = 0) or slips at the capstan limit
 * (T_(j-1) = r_j T_j when slipping back, T_j = r_j T_(j-1) forward, r_j = exp(mu_j phi_j));
 * the equations are tridiagonal in f and solved by Newton's method (Thomas algorithm),
 * with an active set for stick and slip that is kept from step to step. Given the spool
 * position the solution is unique, and T_0 decreases with it, so the retractor finds its
 * own balance by a one-dimensional root on T_0(x) (retractor.c). */
enum { STICK = 0, SLIP_BACK = 1, SLIP_FWD = 2 };
enum { MAX_ACTIVE = 40, MAX_NEWTON = 60 };
/* m, longest spool step of one Newton step of the coupled solve: more than the spool moves in
 * a step (as DX_MAX of the spool's root in retractor.c) */
static const double SPOOL_STEP_MAX = 0.01;

typedef struct chain {
  const occ_belt_params *p;
  const occ_belt_state *s;       /* lengths and hysteresis memory */
  size_t m;                      /* segments */
  double R[OCC_BELT_MAX_POINTS]; /* m, webbing per segment at the step's start */
  double x0;                     /* m, spool position at the step's start */
  double f[OCC_BELT_MAX_POINTS]; /* m, flows (f[0] from the spool, f[m] = 0) */
  double ratio[OCC_BELT_MAX_POINTS]; /* capstan ratio at each node */
  signed char mode[OCC_BELT_MAX_POINTS]; /* STICK, SLIP_BACK, SLIP_FWD per node */
  double T[OCC_BELT_MAX_POINTS]; /* N, tensions of the last solve */
  double shift[OCC_BELT_MAX_POINTS]; /* -, unloading-curve shift of each segment */
  double ja[OCC_BELT_MAX_POINTS], jb[OCC_BELT_MAX_POINTS], jc[OCC_BELT_MAX_POINTS]; /* Jacobian */
  double jD[OCC_BELT_MAX_POINTS]; /* N/m, dT_i/drest_i at the last solve */
  size_t seg[OCC_BELT_MAX_POINTS][2]; /* webbing curve segments last used (loading, unloading) */
  double tol;                    /* N */
  int iterations;                /* Newton iterations of the last solve */
  double worst;                  /* N, largest residual at the end of the last Newton */
  /* the spool's row (row 0, unknown f_0) of the coupled solve (chain_coupled); row0 = 1: the
   * chain alone at a given spool position */
  size_t row0;                   /* -, first row of the system: 0 coupled, 1 otherwise */
  bool spool_locked;             /* row 0: x = lock + compliance T_0 (else T_0 = target) */
  double spool_target;           /* N, T_0 sought (unlocked row) */
  double spool_lock;             /* m, pawl position (locked row) */
  double spool_comp;             /* m/N, film-spool compliance (locked row) */
  int active_limit;              /* -, chain solves whose stick/slip set did not settle (the
                                    last pass's answer is used; counted in the belt state) */
  int unconverged;               /* -, chain solves left with a residual above the tolerance */
  int coupled_ok, coupled_failed; /* -, coupled solves proven, and given up (root used) */
  const double *warm;            /* m, the last step's flows (first guess of the coupled solve) */
  const double *warm_prev;       /* m, the flows of the step before */
  bool warm_used;                /* the coupled solve has started from them this step */
  bool solved;                   /* f, mode, T and the Jacobian are the solution at x_solved */
  double x_solved;               /* m, spool position of that solution */
  /* the last tension evaluated for each segment: within a step a segment's tension depends on
   * its rest length only, and most segments keep theirs through the spool's iterations (their
   * nodes stick); 0 = none yet (a rest length is at least MIN_LENGTH) */
  double memo_r[OCC_BELT_MAX_POINTS], memo_T[OCC_BELT_MAX_POINTS], memo_D[OCC_BELT_MAX_POINTS];
} chain;

static double rest_of(const chain *c, size_t i, const double *f) {
  return c->R[i] + f[i] - f[i + 1];
}

/* tension of segment i at rest length r, and dT/dr (N/m, <= 0) */
static inline double tension_slope(chain *c, size_t i, double r, double *dTdr) {
  if (r < MIN_LENGTH) r = MIN_LENGTH;
  if (r == c->memo_r[i]) {
    *dTdr = c->memo_D[i];
    return c->memo_T[i];
  }
  double L = c->s->length[i], e = L / r - 1.0, em = c->s->strain_max[i];
  const occ_webbing *w = &c->p->webbing;
  double slope, T = force_slope(w, e, em, c->shift[i], c->seg[i], &slope);
  *dTdr = -slope * L / (r * r);
  c->memo_r[i] = r;
  c->memo_T[i] = T;
  c->memo_D[i] = *dTdr;
  return T;
}

/* residuals g (N; stick rows in m scaled by STICK_SCALE) and the tridiagonal Jacobian
 * (sub a, diagonal b, super cc) of the active set at flows f; returns the largest |g| */
static const double STICK_SCALE = 1e6; /* N per m of webbing in a stick row */

static double chain_residual(chain *c, const double *f, double *g, double *a, double *b,
                             double *cc, double *T, double *D) {
  size_t m = c->m;
  for (size_t i = 0; i < m; ++i) T[i] = tension_slope(c, i, rest_of(c, i, f), &D[i]);
  double worst = 0.0;
  for (size_t j = 1; j < m; ++j) {
    double r = c->ratio[j];
    a[j] = b[j] = cc[j] = 0.0;
    if (c->mode[j] == STICK) {
      g[j] = STICK_SCALE * f[j];
      b[j] = STICK_SCALE;
    } else if (c->mode[j] == SLIP_BACK) { /* T_(j-1) = r T_j */
      g[j] = T[j - 1] - r * T[j];
      a[j] = D[j - 1];
      b[j] = -D[j - 1] - r * D[j];
      cc[j] = r * D[j];
    } else { /* SLIP_FWD: T_j = r T_(j-1) */
      g[j] = T[j] - r * T[j - 1];
      a[j] = -r * D[j - 1];
      b[j] = D[j] + r * D[j - 1];
      cc[j] = -D[j];
    }
    if (!(fabs(b[j]) > 0)) { /* both sides slack here: a small slope keeps Newton moving */
      b[j] = c->mode[j] == SLIP_BACK ? 1.0 : -1.0; /* N/m, the sign of dg/df_j */
    }
    if (fabs(g[j]) > worst) worst = fabs(g[j]); /* fmax, NaN ignored the same way */
  }
  if (c->row0 == 0) { /* the spool's row, unknown f_0 = x - x0; rest_0 = R_0 + f_0 - f_1 */
    a[0] = 0.0;
    if (c->spool_locked) { /* x = lock + c T_0, in N per STICK_SCALE */
      g[0] = STICK_SCALE * (c->spool_lock + c->spool_comp * T[0] - (c->x0 + f[0]));
      b[0] = STICK_SCALE * (c->spool_comp * D[0] - 1.0);
      cc[0] = -STICK_SCALE * c->spool_comp * D[0];
    } else { /* T_0 = target */
      g[0] = T[0] - c->spool_target;
      b[0] = D[0];
      cc[0] = -D[0];
    }
    if (!(fabs(g[0]) <= worst)) worst = fabs(g[0]); /* NaN reaches the caller */
  }
  return worst;
}

/* Thomas algorithm for rows s..m-1 (s = 1: the chain; 0: with the spool's row) of the
 * tridiagonal system (sub a, diagonal b, super cc) x = rhs. A pivot that vanishes against its row's terms marks a dependent row: a taut
 * segment between two slack ones (or a slack end), whose webbing may move either way through
 * its two slipping nodes, gives two proportional rows (T_i -> 0 from both sides). The row is
 * dropped (its flow's change set to 0), which the other row then satisfies; without this the
 * singular pivot failed the whole chain's solve and left every node where it was (seed 000's
 * p5f on the multibody occupant: a slack lap belt held the D-ring still, and the shoulder
 * segment stayed slack behind a retractor segment at the motor's 77 N). Returns false for
 * a pivot that is not a number. */
static inline bool tridiag_solve(size_t s, size_t m, const double *a, const double *b,
                                 const double *cc, const double *rhs, double *x) {
  static const double DEPENDENT = 1e-9; /* -, relative size of a vanishing pivot */
  double cp[OCC_BELT_MAX_POINTS], dp[OCC_BELT_MAX_POINTS];
  for (size_t j = s; j < m; ++j) {
    double sub = j > s ? a[j] * cp[j - 1] : 0.0;
    double den = b[j] - sub;
    if (!(fabs(den) > DEPENDENT * (fabs(b[j]) + fabs(sub)))) {
      if (den != den) return false; /* NaN */
      cp[j] = dp[j] = 0.0; /* dependent row: x_j = 0 */
      continue;
    }
    cp[j] = cc[j] / den;
    dp[j] = (rhs[j] - (j > s ? a[j] * dp[j - 1] : 0.0)) / den;
  }
  for (size_t j = m; j-- > s;) x[j] = dp[j] - (j + 1 < m ? cp[j] * x[j + 1] : 0.0);
  return true;
}

/* damped Newton on the current active set (backtracking on the largest residual);
 * returns false when it does not converge */
static bool chain_newton(chain *c) {
  size_t m = c->m;
  if (m < 2) {
    double D;
    c->T[0] = tension_slope(c, 0, rest_of(c, 0, c->f), &D);
    return true;
  }
  /* the Jacobian and slopes stay in c for the spool derivative (chain_tension) */
  double *a = c->ja, *b = c->jb, *cc = c->jc, *D = c->jD, g[OCC_BELT_MAX_POINTS],
         Dt[OCC_BELT_MAX_POINTS];
  size_t s = c->row0;
  double worst = chain_residual(c, c->f, g, a, b, cc, c->T, D);
  c->worst = worst;
  for (int it = 0; it < MAX_NEWTON; ++it) {
    c->iterations++;
    if (worst <= c->tol) return true;
    double dx[OCC_BELT_MAX_POINTS];
    if (!tridiag_solve(s, m, a, b, cc, g, dx)) return false;
    /* backtrack until the residual falls and every segment keeps a quarter of its webbing;
     * the spool (coupled solve) moves no more than SPOOL_STEP_MAX in one Newton step */
    double lambda = 1.0, trial[OCC_BELT_MAX_POINTS], gt[OCC_BELT_MAX_POINTS],
           at[OCC_BELT_MAX_POINTS], bt[OCC_BELT_MAX_POINTS], ct[OCC_BELT_MAX_POINTS],
           Tt[OCC_BELT_MAX_POINTS];
    bool accepted = false;
    if (s == 0 && fabs(dx[0]) > SPOOL_STEP_MAX) lambda = SPOOL_STEP_MAX / fabs(dx[0]);
    for (int k = 0; k < 60; ++k, lambda *= 0.5) {
      for (size_t j = 0; j <= m; ++j) trial[j] = c->f[j];
      for (size_t j = s; j < m; ++j) trial[j] -= lambda * dx[j];
      bool ok = true;
      for (size_t i = 0; i < m && ok; ++i)
        if (rest_of(c, i, trial) < 0.25 * rest_of(c, i, c->f)) ok = false;
      if (!ok) continue;
      double wt = chain_residual(c, trial, gt, at, bt, ct, Tt, Dt);
      if (wt < worst || wt <= c->tol) {
        for (size_t j = s; j < m; ++j) {
          c->f[j] = trial[j];
          g[j] = gt[j];
          a[j] = at[j];
          b[j] = bt[j];
          cc[j] = ct[j];
        }
        for (size_t i = 0; i < m; ++i) {
          c->T[i] = Tt[i];
          D[i] = Dt[i];
        }
        worst = wt;
        c->worst = worst;
        accepted = true;
        break;
      }
    }
    if (!accepted) return worst <= 1e3 * c->tol;
  }
  return worst <= c->tol;
}

/* a start that leaves every segment at least half its webbing: a spool pulling in more than
 * its segment holds draws webbing through the next nodes */
static void chain_start(chain *c) {
  size_t m = c->m;
  c->f[m] = 0.0;
  for (size_t j = 1; j < m; ++j) {
    double most = c->f[j - 1] + 0.5 * c->R[j - 1];
    if (c->f[j] > most) {
      c->f[j] = most;
      c->mode[j] = SLIP_BACK;
    }
  }
}

/* Newton on the active set, then the stick/slip switches, until no node switches (at most
 * MAX_ACTIVE passes); returns whether the set settled */
static bool chain_active_set(chain *c) {
  size_t m = c->m;
  for (int pass = 0; pass < MAX_ACTIVE; ++pass) {
    chain_newton(c);
    bool changed = false;
    for (size_t j = 1; j < m; ++j) {
      double r = c->ratio[j], Ta = c->T[j - 1], Tb = c->T[j];
      signed char want = c->mode[j];
      if (c->mode[j] == STICK) {
        if (Ta > r * Tb + c->tol)
          want = SLIP_BACK;
        else if (Tb > r * Ta + c->tol)
          want = SLIP_FWD;
      } else if (c->mode[j] == SLIP_BACK) {
        if (c->f[j] > 0) want = STICK; /* webbing would move toward the low side */
      } else if (c->f[j] < 0) {
        want = STICK;
      }
      if (want != c->mode[j]) {
        c->mode[j] = want;
        if (want == STICK) c->f[j] = 0.0;
        changed = true;
      }
    }
    if (!changed) return true;
  }
  return false;
}

/* solves the chain for spool position x; returns T_0. The solution is unique for a given x,
 * so a second call at the same x (the root finder's last point, then the step's own) returns
 * the one already found. */
static double chain_solve(chain *c, double x) {
  if (c->solved && x == c->x_solved) return c->T[0];
  c->f[0] = x - c->x0;
  chain_start(c);
  if (!chain_active_set(c)) c->active_limit++; /* kept as it is, and counted */
  if (!(c->worst <= c->tol)) c->unconverged++;  /* the same */
  c->solved = true;
  c->x_solved = x;
  return c->T[0];
}

/* occ_spool_coupled_fn: the chain and the spool's balance as one system, rows 0..m-1 in
 * f_0..f_(m-1) (f_0 = x - x0), still tridiagonal: the spool's row couples f_0 and f_1 only
 * (through T_0). One Newton iteration on it replaces the root on x around whole chain solves
 * (about 3 chain solves of about 2 Newton steps each a step before). The answer is accepted
 * only when it is proven: every row's residual within the tolerance, a stick/slip set that
 * no longer switches, every segment with webbing. The balance has one solution (see
 * retractor.h), so a proven answer is the nested solver's, to the tolerance; otherwise the
 * chain is put back as it was and the retractor roots on x as before. */
static bool chain_coupled(void *v, bool locked, double target, double lock_pos,
                          double compliance, double x_guess, double *x) {
  chain *c = v;
  size_t m = c->m;
  if (c->p->solve_nested || m < 2 || !isfinite(x_guess)) return false;
  if (!locked && !(target > 0)) return false; /* a slack spool segment: no slope to follow */
  double f_save[OCC_BELT_MAX_POINTS];
  signed char mode_save[OCC_BELT_MAX_POINTS];
  memcpy(f_save, c->f, sizeof f_save);
  memcpy(mode_save, c->mode, sizeof mode_save);
  c->row0 = 0;
  c->spool_locked = locked;
  c->spool_target = target;
  c->spool_lock = lock_pos;
  c->spool_comp = compliance;
  c->f[0] = x_guess - c->x0;
  if (!c->warm_used) {
    /* the first guess of the step: the spool's and each slipping node's flow extrapolated
     * linearly from the last two steps (the body points move smoothly) */
    c->warm_used = true;
    c->f[0] = 2.0 * c->warm[0] - c->warm_prev[0];
    for (size_t j = 1; j < m; ++j)
      if (c->mode[j] != STICK) c->f[j] = 2.0 * c->warm[j] - c->warm_prev[j];
  }
  if (!locked && c->s->length[0] <= rest_of(c, 0, c->f)) {
    /* the spool's segment slack at the first guess: T_0 = 0 has no slope to follow, so the
     * guess is the spool where that segment carries the target on the loading curve */
    double e = occ_webbing_strain_at(&c->p->webbing, target);
    c->f[0] = c->s->length[0] / (1.0 + e) - c->R[0] + c->f[1];
  }
  chain_start(c);
  bool settled = chain_active_set(c);
  c->row0 = 1;
  bool ok = settled && c->worst <= c->tol && isfinite(c->f[0]);
  for (size_t i = 0; i < m && ok; ++i)
    if (!(rest_of(c, i, c->f) > 0)) ok = false;
  if (!ok) {
    memcpy(c->f, f_save, sizeof f_save);
    memcpy(c->mode, mode_save, sizeof mode_save);
    c->solved = false;
    c->coupled_failed++;
    return false;
  }
  c->coupled_ok++;
  *x = c->x0 + c->f[0];
  c->solved = true;
  c->x_solved = *x;
  return true;
}

/* T_0(x) and dT_0/dx: with the active set fixed, J df = -(dg/df_0) df_0, where only row 1
 * depends on f_0 (through T_0, coefficient ja[1]); rest_0 = R_0 + f_0 - f_1 */
static double chain_tension(double x, void *v, double *dTdx) {
  chain *c = v;
  double T0 = chain_solve(c, x);
  if (!dTdx) return T0; /* the tension alone (retractor.h) */
  size_t m = c->m;
  double rhs[OCC_BELT_MAX_POINTS] = {0}, y[OCC_BELT_MAX_POINTS];
  double df1 = 0.0;
  if (m >= 2) {
    rhs[1] = -c->ja[1];
    if (tridiag_solve(1, m, c->ja, c->jb, c->jc, rhs, y)) df1 = y[1];
  }
  *dTdx = c->jD[0] * (1.0 - df1);
  return T0;
}

/* a chain at the step's start: every field the solves read before they write it (the
 * whole struct is not cleared: most of it is the arrays' unused tails and the Newton's
 * scratch, which each solve writes first); R, shift, seg, ratio and mode are set by the
 * caller */
static void chain_init(chain *c, const occ_belt_params *p, const occ_belt_state *s, double x0) {
  c->p = p;
  c->s = s;
  c->m = p->npoints - 1;
  c->x0 = x0;
  memset(c->f, 0, sizeof c->f);
  memset(c->mode, 0, sizeof c->mode);
  memset(c->memo_r, 0, sizeof c->memo_r); /* no tension evaluated yet */
  c->jD[0] = 0.0; /* read by chain_tension even for a one-segment chain (none pass the check) */
  c->tol = p->tension_tol > 0 ? p->tension_tol : 1e-6;
  c->iterations = 0;
  c->worst = 0.0;
  c->row0 = 1;
  c->spool_locked = false;
  c->spool_target = c->spool_lock = c->spool_comp = 0.0;
  c->active_limit = c->unconverged = c->coupled_ok = c->coupled_failed = 0;
  c->warm = s->flow;
  c->warm_prev = s->flow_prev;
  c->warm_used = false;
  c->solved = false;
  c->x_solved = 0.0;
}

occ_status occ_belt_step(const occ_belt_params *p, occ_belt_state *s, const occ_belt_input *in,
                         occ_error *err) {
  size_t n = p->npoints;
  for (size_t j = 0; j < n; ++j)
    if (p->point[j].kind == OCC_BELT_BODY)
      for (int k = 0; k < 3; ++k)
        if (!isfinite(in->pos[j][k]) || !isfinite(in->vel[j][k]))
          return occ_fail(err, OCC_ERR_DIVERGED, "belt point %zu (%s): position or velocity is "
                          "not finite at t = %g s", j + 1, p->point[j].name, in->t);
  double u[OCC_BELT_MAX_POINTS][3]; /* segment unit vectors, point i to i + 1 */
  set_geometry(p, s, in->pos, u);
  double t0 = in->t - in->dt;
  occ_retractor_state r0 = s->retractor;
  if (p->has_retractor) occ_retractor_sense(&p->retractor, &r0, t0, in->a_vehicle);
  chain c;
  chain_init(&c, p, s, r0.spool_out);
  for (size_t i = 0; i < c.m; ++i) {
    c.R[i] = s->rest[i];
    if (!(s->shift_at[i] == s->strain_max[i]) || s->strain_max[i] == 0.0) {
      /* the shift changes only with the largest strain: computed again when that grows (the
       * look-ups start where the last step's tension found the curves: the strain reached
       * the largest one then) */
      size_t hint[2] = {s->seg_load[i], s->seg_unload[i]};
      s->shift[i] = unload_shift_from(&p->webbing, s->strain_max[i], hint);
      s->shift_at[i] = s->strain_max[i];
    }
    c.shift[i] = s->shift[i];
    c.seg[i][0] = s->seg_load[i];
    c.seg[i][1] = s->seg_unload[i];
  }
  for (size_t j = 1; j < c.m; ++j) {
    c.ratio[j] = occ_capstan_ratio(p->point[j].mu, s->wrap[j]);
    c.mode[j] = s->slip[j];
  }
  double x = r0.spool_out, lock = r0.lock_pos;
  if (p->has_retractor) {
    int unused = 0;
    x = occ_retractor_solve_coupled(&p->retractor, &r0, t0, in->dt, chain_tension, chain_coupled,
                                    &c, &lock, &unused);
    c.coupled_ok -= unused; /* a balance at the load limit not taken is not counted */
  }
  chain_solve(&c, x);
  for (size_t i = 0; i < c.m; ++i) {
    s->rest[i] = occ_max(rest_of(&c, i, c.f), MIN_LENGTH);
    s->seg_load[i] = (unsigned char)c.seg[i][0];
    s->seg_unload[i] = (unsigned char)c.seg[i][1];
  }
  memcpy(s->flow_prev, s->flow, sizeof s->flow);
  s->flow[0] = c.f[0];
  for (size_t j = 1; j < c.m; ++j) {
    s->slip[j] = c.mode[j];
    s->flow[j] = c.f[j];
  }
  int sweep = c.iterations - 1;
  s->sweeps = sweep + 1;
  s->active_limit += c.active_limit;
  s->unconverged += c.unconverged;
  s->coupled_ok += c.coupled_ok;
  s->coupled_failed += c.coupled_failed;
  /* commit: tensions, hysteresis memory, forces, power */
  for (size_t i = 0; i + 1 < n; ++i) {
    double rest = occ_max(s->rest[i], MIN_LENGTH);
    double eps = (s->length[i] - rest) / rest, slope;
    /* occ_webbing_force, with the shift and the look-ups of this step */
    s->tension[i] = force_slope(&p->webbing, eps, s->strain_max[i], c.shift[i], c.seg[i], &slope);
    if (eps > s->strain_max[i]) s->strain_max[i] = eps;
  }
  if (p->has_retractor) {
    s->retractor = r0;
    occ_retractor_commit(&p->retractor, &s->retractor, t0, in->dt, x, lock, s->tension[0]);
  }
  double power = 0.0;
  for (size_t j = 0; j < n; ++j) {
    double f[3] = {0, 0, 0};
    if (j > 0) /* toward point j - 1: the reverse of segment j - 1's direction */
      for (int k = 0; k < 3; ++k) f[k] += s->tension[j - 1] * -u[j - 1][k];
    if (j + 1 < n)
      for (int k = 0; k < 3; ++k) f[k] += s->tension[j] * u[j][k];
    for (int k = 0; k < 3; ++k) s->force[j][k] = f[k];
    /* the planar occupant takes the sagittal components; f[1] (lateral) is dropped */
    s->force_xz[j][0] = f[0];
    s->force_xz[j][1] = f[2];
    if (p->point[j].kind == OCC_BELT_BODY)
      power += f[0] * in->vel[j][0] + f[1] * in->vel[j][1] + f[2] * in->vel[j][2];
  }
  s->work += 0.5 * (power + s->power) * in->dt;
  s->power = power;
  double total = 0.0;
  for (size_t i = 0; i + 1 < n; ++i) total += s->rest[i];
  s->webbing_total = total;
  s->peak_shoulder = occ_max(s->peak_shoulder, s->tension[p->shoulder_segment]);
  s->peak_lap = occ_max(s->peak_lap, s->tension[p->lap_segment]);
  s->peak_payout = occ_max(s->peak_payout, s->retractor.spool_out);
  for (size_t i = 0; i + 1 < n; ++i)
    if (!isfinite(s->tension[i]))
      return occ_fail(err, OCC_ERR_DIVERGED, "belt segment %zu: tension not finite at t = %g s",
                      i + 1, in->t);
  return OCC_OK;
}

occ_status occ_belt_evaluate(const occ_belt_params *p, const occ_belt_state *s,
                             const occ_belt_input *in, occ_belt_state *out, occ_error *err) {
  *out = *s;
  return occ_belt_step(p, out, in, err);
}

double occ_belt_shoulder_force(const occ_belt_params *p, const occ_belt_state *s) {
  return s->tension[p->shoulder_segment];
}
double occ_belt_lap_force(const occ_belt_params *p, const occ_belt_state *s) {
  return s->tension[p->lap_segment];
}
double occ_belt_payout(const occ_belt_state *s) { return s->retractor.spool_out; }
double occ_belt_pull_in(const occ_belt_state *s) { return s->retractor.pt_pull_in; }
