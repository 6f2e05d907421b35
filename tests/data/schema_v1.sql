-- schema_v1.sql: sql/schema.sql as of version 1 (commit d778289), kept to test the upgrade (tests/sql/upgrade.sql).
-- schema.sql: the hfdm flight data schema (version 1).
--
--   sqlite3 flights.db < sql/schema.sql      (hfdm-import runs it itself)
--
-- Creates on an empty database and is harmless on an existing one: tables are
-- CREATE ... IF NOT EXISTS, the parameter list is upserted, views are dropped
-- and created again so that they always match this file. The version is kept
-- in PRAGMA user_version; a database of a newer version is refused (CHECK
-- constraint failed: hfdm_schema_newer_than_this_script). A later version that
-- changes a table adds its migration here, guarded by user_version.
--
-- Units: SI throughout (m, m/s, rad, rad/s, kg, K, s; ratios as plain numbers,
-- 1 = 100 %), except latitude and longitude in degrees (WGS 84), which is
-- what every map and KML reader expects. NULL is a masked or missing value.
--
-- Views marked [ext] call functions of the hfdm extension (isa_density,
-- hover_induced_velocity, vrs_margin, in_vrs): they can be created without
-- it but only read with it loaded. The other views are plain SQL.

CREATE TEMP TABLE IF NOT EXISTS hfdm_schema_guard (
    version INTEGER CONSTRAINT hfdm_schema_newer_than_this_script CHECK (version <= 1)
);
INSERT INTO temp.hfdm_schema_guard SELECT user_version FROM pragma_user_version;
DROP TABLE temp.hfdm_schema_guard;

BEGIN;

-- A helicopter type (or an individual airframe) and its limits.
CREATE TABLE IF NOT EXISTS vehicle (
    vehicle         TEXT PRIMARY KEY,                          -- e.g. 'Bo105'
    description     TEXT,
    rotor_radius    REAL NOT NULL CHECK (rotor_radius > 0),    -- m, main rotor
    blades          INTEGER CHECK (blades >= 1),               -- main rotor blades
    rotor_speed     REAL CHECK (rotor_speed > 0),              -- rad/s at 100 % Nr
    empty_mass      REAL CHECK (empty_mass > 0),               -- kg (or minimum flying mass)
    max_gross_mass  REAL CHECK (max_gross_mass > 0 AND max_gross_mass >= empty_mass), -- kg
    gear            TEXT CHECK (gear IN ('skids', 'wheels')),
    vne             REAL CHECK (vne > 0),                      -- m/s, never-exceed IAS
    rotor_speed_min REAL CHECK (rotor_speed_min > 0),          -- ratio, power-on Nr limits
    rotor_speed_max REAL CHECK (rotor_speed_max >= rotor_speed_min),
    torque_max      REAL CHECK (torque_max > 0),               -- ratio, take-off torque limit
    source          TEXT                                       -- where the numbers come from
);

-- One flight (one recorder file, or one value of a flight column).
CREATE TABLE IF NOT EXISTS flight (
    id            INTEGER PRIMARY KEY,
    name          TEXT NOT NULL UNIQUE,      -- re-importing a name replaces the flight
    vehicle       TEXT REFERENCES vehicle (vehicle),
    tail          TEXT,                      -- registration
    date          TEXT,                      -- ISO 8601, UTC, of t = 0
    origin        TEXT,                      -- departure site
    destination   TEXT,
    takeoff_mass  REAL CHECK (takeoff_mass > 0),   -- kg, from the load sheet
    landing_mass  REAL CHECK (landing_mass > 0),   -- kg
    t_first       REAL,                      -- s, first and last sample time
    t_last        REAL,
    samples       INTEGER,                   -- rows in sample
    masked        INTEGER,                   -- values imported as NULL (blank, NaN, out of range)
    source        TEXT,                      -- file imported from
    imported_at   TEXT DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ', 'now'))
);

-- The recorded parameters: one row per name of a sample column, with the unit
-- it is stored in and the range outside which a value is treated as invalid
-- (hfdm-import stores it as NULL and counts it).
CREATE TABLE IF NOT EXISTS parameter (
    name        TEXT PRIMARY KEY,
    unit        TEXT NOT NULL,      -- a unit name of convert_unit()
    min         REAL,
    max         REAL,
    discrete    INTEGER NOT NULL DEFAULT 0,   -- 1: a state, not averaged
    description TEXT NOT NULL
);

