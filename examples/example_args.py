"""The command line the examples share: --quick (short runs), --out (the figure), --threads."""
import argparse


def arguments(doc, figure, quick_help):
    """The examples' arguments: `doc` the script's docstring, `figure` its PNG's default name."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help=quick_help)
    parser.add_argument("--out", default=figure, help="the figure (PNG)")
    parser.add_argument("--threads", type=int, default=None, help="worker threads (default: all cores)")
    return parser.parse_args()
