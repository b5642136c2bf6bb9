"""`make ablations`: retrain Figure 2's ablations (pipetool.rl.variants.ABLATIONS: no angle feature; elbow reward
-20) into pipetool/models/ablations/, one after the other, or with --backend ray as parallel Ray tasks."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from pipetool.errors import PipetoolError
from pipetool.rl.variants import ABLATIONS, train_variants

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=ROOT / "pipetool" / "models" / "ablations")
    ap.add_argument("--backend", choices=["local", "ray"], default="local")
    ap.add_argument("--address", default=None, help="with --backend ray: auto or HOST:PORT (default: this machine)")
    args = ap.parse_args()
    say = lambda line: print(line, flush=True)  # noqa: E731
    try:
        train_variants(ABLATIONS, args.out, args.backend, args.address or None, log=say, task_log=say)
    except PipetoolError as e:
        sys.exit(f"Error: {e}")


if __name__ == "__main__":
    main()
