-- rollover_bo105.sql: the shipped Bo105 boundary (lut/rollover/bo105.sql, made
-- by hfdm-sweep with the flight model) against the paper's findings (Figs.
-- 12 and 15): neutral controls are safe, time to the critical condition falls
-- as the cyclic step grows, large steps leave little time, the safe region shrinks as collective rises, and the
-- escape gradient points back toward the trim point.
.read sql/rollover.sql
.read lut/rollover/bo105.sql
SELECT 'the shipped boundary is complete', (SELECT count(*) FROM rollover_boundary WHERE status = 'ok') = (SELECT points_total FROM rollover_sweep WHERE sweep = 'bo105');
SELECT 'neutral controls reach no limit at any collective', rollover_ttc(0, 0, 25) = 10 AND rollover_ttc(0, 0, 30) = 10 AND rollover_ttc(0, 0, 35) = 10 AND rollover_cause(0, 0, 30) = 'none';
SELECT 'ttc falls as the cyclic step grows', rollover_ttc(150, 0, 30) < rollover_ttc(90, 0, 30) AND rollover_ttc(90, 0, 30) < rollover_ttc(45, 0, 30) AND rollover_ttc(45, 0, 30) < 10;
SELECT 'large pedal steps leave under a second either way', rollover_ttc(0, -150, 30) < 1 AND rollover_ttc(0, 150, 30) < 1 AND rollover_ttc(0, 150, 30) < rollover_ttc(0, 90, 30);
SELECT 'the safe region shrinks as collective rises (Fig. 15)', (SELECT count(*) FROM rollover_boundary WHERE coll = 25 AND cause = 'none') > (SELECT count(*) FROM rollover_boundary WHERE coll = 30 AND cause = 'none') AND (SELECT count(*) FROM rollover_boundary WHERE coll = 30 AND cause = 'none') > (SELECT count(*) FROM rollover_boundary WHERE coll = 35 AND cause = 'none');
SELECT 'large cyclic steps roll the vehicle over', rollover_cause(150, 0, 30) IN ('roll_angle', 'roll_rate') AND rollover_cause(-150, 0, 30) IN ('roll_angle', 'roll_rate');
SELECT 'large pedal steps end in yawing or rolling', rollover_cause(0, 150, 30) IN ('yaw_rate', 'roll_rate', 'roll_angle') AND rollover_cause(0, -150, 30) IN ('yaw_rate', 'roll_rate', 'roll_angle');
SELECT 'the escape gradient points back toward trim', rollover_escape_cyc(60, 0, 30) < 0 AND rollover_escape_cyc(-60, 0, 30) > 0 AND rollover_escape_ped(0, -75, 30) > 0;
