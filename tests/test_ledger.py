"""The claims ledger: statuses follow from the computation, never from typed text."""

import math

import numpy as np
import pytest

import decel
from decel.paper.claims.part1 import TABLE_EEE, shell_table, shell_table_changed
from decel.paper.ledger import STATUSES, Claim, Ledger


def _claim(**kw):
    base = dict(id="x", quantity="q", printed=10.0, unit="m", where="here", compute=lambda: 10.0)
    base.update(kw)
    return Claim(**base)


def test_status_reproduced_and_contradicted_follow_the_value():
    assert _claim(compute=lambda: 10.05).evaluate().status == "reproduced"
    assert _claim(compute=lambda: 11.0).evaluate().status == "contradicted"


def test_named_change_only_counts_when_it_agrees():
    good = _claim(compute=lambda: 20.0, change="twice", compute_changed=lambda: 10.0)
    bad = _claim(compute=lambda: 20.0, change="twice", compute_changed=lambda: 30.0)
    assert good.evaluate().status == "reproduced with a named change"
    assert bad.evaluate().status == "contradicted"
    # a change is not consulted when the printed inputs already agree
    first = _claim(compute=lambda: 10.0, change="c", compute_changed=lambda: 99.0).evaluate()
    assert first.status == "reproduced" and first.changed is None


def test_bounds_and_nonfinite():
    assert _claim(kind="at least", compute=lambda: 12.0).evaluate().status == "reproduced"
    assert _claim(kind="at least", compute=lambda: 8.0).evaluate().status == "contradicted"
    assert _claim(kind="at most", compute=lambda: 8.0).evaluate().status == "reproduced"
    assert _claim(compute=lambda: math.nan).evaluate().status == "contradicted"


def test_cannot_check_needs_a_reason():
    r = _claim(compute=None, missing="mu not printed").evaluate()
    assert r.status == "cannot check" and r.computed is None
    with pytest.raises(ValueError, match="missing is not stated"):
        _claim(compute=None)
    with pytest.raises(ValueError, match="kind"):
        _claim(kind="roughly")
    with pytest.raises(ValueError, match="change and compute_changed go together"):
        _claim(change="named but no function")


def test_ledger_lookup_and_duplicates():
    led = Ledger(lambda: [_claim(id="a"), _claim(id="b")])
    assert led["b"].id == "b" and len(led) == 2
    with pytest.raises(KeyError, match="unknown"):
        led["c"]
    with pytest.raises(ValueError, match="duplicate"):
        len(Ledger(lambda: [_claim(id="a"), _claim(id="a")]))


def test_paper_ledger_statuses_are_valid_and_every_claim_evaluates():
    results = decel.claims.evaluate()
    assert len(results) == len(decel.claims) > 30
    for r in results:
        assert r.status in STATUSES
        assert r.chapter, r.id
        if r.status != "cannot check":
            assert np.isfinite(r.computed), r.id


def test_shell_table_change_is_one_scale_on_the_dimensionless_roots():
    # the fitted prefactor is a least-squares scale: the changed table divided by it must be
    # independent of it, and the fit must beat the same roots scaled by 0.9x or 1.1x of it
    tab, scale = shell_table_changed()
    mask = TABLE_EEE > 0
    def cost(s):
        return float(np.sum((tab[mask] / scale * s / TABLE_EEE[mask] - 1.0) ** 2))
    assert cost(scale) < cost(0.9 * scale) and cost(scale) < cost(1.1 * scale)
    # printed inputs give a table about 8.7 times higher (REPRODUCTION-NOTES)
    ratio = shell_table()[mask] / TABLE_EEE[mask]
    assert 7.0 < np.median(ratio) < 10.0
