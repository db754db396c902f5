"""lsa data {all,plane,cr5}: simulate the SYNTHETIC cohorts (`make data`).

Each cohort is logged from the study worlds (pymunk's PlaneWorld, pybullet's ArmWorld), then
checked against the same cohort on the compiled engine (``lsa.sim.studies.agreement``) on its
free-space frames; a cohort that drifts from its twin beyond ``TOLERANCES`` fails the command.
"""

from __future__ import annotations

from pathlib import Path

from lsa import cli
from lsa.data import logs
from lsa.sim.studies import TOLERANCES, agreement
from lsa.study.synthetic import DIGESTS, SYNTHETIC_ROOT, check_digests, designs, generate

DEFAULT_SEED = 2026


def main(argv=None) -> int:
    parser = cli.parser("data", __doc__.split(": ")[1])
    parser.add_argument("study", choices=["all", *designs()])
    parser.add_argument("--root", type=Path, default=SYNTHETIC_ROOT)
    parser.add_argument("--participants", type=int, help="cohort size (default: the paper's)")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED)
    parser.add_argument("--regenerate", action="store_true", help="rewrite existing synthetic participants")
    args = parser.parse_args(argv)
    for name in designs() if args.study == "all" else [args.study]:
        done = generate(name, args.root, args.participants, args.seed, args.regenerate)
        print(f"{name}: simulated {len(done)} participant(s) into {args.root / name}")
        folder = args.root / name
        if args.seed == DEFAULT_SEED:
            changed = check_digests(name, args.root)
            if changed:
                raise SystemExit(f"{name}: {', '.join(changed)} differ from the bytes in {DIGESTS.name} (same seed, "
                                 "same bytes); a change to the simulation must come with new digests")
            print(f"{name}: every participant's bytes match {DIGESTS.name}")
        check = agreement(name, logs.load_trials(folder), logs.load_frames(folder), seed=args.seed)
        print(check.line())
        if not check.holds():
            raise SystemExit(f"{name}: the logged cohort and the engine disagree beyond the tolerance "
                             f"({TOLERANCES[name][0]:g} {check.unit}: {TOLERANCES[name][1]})")
    return 0
