-- rollover_bo105.sql: the shipped Bo105 boundary (lut/rollover/bo105.sql, made
-- by hfdm-sweep with the flight model in ground taxi) against the paper's
-- findings (Figs. 12 and 15): neutral controls are safe, time to the critical
-- condition falls as the cyclic step grows, large steps roll or yaw the
-- vehicle over within a second or two, the region with 5 s or more shrinks as
-- collective rises, and the escape gradient points back toward the trim point.
.read sql/rollover.sql
.read lut/rollover/bo105.sql
CREATE TEMP TABLE probe AS SELECT c.value AS c, p.value AS p, k.value AS k
    FROM generate_series(-150, 150, 3) c, generate_series(-150, 150, 3) p, generate_series(30, 36, 3) k;
SELECT 'the shipped boundary is complete', (SELECT count(*) FROM rollover_boundary WHERE status = 'ok') = (SELECT points_total FROM rollover_sweep WHERE sweep = 'bo105');
SELECT 'it is a ground taxi at 3 m/s', (SELECT taxi_speed_mps FROM rollover_sweep) = 3;
SELECT 'neutral controls reach no limit at any collective', rollover_ttc(0, 0, 30) = 10 AND rollover_ttc(0, 0, 33) = 10 AND rollover_ttc(0, 0, 36) = 10 AND rollover_cause(0, 0, 33) = 'none';
SELECT 'ttc falls as the cyclic step grows', rollover_ttc(150, 0, 33) < rollover_ttc(90, 0, 33) AND rollover_ttc(90, 0, 33) < rollover_ttc(45, 0, 33) AND rollover_ttc(45, 0, 33) < 10;
SELECT 'large cyclic steps roll the vehicle over', rollover_cause(150, 0, 33) IN ('roll_angle', 'roll_rate') AND rollover_cause(-150, 0, 33) IN ('roll_angle', 'roll_rate') AND rollover_ttc(150, 0, 33) < 1;
SELECT 'large pedal steps yaw it within a second', rollover_cause(0, 150, 33) = 'yaw_rate' AND rollover_cause(0, -150, 33) = 'yaw_rate' AND rollover_ttc(0, 150, 33) < 1 AND rollover_ttc(0, -150, 33) < 1;
SELECT 'the 5 s region shrinks as collective rises (Fig. 15)', (SELECT sum(k = 30) > sum(k = 33) AND sum(k = 33) > sum(k = 36) AND sum(k = 36) > 0 FROM probe WHERE rollover_ttc(c, p, k) >= 5);
SELECT 'the escape gradient points back toward trim', rollover_escape_cyc(45, 0, 33) < 0 AND rollover_escape_cyc(-45, 0, 33) > 0 AND rollover_escape_ped(0, -45, 33) > 0;
