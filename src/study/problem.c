/* The study problem: design variables, objectives and constraints parsed from their
 * command-line texts, the names of methods, and Deb's constrained-domination rule. */
#include "occusim/study.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* columns the database uses itself; a variable or quantity cannot take these names */
static const char *const reserved_names[] = {"id",     "status",    "message", "wall_time_s",
                                             "seed",   "method",    "generation", "round",
                                             "violation", "created_at",
                                             "belt_active_limit", "belt_unconverged",
                                             "belt_coupled_ok", "belt_coupled_failed"};

static bool name_is_reserved(const char *name) {
  for (size_t i = 0; i < sizeof reserved_names / sizeof reserved_names[0]; ++i)
    if (strcmp(reserved_names[i], name) == 0) return true;
  return false;
}

/* copies text[0..len) without surrounding blanks into out; false when empty or too long */
static bool copy_trimmed(char *out, size_t size, const char *text, size_t len) {
  while (len > 0 && isspace((unsigned char)text[0])) ++text, --len;
  while (len > 0 && isspace((unsigned char)text[len - 1])) --len;
  if (len == 0 || len >= size) return false;
  memcpy(out, text, len);
  out[len] = '\0';
  return true;
}

/* a finite number filling the whole (trimmed) text */
static bool parse_number(const char *text, double *out) {
  char buf[128];
  if (!copy_trimmed(buf, sizeof buf, text, strlen(text))) return false;
  char *end = NULL;
  double v = strtod(buf, &end);
  if (end == buf || *end != '\0' || !isfinite(v)) return false;
  *out = v;
  return true;
}

static bool var_exists(const occ_study_problem *p, const char *name) {
  for (size_t i = 0; i < p->n_vars; ++i)
    if (strcmp(p->vars[i].name, name) == 0) return true;
  return false;
}

occ_status occ_study_add_var(occ_study_problem *p, const char *name, double lo, double hi,
                             occ_error *err) {
  if (p->n_vars >= OCC_STUDY_MAX_VARS)
    return occ_fail(err, OCC_ERR_INVALID, "variable '%s': more than %d variables", name,
                    OCC_STUDY_MAX_VARS);
  if (!name[0] || strlen(name) >= OCC_STUDY_NAME_SIZE)
    return occ_fail(err, OCC_ERR_INVALID, "variable '%s': name empty or longer than %d characters",
                    name, OCC_STUDY_NAME_SIZE - 1);
  if (!isfinite(lo) || !isfinite(hi))
    return occ_fail(err, OCC_ERR_INVALID, "variable '%s': bounds must be finite numbers", name);
  if (!(lo < hi))
    return occ_fail(err, OCC_ERR_INVALID, "variable '%s': lower bound %g is not below upper bound %g",
                    name, lo, hi);
  if (var_exists(p, name))
    return occ_fail(err, OCC_ERR_INVALID, "variable '%s' is given twice", name);
  occ_study_var *v = &p->vars[p->n_vars++];
  snprintf(v->name, sizeof v->name, "%s", name);
  v->lo = lo;
  v->hi = hi;
  return OCC_OK;
}

occ_status occ_study_parse_var(occ_study_problem *p, const char *text, occ_error *err) {
  const char *eq = strchr(text, '=');
  const char *colon = eq ? strchr(eq + 1, ':') : NULL;
  char name[OCC_STUDY_NAME_SIZE], lo_text[128], hi_text[128];
  if (!eq || !colon)
    return occ_fail(err, OCC_ERR_PARSE, "variable '%s': expected KEY=LO:HI", text);
  if (!copy_trimmed(name, sizeof name, text, (size_t)(eq - text)))
    return occ_fail(err, OCC_ERR_PARSE, "variable '%s': empty or too long a key", text);
  double lo = 0.0, hi = 0.0;
  if (!copy_trimmed(lo_text, sizeof lo_text, eq + 1, (size_t)(colon - eq - 1)) ||
      !parse_number(lo_text, &lo))
    return occ_fail(err, OCC_ERR_PARSE, "variable '%s': lower bound is not a finite number", text);
  if (!copy_trimmed(hi_text, sizeof hi_text, colon + 1, strlen(colon + 1)) ||
      !parse_number(hi_text, &hi))
    return occ_fail(err, OCC_ERR_PARSE, "variable '%s': upper bound is not a finite number", text);
  return occ_study_add_var(p, name, lo, hi, err);
}

