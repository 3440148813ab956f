"""Proposals for a HAG draft's part, state and logic layers, read from a collected manual (issue #14).

This package holds the offline proposers; `parts` reads the part layer (numbered callout legends, and
each part's description sentence for its kind) from page texts, with the page and text span of each
proposal. The state and logic layers, the LLM option and the review page build on it.
"""
