"""The paper's parameter sets: every one builds, is documented, and can be simulated."""

import pytest

import decel
from decel.model.params import DropParams


def test_every_preset_is_a_dropparams_with_note_and_source():
    assert len(decel.presets) >= 10
    for name in decel.presets:
        p = decel.presets[name]
        assert isinstance(p, DropParams)
        assert len(decel.presets.note(name)) > 40
        assert decel.presets.source(name).startswith("Fig")


def test_unknown_preset_is_a_clear_valueerror_listing_the_known():
    with pytest.raises(ValueError, match="known presets: concrete-2m"):
        decel.presets["concrete-3m"]
    with pytest.raises(KeyError):
        decel.presets["concrete-3m"]
    assert decel.presets.get("concrete-3m") is None


def test_presets_are_cached_and_immutable():
    assert decel.presets["energy-balance"] is decel.presets["energy-balance"]
    with pytest.raises(AttributeError):
        decel.presets["energy-balance"].k = 1.0


def test_concrete_reading_of_the_masses():
    p = decel.presets["concrete-2m"]
    assert p.M + p.m == pytest.approx(2.516)  # "M = 2.516 kg out of which ... m = 0.507"


@pytest.mark.parametrize("name", ["concrete-2m", "energy-balance", "contour-eps6000-H10-damped"])
@pytest.mark.parametrize("variant", ["consistent", "paper"])
def test_presets_simulate_and_close_their_budget(name, variant):
    r = decel.simulate(decel.presets[name], t_end=0.1, variant=variant, rtol=1e-10)
    e0 = r.energy["total"][0]
    assert abs(r.energy["residual"]).max() < 1e-6 * e0


def test_printed_material_bottoms_out_the_4kg_container():
    # the printed E is so soft that a 1 m drop of the 4 kg container of Fig. "pingpongmodel"
    # would push the wall through the centre: the simulation must say so, not return numbers
    with pytest.raises(decel.SolverError, match="deflection reached L0"):
        decel.simulate(decel.presets["pingpong-4kg-H1"], t_end=0.1)
