#!/usr/bin/python3
"""Plots `lucerna bench --json` runs: median frame time against point lights, log-log, one line per mode and run.

    scripts/plot_bench.py run.json [more.json ...] -o plot.png|svg|pdf [--label NAME ...] [--title TEXT]
    scripts/plot_bench.py run.json --x msaa -o msaa.png   # a run with --msaa 1,4: frame time against samples

Several runs are overlaid (llvmpipe vs a GPU, before vs after a change): colour and marker say the mode, the line
style says the run, and the legend names run and mode. Whiskers span min-max; a hollow marker means that mode's
image differs from the run's reference (forward unless --reference) beyond its tolerance. A 0-light row (the floor:
no point lights) has no place on a log x axis, so it is drawn as a dashed horizontal line in its mode's colour. The
legend sits outside the axes so it never hides data. With `--x msaa` (runs with `lucerna bench --msaa 1,4`) the x axis
is the samples per pixel instead: one line per mode and light count, the trade-off MSAA decides (forward pays for
the larger targets, deferred for them and for shading its edge pixels per sample). `--check` only tests that matplotlib can be imported (exit
status 3 when it cannot).

Uses Debian's python3-matplotlib (scripts/setup.sh installs it); run with /usr/bin/python3 where another python3
comes first on PATH.
"""
import argparse
import json
import os
import sys

NO_MATPLOTLIB = 3
INSTALL = "install python3-matplotlib (Debian: apt-get install python3-matplotlib, or scripts/setup.sh)"

# Used for JSON written before modes carried their plot colour (src/app/bench/bench_modes.cpp has the same).
FALLBACK_COLOURS = {"forward": "#1f77b4", "forward-multipass": "#ff7f0e", "deferred": "#2ca02c"}
EXTRA_COLOURS = ["#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"]
MARKERS = ["o", "s", "D", "^", "v", "<", ">", "p", "h"]
RUN_STYLES = ["-", "-.", ":", (0, (3, 1, 1, 1, 1, 1))]
FLOOR_STYLE = (0, (6, 4))


class BadInput(Exception):
    pass


def import_pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        matplotlib.rcParams["svg.fonttype"] = "none"  # SVG text stays text (searchable, smaller)
        import matplotlib.pyplot as plt
        from matplotlib.lines import Line2D
        from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter
    except ImportError as e:
        print(f"plot_bench.py: cannot import matplotlib ({e}) with {sys.executable}: {INSTALL}", file=sys.stderr)
        sys.exit(NO_MATPLOTLIB)
    return plt, Line2D, FuncFormatter, LogLocator, NullFormatter


def at(obj, path, file, *keys, kind=None):
    """obj[k0][k1]... with an error naming the file and the JSON path when a key is missing or of the wrong type."""
    for key in keys:
        where = f"{path}[{key}]" if isinstance(key, int) else f"{path}.{key}"
        try:
            obj = obj[key]
        except (KeyError, IndexError, TypeError):
            raise BadInput(f"{file}: {where}: missing (is this a `lucerna bench --json` file?)")
        path = where
    if kind is not None and not isinstance(obj, kind):
        raise BadInput(f"{file}: {path}: expected {kind.__name__ if isinstance(kind, type) else 'a number'}")
    return obj


