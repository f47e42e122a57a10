"""Where `#include` finds a file, in the order Microsoft's compilers (fxc among them) search:

1. the folder of the file that has the `#include`,
2. the folders of the files that included that one, innermost first,
3. the `-I` folders, in the order given.

`"file"` and `<file>` search the same way, and `\\` is a path separator (in `-I` folders too). When no name
matches exactly, a file whose name differs only in letter case is taken (effects written on Windows often
spell names loosely), and the caller warns.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass


@dataclass
class Found:
    path: str | None  # None: not found
    searched: list[str]
    case_mismatch: bool = False


def search_folders(includers: Sequence[str], include_dirs: Sequence[str]) -> list[str]:
    """The folders to search, without repeats: includers' folders (innermost first), then `include_dirs`."""
    folders: list[str] = []
    for path in [*reversed(includers)]:
        folder = "" if path.startswith("<") else os.path.dirname(path)
        if folder not in folders:
            folders.append(folder)
    for folder in include_dirs:
        name = str(folder) if os.path.isdir(str(folder)) else str(folder).replace("\\", "/")  # -I inc\common
        if name not in folders:
            folders.append(name)
    return folders


def _case_insensitive(folder: str, relative: str) -> str | None:
    """`folder/relative` with each part matched to an existing name regardless of case, or None."""
    current = folder or "."
    for part in relative.split("/"):
        if part in ("", "."):
            continue
        if part == "..":
            current = os.path.join(current, part)
            continue
        try:
            names = os.listdir(current)
        except OSError:
            return None
        match = next((n for n in sorted(names) if n.lower() == part.lower()), None)
        if match is None:
            return None
        current = os.path.join(current, match)
    return current if os.path.isfile(current) else None


def find_include(name: str, includers: Sequence[str], include_dirs: Sequence[str]) -> Found:
    """Resolve the name written in an `#include`; `includers` are the open files, outermost first."""
    relative = name.replace("\\", "/")
    if os.path.isabs(relative):
        return Found(relative if os.path.isfile(relative) else None, [])
    folders = search_folders(includers, include_dirs)
    for folder in folders:
        path = os.path.normpath(os.path.join(folder, relative))
        if os.path.isfile(path):
            return Found(path, folders)
    for folder in folders:
        path = _case_insensitive(folder, relative)
        if path is not None:
            return Found(os.path.normpath(path), folders, case_mismatch=True)
    return Found(None, folders)
