"""The results one test run keeps on disk (auvlib.base.result_cache): computed once per key,
read back equal, recomputed for other inputs, code or BLAS kernel, and off by default."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import numpy as np
import pandas as pd
import pytest

from auvlib.base import result_cache
from auvlib.base.result_cache import CACHE_ENV, cached_result, fingerprint
from auvlib.study import StudyParameters, mixed_search, paper_parameters

SMALL = {"pairs": [(("z1",), ("z2", "z3"))], "partitions": []}


@pytest.fixture
def counted_search(monkeypatch):
    """paper_mixed_search with its computation counted."""
    calls = []
    real = mixed_search._paper_mixed_search

    def counting(*args):
        calls.append(args)
        return real(*args)

    monkeypatch.setattr(mixed_search, "_paper_mixed_search", counting)
    return calls


def test_the_search_is_computed_once_and_read_back_equal(tmp_path, monkeypatch, counted_search):
    monkeypatch.setenv(CACHE_ENV, str(tmp_path))
    s = paper_parameters()
    first = mixed_search.paper_mixed_search(s.plant(), s.weights(), **SMALL)
    again = mixed_search.paper_mixed_search(s.plant(), s.weights(), **SMALL)
    assert len(counted_search) == 1
    pd.testing.assert_frame_equal(first, again, check_exact=True)
    assert again is not first  # a caller may change its copy
    # the cached search equals one computed without the cache in this test (but its timings)
    monkeypatch.delenv(CACHE_ENV)
    fresh = mixed_search.paper_mixed_search(s.plant(), s.weights(), **SMALL)
    pd.testing.assert_frame_equal(fresh.drop(columns="time"), first.drop(columns="time"), check_exact=True)
    assert len(counted_search) == 2
    assert len(list(tmp_path.glob("paper_mixed_search-*.pickle"))) == 1


def test_other_inputs_compute_again(tmp_path, monkeypatch, counted_search):
    monkeypatch.setenv(CACHE_ENV, str(tmp_path))
    s = paper_parameters()
    faster = StudyParameters.from_values(speed=2.0)
    mixed_search.paper_mixed_search(s.plant(), s.weights(), **SMALL)
    mixed_search.paper_mixed_search(s.plant(), s.weights(), pairs=SMALL["pairs"], partitions=[], gamma_grid=(2.0,))
    mixed_search.paper_mixed_search(None, None, **SMALL)
    mixed_search.paper_mixed_search(faster.plant(), faster.weights(), **SMALL)
    assert len(counted_search) == 4
    assert len(list(tmp_path.glob("paper_mixed_search-*.pickle"))) == 4


def test_the_key_follows_inputs_kernel_and_code(monkeypatch):
    a = np.array([1.0, 2.0, 3.0])
    assert fingerprint(a, "x") == fingerprint(a.copy(), "x")
    assert fingerprint(a, "x") != fingerprint(a + np.spacing(a), "x")
    assert fingerprint(a) != fingerprint(a.astype(np.float32))
    assert fingerprint((1, 2)) != fingerprint([1, 2])
    assert fingerprint({"a": 1, "b": 2}) == fingerprint({"b": 2, "a": 1})
    s = paper_parameters()
    assert fingerprint(s.plant()) == fingerprint(paper_parameters().plant())
    assert fingerprint(s.weights()) != fingerprint(StudyParameters.from_values(W2="0.02").weights())
    monkeypatch.delenv("OPENBLAS_CORETYPE", raising=False)
    native = result_cache._key("r", (1,))
    monkeypatch.setenv("OPENBLAS_CORETYPE", "Sandybridge")
    assert result_cache._key("r", (1,)) != native
    monkeypatch.delenv("OPENBLAS_CORETYPE")
    monkeypatch.setattr(result_cache, "_code_and_environment", lambda: "another version of the code")
    assert result_cache._key("r", (1,)) != native


def test_inputs_it_cannot_key_are_computed_without_the_cache(tmp_path):
    with pytest.raises(TypeError, match="cannot key"):
        fingerprint(object())
    calls = []
    for _ in range(2):
        cached_result("r", (object(),), lambda: calls.append(1), tmp_path)
    assert len(calls) == 2
    assert list(tmp_path.iterdir()) == []


def test_off_by_default(monkeypatch, counted_search):
    monkeypatch.delenv(CACHE_ENV, raising=False)
    for _ in range(2):
        mixed_search.paper_mixed_search(**SMALL)
    assert len(counted_search) == 2


def test_a_failed_computation_leaves_nothing(tmp_path):
    def fail():
        raise ValueError("no")

    with pytest.raises(ValueError):
        cached_result("r", (1,), fail, tmp_path)
    assert list(tmp_path.glob("*.pickle")) == []
    assert cached_result("r", (1,), lambda: 7, tmp_path) == 7


def test_concurrent_processes_compute_once(tmp_path):
    log = tmp_path / "computed.log"
    script = textwrap.dedent(
        f"""
        import time
        from auvlib.base.result_cache import cached_result
        def compute():
            with open({str(log)!r}, "a") as f:
                f.write("computed\\n")
            time.sleep(1.0)
            return 42
        print(cached_result("slow", ("same",), compute, {str(tmp_path / "cache")!r}))
        """
    )
    env = {k: v for k, v in os.environ.items() if k != CACHE_ENV}
    procs = [
        subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=env) for _ in range(3)
    ]
    outs = [p.communicate(timeout=60)[0].strip() for p in procs]
    assert [p.returncode for p in procs] == [0, 0, 0]
    assert outs == ["42", "42", "42"]
    assert log.read_text().splitlines() == ["computed"]
