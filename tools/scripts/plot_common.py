"""What the kuka-kdl plot scripts share: the command line (one output folder, and --describe), matplotlib
without a display, reading a CSV of samples decimated to what a figure can show, the values a job's summary
says are assumed, and saving a figure through a temporary file and a rename. Every failure is a message on
stderr and exit code 2.

With --describe after the folder, each saved figure is also described on stdout, one JSON object a line:
its file, title, the texts written on the figure, every axes' title, axis labels and legend entries, and the
label of every colour bar (what the tests check: labels with units, "assumed" exactly where the summary says
so)."""
import csv
import json
import os
import sys
import textwrap

MAX_POINTS = 4000  # rows kept per curve: a figure is about 1000 pixels wide
_describe = False  # --describe: save() also prints what each figure says


class PlotError(Exception):
    """A missing input or library; main() prints it and exits 2."""


def output_dir(argv, script):
    """The folder of `script DIR [--describe]`."""
    global _describe
    args = argv[1:]
    _describe = "--describe" in args[1:]
    if len(args) not in (1, 2) or (len(args) == 2 and not _describe) or args[0].startswith("--"):
        raise PlotError(f"usage: {script} DIR [--describe]")
    return args[0]


def read_json(path):
    """The object of a JSON file; PlotError if it cannot be read."""
    try:
        with open(path) as f:
            value = json.load(f)
    except (OSError, ValueError) as e:
        raise PlotError(f"{path}: {e}")
    if not isinstance(value, dict):
        raise PlotError(f"{path}: not a JSON object")
    return value


def assumed(summary):
    """The summary's "assumed" object (key -> one-line explanation), {} when it has none (older folders)."""
    a = summary.get("assumed") if isinstance(summary, dict) else None
    return {str(k): str(v) for k, v in a.items()} if isinstance(a, dict) else {}


def assumed_suffix(what, key, assumptions):
    """what + " (assumed)" when the summary says the value `key` is assumed, else what."""
    return f"{what} (assumed)" if key in assumptions else what


def assumed_lines(assumptions, keys=None):
    """The explanations of the assumed values among keys (or all), each "assumed: ..."."""
    return [f"assumed: {assumptions[k]}" for k in (keys or sorted(assumptions)) if k in assumptions]


def foot_note(fig, lines, fontsize=7):
    """Writes lines at the foot of fig, wrapped to its width; returns the fraction of its height they take
    (0 for none), for tight_layout's rect."""
    if not lines:
        return 0.0
    width = max(20, int(fig.get_figwidth() * 72 / (0.55 * fontsize)))  # characters a line holds
    wrapped = [w for line in lines for w in textwrap.wrap(line, width, subsequent_indent="  ")]
    fig.text(0.01, 0.005, "\n".join(wrapped), ha="left", va="bottom", fontsize=fontsize, color="0.3")
    return (len(wrapped) * 1.25 * fontsize / 72 + 0.05) / fig.get_figheight()


def note_assumed(fig, assumptions, keys=None):
    """foot_note of the assumed values among keys (or all)."""
    return foot_note(fig, assumed_lines(assumptions, keys))


def pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        raise PlotError(f"python3-matplotlib is not installed ({e})")
    return plt


def read_samples(path, group=None, max_points=MAX_POINTS):
    """The rows of a CSV as dicts, at most about max_points of them, evenly spaced, plus the first and
    last row of every run of equal values in the column `group` (the ends of each move)."""
    try:
        with open(path, newline="") as f:
            header = next(csv.reader([f.readline()]), None)
            count = sum(1 for _ in f)
            if not header or count == 0:
                raise PlotError(f"{path}: no samples")
            stride = max(1, -(-count // max_points))
            g = header.index(group) if group in header else None
            f.seek(0)
            f.readline()
            kept, previous, last_line, last_key = [], None, None, None
            for k, line in enumerate(f):
                key = line.split(",", g + 1)[g] if g is not None else None
                boundary = g is not None and key != last_key
                if boundary and last_line is not None and previous != k - 1:
                    kept.append(last_line)  # the last row of the run that ends here
                if k % stride == 0 or boundary or k == count - 1:
                    kept.append(line)
                    previous = k
                last_line, last_key = line, key
    except OSError as e:
        raise PlotError(f"{path}: {e.strerror}")
    except (ValueError, IndexError) as e:
        raise PlotError(f"{path}: not a CSV of samples ({e})")
    return list(csv.DictReader(kept, fieldnames=header))


def _axes_text(ax):
    """The words of one axes: title, axis labels (z too for 3-D), legend entries."""
    d = {"title": ax.get_title(), "xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel()}
    if hasattr(ax, "get_zlabel"):
        d["zlabel"] = ax.get_zlabel()
    legend = ax.get_legend()
    d["legend"] = [t.get_text() for t in legend.get_texts()] if legend else []
    return d


def describe(fig, path):
    """What the figure says, as a dict: file, title, texts, axes (not the colour bars'), colorbars (labels)."""
    colorbars, axes = [], []
    for ax in fig.axes:
        cb = getattr(ax, "_colorbar", None)
        if cb is not None:
            colorbars.append(ax.get_ylabel() if cb.orientation == "vertical" else ax.get_xlabel())
        else:
            axes.append(_axes_text(ax))
    title = fig._suptitle.get_text() if fig._suptitle is not None else ""
    return {"file": os.path.basename(path), "title": title, "texts": [t.get_text() for t in fig.texts if t is not
                                                                      fig._suptitle],
            "axes": axes, "colorbars": colorbars}


def save(plt, fig, path, dpi=110):
    """Writes the figure to a temporary name beside path and renames it: a kill never leaves a partial PNG.
    With --describe, also prints describe(fig) as one JSON line."""
    if _describe:
        print(json.dumps(describe(fig, path)), flush=True)
    tmp = os.path.join(os.path.dirname(path) or ".", f".{os.path.basename(path)}.tmp.{os.getpid()}")
    try:
        fig.savefig(tmp, dpi=dpi, format="png")
        os.replace(tmp, path)
    except OSError as e:
        raise PlotError(f"{path}: {e.strerror}")
    finally:
        plt.close(fig)
        if os.path.exists(tmp):
            os.remove(tmp)


def run(main, script):
    """Calls main(sys.argv); a PlotError becomes 'script: message' on stderr and exit code 2."""
    try:
        sys.exit(main(sys.argv))
    except PlotError as e:
        print(f"{os.path.basename(script)}: {e}", file=sys.stderr)
        sys.exit(2)
