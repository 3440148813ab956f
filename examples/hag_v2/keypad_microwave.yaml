# A countertop microwave with a number pad, written by hand as a HAG v2 (schema_version 2) from a
# reading of how such panels generally work (Time Cook, Power Level, Clock, Start/+30 Sec, Stop/Clear,
# a child lock held on Stop/Clear). Not copied from any one manual: the model and brand are made up.
schema_version: 2
id: keypad_microwave
category: microwave
split: train
document:
  id: manual_keypad_microwave
  brand: Handwritten
  model: KP-900
  language: en
  source: "hand-written HAG v2 example (mage docs/hag-format.md)"
  page_count: 4
pages:
  - {number: 1, type: cover, title: Owner's manual}
  - {number: 2, type: product_overview, title: Control panel}
  - {number: 3, type: operating_instructions, title: Cooking by time}
  - {number: 4, type: operating_instructions, title: Clock and child lock}
variables:
  - {id: status, name: status, type: enum, values: [idle, running, paused, finished], initial: idle}
  # which field the number pad types into (set by Time Cook and Clock)
  - {id: entry_field, name: entry field, type: enum, values: [none, cook_time, clock], initial: none}
  - {id: child_lock, name: child lock, type: enum, values: ["off", "on"], initial: "off"}
  - id: cook_time
    name: cook time
    type: duration
    min: 0s
    max: 99min59s
    step: 1s
    initial: 0s
    entry: mmss                # 1 3 0 is 1:30
    format: mmss
  - id: power
    name: power
    type: number
    min: 1
    max: 10
    step: 1
    at_end: wrap               # each press of Power Level steps down; below 1 it starts again at 10
    initial: 10
    unit: level
  - id: clock
    name: clock
    type: time
    min: "1:00"
    max: "12:59"
    step: 1min
    at_end: wrap
    initial: "12:00"
    entry: hhmm                # 8 0 0 and 0 8 0 0 both set 8:00
    format: clock
parts:
  - id: door
    name: door
    kind: door
    pages: [2]
    provenance: {page: 2, status: verified, by: hand}
    layout: {face: front, x: 0.04, y: 0.08, w: 0.64, h: 0.84}
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open}
        - {from: open, to: closed, action: close}
  - id: display
    name: display
    kind: display
    pages: [2]
    provenance: {page: 2, status: verified, by: hand}
    layout: {face: front, x: 0.74, y: 0.08, w: 0.2, h: 0.08}
    shows: [cook_time, power, status, child_lock]
    states: {type: display}
  - id: time_cook
    name: time cook
    kind: button
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.74, y: 0.20, w: 0.09, h: 0.04}
    states:
      type: momentary
      edges:
        - action: press
          requires: {status: [idle, finished]}
          message: stop cooking before entering a new time
          effects: {set: {entry_field: cook_time, status: idle}, clear: [cook_time]}
  - id: power_level
    name: power level
    kind: button
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.85, y: 0.20, w: 0.09, h: 0.04}
    states:
      type: momentary
      edges:
        - action: press
          requires: {status: {not: running}}
          message: the power level cannot change while cooking
          effects: {dec: power}
  - id: clock_key
    name: clock
    kind: button
    pages: [4]
    provenance: {page: 4, status: verified, by: hand}
    layout: {face: front, x: 0.74, y: 0.26, w: 0.09, h: 0.04}
    states:
      type: momentary
      edges:
        - action: press            # a second press confirms the typed time
          when: {entry_field: clock}
          requires: {clock: {ge: "1:00"}}
          message: type a time from 1:00 to 12:59 first
          effects: {set: {entry_field: none}}
        - action: press
          requires: {status: [idle, finished]}
          effects: {set: {entry_field: clock, clock: "0:00"}}
  - id: start
    name: start/+30 sec
    kind: button
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.85, y: 0.82, w: 0.09, h: 0.05}
    states:
      type: momentary
      edges:
        - action: press            # while cooking, each press adds 30 seconds
          when: {status: running}
          effects: {add: {cook_time: 30s}}
        - action: press            # with no time entered, Start cooks 30 seconds at full power
          when: {cook_time: 0s, entry_field: none}
          requires: {door: closed}
          message: close the door first
          effects: {set: {cook_time: 30s, status: running}}
        - action: press
          requires: {door: closed, cook_time: {ge: 1s}, entry_field: [cook_time, none]}
          message: close the door and enter a cooking time first
          effects: {set: {status: running, entry_field: none}}
  - id: stop_clear
    name: stop/clear
    kind: button
    pages: [3, 4]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.74, y: 0.82, w: 0.09, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: running}, effects: {set: {status: paused}}}
        - {action: press, effects: {set: {status: idle, entry_field: none, power: 10}, clear: [cook_time]}}
        - {action: hold, duration: 3s, when: {child_lock: "off"}, effects: {set: {child_lock: "on"}}}
        - {action: hold, duration: 3s, when: {child_lock: "on"}, effects: {set: {child_lock: "off"}}}
  - id: key_0
    name: digit 0
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.74, y: 0.40, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "0"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "0"}}}
  - id: key_1
    name: digit 1
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.81, y: 0.40, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "1"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "1"}}}
  - id: key_2
    name: digit 2
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.88, y: 0.40, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "2"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "2"}}}
  - id: key_3
    name: digit 3
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.74, y: 0.47, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "3"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "3"}}}
  - id: key_4
    name: digit 4
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.81, y: 0.47, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "4"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "4"}}}
  - id: key_5
    name: digit 5
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.88, y: 0.47, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "5"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "5"}}}
  - id: key_6
    name: digit 6
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.74, y: 0.54, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "6"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "6"}}}
  - id: key_7
    name: digit 7
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.81, y: 0.54, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "7"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "7"}}}
  - id: key_8
    name: digit 8
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.88, y: 0.54, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "8"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "8"}}}
  - id: key_9
    name: digit 9
    kind: key
    pages: [3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: front, x: 0.74, y: 0.61, w: 0.05, h: 0.05}
    states:
      type: momentary
      edges:
        - {action: press, when: {entry_field: cook_time}, effects: {append: {cook_time: "9"}}}
        - {action: press, when: {entry_field: clock}, effects: {append: {clock: "9"}}}
logic:
  interlocks:
    - id: child_lock_blocks_keys
      when: {child_lock: "on"}
      blocks: {all_except: [stop_clear, door]}
      message: the child lock is on; hold Stop/Clear for 3 seconds to release it
  rules:
    - {id: door_pauses, when: {door: open, status: running}, set: {status: paused}}
  program:
    status: status
    duration: {variable: cook_time}
    on_finish: {set: {status: finished}, clear: [cook_time]}
  timers:
    # an entry left a minute without a key is dropped: a cook time is cleared; the clock keeps what is typed
    - {id: entry_times_out, when: {entry_field: cook_time, status: idle}, after: 1min, effects: {set: {entry_field: none}, clear: [cook_time]}}
    - {id: clock_entry_ends, when: {entry_field: clock}, after: 1min, effects: {set: {entry_field: none}}}
objects:
  - {id: soup, name: bowl of soup, initial: counter, locations: [counter, turntable]}
locations:
  - {id: counter, name: counter}
  - {id: turntable, name: turntable, access: {door: open}, inside: true}
