"""Copy finished adaptation run folders into the repository, small enough to commit.

    python tools/keep_adaptation_runs.py runs/adaptation data/adaptation/runs/structure

Kept as they are: ``config.json``, ``seed``, ``git_sha``, ``DONE``, ``adaptation.jsonl``, ``metrics.json``,
``reflections.jsonl``; gzipped: ``trace.jsonl`` and ``llm_calls.jsonl`` (``.jsonl.gz``, bit-for-bit the same lines);
left out: ``memory/`` (the chromadb store, a few MB a run; the run rebuilds it). The figure and the goals read only
``config.json``, ``adaptation.jsonl`` and ``metrics.json`` (``robochar.experiments.results.adaptation_figure``).
"""

from __future__ import annotations

import gzip
import shutil
import sys
from pathlib import Path

KEEP = ("config.json", "seed", "git_sha", "DONE", "adaptation.jsonl", "metrics.json", "reflections.jsonl")
ZIP = ("trace.jsonl", "llm_calls.jsonl")


def keep(src_root: Path, dest_root: Path) -> list[Path]:
    out = []
    for run in sorted(p for p in src_root.iterdir() if (p / "DONE").is_file() and (p / "adaptation.jsonl").is_file()):
        dest = dest_root / run.name
        if dest.exists():
            shutil.rmtree(dest)
        dest.mkdir(parents=True)
        for name in KEEP:
            if (run / name).is_file():
                shutil.copy2(run / name, dest / name)
        for name in ZIP:
            if (run / name).is_file():
                with open(run / name, "rb") as fin, gzip.GzipFile(dest / f"{name}.gz", "wb", mtime=0) as fout:
                    shutil.copyfileobj(fin, fout)
        out.append(dest)
    return out


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    src = Path(sys.argv[1])
    if not src.is_dir():
        sys.exit(f"keep_adaptation_runs: the source {src} is not a folder (give the --runs-dir of the runs)")
    kept = keep(src, Path(sys.argv[2]))
    if not kept:
        sys.exit(f"keep_adaptation_runs: no finished adaptation run (DONE and adaptation.jsonl) in {src}")
    for p in kept:
        print(p)