INSERT INTO parameter (name, unit, min, max, discrete, description) VALUES
    ('lat',               'deg',    -90,    90,    0, 'latitude, WGS 84'),
    ('lon',               'deg',    -180,   180,   0, 'longitude, WGS 84'),
    ('pressure_altitude', 'm',      -1500,  12000, 0, 'pressure altitude (1013.25 hPa)'),
    ('height_agl',        'm',      -10,    3000,  0, 'height above ground (radio altimeter)'),
    ('ground_elevation',  'm',      -500,   9000,  0, 'ground elevation above mean sea level'),
    ('ias',               'm/s',    0,      150,   0, 'indicated airspeed'),
    ('tas',               'm/s',    0,      150,   0, 'true airspeed'),
    ('ground_speed',      'm/s',    0,      150,   0, 'ground speed'),
    ('vertical_speed',    'm/s',    -60,    60,    0, 'vertical speed, positive up'),
    ('pitch',             'rad',    -1.5708, 1.5708, 0, 'pitch attitude, nose up positive'),
    ('roll',              'rad',    -3.1416, 3.1416, 0, 'roll attitude, right wing down positive'),
    ('heading',           'rad',    -3.1416, 6.2832, 0, 'heading as recorded (magnetic or true)'),
    ('p',                 'rad/s',  -6,     6,     0, 'body roll rate'),
    ('q',                 'rad/s',  -6,     6,     0, 'body pitch rate'),
    ('r',                 'rad/s',  -6,     6,     0, 'body yaw rate'),
    ('nz',                '1',      -4,     6,     0, 'normal load factor, 1 in level flight'),
    ('collective',        '1',      -0.05,  1.05,  0, 'collective position, fraction of travel'),
    ('cyclic_lon',        '1',      -1.05,  1.05,  0, 'longitudinal cyclic, fraction of travel, forward positive'),
    ('cyclic_lat',        '1',      -1.05,  1.05,  0, 'lateral cyclic, fraction of travel, right positive'),
    ('pedal',             '1',      -1.05,  1.05,  0, 'pedal position, fraction of travel, right positive'),
    ('rotor_speed',       '1',      0,      1.5,   0, 'main rotor speed Nr, 1 = 100 %'),
    ('torque',            '1',      0,      2,     0, 'main rotor (total) torque, 1 = 100 %'),
    ('oat',               'K',      183.15, 333.15, 0, 'outside air temperature'),
    ('gross_mass',        'kg',     50,     60000, 0, 'gross mass'),
    ('weight_on_skids',   '1',      0,      1,     1, 'weight on skids or wheels: 1 on ground, 0 airborne')
ON CONFLICT (name) DO UPDATE SET unit = excluded.unit, min = excluded.min, max = excluded.max,
    discrete = excluded.discrete, description = excluded.description;

-- The samples, on one time base per flight; the columns are the parameter rows.
CREATE TABLE IF NOT EXISTS sample (
    flight            INTEGER NOT NULL REFERENCES flight (id) ON DELETE CASCADE,
    t                 REAL NOT NULL,    -- s from the start of the recording
    lat               REAL,
    lon               REAL,
    pressure_altitude REAL,
    height_agl        REAL,
    ground_elevation  REAL,
    ias               REAL,
    tas               REAL,
    ground_speed      REAL,
    vertical_speed    REAL,
    pitch             REAL,
    roll              REAL,
    heading           REAL,
    p                 REAL,
    q                 REAL,
    r                 REAL,
    nz                REAL,
    collective        REAL,
    cyclic_lon        REAL,
    cyclic_lat        REAL,
    pedal             REAL,
    rotor_speed       REAL,
    torque            REAL,
    oat               REAL,
    gross_mass        REAL,
    weight_on_skids   INTEGER,
    PRIMARY KEY (flight, t)
) WITHOUT ROWID;

