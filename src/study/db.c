/* The design database: one SQLite file per study, with the study's definition and one row
 * per evaluation, each committed in its own transaction as it completes (WAL journal), so a
 * study killed at any instant keeps every completed evaluation. Schema in docs/studies.md. */
#include "study_internal.h"

#include <math.h>
#include <sqlite3.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

struct occ_study_db {
  sqlite3 *sql;
  sqlite3_stmt *insert;
  char path[1024];
  /* the quantity columns: objectives, then constraint quantities not already a column */
  size_t n_quantities;
  const char *quantity[OCC_STUDY_MAX_OBJECTIVES + OCC_STUDY_MAX_CONSTRAINTS];
  int constraint_column[OCC_STUDY_MAX_CONSTRAINTS]; /* quantity index of constraint j */
};

static occ_status sql_fail(occ_study_db *db, occ_error *err, const char *what) {
  return occ_fail(err, OCC_ERR_IO, "%s: %s: %s", db->path, what, sqlite3_errmsg(db->sql));
}

/* appends text to a growing buffer; false when it does not fit */
static bool append(char *buf, size_t size, size_t *len, const char *text) {
  size_t n = strlen(text);
  if (*len + n + 1 > size) return false;
  memcpy(buf + *len, text, n + 1);
  *len += n;
  return true;
}

/* "name" as an SQL identifier (names are checked to hold no quote) */
static bool append_ident(char *buf, size_t size, size_t *len, const char *name) {
  return append(buf, size, len, "\"") && append(buf, size, len, name) &&
         append(buf, size, len, "\"");
}

static void plan_columns(occ_study_db *db, const occ_study_problem *p) {
  db->n_quantities = 0;
  for (size_t k = 0; k < p->n_objectives; ++k) db->quantity[db->n_quantities++] = p->objectives[k].name;
  for (size_t j = 0; j < p->n_constraints; ++j) {
    int found = -1;
    for (size_t q = 0; q < db->n_quantities; ++q)
      if (strcmp(db->quantity[q], p->constraints[j].name) == 0) found = (int)q;
    if (found < 0) {
      found = (int)db->n_quantities;
      db->quantity[db->n_quantities++] = p->constraints[j].name;
    }
    db->constraint_column[j] = found;
  }
}

/* the belt solver's columns (occ_eval_result's belt_* counts, NULL without a belt; added to
 * an older database by add_belt_columns), in the order of every statement that names them */
static const char *const BELT_COLUMNS[] = {"belt_active_limit", "belt_unconverged",
                                           "belt_coupled_ok", "belt_coupled_failed"};
enum { NBELT_COLUMNS = sizeof BELT_COLUMNS / sizeof BELT_COLUMNS[0] };

/* the belt columns, each as sep NAME suffix */
static bool append_belt_columns(char *buf, size_t size, size_t *len, const char *sep,
                                const char *suffix) {
  bool ok = true;
  for (size_t k = 0; k < NBELT_COLUMNS && ok; ++k)
    ok = append(buf, size, len, sep) && append(buf, size, len, BELT_COLUMNS[k]) &&
         append(buf, size, len, suffix);
  return ok;
}

static occ_status exec(occ_study_db *db, const char *sql, occ_error *err) {
  char *msg = NULL;
  if (sqlite3_exec(db->sql, sql, NULL, NULL, &msg) != SQLITE_OK) {
    occ_status s = occ_fail(err, OCC_ERR_IO, "%s: %s", db->path, msg ? msg : "SQLite error");
    sqlite3_free(msg);
    return s;
  }
  return OCC_OK;
}

