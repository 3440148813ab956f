"""`mage review DRAFT`: the review page that turns a draft HAG into a verified HAG, served until Ctrl-C."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Annotated, Optional

import typer

from mage_cli.cli.console import check_output_file, log
from mage_cli.extras import requires_extra


def review(
    draft: Annotated[Path, typer.Argument(help="The draft HAG to review (e.g. FOLDER/annotated.yaml from mage annotate).")],
    out: Annotated[Optional[Path], typer.Option("--out", "-o", help="Where Save writes the verified HAG (default: verified.yaml beside the draft); its history goes beside it.")] = None,
    port: Annotated[int, typer.Option("--port", min=0, max=65535, help="Port on 127.0.0.1 (0: a free one).")] = 0,
    no_browser: Annotated[bool, typer.Option("--no-browser", help="Do not open the page in a browser.")] = False,
    by: Annotated[Optional[str], typer.Option("--by", help="Who reviews: the provenance `by:` of what you verify (default: $USER).")] = None,
    fresh: Annotated[bool, typer.Option("--fresh", help="Start over instead of resuming the history beside --out.")] = False,
) -> int:
    """Serve the review page for DRAFT on 127.0.0.1 until Ctrl-C; the URL (with its token) goes to stdout.

    The page shows each proposal's evidence on its page, lets you accept, edit or reject it, add parts,
    draw part boxes on the page images, try the appliance in the simulator and save (atomically; the
    `draft:` block goes once nothing is left to review). Every change is kept in
    OUT.history.jsonl, so running the same command again resumes the review."""
    with requires_extra("mage review"):
        from mage_cli.review.server import ReviewServer
    from mage_cli.review.session import ReviewSession, default_out

    check_output_file(out or default_out(draft))  # Save and the history write there: refuse a bad place first
    session = ReviewSession(draft, by=by or os.environ.get("USER") or "reviewer", out=out, fresh=fresh)
    server = ReviewServer(session, port=port)
    if session.resumed:
        log(f"resumed {session.resumed} change(s) from {session.history}")
    log(f"reviewing {draft}: {len(session.review.proposed())} item(s) proposed; Save writes {session.out}")
    log(f"review page: {server.url}  (Ctrl-C to stop)")
    typer.echo(server.url)  # on stdout for scripts and tests; flushed line by line by typer.echo
    if not no_browser:
        import webbrowser

        webbrowser.open(server.url)
    try:
        server.serve_forever()
    except KeyboardInterrupt:  # Ctrl-C is how a review ends: not an error
        pass
    finally:
        server.shutdown()
    if session.unsaved:
        log(f"stopped with unsaved changes; run the same command to resume them ({session.history})")
    else:
        log("stopped")
    return 0


def register(app: typer.Typer) -> None:
    """Add the command to the app."""
    app.command("review")(review)
