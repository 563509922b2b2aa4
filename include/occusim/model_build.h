/* A model description turned into the engine's model, with its contacts as one force element
 * and its sensors as named channels.
 *
 * occ_model_build maps the description's drawing frame (x forward, y up) to the engine's
 * SAE J211 frame (x forward, z down): z = -y, angles unchanged. The contact element evaluates
 * every ellipse-surface pair of the description (include/occusim/contact.h) at every
 * right-hand-side evaluation and keeps the hysteresis history, committed after accepted steps.
 * Channels are the description's sensors, each one engine sensor output times a scale, minus
 * the initial value for position sensors. */
#ifndef OCCUSIM_MODEL_BUILD_H
#define OCCUSIM_MODEL_BUILD_H

#include "occusim/contact.h"
#include "occusim/mechanics.h"
#include "occusim/model_file.h"
#include "occusim/status.h"

typedef struct occ_model {
  occ_model_desc desc;      /* a copy of the description (owned) */
  occ_mbd_model *mbd;       /* the engine's model (owned) */
  int *body_index;          /* (desc.nbodies) engine body of each description body */
  int *sensor_index;        /* (desc.nsensors) engine sensor of each description sensor */
  int *sensor_output;       /* (desc.nsensors) which of its outputs (0, 1, 2), -1 resultant */
  /* what occ_model_channels reads of each description sensor, packed at the build (session
   * 5) */
  int *chan_adr;            /* (desc.nsensors) its output's first value in sensordata */
  double *chan_scale;       /* (desc.nsensors) its scale */
  unsigned char *chan_rel;  /* (desc.nsensors) 1: a position or coordinate (origin subtracted) */
} occ_model;

/* builds the engine model of d (checked first) with the vehicle pulse (may be NULL) */
occ_status occ_model_build(const occ_model_desc *d, const occ_mbd_pulse_spec *pulse,
                           occ_model *out, occ_error *err);
void occ_model_free(occ_model *m);

/* the contact force element of one run: embed-first, attach with occ_mbd_state_add_force.
 * It belongs to one state (its histories are that run's; its cached geometry is keyed on the
 * state and its kinematics epoch, occ_mbd_kinematics_epoch): a run with another state
 * initializes an element of its own */
typedef struct occ_contact_element {
  occ_mbd_force base;                 /* must be first */
  const occ_model *model;
  occ_contact_history *history;       /* (desc.ncontacts) committed histories */
  double *force;                      /* (desc.ncontacts) N, last normal force of each pair */
  double *depth;                      /* (desc.ncontacts) m, last penetration of each pair */
  double *ellipse_cs;                 /* (2 desc.nellipses) cos, sin of each ellipse's angle in
                                         its body (computed once at init) */
  struct occ_contact_work *work;      /* the poses and pair geometries of the last evaluated
                                         kinematics (scratch of the run, src/occupant) */
} occ_contact_element;

occ_status occ_contact_element_init(occ_contact_element *e, const occ_model *m, occ_error *err);
void occ_contact_element_free(occ_contact_element *e);

/* pose of ellipse k in the drawing frame for the state's current kinematics */
void occ_model_ellipse_pose(const occ_model *m, const occ_mbd_state *s, size_t k,
                            occ_ellipse_pose *out);

/* the channel values (desc.nsensors) after occ_mbd_sensors; origin (may be NULL) holds the
 * values of position channels at the start, subtracted */
void occ_model_channels(const occ_model *m, const occ_mbd_state *s, const double *origin,
                        double *values);

/* surface k in the drawing frame for the state (moved with its body when it has one) */
void occ_model_surface_world(const occ_model *m, const occ_mbd_state *s, size_t k, occ_surface *out);

/* a point of a description body in the drawing frame (x forward, y up) */
void occ_model_point(const occ_model *m, const occ_mbd_state *s, int desc_body,
                     const double local[2], double out[2]);

/* draws the model at the coordinates q (nv; NULL: the initial ones) into an SVG file: body
 * ellipses, the skeleton (joint to joint) and the vehicle surfaces, to scale (PLplot through
 * include/occusim/plot.h) */
occ_status occ_model_draw_svg(const occ_model *m, const double *q, const char *title,
                              const char *path, occ_error *err);

#endif
