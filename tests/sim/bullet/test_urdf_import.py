"""Importing a PartNet-Mobility style folder: link mapping, state round trips, boxes on renders."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from mage_cli.errors import MageError
from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.sim.bullet.render import part_boxes, render
from mage_cli.sim.bullet.urdf_import import ImportedScene, Semantic, map_links, match_links, parse_semantics

BOX = '<geometry><box size="{x} {y} {z}"/></geometry>'


def link(name: str, size: tuple[float, float, float], at: tuple[float, float, float], rgba: str) -> str:
    geom = BOX.format(x=size[0], y=size[1], z=size[2])
    origin = f'<origin xyz="{at[0]} {at[1]} {at[2]}"/>'
    return (f'<link name="{name}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" '
            f'iyz="0" izz="0.01"/></inertial><visual>{origin}{geom}<material name="m_{name}"><color rgba="{rgba}"/>'
            f'</material></visual><collision>{origin}{geom}</collision></link>')


@pytest.fixture
def asset(tmp_path: Path) -> Path:
    folder = tmp_path / "tiny_microwave"
    folder.mkdir()
    text = f"""<?xml version="1.0"?>
<robot name="tiny_microwave">
  <link name="base"/>
  {link("link_2", (0.5, 0.4, 0.3), (0, 0, 0.15), "0.7 0.7 0.7 1")}
  <joint name="joint_2" type="fixed"><parent link="base"/><child link="link_2"/></joint>
  {link("link_0", (0.32, 0.01, 0.26), (0.16, -0.005, 0), "0.3 0.3 0.35 1")}
  <joint name="joint_0" type="revolute"><origin xyz="-0.23 -0.2 0.15"/><axis xyz="0 0 -1"/>
    <parent link="link_2"/><child link="link_0"/><limit lower="0" upper="1.5707963" effort="1" velocity="1"/></joint>
  {link("link_1", (0.05, 0.02, 0.05), (0, -0.01, 0), "0.1 0.1 0.1 1")}
  <joint name="joint_1" type="revolute"><origin xyz="0.17 -0.2 0.2"/><axis xyz="0 1 0"/>
    <parent link="link_2"/><child link="link_1"/><limit lower="-3.14" upper="6.3" effort="1" velocity="1"/></joint>
  {link("link_3", (0.05, 0.02, 0.05), (0, -0.01, 0), "0.1 0.1 0.1 1")}
  <joint name="joint_3" type="revolute"><origin xyz="0.17 -0.2 0.08"/><axis xyz="0 1 0"/>
    <parent link="link_2"/><child link="link_3"/><limit lower="-3.14" upper="6.3" effort="1" velocity="1"/></joint>
