"""The learned router's files: models and training checkpoints, both data only (no torch, no stable-baselines3).

A model (format `pipetool/model-2`) is a zip archive of exactly these entries:

    pipetool-model.yaml     the metadata: format, config (preset, net, drop, ...), reward, observation_size,
                            actions, timesteps, machine, the selected and last evaluations, every evaluation
    layer0.weight.npy       the shared MLP, layer by layer: (net[0], observation_size) float32
    layer0.bias.npy         (net[0],) float32
    ...                     layer1, ... one pair per width in config.net
    head.weight.npy         the action head: (actions, net[-1]) float32
    head.bias.npy           (actions,) float32

A checkpoint (format `pipetool/checkpoint-1`, NAME.ckpt.zip) is the same kind of archive: its YAML entry,
`pipetool-checkpoint.yaml`, lists every .npy entry with its shape and dtype (the full policy and optimizer
state of the PPO run, and the best evaluation's inference weights).

Reading never runs code from the file: every entry is either the YAML (safe loader) or a plain numeric .npy
read with numpy.load(allow_pickle=False) after its header has been checked; any other entry, a pickled one
above all (a stable-baselines3 zip's `data`, `policy.pth`, ...), is refused by its name before anything is
read. The sizes the archive declares are checked against a limit first (a zip bomb is refused unread), and
the architecture in the metadata is checked against the arrays' shapes.
"""

from __future__ import annotations

import io
import re
import zipfile
from pathlib import Path
from typing import Any, Optional

import numpy as np

from ..errors import InputError

MODEL_FORMAT = "pipetool/model-2"
MODEL_META = "pipetool-model.yaml"
CKPT_FORMAT = "pipetool/checkpoint-1"
CKPT_META = "pipetool-checkpoint.yaml"
N_ACTIONS = 6

MAX_MODEL_BYTES = 256 * 1024 * 1024
"""The most a model may declare uncompressed, all entries together: 256 MiB (the shipped ones hold under
0.5 MB; the paper's 4 x 512 network about 3.4 MB)."""
MAX_CKPT_BYTES = 2 * 1024 * 1024 * 1024
"""The same for a checkpoint, which also holds the optimizer state and the value head: 2 GiB."""
MAX_META_BYTES = 16 * 1024 * 1024
"""The YAML entry's most."""
MAX_ENTRIES = 4096

_PICKLED_SUFFIXES = (".pth", ".pt", ".pkl", ".pickle", ".joblib", ".ckpt", ".bin")
_SB3_NAMES = {"data", "policy.pth", "policy.optimizer.pth", "pytorch_variables.pth", "_stable_baselines3_version",
              "system_info.txt"}
_ARRAY_NAME = re.compile(r"[A-Za-z0-9_./-]{1,200}\.npy")
_NUMERIC = {"f4", "f8", "f2", "i1", "i2", "i4", "i8", "u1", "u2", "u4", "u8", "b1"}


def _show(name: str) -> str:
    """An entry's name for a message: at most 80 characters (the CLI escapes control characters)."""
    return name if len(name) <= 80 else name[:77] + "..."


def _mib(n: int) -> str:
    return f"{n / 1024 / 1024:,.0f} MiB" if n >= 1024 * 1024 else f"{n:,} bytes"


