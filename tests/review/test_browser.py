"""The review page in a real browser: headless Chromium driven by Selenium through a whole review.

Open a tiny draft, accept a part, edit one, reject one, drag a box on the page image, press a button in
Try it, plan a goal, save; the saved file must load as a finished HAG and plan. Screenshots go to a tmp
folder (and to $MAGE_REVIEW_SHOTS when set, to look at them). Chromium and its driver are the Debian
packages at /usr/bin (`bash scripts/install_browser.sh`), so selenium-manager downloads nothing; a
machine without them fails here rather than skipping, so the page is never left untested by accident.
"""

from __future__ import annotations

import os
import shutil
import threading
from pathlib import Path
from typing import Any, Iterator

import pytest

from mage_cli.hag.io import load_hag
from mage_cli.review.server import ReviewServer
from mage_cli.review.session import ReviewSession
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import shortest_plan
from tests.review.drafts import write_tiny_draft

CHROMIUM = Path("/usr/bin/chromium")
CHROMEDRIVER = Path("/usr/bin/chromedriver")
INSTALL = "run `bash scripts/install_browser.sh` (Debian packages chromium and chromium-driver)"
WAIT_S = 20  # generous: the machine may be busy with other work


@pytest.fixture(scope="module")
def browser(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    """One headless Chromium for the module."""
    missing = [str(p) for p in (CHROMIUM, CHROMEDRIVER) if not p.exists()]
    if missing:
        pytest.fail(f"the review page's browser tests need {' and '.join(missing)}: {INSTALL}", pytrace=False)
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ModuleNotFoundError:
        pytest.fail('the review page\'s browser tests need selenium: pip install -e ".[dev]"', pytrace=False)
    options = webdriver.ChromeOptions()
    options.binary_location = str(CHROMIUM)
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                "--window-size=1400,1000", f"--user-data-dir={tmp_path_factory.mktemp('chromium-profile')}"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(str(CHROMEDRIVER)), options=options)
    try:
        yield driver
    finally:
        driver.quit()


@pytest.fixture
def served(tmp_path: Path) -> Iterator[ReviewServer]:
    """The review page of a fresh tiny draft, served on a free port for one test."""
    session = ReviewSession(write_tiny_draft(tmp_path / "manual"), by="ann", out=tmp_path / "out" / "oven.yaml")
    server = ReviewServer(session, port=0)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        yield server
    finally:
        server.shutdown()
        thread.join(timeout=10)


class Page:
    """Helpers over the driver: act and wait for the answer, find again after panels are swapped."""

    def __init__(self, driver: Any, shots: Path) -> None:
        from selenium.common.exceptions import NoSuchElementException, StaleElementReferenceException
        from selenium.webdriver.common.by import By
        from selenium.webdriver.support.ui import WebDriverWait

        self.driver, self.shots, self.By = driver, shots, By
        # a panel swapped in while we look leaves the element we held stale: look again
        self.wait = WebDriverWait(driver, WAIT_S, poll_frequency=0.05, ignored_exceptions=(NoSuchElementException,
                                                                      StaleElementReferenceException))

    def find(self, css: str) -> Any:
        return self.wait.until(lambda d: d.find_element(self.By.CSS_SELECTOR, css))

    def all(self, css: str) -> list[Any]:
        return self.driver.find_elements(self.By.CSS_SELECTOR, css)

    def status(self) -> str:
        return self.driver.find_element(self.By.ID, "status").text

    def answered(self, expect: str) -> str:
        """Wait until the status bar shows the answer to the last action, and return it."""
        self.wait.until(lambda d: expect in self.status(), message=f"no {expect!r} in the status bar")
        return self.status()

    def act(self, element: Any, expect: str) -> str:
        """Click (or submit) and wait for the status bar to say `expect`."""
        self.driver.execute_script("document.getElementById('status').textContent = '';")
        element.click()
        return self.answered(expect)

    def shot(self, name: str) -> Path:
        path = self.shots / name
        self.driver.save_screenshot(str(path))
        extra = os.environ.get("MAGE_REVIEW_SHOTS")
        if extra:  # to look at them by hand
            Path(extra).mkdir(parents=True, exist_ok=True)
            shutil.copy(path, Path(extra) / name)
        return path


