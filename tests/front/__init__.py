"""Tests of the .fx / YAML front end and the IR validator."""
