"""How much memory this process may still allocate: its own limits, not the machine's.

A machine with 100 GB free still refuses a process its 3 GB when the process
runs under an address-space limit (``ulimit -v``, RLIMIT_AS) or in a
container whose cgroup caps its memory (``memory.max``). Checks made against
the machine's free memory alone pass, and the bake then dies in a
MemoryError halfway. `memory_headroom` takes the tightest of the three.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

_CGROUP_ROOT = Path("/sys/fs/cgroup")


@dataclass(frozen=True)
class Headroom:
    """Bytes the process may still allocate, and the limit that sets it.

    Attributes:
        bytes: What is left under the tightest limit.
        limit: That limit in words, for messages ("its address-space limit
            (RLIMIT_AS) of 2.5 GiB").
    """

    bytes: int
    limit: str


def gib(count: float) -> str:
    """Bytes as GiB with one decimal, for messages."""
    return f"{count / 2**30:.1f} GiB"


def _status_kib(field: str) -> int | None:
    try:
        with open("/proc/self/status", encoding="ascii") as handle:
            for line in handle:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
    except (OSError, ValueError, IndexError):
        pass
    return None


def _address_space() -> Headroom | None:
    """What RLIMIT_AS leaves above the process's current virtual size."""
    try:
        import resource
    except ImportError:  # Windows
        return None
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft == resource.RLIM_INFINITY or soft <= 0:
        return None
    used = _status_kib("VmSize")
    left = soft - (used * 1024 if used is not None else 0)
    return Headroom(max(0, left), f"its address-space limit (RLIMIT_AS) of {gib(soft)}")


def _read_number(path: Path) -> int | None:
    try:
        text = path.read_text(encoding="ascii").strip()
    except (OSError, UnicodeDecodeError):
        return None
    return int(text) if text.isdigit() else None  # "max": no limit


def _cgroup_dirs() -> list[tuple[Path, str, str]]:
    """(folder, limit file, usage file) of the process's memory cgroup and its parents."""
    try:
        lines = Path("/proc/self/cgroup").read_text(encoding="ascii").splitlines()
    except OSError:
        return []
    found = []
    for line in lines:
        parts = line.split(":", 2)
        if len(parts) != 3:
            continue
        _, controllers, relative = parts
        if controllers == "":  # cgroup v2
            base, limit, usage = _CGROUP_ROOT, "memory.max", "memory.current"
        elif "memory" in controllers.split(","):  # cgroup v1
            base, limit, usage = _CGROUP_ROOT / "memory", "memory.limit_in_bytes", \
                "memory.usage_in_bytes"
        else:
            continue
        folder = base / relative.lstrip("/")
        while True:
            found.append((folder, limit, usage))
            if folder == base or base not in folder.parents:
                break
            folder = folder.parent
    return found


def _cgroup() -> Headroom | None:
    """What the tightest memory cgroup around the process leaves (limit less usage)."""
    best: Headroom | None = None
    for folder, limit_file, usage_file in _cgroup_dirs():
        limit = _read_number(folder / limit_file)
        # cgroup v1 writes "no limit" as a huge number (about 2^63).
        if limit is None or limit >= 1 << 60:
            continue
        usage = _read_number(folder / usage_file) or 0
        room = Headroom(max(0, limit - usage), f"its cgroup's memory limit of {gib(limit)}")
        if best is None or room.bytes < best.bytes:
            best = room
    return best


def _machine() -> Headroom | None:
    """The machine's available memory (Linux's MemAvailable, else free pages)."""
    try:
        with open("/proc/meminfo", encoding="ascii") as handle:
            for line in handle:
                if line.startswith("MemAvailable:"):
                    return Headroom(int(line.split()[1]) * 1024, "the machine's available memory")
    except (OSError, ValueError, IndexError):
        pass
    try:
        free = os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    except (ValueError, OSError, AttributeError):
        return None
    return Headroom(free, "the machine's free memory")


def memory_headroom() -> Headroom | None:
    """The memory this process may still allocate, under the tightest of RLIMIT_AS,
    its cgroup's limit and the machine's available memory; None when none is known."""
    candidates = [h for h in (_address_space(), _cgroup(), _machine()) if h is not None]
    return min(candidates, key=lambda h: h.bytes) if candidates else None


def memory_shortfall(needed: int, what: str) -> str | None:
    """One clear sentence when `needed` bytes do not fit in what is left, else None.

    Args:
        needed: Bytes the work will hold at its peak (an estimate).
        what: The work, as the start of the sentence ("size 4096").
    """
    room = memory_headroom()
    if room is not None and needed > room.bytes:
        return (f"{what} needs {gib(needed)} to bake, more than the {gib(room.bytes)} "
                f"left under {room.limit}")
    return None
