"""Shared test set-up: offline, headless, and no telemetry, set before any test module imports mujoco or chromadb."""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("ANONYMIZED_TELEMETRY", "False")
# llama.cpp's OpenMP threads spin by default, which starves the other core; must be set before llama_cpp is imported.
os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
