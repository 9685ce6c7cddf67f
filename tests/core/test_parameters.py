"""Parameter sets: every committed file loads; every bad file or value is refused with
an error that names the file and the key."""

from __future__ import annotations

import dataclasses

import pytest
import yaml

from tests.helpers import CAT, CONFIG, MOUSE
from wfm_core.models import MODEL_KINDS, make_model
from wfm_core.parameters import ParameterFileError, load_parameter_set, save_parameter_set
from wfm_core.safe_io import dump_yaml  # noqa: E402


def test_committed_sets_load_with_si_values(cat_params, mouse_params):
    assert cat_params["optimal_fiber_length"].value == pytest.approx(0.04286)  # 42.86 mm
    assert mouse_params["series_stiffness"].value == pytest.approx(130.0)  # 0.13 N/mm
    assert mouse_params["ce_damping"].value == pytest.approx(3.0)  # 0.003 N/(mm/s)
    assert mouse_params["titin_exp_rate"].value == pytest.approx(183.0)  # 0.183 1/mm
    assert mouse_params["titin_linear_stiffness"].value == pytest.approx(206.0)  # 0.206 N/mm


def test_cat_set_serves_all_models_mouse_set_serves_wfm(cat_params, mouse_params):
    for kind in MODEL_KINDS:
        make_model(kind, cat_params)
    for kind in ("wfm-exp", "wfm-linear"):
        make_model(kind, mouse_params)
    needs = r"lemoyne2014_mouse_soleus.yaml: model 'hill' needs .*tendon_slack_length"
    with pytest.raises(ParameterFileError, match=needs):
        make_model("hill", mouse_params)


def test_parameter_set_is_immutable(cat_params):
    with pytest.raises(dataclasses.FrozenInstanceError):
        cat_params.name = "x"
    with pytest.raises(TypeError):
        cat_params.parameters["series_stiffness"] = None
    with pytest.raises(dataclasses.FrozenInstanceError):
        cat_params["series_stiffness"].value = 1.0


def test_every_parameter_has_a_source_and_bounds_around_its_value():
    for path in sorted((CONFIG / "parameter_sets").glob("*.yaml")):
        pset = load_parameter_set(path)
        for p in pset.parameters.values():
            assert p.source.strip(), f"{path}: {p.name} has no source"
            assert p.lower <= p.value <= p.upper


def test_with_values_checks_bounds(cat_params):
    assert cat_params.with_values(series_stiffness=20e3).si("series_stiffness") == 20e3
    with pytest.raises(ParameterFileError, match=r"parameters.series_stiffness: value 1000 N/mm is outside"):
        cat_params.with_values(series_stiffness=1e6)


def test_round_trip_through_yaml(tmp_path, cat_params):
    out = tmp_path / "copy.yaml"
    save_parameter_set(cat_params, out)
    again = load_parameter_set(out)
    for key, p in cat_params.parameters.items():
        assert again.si(key) == pytest.approx(p.value, rel=1e-10)
        assert again[key].unit == p.unit and again[key].fit == p.fit


def _write_variant(tmp_path, mutate):
    doc = yaml.safe_load(MOUSE.read_text())
    mutate(doc)
    path = tmp_path / "bad.yaml"
    path.write_text(dump_yaml(doc))
    return path


