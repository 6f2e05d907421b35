/*
** pilot.h: a simple attitude-hold pilot for scripted flights.
**
** With a pilot, a control schedule's longitudinal, lateral and pedal
** columns are commands of pitch, roll and heading [deg] instead of control
** positions; the pilot moves the cyclic and pedal from their trim positions
** by proportional-integral-derivative laws on the attitude errors e and
** the body rates (the integrals are 3 extra states of the model):
**   lon = lon_trim + k_theta e_theta + i_theta int(e_theta) + k_q q
**   lat = lat_trim - k_phi e_phi - i_phi int(e_phi) - k_p p
**   ped = ped_trim - k_psi e_psi - i_psi int(e_psi) - k_r r
** (controls in % of travel, angles in rad). The collective stays as
** scheduled (open loop: a VRS entry develops as it would for a pilot who
** holds the collective). No position hold: a pilot's attitude loop only
** (named in the README), for example flights.
*/
#ifndef HFDM_PILOT_H
#define HFDM_PILOT_H

typedef struct {
    double trim[4];                  /* control positions at the trim [%] */
    double k_theta, k_q;             /* [% / rad], [% / (rad/s)] */
    double k_phi, k_p;
    double k_psi, k_r;
    double i_theta, i_phi, i_psi;    /* integral gains [% / (rad s)] */
    double limit;                    /* |control| bound for lon, lat, ped [%] */
} pilot_params;

/* Gains for the Bo105-class helicopter (natural frequencies near 2, 2 and
** 1 rad/s in pitch, roll and yaw, damping about 0.7) around trim. */
void pilot_default(pilot_params *p, const double trim[4]);

#define PILOT_NSTATES 3   /* integrals of the pitch, roll and heading errors */

/* Control positions [%] from the scheduled commands sched (coll [%], pitch,
** roll, heading [deg]), the rigid-body states y (rigidbody.h layout) and
** the pilot's integrator states integ[3]; derivatives of those in dinteg
** (may be NULL). */
void pilot_controls(const pilot_params *p, const double *y, const double *integ,
                    const double sched[4], double out[4], double *dinteg);

#endif
