"""The guidance parameter file: ROS layout, defaults equal to the dataclass, one-line errors naming the key."""
from pathlib import Path

import pytest
import yaml

from guidance_node.parameters import GuidanceNodeParameters, GuidanceParameters
from reentry_common.config import ConfigError
from reentry_common.node_parameters import load_node_parameters

CONFIG = Path(__import__('guidance_node').__file__).parents[1] / 'config' / 'guidance_node.yaml'


def load_guidance_parameters(path):
    return load_node_parameters(GuidanceNodeParameters, 'guidance_node', path)


def test_yaml_defaults_equal_the_dataclass_defaults():
    """guidance_node/config/guidance_node.yaml holds exactly the documented defaults."""
    assert load_guidance_parameters(CONFIG) == GuidanceNodeParameters()


def test_one_scalar_per_parameter_and_degrees_only_in_deg_names():
    data = yaml.safe_load(CONFIG.read_text())["guidance_node"]["ros__parameters"]
    assert all(not isinstance(v, (list, dict)) for v in data.values())
    angle_words = ("bank", "deadband")
    assert all(k.endswith("_deg") for k in data
               if any(w in k for w in angle_words)
               and not k.endswith(("_mps", "_km", "_gain")))  # speeds, distances, gains


def test_sweep_grid_is_the_thesis_one():
    """Thesis L1824-L1829: 11 equidistant values from 10 to 70 deg (a 6 deg step)."""
    import math
    grid = [round(math.degrees(b), 9) for b in GuidanceParameters().pre_entry_sweep_rad()]
    assert grid == [10.0 + 6.0 * i for i in range(11)]


def _write(tmp_path, **changes):
    data = yaml.safe_load(CONFIG.read_text())
    data["guidance_node"]["ros__parameters"].update(changes)
    p = tmp_path / "g.yaml"
    p.write_text(yaml.safe_dump(data))
    return p


@pytest.mark.parametrize("change,fragment", [
    ({"pre_entry_sweep_count": 2.5}, "pre_entry_sweep_count must be an integer"),
    ({"heat_rate_reference_wpm2": -1.0}, "heat_rate_reference_wpm2 must be > 0"),
    ({"range_error_gain": 1.5}, "range_error_gain must be in (0, 1]"),
    ({"transition_slope_min": 1e-4}, "transition_slope_min must be below transition_slope_max"),
    ({"lateral_deadband_high_speed_deg": ".nan"}, "must be a number"),
    ({"pre_entry_bank_dg": 30.0}, "unknown parameter 'pre_entry_bank_dg' (did you mean 'pre_entry_bank_deg'?)"),
])
def test_bad_values_are_refused_with_the_key(tmp_path, change, fragment):
    with pytest.raises(ConfigError) as err:
        load_guidance_parameters(_write(tmp_path, **change))
    assert fragment in str(err.value) and "\n" not in str(err.value)


def test_a_missing_key_takes_its_default_as_ros_does(tmp_path):
    data = yaml.safe_load(CONFIG.read_text())
    del data["guidance_node"]["ros__parameters"]["heat_rate_c1_step_max_mps2"]
    p = tmp_path / "g.yaml"
    p.write_text(yaml.safe_dump(data))
    assert load_guidance_parameters(p).heat_rate_c1_step_max_mps2 == GuidanceParameters().heat_rate_c1_step_max_mps2
