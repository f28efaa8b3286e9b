"""fmu-manipulation-toolbox's checker (`fmutool -input FMU -check`): schema and semantic
checks against FMI 2.0. Exit code 0, "compliant with FMI-2.0", no error or warning lines."""

import re
import subprocess

from test_fmpy_validate import console_script


def test_fmutool_check(fmu_path):
    proc = subprocess.run([console_script("fmutool"), "-input", fmu_path, "-check"],
                          capture_output=True, text=True, timeout=300)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, f"fmutool -check exited {proc.returncode}:\n{out}"
    assert "This FMU seems to be compliant with FMI-2.0." in out, out
    assert "No semantic error against the FMI-2 standard." in out, out
    for line in out.splitlines():
        level = line.split("|", 1)[0].strip()
        assert level not in ("ERROR", "WARNING", "CRITICAL", "FATAL"), f"fmutool reports: {line}"
        # "error" anywhere else, apart from the success message above
        assert not re.search(r"error", line.replace("No semantic error", ""), re.IGNORECASE), f"fmutool reports: {line}"
