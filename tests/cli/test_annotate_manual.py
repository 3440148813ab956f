"""`mage annotate FOLDER` on a manual `mage collect` wrote: the part layer proposed, a valid draft beside
collect's, every part with its page, span and quote; and the clear line for a broken folder."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from mage_cli.cli.app import main
from mage_cli.hag.validate import check_hag
from mage_cli.library.variants import build_instance
from tests.collect import docs_fixtures as fx


@pytest.fixture(scope="module")
def collected(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("annotate_manual")
    (root / "microwave-100.pdf").write_bytes(fx.library_manual_pdf("microwave", 100))
    assert main(["collect", str(root / "microwave-100.pdf"), "--out", str(root / "collected"), "--dpi", "50"]) == 0
    return root / "collected"


def test_a_collected_manual_gets_its_parts_proposed(collected: Path, capsys) -> None:
    [folder] = [p.parent for p in collected.glob("*/hag.yaml")]
    capsys.readouterr()
    assert main(["annotate", str(collected)]) in (0, None)  # the collect output folder: each manual in it
    [line] = capsys.readouterr().out.splitlines()
    assert line.startswith(f"annotated {folder}: 5 part(s) proposed (button 3, dial 1, door 1)")  # the display waits
    assert line.endswith("annotated.yaml")
    draft = yaml.safe_load((folder / "annotated.yaml").read_text())
    assert check_hag(draft) == []
    assert draft["draft"] == {"stage": "annotated", "by": "mage-annotate", "lacks": ["boxes"]}
    truth = build_instance("microwave", 100)
    assert [(p["name"], p["kind"]) for p in draft["parts"]] == [(p["name"], p["kind"]) for p in truth["parts"]
                                                                 if p["kind"] != "display"]
    for part in draft["parts"]:
        prov = part["provenance"]
        page = next(p for p in draft["pages"] if p["number"] == prov["page"])
        text = (folder / page["text_file"]).read_text(encoding="utf-8")
        assert prov["status"] == "proposed" and text[prov["span"][0]:prov["span"][1]] == prov["quote"]
        assert part["name"] in prov["quote"] and prov["page"] in part["pages"]
    assert yaml.safe_load((folder / "hag.yaml").read_text())["draft"]["stage"] == "collected"  # left as it was


def test_a_folder_with_a_missing_page_text_is_one_line(collected: Path, tmp_path: Path, capsys) -> None:
    import shutil

    [folder] = [p.parent for p in collected.glob("*/hag.yaml")]
    broken = tmp_path / folder.name
    shutil.copytree(folder, broken)
    (broken / "annotated.yaml").unlink(missing_ok=True)
    next((broken / "pages").glob("page-003.txt")).unlink()
    capsys.readouterr()
    assert main(["annotate", str(broken)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "page 3's text file" in err[0] and "collect the manual again" in err[0]
    assert not (broken / "annotated.yaml").exists()


def test_a_folder_with_a_missing_page_image_is_one_line(collected: Path, tmp_path: Path, capsys) -> None:
    import shutil

    [folder] = [p.parent for p in collected.glob("*/hag.yaml")]
    broken = tmp_path / folder.name
    shutil.copytree(folder, broken)
    (broken / "annotated.yaml").unlink(missing_ok=True)
    (broken / "pages" / "page-005.png").unlink()
    capsys.readouterr()
    assert main(["annotate", str(broken)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "page 5's image 'pages/page-005.png' is missing" in err[0] and "collect the manual again" in err[0]
    assert not (broken / "annotated.yaml").exists()


def test_a_draft_may_leave_out_states_only_while_it_lacks_them(collected: Path) -> None:
    [folder] = [p.parent for p in collected.glob("*/hag.yaml")]
    if not (folder / "annotated.yaml").exists():
        assert main(["annotate", str(folder)]) in (0, None)
    draft = yaml.safe_load((folder / "annotated.yaml").read_text())
    assert check_hag(draft) == [] and "states" not in draft["draft"]["lacks"]
    for part in draft["parts"]:
        part["states"] = {"type": part["states"]["type"]}
    problems = [p.message for p in check_hag(draft)]
    assert any("needs nodes" in m for m in problems) and any("no action edges" in m for m in problems)
    draft["draft"]["lacks"].append("states")
    for layer in ("logic", "variables", "objects", "locations"):
        draft.pop(layer, None)
    assert check_hag(draft) == []


def test_the_draft_plans_like_the_library_appliance(collected: Path) -> None:
    """The offline draft of the collected microwave manual: its settings, moves and logic are the library
    HAG's closely enough that plans made on it work in the library's simulator."""
    from mage_cli.annotate.agreement import plan_agreement
    from mage_cli.hag.io import load_hag_dict
    from mage_cli.synth.plans import SynthConfig, tasks_for_hag

    [folder] = [p.parent for p in collected.glob("*/hag.yaml")]
    if not (folder / "annotated.yaml").exists():
        assert main(["annotate", str(folder)]) in (0, None)
    draft = yaml.safe_load((folder / "annotated.yaml").read_text())
    truth = build_instance("microwave", 100)
    tasks = tasks_for_hag(load_hag_dict(truth), SynthConfig(tasks_per_appliance=12))
    result = plan_agreement(draft, truth, tasks)
    assert result.tasks == 12 and result.agreed >= 10, result.reasons
    door = next(p for p in draft["parts"] if p["name"] == "oven door")
    assert [(e["from"], e["to"], e["action"]) for e in door["states"]["edges"]] == [("closed", "open", "open"),
                                                                                    ("open", "closed", "close")]
    start = next(p for p in draft["parts"] if p["name"] == "start button")
    assert {"status": "running"} in [e.get("effects", {}).get("set") for e in start["states"]["edges"]]
    for edge in start["states"]["edges"]:
        prov = edge["provenance"]
        text = (folder / f"pages/page-{prov['page']:03d}.txt").read_text(encoding="utf-8")
        assert text[prov["span"][0]:prov["span"][1]] == prov["quote"] and "start button" in prov["quote"]


def test_a_library_appliance_folder_is_still_rendered(tmp_path: Path, capsys) -> None:
    from mage_cli.cli.annotate import _collected_folders
    from mage_cli.hag.io import save_hag

    folder = tmp_path / "microwave_00001"
    (folder / "pages").mkdir(parents=True)
    save_hag(build_instance("microwave", 1), folder / "hag.yaml")  # a finished HAG beside its pages
    assert _collected_folders([str(folder)]) == ([], [str(folder)])