class Archive:
    """A pipetool zip archive opened for safe reading: the entry names, the declared sizes and the YAML entry
    are checked on opening; arrays are read one by one, each checked before numpy parses its data."""

    def __init__(self, path, kind: str, meta_name: str, fmt: str, limit: int, hint: str):
        self.path = str(path)
        self.kind, self.fmt, self.hint = kind, fmt, hint
        expected = f"a {kind} ({fmt} zip: {meta_name} and .npy arrays)"
        self.expected = expected
        p = Path(path)
        if not p.exists():
            raise InputError(self.path, f"no such {kind} file")
        if not p.is_file():
            raise InputError(self.path, f"not a file, expected {expected}")
        try:
            self.zf = zipfile.ZipFile(p)
        except (zipfile.BadZipFile, zipfile.LargeZipFile, ValueError, EOFError):
            raise InputError(self.path, f"not a pipetool {kind} ({fmt} zip): not a zip archive") from None
        except OSError as e:
            raise InputError(self.path, f"cannot read: {e.strerror or e}") from None
        try:
            self._check_entries(meta_name, limit)
            raw = self._read(meta_name, MAX_META_BYTES)
            from ..fileio import parse_yaml

            try:
                meta = parse_yaml(raw, f"{self.path}: {meta_name}")
            except InputError as e:
                raise InputError(self.path, f"{meta_name}: {e.problems[0]}") from None
            if not isinstance(meta, dict):
                raise InputError(self.path, f"{meta_name}: expected a mapping, found {type(meta).__name__}")
            found = meta.get("format")
            if found != fmt:
                raise InputError(self.path, f"{meta_name}: format: {found!r} is not {fmt!r} (the only {kind} "
                                            f"format this pipetool reads){hint}")
            self.meta: dict = meta
        except BaseException:
            self.zf.close()
            raise

    def _check_entries(self, meta_name: str, limit: int) -> None:
        infos = self.zf.infolist()
        if len(infos) > MAX_ENTRIES:
            raise InputError(self.path, f"{len(infos):,} entries, more than the {MAX_ENTRIES:,} a pipetool {self.kind} "
                                        f"may hold")
        names = [i.filename for i in infos]
        seen: set[str] = set()
        for dup in names:
            if dup in seen:
                raise InputError(self.path, f"entry `{_show(dup)}` appears twice; expected {self.expected}")
            seen.add(dup)
        sb3 = bool(_SB3_NAMES & set(names))
        for n in names:
            if n == meta_name or _ARRAY_NAME.fullmatch(n) and ".." not in n.split("/"):
                continue
            if n == "data" or n.lower().endswith(_PICKLED_SUFFIXES):
                guess = " (a stable-baselines3 model?)" if sb3 else ""
                raise InputError(self.path, f"`{_show(n)}` is a pickled entry{guess}; pipetool loads only data-only "
                                            f"{self.kind}s ({self.fmt}: {meta_name} and .npy arrays){self.hint}")
            raise InputError(self.path, f"unexpected entry `{_show(n)}`; expected {self.expected}")
        total = sum(i.file_size for i in infos)
        if total > limit:
            raise InputError(self.path, f"its entries declare {_mib(total)} uncompressed, more than the "
                                        f"{_mib(limit)} a pipetool {self.kind} may hold (a zip bomb?)")
        for i in infos:
            if i.flag_bits & 0x1:
                raise InputError(self.path, f"entry `{i.filename}` is encrypted; expected {self.expected}")
            if i.compress_type not in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED):
                raise InputError(self.path, f"entry `{i.filename}` uses compression method {i.compress_type}; "
                                            f"a pipetool {self.kind} uses stored or deflated entries")
        if meta_name not in names:
            raise InputError(self.path, f"no `{meta_name}` entry: not a pipetool {self.kind} ({self.fmt}){self.hint}")
        self.names = names

    def _read(self, name: str, limit: int) -> bytes:
        info = self.zf.getinfo(name)
        if info.file_size > limit:
            raise InputError(self.path, f"entry `{name}` declares {_mib(info.file_size)}, more than the "
                                        f"{_mib(limit)} allowed")
        try:
            with self.zf.open(info) as f:
                data = f.read(limit + 1)  # zipfile stops at the declared size and checks the CRC
        except (zipfile.BadZipFile, EOFError, OSError, ValueError, RuntimeError, NotImplementedError) as e:
            raise InputError(self.path, f"entry `{name}` is damaged: {e}") from None
        if len(data) != info.file_size:
            raise InputError(self.path, f"entry `{name}` is damaged: {len(data):,} bytes, {info.file_size:,} declared")
        return data

    def array(self, name: str, shape: Optional[tuple[int, ...]] = None, dtype: Optional[str] = None) -> np.ndarray:
        """The .npy entry `name`, a plain numeric array; with `shape` and `dtype` (e.g. "<f4") exactly those."""
        if name not in self.names:
            raise InputError(self.path, f"missing entry `{name}`; expected {self.expected}")
        raw = self._read(name, MAX_CKPT_BYTES)
        f = io.BytesIO(raw)
        try:
            version = np.lib.format.read_magic(f)
            if version == (1, 0):
                got_shape, fortran, got = np.lib.format.read_array_header_1_0(f)
            elif version in ((2, 0), (3, 0)):
                got_shape, fortran, got = np.lib.format.read_array_header_2_0(f)
            else:
                raise ValueError(f"npy version {version}")
        except (ValueError, SyntaxError, TypeError, EOFError) as e:
            raise InputError(self.path, f"entry `{name}` is not a .npy array: {e}") from None
        if got.hasobject or got.fields is not None or got.subdtype is not None:
            raise InputError(self.path, f"entry `{name}` holds Python objects or records ({got}); pipetool reads only "
                                        f"plain numeric arrays")
        if f"{got.kind}{got.itemsize}" not in _NUMERIC:
            raise InputError(self.path, f"entry `{name}`: dtype {got} is not a plain number type")
        if dtype is not None and got.str != dtype:
            raise InputError(self.path, f"entry `{name}`: dtype {got.str}, expected {dtype}")
        if shape is not None and tuple(got_shape) != tuple(shape):
            raise InputError(self.path, f"entry `{name}`: shape {tuple(got_shape)}, expected {tuple(shape)}"
                                        f"{self.hint if self.kind == 'model' else ''}")
        try:
            arr = np.load(io.BytesIO(raw), allow_pickle=False)
        except (ValueError, OSError, EOFError) as e:
            raise InputError(self.path, f"entry `{name}` is damaged: {e}") from None
        return np.ascontiguousarray(arr)

    def close(self) -> None:
        self.zf.close()

    def __enter__(self) -> "Archive":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def zip_bytes(meta_name: str, meta: dict, arrays: dict[str, np.ndarray]) -> bytes:
    """The archive: the YAML entry first, then the arrays in order; fixed timestamps, so the same content
    gives the same bytes."""
    from ..fileio import dump_yaml

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        def put(name: str, data: bytes) -> None:
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, data)

        put(meta_name, dump_yaml(meta).encode("utf-8"))
        for name, arr in arrays.items():
            b = io.BytesIO()
            np.lib.format.write_array(b, np.ascontiguousarray(arr), allow_pickle=False)
            put(name, b.getvalue())
    return buf.getvalue()


