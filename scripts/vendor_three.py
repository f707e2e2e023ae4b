"""Vendor three.js into static/vendor/three/: the page's 3-D arm view works offline and under a 'self'-only CSP.

    python scripts/vendor_three.py

``npm ci`` of scripts/three/package.json (an exact version, its integrity pinned in package-lock.json) in a
temporary directory, then the ES module build the page imports (three.module.min.js and the three.core.min.js it
imports) and the licence are copied, with a VERSION file naming the release. Run it again after changing the
pinned version and commit what it writes. Exit status 2 when npm is missing or the package lacks a file.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SPEC = ROOT / "scripts" / "three"
TARGET = ROOT / "static" / "vendor" / "three"
#: the files of the npm package the page needs: the module build splits its code into these two since r172
FILES = ("build/three.module.min.js", "build/three.core.min.js", "LICENSE")


def main() -> int:
    npm = shutil.which("npm")
    if npm is None:
        print("vendor_three: npm is not on PATH", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="vendor-three-") as tmp:
        work = Path(tmp)
        for name in ("package.json", "package-lock.json"):
            shutil.copy2(SPEC / name, work / name)
        # npm ci installs exactly the lock file's version and checks its integrity hash; no install scripts
        subprocess.run([npm, "ci", "--ignore-scripts", "--no-audit", "--no-fund"], cwd=work, check=True)
        package = work / "node_modules" / "three"
        version = json.loads((package / "package.json").read_text())["version"]
        missing = [f for f in FILES if not (package / f).is_file()]
        if missing:
            print(f"vendor_three: three {version} has no {', '.join(missing)}", file=sys.stderr)
            return 2
        if TARGET.exists():
            shutil.rmtree(TARGET)
        TARGET.mkdir(parents=True)
        for f in FILES:
            shutil.copy2(package / f, TARGET / Path(f).name)
        (TARGET / "VERSION").write_text(f"three {version} (npm), copied by scripts/vendor_three.py\n")
    print(f"vendor_three: three {version} -> {TARGET.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
