"""Page writers: one module per page type of a manual, each turning the HAG into that page's blocks.

Every writer has the same shape, `write(ctx, pages) -> one list of blocks per page`, where `ctx` is
the `ManualContext` of the manual (its HAG, lexicon and seeded style). `mage_cli.library.manual.text`
picks the writer for each page type and assembles the pages. Shared pieces: `context` (the manual's
state and style), `flow` (spreading sections over pages), `phrasing` (sentence helpers), `behaviour`
(what the HAG's logic does), `actions` and `controls` (one control's description).
"""
