#!/usr/bin/env python3
"""Scoring benchmark (same as `dock-tools bench-score`): synthesises a full-study results log (every
method of the table: 97,200 runs) and times reading + scoring it. Run with the project venv: .venv/bin/python tools/bench_score.py"""

import sys

from libdock_tools.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench-score"] + sys.argv[1:]))
