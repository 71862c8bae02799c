#!/usr/bin/env python3
# CTest driver of the Blender add-on tests (label `blender`): runs Debian's Blender headless on
# a test script of this directory and checks its exit status and, for the error-report cases,
# Blender's output. Exits 77 (reported by CTest as skipped) when blender is not installed.
#
#   run_blender_test.py engine|cycles|environment|border|animation|missing-binary|cli-error \
#       TESSERA WORKDIR

import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SKIP = 77


def blender_command(script, *arguments):
    blender = os.environ.get("TESSERA_BLENDER") or shutil.which("blender")
    return [blender, "-b", "--factory-startup", "--python-exit-code", "1",
            "--python", os.path.join(HERE, script), "--", *arguments]


def run(command):
    # Debian's Blender runs the system Python: a Python environment of the caller (a pyenv or
    # virtualenv interpreter running this driver) must not leak into it.
    environment = {key: value for key, value in os.environ.items()
                   if not key.startswith(("PYTHON", "PYENV", "VIRTUAL_ENV"))}
    environment["PATH"] = os.pathsep.join(
        entry for entry in os.environ.get("PATH", "").split(os.pathsep)
        if ".pyenv" not in entry and "virtualenv" not in entry)
    completed = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               text=True, errors="replace", env=environment)
    lines = [line for line in completed.stdout.splitlines() if not line.startswith("Fra:")]
    print("\n".join(lines))
    return completed.returncode, completed.stdout


def expect_readable_error(output, expected):
    errors = [line for line in output.splitlines()
              if line.startswith("REPORT: Error: Tessera: ")]
    if not errors or expected not in errors[0]:
        print(f"FAIL: no 'Error: Tessera: ...{expected}...' report in Blender's output")
        return 1
    if "Traceback" in output:
        print("FAIL: a Python traceback was printed")
        return 1
    print("ok: readable error:", errors[0])
    return 0


def main():
    test, tessera, workdir = sys.argv[1:4]
    if not (os.environ.get("TESSERA_BLENDER") or shutil.which("blender")):
        print("blender not found (Debian package `blender`, or $TESSERA_BLENDER): skipped")
        return SKIP
    os.makedirs(workdir, exist_ok=True)
    if test == "engine":
        return run(blender_command("engine_test.py", tessera, workdir))[0]
    if test == "cycles":
        report = os.path.join(workdir, "cycles_agreement.json")
        return run(blender_command("cycles_agreement_test.py", tessera, report))[0]
    if test == "environment":
        return run(blender_command("environment_test.py", tessera, "30", workdir))[0]
    if test in ("border", "animation"):
        return run(blender_command(f"{test}_test.py", tessera, workdir))[0]
    if test == "missing-binary":
        missing = os.path.join(workdir, "no-such-tessera")
        # Blender's own exit status is 1 after a render that reported an error: the report
        # is what is checked.
        _, output = run(blender_command("error_report_test.py", missing))
        return expect_readable_error(output, "does not exist")
    if test == "cli-error":
        fake = os.path.join(workdir, "failing-tessera")
        with open(fake, "w", encoding="utf-8") as file:
            file.write("#!/bin/sh\necho 'scene.json: camera.fov_y: must be in (0, 180)' >&2\n"
                       "exit 2\n")
        os.chmod(fake, 0o755)
        _, output = run(blender_command("error_report_test.py", fake))
        return expect_readable_error(output, "camera.fov_y: must be in (0, 180)")
    print("unknown test", test)
    return 2


sys.exit(main())
