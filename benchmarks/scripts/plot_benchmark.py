#!/usr/bin/env python3
"""Planner-Arena-style plots of an OMPL benchmark database (the SQLite file written by
ompl_benchmark_statistics): per experiment, a box plot of solve time, success-rate bars and,
when the runs table has them, box plots of extra per-run properties.

    plot_benchmark.py DB OUT_PREFIX [--property COLUMN ...]

Writes OUT_PREFIX_<experiment>.png, one figure per experiment."""
import argparse
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("db")
    parser.add_argument("out_prefix")
    parser.add_argument("--property", action="append", default=[],
                        help="extra runs column to plot (e.g. 'max_constraint_violation')")
    args = parser.parse_args()
    try:
        con = sqlite3.connect(f"file:{args.db}?mode=ro", uri=True)
        experiments = con.execute("SELECT id, name FROM experiments").fetchall()
    except sqlite3.Error as error:
        sys.exit(f"plot_benchmark.py: cannot read '{args.db}': {error}")
    columns = {row[1] for row in con.execute("PRAGMA table_info(runs)")}
    extra = [p for p in args.property if p in columns]
    for missing in sorted(set(args.property) - set(extra)):
        print(f"plot_benchmark.py: '{args.db}' runs table has no column '{missing}', skipped", file=sys.stderr)
    for exp_id, exp_name in experiments:
        planners = con.execute(
            "SELECT DISTINCT p.id, p.name FROM plannerConfigs p JOIN runs r ON r.plannerid = p.id "
            "WHERE r.experimentid = ? ORDER BY p.id", (exp_id,)).fetchall()
        if not planners:
            continue
        names = [name.replace("geometric_", "") for _, name in planners]
        panels = 2 + len(extra)
        fig, axes = plt.subplots(1, panels, figsize=(4.2 * panels, 4.2))
        times, success = [], []
        for pid, _ in planners:
            rows = con.execute("SELECT time, solved FROM runs WHERE experimentid = ? AND plannerid = ?",
                               (exp_id, pid)).fetchall()
            times.append([t for t, _ in rows if t is not None])
            success.append(100.0 * sum(1 for _, s in rows if s) / max(1, len(rows)))
        axes[0].boxplot(times, labels=names)
        axes[0].set_ylabel("time (s)")
        axes[0].set_title("solve time")
        axes[1].bar(range(len(names)), success, tick_label=names, color="tab:green")
        axes[1].set_ylim(0, 100)
        axes[1].set_ylabel("solved (%)")
        axes[1].set_title("success rate")
        for ax, column in zip(axes[2:], extra):
            values = []
            for pid, _ in planners:
                values.append([v for (v,) in con.execute(
                    f'SELECT "{column}" FROM runs WHERE experimentid = ? AND plannerid = ?', (exp_id, pid))
                    if v is not None])
            ax.boxplot(values, labels=names)
            ax.set_title(column.replace("_", " "))
        for ax in axes:
            for label in ax.get_xticklabels():
                label.set_rotation(20)
                label.set_horizontalalignment("right")
        fig.suptitle(exp_name)
        fig.tight_layout()
        safe = "".join(c if c.isalnum() else "_" for c in exp_name)
        fig.savefig(f"{args.out_prefix}_{safe}.png", dpi=110)
        plt.close(fig)
        print(f"{args.out_prefix}_{safe}.png")


if __name__ == "__main__":
    main()
