#!/usr/bin/env python3
"""Runs every command of the README's sh blocks (ctest readme.commands), so that the README stays true.

    readme_commands.py REPO BUILD_DIR WORK_DIR

The commands run in WORK_DIR, which links the checkout's build/ and the folders the commands use (config/,
launch/, idl/, examples/, ...), as one bash script under Xvfb (kst2 and FlightGear need a display), each
rewritten only where a test must differ from a person at a desk:
  - launch/desktop-session: --no-build, the run directories in WORK_DIR/runs, --duration 5s when the line has
    none, DDS domain 45 (the test's own); with --visual flightgear 20 s, FlightGear without shaders;
  - helix-replay, helix-attach-example, ./attach_c: the same domain;
  - kst2: renders to a PNG (--png) instead of opening a window;
  - tests/run is not run (it is what runs this test), nor tests/node/bench/run_rt_bench (a minute of
    SCHED_FIFO benchmarks); the other benchmarks of the performance table run briefly;
  - a --visual flightgear line runs when fgfs is installed and is skipped with a message otherwise.
Every other line runs as written. Fails on the first command that fails, naming it.
"""
import os
import re
import shutil
import subprocess
import sys

DOMAIN = "45"


def commands(readme):
    """The README's sh-block lines (continuation lines joined), then the commands of its tables' last column."""
    out, block, pending = [], False, ""
    for line in open(readme, encoding="utf-8"):
        line = line.rstrip("\n")
        if not block and line.startswith("|"):
            cell = line.rstrip("|").split("|")[-1].strip()
            m = re.fullmatch(r"`((?:build/bin/|tests/)[^`]*)`.*", cell)
            if m and m.group(1) not in out:
                out.append(m.group(1))
            continue
        if line.startswith("```"):
            block = line.strip() == "```sh"
            continue
        if not block or not line.strip():
            continue
        if line.endswith("\\"):
            pending += line[:-1] + " "
            continue
        out.append((pending + line).strip())
        pending = ""
    return out


def split_comment(cmd):
    """(command, trailing '&' or ''), without a trailing '# comment'."""
    cmd = re.sub(r"\s+#.*$", "", cmd)
    background = cmd.endswith("&")
    return cmd.rstrip("&").strip(), "&" if background else ""


def rewrite(cmd, work, n, have_fgfs):
    """The line to run for one README command, or (None, reason)."""
    body, bg = split_comment(cmd)
    if body.startswith("tests/run"):
        return None, "tests/run runs this test"
    if "--visual flightgear" in body and not have_fgfs:
        return None, "fgfs is not installed (scripts/bootstrap --visual flightgear)"
    if body.startswith("launch/desktop-session"):
        rest = body[len("launch/desktop-session"):]
        extra = " --no-build --output-dir " + work + "/runs"
        if "--duration" not in rest:
            extra += " --duration 5s"
        args = " -- domain:=" + DOMAIN
        if "--visual flightgear" in rest:
            # Software OpenGL under Xvfb: without shaders (launch/fgfs-helix --no-shaders says why).
            rest = re.sub(r"--duration \S+", "--duration 20s", rest)
            args += " fg_shaders:=false fg_port:=5524"
        return "launch/desktop-session" + extra + rest + args + " " + bg, None
    if body.startswith("tests/node/bench/run_rt_bench"):
        return None, "a minute of SCHED_FIFO benchmarks at priority 80: run by hand"
    if re.match(r"build/bin/\w+_bench", body) and not os.path.exists(os.path.join(work, body.split()[0])):
        return None, "benchmarks not built (HELIX_BUILD_BENCHMARKS=OFF)"
    if re.match(r"build/bin/\w+_bench", body):
        # The benchmarks run, briefly: the command works; the figures come from a full run.
        return re.sub(r"--benchmark_repetitions=\d+", "", body) + " --benchmark_min_time=0.01 > /dev/null " + bg, None
    if body.startswith("kst2 "):
        # One PNG per kst view: readme_kst_N.png, or readme_kst_N_<view>.png for a session of several views.
        return f"timeout 120 {body} --png {work}/readme_kst_{n}.png && ls {work}/readme_kst_{n}*.png {bg}", None
    if "helix-replay" in body or "helix-attach-example" in body:
        return body + " --domain " + DOMAIN + " " + bg, None
    if body.startswith("./attach_c"):
        return body + " " + DOMAIN + " " + bg, None
    preload = os.environ.get("HELIX_PYTHON_PRELOAD")
    if preload and "python3" in body:
        # A sanitizer build's module in an interpreter built without ASan: its runtime first (tests/python).
        return f"LD_PRELOAD='{preload}' ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 {body} {bg}", None
    return body + " " + bg, None


def main():
    repo, build, work = sys.argv[1:4]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for name in ("config", "launch", "idl", "flightgear_bridge", "scripts", "examples"):
        os.symlink(os.path.join(repo, name), os.path.join(work, name))
    os.symlink(os.path.abspath(build), os.path.join(work, "build"))
    have_fgfs = shutil.which("fgfs") is not None or os.access("/usr/games/fgfs", os.X_OK)
    lines = ["set -e", "cd " + work, "export HELIX_BUILD_DIR=" + os.path.abspath(build)]
    ran = 0
    for n, cmd in enumerate(commands(os.path.join(repo, "README.md"))):
        line, why = rewrite(cmd, work, n, have_fgfs)
        if line is None:
            print(f"not run: {cmd}   ({why})")
            continue
        ran += 1
        quoted = cmd.replace("'", "'\\''")
        lines.append(f"echo '>>> README: {quoted}'")
        lines.append(line)
    # Background commands (a session to attach to) must have ended well too.
    lines.append('for job in $(jobs -p); do wait "$job"; done')
    lines.append(f"echo 'README commands: {ran} run'")
    script = os.path.join(work, "readme_commands.sh")
    with open(script, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return subprocess.call(["xvfb-run", "-a", "bash", script])


if __name__ == "__main__":
    sys.exit(main())