static occ_status create_tables(occ_study_db *db, const occ_study_problem *p,
                                const char *definition, occ_error *err) {
  char sql[16384];
  size_t len = 0;
  bool ok = append(sql, sizeof sql, &len,
                   "BEGIN;\n"
                   "CREATE TABLE study(key TEXT PRIMARY KEY, value TEXT NOT NULL);\n"
                   "CREATE TABLE evaluations(\n  id INTEGER PRIMARY KEY");
  for (size_t i = 0; i < p->n_vars && ok; ++i)
    ok = append(sql, sizeof sql, &len, ",\n  ") && append_ident(sql, sizeof sql, &len, p->vars[i].name) &&
         append(sql, sizeof sql, &len, " REAL NOT NULL");
  for (size_t q = 0; q < db->n_quantities && ok; ++q)
    ok = append(sql, sizeof sql, &len, ",\n  ") && append_ident(sql, sizeof sql, &len, db->quantity[q]) &&
         append(sql, sizeof sql, &len, " REAL");
  ok = ok && append(sql, sizeof sql, &len,
                    ",\n  violation REAL,\n"
                    "  status TEXT NOT NULL CHECK(status IN ('ok','failed','diverged')),\n"
                    "  message TEXT NOT NULL,\n  wall_time_s REAL NOT NULL,\n"
                    "  seed INTEGER NOT NULL,\n  method TEXT NOT NULL,\n"
                    "  generation INTEGER NOT NULL,\n  round INTEGER NOT NULL,\n"
                    "  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now'))");
  ok = ok && append_belt_columns(sql, sizeof sql, &len, ",\n  ", " INTEGER") &&
       append(sql, sizeof sql, &len, ");\n");
  if (!ok) return occ_fail(err, OCC_ERR_INVALID, "%s: too many columns for the study table", db->path);
  occ_status s = exec(db, sql, err);
  if (s != OCC_OK) return s;
  sqlite3_stmt *st = NULL;
  if (sqlite3_prepare_v2(db->sql,
                         "INSERT INTO study(key, value) VALUES ('definition', ?1), "
                         "('format', 'occusim-study-1'), "
                         "('created_at', strftime('%Y-%m-%dT%H:%M:%fZ','now'))",
                         -1, &st, NULL) != SQLITE_OK)
    return sql_fail(db, err, "preparing the study table");
  sqlite3_bind_text(st, 1, definition, -1, SQLITE_STATIC);
  int rc = sqlite3_step(st);
  sqlite3_finalize(st);
  if (rc != SQLITE_DONE) return sql_fail(db, err, "writing the study definition");
  return exec(db, "COMMIT;", err);
}

/* the first line where two definitions differ, for the message */
static void first_difference(const char *a, const char *b, char *out, size_t size) {
  while (*a && *b) {
    const char *ea = strchr(a, '\n'), *eb = strchr(b, '\n');
    size_t na = ea ? (size_t)(ea - a) : strlen(a), nb = eb ? (size_t)(eb - b) : strlen(b);
    if (na != nb || strncmp(a, b, na) != 0) {
      snprintf(out, size, "stored '%.*s', now '%.*s'", (int)na, a, (int)nb, b);
      return;
    }
    a += na + (ea ? 1 : 0);
    b += nb + (eb ? 1 : 0);
  }
  snprintf(out, size, "one definition is longer");
}

static double column_double(sqlite3_stmt *st, int c) {
  return sqlite3_column_type(st, c) == SQLITE_NULL ? NAN : sqlite3_column_double(st, c);
}

/* ", <variable>..., <quantity>...": the columns of a design, in the table's order */
static bool append_design_columns(char *sql, size_t size, size_t *len, const occ_study_db *db,
                                  const occ_study_problem *p) {
  bool ok = true;
  for (size_t i = 0; i < p->n_vars && ok; ++i)
    ok = append(sql, size, len, ", ") && append_ident(sql, size, len, p->vars[i].name);
  for (size_t q = 0; q < db->n_quantities && ok; ++q)
    ok = append(sql, size, len, ", ") && append_ident(sql, size, len, db->quantity[q]);
  return ok;
}

