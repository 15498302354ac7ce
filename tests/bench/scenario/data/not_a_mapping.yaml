# Bad scenario: a list instead of a scenario mapping.
- world
- initial
- goal
