// mage review: the page is rendered on the server; this script posts each action as JSON to
// /api/<action>, swaps in the panels the answer carries, and draws the box being dragged on the page image.
"use strict";
(function () {
  const token = document.body.dataset.token;
  const view = { key: document.body.dataset.key || null, page: Number(document.body.dataset.page) || null };
  const statusBar = document.getElementById("status");

  function say(message, ok) {
    statusBar.textContent = message || "";
    statusBar.classList.toggle("error", ok === false);
  }

  function markCurrent() {
    document.querySelectorAll(".item").forEach(function (li) {
      li.classList.toggle("current", li.dataset.key === view.key);
    });
    // Scroll the page text to the quoted span (a real page's text is longer than its box).
    const mark = document.getElementById("evidence-mark");
    const text = document.getElementById("page-text");
    if (mark && text) text.scrollTop = Math.max(0, mark.offsetTop - text.offsetTop - text.clientHeight / 3);
  }

  async function post(action, body) {
    const payload = Object.assign({ view: view }, body || {});
    let answer;
    try {
      const response = await fetch("/api/" + action, {
        method: "POST",
        headers: { "Content-Type": "application/json", "X-Review-Token": token },
        body: JSON.stringify(payload),
      });
      answer = await response.json();
    } catch (err) {
      say("the review server did not answer (" + err + ")", false);
      return null;
    }
    // Keep what the reviewer was typing in Try it, and which edit forms were open, across the swap.
    const goal = document.getElementById("goal-input");
    const goalText = goal ? goal.value : "";
    Object.entries(answer.panels || {}).forEach(function ([name, html]) {
      const panel = document.getElementById(name);
      if (panel) panel.innerHTML = html;
    });
    const newGoal = document.getElementById("goal-input");
    if (newGoal && !newGoal.value) newGoal.value = goalText;
    view.key = answer.view ? answer.view.key : view.key;
    view.page = answer.view ? answer.view.page : view.page;
    markCurrent();
    say(answer.message, answer.ok);
    return answer;
  }

  function itemOf(element) {
    return element.closest(".item");
  }

  function formData(form) {
    const out = {};
    new FormData(form).forEach(function (value, name) { out[name] = value; });
    return out;
  }

  document.addEventListener("click", function (event) {
    const select = event.target.closest("a.select");
    if (select) {
      event.preventDefault();
      const li = itemOf(select);
      view.key = li.dataset.key;
      view.page = Number(li.dataset.page) || null;
      post("view");
      return;
    }
    const button = event.target.closest("button[data-op]");
    if (!button) return;
    const op = button.dataset.op;
    const li = itemOf(button);
    if (op === "edit-open") { li.querySelector("form.edit").hidden = false; return; }
    if (op === "edit-close") { li.querySelector("form.edit").hidden = true; return; }
    if (op === "accept" || op === "reject") { post(op, { key: li.dataset.key }); return; }
    if (op === "accept_layer") { post(op, { layer: button.dataset.layer }); return; }
    if (op === "try_apply") { post(op, { action: button.dataset.action }); return; }
    post(op);  // undo, save, try_reset
  });

  document.addEventListener("submit", function (event) {
    const form = event.target;
    event.preventDefault();
    if (form.classList.contains("edit")) {
      post("edit", Object.assign({ key: itemOf(form).dataset.key }, formData(form)));
    } else if (form.id === "add-part-form") {
      post("add_part", formData(form));
    } else if (form.id === "add-form") {
      post("add", formData(form));
    } else if (form.id === "meta-form") {
      post("meta", formData(form));
    } else if (form.id === "try-form") {
      post("try_apply", formData(form));
    } else if (form.id === "goal-form") {
      post("try_plan", formData(form));
    }
  });

  document.addEventListener("change", function (event) {
    if (event.target.id === "page-select") {
      view.page = Number(event.target.value);
      post("view");
    }
  });

  // Drawing a box: press on the page image, drag, release; the box is sent in fractions of the image.
  let drag = null;
  function fraction(wrap, event) {
    const r = wrap.getBoundingClientRect();
    return [Math.min(1, Math.max(0, (event.clientX - r.left) / r.width)),
            Math.min(1, Math.max(0, (event.clientY - r.top) / r.height))];
  }
  function drawDrag(wrap, a, b) {
    const box = wrap.querySelector("#drag-box");
    box.hidden = false;
    box.style.left = Math.min(a[0], b[0]) * 100 + "%";
    box.style.top = Math.min(a[1], b[1]) * 100 + "%";
    box.style.width = Math.abs(a[0] - b[0]) * 100 + "%";
    box.style.height = Math.abs(a[1] - b[1]) * 100 + "%";
  }
  document.addEventListener("mousedown", function (event) {
    const wrap = event.target.closest("#page-wrap");
    if (!wrap || event.button !== 0) return;
    event.preventDefault();
    drag = { wrap: wrap, start: fraction(wrap, event) };
  });
  document.addEventListener("mousemove", function (event) {
    if (drag) drawDrag(drag.wrap, drag.start, fraction(drag.wrap, event));
  });
  document.addEventListener("mouseup", function (event) {
    if (!drag) return;
    const end = fraction(drag.wrap, event);
    const a = drag.start;
    const wrap = drag.wrap;
    drag = null;
    const box = [Math.min(a[0], end[0]), Math.min(a[1], end[1]), Math.max(a[0], end[0]), Math.max(a[1], end[1])];
    if (box[2] - box[0] < 0.005 || box[3] - box[1] < 0.005) {
      wrap.querySelector("#drag-box").hidden = true;
      return;  // a click, not a drag
    }
    post("box", { part: wrap.dataset.part, page: Number(wrap.dataset.page), box: box });
  });

  markCurrent();
})();
