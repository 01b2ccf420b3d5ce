# Tests: one folder per module
