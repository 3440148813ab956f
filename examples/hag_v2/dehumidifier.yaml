# A portable dehumidifier with Power, Mode, Fan, Timer and +/- keys, written by hand as a HAG v2 from a
# general reading of how such panels work in public manuals (no one manual copied; brand and model made
# up). It has hold gestures (Mode held 3 s resets the filter reminder), a two-button chord (Fan and
# Timer held together for the child lock, one pseudo-part today) and a tank precondition: it does not
# run while the bucket is full or out.
schema_version: 2
id: dehumidifier_v2
category: dehumidifier
split: train
document:
  id: manual_dehumidifier_v2
  brand: Handwritten
  model: DH-20
  language: en
  source: "hand-written HAG v2 example (mage dev set, issue #12)"
  page_count: 2
pages:
  - {number: 1, type: product_overview, title: Control panel}
  - {number: 2, type: operating_instructions, title: Modes and the timer}
variables:
  - {id: status, name: status, type: enum, values: ["off", running], initial: "off"}
  - {id: mode, name: mode, type: enum, values: [auto, continuous, dry], initial: auto}
  - {id: fan, name: fan speed, type: enum, values: [low, high], initial: low}
  # what + and - edit: the target humidity, or the timer after the Timer key
  - {id: field, name: field, type: enum, values: [humidity, timer], initial: humidity}
  - {id: humidity, name: target humidity, type: number, min: 35, max: 85, step: 5, initial: 50, unit: "%"}
  # when running, the timer switches the unit off after it; when off, it switches it on
  - {id: timer, name: timer, type: duration, min: 0s, max: 24h, step: 1h, initial: 0s, format: hmm}
  - {id: bucket_water, name: bucket water, type: enum, values: [ok, full], initial: full}
  - {id: filter_alert, name: filter reminder, type: enum, values: ["off", "on"], initial: "on"}
  - {id: child_lock, name: child lock, type: enum, values: ["off", "on"], initial: "off"}
parts:
  - id: bucket
    name: water bucket
    kind: drawer
    pages: [2]
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        # pulling the bucket out stops the unit; it goes back emptied
        - {from: in_place, to: removed, action: pull, effects: {set: {status: "off", bucket_water: ok}}}
        - {from: removed, to: in_place, action: push}
  - id: power
    name: power button
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: running}, effects: {set: {status: "off", field: humidity}}}
        - {action: press, requires: {bucket: in_place, bucket_water: ok}, message: empty the bucket and put it back first, effects: {set: {status: running}}}
  - id: mode_key
    name: mode button
    kind: button
    pages: [1, 2]
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: auto}, requires: {status: running}, effects: {set: {mode: continuous, field: humidity}}}
        - {action: press, when: {mode: continuous}, requires: {status: running}, effects: {set: {mode: dry, field: humidity}}}
        - {action: press, requires: {status: running}, message: switch the unit on first, effects: {set: {mode: auto, field: humidity}}}
        # held 3 s: the filter reminder is reset (after cleaning the filter)
        - {action: hold, duration: 3s, effects: {set: {filter_alert: "off"}}}
  - id: fan_key
    name: fan button
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {fan: low}, requires: {status: running}, effects: {set: {fan: high}}}
        - {action: press, requires: {status: running}, effects: {set: {fan: low}}}
  - id: timer_key
    name: timer button
    kind: button
    pages: [1, 2]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {field: timer}, effects: {set: {field: humidity}}}
        - {action: press, effects: {set: {field: timer}}}
  - id: plus
    name: + button
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {field: timer}, effects: {inc: timer}}
        # continuous mode ignores the target humidity
        - {action: press, requires: {status: running, mode: [auto, dry]}, message: humidity is set in Auto or Dry, effects: {inc: humidity}}
  - id: minus
    name: "- button"
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {field: timer}, effects: {dec: timer}}
        - {action: press, requires: {status: running, mode: [auto, dry]}, message: humidity is set in Auto or Dry, effects: {dec: humidity}}
  - id: chord_lock
    name: fan and timer together
    kind: other
    pages: [2]
    provenance: {page: 2, status: verified, by: hand}
    description: Fan and Timer held together for 3 s switch the child lock on or off (while running)
    states:
      type: momentary
      edges:
        - {action: hold, duration: 3s, when: {child_lock: "on"}, effects: {set: {child_lock: "off"}}}
        - {action: hold, duration: 3s, requires: {status: running}, message: switch the unit on first, effects: {set: {child_lock: "on"}}}
logic:
  interlocks:
    - id: child_lock_blocks_keys
      when: {child_lock: "on"}
      blocks: {all_except: [chord_lock, bucket]}
      message: the child lock is on; hold Fan and Timer for 3 seconds
