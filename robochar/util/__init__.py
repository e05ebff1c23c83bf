"""Small shared helpers below the pipeline: the simulated clock, YAML reading, project paths."""
