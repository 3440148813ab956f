# DW 395 HCG microwave oven with grill, written by hand as a HAG v2 from a reading of its user manual
# (text edition; dev set of issue #12). Facts only (keys, power steps, 95 min limit, grill and
# combination modes, disinfect/deodorize/ECO, clock, child lock), in our own words. The MENU/TIME dial
# is an endless dial; it is modelled as two momentary parts, one click clockwise and one click
# anticlockwise (see examples/hag_v2/README.md). A setting left 30 s without a key goes back to standby.
schema_version: 2
id: microwave_dw395hcg
category: microwave
split: bench
document:
  id: manual_microwave_dw395hcg
  brand: unbranded
  model: DW 395 HCG
  language: en
  source: "DW 395 HCG microwave oven user manual (plain-text edition), read for the mage dev set"
  page_count: 1
pages:
  - {number: 1, type: operating_instructions, title: Control panel and operation}
variables:
  - {id: status, name: status, type: enum, values: [idle, running, paused, finished], initial: idle}
  - id: mode
    name: mode
    type: enum
    values: [none, microwave, grill, combi1, combi2, dis1, dis2, deodorize, eco, auto_cook, clock]
    display: {combi1: Co-1, combi2: Co-2, dis1: dIS1, dis2: dIS2, deodorize: dEo, eco: ECO, auto_cook: AUTO}
    initial: none
  # what the dial and the confirm keys edit now
  - {id: field, name: field, type: enum, values: [none, power, time, menu, weight, clock_format, clock_hour, clock_minute], initial: none}
  # Power/Clock steps 100, 90, ... 10, 0 % (eleven presses, then round again)
  - {id: power, name: power, type: number, min: 0, max: 100, step: 10, at_end: wrap, initial: 100, unit: "%"}
  # one dial click is taken as 30 s (the manual gives only the 95 min limit; see README.md)
  - {id: cook_time, name: cook time, type: duration, min: 0s, max: 95min, step: 30s, initial: 0s, format: mmss}
  # auto menus 1-9; code 10 is auto defrost (one click anticlockwise from standby shows 1, two show 10)
  - {id: menu_code, name: menu code, type: number, min: 1, max: 10, at_end: wrap, initial: 1}
  - {id: weight, name: defrost weight, type: number, min: 100, max: 1800, step: 100, initial: 100, unit: g}
  - {id: clock_format, name: clock format, type: enum, values: [h12, h24], initial: h12}
  # the clock is set hour digits first, then minute digits, each with the dial (no carry between them)
  - {id: clock_h, name: clock hours, type: number, min: 0, max: 23, at_end: wrap, initial: 1, unit: h}
  - {id: clock_min, name: clock minutes, type: number, min: 0, max: 59, at_end: wrap, initial: 0, unit: min}
  - {id: child_lock, name: child lock, type: enum, values: ["off", "on"], initial: "off"}