def load_run(file):
    try:
        with open(file, encoding="utf-8") as f:
            data = json.load(f)
    except OSError as e:
        raise BadInput(f"{file}: cannot read ({e.strerror})")
    except json.JSONDecodeError as e:
        raise BadInput(f"{file}:{e.lineno}: not valid JSON ({e.msg})")
    if not isinstance(data, dict) or data.get("tool") != "lucerna bench":
        raise BadInput(f"{file}: not a lucerna bench JSON (no \"tool\": \"lucerna bench\")")
    number = (int, float)
    env = at(data, "$", file, "environment", kind=dict)
    config = at(data, "$", file, "config", kind=dict)
    modes = []
    for i, m in enumerate(at(config, "$.config", file, "modes", kind=list)):
        modes.append({"name": at(m, f"$.config.modes[{i}]", file, "name", kind=str), "colour": m.get("plot_colour")})
    points = []
    for i, r in enumerate(at(data, "$", file, "results", kind=list)):
        p = f"$.results[{i}]"
        if at(r, p, file, "skipped", kind=bool):
            continue
        image = at(r, p, file, "image", kind=dict)
        mode = at(r, p, file, "mode", kind=str)
        points.append(
            {
                "mode": mode,
                # mode + environment / shadows variant ("forward +studio -shadows"); older files have only the mode
                "label": r.get("label", mode) if isinstance(r.get("label", mode), str) else mode,
                "lights": at(r, p, file, "lights", kind=int),
                "median": at(r, p, file, "frame_ms", "median", kind=number),
                "min": at(r, p, file, "frame_ms", "min", kind=number),
                "max": at(r, p, file, "frame_ms", "max", kind=number),
                "count": at(r, p, file, "frame_ms", "count", kind=int),
                "differs": not image.get("reference", False) and not image.get("matches", True),
                "msaa": r.get("msaa", 1) if isinstance(r.get("msaa", 1), int) else 1,
            }
        )
    return {
        "file": file,
        "renderer": str(env.get("gl_renderer", "?")),
        "threads": str(env.get("lp_num_threads") or f"{env.get('cpu_threads', '?')} CPU threads"),
        "lp_num_threads": bool(env.get("lp_num_threads")),
        "commit": str(env.get("commit", "?")) + ("+" if env.get("tree_modified") else ""),
        "scene": str(config.get("scene", "?")),
        "size": f"{config.get('width', '?')}x{config.get('height', '?')}",
        "radius": config.get("light_radius_scale"),
        "per_pixel": config.get("target_lights_per_pixel"),
        "modes": modes,
        "points": points,
    }


def short_renderer(name):
    return name if len(name) <= 48 else name[:45] + "..."


def compact_renderer(name):
    """"llvmpipe (LLVM 15.0.6, 256 bits)" -> "llvmpipe", "NVIDIA H100 80GB HBM3/PCIe/SSE2" -> "NVIDIA H100 80GB HBM3"."""
    return name.split(" (")[0].split("/")[0].strip() or name


def run_labels(runs, given):
    """The user's labels, else whatever tells the runs apart (renderer, commit, scene, size), else the file names."""
    if given:
        if len(given) != len(runs):
            raise BadInput(f"--label given {len(given)} times for {len(runs)} runs")
        return given
    if len(runs) == 1:
        return [""]
    fields = [("renderer", compact_renderer), ("commit", str), ("scene", str), ("size", str)]
    parts = [[] for _ in runs]
    for key, fmt in fields:
        if len({r[key] for r in runs}) > 1:
            for i, r in enumerate(runs):
                parts[i].append(fmt(r[key]))
    labels = [" ".join(p) for p in parts]
    if len(set(labels)) < len(runs):
        labels = [os.path.splitext(os.path.basename(r["file"]))[0] for r in runs]
    if len(set(labels)) < len(runs):
        labels = [f"run {i + 1}" for i in range(len(runs))]
    return labels


def describe(run):
    counts = [p["count"] for p in run["points"]]
    fewest, most = (min(counts), max(counts)) if counts else (0, 0)
    frames = str(most) if fewest == most else f"{fewest}-{most}"
    if run["per_pixel"]:
        lights = f"radius for {run['per_pixel']:.3g} lights/pixel"
    elif run["radius"] is not None:
        lights = f"radius {run['radius']:.3g} x scene radius"
    else:
        lights = "radius unknown"
    threads = f"LP_NUM_THREADS={run['threads']}" if run["lp_num_threads"] else run["threads"]
    return (
        f"{short_renderer(run['renderer'])}, {threads}, commit {run['commit']}",
        f"median of {frames} frame{'' if most == 1 else 's'} (whiskers: min-max); {lights}",
    )