static occ_status load_rows(occ_study_db *db, const occ_study_problem *p, occ_study_record **loaded,
                            size_t *n_loaded, occ_error *err) {
  char sql[16384];
  size_t len = 0;
  bool ok = append(sql, sizeof sql, &len, "SELECT id");
  ok = ok && append_design_columns(sql, sizeof sql, &len, db, p);
  ok = ok && append(sql, sizeof sql, &len,
                    ", status, message, wall_time_s, method, generation, round");
  ok = ok && append_belt_columns(sql, sizeof sql, &len, ", ", "") &&
       append(sql, sizeof sql, &len, " FROM evaluations ORDER BY id");
  if (!ok) return occ_fail(err, OCC_ERR_INVALID, "%s: too many columns", db->path);
  sqlite3_stmt *st = NULL;
  if (sqlite3_prepare_v2(db->sql, sql, -1, &st, NULL) != SQLITE_OK)
    return sql_fail(db, err, "reading the evaluations");
  occ_study_record *rows = NULL;
  size_t n = 0, cap = 0;
  occ_status s = OCC_OK;
  int rc;
  while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
    sqlite3_int64 id = sqlite3_column_int64(st, 0);
    if (id < 1 || id > (sqlite3_int64)100000000) {
      s = occ_fail(err, OCC_ERR_PARSE, "%s: evaluation id %lld is out of range", db->path,
                   (long long)id);
      break;
    }
    if ((size_t)id > cap) {
      size_t ncap = cap ? cap : 64;
      while (ncap < (size_t)id) ncap *= 2;
      occ_study_record *grown = realloc(rows, ncap * sizeof *grown);
      if (!grown) {
        s = occ_fail(err, OCC_ERR_NOMEM, "%s: out of memory reading evaluations", db->path);
        break;
      }
      memset(grown + cap, 0, (ncap - cap) * sizeof *grown);
      rows = grown;
      cap = ncap;
    }
    occ_study_record *r = &rows[id - 1];
    r->id = id;
    int c = 1;
    for (size_t i = 0; i < p->n_vars; ++i) r->x[i] = column_double(st, c++);
    double q[OCC_STUDY_MAX_OBJECTIVES + OCC_STUDY_MAX_CONSTRAINTS];
    for (size_t k = 0; k < db->n_quantities; ++k) q[k] = column_double(st, c++);
    for (size_t k = 0; k < p->n_objectives; ++k) r->result.objectives[k] = q[k];
    for (size_t j = 0; j < p->n_constraints; ++j) r->result.constraints[j] = q[db->constraint_column[j]];
    const char *status = (const char *)sqlite3_column_text(st, c++);
    r->result.status = !status || strcmp(status, "ok") == 0 ? OCC_EVAL_OK
                       : strcmp(status, "diverged") == 0    ? OCC_EVAL_DIVERGED
                                                            : OCC_EVAL_FAILED;
    const char *message = (const char *)sqlite3_column_text(st, c++);
    snprintf(r->result.message, sizeof r->result.message, "%s", message ? message : "");
    r->result.wall_time_s = column_double(st, c++);
    const char *method = (const char *)sqlite3_column_text(st, c++);
    if (!method || !occ_study_method_parse(method, &r->method)) r->method = OCC_METHOD_SOBOL;
    r->generation = sqlite3_column_int(st, c++);
    r->round = sqlite3_column_int(st, c++);
    r->result.has_belt_solver = sqlite3_column_type(st, c) != SQLITE_NULL;
    long *belt[NBELT_COLUMNS] = {&r->result.belt_active_limit, &r->result.belt_unconverged,
                                 &r->result.belt_coupled_ok, &r->result.belt_coupled_failed};
    for (size_t k = 0; k < NBELT_COLUMNS; ++k) *belt[k] = (long)sqlite3_column_int64(st, c++);
    if ((size_t)id > n) n = (size_t)id;
  }
  if (s == OCC_OK && rc != SQLITE_DONE) s = sql_fail(db, err, "reading the evaluations");
  sqlite3_finalize(st);
  if (s != OCC_OK) {
    free(rows);
    return s;
  }
  *loaded = rows;
  *n_loaded = n;
  return OCC_OK;
}

/* a database written before the belt solver's columns (session 5) gets them, NULL in its rows */
static occ_status add_belt_columns(occ_study_db *db, occ_error *err) {
  sqlite3_stmt *st = NULL;
  char sql[1024];
  snprintf(sql, sizeof sql, "SELECT count(*) FROM pragma_table_info('evaluations') WHERE name='%s'",
           BELT_COLUMNS[0]);
  if (sqlite3_prepare_v2(db->sql, sql, -1, &st, NULL) != SQLITE_OK)
    return sql_fail(db, err, "reading the evaluations' columns");
  bool have = sqlite3_step(st) == SQLITE_ROW && sqlite3_column_int(st, 0) > 0;
  sqlite3_finalize(st);
  if (have) return OCC_OK;
  size_t len = 0;
  bool ok = append(sql, sizeof sql, &len, "BEGIN;") &&
            append_belt_columns(sql, sizeof sql, &len, "\nALTER TABLE evaluations ADD COLUMN ",
                                " INTEGER;") &&
            append(sql, sizeof sql, &len, "\nCOMMIT;");
  if (!ok) return occ_fail(err, OCC_ERR_INTERNAL, "%s: adding the belt columns", db->path);
  return exec(db, sql, err);
}

