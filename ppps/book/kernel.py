"""Kernels that start without port races: IPC transport in a private folder.

Every executed notebook gets a kernel.  Over TCP, jupyter_client picks five free ports on
127.0.0.1 and the kernel binds them a moment later; two kernels started at once (the driver runs
two notebooks at a time, the tests more) can race for the same port, and the loser dies before it
answers ``kernel_info``.  Over IPC the kernel's sockets are files in a folder of its own, so no two
kernels can collide.  Papermill takes the class by name:
``papermill.execute_notebook(..., kernel_manager_class=KERNEL_MANAGER)``.

Papermill also writes the output notebook twice per cell (when the cell starts and when it ends), so
that a long run can be watched.  Each write serializes and validates the whole notebook; for a chapter
of 60 cells with its figures that is 120 writes and 1 to 2 s of CPU per run, more than the kernel's
start.  The runs here are not watched: the engine :data:`ENGINE` (:class:`WrittenOnceEngine`) writes the
output notebook once, when the run ends, whether it succeeded or failed, and executes it as papermill's
own engine does.  :func:`execution_options` gives both names for ``papermill.execute_notebook``.
"""
from __future__ import annotations

import os
import shutil
import tempfile

from jupyter_client.manager import AsyncKernelManager
from papermill.engines import NBClientEngine, NotebookExecutionManager, papermill_engines

__all__ = ["IPCKernelManager", "KERNEL_MANAGER", "WrittenOnceEngine", "ENGINE", "execution_options"]

#: The dotted name papermill and nbclient accept as ``kernel_manager_class``.
KERNEL_MANAGER = "ppps.book.kernel.IPCKernelManager"
#: The name under which :class:`WrittenOnceEngine` is registered with papermill (``engine_name``).
ENGINE = "ppps-written-once"


class IPCKernelManager(AsyncKernelManager):
    """An asynchronous kernel manager whose kernel listens on IPC sockets in its own folder."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self._socket_dir = tempfile.mkdtemp(prefix="ppps-kernel-")
        self.transport = "ipc"
        self.ip = os.path.join(self._socket_dir, "kernel")

    async def _async_cleanup_resources(self, restart: bool = False) -> None:
        await super()._async_cleanup_resources(restart=restart)
        if not restart:
            shutil.rmtree(self._socket_dir, ignore_errors=True)

    cleanup_resources = _async_cleanup_resources

    async def _async_interrupt_kernel(self) -> None:
        """Interrupt the kernel, except on its way out: jupyter_client interrupts every kernel before it asks
        it to shut down, and an idle kernel then logs "KeyboardInterrupt caught in kernel" into the build's
        output, which reads as an error although nothing failed."""
        if self.shutting_down:
            return
        await super()._async_interrupt_kernel()

    interrupt_kernel = _async_interrupt_kernel


class _WrittenAtTheEnd(NotebookExecutionManager):
    """Papermill's record of a run, which writes the output notebook only when the run ends
    (:meth:`notebook_complete`, called whether the run succeeded or not)."""

    _ended = False

    def save(self, **kwargs):
        if self._ended:
            super().save(**kwargs)

    def notebook_complete(self, **kwargs):
        self._ended = True
        super().notebook_complete(**kwargs)


class WrittenOnceEngine(NBClientEngine):
    """Papermill's nbclient engine, with the output notebook written once, at the end of the run."""

    @classmethod
    def execute_notebook(cls, nb, kernel_name, output_path=None, progress_bar=True, log_output=False,
                         autosave_cell_every=30, **kwargs):
        nb_man = _WrittenAtTheEnd(nb, output_path=output_path, progress_bar=progress_bar, log_output=log_output,
                                  autosave_cell_every=autosave_cell_every)
        nb_man.notebook_start()
        try:
            cls.execute_managed_notebook(nb_man, kernel_name, log_output=log_output, **kwargs)
        finally:
            nb_man.cleanup_pbar()
            nb_man.notebook_complete()
        return nb_man.nb


papermill_engines.register(ENGINE, WrittenOnceEngine)


def execution_options() -> dict:
    """The keyword arguments of ``papermill.execute_notebook`` for a run of the book: IPC kernels and
    the notebook written once.

    Examples
    --------
    >>> sorted(execution_options())
    ['engine_name', 'kernel_manager_class']
    """
    return {"kernel_manager_class": KERNEL_MANAGER, "engine_name": ENGINE}
