"""The thread count of the Rust kernels."""

from __future__ import annotations

from rubbertrac_rs import _core
from rubbertrac_rs._validation import CORE_LIMITS, positive_int

__all__ = ["get_num_threads", "set_num_threads", "MAX_THREADS"]

#: Largest thread count accepted (the core's ``parallel::MAX_THREADS``).
MAX_THREADS = int(CORE_LIMITS["max_threads"])


def set_num_threads(num_threads: int) -> None:
    """Run every later kernel on ``num_threads`` worker threads; ``0`` restores the default.

    The default is the environment variable ``RUBBERTRAC_NUM_THREADS`` (read when the pool is
    first used), else ``RAYON_NUM_THREADS``, else the number of logical CPUs. Kernels already
    running keep their pool.

    Raises
    ------
    InvalidParameterError
        ``num_threads`` is not an integer in [0, 4096].
    """
    _core.set_num_threads(positive_int("num_threads", num_threads, minimum=0, maximum=MAX_THREADS))


def get_num_threads() -> int:
    """The number of worker threads the kernels run on."""
    return _core.get_num_threads()