-- The quantities an event definition can test (computed by view
-- event_sample), with their units; upserted, so that a new version of this
-- script can add some without rebuilding event_definition.
CREATE TABLE IF NOT EXISTS event_quantity (
    name        TEXT PRIMARY KEY,
    unit        TEXT NOT NULL,
    description TEXT NOT NULL
);
INSERT INTO event_quantity (name, unit, description) VALUES
    ('vrs_margin',      'm/s',   'distance to Johnson''s VRS region scaled by vh, negative inside'),
    ('vrs_margin_norm', '1',     'the same in units of vh (0.2: the risk band of open FDM systems)'),
    ('in_vrs',          '1',     '1 inside the VRS region, else 0'),
    ('descent_rate',    'm/s',   'minus the vertical speed'),
    ('low_speed_descent_rate', 'm/s', 'descent rate while IAS (else vx) is below 30 kt and torque above 20 %, else 0: the POLARIS / flight manual VRS stand-in'),
    ('vx',              'm/s',   'air-relative horizontal speed (sample_derived)'),
    ('ias',             'm/s',   'indicated airspeed'),
    ('ground_speed',    'm/s',   'ground speed'),
    ('height',          'm',     'height above ground (sample_phase)'),
    ('pitch',           'rad',   'pitch attitude'),
    ('abs_pitch',       'rad',   'magnitude of the pitch attitude'),
    ('roll',            'rad',   'roll attitude'),
    ('abs_roll',        'rad',   'magnitude of the roll attitude'),
    ('yaw_rate',        'rad/s', 'body yaw rate'),
    ('abs_yaw_rate',    'rad/s', 'magnitude of the body yaw rate'),
    ('nz',              '1',     'normal load factor'),
    ('rotor_speed',     '1',     'main rotor speed, 1 = 100 %'),
    ('torque',          '1',     'torque, 1 = 100 %')
ON CONFLICT (name) DO UPDATE SET unit = excluded.unit, description = excluded.description;

-- What counts as an event: a quantity of event_quantity compared with a
-- threshold for at least min_duration seconds (EASA: operator- and
-- type-specific limits, several levels). Thresholds live here so that they
-- can change without re-importing anything.
CREATE TABLE IF NOT EXISTS event_definition (
    name          TEXT PRIMARY KEY,
    description   TEXT,
    quantity      TEXT NOT NULL,           -- a name of event_quantity (checked by triggers)
    comparison    TEXT NOT NULL CHECK (comparison IN ('<', '<=', '>', '>=')),
    threshold     REAL NOT NULL,           -- in the quantity's unit (event_quantity)
    min_duration  REAL NOT NULL DEFAULT 0 CHECK (min_duration >= 0),  -- s
    max_gap       REAL NOT NULL DEFAULT 2 CHECK (max_gap > 0),  -- s; a longer gap ends a run
    level         INTEGER NOT NULL DEFAULT 1 CHECK (level IN (1, 2, 3)), -- low, medium, high
    phase         TEXT CHECK (phase IN ('ground', 'taxi', 'hover', 'airborne')), -- NULL: any
    vehicle       TEXT REFERENCES vehicle (vehicle)   -- NULL: every vehicle
);

-- Detected events, materialized from event_detected (sql/detect-events.sql),
-- with the review workflow of FDM programmes.
CREATE TABLE IF NOT EXISTS event (
    id          INTEGER PRIMARY KEY,
    flight      INTEGER NOT NULL REFERENCES flight (id) ON DELETE CASCADE,
    definition  TEXT NOT NULL REFERENCES event_definition (name) ON DELETE CASCADE,
    level       INTEGER NOT NULL,
    t_start     REAL NOT NULL,
    t_end       REAL NOT NULL,
    samples     INTEGER NOT NULL,
    peak        REAL,           -- the most severe value of the quantity
    t_peak      REAL,
    lat         REAL,           -- position at the peak
    lon         REAL,
    review      TEXT NOT NULL DEFAULT 'new'
                CHECK (review IN ('new', 'validated', 'false alarm', 'crew contacted')),
    note        TEXT,
    UNIQUE (flight, definition, t_start)
);
CREATE INDEX IF NOT EXISTS event_by_definition ON event (definition, flight);

