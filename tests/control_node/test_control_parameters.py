"""The control parameter file: ROS layout, defaults equal to the dataclass, one-line errors naming the key."""
import pytest
import yaml

from control_node.parameters import ControlParameters, default_control_parameters_path, load_control_parameters
from reentry_common.config import ConfigError


def test_yaml_defaults_equal_the_dataclass_defaults():
    """control_node/config/control_node.yaml holds exactly the documented defaults."""
    assert load_control_parameters(default_control_parameters_path()) == ControlParameters()


def test_angles_only_in_degree_names():
    """Degrees only in names ending _deg / _deg_s; the file is one scalar per parameter."""
    data = yaml.safe_load(default_control_parameters_path().read_text())["control_node"]["ros__parameters"]
    assert all(not isinstance(v, (list, dict)) for v in data.values())
    assert {k for k in data if "bank" in k and "cos" not in k} == {"bank_min_deg", "bank_max_deg", "bank_rate_limit_deg_s"}


def _write(tmp_path, **changes):
    data = yaml.safe_load(default_control_parameters_path().read_text())
    data["control_node"]["ros__parameters"].update(changes)
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(data))
    return p


@pytest.mark.parametrize("change,fragment", [
    ({"bank_rate_limit_deg_s": -1.0}, "bank_rate_limit_deg_s: must be > 0"),
    ({"kp": "fast"}, "kp: must be a number"),
    ({"gain_schedule": "lqr"}, "gain_schedule: must be one of"),
    ({"derivative_on_measurement": 1}, "derivative_on_measurement: must be true or false"),
    ({"kpp": 3.0}, "kpp: unknown key (did you mean 'kp'?)"),
    ({"cos_bank_min": 0.9, "cos_bank_max": 0.5}, "cos_bank_min < cos_bank_max"),
])
def test_bad_values_are_refused_with_the_key(tmp_path, change, fragment):
    with pytest.raises(ConfigError) as err:
        load_control_parameters(_write(tmp_path, **change))
    assert fragment in str(err.value) and "\n" not in str(err.value)
