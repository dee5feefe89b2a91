"""Processes as /proc shows them, for the tests that stop a real run with a signal."""
from __future__ import annotations

from pathlib import Path


def children(pid: int) -> set:
    """The processes whose parent is ``pid``."""
    found = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rpartition(")")[2].split()[1]) == pid:
                found.add(int(entry.name))
    return found


def descendants(pid: int) -> dict:
    """pid → command name of every living process below ``pid``."""
    found, todo = {}, [pid]
    while todo:
        for child in children(todo.pop()):
            try:
                stat = Path(f"/proc/{child}/stat").read_text()
            except OSError:
                continue
            if alive(child):
                found[child] = stat[stat.index("(") + 1:stat.rindex(")")]
                todo.append(child)
    return found


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rpartition(")")[2].split()[0]
    except OSError:
        return False
    return state != "Z"
