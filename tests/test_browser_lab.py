"""notebooks/05_talk_to_a_robot.ipynb in a real JupyterLab driven by Debian's Chromium (Playwright, no browser
download): run the notebook, say one sentence through the widgets on the scripted backend, and see the speech, the
robot's emotion and the meshcat view of the arm. A screenshot goes to runs/browser/."""

from __future__ import annotations

import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import papermill as pm
import pytest

from robochar import PROJECT_ROOT
from test_lab import SARCASM, replies_for

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
NOTEBOOK = PROJECT_ROOT / "notebooks" / "05_talk_to_a_robot.ipynb"
SHOTS = PROJECT_ROOT / "runs" / "browser"
SPEECH = "Rough one? I saved you some ice cream for emergencies."
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run"]


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_for_server(url: str, proc: subprocess.Popen, timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"JupyterLab exited with {proc.returncode}")
        try:
            with urllib.request.urlopen(url, timeout=5) as r:
                if r.status == 200:
                    return
        except OSError:
            time.sleep(0.5)
    raise TimeoutError(f"JupyterLab did not answer {url} in {timeout} s")


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        os.kill(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)


def _pick_kernel(page) -> None:
    """Answer JupyterLab's "Select Kernel" dialog, if it is up, with the robochar kernel."""
    dialog = page.locator(".jp-Dialog")
    try:
        dialog.first.wait_for(timeout=20_000)
    except Exception:  # noqa: BLE001 - no dialog: the notebook's kernel started by itself
        return
    if dialog.first.is_visible():
        select = dialog.locator("select")
        if select.count():
            select.first.select_option(label="robochar (.venv)")
        dialog.locator("button", has_text="Select").first.click()


@pytest.mark.browser
@pytest.mark.notebook
@pytest.mark.slow
@pytest.mark.skipif(not os.path.exists(CHROMIUM), reason="Debian's chromium is not installed (make system)")
def test_talk_to_a_robot_in_jupyterlab_in_chromium(tmp_path):
    playwright = pytest.importorskip("playwright.sync_api")
    root = tmp_path / "lab"
    root.mkdir()
    pm.execute_notebook(str(NOTEBOOK), str(root / NOTEBOOK.name), kernel_name="robochar", prepare_only=True,
                        parameters={"robot": "caleb", "backend": "scripted", "lead": "llm", "seed": 0, "run_id": "browser",
                                    "scripted_replies": replies_for((SARCASM, SPEECH)),
                                    "runs_dir": str(tmp_path / "runs")})
    port, token = _free_port(), secrets.token_hex(16)
    env = dict(os.environ, JUPYTER_CONFIG_DIR=str(tmp_path / "jconfig"), JUPYTER_RUNTIME_DIR=str(tmp_path / "jrun"),
               MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"), HF_HUB_OFFLINE="1", ANONYMIZED_TELEMETRY="False")
    log = open(tmp_path / "jupyterlab.log", "w")
    lab = subprocess.Popen(
        [sys.executable, "-m", "jupyter", "lab", "--no-browser", "--ServerApp.ip=127.0.0.1",
         f"--ServerApp.port={port}", "--ServerApp.port_retries=0", f"--IdentityProvider.token={token}",
         f"--ServerApp.root_dir={root}", "--MappingKernelManager.default_kernel_name=robochar",
         f"--LabApp.workspaces_dir={tmp_path / 'workspaces'}", "--LabApp.extension_manager=readonly",
         *(["--allow-root"] if os.geteuid() == 0 else [])],
        stdout=log, stderr=subprocess.STDOUT, env=env, cwd=root)
    shot = SHOTS / "05_talk_to_a_robot.png"
    try:
        base = f"http://127.0.0.1:{port}"
        _wait_for_server(f"{base}/api/status?token={token}", lab)
        with playwright.sync_playwright() as p:
            context = p.chromium.launch_persistent_context(
                str(tmp_path / "chromium-profile"), executable_path=CHROMIUM, headless=True,
                args=CHROMIUM_FLAGS, viewport={"width": 1500, "height": 1000})
            try:
                page = context.new_page()
                page.goto(f"{base}/lab/tree/{NOTEBOOK.name}?token={token}", timeout=120_000)
                page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=120_000)
                page.wait_for_selector(".jp-Notebook-ExecutionIndicator[data-status='idle'], "
                                       ".jp-Toolbar-kernelStatus", timeout=120_000)
                _pick_kernel(page)
                page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
                page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
                _pick_kernel(page)
                says = page.locator(".widget-text", has=page.locator("label", has_text="says")).locator("input")
                says.wait_for(timeout=240_000)
                page.wait_for_selector("text=ready", timeout=240_000)
                says.fill(SARCASM[0])
                page.locator(".widget-text", has=page.locator("label", has_text="cues")).locator("input").fill(
                    SARCASM[1])
                page.locator("button.widget-button", has_text="Say").click()
                speech = page.locator(".robochar-turn .robochar-speech td")
                speech.wait_for(timeout=120_000)
                assert SPEECH in speech.inner_text()
                emotion = page.locator(".robochar-emotion").first
                emotion.wait_for(timeout=30_000)
                assert emotion.inner_text().strip()
                assert page.locator(".robochar-turn .robochar-emotion td").inner_text().strip()
                frame = page.frame_locator("iframe[src*='/static/']").first
                frame.locator("canvas").first.wait_for(timeout=60_000)  # meshcat's three.js view is drawn
                page.wait_for_timeout(1500)
                SHOTS.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(shot), full_page=False)
                shutil.copy(shot, tmp_path / shot.name)
            except Exception:
                page.screenshot(path=str(tmp_path / "failure.png"))  # what the page showed when it failed
                raise
            finally:
                context.close()
    finally:
        _stop(lab)
        log.close()
    assert shot.stat().st_size > 20_000
    run = tmp_path / "runs" / "browser"
    assert (run / "trace.jsonl").read_text().count("\n") == 1 and SPEECH in (run / "trace.jsonl").read_text()
