#!/usr/bin/env python3
"""Charts a `mapray sweep` CSV: error (RMSE) against time, one point per configuration,
with the Pareto front (no other point is both faster and more accurate) marked and joined.

Usage: plot_sweep.py SWEEP.csv OUT.png [--title TITLE]

The varied settings are the columns before `time_s`; each point is labelled with them.
Needs matplotlib only (Debian: python3-matplotlib). The PNG is written to a temporary name
and renamed, so a failure leaves no partial chart.
"""

import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display on build machines
import matplotlib.pyplot as plt  # noqa: E402  (must follow the backend choice)


def read_rows(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        fields = reader.fieldnames or []
        if "time_s" not in fields or "rmse" not in fields:
            raise ValueError(f"{path}: expected columns time_s and rmse, got {fields}")
        varied = fields[: fields.index("time_s")]
        rows = []
        for line, row in enumerate(reader, start=2):
            try:
                time_s = float(row["time_s"])
                rmse = float(row["rmse"])
            except (TypeError, ValueError):
                raise ValueError(f"{path}:{line}: time_s and rmse must be numbers")
            if not (math.isfinite(time_s) and math.isfinite(rmse)):
                continue  # a NaN film cannot be placed on the chart
            label = ", ".join(row[v] for v in varied) if len(varied) == 1 else ", ".join(
                f"{v.rsplit('.', 1)[-1]}={row[v]}" for v in varied)
            rows.append((time_s, rmse, label))
    if not rows:
        raise ValueError(f"{path}: no rows with finite time_s and rmse")
    return varied, rows


def pareto_front(points):
    """Indices of the points no other point dominates (<= in time and error, < in one),
    sorted by time."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best_error = [], math.inf
    for i in order:
        if points[i][1] < best_error:
            front.append(i)
            best_error = points[i][1]
    return front


def plot(varied, rows, out_path, title):
    times = [r[0] for r in rows]
    errors = [r[1] for r in rows]
    front = pareto_front([(t, e) for t, e, _ in rows])

    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=120)
    ax.scatter(times, errors, color="#888888", zorder=2, label="configuration")
    ax.plot([times[i] for i in front], [errors[i] for i in front], "-o", color="#c0392b",
            zorder=3, label="Pareto front (min time, min error)")
    # Configurations that land on the same point (the varied setting had no effect) share
    # one label instead of overprinting each other.
    labels = {}
    for t, e, label in rows:
        labels.setdefault((t, e), []).append(label)
    for (t, e), names in labels.items():
        ax.annotate(" | ".join(names), (t, e), textcoords="offset points", xytext=(5, 4),
                    fontsize=8)

    # A log axis shows errors spanning decades, but it cannot hold a zero error.
    if min(errors) > 0 and max(errors) > min(errors):
        ax.set_yscale("log")
    ax.set_xlabel("time (s, build + render)")
    ax.set_ylabel("RMSE vs reference (linear radiance)")
    ax.set_title(title + ("\nvaried: " + ", ".join(varied) if varied else ""))
    ax.grid(True, which="both", alpha=0.3)
    ax.margins(x=0.15, y=0.1)  # room for the labels of the outermost points
    # Below the axes, where it cannot cover a point or a label.
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2, fontsize=8,
              frameon=False)
    fig.tight_layout()

    temporary = out_path + ".tmp"
    try:
        fig.savefig(temporary, format="png")
        os.replace(temporary, out_path)
    finally:
        plt.close(fig)
        if os.path.exists(temporary):
            os.remove(temporary)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("csv", help="sweep.csv written by `mapray sweep`")
    parser.add_argument("png", help="chart to write")
    parser.add_argument("--title", help="chart title (default: the CSV's folder name)")
    args = parser.parse_args()
    title = args.title or os.path.basename(os.path.dirname(os.path.abspath(args.csv)))
    try:
        varied, rows = read_rows(args.csv)
        plot(varied, rows, args.png, "sweep: " + title)
    except (OSError, ValueError) as e:
        print(f"plot_sweep: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
