#!/usr/bin/env python3
"""Planner-Arena-style plots of an OMPL benchmark database (the SQLite file written by
ompl_benchmark_statistics): per experiment, a box plot of solve time, success-rate bars, with
--nodes a box plot of the node counts of every planner (the runs column graph_states, which
ompl::tools::Benchmark fills from getPlannerData for any planner) and, when the runs table has
them, box plots of extra per-run properties.

    plot_benchmark.py DB OUT_PREFIX [--nodes [COLUMN]] [--property COLUMN ...]
    plot_benchmark.py DB --output FILE.png [--nodes [COLUMN]] [--property COLUMN ...]

Writes OUT_PREFIX_<experiment>.png, one figure per experiment; with --output, FILE.png (if the
database holds one experiment; with several, FILE_<experiment>.png each). Prints the files
written. Solve times are those of all runs: an unsolved run counts with the time it was given."""
import argparse
import os
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def safe_name(name):
    return "".join(c if c.isalnum() else "_" for c in name)


def column_values(con, column, exp_id, planners):
    values = []
    for pid, _ in planners:
        values.append([v for (v,) in con.execute(
            f'SELECT "{column}" FROM runs WHERE experimentid = ? AND plannerid = ?', (exp_id, pid))
            if v is not None])
    return values


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("db")
    parser.add_argument("out_prefix", nargs="?",
                        help="figures go to OUT_PREFIX_<experiment>.png (required without --output)")
    parser.add_argument("--output", metavar="FILE",
                        help="write the figure to FILE (several experiments: FILE_<experiment>.png)")
    parser.add_argument("--nodes", nargs="?", const="graph_states", default=None, metavar="COLUMN",
                        help="add a box plot of node counts (default column graph_states)")
    parser.add_argument("--property", action="append", default=[],
                        help="extra runs column to plot (e.g. 'max_constraint_violation')")
    args = parser.parse_args()
    if args.out_prefix is None and args.output is None:
        parser.error("give OUT_PREFIX or --output FILE")
    try:
        con = sqlite3.connect(f"file:{args.db}?mode=ro", uri=True)
        experiments = con.execute("SELECT id, name FROM experiments").fetchall()
    except sqlite3.Error as error:
        sys.exit(f"plot_benchmark.py: cannot read '{args.db}': {error}")
    columns = {row[1] for row in con.execute("PRAGMA table_info(runs)")}
    wanted = ([args.nodes] if args.nodes else []) + args.property
    for missing in sorted(set(wanted) - columns):
        print(f"plot_benchmark.py: '{args.db}' runs table has no column '{missing}', skipped", file=sys.stderr)
    nodes = args.nodes if args.nodes in columns else None
    extra = [p for p in args.property if p in columns and p != nodes]
    for exp_id, exp_name in experiments:
        planners = con.execute(
            "SELECT DISTINCT p.id, p.name FROM plannerConfigs p JOIN runs r ON r.plannerid = p.id "
            "WHERE r.experimentid = ? ORDER BY p.id", (exp_id,)).fetchall()
        if not planners:
            continue
        names = [name.replace("geometric_", "") for _, name in planners]
        panels = 2 + (1 if nodes else 0) + len(extra)
        fig, axes = plt.subplots(1, panels, figsize=(4.2 * panels, 4.2), squeeze=False)
        axes = list(axes[0])
        times, success = [], []
        for pid, _ in planners:
            rows = con.execute("SELECT time, solved FROM runs WHERE experimentid = ? AND plannerid = ?",
                               (exp_id, pid)).fetchall()
            times.append([t for t, _ in rows if t is not None])
            success.append(100.0 * sum(1 for _, s in rows if s) / max(1, len(rows)))
        axes[0].boxplot(times, labels=names)
        positive = [t for ts in times for t in ts if t > 0]
        if positive and max(positive) > 100 * min(positive):
            axes[0].set_yscale("log")  # milliseconds and time-outs on one axis, as Planner Arena offers
        axes[0].set_ylabel("time (s)")
        axes[0].set_title("solve time")
        axes[1].bar(range(len(names)), success, tick_label=names, color="tab:green")
        axes[1].set_ylim(0, 100)
        axes[1].set_ylabel("solved (%)")
        axes[1].set_title("success rate")
        panel = 2
        if nodes:
            axes[panel].boxplot(column_values(con, nodes, exp_id, planners), labels=names)
            axes[panel].set_ylabel("nodes")
            axes[panel].set_title("nodes" if nodes == "graph_states" else nodes.replace("_", " "))
            panel += 1
        for ax, column in zip(axes[panel:], extra):
            ax.boxplot(column_values(con, column, exp_id, planners), labels=names)
            ax.set_title(column.replace("_", " "))
        for ax in axes:
            for label in ax.get_xticklabels():
                label.set_rotation(20)
                label.set_horizontalalignment("right")
        fig.suptitle(exp_name)
        fig.tight_layout()
        if args.output and len(experiments) == 1:
            path = args.output
        elif args.output:
            stem, ext = os.path.splitext(args.output)
            path = f"{stem}_{safe_name(exp_name)}{ext or '.png'}"
        else:
            path = f"{args.out_prefix}_{safe_name(exp_name)}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        print(path)


if __name__ == "__main__":
    main()
