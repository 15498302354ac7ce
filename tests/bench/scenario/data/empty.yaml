# Bad scenario: an empty file.