DROP TRIGGER IF EXISTS event_definition_quantity_insert;
DROP TRIGGER IF EXISTS event_definition_quantity_update;
CREATE TRIGGER event_definition_quantity_insert BEFORE INSERT ON event_definition
WHEN NEW.quantity NOT IN (SELECT name FROM event_quantity)
BEGIN SELECT RAISE(ABORT, 'event_definition: unknown quantity (see table event_quantity)'); END;
CREATE TRIGGER event_definition_quantity_update BEFORE UPDATE OF quantity ON event_definition
WHEN NEW.quantity NOT IN (SELECT name FROM event_quantity)
BEGIN SELECT RAISE(ABORT, 'event_definition: unknown quantity (see table event_quantity)'); END;

-- Room for later issues: rollover boundaries and time-to-rollover columns
-- go in tables of their own keyed by vehicle, not into sample.

------------------------------------------------------------------ views
DROP VIEW IF EXISTS flight_kml;
DROP VIEW IF EXISTS fleet_event_rate;
DROP VIEW IF EXISTS event_detected;
DROP VIEW IF EXISTS event_sample;
DROP VIEW IF EXISTS sample_derived;
DROP VIEW IF EXISTS sample_air;
DROP VIEW IF EXISTS sample_phase;
DROP VIEW IF EXISTS sample_customary;
DROP VIEW IF EXISTS flight_summary;

-- Plain: one line per flight.
CREATE VIEW flight_summary AS
SELECT f.id AS flight, f.name, f.vehicle, f.tail, f.date, f.origin, f.destination,
       f.samples, f.masked, f.t_first, f.t_last, f.t_last - f.t_first AS duration,
       max(s.pressure_altitude) AS max_pressure_altitude,
       max(s.height_agl) AS max_height_agl,
       max(s.ias) AS max_ias,
       min(s.vertical_speed) AS min_vertical_speed,
       max(abs(s.roll)) AS max_abs_roll
FROM flight f LEFT JOIN sample s ON s.flight = f.id
GROUP BY f.id;

-- Plain: the samples in the customary units of flight data (kt, ft, ft/min,
-- degrees, percent, degC), for reports and plots. Factors as in model/units.c.
CREATE VIEW sample_customary AS
SELECT flight, t, lat, lon,
       pressure_altitude / 0.3048 AS pressure_altitude_ft,
       height_agl / 0.3048 AS height_agl_ft,
       ground_elevation / 0.3048 AS ground_elevation_ft,
       ias * 3600 / 1852 AS ias_kt,
       tas * 3600 / 1852 AS tas_kt,
       ground_speed * 3600 / 1852 AS ground_speed_kt,
       vertical_speed * 60 / 0.3048 AS vertical_speed_fpm,
       degrees(pitch) AS pitch_deg, degrees(roll) AS roll_deg, degrees(heading) AS heading_deg,
       degrees(p) AS p_dps, degrees(q) AS q_dps, degrees(r) AS r_dps, nz,
       100 * collective AS collective_pct, 100 * cyclic_lon AS cyclic_lon_pct,
       100 * cyclic_lat AS cyclic_lat_pct, 100 * pedal AS pedal_pct,
       100 * rotor_speed AS rotor_speed_pct, 100 * torque AS torque_pct,
       oat - 273.15 AS oat_c, gross_mass / 0.45359237 AS gross_mass_lb, weight_on_skids
FROM sample;

-- Plain: every sample with its height and flight phase (POLARIS-like,
-- instantaneous: no minimum durations). height is the radio altitude, else
-- pressure altitude minus ground elevation. On ground: weight on skids, else
-- height < 0.5 m.
--   ground    on ground, ground speed below 3 kt
--   taxi      on ground and moving, or hover taxi: airborne below 25 ft AGL
--             at 10 to 20 kt (FAA AC 90-87 / AIM)
--   hover     airborne below 300 ft AGL, ground speed below 10 kt
--   airborne  anything else in the air
-- NULL when neither weight on skids nor a height is known.
-- The views below are written as nested subqueries over one scan of sample,
-- which SQLite flattens: a query pays only for the columns it reads.
CREATE VIEW sample_phase AS
SELECT *,
       CASE
           WHEN on_ground IS NULL THEN NULL
           WHEN on_ground AND coalesce(ground_speed, 0) < 1.5433 THEN 'ground'
           WHEN on_ground THEN 'taxi'
           WHEN height < 91.44 AND ground_speed < 5.1444 THEN 'hover'
           WHEN height < 7.62 AND ground_speed < 10.2889 THEN 'taxi'
           ELSE 'airborne'
       END AS phase