def test_a_whole_review_in_the_browser(browser: Any, served: ReviewServer, tmp_path: Path) -> None:
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.support.ui import Select

    page = Page(browser, tmp_path)
    browser.get(served.url)
    assert page.find("mark#evidence-mark").text == "1 oven door"  # the first proposal's quote, marked
    page.shot("01-open.png")

    # accept one part, edit another, reject the one the manual does not have
    page.act(page.find('li[data-key="parts/door"] button[data-op="accept"]'), "accepted oven door")
    assert "verified" in page.find('li[data-key="parts/door"]').get_attribute("class")
    page.find('li[data-key="parts/timer"] button[data-op="edit-open"]').click()
    aliases = page.find('li[data-key="parts/timer"] textarea[name="aliases"]')
    aliases.clear()
    aliases.send_keys("timer")
    page.act(page.find('li[data-key="parts/timer"] form.edit button[type="submit"]'), "edited timer knob")
    page.act(page.find('li[data-key="parts/light"] button[data-op="reject"]'), "rejected light switch")
    assert not page.all('li[data-key="parts/light"]')

    # select the door and drag its box on the page image
    page.find('li[data-key="parts/door"] a.select').click()
    page.wait.until(lambda d: page.find("#page-wrap").get_attribute("data-part") == "door")
    image = page.find("#page-img")
    width, height = image.size["width"], image.size["height"]
    page.driver.execute_script("document.getElementById('status').textContent = '';")
    # offsets are from the image's centre: from (10%, 20%) of the image to (60%, 60%)
    ActionChains(browser).move_to_element_with_offset(image, int(-0.4 * width), int(-0.3 * height)) \
        .click_and_hold().move_by_offset(int(0.25 * width), int(0.2 * height)) \
        .move_by_offset(int(0.25 * width), int(0.2 * height)).release().perform()
    page.answered("set the box of door on page 2")
    assert page.find("#evidence .box.selected").text == "oven door"
    x1, y1, x2, y2 = served.session.data["parts"][0]["boxes"]["page-02"]["box"]
    assert abs(x1 - 0.1) < 0.03 and abs(y1 - 0.2) < 0.03 and abs(x2 - 0.6) < 0.03 and abs(y2 - 0.6) < 0.03
    page.shot("02-box.png")

    # accept what is left, layer by layer, and give the appliance its split
    while page.all('button[data-op="accept_layer"]'):
        page.act(page.all('button[data-op="accept_layer"]')[0], "accepted")
    Select(page.find("#split-select")).select_by_value("train")
    page.act(page.find('#meta-form button[type="submit"]'), "split train")
    assert "Save writes a finished HAG" in page.find("#outcome").text

    # try it: a button of a part, then a plan to a goal
    page.act(page.find('button[data-action="open(oven door)"]'), "open(oven door): door=open")
    assert "open" in page.find("#try-state").text
    goal = page.find("#goal-input")
    goal.send_keys("status=running")
    page.act(page.find('#goal-form button[type="submit"]'), "plan: plan")
    plan = page.find("#plan").text
    assert "close(oven door)" in plan and "press(start button, 1)" in plan
    page.shot("03-tryit.png")

    page.act(page.find("#save"), "saved the verified HAG")
    page.shot("04-saved.png")
    severe = [e for e in browser.get_log("browser") if e.get("level") == "SEVERE"]
    assert severe == [], severe  # no script error, no failed request

    hag = load_hag(served.session.out)  # validates, and is no longer a draft
    assert [p.id for p in hag.parts] == ["door", "timer", "start"]
    assert hag.parts[1].aliases == ("timer",)
    assert hag.parts[0].boxes["page-02"]["provenance"] == {"page": 2, "status": "verified", "by": "ann"}
    assert all(p["provenance"]["status"] == "verified" for p in hag.raw["parts"])
    sim = Simulator(hag)
    assert shortest_plan(sim, sim.initial_state(), dict([sim.resolve_condition("status=running")]))
    assert (tmp_path / "04-saved.png").stat().st_size > 10_000


def test_undo_and_a_refused_edit_in_the_browser(browser: Any, served: ReviewServer, tmp_path: Path) -> None:
    page = Page(browser, tmp_path)
    browser.get(served.url)
    page.act(page.find('li[data-key="parts/light"] button[data-op="reject"]'), "rejected light switch")
    page.act(page.find("#undo"), "undid reject")
    assert page.find('li[data-key="parts/light"]')
    page.find('li[data-key="parts/door"] button[data-op="edit-open"]').click()
    states = page.find('li[data-key="parts/door"] textarea[name="states"]')
    states.clear()
    states.send_keys("type: [binary")
    message = page.act(page.find('li[data-key="parts/door"] form.edit button[type="submit"]'), "YAML syntax error")
    assert "error" in page.find("#status").get_attribute("class") and "fix:" in message
    assert served.session.review.changes == []
