"""Reading input files safely (regular files under a size limit, YAML with positions in errors and a bounded
alias expansion), atomic writes (temp file, then rename) and text that is safe to print."""

from __future__ import annotations

import os
import re
import reprlib
import stat
import tempfile
from pathlib import Path
from typing import Any

import yaml

from .errors import InputError, OutputError

try:  # libyaml is several times faster on long layouts
    _Loader: type = yaml.CSafeLoader
    _Dumper: type = yaml.CSafeDumper
except AttributeError:  # pragma: no cover - depends on how PyYAML was built
    _Loader = yaml.SafeLoader
    _Dumper = yaml.SafeDumper

#: The largest YAML file pipetool reads (scenes, layouts, ports): 256 MiB. A 100-pipe storey's layout is a
#: few MB; anything near this is a mistake (or /dev/zero), and reading it whole would exhaust memory.
MAX_YAML_BYTES = 256 * 1024 * 1024
#: Aliases may add at most this many nodes to a YAML document beyond the nodes it spells out: a
#: "billion laughs" file of 1 KB expands to 10^9 nodes. pipetool's own files use no aliases at all.
MAX_ALIAS_NODES = 1_000_000


def _mb(n: int) -> str:
    return f"{n / 2**20:,.0f} MiB" if n >= 2**20 else f"{n:,} bytes"


def read_bytes(path: str | os.PathLike, limit: int = MAX_YAML_BYTES, what: str = "a YAML file") -> bytes:
    """The bytes of a regular file of at most `limit` bytes; anything else (a folder, a device such as
    /dev/zero, a FIFO, a larger file) is an InputError naming the file."""
    p = str(path)
    try:
        # O_NONBLOCK: opening a FIFO with no writer must not hang; fstat then refuses it by its mode.
        fd = os.open(p, os.O_RDONLY | os.O_NONBLOCK)
        with os.fdopen(fd, "rb") as f:
            st = os.fstat(fd)
            if stat.S_ISDIR(st.st_mode):
                raise InputError(p, f"is a directory, expected {what}")
            if not stat.S_ISREG(st.st_mode):
                raise InputError(p, f"is not a regular file (a device, pipe or socket), expected {what}")
            if st.st_size > limit:
                raise InputError(p, f"is {_mb(st.st_size)}, more than the {_mb(limit)} pipetool reads")
            os.set_blocking(fd, True)
            data = f.read(limit + 1)
    except FileNotFoundError:
        raise InputError(p, "no such file") from None
    except IsADirectoryError:
        raise InputError(p, f"is a directory, expected {what}") from None
    except OSError as e:
        raise InputError(p, f"cannot read: {e.strerror or e}") from None
    if len(data) > limit:  # it grew while we read it
        raise InputError(p, f"is more than the {_mb(limit)} pipetool reads")
    return data


def _expanded_nodes(root: yaml.Node, path: str) -> int:
    """Nodes the document has once every alias is expanded (a node reached twice counts twice), without
    expanding anything; a recursive alias is an InputError."""
    size: dict[int, int] = {}
    active: set[int] = set()
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    while stack:
        node, done = stack.pop()
        key = id(node)
        if done:
            active.discard(key)
            kids = (node.value if isinstance(node, yaml.SequenceNode) else
                    [x for kv in node.value for x in kv] if isinstance(node, yaml.MappingNode) else [])
            size[key] = 1 + sum(size[id(k)] for k in kids)
            continue
        if key in size:
            continue
        if key in active:
            raise InputError(path, f"line {node.start_mark.line + 1}: a recursive alias (an anchor used inside "
                                   f"itself)")
        active.add(key)
        stack.append((node, True))
        if isinstance(node, yaml.SequenceNode):
            stack.extend((k, False) for k in node.value)
        elif isinstance(node, yaml.MappingNode):
            stack.extend((x, False) for kv in node.value for x in kv)
    return size[id(root)]


def _distinct_nodes(root: yaml.Node) -> int:
    seen: set[int] = set()
    stack = [root]
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, yaml.SequenceNode):
            stack.extend(node.value)
        elif isinstance(node, yaml.MappingNode):
            stack.extend(x for kv in node.value for x in kv)
    return len(seen)


def parse_yaml(data: bytes, path: str) -> Any:
    """Parse one YAML document; a syntax error names the line and column. Aliases that would expand the
    document by more than MAX_ALIAS_NODES nodes are refused before anything is built from them."""
    loader = _Loader(data)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        if b"*" in data:  # only a document with aliases can expand; skip the walk for pipetool's own files
            extra = _expanded_nodes(node, path) - _distinct_nodes(node)
            if extra > MAX_ALIAS_NODES:
                raise InputError(path, f"aliases expand the document by {extra:,} nodes, more than the "
                                       f"{MAX_ALIAS_NODES:,} pipetool allows (a \"billion laughs\" file?)")
        return loader.construct_document(node)
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        raise InputError(path, f"{where}malformed YAML: {e.problem or e.context}") from None
    except yaml.YAMLError as e:
        raise InputError(path, f"malformed YAML: {e}") from None
    except ValueError as e:  # e.g. an integer of more than 4,300 digits, which Python refuses to convert
        raise InputError(path, f"malformed YAML: a value pipetool cannot read ({excerpt(str(e))})") from None
    finally:
        loader.dispose()


