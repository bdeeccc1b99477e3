"""The README's examples run as written: every `build/bin/nami ...` line whose input files exist (the examples
folder, the shared data when present, files written by earlier lines), and the Python block."""
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("NAMI_CLI")
SHARED = Path(os.environ.get("NAMI_SHARED_DATA", ROOT.parent / "shared" / "data"))
README = (ROOT / "README.md").read_text()
INPUT_SUFFIXES = (".csv", ".toml", ".nc", ".raw", ".spec", ".txt", ".gz")


def code_blocks(language):
    return re.findall(r"```" + language + r"\n(.*?)```", README, flags=re.S)


def cli_lines():
    lines = []
    for block in code_blocks(""):
        block = block.replace("\\\n", " ")
        for line in block.splitlines():
            line = line.split("   #")[0].split("  #")[0].strip()
            if line.startswith("build/bin/nami "):
                lines.append(line)
    return lines


def localise(word):
    if word.startswith("examples/"):
        return str(ROOT / word)
    if word.startswith("../shared/data/"):
        return str(SHARED / word[len("../shared/data/"):])
    return word


@pytest.mark.skipif(not CLI, reason="NAMI_CLI is not set (the CLI was not built)")
def test_readme_command_lines_run(tmp_path):
    lines = cli_lines()
    assert len(lines) >= 10, "the README lost its command-line examples"
    ran, skipped = [], []
    for line in lines:
        words = [localise(w) for w in shlex.split(line)[1:]]
        outputs = {words[i + 1] for i, w in enumerate(words[:-1]) if w in ("-o", "--out")}
        inputs = [w for w in words if w.endswith(INPUT_SUFFIXES) and w not in outputs and not w.startswith("-")]
        if any(not (tmp_path / w).exists() and not Path(w).exists() for w in inputs):
            skipped.append(line)  # a placeholder input (my-case.toml, record.csv) or shared data absent
            continue
        r = subprocess.run([CLI, *words], capture_output=True, text=True, cwd=tmp_path, timeout=600)
        assert r.returncode == 0, f"{line}\n{r.stderr}"
        ran.append(line)
    assert len(ran) >= 8, f"only {len(ran)} README lines could run; skipped: {skipped}"


def test_readme_python_block_runs(tmp_path):
    blocks = code_blocks("python")
    assert blocks, "the README lost its Python example"
    source = blocks[0]
    if "../shared/data/" in source:
        if not SHARED.is_dir():
            pytest.skip("../shared/data is absent")
        source = source.replace("../shared/data/", str(SHARED) + "/")
    r = subprocess.run([sys.executable, "-c", source], capture_output=True, text=True, cwd=tmp_path,
                       env={**os.environ, "MPLBACKEND": "Agg"}, timeout=600)
    assert r.returncode == 0, r.stderr