</robot>
"""
    (folder / "mobility.urdf").write_text(text)
    # lower knob listed first: layout order, not file order, decides the mapping
    (folder / "semantics.txt").write_text("link_0 hinge door\nlink_3 hinge rotation_knob\nlink_1 hinge knob\n"
                                          "link_2 heavy microwave_body\n")
    return folder


@pytest.fixture
def hag():
    return load_hag_dict(build_instance("microwave", 0))


def test_parse_and_map_by_kind_in_layout_order(asset: Path, hag) -> None:
    sems = parse_semantics(asset / "semantics.txt")
    assert sems[0] == Semantic("link_0", "hinge", "door")
    assert map_links(hag, sems)["door"] == "link_0"
    mapping, unmatched, unused = match_links(hag, sems, {"link_0": (0.3, 0.5), "link_1": (0.9, 0.2),
                                                         "link_3": (0.9, 0.7)})
    assert mapping == {"door": "link_0", "power_knob": "link_1", "timer": "link_3"}
    assert unused == []
    assert all(pid not in mapping for pid in unmatched)


def test_import_states_and_boxes(asset: Path, hag) -> None:
    with ImportedScene(asset, hag, orientation=(0, 0, 0, 1)) as scene:
        assert scene.mapping == {"door": "link_0", "power_knob": "link_1", "timer": "link_3"}
        assert set(scene.link_of) == {"door", "power_knob", "timer"}
        assert np.allclose(scene.dims, (0.5, 0.42, 0.3), atol=0.01)
        assert scene.read_state() == {"door": "closed", "power_knob": "p10", "timer": "time_0"}
        scene.set_state({"door": "open", "power_knob": "p80", "timer": "time_3"})
        assert scene.joint_position("door") == pytest.approx(1.5707963)
        assert scene.joint_position("power_knob") == pytest.approx(np.radians(90))
        assert scene.read_state() == {"door": "open", "power_knob": "p80", "timer": "time_3"}
        scene.set_state({"door": "closed"})
        assert scene.joint_position("door") == pytest.approx(0.0)
        assert scene.read_state()["power_knob"] == "p80"  # others stay put

        obs = render(scene, "front", 128)  # type: ignore[arg-type]
        boxes = part_boxes(scene, obs)  # type: ignore[arg-type]
        door, knob = boxes["door"]["box"], boxes["power_knob"]["box"]
        assert door[0] < door[2] and door[1] < door[3]
        assert (door[2] - door[0]) * (door[3] - door[1]) > 20 * 20
        assert door[2] <= knob[0]  # door on the left, knob right of it
        assert boxes["power_knob"]["box"][1] < boxes["timer"]["box"][1]  # power knob above timer


def test_missing_and_malformed_files(tmp_path: Path, asset: Path, hag) -> None:
    with pytest.raises(MageError) as err:
        ImportedScene(tmp_path / "nowhere", hag)
    assert "mobility.urdf" in err.value.one_line() and err.value.fix
    (asset / "semantics.txt").write_text("link_0 hinge\n")
    with pytest.raises(MageError) as err:
        ImportedScene(asset, hag)
    assert "semantics.txt:1" in err.value.one_line()
    (asset / "semantics.txt").write_text("link_9 hinge door\n")
    with pytest.raises(MageError, match="link_9"):
        ImportedScene(asset, hag)
    (asset / "mobility.urdf").write_text("<robot")
    (asset / "semantics.txt").write_text("link_0 hinge door\n")
    with pytest.raises(MageError, match="URDF"):
        ImportedScene(asset, hag)


def joint(name: str, kind: str, child: str, at: tuple[float, float, float], axis: str, lower: float,
          upper: float) -> str:
    return (f'<joint name="{name}" type="{kind}"><origin xyz="{at[0]} {at[1]} {at[2]}"/><axis xyz="{axis}"/>'
            f'<parent link="link_9"/><child link="{child}"/>'
            f'<limit lower="{lower}" upper="{upper}" effort="1" velocity="1"/></joint>')


@pytest.fixture
def controls_asset(tmp_path: Path) -> Path:
    """A toaster-sized body with a rocker switch, a slide switch, a carriage lever, a push button,
    a crumb tray and a timer knob, each labelled the way PartNet-Mobility labels them."""
    folder = tmp_path / "tiny_toaster"
    folder.mkdir()
    dark = "0.1 0.1 0.1 1"
    text = f"""<?xml version="1.0"?>
<robot name="tiny_toaster">
  <link name="base"/>
  {link("link_9", (0.3, 0.2, 0.2), (0, 0, 0.1), "0.6 0.6 0.65 1")}
  <joint name="joint_9" type="fixed"><parent link="base"/><child link="link_9"/></joint>
  {link("link_0", (0.04, 0.01, 0.03), (0, -0.005, 0), dark)}
  {joint("joint_0", "revolute", "link_0", (-0.08, -0.1, 0.16), "1 0 0", -0.3, 0.3)}
  {link("link_1", (0.03, 0.01, 0.02), (0, -0.005, 0), dark)}
  {joint("joint_1", "prismatic", "link_1", (0.06, -0.1, 0.16), "1 0 0", 0, 0.04)}
  {link("link_2", (0.03, 0.03, 0.02), (0, 0, 0), dark)}
  {joint("joint_2", "prismatic", "link_2", (0.16, 0.0, 0.17), "0 0 -1", 0, 0.08)}
  {link("link_3", (0.03, 0.01, 0.02), (0, -0.005, 0), dark)}
  {joint("joint_3", "prismatic", "link_3", (-0.08, -0.1, 0.08), "0 1 0", 0, 0.005)}
  {link("link_4", (0.18, 0.01, 0.015), (0, -0.005, 0), dark)}
  {joint("joint_4", "prismatic", "link_4", (0.0, -0.1, 0.015), "0 -1 0", 0, 0.1)}
  {link("link_5", (0.04, 0.01, 0.04), (0, -0.005, 0), dark)}
  {joint("joint_5", "revolute", "link_5", (-0.1, -0.1, 0.12), "0 1 0", -3.14, 6.3)}
