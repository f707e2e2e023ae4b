"""The one fork server this process starts its worker processes from (the workcell's physics sessions,
:mod:`app.api.workcell_process`, and the generation workers, :mod:`app.api.generation`).

Python keeps one fork server per process, started with the preload list set when it first runs: each user
setting its own list would give the server whichever list came first. So the list is set here, once, for every
user. A process is forked from the fork server (single-threaded, modules already imported, the language model
already loaded, shared copy-on-write) rather than from the server itself, which runs threads: forking a threaded
process copies locks other threads hold. Where there is no fork server (Windows) processes are spawned.
"""

from __future__ import annotations

import multiprocessing
import multiprocessing.context

#: Imported once by the fork server; each logs, rather than raises, what fails (a failing import would stop the
#: fork server and every process it starts, with no message).
PRELOAD = ["app.api.workcell_preload", "app.api.generation_preload"]


def process_context() -> multiprocessing.context.BaseContext:
    if "forkserver" in multiprocessing.get_all_start_methods():
        ctx = multiprocessing.get_context("forkserver")
        ctx.set_forkserver_preload(PRELOAD)
        return ctx
    return multiprocessing.get_context("spawn")


def ensure_running() -> None:
    """Start the fork server now (it imports the workcell and the drawing stages and loads the language model,
    about 7 s). Blocking: call it off the event loop."""
    if "forkserver" in multiprocessing.get_all_start_methods():
        from multiprocessing import forkserver

        process_context()
        forkserver.ensure_running()