BAD_CASES = {
    "missing key": (lambda d: d["parameters"]["ce_damping"].pop("unit"), r"parameters.ce_damping.unit: missing"),
    "wrong unit": (lambda d: d["parameters"]["ce_damping"].update(unit="N/mm"),
                   r"parameters.ce_damping.unit: unit 'N/mm' does not measure damping"),
    "length unit for a force": (lambda d: d["parameters"]["max_isometric_force"].update(unit="mm"),
                                r"parameters.max_isometric_force.unit"),
    "out of bounds": (lambda d: d["parameters"]["series_stiffness"].update(value=99.0),
                      r"parameters.series_stiffness: value 99 N/mm is outside its bounds \[0.005, 50\] N/mm"),
    "negative bound": (lambda d: d["parameters"]["series_stiffness"].update(bounds=[-1.0, 50.0]),
                       r"parameters.series_stiffness.bounds: .* leaves the physical range"),
    "inverted bounds": (lambda d: d["parameters"]["series_stiffness"].update(bounds=[5.0, 1.0]),
                        r"parameters.series_stiffness.bounds: lower 5 exceeds upper 1"),
    "unknown parameter": (lambda d: d["parameters"].update(serie_stiffness=d["parameters"]["series_stiffness"]),
                          r"parameters.serie_stiffness: unknown parameter"),
    "string value": (lambda d: d["parameters"]["series_stiffness"].update(value="0.13"),
                     r"parameters.series_stiffness.value: expected a number"),
    "nan value": (lambda d: d["parameters"]["series_stiffness"].update(value=float("nan")),
                  r"parameters.series_stiffness.value: expected a finite number"),
    "fit not boolean": (lambda d: d["parameters"]["series_stiffness"].update(fit="yes please"),
                        r"parameters.series_stiffness.fit: expected true or false"),
    "unknown field": (lambda d: d["parameters"]["series_stiffness"].update(units="N/mm"),
                      r"parameters.series_stiffness.units: unknown field"),
    "no parameters": (lambda d: d.pop("parameters"), r"bad.yaml: parameters: missing"),
}


@pytest.mark.parametrize("case", sorted(BAD_CASES))
def test_bad_values_are_refused_naming_file_and_key(tmp_path, case):
    mutate, message = BAD_CASES[case]
    path = _write_variant(tmp_path, mutate)
    with pytest.raises(ParameterFileError, match=message) as info:
        load_parameter_set(path)
    assert str(path) in str(info.value)


def test_bad_yaml_and_missing_file(tmp_path):
    bad = tmp_path / "broken.yaml"
    bad.write_text("name: x\nparameters: {a: [1, 2\n")
    with pytest.raises(ParameterFileError, match=r"broken.yaml: not valid YAML"):
        load_parameter_set(bad)
    with pytest.raises(ParameterFileError, match=r"nope.yaml: cannot read"):
        load_parameter_set(tmp_path / "nope.yaml")
    bad.write_text("- just\n- a list\n")
    with pytest.raises(ParameterFileError, match=r"broken.yaml: not a parameter set"):
        load_parameter_set(bad)


def test_model_refuses_a_set_without_its_topology(tmp_path):
    path = _write_variant(tmp_path, lambda d: d.pop("options"))
    with pytest.raises(ParameterFileError, match=r"bad.yaml: options.wfm_topology: missing"):
        make_model("wfm-exp", load_parameter_set(path))
    # ... unless the caller names one.
    assert make_model("wfm-exp", load_parameter_set(path), topology="parallel").topology == "parallel"


def test_cat_set_file_is_the_one_in_config():
    assert CAT.exists() and MOUSE.exists()


def test_fitted_sets_load_and_build_their_model():
    fitted = sorted((CONFIG / "parameter_sets" / "fitted").glob("*.yaml"))
    assert fitted, "no fitted parameter sets committed"
    for path in fitted:
        pset = load_parameter_set(path)
        record = pset.extra["fitted"]
        assert record["command"].startswith(f"wfm fit --model {record['model']}")
        assert record["data"] and all("herzog_leonard_2002" in d for d in record["data"])
        model = make_model(record["model"], pset)
        assert getattr(model, "topology", None) == record["topology"]
        for p in pset.parameters.values():
            assert p.lower <= p.value <= p.upper


def test_with_free_frees_exactly_the_named_parameters(cat_params):
    one = cat_params.with_free("max_isometric_force")
    assert one.free_parameters(one.parameters) == ["max_isometric_force"]
    assert {k: p.value for k, p in one.parameters.items()} == {k: p.value for k, p in cat_params.parameters.items()}
    with pytest.raises(ParameterFileError, match="parameters.no_such_thing: missing"):
        cat_params.with_free("no_such_thing")
