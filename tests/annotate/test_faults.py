"""mage_cli.annotate.faults: interlocks read from a troubleshooting table whose cells the text layer runs
together, the cause cut where a cell starts, an object's place taken from the remedy."""

from __future__ import annotations

from typing import Any

from mage_cli.annotate.faults import fault_locks, new_locks
from mage_cli.annotate.logic import Proposal
from mage_cli.annotate.vocabulary import Sentence, find_vocabulary


def _parts() -> list[dict[str, Any]]:
    binary = {"type": "binary", "initial": "down", "nodes": [{"id": "down", "label": "down"},
                                                              {"id": "raised", "label": "raised"}]}
    dial = {"type": "discrete", "initial": "off", "nodes": [{"id": "off", "label": "off"}, {"id": "s1", "label": "1"}]}
    return [{"id": "head", "name": "mixer head", "states": binary},
            {"id": "speed_dial", "name": "speed dial", "states": dial},
            {"id": "pulse_key", "name": "pulse key", "states": {"type": "momentary"}}]


TABLE = ("Problem Cause Solution\r\nThe appliance does not work at all The plug is not inserted or there is no\r\n"
         "power at the socket Insert the plug firmly\r\nThe speed dial does not\r\nrespond\r\nThe mixer head is raised "
         "Lower the mixer head\r\nThe pulse key does not respond The speed dial is not at off Turn the speed dial to off\r\n"
         "The bowl does not respond It is not fitted Fit the bowl\r\n")


def test_rows_whose_fault_is_a_part_become_interlocks_on_it() -> None:
    vocab = find_vocabulary(_parts(), [TABLE])
    locks = fault_locks(vocab, [TABLE], ["troubleshooting"], [9])
    assert [(lock.data["when"], lock.data["blocks"]) for lock in locks] == [
        ({"head": "raised"}, {"parts": ["speed_dial"]}),
        ({"speed_dial": {"not": "off"}}, {"parts": ["pulse_key"]})]
    first = locks[0].sentence
    assert first.page == 9 and first.text == "The speed dial does not respond The mixer head is raised"
    assert " ".join(TABLE[first.start:first.end].split()) == first.text  # the span is the page text's


def test_other_pages_are_not_read_as_fault_tables() -> None:
    vocab = find_vocabulary(_parts(), [TABLE])
    assert fault_locks(vocab, [TABLE], ["operating_instructions"], [9]) == []


def test_an_objects_place_comes_from_the_remedy() -> None:
    table = ("The speed dial does not respond The bowl is on the counter Place the bowl on the bowl seat (lock it "
             "in first)\r\n")
    vocab = find_vocabulary(_parts(), [table])
    vocab.objects = {"bowl": {"id": "bowl", "name": "bowl", "locations": ["counter", "seat"]}}
    vocab.places = {"counter": "counter", "bowl seat": "seat"}
    locks = fault_locks(vocab, [table], ["troubleshooting"], [3])
    # a bowl held in the hand is neither on the counter nor on the seat: the dial needs it on the seat
    assert locks[0].data["when"] == {"bowl": {"not": "seat"}}


def test_a_part_whose_guards_name_the_cause_keeps_them() -> None:
    vocab = find_vocabulary(_parts(), [TABLE])
    locks = fault_locks(vocab, [TABLE], ["troubleshooting"], [9])
    told = Sentence(4, 0, 10, "The pulse key only responds while the speed dial is at off.")
    guards = {"pulse_key": [Proposal("requires", {"requires": {"speed_dial": "off"}, "scope": "all"}, told, "pulse_key")]}
    kept = new_locks(locks, guards, [])
    assert [lock.data["blocks"]["parts"] for lock in kept] == [["speed_dial"]]
