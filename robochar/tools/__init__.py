"""Developer tools that check the package's own source (run with ``python -m robochar.tools.<name>``)."""
