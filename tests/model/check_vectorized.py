#!/usr/bin/python3
"""Checks that the model's hot loops are vectorized by the compiler the build uses.

    check_vectorized.py BUILD_DIR SOURCE...

Each SOURCE marks its hot loops with a comment line naming this script directly above the loop (or above
the loop's #pragma). The script recompiles SOURCE with the build's own command (compile_commands.json,
the helix_model target) plus GCC's -fopt-info-vec, and fails unless every marked loop is reported as
"loop vectorized" at least once (the function's target clones and template instances are each reported).
A loop that falls back to scalar code keeps every result, so no other test notices it (a scalar flap
station loop costs about 8 % of a Pitt-Peters step). Exit 0 when all marked loops are
vectorized, 1 otherwise, 2 on bad usage or a missing compile command.
"""
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

MARKER = 'tests/model/check_vectorized.py'


def marked_loops(path):
    """Line numbers (1-based) of the loop headers under the markers of path."""
    with open(path, encoding='utf-8') as f:
        lines = f.read().split('\n')
    loops = []
    for i, line in enumerate(lines):
        if not line.strip().startswith('//') or MARKER not in line:
            continue
        j = i + 1
        while j < len(lines) and lines[j].strip().startswith(('#pragma', '//')):
            j += 1
        if j >= len(lines) or not lines[j].strip().startswith('for ('):
            sys.exit('%s:%d: a comment naming %s is not directly above a for loop' % (path, i + 1, MARKER))
        loops.append(j + 1)
    return loops


def compile_command(build_dir, path):
    with open(os.path.join(build_dir, 'compile_commands.json'), encoding='utf-8') as f:
        entries = json.load(f)
    for e in entries:
        if os.path.realpath(e['file']) == os.path.realpath(path) and '/helix_model.dir/' in e.get('output', e['command']):
            return e['arguments'] if 'arguments' in e else shlex.split(e['command']), e['directory']
    sys.exit('%s: no helix_model compile command for %s' % (os.path.join(build_dir, 'compile_commands.json'), path))


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    build_dir, sources = sys.argv[1], sys.argv[2:]
    failed = 0
    for path in sources:
        loops = marked_loops(path)
        if not loops:
            print('%s: no loop is marked by a comment naming %s' % (path, MARKER))
            failed += 1
            continue
        args, directory = compile_command(build_dir, path)
        with tempfile.TemporaryDirectory() as tmp:
            out = args.index('-o')
            args = args[:out + 1] + [os.path.join(tmp, 'x.o')] + args[out + 2:]
            report = os.path.join(tmp, 'vec.txt')
            run = subprocess.run(args + ['-fopt-info-vec-optimized=' + report], cwd=directory,
                                 capture_output=True, text=True)
            if run.returncode != 0:
                print(run.stderr)
                sys.exit('%s: the compile failed' % path)
            with open(report, encoding='utf-8') as f:
                text = f.read()
        name = re.escape(os.path.basename(path))
        done = {int(m.group(1)) for m in re.finditer(name + r':(\d+):\d+: optimized: loop vectorized', text)}
        for line in loops:
            # GCC reports a loop at its header or at the first line of its body.
            if line in done or line + 1 in done:
                print('%s:%d: loop vectorized' % (path, line))
            else:
                print('%s:%d: loop NOT vectorized' % (path, line))
                failed += 1
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