FROM (SELECT *,
             CASE WHEN weight_on_skids IS NOT NULL THEN weight_on_skids >= 0.5
                  ELSE height < 0.5 END AS on_ground
      FROM (SELECT *, coalesce(height_agl, pressure_altitude - ground_elevation) AS height
            FROM sample));

-- [ext] Everything per sample: the recorded values, height and phase
-- (sample_phase), air data, the rotor's hover induced velocity and the VRS
-- margin.
--   rho   isa_density(pressure altitude, OAT); the ISA temperature when OAT is masked
--   mass  recorded gross mass; else the flight's take-off mass, interpolated in
--         time to the landing mass when both are known; else (NGAFID) a quarter
--         of the way from empty to maximum gross mass. mass_source says which.
--   vx    air-relative horizontal speed: TAS; else IAS * sqrt(rho0 / rho)
--         (IAS taken as EAS); else ground speed (no wind known). vx_source says which.
--   vz    vertical speed (positive up), as air-relative (no vertical wind)
--   vh    hover_induced_velocity(thrust = mass g0, rho, rotor radius)
--   vrs_margin       vrs_margin(vx, vz, vh): m/s, negative inside Johnson's region
--   vrs_margin_norm  the same in units of vh
--   in_vrs           in_vrs(vx, vz, vh)
CREATE VIEW sample_derived AS
SELECT *,
       vrs_margin(vx, vz, vh) AS vrs_margin,
       vrs_margin(vx, vz, vh) / vh AS vrs_margin_norm,
       in_vrs(vx, vz, vh) AS in_vrs
FROM (SELECT *,
             coalesce(tas, ias * sqrt(1.225 / rho), ground_speed) AS vx,
             CASE WHEN tas IS NOT NULL THEN 'tas'
                  WHEN ias IS NOT NULL AND rho IS NOT NULL THEN 'ias'
                  WHEN ground_speed IS NOT NULL THEN 'ground_speed' END AS vx_source,
             vertical_speed AS vz,
             hover_induced_velocity(mass * 9.80665, rho, rotor_radius) AS vh
      FROM (SELECT p.*, f.vehicle, v.rotor_radius,
                   CASE WHEN p.oat IS NULL THEN isa_density(p.pressure_altitude)
                        ELSE isa_density(p.pressure_altitude, p.oat - 273.15) END AS rho,
                   coalesce(p.gross_mass,
                            CASE WHEN f.landing_mass IS NOT NULL AND f.t_last > f.t_first
                                 THEN f.takeoff_mass + (f.landing_mass - f.takeoff_mass)
                                      * (p.t - f.t_first) / (f.t_last - f.t_first)
                                 ELSE f.takeoff_mass END,
                            v.empty_mass + 0.25 * (v.max_gross_mass - v.empty_mass)) AS mass,
                   CASE WHEN p.gross_mass IS NOT NULL THEN 'recorded'
                        WHEN f.takeoff_mass IS NOT NULL THEN 'flight'
                        WHEN v.empty_mass IS NOT NULL AND v.max_gross_mass IS NOT NULL THEN 'assumed'
                   END AS mass_source
            FROM sample_phase p
            JOIN flight f ON f.id = p.flight
            LEFT JOIN vehicle v ON v.vehicle = f.vehicle));

-- [ext] The air data of sample_derived alone.
CREATE VIEW sample_air AS
SELECT flight, t, vehicle, rho, mass, mass_source, vx, vx_source, vz, vh FROM sample_derived;

