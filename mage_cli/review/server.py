"""The review page as a Flask app on 127.0.0.1, behind a random token, served by werkzeug.

Flask gives routing, Jinja templates with HTML escaping on (page texts come from arbitrary manuals),
static files and JSON in a small, well-kept package; werkzeug's threaded server is enough for one
reviewer on this machine. Every request must carry the token (`?token=` in the URL the command prints,
or the `X-Review-Token` header the page's script sends), else 403: another local user or a web page
in the browser cannot read or change the draft. The page is rendered on the server; each action posts
JSON to `/api/<action>` and gets every panel back as HTML, so the script only swaps panels and draws
the box being dragged.
"""

from __future__ import annotations

import hmac
import secrets
import socket
import threading
from typing import Any, Callable

from flask import Flask, abort, jsonify, render_template, request, send_file
from werkzeug.exceptions import HTTPException
from werkzeug.serving import WSGIRequestHandler, make_server

from mage_cli.errors import MageError, ReviewError
from mage_cli.review.session import ReviewSession
from mage_cli.review.views import context

HOST = "127.0.0.1"
PANELS = ("toolbar", "evidence", "meta", "problems", "proposals", "tryit")


class _QuietHandler(WSGIRequestHandler):
    """werkzeug's handler without its access log on stderr (the command's stderr is for its own lines)."""

    def log_request(self, code: int | str = "-", size: int | str = "-") -> None:
        """No access log."""
        return


def _int(value: Any) -> int | None:
    try:
        return int(value)
    except (TypeError, ValueError):
        return None


def _lines(text: Any) -> list[str]:
    return [line.strip() for line in str(text or "").splitlines() if line.strip()]


def create_app(session: ReviewSession, token: str) -> Flask:
    """The Flask app of one review session."""
    app = Flask(__name__, static_folder="static", template_folder="templates")
    app.config["JSON_SORT_KEYS"] = False
    lock = threading.Lock()  # werkzeug serves requests on threads; the session is one document

    @app.before_request
    def _check_token() -> None:
        given = request.args.get("token") or request.headers.get("X-Review-Token") or ""
        if not hmac.compare_digest(given.encode(), token.encode()):
            abort(403)

    @app.errorhandler(Exception)
    def _unexpected(err: Exception) -> Any:
        # A bug must not leave the page's script parsing an HTML error page: answer in the page's JSON
        # (HTTP errors such as the 403 keep their own answer; tests run with exceptions propagated).
        if isinstance(err, HTTPException):
            return err
        return jsonify({"ok": False, "panels": {}, "message": f"internal error: {type(err).__name__}: {err} "
                        "(fix: reload the page; the history keeps every change made so far)"}), 500

    @app.context_processor
    def _token() -> dict[str, Any]:
        return {"token": token}

    @app.get("/")
    def page() -> str:
        """The whole page, showing `?key=` (default: the first proposal) on `?page=`."""
        with lock:
            proposed = session.review.proposed()
            key = request.args.get("key") or (proposed[0].key if proposed else None)
            return render_template("page.html", **context(session, key, _int(request.args.get("page"))))

    @app.get("/page/<int:number>.png")
    def page_image(number: int) -> Any:
        """A page's image file."""
        with lock:
            try:
                path = session.page_image(number)
            except ReviewError:
                abort(404)
        return send_file(path)

    @app.get("/api/state")
    def state() -> Any:
        """The review in JSON (items, problems, what a save writes), for scripts and tests."""
        with lock:
            result = session.review.outcome()
            return jsonify({
                "items": [{"key": it.key, "layer": it.layer, "title": it.title, "status": it.status}
                          for it in session.review.items()],
                "problems": list(session.review.problems()), "changes": len(session.review.changes),
                "finished": result.finished, "reasons": list(result.reasons), "out": str(session.out)})

    actions = _actions(session)

    @app.post("/api/<action>")
    def api(action: str) -> Any:
        """Run one action and answer with its message and every panel re-rendered."""
        body = request.get_json(silent=True) or {}
        view = body.get("view") if isinstance(body.get("view"), dict) else {}
        key, page_number = view.get("key"), _int(view.get("page"))
        handler = actions.get(action)
        if handler is None:
            abort(404)
        with lock:
            try:
                message, new_key = handler(body)
                ok, status = True, 200
                if new_key is not None:
                    key = new_key or None
            except MageError as err:
                message, ok, status = err.one_line(), False, 400
            ctx = context(session, key, page_number)
            panels = {name: render_template(f"_{name}.html", **ctx) for name in PANELS}
            shown = ctx["evidence"]
            return jsonify({"ok": ok, "message": message, "panels": panels,
                            "view": {"key": shown.item.key if shown.item else None, "page": shown.page}}), status

    return app


Handler = Callable[[dict[str, Any]], tuple[str, str | None]]  # body -> (message, the key to show or None)


