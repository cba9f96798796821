"""Fuzz every public callable with bad arguments, one argument at a time (issue 11).

Each probe replaces one argument of a valid, cheap baseline call by a bad value (the
canonical list of :mod:`_fuzz_kinds` plus values drawn by hypothesis) and must end in a
clear error naming the argument (``ValueError``/``TypeError``) or, where the value may be
acceptable, a finite, sensible result, within the time and memory caps of
:mod:`_fuzz_probe`.  The counts are printed in the test summary (``fuzz:`` line).
"""

from __future__ import annotations

import collections
import json
import os

import pytest
from _fuzz_checks import CHECKS
from _fuzz_probe import OK, run_probes, warm_up
from _fuzz_table import (
    BASELINES,
    EXEMPT,
    EXTRA_PROBES,
    KNOWN_GAPS,
    _receivers,
    parameters,
    public_entries,
)
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

#: hypothesis batches: each draws one more bad value for every fuzzed parameter
N_DRAWN = int(os.environ.get("FUZZ_EXAMPLES", "2"))
#: CI draws the same values on every run (a landing is not blocked by a new random draw);
#: elsewhere, or with FUZZ_EXPLORE=1, every run draws new ones and may find new bugs
DERANDOMIZE = bool(os.environ.get("CI")) and not os.environ.get("FUZZ_EXPLORE")


def _fuzzed():
    entries = public_entries()
    table = {eid: parameters(e) for eid, e in entries.items() if eid not in EXEMPT}
    return entries, table


def test_table_is_complete():
    """Every public callable has a baseline (no exemptions) and classified args."""
    entries, table = _fuzzed()
    assert not EXEMPT, f"exempted callables (issue 22: none allowed): {sorted(EXEMPT)}"
    missing = sorted(e for e in entries if e not in BASELINES and e not in EXEMPT)
    assert not missing, f"public callables without a fuzz-table entry: {missing}"
    stale = sorted((set(BASELINES) | set(KNOWN_GAPS)) - set(entries))
    assert not stale, f"fuzz-table entries that are no longer public: {stale}"
    unclassified = sorted(f"{eid}({p})" for eid, ps in table.items()
                          for p, kind in ps.items() if kind is None)
    assert not unclassified, f"parameters the fuzz table cannot classify: {unclassified}"
    for eid, base in BASELINES.items():
        if eid in table:
            unknown = set(base) - set(table[eid]) - {"args"}  # positional (exceptions)
            assert not unknown, f"{eid}: baseline names unknown parameters {unknown}"


#: keys drawn per hypothesis example (one example holding every key overruns its buffer)
CHUNK = 40


def _collect(chunk, kinds, out) -> None:
    @settings(max_examples=N_DRAWN, phases=[Phase.explicit, Phase.generate],
              database=None, deadline=None, suppress_health_check=list(HealthCheck),
              derandomize=DERANDOMIZE)
    @given(st.data())
    def collect(data):
        out.append([data.draw(kinds[k].strategy(), label=f"{k[0]}({k[1]})") for k in chunk])

    collect()


def _drawn(keys, kinds) -> list[list]:
    """``N_DRAWN`` batches of hypothesis values, one per (entry, parameter) key."""
    batches: list[list] = [[] for _ in range(N_DRAWN)]
    for start in range(0, len(keys), CHUNK):
        chunk = keys[start:start + CHUNK]
        out: list[list] = []

        _collect(chunk, kinds, out)
        for i in range(N_DRAWN):  # hypothesis may stop early: reuse its last example
            batches[i].extend(out[min(i, len(out) - 1)])
    return batches


def build_probes(table):
    # an entry without a baseline cannot be probed: test_table_is_complete reports it
    table = {eid: ps for eid, ps in table.items() if eid in BASELINES
             and all(kind is not None for kind in ps.values())}
    probes = [(eid, None, None, "valid") for eid in sorted(table)]
    keys, kinds = [], {}
    for eid in sorted(table):
        for pname, kind in table[eid].items():
            keys.append((eid, pname))
            kinds[(eid, pname)] = kind
            for value in kind.canonical():
                verdict = kind.verdict(value)
                if verdict != "valid":
                    probes.append((eid, pname, value, verdict))
    for eid, kwargs, verdict in EXTRA_PROBES:
        if eid in table:
            probes.append((eid, tuple(kwargs), kwargs, verdict))
    for batch in _drawn(keys, kinds):
        for key, value in zip(keys, batch, strict=True):
            verdict = kinds[key].verdict(value)
            if verdict != "valid":
                probes.append((*key, value, verdict))
    return probes


@pytest.mark.slow
def test_fuzz_public_api(record_property):
    entries, table = _fuzzed()
    env = (entries, _receivers(), BASELINES, CHECKS)
    probes = build_probes(table)
    warm_up(probes, env)
    outcomes = run_probes(probes, env, workers=2)
    known = [(p, o) for p, o in zip(probes, outcomes, strict=True)
             if o[0] not in OK and p[0] in KNOWN_GAPS]
    outcomes = [("known", o[1]) if o[0] not in OK and p[0] in KNOWN_GAPS else o
                for p, o in zip(probes, outcomes, strict=True)]
    counts = collections.Counter(o for o, _ in outcomes)
    summary = (f"fuzz: {len(probes)} probes of {len({p[0] for p in probes})} public "
               f"callables (of {len(table)}): "
               f"{counts['clean']} clean errors, {counts['sensible']} sensible results, "
               f"{counts['interrupted']} interruptible long runs; failures: "
               + (", ".join(f"{counts[k]} {k}" for k in sorted(counts)
                            if k not in (*OK, "known")) or "none")
               + (f"; {len(known)} known gaps in {len({p[0] for p, _ in known})} callables "
                  "left to their owners (KNOWN_GAPS)" if known else ""))
    record_property("fuzz_summary", summary)
    print(summary)
    failures = [(p, o) for p, o in zip(probes, outcomes, strict=True)
                if o[0] not in (*OK, "known")]
    if os.environ.get("FUZZ_REPORT"):
        with open(os.environ["FUZZ_REPORT"], "w") as fh:
            json.dump([{"entry": p[0], "param": p[1], "value": repr(p[2])[:80],
                        "verdict": p[3], "outcome": o[0], "detail": o[1]}
                       for p, o in zip(probes, outcomes, strict=True)], fh, indent=1)
    baseline_bad = [(p[0], o) for p, o in failures if p[1] is None]
    assert not baseline_bad, f"baseline calls that are not sensible: {baseline_bad}"
    lines = [f"  {o[0]:8s} {p[0]}({p[1]}={p[2]!r:.60}): {o[1]}" for p, o in failures[:80]]
    assert not failures, summary + "\n" + "\n".join(lines)