-- [ext] Each sample against each event definition that applies to it
-- (vehicle and phase), with the value of the definition's quantity and
-- whether it meets the condition (hit: 1, 0, or NULL when masked); n numbers
-- the flight's samples in time order, all of them, whatever the definition.
CREATE VIEW event_sample AS
SELECT definition, flight, t, n, lat, lon, phase, value, level, min_duration, max_gap,
       CASE comparison WHEN '<' THEN value < threshold WHEN '<=' THEN value <= threshold
                       WHEN '>' THEN value > threshold WHEN '>=' THEN value >= threshold END AS hit,
       CASE WHEN comparison IN ('<', '<=') THEN -value ELSE value END AS severity
FROM (SELECT e.name AS definition, e.comparison, e.threshold, e.level, e.min_duration, e.max_gap,
             d.flight, d.t, d.n, d.lat, d.lon, d.phase,
             CASE e.quantity
                 WHEN 'vrs_margin' THEN d.vrs_margin
                 WHEN 'vrs_margin_norm' THEN d.vrs_margin / d.vh
                 WHEN 'in_vrs' THEN d.in_vrs
                 WHEN 'descent_rate' THEN -d.vz
                 WHEN 'low_speed_descent_rate' THEN
                     CASE WHEN coalesce(d.ias, d.vx) < 15.4333 AND d.torque > 0.2 THEN -d.vz
                          WHEN coalesce(d.ias, d.vx) >= 15.4333 OR d.torque <= 0.2 THEN 0 END
                 WHEN 'vx' THEN d.vx
                 WHEN 'ias' THEN d.ias
                 WHEN 'ground_speed' THEN d.ground_speed
                 WHEN 'height' THEN d.height
                 WHEN 'pitch' THEN d.pitch
                 WHEN 'abs_pitch' THEN abs(d.pitch)
                 WHEN 'roll' THEN d.roll
                 WHEN 'abs_roll' THEN abs(d.roll)
                 WHEN 'yaw_rate' THEN d.r
                 WHEN 'abs_yaw_rate' THEN abs(d.r)
                 WHEN 'nz' THEN d.nz
                 WHEN 'rotor_speed' THEN d.rotor_speed
                 WHEN 'torque' THEN d.torque
             END AS value
      FROM event_definition e
      JOIN (SELECT flight, t, lat, lon, phase, vehicle, vrs_margin, vh, in_vrs, vz, vx, ias,
                   ground_speed, height, pitch, roll, r, nz, rotor_speed, torque,
                   row_number() OVER (PARTITION BY flight ORDER BY t) AS n
            FROM sample_derived) d ON (e.vehicle IS NULL OR e.vehicle = d.vehicle)
                           AND (e.phase IS NULL OR e.phase = d.phase));

-- [ext] Events: runs of consecutive samples that meet a definition, a run
-- ending at the first sample that does not (a masked one, or one of another
-- phase, included) or at a gap in time longer than max_gap; kept when last -
-- first sample time >= min_duration. The peak is the most severe value;
-- position at the peak. Only the hits enter the window passes: a run is a
-- stretch of consecutive sample numbers n.
CREATE VIEW event_detected AS
WITH hits AS (
    SELECT * FROM event_sample WHERE hit IS 1
), marked AS (
    SELECT *, (lag(n) OVER w IS NULL OR n - lag(n) OVER w > 1 OR t - lag(t) OVER w > max_gap)
                  AS starts
    FROM hits
    WINDOW w AS (PARTITION BY definition, flight ORDER BY n)
), runs AS (
    SELECT *, sum(starts) OVER (PARTITION BY definition, flight ORDER BY n
                                ROWS UNBOUNDED PRECEDING) AS run
    FROM marked
), ranked AS (
    SELECT *, min(t) OVER r AS t_start, max(t) OVER r AS t_end, count(*) OVER r AS samples,
           row_number() OVER (PARTITION BY definition, flight, run ORDER BY severity DESC, t) AS rank
    FROM runs
    WINDOW r AS (PARTITION BY definition, flight, run)
)
SELECT flight, definition, level, t_start, t_end, t_end - t_start AS duration, samples,
       value AS peak, t AS t_peak, lat, lon
FROM ranked
WHERE rank = 1 AND t_end - t_start >= min_duration;

