-- rollover_bo105.sql: the shipped Bo105 boundary (lut/rollover/bo105.sql, made
-- by hfdm-sweep with the flight model in ground taxi) against the paper's
-- findings (Figs. 12 and 15): holding the trim controls is safe, the time to
-- the critical condition falls as the cyclic step grows, large steps roll or
-- yaw the vehicle over (or break a skid free) within a second, the region with 5 s or more shrinks as
-- collective rises while its centre moves with the trim, and the escape
-- gradient points back toward the trim point.
.read sql/rollover.sql
.read lut/rollover/bo105.sql
CREATE TEMP TABLE probe AS SELECT c.value AS c, p.value AS p, k.value AS k
    FROM generate_series(-150, 150, 3) c, generate_series(-150, 150, 3) p, generate_series(30, 36, 3) k;
CREATE TEMP VIEW trim AS SELECT coll AS k, cyc AS c, ped AS p FROM rollover_trim WHERE sweep = 'bo105';
SELECT 'the shipped boundary is complete', (SELECT count(*) FROM rollover_boundary WHERE status = 'ok') = (SELECT points_total FROM rollover_sweep WHERE sweep = 'bo105');
SELECT 'it is a ground taxi at 3 m/s', (SELECT taxi_speed_mps FROM rollover_sweep) = 3;
SELECT 'every collective has its trim point', (SELECT count(*) FROM trim) = 3;
SELECT 'the trim point moves with collective', (SELECT max(p) - min(p) > 2 FROM trim);
SELECT 'holding the trim controls is safe', (SELECT count(*) FROM trim WHERE rollover_cause(c, p, k) = 'none' AND rollover_ttc(c, p, k) > 5) = 3;
SELECT 'ttc falls as the cyclic step grows', (SELECT count(*) FROM trim WHERE rollover_ttc(c + 45, p, k) > rollover_ttc(c + 90, p, k) AND rollover_ttc(c + 90, p, k) > rollover_ttc(150, p, k)) = 3;
SELECT 'large cyclic steps roll the vehicle over within a second', (SELECT count(*) FROM trim WHERE rollover_cause(150, p, k) IN ('roll_angle', 'roll_rate') AND rollover_cause(-150, p, k) IN ('roll_angle', 'roll_rate') AND rollover_ttc(150, p, k) < 1 AND rollover_ttc(-150, p, k) < 1) = 3;
SELECT 'large pedal steps yaw it (or break a skid free) within a second', (SELECT count(*) FROM trim WHERE rollover_cause(c, 150, k) IN ('yaw_rate', 'slide') AND rollover_cause(c, -150, k) IN ('yaw_rate', 'slide') AND rollover_ttc(c, 150, k) < 1 AND rollover_ttc(c, -150, k) < 1) = 3;
SELECT 'the 5 s region shrinks as collective rises (Fig. 15)', (SELECT sum(k = 30) > sum(k = 33) AND sum(k = 33) > sum(k = 36) AND sum(k = 36) > 0 FROM probe WHERE rollover_ttc(c, p, k) >= 5);
SELECT 'the escape gradient points back toward the trim point', (SELECT count(*) FROM trim WHERE rollover_escape_cyc(c + 20, p, k) < 0 AND rollover_escape_cyc(c - 20, p, k) > 0 AND rollover_escape_ped(c, p + 30, k) < 0 AND rollover_escape_ped(c, p - 30, k) > 0) = 3;
