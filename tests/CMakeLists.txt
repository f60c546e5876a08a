# Tests are added as they are written.
