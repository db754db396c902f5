"""``make fetch-paper-data``: download the authors' CR5 logs at the pinned commit.

Each file is checked against ``lsa/data/cr5_manifest.json`` before it is written
(JSON files after removing the participant's name, see ``lsa.data.paperdata``), so
a changed or truncated download never lands in ``data/external``. Files
already present with the right checksum are kept.

    python -m lsa.fetch --dest data/external/cr5-study [--base-url URL]
"""

from __future__ import annotations

import http.client
import urllib.request
from pathlib import Path

from lsa.data.logs import LogError, write_atomic
from lsa.data.paperdata import COMMIT, REPO, SUBDIR, deidentify, manifest, sha256

DEFAULT_BASE_URL = f"https://raw.githubusercontent.com/{REPO}/{COMMIT}/{SUBDIR}"


def fetch(dest, base_url: str = DEFAULT_BASE_URL, timeout: float = 60.0) -> list[Path]:
    """Download every manifest file into ``dest``; returns the paths written."""
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    written = []
    for name, digest in manifest().items():
        target = dest / name
        if target.exists() and sha256(target.read_bytes()) == digest:
            continue
        url = f"{base_url.rstrip('/')}/{name}"
        try:
            with urllib.request.urlopen(url, timeout=timeout) as resp:
                data = resp.read()
        except (OSError, http.client.HTTPException, ValueError) as exc:  # URLError, IncompleteRead, bad URL
            raise LogError(f"could not download {url} into {target}: {type(exc).__name__}: {exc}") from None
        if name.endswith(".json"):
            data = deidentify(data, url)
        if sha256(data) != digest:
            raise LogError(f"{url}: sha256 {sha256(data)[:12]}… does not match the pinned {digest[:12]}…; "
                           "nothing was written for this file")
        # a stale or damaged copy (wrong checksum) is replaced by the verified download
        write_atomic(target, lambda fh, payload=data: fh.write(payload), binary=True, overwrite=True)
        written.append(target)
    return written
