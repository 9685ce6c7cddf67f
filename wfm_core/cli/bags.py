"""`wfm bag-info`, `bag-eval` and `bag-recover`: what a recorded bag holds, a recorded
replay scored as `evaluate` scores a model, and a bag made whole after its recorder was
killed."""

from __future__ import annotations

import argparse
import sys

from wfm_core.cli.options import data_options, index_type, report_evaluation


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    bi = sub.add_parser("bag-info", help="topics, counts, duration and trials of a recorded bag")
    bi.add_argument("bag", help="bag folder (metadata.yaml + .mcap)")
    bi.add_argument("--forces", action="store_true", help="also print each trial's recorded forces")
    bi.add_argument("--topic", default="/states", help="state-record topic for --forces (default /states)")
    bi.set_defaults(func=cmd_bag_info)

    be = sub.add_parser("bag-eval", help="score a recorded replay against measured trials (as 'evaluate')")
    be.add_argument("bag", help="bag folder of a replay (trial markers and state records)")
    data_options(be)
    be.add_argument("--topic", default="/states", help="state-record topic (default /states)")
    be.add_argument("--muscle", type=index_type, default=0, help="muscle index within the records (default 0)")
    be.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    be.add_argument("--plot", metavar="DIR", help="write measured vs recorded plots to DIR")
    be.set_defaults(func=cmd_bag_eval)

    br = sub.add_parser("bag-recover", help="make a bag whole after its recorder was killed")
    br.add_argument("bag", help="bag folder without metadata.yaml")
    br.set_defaults(func=cmd_bag_recover)


def cmd_bag_info(args: argparse.Namespace) -> int:
    from wfm_core.bags import bag_summary

    s = bag_summary(args.bag)
    print(f"bag: {s.path}\nduration: {s.duration_s:.3f} s\nmessages: {sum(c for _, c in s.topics.values())}")
    print(f"{'topic':<28} {'type':<36} {'count':>8}")
    for topic, (type_name, count) in sorted(s.topics.items()):
        print(f"{topic:<28} {type_name:<36} {count:>8}")
    if s.trials:
        print(f"trials: {len(s.trials)}")
        print(f"{'trial':<8} {'kind':<16} {'speed [mm/s]':>12} {'start [s]':>10} {'end [s]':>10}  notes")
        for t in s.trials:
            gaps = ", ".join(f"gap at {g:.3f} s" for g in t.get("gaps_s", []))
            print(f"{t['trial']:<8} {t.get('kind', '?'):<16} {t.get('speed_mm_s', float('nan')):>12.2f} "
                  f"{t['start_s']:>10.3f} {t['end_s']:>10.3f}  {gaps}")
    for damage in s.damage:
        print(f"damaged: {damage}")
    if s.summary_problem:
        print(f"note: {s.summary_problem}")
    if args.forces:
        from wfm_core.bags.score import forces_table

        print(f"recorded forces on {args.topic} (muscle 0; samples before a gap, finite ones):")
        print(f"{'trial':<8} {'speed [mm/s]':>12} {'start [N]':>10} {'peak [N]':>9} {'end [N]':>9} "
              f"{'peak titin [N]':>14}  problems")

        def num(x, width):
            return f"{'-':>{width}}" if x is None else f"{x:>{width}.3f}"

        for row in forces_table(args.bag, args.topic):
            print(f"{row['trial']:<8} {row['speed_mm_s']:>12.2f} {num(row['start_N'], 10)} {num(row['peak_N'], 9)} "
                  f"{num(row['end_N'], 9)} {num(row['peak_titin_N'], 14)}  {'; '.join(row['problems'])}")
    return 0


def cmd_bag_eval(args: argparse.Namespace) -> int:
    from wfm_core.bags.score import score_bag

    result, experiments, runs = score_bag(args.bag, args.data, args.topic, args.muscle, args.stim_on, args.stim_off)
    for skipped in result["not_scored"]:
        print(f"wfm bag-eval: trial {skipped['trial']} not scored: {'; '.join(skipped['reasons'])}",
              file=sys.stderr)
    return report_evaluation(args, result, experiments, runs, f"{result['model']} | {args.bag}")


def cmd_bag_recover(args: argparse.Namespace) -> int:
    from wfm_core.bags import recover_bag

    r = recover_bag(args.bag)
    if r.already_whole:
        print(f"{args.bag}: whole already (it has its metadata); nothing changed")
        return 0
    partial = f", {r.from_partial_chunk} of them from a chunk cut short" if r.from_partial_chunk else ""
    print(f"recovered {r.messages} messages{partial} into {args.bag} (original kept as {r.original})")
    for skipped in r.skipped:
        print(f"wfm bag-recover: could not recover {skipped}", file=sys.stderr)
    return 0