_SHORT = reprlib.Repr()
_SHORT.maxlevel, _SHORT.maxlist, _SHORT.maxtuple, _SHORT.maxdict = 3, 4, 4, 4
_SHORT.maxstring, _SHORT.maxother, _SHORT.maxlong = 60, 60, 40


def excerpt(value: Any, limit: int = 80) -> str:
    """A bounded repr of a value from a user's file, for error messages: its work and length do not grow with
    the value (a huge or deeply aliased structure prints as a few items and '...')."""
    try:
        text = _SHORT.repr(value)
    except ValueError:  # an int too long for repr (over 4,300 digits)
        text = f"<an integer of {value.bit_length():,} bits>" if isinstance(value, int) else "<unprintable>"
    return printable(text if len(text) <= limit else text[:limit - 3] + "...")


# C0 and C1 controls, DEL, line and paragraph separators, and the bidirectional overrides and isolates.
_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u200e\u200f\u2028-\u202e\u2066-\u2069]")
_CONTROL_LF = re.compile(r"[\x00-\x08\x0a-\x1f\x7f-\x9f\u200e\u200f\u2028-\u202e\u2066-\u2069]")


def printable(text: str, newlines: bool = False) -> str:
    """`text` with control characters (terminal escape sequences, newlines, bidirectional overrides) shown as
    \\xNN or \\uNNNN escapes, so a name from a file can neither drive the terminal nor forge a line of
    output; tabs are kept, and newlines too with newlines=True (for multi-line output such as CSV)."""
    return (_CONTROL if newlines else _CONTROL_LF).sub(
        lambda m: f"\\x{ord(m.group()):02x}" if ord(m.group()) < 0x100 else f"\\u{ord(m.group()):04x}", text)


class _FlowList(list):
    """A list dumped inline, `[1, 2, 3]`, for coordinates and cells."""


def _represent_flow(dumper: yaml.SafeDumper, data: _FlowList) -> yaml.Node:
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=True)


_Dumper.add_representer(_FlowList, _represent_flow)


def flow(values) -> _FlowList:
    return _FlowList(values)


def dump_yaml(doc: Any) -> str:
    return yaml.dump(doc, Dumper=_Dumper, sort_keys=False, default_flow_style=False, width=120)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def temp_beside(path: str | os.PathLike, suffix: str = ".tmp") -> tuple[int, str]:
    """A new temp file (fd, name) in the folder `path` will be written to, creating that folder if needed; an
    OutputError naming `path` when a parent is a file or the folder is not writable."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    for parent in (folder, *folder.parents):
        if parent.exists():
            if not parent.is_dir():
                raise OutputError(f"{path}: cannot write: {parent} is not a folder")
            break
    try:
        folder.mkdir(parents=True, exist_ok=True)
        return tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=folder)
    except OSError as e:
        raise OutputError(f"{path}: cannot write: {e.strerror or e}") from None


#: write_atomic's temp files not yet renamed or removed: what a process that ends at once (Ctrl-C during a
#: search in a worker thread) removes first.
_LIVE_TEMPS: set[str] = set()


def remove_live_temps() -> None:
    """Remove the temp files of writes still in progress (their targets keep their old contents)."""
    for tmp in list(_LIVE_TEMPS):
        try:
            os.unlink(tmp)
        except OSError:
            pass
        _LIVE_TEMPS.discard(tmp)


def write_atomic(path: str | os.PathLike, data: str | bytes) -> None:
    """Write `data` (text as UTF-8, or bytes) to `path` through a temp file in the same folder, then rename
    over it: a crash never leaves half a file, and an existing file stays whole until the rename."""
    path = Path(path)
    if path.is_symlink():  # replace what the link points to, not the link
        path = Path(os.path.realpath(path))
    try:
        mode = os.stat(path).st_mode
    except OSError:
        mode = None
    if mode is not None and not stat.S_ISREG(mode):
        kind = "a folder" if stat.S_ISDIR(mode) else "not a regular file (a device, pipe or socket)"
        raise OutputError(f"{path}: cannot write: it is {kind}, and pipetool replaces only regular files")
    fd, tmp = temp_beside(path)
    _LIVE_TEMPS.add(tmp)
    try:
        os.fchmod(fd, 0o666 & ~_umask())  # mkstemp makes 0600; give the file the mode open() would
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode("utf-8") if isinstance(data, str) else data)
        os.replace(tmp, path)
        _LIVE_TEMPS.discard(tmp)
    except OSError as e:
        _LIVE_TEMPS.discard(tmp)
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise OutputError(f"{path}: cannot write: {e.strerror}") from None
    except BaseException:
        _LIVE_TEMPS.discard(tmp)
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