def _actions(session: ReviewSession) -> dict[str, Handler]:
    """The page's actions: each changes the session and says what it did."""
    review = session.review

    def changed(message: str, key: str | None = None) -> tuple[str, str | None]:
        """Record the history after a change, then answer."""
        session.record()
        return message, key

    def view(body: dict[str, Any]) -> tuple[str, str | None]:
        """Only show another selection or page."""
        return "", None

    def accept(body: dict[str, Any]) -> tuple[str, str | None]:
        """Accept `key` or `keys`."""
        keys = body.get("keys") or [body.get("key")]
        review.accept(*keys)
        return changed(f"accepted {review.item(keys[0]).title}" if len(keys) == 1 else f"accepted {len(keys)} items")

    def accept_layer(body: dict[str, Any]) -> tuple[str, str | None]:
        """Accept every proposal of `layer`."""
        change = review.accept_layer(str(body.get("layer")))
        return changed(f"accepted {len(change['keys'])} item(s)")

    def reject(body: dict[str, Any]) -> tuple[str, str | None]:
        """Remove `key`."""
        title = review.item(str(body.get("key"))).title
        review.reject(str(body.get("key")))
        return changed(f"rejected {title}")

    def edit(body: dict[str, Any]) -> tuple[str, str | None]:
        """Edit `key`: a part by its fields, anything else as YAML."""
        key = str(body.get("key"))
        title = review.item(key).title
        if review.item(key).is_part:
            review.edit_part(key, name=str(body.get("name", "")), kind=str(body.get("kind", "")),
                             aliases=_lines(body.get("aliases")), states=str(body.get("states") or ""),
                             other=str(body["other"]) if "other" in body else None)
        else:
            review.edit_yaml(key, str(body.get("yaml") or ""))
        return changed(f"edited {title}", key)

    def add_part(body: dict[str, Any]) -> tuple[str, str | None]:
        """Add a part the draft missed."""
        ident = review.add_part(str(body.get("name", "")), str(body.get("kind", "")), page=_int(body.get("page")),
                                aliases=_lines(body.get("aliases")), states=str(body.get("states") or ""))
        return changed(f"added part {ident}", f"parts/{ident}")

    def add(body: dict[str, Any]) -> tuple[str, str | None]:
        """Add a variable, logic entry or object given as YAML."""
        target = str(body.get("target") or "")
        review.add(target, str(body.get("yaml") or ""))
        return changed(f"added to {target}")

    def box(body: dict[str, Any]) -> tuple[str, str | None]:
        """Set `part`'s box on `page`."""
        part, page = str(body.get("part") or ""), _int(body.get("page"))
        if not part:
            raise ReviewError("no part selected", where="box", fix="select a part (or one of its states) first, then drag")
        review.set_box(part, page or 0, body.get("box"))
        return changed(f"set the box of {part} on page {page}")

    def meta(body: dict[str, Any]) -> tuple[str, str | None]:
        """Set the category and/or split."""
        review.set_meta(**{k: body[k] for k in ("category", "split") if k in body})
        return changed("set " + ", ".join(f"{k} {body[k] or '(none)'}" for k in ("category", "split") if k in body))

    def undo(body: dict[str, Any]) -> tuple[str, str | None]:
        """Take back the last change."""
        change = session.undo()
        return f"undid {change['op']}", None

    def save(body: dict[str, Any]) -> tuple[str, str | None]:
        """Write the output."""
        return session.save().summary(), None

    def try_apply(body: dict[str, Any]) -> tuple[str, str | None]:
        """Try an action in the simulator."""
        session.tryit.load(session.data)
        return session.tryit.apply(str(body.get("action") or "").strip()), None

    def try_reset(body: dict[str, Any]) -> tuple[str, str | None]:
        """Put the simulator back to the initial state."""
        session.tryit.load(session.data)
        session.tryit.reset()
        return "Try it: back to the initial state", None

    def try_plan(body: dict[str, Any]) -> tuple[str, str | None]:
        """Plan from the simulator's state to `goal`."""
        session.tryit.load(session.data)
        result = session.tryit.plan(str(body.get("goal") or ""))
        return f"plan: {result.verdict} ({result.message})", None

    return {"view": view, "accept": accept, "accept_layer": accept_layer, "reject": reject, "edit": edit,
            "add_part": add_part, "add": add, "box": box, "meta": meta, "undo": undo, "save": save,
            "try_apply": try_apply, "try_reset": try_reset, "try_plan": try_plan}


class ReviewServer:
    """The review page of `session` served on 127.0.0.1:`port` (0: a free port) with a random token."""

    def __init__(self, session: ReviewSession, *, port: int = 0, token: str | None = None) -> None:
        self.session = session
        self.token = token or secrets.token_urlsafe(24)
        self.app = create_app(session, self.token)
        # The socket is bound here, not by werkzeug: on a failure werkzeug prints and exits the process.
        self._socket = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        try:
            self._socket.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # a restart on the same port
            self._socket.bind((HOST, port))
            self._socket.listen(64)
        except OSError as err:
            self._socket.close()
            raise ReviewError(f"cannot listen on {HOST}:{port} ({err.strerror})", where="--port",
                              fix="pass another --port, or --port 0 for a free one") from None
        self._port = int(self._socket.getsockname()[1])
        self._server = make_server(HOST, self._port, self.app, threaded=True, request_handler=_QuietHandler,
                                   fd=self._socket.fileno())

    @property
    def port(self) -> int:
        """The port it listens on."""
        return self._port

    @property
    def url(self) -> str:
        """The page's address, token included."""
        return f"http://{HOST}:{self.port}/?token={self.token}"

    def serve_forever(self) -> None:
        """Serve until `shutdown` (from another thread) or KeyboardInterrupt."""
        self._server.serve_forever()

    def shutdown(self) -> None:
        """Stop serving and close the socket."""
        self._server.shutdown()
        self._server.server_close()
        self._socket.close()
