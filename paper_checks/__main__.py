"""``python -m paper_checks [options]`` is ``predinfo check [options]``."""

import sys

from .cli import main

if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["check"]:  # ``python -m paper_checks check ...`` reads the same
        args = args[1:]
    sys.exit(main(["check", *args]))
