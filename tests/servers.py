"""Server processes for the tests: llama-cpp-python's OpenAI-compatible server and the misbehaving fake.

Both run as real processes on 127.0.0.1 (a free port each) and are ended by PID when the test is done.
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import time
import urllib.request
from contextlib import contextmanager
from pathlib import Path
from collections.abc import Iterator

from robochar.llm.local import default_threads, embedded_model_path

HERE = Path(__file__).resolve().parent
#: The model name the llama-cpp server answers to (``--model_alias``).
SERVER_MODEL = "smollm2"


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on (now)."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def _wait_http(url: str, proc: subprocess.Popen, timeout_s: float, log: Path) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"server exited with {proc.returncode}: {log.read_text(errors='replace')[-2000:]}")
        try:
            with urllib.request.urlopen(url, timeout=2) as resp:  # noqa: S310 - 127.0.0.1 only
                if resp.status == 200:
                    return
        except OSError:
            time.sleep(0.3)
    raise TimeoutError(f"{url} did not answer within {timeout_s} s: {log.read_text(errors='replace')[-2000:]}")


def stop(proc: subprocess.Popen) -> None:
    """End a server process by its PID (terminate, then kill)."""
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=10)


def start_llama_server(log_dir: Path, port: int | None = None, n_ctx: int = 4096) -> tuple[subprocess.Popen, str]:
    """Start ``python -m llama_cpp.server`` on the embedded GGUF; returns (process, base_url ending in /v1)."""
    port = port or free_port()
    log = log_dir / f"llama_server_{port}.log"
    env = {**os.environ, "OMP_WAIT_POLICY": "PASSIVE"}
    cmd = [sys.executable, "-m", "llama_cpp.server", "--model", str(embedded_model_path()),
           "--model_alias", SERVER_MODEL, "--host", "127.0.0.1", "--port", str(port), "--n_ctx", str(n_ctx),
           "--n_threads", str(default_threads()), "--n_threads_batch", str(default_threads()), "--verbose", "False"]
    with log.open("w") as fh:
        proc = subprocess.Popen(cmd, stdout=fh, stderr=subprocess.STDOUT, env=env)
    base_url = f"http://127.0.0.1:{port}/v1"
    try:
        _wait_http(f"{base_url}/models", proc, 180, log)
    except BaseException:
        stop(proc)
        raise
    return proc, base_url


@contextmanager
def llama_server(log_dir: Path) -> Iterator[tuple[subprocess.Popen, str]]:
    """``start_llama_server`` as a context manager that always ends the process."""
    proc, url = start_llama_server(log_dir)
    try:
        yield proc, url
    finally:
        stop(proc)


@contextmanager
def fake_server(mode: str, work: Path) -> Iterator[tuple[str, Path]]:
    """Run ``tests/fake_llm_server.py MODE``; yields (``http://127.0.0.1:<port>``, the request log file)."""
    port_file = work / f"fake_{mode}.port"
    port_file.unlink(missing_ok=True)
    port_file.with_suffix(".requests").unlink(missing_ok=True)
    proc = subprocess.Popen([sys.executable, str(HERE / "fake_llm_server.py"), mode, str(port_file)])
    try:
        deadline = time.monotonic() + 30
        while not (port_file.is_file() and port_file.read_text().strip()):
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError(f"fake server {mode} did not start")
            time.sleep(0.05)
        yield f"http://127.0.0.1:{port_file.read_text().strip()}", port_file.with_suffix(".requests")
    finally:
        stop(proc)


def requests_seen(log: Path) -> list[dict]:
    """The requests a fake server received, in order."""
    if not log.is_file():
        return []
    return [json.loads(line) for line in log.read_text().splitlines() if line.strip()]
