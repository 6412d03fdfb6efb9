#!/usr/bin/env python3
"""Scoring benchmark (same as `dock-tools bench-score`): synthesises an 85,050-run results log and
times reading + scoring it. Run with the project venv: .venv/bin/python tools/bench_score.py"""

import sys

from libdock_tools.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench-score"] + sys.argv[1:]))
