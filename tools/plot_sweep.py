#!/usr/bin/env python3
"""Charts a `mapray sweep` CSV: error (RMSE) against time, one point per configuration,
with the Pareto front (no other point is both faster and more accurate) marked and joined.

Usage: plot_sweep.py SWEEP.csv OUT.png [--title TITLE] [--x COLUMN] [--y COLUMN[,COLUMN...]]
                    [--group COLUMN]

The varied settings are the columns before `time_s`; each point is labelled with them.
--x and --y pick other columns (default time_s and rmse). When --x is a varied setting, each
--y column is drawn as a line against it instead (e.g. a bias sweep's false shadow and false
lit fractions: acne on one side, peter-panning on the other). --group COLUMN (a varied
setting) draws one coloured line per value of it, the points labelled with the other settings
(e.g. map resolution along lines of one PCF size each).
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


def read_rows(path, x_column="time_s", y_columns=("rmse",), group=None):
    """(varied columns, rows): each row is (x, [y...], label, group value)."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        fields = reader.fieldnames or []
        if "time_s" not in fields:
            raise ValueError(f"{path}: expected a time_s column, got {fields}")
        for column in (x_column, *y_columns, *([group] if group else [])):
            if column not in fields:
                raise ValueError(f"{path}: no column {column!r}; the columns are {fields}")
        varied = fields[: fields.index("time_s")]
        raw = []
        for line, row in enumerate(reader, start=2):
            try:
                x = float(row[x_column])
                ys = [float(row[c]) for c in y_columns]
            except (TypeError, ValueError):
                raise ValueError(f"{path}:{line}: {x_column} and {', '.join(y_columns)} must be "
                                 "numbers")
            if not all(math.isfinite(v) for v in (x, *ys)):
                continue  # a NaN film cannot be placed on the chart
            raw.append((x, ys, row))
    # Labels name the settings that change between points (not a --vary with one value).
    named = [v for v in varied if v != group and len({r[v] for _, _, r in raw}) > 1]
    rows = []
    for x, ys, row in raw:
        label = ", ".join(row[v] for v in named) if len(named) == 1 else ", ".join(
            f"{v.rsplit('.', 1)[-1]}={row[v]}" for v in named)
        rows.append((x, ys, label, row[group] if group else None))
    varied = [v for v in varied if len({r[v] for _, _, r in raw}) > 1] or varied
    if not rows:
        raise ValueError(f"{path}: no rows with finite {x_column} and {', '.join(y_columns)}")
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


def axis_label(column):
    if column == "time_s":
        return "time (s, build + render)"
    if column == "rmse":
        return "RMSE vs reference (linear radiance)"
    return column


def plot(varied, rows, out_path, title, x_column="time_s", y_columns=("rmse",), group=None):
    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=120)
    xs = [r[0] for r in rows]
    all_ys = [y for r in rows for y in r[1]]
    if group:
        values = []
        for r in rows:
            if r[3] not in values:
                values.append(r[3])
        for value in values:
            members = [r for r in rows if r[3] == value]  # the sweep's order of the others
            ax.plot([r[0] for r in members], [r[1][0] for r in members], "-o", zorder=3,
                    label=f"{group.rsplit('.', 1)[-1]} = {value}")
        # The other settings once per x (the lines share them), above the highest point.
        tops = {}
        for x, ys, label, _ in rows:
            if label not in tops or ys[0] > tops[label][1]:
                tops[label] = (x, ys[0])
        for label, (x, y) in tops.items():
            ax.annotate(label, (x, y), textcoords="offset points", xytext=(0, 8), fontsize=8,
                        ha="center")
        if min(xs) > 0 and max(xs) > 10 * min(xs):
            ax.set_xscale("log")
    elif x_column in varied:
        # A setting on x: one line per measured column, in the setting's order.
        order = sorted(range(len(rows)), key=lambda i: rows[i][0])
        for k, column in enumerate(y_columns):
            ax.plot([xs[i] for i in order], [rows[i][1][k] for i in order], "-o",
                    label=column, zorder=3)
        positive_x = [x for x in xs if x > 0]
        if positive_x and max(positive_x) > 100 * min(positive_x):  # settings spanning decades
            ax.set_xscale("symlog", linthresh=min(positive_x))
    else:
        points = [(r[0], r[1][0]) for r in rows]
        front = pareto_front(points)
        ax.scatter([p[0] for p in points], [p[1] for p in points], color="#888888", zorder=2,
                   label="configuration")
        ax.plot([points[i][0] for i in front], [points[i][1] for i in front], "-o",
                color="#c0392b", zorder=3, label="Pareto front (min x, min error)")
        # Configurations that land on the same point (the varied setting had no effect) share
        # one label instead of overprinting each other.
        labels = {}
        for x, ys, label, _ in rows:
            labels.setdefault((x, ys[0]), []).append(label)
        for (x, y), names in labels.items():
            ax.annotate(" | ".join(names), (x, y), textcoords="offset points", xytext=(5, 4),
                        fontsize=8)

    # A log axis shows errors spanning decades, but it cannot hold a zero error.
    positive = [y for y in all_ys if y > 0]
    if positive and len(positive) == len(all_ys) and max(all_ys) > min(all_ys):
        ax.set_yscale("log")
    elif positive and max(positive) > 100 * min(positive):
        ax.set_yscale("symlog", linthresh=min(positive))
    ax.set_xlabel(axis_label(x_column))
    ax.set_ylabel(axis_label(y_columns[0]) if len(y_columns) == 1 else "fraction of points")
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
    parser.add_argument("--x", default="time_s", help="column on x (default time_s)")
    parser.add_argument("--y", default="rmse", help="column(s) on y, comma-separated")
    parser.add_argument("--group", help="a varied column: one line per value")
    args = parser.parse_args()
    title = args.title or os.path.basename(os.path.dirname(os.path.abspath(args.csv)))
    y_columns = tuple(c for c in args.y.split(",") if c)
    try:
        if not y_columns:
            raise ValueError("--y names no column")
        if args.group and len(y_columns) != 1:
            raise ValueError("--group draws one --y column")
        varied, rows = read_rows(args.csv, args.x, y_columns, args.group)
        if args.group and args.group not in varied:
            raise ValueError(f"--group {args.group} is not a varied setting ({varied})")
        plot(varied, rows, args.png, "sweep: " + title, args.x, y_columns, args.group)
    except (OSError, ValueError) as e:
        print(f"plot_sweep: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