occ_status occ_study_parse_objective(occ_study_problem *p, const char *text, occ_error *err) {
  bool minimize = true;
  const char *name = text;
  if (strncmp(text, "min:", 4) == 0) name = text + 4;
  else if (strncmp(text, "max:", 4) == 0) {
    name = text + 4;
    minimize = false;
  }
  if (p->n_objectives >= OCC_STUDY_MAX_OBJECTIVES)
    return occ_fail(err, OCC_ERR_INVALID, "objective '%s': more than %d objectives", text,
                    OCC_STUDY_MAX_OBJECTIVES);
  occ_study_objective *o = &p->objectives[p->n_objectives];
  if (!copy_trimmed(o->name, sizeof o->name, name, strlen(name)))
    return occ_fail(err, OCC_ERR_PARSE, "objective '%s': empty or too long a name", text);
  for (size_t i = 0; i < p->n_objectives; ++i)
    if (strcmp(p->objectives[i].name, o->name) == 0)
      return occ_fail(err, OCC_ERR_INVALID, "objective '%s' is given twice", o->name);
  o->minimize = minimize;
  p->n_objectives++;
  return OCC_OK;
}

occ_status occ_study_parse_constraint(occ_study_problem *p, const char *text, occ_error *err) {
  if (p->n_constraints >= OCC_STUDY_MAX_CONSTRAINTS)
    return occ_fail(err, OCC_ERR_INVALID, "constraint '%s': more than %d constraints", text,
                    OCC_STUDY_MAX_CONSTRAINTS);
  const char *op = strstr(text, "<=");
  occ_study_constraint_kind kind = OCC_CONSTRAINT_LE;
  if (!op) {
    op = strstr(text, ">=");
    kind = OCC_CONSTRAINT_GE;
  }
  if (!op)
    return occ_fail(err, OCC_ERR_PARSE, "constraint '%s': expected NAME<=VALUE or NAME>=VALUE",
                    text);
  occ_study_constraint *c = &p->constraints[p->n_constraints];
  if (!copy_trimmed(c->name, sizeof c->name, text, (size_t)(op - text)))
    return occ_fail(err, OCC_ERR_PARSE, "constraint '%s': empty or too long a name", text);
  if (!parse_number(op + 2, &c->bound))
    return occ_fail(err, OCC_ERR_PARSE, "constraint '%s': '%s' is not a finite number", text,
                    op + 2);
  c->kind = kind;
  p->n_constraints++;
  return OCC_OK;
}

/* a name usable as a quoted SQL column and a CSV header: printable, no comma or quote */
static bool name_is_plain(const char *name) {
  for (const char *s = name; *s; ++s)
    if (!isgraph((unsigned char)*s) || *s == ',' || *s == '"') return false;
  return name[0] != '\0';
}

