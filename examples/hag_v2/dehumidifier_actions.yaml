# A dehumidifier panel written by hand as a HAG v2 to show the v2 action constructs: a focus (the timer's
# hours and minutes edited in turn by +/-), keys whose meaning depends on the mode (`when` selectors),
# press vs hold on one key, hold-to-repeat, a two-button chord (child lock) and an exogenous event (the
# bucket fills), plus a Mode key (held 3 s: filter reminder reset) and a Fan key. Not copied from any one manual: the model and brand are made up.
schema_version: 2
id: dehumidifier_actions
category: dehumidifier
split: train
document:
  id: manual_dehumidifier_actions
  brand: Handwritten
  model: DH-20
  language: en
  source: "hand-written HAG v2 example (mage docs/hag-format.md)"
  page_count: 2
pages:
  - {number: 1, type: cover, title: Owner's manual}
  - {number: 2, type: operating_instructions, title: Control panel}
variables:
  - {id: power, name: power, type: enum, values: ["off", "on"], initial: "off"}
  - {id: child_lock, name: child lock, type: enum, values: ["off", "on"], initial: "off"}
  - {id: bucket_state, name: water level, type: enum, values: [empty, full], initial: empty}
  - {id: humidity, name: target humidity, type: number, min: 30, max: 80, step: 5, unit: "%", initial: 50}
  - {id: timer_hours, name: timer hours, type: number, min: 0, max: 24, step: 1, at_end: wrap, initial: 0}
  - {id: timer_minutes, name: timer minutes, type: number, min: 0, max: 50, step: 10, at_end: wrap, initial: 0}
  - {id: mode, name: mode, type: enum, values: [auto, continuous, dry], initial: auto}
  - {id: fan, name: fan speed, type: enum, values: [low, high], initial: low}
  - {id: filter_alert, name: filter reminder, type: enum, values: ["off", "on"], initial: "on"}
  # which timer field +/- edit now; none: +/- set the target humidity
  - {id: timer_field, name: timer field, type: focus, fields: [timer_hours, timer_minutes], initial: none}
parts:
  - id: display
    name: display
    kind: display
    provenance: {page: 2, status: verified, by: hand}
    shows: [humidity, timer_hours, timer_minutes, child_lock]
    lit: {power: "on"}
    states: {type: display}
  - id: power_key
    name: power
    kind: button
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {power: "on"}, effects: {set: {power: "off", timer_field: none}}}
        - action: press
          requires: {bucket_state: empty}
          message: empty the bucket first
          effects: {set: {power: "on"}}
  - id: timer_key
    name: timer
    kind: button
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        # press: the hours flash; press again: the minutes; again: the hours (cyclic)
        - {action: press, when: {timer_field: none}, requires: {power: "on"}, effects: {set: {timer_field: timer_hours}}}
        - {action: press, effects: {next: timer_field}}
        # hold 3 s: cancel the timer (a shorter hold is a press)
        - {action: hold, duration: 3s, effects: {set: {timer_hours: 0, timer_minutes: 0, timer_field: none}}}
  - id: plus
    name: "+"
    kind: button
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {timer_field: none}, requires: {power: "on"}, effects: {inc: humidity}}
        - {action: press, effects: {inc: "@timer_field"}}
        # held: one step at the touch, one at 1 s, then one every 0.5 s
        - {action: hold, duration: 1s, repeat: {every: 0.5s}, when: {timer_field: none}, requires: {power: "on"},
           effects: {inc: humidity}}
        - {action: hold, duration: 1s, repeat: {every: 0.5s}, effects: {inc: "@timer_field"}}
  - id: minus
    name: "-"
    kind: button
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {timer_field: none}, requires: {power: "on"}, effects: {dec: humidity}}
        - {action: press, effects: {dec: "@timer_field"}}
  - id: mode_key
    name: mode
    kind: button
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: auto}, requires: {power: "on"}, effects: {set: {mode: continuous}}}
        - {action: press, when: {mode: continuous}, requires: {power: "on"}, effects: {set: {mode: dry}}}
        - {action: press, requires: {power: "on"}, message: switch the unit on first, effects: {set: {mode: auto}}}
        # held 3 s, after cleaning the filter: the reminder goes out
        - {action: hold, duration: 3s, effects: {set: {filter_alert: "off"}}}
  - id: fan_button
    name: fan
    kind: button
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {fan: low}, requires: {power: "on"}, effects: {set: {fan: high}}}
        - {action: press, requires: {power: "on"}, effects: {set: {fan: low}}}
  - id: bucket
    name: bucket
    kind: drawer
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: binary
      initial: in
      nodes: [{id: in, label: in}, {id: out, label: out}]
      edges:
        - {from: in, to: out, action: pull, effects: {set: {bucket_state: empty}}}
        - {from: out, to: in, action: push}
logic:
  interlocks:
    - id: child_lock_blocks_keys
      when: {child_lock: "on"}
      blocks: {parts: [power_key, timer_key, plus, minus, mode_key, fan_button]}
      message: the child lock is on; hold Timer and Power together for 3 seconds
  chords:
    - id: lock_chord
      name: timer + power
      keys: [timer_key, power_key]
      edges:
        - {action: hold, duration: 3s, when: {child_lock: "off"}, effects: {set: {child_lock: "on"}}}
        - {action: hold, duration: 3s, when: {child_lock: "on"}, effects: {set: {child_lock: "off"}}}
  events:
    - id: bucket_full
      name: bucket fills
      when: {power: "on", bucket_state: empty, bucket: in}
      effects: {set: {bucket_state: full, power: "off", timer_field: none}}
