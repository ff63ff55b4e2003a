"""three.js, pinned: the files sinew's viewers load, from the npm registry once, checked against
the release's integrity hash, into ~/.cache/sinew/three-VERSION (tests/viewer/check_viewer.py,
scripts/batch-report)."""

import base64
import hashlib
import os
import sys
import tarfile
import tempfile
import urllib.request
from pathlib import Path

THREE_VERSION = "0.187.0"
THREE_INTEGRITY = "sha512-Qiu7R+Cmh8CstZsY1uJOSWnVlfo7ZtNLV7mF8Jltk3LB3AtDu9cRZlcnRKkAk8Y4z6KKw35z7Y7Urd7jWY8etA=="
THREE_FILES = ["build/three.module.js", "build/three.core.js", "examples/jsm/loaders/GLTFLoader.js",
               "examples/jsm/utils/BufferGeometryUtils.js", "examples/jsm/utils/SkeletonUtils.js",
               "LICENSE"]


def three_js():
    """The folder of the three.js files, downloaded once and checked against the pinned hash."""
    cache = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "sinew" / f"three-{THREE_VERSION}"
    if all((cache / f).is_file() for f in THREE_FILES):
        return cache
    url = f"https://registry.npmjs.org/three/-/three-{THREE_VERSION}.tgz"
    print(f"three.js: downloading {url}", file=sys.stderr)
    data = urllib.request.urlopen(url, timeout=120).read()
    digest = "sha512-" + base64.b64encode(hashlib.sha512(data).digest()).decode()
    if digest != THREE_INTEGRITY:
        sys.exit(f"three.js: {url}: integrity {digest}, expected {THREE_INTEGRITY}")
    with tempfile.TemporaryDirectory() as tmp:
        archive = Path(tmp) / "three.tgz"
        archive.write_bytes(data)
        with tarfile.open(archive) as tar:
            for name in THREE_FILES:
                target = cache / name
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_bytes(tar.extractfile(f"package/{name}").read())
    return cache
