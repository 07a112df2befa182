"""What the live page's 3D view needs besides the states (toolchain/view/README.md):
the arm chain of the flight URDF (urdf_chain.read_chain) and the target geometry,
both from a scenario file as the SIL reads it: scenario.json's "target" (body radius
and height, panels) and its "flight_config" (relative to the scenario's folder), whose
"urdf" line names the URDF (relative to the flight table's folder).

read_scene(scenario_path) -> {"chain", "target", "urdf", "scenario"}; raises SceneError
with a message naming the file and what is wrong.
"""
import json
import os

import urdf_chain


class SceneError(Exception):
    pass


def _flight_urdf(flight_cfg):
    try:
        with open(flight_cfg) as f:
            for line in f:
                words = line.split("#", 1)[0].split()
                if len(words) == 2 and words[0] == "urdf":
                    return os.path.normpath(os.path.join(os.path.dirname(flight_cfg), words[1]))
    except OSError as e:
        raise SceneError(f"cannot read the flight table {flight_cfg}: {e}") from e
    raise SceneError(f"{flight_cfg} has no 'urdf' line")


def _target(scenario, path):
    try:
        t = scenario["target"]
        body = t["body"]
        panels = [{k: float(p[k]) for k in ("mass_kg", "x_extent_m", "y_from_m", "y_to_m")}
                  for p in t.get("panels", [])]
        return {"radius_m": float(body["radius_m"]), "height_m": float(body["height_m"]),
                "panels": panels}
    except (KeyError, TypeError, ValueError) as e:
        raise SceneError(f"{path}: bad or missing target geometry ({e})") from e


def read_scene(scenario_path):
    scenario_path = os.path.abspath(scenario_path)
    try:
        with open(scenario_path) as f:
            scenario = json.load(f)
    except (OSError, ValueError) as e:
        raise SceneError(f"cannot read the scenario {scenario_path}: {e}") from e
    if not isinstance(scenario, dict) or not isinstance(scenario.get("flight_config"), str):
        raise SceneError(f"{scenario_path} names no flight_config")
    flight = os.path.join(os.path.dirname(scenario_path), scenario["flight_config"])
    urdf = _flight_urdf(os.path.normpath(flight))
    try:
        chain = urdf_chain.read_chain(urdf)
    except (urdf_chain.UrdfError, OSError) as e:
        raise SceneError(str(e)) from e
    return {"chain": chain, "target": _target(scenario, scenario_path), "urdf": urdf,
            "scenario": scenario_path}
