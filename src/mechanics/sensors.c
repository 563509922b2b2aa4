/* Sensors: positions, velocities, accelerometers, load cells (joint reactions), relative
 * displacements and joint channels, evaluated at output times (docs/mechanics.md). */
#include "mbd_internal.h"

#include <math.h>

/* v (vehicle axes) into axes turned by angle th from the vehicle's: R(th)^T v; cosine and
 * sine from the kinematics' occ_sincos (within 2^-52 of libm's, tests/mechanics/test_sincos.c;
 * session 4: libm's sincos was 3.6 % of the event) */
static void to_axes(double th, const double v[2], double out[2]) {
  double c, s;
  occ_sincos(th, &s, &c);
  out[0] = c * v[0] - s * v[1];
  out[1] = s * v[0] + c * v[1];
}

/* the same into the axes of sensor i on body b: a sensor aligned with its body (angle 0, th
 * the body angle) takes the cosine and sine the kinematics computed of that very angle */
static void to_sensor_axes(const occ_mbd_model *m, const occ_mbd_state *s, int i, int b,
                           const double v[2], double out[2]) {
  if (m->sensor_angle[i] != 0.0) {
    to_axes(s->xang[b] + m->sensor_angle[i], v, out);
    return;
  }
  double c = s->xcs[2 * b], sn = s->xcs[2 * b + 1];
  out[0] = c * v[0] - sn * v[1];
  out[1] = sn * v[0] + c * v[1];
}

void occ_mbd_reaction_bodies(const occ_mbd_model *m, unsigned char *react) {
  for (int i = 0; i < m->nbody; ++i) react[i] = 0;
  for (int i = 0; i < m->nsensor; ++i)
    if (m->sensor_type[i] == OCC_MBD_SENSOR_LOADCELL) react[m->sensor_body[i]] = 1;
  // parents come before their children (the builder's order, which the sweeps rely on)
  for (int i = 0; i < m->nbody; ++i) {
    int p = m->body_parent[i];
    if (p >= 0 && react[p]) react[i] = 1;
  }
}

occ_status occ_mbd_sensors(const occ_mbd_model *m, occ_mbd_state *s, occ_error *err) {
  // accelerations and loads at the current state (with the implicit step, the accelerations
  // of the step from it), then the joint reactions the load cells read
  occ_status st = occ_mbd_forward_output(m, s, err);
  if (st != OCC_OK) return st;
  /* the reactions of the load cells' bodies only (session 4: 11 of the built occupant's 22) */
  occ_mbd_reactions(m, s, s->internal->react);
  double av[2];
  occ_mbd_vehicle_acc(m, s, s->time, av);
  for (int i = 0; i < m->nsensor; ++i) {
    int b = m->sensor_body[i];
    const double *pl = m->sensor_point + 2 * i;
    double *out = s->sensordata + m->sensor_adr[i];
    double p[2], v[2], a[2];
    switch (m->sensor_type[i]) {
    case OCC_MBD_SENSOR_POSITION:
      mbd_point_position(s, b, pl, p);
      out[0] = p[0], out[1] = p[1], out[2] = s->xang[b];
      break;
    case OCC_MBD_SENSOR_VELOCITY:
      mbd_point_velocity(s, b, pl, v);
      out[0] = v[0], out[1] = v[1], out[2] = s->cvel[3 * b];
      break;
    case OCC_MBD_SENSOR_ACCELEROMETER: {
      // relative to the ground: relative to the vehicle plus the vehicle's acceleration;
      // a real accelerometer reads that minus gravity (specific force)
      // occ_mbd_point_acceleration written out with this output's vehicle acceleration av
      // (the same operations: one look-up of the pulse per output, not one per sensor)
      mbd_point_position(s, b, pl, p);
      mbd_point_velocity(s, b, pl, v);
      const double *ab = s->cacc + 3 * b, *vb = s->cvel + 3 * b;
      double ax = ab[1] + m->gravity[0] - av[0], az = ab[2] + m->gravity[1] - av[1];
      a[0] = ax + ab[0] * p[1] + vb[0] * v[1];
      a[1] = az - ab[0] * p[0] - vb[0] * v[0];
      a[0] += av[0], a[1] += av[1];
      if (m->sensor_gravity[i]) a[0] -= m->gravity[0], a[1] -= m->gravity[1];
      to_sensor_axes(m, s, i, b, a, out);
      out[2] = s->cacc[3 * b];
      break;
    }
    case OCC_MBD_SENSOR_LOADCELL: {
      // the wrench of the parent on the subtree of b, at the vehicle origin (My, Fx, Fz),
      // moved to the point: M_P = M_O - (p_z F_x - p_x F_z)
      const double *f = s->cfrc_joint + 3 * b;
      mbd_point_position(s, b, pl, p);
      double F[2] = {f[1], f[2]};
      to_sensor_axes(m, s, i, b, F, out);
      out[2] = f[0] - (p[1] * f[1] - p[0] * f[2]);
      break;
    }
    case OCC_MBD_SENSOR_DISPLACEMENT: {
      double p2[2], d[2];
      mbd_point_position(s, b, pl, p);
      int b2 = m->sensor_body2[i];
      if (b2 >= 0) {
        mbd_point_position(s, b2, m->sensor_point2 + 2 * i, p2);
      } else {
        p2[0] = m->sensor_point2[2 * i], p2[1] = m->sensor_point2[2 * i + 1];
      }
      d[0] = p2[0] - p[0], d[1] = p2[1] - p[1];
      to_sensor_axes(m, s, i, b, d, out);
      out[2] = hypot(d[0], d[1]);
      break;
    }
    case OCC_MBD_SENSOR_JOINT: {
      int k = m->jnt_dofadr[b] + m->sensor_dof[i];
      out[0] = s->q[k], out[1] = s->qd[k], out[2] = s->qfrc_passive[k];
      break;
    }
    default:
      out[0] = out[1] = out[2] = NAN;
    }
  }
  return OCC_OK;
}