def plot(runs, labels, out, title):
    plt, Line2D, FuncFormatter, LogLocator, NullFormatter = import_pyplot()
    fig, ax = plt.subplots(figsize=(10.5, 6.0), dpi=100)

    # One colour and marker per mode name across all runs, in first-seen registry order.
    mode_names = []
    colours = {}
    for run in runs:
        for m in run["modes"]:
            if m["name"] not in mode_names:
                mode_names.append(m["name"])
                colours[m["name"]] = m["colour"] or FALLBACK_COLOURS.get(m["name"])
    extra = iter(EXTRA_COLOURS * 4)
    for name in mode_names:
        colours[name] = colours[name] or next(extra)
    markers = {name: MARKERS[i % len(MARKERS)] for i, name in enumerate(mode_names)}

    handles = []
    any_hollow = False
    xs_seen = set()
    for k, (run, label) in enumerate(zip(runs, labels)):
        prefix = f"{label}: " if label else ""
        # One line per row label: a mode's variants (environment, shadows on/off) share its colour and marker and
        # take the next line styles.
        series = []
        for name in [m["name"] for m in run["modes"]]:
            for p in run["points"]:
                if p["mode"] == name and (name, p["label"]) not in series:
                    series.append((name, p["label"]))
        for name, series_label in series:
            variant = [s for s in series if s[0] == name].index((name, series_label))
            style = RUN_STYLES[(k + variant) % len(RUN_STYLES)]
            pts = sorted((p for p in run["points"] if p["label"] == series_label), key=lambda p: p["lights"])
            colour = colours[name]
            floor = [p for p in pts if p["lights"] == 0]
            pts = [p for p in pts if p["lights"] > 0 and p["median"] > 0]
            if pts:
                xs = [p["lights"] for p in pts]
                ys = [p["median"] for p in pts]
                xs_seen.update(xs)
                low = [max(p["median"] - p["min"], 0) for p in pts]
                high = [max(p["max"] - p["median"], 0) for p in pts]
                ax.errorbar(xs, ys, yerr=[low, high], fmt="none", ecolor=colour, alpha=0.55, capsize=3, lw=1.2)
                ax.plot(xs, ys, color=colour, linestyle=style, lw=2.2, zorder=3)
                for p in pts:
                    any_hollow |= p["differs"]
                    ax.plot(p["lights"], p["median"], marker=markers[name], ms=7, color=colour, mec=colour, mew=1.8,
                            mfc="white" if p["differs"] else colour, linestyle="none", zorder=4)
                handles.append(Line2D([], [], color=colour, linestyle=style, lw=2.2, marker=markers[name], ms=7,
                                      label=prefix + series_label))
            if floor and floor[0]["median"] > 0:
                ax.axhline(floor[0]["median"], color=colour, linestyle=FLOOR_STYLE, lw=1.3, alpha=0.85, zorder=2)
                handles.append(Line2D([], [], color=colour, linestyle=FLOOR_STYLE, lw=1.3,
                                      label=f"{prefix}{series_label}, 0 lights (floor): {floor[0]['median']:.3g} ms"))
    note = "hollow marker: image differs from forward" if any_hollow else None

    ax.set_xscale("log")
    ax.set_yscale("log")
    if xs_seen:
        ticks = sorted(xs_seen)
        ax.set_xticks(ticks)
        ax.set_xlim(ticks[0] / 1.6, ticks[-1] * 1.6)
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())
    low, high = ax.get_ylim()
    if high / low < 100:  # under two decades: label 2 and 5 too, so the axis has numbers to read
        ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.grid(True, which="major", color="#d4d4d4", lw=0.8)
    ax.grid(True, which="minor", color="#eeeeee", lw=0.6)
    ax.set_axisbelow(True)
    ax.set_xlabel("point lights")
    ax.set_ylabel("frame time (ms)")

    scenes = []
    for run in runs:
        s = f"{run['scene']}, {run['size']}"
        if s not in scenes:
            scenes.append(s)
    lines = []
    for run, label in zip(runs, labels):
        a, b = describe(run)
        prefix = f"{label}: " if label and not a.startswith(label) else ""
        lines.append(prefix + a + ("; " + b if len(runs) > 1 else "\n" + b))
    fig.suptitle(title or "Frame time vs point lights: " + " / ".join(scenes), x=0.01, ha="left",
                 fontweight="bold", fontsize=13)
    ax.set_title("\n".join(lines), loc="left", fontsize=9, color="#555555")
    # Outside the axes, so no data is hidden: beside them for one run, below them (a column per run) for several.
    if handles and len(runs) == 1:
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=9,
                  title=note, title_fontsize=9)
    elif handles:
        columns = len(runs) if len(handles) % len(runs) == 0 else 2
        ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.16), borderaxespad=0.0, fontsize=9,
                  ncol=columns, title=note, title_fontsize=9)
        fig.set_size_inches(10.5, 6.0 + 0.22 * -(-len(handles) // columns))  # room for the legend rows
    fig.tight_layout()
    fig.savefig(out, bbox_inches="tight")
    plt.close(fig)


def plot_msaa(runs, labels, out, title):
    """Frame time against samples per pixel: one line per mode (and variant) and light count."""
    plt, Line2D, FuncFormatter, LogLocator, NullFormatter = import_pyplot()
    fig, ax = plt.subplots(figsize=(10.5, 6.0), dpi=100)
    extra = iter(EXTRA_COLOURS * 4)
    handles = []
    samples_seen = set()
    for k, (run, label) in enumerate(zip(runs, labels)):
        prefix = f"{label}: " if label else ""
        colours = {m["name"]: m["colour"] or FALLBACK_COLOURS.get(m["name"]) or next(extra) for m in run["modes"]}
        markers = {m["name"]: MARKERS[i % len(MARKERS)] for i, m in enumerate(run["modes"])}
        counts = sorted({p["lights"] for p in run["points"]})
        series = []
        for p in run["points"]:
            base = p["label"].rsplit(" msaa", 1)[0]
            if (p["mode"], base) not in series:
                series.append((p["mode"], base))
        for mode, base in series:
            for j, lights in enumerate(counts):
                pts = sorted((p for p in run["points"] if p["mode"] == mode and p["lights"] == lights and
                              p["label"].rsplit(" msaa", 1)[0] == base), key=lambda p: p["msaa"])
                if len(pts) < 2:
                    continue
                xs = [p["msaa"] for p in pts]
                samples_seen.update(xs)
                style = RUN_STYLES[(k + j) % len(RUN_STYLES)]
                ax.plot(xs, [p["median"] for p in pts], color=colours[mode], linestyle=style, lw=2.2,
                        marker=markers[mode], ms=7, zorder=3)
                ax.errorbar(xs, [p["median"] for p in pts],
                            yerr=[[max(p["median"] - p["min"], 0) for p in pts],
                                  [max(p["max"] - p["median"], 0) for p in pts]],
                            fmt="none", ecolor=colours[mode], alpha=0.55, capsize=3, lw=1.2)
                ratio = pts[-1]["median"] / pts[0]["median"] if pts[0]["median"] > 0 else 0
                handles.append(Line2D([], [], color=colours[mode], linestyle=style, lw=2.2, marker=markers[mode],
                                      ms=7, label=f"{prefix}{base}, {lights} lights ({ratio:.2f}x at {xs[-1]})"))
    if not handles:
        raise BadInput("no mode has rows at two or more sample counts (run lucerna bench with --msaa 1,4)")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ticks = sorted(samples_seen)
    ax.set_xticks(ticks)
    ax.set_xlim(ticks[0] / 1.3, ticks[-1] * 1.3)
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.grid(True, which="major", color="#d4d4d4", lw=0.8)
    ax.set_axisbelow(True)
    ax.set_xlabel("MSAA samples per pixel")
    ax.set_ylabel("frame time (ms)")
    scenes = sorted({f"{run['scene']}, {run['size']}" for run in runs})
    fig.suptitle(title or "Frame time vs MSAA: " + " / ".join(scenes), x=0.01, ha="left", fontweight="bold",
                 fontsize=13)
    ax.set_title("\n".join(" ".join(describe(run)) for run in runs), loc="left", fontsize=9, color="#555555")
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, bbox_inches="tight")
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="*", metavar="run.json", help="lucerna bench --json files")
    parser.add_argument("-o", "--output", help="the plot: .png, .svg or .pdf")
    parser.add_argument("--label", action="append", default=[], help="a run's legend label, once per run, in order")
    parser.add_argument("--title", help="replace the title")
    parser.add_argument("--x", choices=("lights", "msaa"), default="lights",
                        help="the x axis: point lights (default) or MSAA samples per pixel")
    parser.add_argument("--check", action="store_true", help="only check that matplotlib can be imported")
    args = parser.parse_args(argv)
    if args.check:
        import_pyplot()
        return 0
    if not args.runs or not args.output:
        parser.error("give at least one run.json and -o plot.png|svg|pdf")
    if os.path.splitext(args.output)[1].lower() not in (".png", ".svg", ".pdf"):
        parser.error(f"{args.output}: expected a .png, .svg or .pdf file name")
    try:
        runs = [load_run(f) for f in args.runs]
        draw = plot_msaa if args.x == "msaa" else plot
        draw(runs, run_labels(runs, args.label), args.output, args.title)
    except BadInput as e:
        print(f"plot_bench.py: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"plot_bench.py: {args.output}: cannot write ({e.strerror})", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