# --- models --------------------------------------------------------------------------------------------

_MODEL_HINT = ": retrain it with `pipetool train`"


def weight_names(n_layers: int) -> list[str]:
    return [f"layer{i}.{p}.npy" for i in range(n_layers) for p in ("weight", "bias")] + ["head.weight.npy",
                                                                                          "head.bias.npy"]


def policy_arrays(policy, prefix: str = "") -> dict[str, np.ndarray]:
    """A NumpyPolicy's arrays under their entry names."""
    out = {}
    for i, (w, b) in enumerate(policy.layers):
        out[f"{prefix}layer{i}.weight.npy"], out[f"{prefix}layer{i}.bias.npy"] = w, b
    out[f"{prefix}head.weight.npy"], out[f"{prefix}head.bias.npy"] = policy.head
    return out


def model_bytes(policy, meta: dict) -> bytes:
    """A pipetool/model-2 archive of the policy (pipetool.rl.policy.NumpyPolicy) and its metadata; format,
    observation_size and actions are set here, config's preset, net and drop must match the policy."""
    from .features import obs_size

    cfg = meta.get("config") or {}
    widths = [int(w.shape[0]) for w, _ in policy.layers]
    if list(cfg.get("net", widths)) != widths or tuple(cfg.get("drop", policy.drop)) != tuple(policy.drop) or \
            cfg.get("preset", policy.preset) != policy.preset:
        raise ValueError("the metadata's config does not describe the policy")
    n_in = policy.layers[0][0].shape[1] if policy.layers else policy.head[0].shape[1]
    if n_in != obs_size(tuple(policy.drop)):
        raise ValueError("the policy's input does not match its observation groups")
    meta = {"format": MODEL_FORMAT, **{k: v for k, v in meta.items() if k != "format"},
            "observation_size": int(n_in), "actions": int(policy.head[0].shape[0])}
    if int(cfg.get("guide_block", policy.guide_block)) != policy.guide_block:
        raise ValueError("the metadata's config does not describe the policy")
    meta["config"] = {**cfg, "preset": policy.preset, "net": widths, "drop": list(policy.drop),
                      "guide_block": int(policy.guide_block)}
    arrays = {k: np.asarray(v, dtype=np.float32) for k, v in policy_arrays(policy).items()}
    return zip_bytes(MODEL_META, meta, arrays)


