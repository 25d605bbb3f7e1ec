"""Running a process with its wall time, CPU time and peak RSS (the numbers
/usr/bin/time -v shows), killed after a timeout."""

import os
import re
import subprocess
import tempfile
import time

TIME = "/usr/bin/time"


def run_measured(cmd, timeout):
    """Runs cmd; returns (wall s, exit code or "timeout", peak RSS KiB, CPU s, stderr).

    The peak comes from GNU time's %M, not from our own wait4: on Linux a child
    inherits its parent's resident size as its ru_maxrss high-water mark (fork
    copies the address space, exec keeps the maximum), so a child of this
    Python process (tens to hundreds of MiB after reading big meshes) would
    report at least that. /usr/bin/time is a small C process: its child starts
    from its size (~1 MiB). CPU time is wait4's (includes time's child)."""
    use_time = os.path.exists(TIME)
    full = ([TIME, "-f", "@@peak_kib %M"] if use_time else []) + [str(c) for c in cmd]
    errf = tempfile.TemporaryFile()
    t0 = time.perf_counter()
    p = subprocess.Popen(full, stdout=subprocess.DEVNULL, stderr=errf, start_new_session=True)
    deadline = t0 + timeout
    while True:
        pid, status, ru = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() > deadline:
            os.killpg(p.pid, 9)  # time and its child
            os.wait4(p.pid, 0)
            return None, "timeout", None, None, ""
        time.sleep(0.002)
    wall = time.perf_counter() - t0
    rc = os.waitstatus_to_exitcode(status)
    errf.seek(0)
    err = errf.read().decode(errors="replace")
    peak = ru.ru_maxrss
    if use_time:
        m = re.search(r"@@peak_kib (\d+)\s*$", err)
        peak = int(m.group(1)) if m else None
        err = err[:m.start()] if m else err
        sig = re.search(r"Command terminated by signal (\d+)", err)
        if sig:
            rc = -int(sig.group(1))
        err = "\n".join(ln for ln in err.splitlines() if not ln.startswith(("Command exited with non-zero status",
                                                                         "Command terminated by signal")))
    return wall, rc, peak, ru.ru_utime + ru.ru_stime, err
