"""Benchmark: one generation's checkpoint text, the cache encoded whole against kept texts.

Run: ``python experiments/bench_checkpoint.py RUN_DIR`` on a run folder with a checkpoint
(the bigger its cache, the more it shows). Both ways are timed side by side in one process,
minimum over ``--repeat`` rounds:

* whole: the state as plain data, the cache's entries all encoded again (evobt before the
  engine kept the texts);
* kept: the cache as the engine now hands it over, every entry's text kept from earlier
  checkpoints but the last generation's ``--new`` entries, which are encoded.

Both give the same text (checked). Printed: cache entries, text size, milliseconds each.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from evobt.evo.checkpoint import checkpoint_text, json_list, json_text, load_checkpoint


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--new", type=int, default=100, help="entries new since the last checkpoint")
    args = ap.parse_args(argv)
    state = load_checkpoint(args.run_dir)
    cache = state["cache"]
    old = [json_text(e) for e in cache[: max(0, len(cache) - args.new)]]
    whole_s, kept_s = [], []
    for _ in range(args.repeat):
        t = time.perf_counter()
        whole = checkpoint_text(state)
        whole_s.append(time.perf_counter() - t)
        t = time.perf_counter()
        texts = old + [json_text(e) for e in cache[len(old) :]]
        kept = checkpoint_text({**state, "cache": json_list(texts)})
        kept_s.append(time.perf_counter() - t)
        assert kept == whole
    print(
        f"cache entries {len(cache)}, checkpoint {len(whole) / 1e6:.1f} MB: "
        f"whole {min(whole_s) * 1e3:.0f} ms, kept texts {min(kept_s) * 1e3:.0f} ms "
        f"({min(whole_s) / min(kept_s):.1f}x)"
    )


if __name__ == "__main__":
    main()