def write_model(path, policy, meta: dict) -> None:
    """Write the model atomically (a crash leaves the old file or the new one, whole)."""
    from ..fileio import write_atomic

    write_atomic(path, model_bytes(policy, meta))


def _config_fields(path: str, meta: dict, where: str) -> tuple[str, tuple[int, ...], tuple[str, ...], int]:
    """preset, net, drop and guide_block from metadata's config, checked (a model without guide_block is from
    before issue 29: features.GUIDE_BLOCK_OLD)."""
    from ..objective import PRESETS
    from .features import GROUPS, GUIDE_BLOCK_LARGE, GUIDE_BLOCK_OLD

    cfg = meta.get("config")
    if not isinstance(cfg, dict):
        raise InputError(path, f"{where}: config: missing, expected a mapping with preset, net and drop")
    preset, net, drop = cfg.get("preset"), cfg.get("net"), cfg.get("drop", [])
    if preset not in PRESETS:
        raise InputError(path, f"{where}: config.preset: {preset!r} is not a preset ({', '.join(PRESETS)})")
    if not (isinstance(net, list) and 1 <= len(net) <= 64 and
            all(isinstance(v, int) and not isinstance(v, bool) and 1 <= v <= 65536 for v in net)):
        raise InputError(path, f"{where}: config.net: {net!r} is not a list of 1 to 64 widths, each 1 to 65536")
    if not (isinstance(drop, list) and all(isinstance(g, str) and g in GROUPS for g in drop)):
        raise InputError(path, f"{where}: config.drop: {drop!r} is not a list of observation groups "
                               f"({', '.join(GROUPS)})")
    block = cfg.get("guide_block", GUIDE_BLOCK_OLD)
    if not (isinstance(block, int) and not isinstance(block, bool) and 1 <= block <= GUIDE_BLOCK_LARGE):
        raise InputError(path, f"{where}: config.guide_block: {block!r} is not a whole number from 1 to "
                               f"{GUIDE_BLOCK_LARGE}")
    return preset, tuple(net), tuple(drop), block


def write_metadata_copy(path, meta: dict) -> None:
    """NAME.yaml beside NAME.zip: the metadata inside the model, readable in a diff; pipetool never reads it."""
    from ..fileio import dump_yaml, write_atomic

    write_atomic(path, f"# A copy of {MODEL_META} inside the .zip, for people; pipetool reads only the .zip.\n"
                       + dump_yaml(meta))


def read_model(path):
    """(metadata, NumpyPolicy) of a pipetool/model-2 file; anything else is an InputError naming the file."""
    from .features import obs_size
    from .policy import NumpyPolicy

    with Archive(path, "model", MODEL_META, MODEL_FORMAT, MAX_MODEL_BYTES, _MODEL_HINT) as ar:
        meta, p = ar.meta, ar.path
        preset, net, drop, block = _config_fields(p, meta, MODEL_META)
        n_in, n_act = meta.get("observation_size"), meta.get("actions")
        if not isinstance(n_in, int) or isinstance(n_in, bool):
            raise InputError(p, f"{MODEL_META}: observation_size: {n_in!r} is not a whole number")
        if n_act != N_ACTIONS:
            raise InputError(p, f"{MODEL_META}: actions: {n_act!r}, expected {N_ACTIONS}")
        if n_in != obs_size(drop) and "guide" not in drop and n_in == obs_size((*drop, "guide")):
            drop = (*drop, "guide")  # a model from before the guide group: it observes all the others
        if n_in != obs_size(drop):
            raise InputError(p, f"model expects {n_in} observation features, this pipetool computes "
                                f"{obs_size(drop)} (drop={list(drop)}){_MODEL_HINT}")
        want = weight_names(len(net))
        extra = [n for n in ar.names if n != MODEL_META and n not in want]
        if extra:
            raise InputError(p, f"unexpected entry `{extra[0]}`: config.net {list(net)} has {len(net)} layers, "
                                f"whose weights are {', '.join(want)}")
        layers, n = [], n_in
        for i, width in enumerate(net):
            w = ar.array(f"layer{i}.weight.npy", (width, n), "<f4")
            b = ar.array(f"layer{i}.bias.npy", (width,), "<f4")
            layers.append((w, b))
            n = width
        head = (ar.array("head.weight.npy", (N_ACTIONS, n), "<f4"), ar.array("head.bias.npy", (N_ACTIONS,), "<f4"))
        for name, a in zip(want, [x for pair in (*layers, head) for x in pair]):
            if not np.isfinite(a).all():
                raise InputError(p, f"entry `{name}` holds NaN or infinite weights{_MODEL_HINT}")
        return meta, NumpyPolicy(tuple(layers), head, preset, drop, block)