parts:
  - id: door
    name: door
    kind: door
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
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
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    shows: [cook_time, power, mode, clock_h, clock_min, child_lock]
    states: {type: display}
  - id: power_clock
    name: power/clock button
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {field: clock_format, clock_format: h12}, effects: {set: {clock_format: h24}}}
        - {action: press, when: {field: clock_format}, effects: {set: {clock_format: h12}}}
        - {action: press, when: {field: clock_hour}, effects: {set: {field: clock_minute}}}
        - {action: press, when: {field: clock_minute}, effects: {set: {field: none, mode: none}}}
        - {action: press, when: {field: power}, effects: {dec: power}}
        - {action: press, requires: {status: [idle, finished], mode: [none, microwave]}, message: cancel the current setting first, effects: {set: {mode: microwave, field: power, power: 100, status: idle}}}
        # held 3 s in standby: clock setting, 12 h first
        - {action: hold, duration: 3s, requires: {status: [idle, finished], mode: none}, effects: {set: {mode: clock, field: clock_format, clock_format: h12}}}
  - id: grill_combi
    name: grill/combi. button
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: grill}, effects: {set: {mode: combi1}}}
        - {action: press, when: {mode: combi1}, effects: {set: {mode: combi2}}}
        - {action: press, when: {mode: combi2}, effects: {set: {mode: grill}}}
        - {action: press, requires: {status: [idle, finished], mode: none}, message: cancel the current setting first, effects: {set: {mode: grill, field: time, status: idle}}}
  - id: disinfect
    name: disinfect/deodorize/eco button
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: eco}, effects: {set: {mode: none, field: none}}}   # any key leaves ECO
        - {action: press, requires: {status: [idle, finished], mode: none}, message: cancel the current setting first, effects: {set: {mode: dis1, field: menu, status: idle}}}
  - id: dial_cw
    name: menu/time dial clockwise
    kind: dial
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: one click of the MENU/TIME dial clockwise
    states:
      type: momentary
      edges:
        - {action: press, when: {field: power}, effects: {set: {field: time}, inc: cook_time}}
        - {action: press, when: {field: time}, effects: {inc: cook_time}}
        - {action: press, when: {field: [clock_format, clock_hour]}, effects: {set: {field: clock_hour}, inc: clock_h}}
        - {action: press, when: {field: clock_minute}, effects: {inc: clock_min}}
        - {action: press, when: {mode: dis1}, effects: {set: {mode: dis2}}}
        - {action: press, when: {mode: dis2}, effects: {set: {mode: deodorize}}}
        - {action: press, when: {mode: deodorize}, effects: {set: {mode: eco}}}
        - {action: press, when: {mode: eco}, effects: {set: {mode: none, field: none}}}
        - {action: press, when: {field: menu}, effects: {inc: menu_code}}
        - {action: press, when: {field: weight}, effects: {inc: weight}}
        # in standby a clockwise turn sets a microwave time at the current power
        - {action: press, requires: {status: [idle, finished], mode: none}, effects: {set: {mode: microwave, field: time, status: idle}, inc: cook_time}}
  - id: dial_ccw
    name: menu/time dial anticlockwise
    kind: dial
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: one click of the MENU/TIME dial anticlockwise
    states:
      type: momentary
      edges:
        - {action: press, when: {field: [power, time]}, effects: {set: {field: time}, dec: cook_time}}
        - {action: press, when: {field: [clock_format, clock_hour]}, effects: {set: {field: clock_hour}, dec: clock_h}}
        - {action: press, when: {field: clock_minute}, effects: {dec: clock_min}}
        - {action: press, when: {mode: dis2}, effects: {set: {mode: dis1}}}
        - {action: press, when: {mode: deodorize}, effects: {set: {mode: dis2}}}
        - {action: press, when: {mode: eco}, effects: {set: {mode: deodorize}}}
        - {action: press, when: {field: menu}, effects: {dec: menu_code}}
        - {action: press, when: {field: weight}, effects: {dec: weight}}
        # in standby an anticlockwise turn opens the auto menus at code 1
        - {action: press, requires: {status: [idle, finished], mode: none}, effects: {set: {mode: auto_cook, field: menu, menu_code: 1, status: idle}}}
  - id: start
    name: start/quick start
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: pressing the MENU/TIME dial
    states:
      type: momentary
      edges:
        - {action: press, when: {status: paused}, requires: {door: closed}, message: close the door first, effects: {set: {status: running}}}
        - {action: press, when: {field: clock_hour}, effects: {set: {field: clock_minute}}}
        - {action: press, when: {field: clock_minute}, effects: {set: {field: none, mode: none}}}
        - {action: press, when: {mode: dis1}, effects: {set: {status: running, cook_time: 1min, field: none}}}
        - {action: press, when: {mode: dis2}, effects: {set: {status: running, cook_time: 3min, field: none}}}
        - {action: press, when: {mode: deodorize}, effects: {set: {status: running, cook_time: 5min, field: none}}}
        - {action: press, when: {mode: auto_cook, field: menu, menu_code: 10}, effects: {set: {field: weight}}}
        - {action: press, when: {mode: auto_cook}, effects: {set: {status: running, field: none}}}
        - {action: press, when: {mode: [microwave, grill, combi1, combi2], status: [idle, finished]}, requires: {cook_time: {ge: 30s}}, message: turn the dial to set a time first, effects: {set: {status: running, field: none}}}
        # express cooking: in standby each press adds 30 s at full power and starts at once, up to 10 min
        - {action: press, when: {mode: [none, microwave], status: running}, requires: {cook_time: {le: 9min30s}}, message: quick start goes up to 10 minutes, effects: {add: {cook_time: 30s}}}
        - {action: press, requires: {mode: none, status: [idle, finished]}, effects: {set: {mode: microwave, power: 100, cook_time: 30s, status: running}}}
  - id: stop_cancel
    name: stop/cancel button
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: running}, requires: {child_lock: "off"}, effects: {set: {status: paused}}}
        - {action: press, requires: {child_lock: "off"}, message: the child lock is on, effects: {set: {status: idle, mode: none, field: none, cook_time: 0s}}}
        # held 3 s in standby: child lock on, held again: off
        - {action: hold, duration: 3s, when: {child_lock: "on"}, effects: {set: {child_lock: "off"}}}
        - {action: hold, duration: 3s, requires: {status: [idle, finished], mode: none}, message: the child lock is set in standby, effects: {set: {child_lock: "on"}}}
logic:
  interlocks:
    - id: child_lock_blocks_keys
      when: {child_lock: "on"}
      blocks: {all_except: [stop_cancel, door]}
      message: the child lock disables every key; hold Stop/Cancel for 3 seconds to release it
    - id: door_open_no_start
      when: {door: open}
      blocks: {parts: [start]}
      message: close the door first
  rules:
    - {id: door_pauses, when: {door: open, status: running}, set: {status: paused}}
  program:
    status: status
    # auto menus time themselves by the weight (2 min per 100 g assumed); the rest run the set time
    duration:
      table:
        by: mode
        values: {auto_cook: {per: {variable: weight, each: 100 g, takes: 2min}}}
        default: {variable: cook_time}
    on_finish: {set: {status: finished, mode: none, field: none}, clear: [cook_time]}
  timers:
    # a setting left about 30 s without a key is dropped: back to standby (ECO is a standby mode)
    - id: setting_times_out
      when: {status: [idle, finished], mode: {not: [none, eco]}}
      after: 30s
      effects: {set: {mode: none, field: none, cook_time: 0s}}
