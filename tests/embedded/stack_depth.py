#!/usr/bin/env python3
"""Worst-case stack of every *_step function through its libdock callees.

Reads the GCC call-graph files (-fcallgraph-info=su, one .ci per translation unit), where each
defined function carries its own frame ("N bytes (static|dynamic|dynamic,bounded)") and each edge
a direct call. depth(f) = frame(f) + max(depth(callee)) over the callees defined in libdock; a
callee that libdock does not define (libm: sinf, atan2f, ...; compiler-emitted memset) is listed by
name, its own frame not included (it belongs to the C library of the target).

    stack_depth.py <limit-bytes> [--limit FUNCTION=BYTES]... <file.ci>...
Prints one line per *_step: worst-case bytes, the deepest call chain, the external callees on any
path; exits 1 when a step's worst case exceeds its limit (the common one, or the one --limit gives
that function: the go-around supervisor's step wraps a law's, docs/go-around.md), a frame on its
paths is dynamic, or a call is indirect/recursive.
"""
import re
import sys

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r'\\n(\d+) bytes \(([a-z,]+)\)')


def short(name):
    """Static functions are titled 'file.c:name'; keep the function name."""
    return name.rsplit(":", 1)[-1]


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    limit = int(argv[1])
    limits = {}   # function -> its own limit
    paths = []
    args = argv[2:]
    while args:
        if args[0] == "--limit" and len(args) >= 2:
            fn, _, value = args[1].partition("=")
            limits[fn] = int(value)
            args = args[2:]
        else:
            paths.append(args[0])
            args = args[1:]
    frames = {}   # name -> (bytes, kind)
    calls = {}    # name -> set of callee names
    for path in paths:
        with open(path, encoding="utf-8") as f:
            for line in f:
                m = NODE.search(line)
                if m:
                    fr = FRAME.search(m.group(2))
                    if fr:
                        frames[short(m.group(1))] = (int(fr.group(1)), fr.group(2))
                    continue
                m = EDGE.search(line)
                if m:
                    calls.setdefault(short(m.group(1)), set()).add(short(m.group(2)))

    memo = {}

    def depth(fn, stack):
        """(bytes, chain, externals, dynamic) of the worst path from fn."""
        if fn in memo:
            return memo[fn]
        if fn in stack:
            raise RuntimeError("recursion: " + " -> ".join(stack + [fn]))
        own, kind = frames[fn]
        best, chain, externals, dynamic = 0, [], set(), "dynamic" in kind
        for callee in sorted(calls.get(fn, ())):
            if callee == "__indirect_call":
                raise RuntimeError(fn + " makes an indirect call")
            if callee not in frames:
                externals.add(callee)
                continue
            b, c, e, d = depth(callee, stack + [fn])
            externals |= e
            dynamic = dynamic or d
            if b > best:
                best, chain = b, c
        memo[fn] = (own + best, [fn] + chain, externals, dynamic)
        return memo[fn]

    status = 0
    steps = sorted(f for f in frames if f.endswith("_step"))
    print("   %-26s %6s %6s  %s" % ("function", "own", "worst", "deepest chain (bytes) / external callees"))
    for fn in steps:
        try:
            total, chain, externals, dynamic = depth(fn, [])
        except RuntimeError as err:
            print("FAIL %s: %s" % (fn, err))
            status = 1
            continue
        mark = ""
        own_limit = limits.get(fn, limit)
        if dynamic:
            mark, status = "  <- FAIL: dynamic frame on a path", 1
        elif total > own_limit:
            mark, status = "  <- FAIL: over %d bytes" % own_limit, 1
        elif fn in limits:
            mark = "  (its limit: %d bytes)" % own_limit
        path = " > ".join("%s(%d)" % (c, frames[c][0]) for c in chain)
        ext = (" / + " + ", ".join(sorted(externals))) if externals else ""
        print("   %-26s %6d %6d  %s%s%s" % (fn, frames[fn][0], total, path, ext, mark))
    if not steps:
        print("FAIL no *_step function in the call graphs")
        status = 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