-- Plain: events per 100 flight hours by definition and vehicle (fleet
-- statistics), over the flights in the database; false alarms left out.
CREATE VIEW fleet_event_rate AS
WITH hours AS (
    SELECT vehicle, sum(t_last - t_first) / 3600.0 AS flight_hours, count(*) AS flights
    FROM flight GROUP BY vehicle
)
SELECT e.definition, f.vehicle, count(*) AS events, h.flights, h.flight_hours,
       100.0 * count(*) / h.flight_hours AS per_100_hours
FROM event e JOIN flight f ON f.id = e.flight JOIN hours h ON h.vehicle IS f.vehicle
WHERE e.review <> 'false alarm'
GROUP BY e.definition, f.vehicle;

-- Plain: a KML document per flight for Google Earth and other map readers:
-- the track (altitude: ground elevation + radio height, else pressure
-- altitude) and a placemark at the peak of each event of table event, styled
-- by level. Write one out with
--   sqlite3 flights.db "SELECT writefile('f.kml', kml) FROM flight_kml WHERE name = 'x'"
-- (the track's points follow the time order of the subquery, as SQLite's
-- group_concat does in practice; SQLite 3.44 can say ORDER BY inside it).
CREATE VIEW flight_kml AS
WITH esc(flight, name) AS (
    SELECT id, replace(replace(replace(name, '&', '&amp;'), '<', '&lt;'), '>', '&gt;') FROM flight
), track AS (
    SELECT flight, group_concat(printf('%.7f,%.7f,%.1f', lon, lat, alt), ' ') AS coordinates
    FROM (SELECT flight, t, lon, lat,
                 coalesce(ground_elevation + height_agl, pressure_altitude, 0) AS alt
          FROM sample WHERE lat IS NOT NULL AND lon IS NOT NULL ORDER BY flight, t)
    GROUP BY flight
), marks AS (
    SELECT e.flight, group_concat(printf(
        '<Placemark><name>%s</name><styleUrl>#level%d</styleUrl>'
        || '<description>level %d, t %.1f to %.1f s (%d samples), peak %.4g at %.1f s, %s</description>'
        || '<TimeSpan><begin>%.1f</begin><end>%.1f</end></TimeSpan>'
        || '<Point><altitudeMode>absolute</altitudeMode><coordinates>%.7f,%.7f,%.1f</coordinates></Point></Placemark>',
        replace(replace(replace(e.definition, '&', '&amp;'), '<', '&lt;'), '>', '&gt;'), e.level,
        e.level, e.t_start, e.t_end, e.samples, e.peak, e.t_peak, e.review,
        e.t_start, e.t_end, e.lon, e.lat,
        coalesce(s.ground_elevation + s.height_agl, s.pressure_altitude, 0)), char(10)) AS placemarks
    FROM event e LEFT JOIN sample s ON s.flight = e.flight AND s.t = e.t_peak
    WHERE e.lat IS NOT NULL AND e.lon IS NOT NULL
    GROUP BY e.flight
)
SELECT f.id AS flight, f.name,
       '<?xml version="1.0" encoding="UTF-8"?>' || char(10)
       || '<kml xmlns="http://www.opengis.net/kml/2.2"><Document><name>' || esc.name || '</name>' || char(10)
       || '<Style id="track"><LineStyle><color>ffff8000</color><width>2</width></LineStyle></Style>' || char(10)
       || '<Style id="level1"><IconStyle><color>ff00ffff</color></IconStyle></Style>' || char(10)
       || '<Style id="level2"><IconStyle><color>ff0080ff</color></IconStyle></Style>' || char(10)
       || '<Style id="level3"><IconStyle><color>ff0000ff</color></IconStyle></Style>' || char(10)
       || '<Placemark><name>' || esc.name || ' track</name><styleUrl>#track</styleUrl>'
       || '<LineString><altitudeMode>absolute</altitudeMode><coordinates>'
       || coalesce(track.coordinates, '') || '</coordinates></LineString></Placemark>' || char(10)
       || coalesce(marks.placemarks || char(10), '')
       || '</Document></kml>' || char(10) AS kml
FROM flight f JOIN esc ON esc.flight = f.id
LEFT JOIN track ON track.flight = f.id LEFT JOIN marks ON marks.flight = f.id;

PRAGMA user_version = 1;
COMMIT;
