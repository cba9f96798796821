"""``python -m paper_checks [options]`` is ``predinfo check [options]``."""

import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main(["check", *sys.argv[1:]]))