def read_model_metadata(path) -> dict:
    """The metadata inside a model file (checked like read_model)."""
    return read_model(path)[0]


# --- checkpoints ---------------------------------------------------------------------------------------

_CKPT_HINT = ": start the run again without --resume"


def checkpoint_bytes(meta: dict, arrays: dict[str, np.ndarray]) -> bytes:
    """A pipetool/checkpoint-1 archive: `meta` (plain YAML data) and the arrays, listed in the metadata."""
    arrays = {k: np.ascontiguousarray(v) for k, v in arrays.items()}
    listing = {k: {"shape": list(v.shape), "dtype": v.dtype.str} for k, v in arrays.items()}
    return zip_bytes(CKPT_META, {"format": CKPT_FORMAT, **meta, "arrays": listing}, arrays)


def read_checkpoint(path) -> tuple[dict, dict[str, np.ndarray]]:
    """(metadata, arrays) of a checkpoint; every array is one the metadata lists, with its shape and dtype."""
    with Archive(path, "checkpoint", CKPT_META, CKPT_FORMAT, MAX_CKPT_BYTES, _CKPT_HINT) as ar:
        meta, p = ar.meta, ar.path
        _config_fields(p, meta, CKPT_META)
        listing = meta.get("arrays")
        if not isinstance(listing, dict):
            raise InputError(p, f"{CKPT_META}: arrays: missing, expected a mapping of entry names")
        extra = [n for n in ar.names if n != CKPT_META and n not in listing]
        if extra:
            raise InputError(p, f"unexpected entry `{extra[0]}`: not listed in {CKPT_META}")
        arrays: dict[str, Any] = {}
        for name, spec in listing.items():
            if not (isinstance(spec, dict) and isinstance(spec.get("shape"), list)
                    and isinstance(spec.get("dtype"), str)):
                raise InputError(p, f"{CKPT_META}: arrays.{name}: expected shape and dtype")
            arrays[name] = ar.array(name, tuple(spec["shape"]), spec["dtype"])
        return meta, arrays


def load_policy(path) -> NumpyPolicy:
    """Load a model written by `pipetool train` (pipetool/model-2: one zip of metadata and .npy weights,
    see pipetool.rl.modelfile); a bad file is an InputError. Data only: nothing in the file is unpickled or
    run, and neither torch nor stable-baselines3 is imported."""
    path = Path(path)
    if not path.exists():
        raise InputError(str(path), "no such model file (train one with `pipetool train`, or leave out --model "
                                    "to use the shipped one)")
    _, policy = read_model(path)
    _warm_kernels(policy)
    return policy


def _warm_kernels(policy: NumpyPolicy) -> None:
    """Load the kernels `route` runs (numba: the guide and the beam's loop) once, so that no route's time
    includes it."""
    from ..grid import Port
    from ..problem import PipeProblem
    from .env import RoutingTask
    from .policy import beam_route

    usable = np.ones((3, 1, 1), dtype=bool)
    beam_route(policy, RoutingTask(PipeProblem.on_grid(usable, Port((0, 0, 0), 0), Port((2, 0, 0), 0)),
                                   policy.drop, policy.guide_block), (1, 0, 0), 1, 1)
