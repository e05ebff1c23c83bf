"""The kernel manager of the notebook runs: jupyter_client's, without the interrupt it sends before a shutdown.

jupyter_client's ``shutdown_kernel`` first interrupts the kernel (SIGINT), then asks it to shut down. At the end of a
papermill run every cell has finished, so the interrupt stops nothing; when it lands while the kernel is still
handling a message, ipykernel logs "[IPKernelApp] ERROR | KeyboardInterrupt caught in kernel." on the terminal of
``make paper``. This manager leaves the interrupt out while it shuts the kernel down; the shutdown request, the wait
and, for a kernel that does not go, the kill are jupyter_client's own. An interrupt asked for at any other time (a
cell's timeout) is sent as before.
"""

from __future__ import annotations

from jupyter_client import AsyncKernelManager

#: For a traitlets ``Config``: ``{"NotebookClient": {"kernel_manager_class": QUIET_SHUTDOWN}}``.
QUIET_SHUTDOWN = "robochar.util.kernel.QuietShutdownKernelManager"


class QuietShutdownKernelManager(AsyncKernelManager):
    """An ``AsyncKernelManager`` whose shutdown does not interrupt the kernel first."""

    async def _async_interrupt_kernel(self) -> None:
        if self.shutting_down:  # set by shutdown_kernel before it interrupts
            return
        await super()._async_interrupt_kernel()
