"""robochar.util.kernel: a notebook run's kernel is shut down without the SIGINT jupyter_client sends first."""

from __future__ import annotations

import asyncio
import signal

import pytest
from jupyter_client import AsyncKernelManager

from robochar.util.kernel import QUIET_SHUTDOWN, QuietShutdownKernelManager


def _signals_of(cls, interrupt_first: bool) -> tuple[list[int], bool]:
    """Start a real kernel with a manager of ``cls``, maybe interrupt it, shut it down: the signals sent to it and
    whether it is still alive."""
    signals: list[int] = []

    class Recording(cls):
        async def _async_signal_kernel(self, signum):  # what interrupt and kill call (jupyter_client 8)
            signals.append(signum)
            await super()._async_signal_kernel(signum)

    async def run():
        km = Recording(kernel_name="python3")
        await km.start_kernel()
        kc = km.client()
        kc.start_channels()
        await kc.wait_for_ready(timeout=60)
        if interrupt_first:
            await km.interrupt_kernel()
        await km.shutdown_kernel()
        kc.stop_channels()
        return await km.is_alive()

    alive = asyncio.run(run())
    return signals, alive


@pytest.mark.parametrize("cls, interrupted_at_shutdown", [(AsyncKernelManager, True),
                                                           (QuietShutdownKernelManager, False)],
                         ids=["jupyter_client", "quiet"])
def test_only_the_plain_manager_interrupts_the_kernel_it_shuts_down(cls, interrupted_at_shutdown):
    signals, alive = _signals_of(cls, interrupt_first=False)
    assert not alive
    assert (signal.SIGINT in signals) is interrupted_at_shutdown, signals


def test_an_interrupt_asked_for_is_still_sent():
    signals, alive = _signals_of(QuietShutdownKernelManager, interrupt_first=True)
    assert not alive
    assert signals.count(signal.SIGINT) == 1, signals


def test_the_notebook_runs_use_it():
    from traitlets import import_item

    assert import_item(QUIET_SHUTDOWN) is QuietShutdownKernelManager
    import inspect

    from robochar.experiments.running import grid

    assert "QUIET_SHUTDOWN" in inspect.getsource(grid.execute_notebook)
