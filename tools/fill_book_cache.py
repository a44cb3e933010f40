"""Put the notebooks that nbval has just executed into the Jupyter Book execution cache.

Usage: python tools/fill_book_cache.py EXECUTED_DIR CACHE_DIR INPUTS_HASH

``make test`` runs nbval first (``tools/nbval_executed.py`` writes each validated notebook
to EXECUTED_DIR, with the hash of auvlib/, data/ and the pinned environment it ran
against in EXECUTED_DIR/.inputs.sha256). The book build then finds every chapter in the
cache and does not execute it again.

Never stale: the copies are used only when the stored inputs hash equals INPUTS_HASH (the
hash of the tree now), and the cache matches a notebook by the hash of its code cells, so
a chapter edited since nbval ran is simply executed by the book build.
"""

import sys
from pathlib import Path

import nbformat
from jupyter_cache import get_cache
from jupyter_cache.base import CacheBundleIn

ROOT = Path(__file__).resolve().parents[1]


def main(executed_dir: str, cache_dir: str, inputs_hash: str) -> int:
    executed = Path(executed_dir)
    stamp = executed / ".inputs.sha256"
    if not stamp.is_file() or stamp.read_text().strip() != inputs_hash:
        print("book cache: no notebooks validated against the current auvlib/ and data/")
        return 0
    cache = get_cache(cache_dir)
    names = []
    for p in sorted(executed.glob("*.ipynb")):
        source = ROOT / "book" / p.name
        if not source.is_file():
            continue
        nb = nbformat.read(p, as_version=4)
        cache.cache_notebook_bundle(
            CacheBundleIn(nb, str(source), data={"source": "nbval"}), check_validity=False, overwrite=True
        )
        names.append(p.stem)
    print(f"book cache: {len(names)} notebooks from the nbval run ({', '.join(names)})")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
