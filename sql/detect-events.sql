-- detect-events.sql: materializes table event from view event_detected.
--
--   sqlite3 flights.db -cmd '.load build/hfdm' < sql/detect-events.sql
--
-- Needs the extension (event_detected evaluates the VRS functions). Events not
-- yet reviewed are detected anew; reviewed ones keep their review and note and
-- are updated in place when still detected.
BEGIN;
DELETE FROM event WHERE review = 'new';
INSERT INTO event (flight, definition, level, t_start, t_end, samples, peak, t_peak, lat, lon)
SELECT flight, definition, level, t_start, t_end, samples, peak, t_peak, lat, lon
FROM event_detected WHERE true
ON CONFLICT (flight, definition, t_start) DO UPDATE SET
    level = excluded.level, t_end = excluded.t_end, samples = excluded.samples,
    peak = excluded.peak, t_peak = excluded.t_peak, lat = excluded.lat, lon = excluded.lon;
COMMIT;