occ_status occ_study_check(const occ_study_problem *p, occ_error *err) {
  if (p->n_vars == 0)
    return occ_fail(err, OCC_ERR_INVALID, "the study has no design variable (give --var KEY=LO:HI)");
  if (p->n_objectives == 0)
    return occ_fail(err, OCC_ERR_INVALID, "the study has no objective (give --objective NAME)");
  for (size_t i = 0; i < p->n_vars; ++i) {
    const occ_study_var *v = &p->vars[i];
    if (!name_is_plain(v->name) || name_is_reserved(v->name))
      return occ_fail(err, OCC_ERR_INVALID,
                      "variable '%s': a name may not contain blanks, commas or quotes, nor be one "
                      "of the database's own columns",
                      v->name);
    if (!isfinite(v->lo) || !isfinite(v->hi) || !(v->lo < v->hi))
      return occ_fail(err, OCC_ERR_INVALID, "variable '%s': bounds [%g, %g] are not a range",
                      v->name, v->lo, v->hi);
  }
  for (size_t i = 0; i < p->n_objectives + p->n_constraints; ++i) {
    const char *name = i < p->n_objectives ? p->objectives[i].name
                                           : p->constraints[i - p->n_objectives].name;
    if (!name_is_plain(name) || name_is_reserved(name))
      return occ_fail(err, OCC_ERR_INVALID,
                      "quantity '%s': a name may not contain blanks, commas or quotes, nor be one "
                      "of the database's own columns",
                      name);
    if (var_exists(p, name))
      return occ_fail(err, OCC_ERR_INVALID, "quantity '%s' has the name of a design variable",
                      name);
  }
  return OCC_OK;
}

const char *occ_study_method_name(occ_study_method m) {
  switch (m) {
  case OCC_METHOD_SOBOL: return "sobol";
  case OCC_METHOD_GA: return "ga";
  case OCC_METHOD_DIRECT: return "direct";
  case OCC_METHOD_COMBINED: return "sobol+ga+direct";
  }
  return "unknown";
}

bool occ_study_method_parse(const char *name, occ_study_method *out) {
  for (int m = OCC_METHOD_SOBOL; m <= OCC_METHOD_COMBINED; ++m)
    if (strcmp(name, occ_study_method_name((occ_study_method)m)) == 0) {
      *out = (occ_study_method)m;
      return true;
    }
  return false;
}

const char *occ_direct_algorithm_name(occ_direct_algorithm a) {
  switch (a) {
  case OCC_DIRECT_NELDERMEAD: return "neldermead";
  case OCC_DIRECT_BOBYQA: return "bobyqa";
  case OCC_DIRECT_COBYLA: return "cobyla";
  case OCC_DIRECT_SBPLX: return "sbplx";
  }
  return "unknown";
}

bool occ_direct_algorithm_parse(const char *name, occ_direct_algorithm *out) {
  for (int a = OCC_DIRECT_NELDERMEAD; a <= OCC_DIRECT_SBPLX; ++a)
    if (strcmp(name, occ_direct_algorithm_name((occ_direct_algorithm)a)) == 0) {
      *out = (occ_direct_algorithm)a;
      return true;
    }
  return false;
}

const char *occ_eval_status_name(occ_eval_status s) {
  switch (s) {
  case OCC_EVAL_OK: return "ok";
  case OCC_EVAL_FAILED: return "failed";
  case OCC_EVAL_DIVERGED: return "diverged";
  }
  return "unknown";
}

/* Constrained domination (Deb 2000, Comput. Methods Appl. Mech. Eng. 186:311; the rule of
 * NSGA-II, Deb et al. 2002, IEEE TEC 6(2):182, section V): a feasible design dominates an
 * infeasible one; of two infeasible designs the one with the smaller total violation
 * dominates; of two feasible designs, a dominates b when it is no worse in every objective
 * and better in one. Failed evaluations carry an infinite violation. */
bool occ_study_dominates(const occ_study_problem *p, const occ_study_record *a,
                         const occ_study_record *b) {
  double va = a->violation, vb = b->violation;
  if (va == 0.0 && vb > 0.0) return true;
  if (va > 0.0 && vb == 0.0) return false;
  if (va > 0.0 && vb > 0.0) return va < vb;
  bool better = false;
  for (size_t k = 0; k < p->n_objectives; ++k) {
    double s = p->objectives[k].minimize ? 1.0 : -1.0;
    double fa = s * a->result.objectives[k], fb = s * b->result.objectives[k];
    if (fa > fb) return false;
    if (fa < fb) better = true;
  }
  return better;
}
