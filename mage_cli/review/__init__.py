"""`mage review`: turn a draft HAG into a verified HAG on a local web page.

The library parts, each with one job: `address` (keys of reviewable items), `items` (the items with
their layer and evidence), `changes` (change records applied to a document), `model` (a review with
undo), `outcome` (what a save writes), `source` (loading the draft and its pages), `history` (the
resumable history file), `save` (writing the result), `session` (all of it for one draft), `tryit`
(the simulator on the draft), `views` (what each panel shows) and `server` (the Flask page, the only
module that needs the `[review]` extra).
"""