static occ_status prepare_insert(occ_study_db *db, const occ_study_problem *p, occ_error *err) {
  char sql[16384];
  size_t len = 0;
  bool ok = append(sql, sizeof sql, &len, "INSERT INTO evaluations(id");
  size_t ncols = 1 + p->n_vars + db->n_quantities + 9 + NBELT_COLUMNS;
  ok = ok && append_design_columns(sql, sizeof sql, &len, db, p);
  ok = ok && append(sql, sizeof sql, &len,
                    ", violation, status, message, wall_time_s, seed, method, generation, round");
  ok = ok && append_belt_columns(sql, sizeof sql, &len, ", ", "") &&
       append(sql, sizeof sql, &len, ") VALUES (?");
  for (size_t c = 1; c + 1 < ncols && ok; ++c) ok = append(sql, sizeof sql, &len, ", ?");
  ok = ok && append(sql, sizeof sql, &len, ")");
  if (!ok) return occ_fail(err, OCC_ERR_INVALID, "%s: too many columns", db->path);
  if (sqlite3_prepare_v2(db->sql, sql, -1, &db->insert, NULL) != SQLITE_OK)
    return sql_fail(db, err, "preparing the insert");
  return OCC_OK;
}

occ_status occ_study_db_open(const char *path, const occ_study_problem *p, const char *definition,
                             bool resume, occ_study_db **out, occ_study_record **loaded,
                             size_t *n_loaded, occ_error *err) {
  *out = NULL;
  *loaded = NULL;
  *n_loaded = 0;
  occ_study_db *db = calloc(1, sizeof *db);
  if (!db) return occ_fail(err, OCC_ERR_NOMEM, "%s: out of memory", path);
  snprintf(db->path, sizeof db->path, "%s", path);
  plan_columns(db, p);
  occ_status s = OCC_OK;
  /* a path that cannot be a database is the user's input at fault (OCC_ERR_INVALID, exit 2);
   * a failure later, while the study writes, is not (OCC_ERR_IO) */
  struct stat info;
  if (stat(path, &info) == 0 && !S_ISREG(info.st_mode)) {
    s = occ_fail(err, OCC_ERR_INVALID, "%s: cannot be the study database: %s", path,
                 S_ISDIR(info.st_mode) ? "it is a folder" : "it is not a regular file");
    goto fail;
  }
  if (sqlite3_open_v2(path, &db->sql, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, NULL) !=
      SQLITE_OK) {
    s = occ_fail(err, OCC_ERR_INVALID, "%s: cannot open the study database: %s", path,
                 db->sql ? sqlite3_errmsg(db->sql) : "out of memory");
    goto fail;
  }
  sqlite3_busy_timeout(db->sql, 10000);
  /* WAL: a commit is one append to the log; synchronous=NORMAL keeps every committed
   * transaction through a killed process (not through a power cut; see docs/studies.md).
   * This is the first statement that reads the file: a file that is not SQLite fails here. */
  {
    char *msg = NULL;
    int rc = sqlite3_exec(db->sql, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;", NULL,
                          NULL, &msg);
    if (rc != SQLITE_OK) {
      bool bad_file = rc == SQLITE_NOTADB || rc == SQLITE_CORRUPT || rc == SQLITE_CANTOPEN ||
                      rc == SQLITE_READONLY || rc == SQLITE_PERM;
      s = occ_fail(err, bad_file ? OCC_ERR_INVALID : OCC_ERR_IO,
                   bad_file ? "%s: not an SQLite study database (%s)" : "%s: %s", path,
                   msg ? msg : sqlite3_errstr(rc));
      sqlite3_free(msg);
      goto fail;
    }
  }
  sqlite3_stmt *st = NULL;
  bool exists = false;
  if (sqlite3_prepare_v2(db->sql, "SELECT count(*) FROM sqlite_master WHERE name='study'", -1,
                         &st, NULL) != SQLITE_OK) {
    s = occ_fail(err, OCC_ERR_IO, "%s: not an SQLite study database: %s", path,
                 sqlite3_errmsg(db->sql));
    goto fail;
  }
  if (sqlite3_step(st) == SQLITE_ROW) exists = sqlite3_column_int(st, 0) > 0;
  sqlite3_finalize(st);
  if (exists && !resume) {
    s = occ_fail(err, OCC_ERR_INVALID,
                 "%s already holds a study: pass --resume to continue it, or use another --db",
                 path);
    goto fail;
  }
  if (exists) {
    if (sqlite3_prepare_v2(db->sql, "SELECT value FROM study WHERE key='definition'", -1, &st,
                           NULL) != SQLITE_OK) {
      s = sql_fail(db, err, "reading the study definition");
      goto fail;
    }
    const unsigned char *stored = sqlite3_step(st) == SQLITE_ROW ? sqlite3_column_text(st, 0) : NULL;
    if (!stored || strcmp((const char *)stored, definition) != 0) {
      char diff[400];
      first_difference(stored ? (const char *)stored : "", definition, diff, sizeof diff);
      s = occ_fail(err, OCC_ERR_INVALID, "%s holds a different study, cannot resume (%s)", path,
                   diff);
      sqlite3_finalize(st);
      goto fail;
    }
    sqlite3_finalize(st);
    if ((s = add_belt_columns(db, err)) != OCC_OK) goto fail;
    if ((s = load_rows(db, p, loaded, n_loaded, err)) != OCC_OK) goto fail;
  } else if ((s = create_tables(db, p, definition, err)) != OCC_OK) {
    goto fail;
  }
  if ((s = prepare_insert(db, p, err)) != OCC_OK) goto fail;
  *out = db;
  return OCC_OK;
fail:
  free(*loaded);
  *loaded = NULL;
  *n_loaded = 0;
  occ_study_db_close(db);
  return s;
}

