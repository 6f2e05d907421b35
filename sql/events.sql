-- events.sql: example event definitions (sqlite3 flights.db < sql/events.sql).
--
-- Thresholds are operator- and type-specific (EASA AMC1 ORO.AOC.130); these
-- are generic starting points. Each is one quantity of event_sample against a
-- threshold held for min_duration seconds; see the comment of table
-- event_definition in schema.sql for the quantities and their units.
INSERT INTO event_definition (name, description, quantity, comparison, threshold,
                              min_duration, level, phase) VALUES
    ('vrs', 'inside the vortex ring state region (Johnson, scaled by vh)',
     'in_vrs', '>=', 1, 1.0, 3, NULL),
    ('vrs_risk', 'within 0.2 vh of the VRS region',
     'vrs_margin_norm', '<', 0.2, 1.0, 2, NULL),
    ('vrs_rule', 'the traditional VRS rule, for comparison: descent above 300 ft/min below 30 kt IAS with torque above 20 %',
     'low_speed_descent_rate', '>', 1.524, 1.0, 2, NULL),
    ('high_descent_rate_low_height', 'descent faster than 1000 ft/min below 300 ft AGL (hover phase)',
     'descent_rate', '>', 5.08, 2.0, 2, 'hover'),
    ('roll_on_ground', 'roll attitude above 6 deg on the ground (critical rollover angle 5-8 deg)',
     'abs_roll', '>', 0.10472, 0.5, 2, 'ground'),
    ('pitch_on_ground', 'pitch attitude above 8 deg on the ground (sloping ground)',
     'abs_pitch', '>', 0.13963, 1.0, 1, 'ground'),
    ('yaw_rate_taxi', 'yaw rate above 30 deg/s while taxiing',
     'abs_yaw_rate', '>', 0.5236, 1.0, 1, 'taxi'),
    ('low_rotor_speed', 'rotor speed below 95 % airborne',
     'rotor_speed', '<', 0.95, 1.0, 2, 'airborne'),
    ('high_rotor_speed', 'rotor speed above 106 %',
     'rotor_speed', '>', 1.06, 1.0, 2, NULL),
    ('high_torque', 'torque above 100 %',
     'torque', '>', 1.00, 2.0, 2, NULL)
ON CONFLICT (name) DO NOTHING;
