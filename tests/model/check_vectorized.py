#!/usr/bin/python3
"""Checks that the model's hot loops are vectorized by the compiler the build uses, in every clone.

    check_vectorized.py BUILD_DIR SOURCE...

Each SOURCE marks its hot loops with a whole-line // comment naming this script, directly above the loop
or above the loop's #pragma. The script takes SOURCE's compile command of the helix_model target from
BUILD_DIR/compile_commands.json and compiles it once for each instruction set of the target clones
(simd_clones.hpp: AVX-512, AVX2, the x86-64 baseline; HELIX_SINGLE_TARGET builds one version for the
flags' instruction set) with GCC's -fopt-info-vec. Every marked loop must be reported "loop vectorized" in
each of them, at its header or at the first line of its body (where GCC reports some loops), and never
"couldn't vectorize loop" there: a loop in a template or an inlined function is compiled once per
instantiation or caller, and each must be vectorized. A loop that falls back to scalar code changes no
result, so no numerical test sees it.
Exit 0 when every marked loop is vectorized everywhere, 1 when one is not, 2 on bad usage, a misplaced
marker, a missing compile command or a failed compile.
"""
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

MARKER = 'tests/model/check_vectorized.py'
# The target clones' instruction sets as compiler flags (Eigen requires -mfma beside -mavx512f).
TARGETS = (('avx512f', ['-mavx512f', '-mfma']), ('avx2', ['-mavx2']), ('default', []))


def fail_setup(message):
    print('check_vectorized.py: ' + message, file=sys.stderr)
    sys.exit(2)


def marked_loops(path):
    """(header line, lines where GCC may report the loop) for each marked loop of path, 1-based."""
    with open(path, encoding='utf-8') as f:
        lines = f.read().split('\n')
    loops = []
    for i, line in enumerate(lines):
        if MARKER not in line:
            continue
        if not line.strip().startswith('//'):
            fail_setup('%s:%d: the comment naming %s must be a whole // line above a loop' % (path, i + 1, MARKER))
        j = i + 1
        while j < len(lines) and lines[j].strip().startswith(('#pragma', '//')):
            j += 1
        if j >= len(lines) or not lines[j].strip().startswith('for ('):
            fail_setup('%s:%d: the comment naming %s is not directly above a for loop' % (path, i + 1, MARKER))
        at = {j + 1}
        # The first line of the body, unless it is a loop of its own (whose report is not this loop's).
        k = j + 1
        while k < len(lines) and (not lines[k].strip() or lines[k].strip().startswith(('//', '#pragma'))):
            k += 1
        if lines[j].rstrip().endswith('{') and k < len(lines) and not lines[k].strip().startswith('for ('):
            at.add(k + 1)
        loops.append((j + 1, at))
    return loops


def compile_command(build_dir, path):
    """The helix_model compile command of path (argument list) and its directory."""
    database = os.path.join(build_dir, 'compile_commands.json')
    try:
        with open(database, encoding='utf-8') as f:
            entries = json.load(f)
    except (OSError, ValueError) as e:
        fail_setup('%s: %s' % (database, e))
    for e in entries:
        directory = e.get('directory', build_dir)
        args = e['arguments'] if 'arguments' in e else shlex.split(e.get('command', ''))
        if os.path.realpath(os.path.join(directory, e.get('file', ''))) != os.path.realpath(path):
            continue
        if '/helix_model.dir/' in e.get('output', ' '.join(args)):
            return args, directory
    fail_setup('%s: no helix_model compile command for %s' % (database, path))


def vectorized_lines(args, directory, path, flags):
    """Lines of path where GCC reports a vectorized loop, and lines where it reports a loop it could not
    vectorize, compiling with args plus flags."""
    if '-o' not in args or args.index('-o') + 1 >= len(args):
        fail_setup('the compile command of %s has no "-o FILE"' % path)
    with tempfile.TemporaryDirectory() as tmp:
        out = args.index('-o')
        report = os.path.join(tmp, 'vec.txt')
        run = subprocess.run(args[:out + 1] + [os.path.join(tmp, 'x.o')] + args[out + 2:] + flags +
                             ['-DHELIX_SINGLE_TARGET', '-fopt-info-vec-optimized-missed=' + report],
                             cwd=directory, capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stderr, file=sys.stderr)
            fail_setup('compiling %s with %s failed' % (path, ' '.join(flags) or 'the baseline flags'))
        with open(report, encoding='utf-8') as f:
            text = f.read()
    name = re.escape(os.path.basename(path))
    def lines_of(message):
        return {int(m.group(1)) for m in re.finditer(r'(?:^|/)' + name + r':(\d+):\d+: ' + message, text, re.M)}
    return lines_of('optimized: loop vectorized'), lines_of("missed: couldn't vectorize loop")


def main():
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    build_dir, sources = sys.argv[1], sys.argv[2:]
    failed = 0
    for path in sources:
        loops = marked_loops(path)
        if not loops:
            fail_setup('%s: no loop is marked by a comment naming %s' % (path, MARKER))
        args, directory = compile_command(build_dir, path)
        for target, flags in TARGETS:
            done, missed = vectorized_lines(args, directory, path, flags)
            for header, at in loops:
                ok = bool(at & done) and not at & missed
                state = 'vectorized' if ok else 'NOT vectorized' if not at & done else 'NOT vectorized in every copy'
                print('%s:%d: %s: loop %s' % (path, header, target, state))
                failed += 0 if ok else 1
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
