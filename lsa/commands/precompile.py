"""lsa precompile: compile the engines once into the shared cache every kernel reads.

Run by ``make setup`` and when the class server starts (``lsa.sim.cache`` says where the folder
is and how a student's kernel reads it). Compiles what a synthetic cohort, a sweep and the
what-if apps run (both studies, over all cores and on one thread), then marks the folder
complete; quick when it already is. The rest of the engine (``Engine.step`` and its thin wrapper ``lsa.sim.batch``, the
fitting stack) still compile on first use.
"""

from __future__ import annotations

import sys
import time

from lsa.sim import cache


def build() -> float:
    """Compile the engines into this process's cache folder and mark it complete; the seconds taken."""
    from lsa.sim.studies import simulate_study

    start = time.perf_counter()
    for study in ("plane", "cr5"):
        for parallel in (True, False):
            simulate_study(study, participants=1, per_condition=1, parallel=parallel)
    folder, _ = cache.folders()
    (folder / cache.COMPLETE).write_text(f"built {time.strftime('%Y-%m-%d %H:%M:%S')} by {sys.executable}\n")
    return time.perf_counter() - start


def main(argv=None) -> int:
    if (argv := list(sys.argv[1:] if argv is None else argv)) in (["-h"], ["--help"]):
        print(__doc__.strip().splitlines()[0].replace("``", ""))
        return 0
    if argv:
        print(f"lsa precompile takes no arguments, got {' '.join(argv)!r} "
              f"(name the folder with {cache.SETTING})", file=sys.stderr)
        return 2
    folder, shared = cache.folders()
    if folder != shared:
        print(f"lsa precompile: cannot write the shared engine cache {shared} (set {cache.SETTING} to a writable folder)",
              file=sys.stderr)
        return 2
    if (folder / cache.COMPLETE).is_file():
        print(f"compiled engines already in {folder}")
        return 0
    cache.prune(folder)
    print(f"compiled engines into {folder} in {build():.0f} s")
    return 0

