# SPDX-License-Identifier: MIT
"""CPU time of a running process, for the explorer benches (explore_ab.py, explore_warm_vs_process.py)."""
import glob


def cpu_seconds(pid):
    """CPU time of every thread of the process so far (nanoseconds in schedstat's first field)."""
    total = 0
    for path in glob.glob("/proc/%d/task/*/schedstat" % pid):
        try:
            total += int(open(path).read().split()[0])
        except (OSError, IndexError):
            pass  # a thread that ended meanwhile
    return total / 1e9
