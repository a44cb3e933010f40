"""tools/system-deps.sh: what `make book` / `make test` need outside PyPI and npm."""

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[1] / "tools" / "system-deps.sh"


def run(*args, env=None, user=None):
    script = SCRIPT
    if user is not None:
        # the checkout may sit in a folder only root can read (e.g. made by mktemp -d)
        folder = tempfile.mkdtemp()
        os.chmod(folder, 0o755)
        script = Path(shutil.copy(SCRIPT, folder))
        script.chmod(0o755)
    cmd = ["bash", str(script), *args]
    if user is not None:
        cmd = ["setpriv", f"--reuid={user}", f"--regid={user}", "--clear-groups", *cmd]
    try:
        return subprocess.run(
            cmd, capture_output=True, text=True, env={**os.environ, **(env or {})}, timeout=60, cwd="/"
        )
    finally:
        if user is not None:
            shutil.rmtree(script.parent)


def test_nothing_to_do_when_everything_is_there(tmp_path):
    fake = tmp_path / "chromium"
    fake.write_text("#!/bin/sh\n")
    fake.chmod(0o755)
    p = run("test", env={"CHROMIUM": str(fake)})
    assert (p.returncode, p.stdout, p.stderr) == (0, "", "")


@pytest.mark.skipif(os.geteuid() != 0 or not shutil.which("setpriv"), reason="needs root to drop to another user")
def test_not_root_names_what_to_install_in_one_line():
    p = run("test", env={"CHROMIUM": "/nonexistent/chromium"}, user=65534)
    assert p.returncode == 1
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and "chromium" in lines[0] and "apt-get install" in lines[0], p.stderr
    assert "Traceback" not in p.stderr and p.stdout == ""


def test_book_does_not_need_chromium():
    p = run("book", env={"CHROMIUM": "/nonexistent/chromium"}, user=65534 if os.geteuid() == 0 else None)
    assert p.returncode == 0, p.stderr


def test_unknown_target():
    p = run("web")
    assert p.returncode == 2 and "unknown target 'web'" in p.stderr
