"""Opening an IFC model: ifcopenshell, imported where used, and the checks on the file before it is parsed."""

from __future__ import annotations

import os
import stat

from ..errors import InputError


def _ifcopenshell():
    try:
        import ifcopenshell  # noqa: F401
        import ifcopenshell.geom  # noqa: F401
        import ifcopenshell.util.placement  # noqa: F401
        import ifcopenshell.util.unit  # noqa: F401
    except ImportError:
        raise InputError("ifcopenshell", "not installed: run `make setup`, or `pip install ifcopenshell`") from None
    return ifcopenshell




#: The largest IFC file import and export --into open: 2 GiB (the shared office model is 12 MB).
MAX_IFC_BYTES = 2 * 1024**3


def open_model(path):
    ifcopenshell = _ifcopenshell()
    path = str(path)
    if not os.path.exists(path):
        raise InputError(path, "no such file")
    st = os.stat(path)
    if stat.S_ISDIR(st.st_mode):
        raise InputError(path, "is a directory, expected an IFC file")
    if not stat.S_ISREG(st.st_mode):
        raise InputError(path, "is not a regular file (a device, pipe or socket), expected an IFC file")
    if st.st_size > MAX_IFC_BYTES:
        raise InputError(path, f"is {st.st_size / 1e9:,.1f} GB, more than the {MAX_IFC_BYTES / 1e9:.1f} GB "
                               f"pipetool opens")
    _check_whole(path, st.st_size)
    try:
        return ifcopenshell.open(path)
    except Exception as e:  # ifcopenshell raises plain errors for files it cannot parse
        raise InputError(path, f"not a readable IFC file ({str(e).strip() or type(e).__name__})") from None




def _check_whole(path: str, size: int) -> None:
    """An IFC-SPF file (ISO 10303-21) ends with END-ISO-10303-21; one cut short (a copy interrupted, a download
    stopped) still opens, less its last entities (walls, columns), so it is refused here instead."""
    try:
        with open(path, "rb") as f:
            head = f.read(64).lstrip(b"\xef\xbb\xbf \t\r\n")
            f.seek(max(0, size - 4096))
            tail = f.read()
    except OSError as e:
        raise InputError(path, f"cannot read: {e.strerror or e}") from None
    if head.startswith(b"ISO-10303-21") and b"END-ISO-10303-21" not in tail:
        raise InputError(path, "ends before END-ISO-10303-21; (the file was cut short): expected a whole IFC file")


def _peak_mib() -> float:
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return float("nan")