</robot>
"""
    (folder / "mobility.urdf").write_text(text)
    (folder / "semantics.txt").write_text(
        "link_0 hinge toggle_button\nlink_1 slider slider\nlink_2 slider lever\nlink_3 slider pressing_button\n"
        "link_4 slider tray\nlink_5 hinge rotation_knob\nlink_9 heavy toaster_body\n")
    return folder


@pytest.fixture
def toaster_hag():
    """A classic-timer toaster (lever, timer knob, slide selector, crumb tray) given a rocker power
    switch, a push button and a display, so that every control kind the import maps is there."""
    from mage_cli.library import toolkit as tk

    raw = next(r for r in (build_instance("toaster", i) for i in range(30)) if r["instance"]["style"] == "classic_timer")
    pages = list(raw["parts"][0]["pages"])
    extra = [tk.rocker("power", "power switch", layout=tk.lay("front", 0.3, 0.1, 0.12, 0.12)),
             tk.momentary("cancel", "cancel button", [{"action": "press", "effects": {"set": {"status": "idle"}}}],
                          layout=tk.lay("front", 0.3, 0.55, 0.1, 0.08)),
             tk.display("display", "time display", ["timer"], layout=tk.lay("front", 0.45, 0.1, 0.2, 0.1))]
    for part in extra:
        part["pages"] = pages
    raw["parts"] += extra
    return load_hag_dict(raw)


@pytest.mark.parametrize("label, joint, kinds", [
    ("toggle_button", "hinge", ("switch",)), ("rocker_switch", "slider", ("switch",)),
    ("slider", "slider", ("slider", "switch")), ("slider", "hinge", ("switch",)),
    ("lever", "hinge", ("lever", "handle")), ("slider_button", "slider", ("button", "key")),
    ("rotation_knob", "hinge", ("knob", "dial")), ("pressing_button", "slider", ("button", "key")),
    ("slider_drawer", "slider", ("drawer", "tray")), ("drawer", "hinge", ()),
    ("rotation_door", "hinge", ("door", "lid")), ("door", "slider", ("lid",)), ("rotation_tray", "hinge", ()),
    ("microwave_body", "heavy", ()),
])
def test_link_kinds_from_labels(label: str, joint: str, kinds: tuple) -> None:
    from mage_cli.sim.bullet.urdf_import import link_kinds

    assert link_kinds(Semantic("link_0", joint, label)) == kinds


def test_switches_sliders_and_levers_map_and_move(controls_asset: Path, toaster_hag) -> None:
    with ImportedScene(controls_asset, toaster_hag, orientation=(0, 0, 0, 1)) as scene:
        assert scene.mapping == {"power": "link_0", "selector": "link_1", "lever": "link_2", "cancel": "link_3",
                                 "crumb_tray": "link_4", "timer": "link_5"}
        assert scene.unmatched == ["display"] and scene.unused_links == []  # a display has no moving link
        assert scene.read_state() == {"lever": "up", "timer": "time_0", "selector": "toast", "crumb_tray": "in",
                                      "power": "off"}
        scene.set_state({"power": "on", "selector": "frozen", "lever": "down", "crumb_tray": "out"})
        assert scene.joint_position("power") == pytest.approx(0.3)
        assert scene.joint_position("selector") == pytest.approx(0.04)
        assert scene.joint_position("lever") == pytest.approx(0.08)
        assert scene.joint_position("crumb_tray") == pytest.approx(0.1)
        assert scene.read_state() == {"lever": "down", "timer": "time_0", "selector": "frozen", "crumb_tray": "out",
                                      "power": "on"}
        scene.set_state({"cancel": None})  # a momentary button rests at its lower limit
        assert scene.joint_position("cancel") == pytest.approx(0.0)
        boxes = part_boxes(scene, render(scene, "front", 160))  # type: ignore[arg-type]
        for pid in ("power", "selector", "cancel", "crumb_tray", "timer"):
            assert "box" in boxes[pid], pid
        assert boxes["power"]["box"][2] <= boxes["selector"]["box"][0]  # rocker left of the slide switch