occ_status occ_study_db_insert(occ_study_db *db, const occ_study_problem *p,
                               const occ_study_record *r, uint64_t seed, occ_error *err) {
  sqlite3_stmt *st = db->insert;
  sqlite3_reset(st);
  sqlite3_clear_bindings(st);
  int c = 1;
  sqlite3_bind_int64(st, c++, r->id);
  for (size_t i = 0; i < p->n_vars; ++i) sqlite3_bind_double(st, c++, r->x[i]);
  double q[OCC_STUDY_MAX_OBJECTIVES + OCC_STUDY_MAX_CONSTRAINTS];
  for (size_t k = 0; k < db->n_quantities; ++k) q[k] = NAN;
  for (size_t k = 0; k < p->n_objectives; ++k) q[k] = r->result.objectives[k];
  for (size_t j = 0; j < p->n_constraints; ++j) q[db->constraint_column[j]] = r->result.constraints[j];
  for (size_t k = 0; k < db->n_quantities; ++k) {
    if (isfinite(q[k])) sqlite3_bind_double(st, c++, q[k]);
    else sqlite3_bind_null(st, c++);
  }
  if (isfinite(r->violation)) sqlite3_bind_double(st, c++, r->violation);
  else sqlite3_bind_null(st, c++);
  sqlite3_bind_text(st, c++, occ_eval_status_name(r->result.status), -1, SQLITE_STATIC);
  sqlite3_bind_text(st, c++, r->result.message, -1, SQLITE_TRANSIENT);
  sqlite3_bind_double(st, c++, r->result.wall_time_s);
  sqlite3_bind_int64(st, c++, (sqlite3_int64)seed);
  sqlite3_bind_text(st, c++, occ_study_method_name(r->method), -1, SQLITE_STATIC);
  sqlite3_bind_int(st, c++, r->generation);
  sqlite3_bind_int(st, c++, r->round);
  const long belt[NBELT_COLUMNS] = {r->result.belt_active_limit, r->result.belt_unconverged,
                                    r->result.belt_coupled_ok, r->result.belt_coupled_failed};
  for (size_t k = 0; k < NBELT_COLUMNS; ++k) {
    if (r->result.has_belt_solver) sqlite3_bind_int64(st, c++, (sqlite3_int64)belt[k]);
    else sqlite3_bind_null(st, c++);
  }
  int rc = sqlite3_step(st);
  sqlite3_reset(st);
  if (rc != SQLITE_DONE) return sql_fail(db, err, "storing an evaluation");
  return OCC_OK;
}

void occ_study_db_close(occ_study_db *db) {
  if (!db) return;
  sqlite3_finalize(db->insert);
  if (db->sql) sqlite3_close(db->sql);
  free(db);
}
