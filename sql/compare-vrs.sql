-- compare-vrs.sql: what the two VRS approaches found, per flight, side by
-- side, as the paper compares them (plain SQL over table event; run
-- sql/detect-events.sql first).
--
--   sqlite3 -header -column flights.db < sql/compare-vrs.sql
--
-- 'vrs' is the model (inside Johnson's region scaled by vh), 'vrs_rule' the
-- traditional rule (descent below 30 kt with torque). First one line per
-- flight: how many encounters each found, how many both found, how many only
-- one; then every event with its counterpart (view vrs_comparison).
SELECT name AS flight,
       count(DISTINCT vrs_start) AS model_events,
       count(DISTINCT rule_start) AS rule_events,
       count(DISTINCT CASE WHEN found_by = 'both' THEN vrs_start END) AS model_events_rule_also,
       sum(found_by = 'model only') AS model_only,
       sum(found_by = 'rule only') AS rule_only
FROM vrs_comparison GROUP BY flight ORDER BY name;

SELECT name AS flight, found_by, vrs_start, vrs_end, vrs_level, round(vrs_peak, 3) AS vrs_peak_vh,
       rule_start, rule_end, rule_level, round(rule_peak * 60 / 0.3048) AS rule_peak_fpm
FROM vrs_comparison ORDER BY name, coalesce(vrs_start, rule_start), rule_start;
