# Reference HAG: DW 395 HCG microwave oven with grill, written by hand from its user manual
# (/work/shared/manuals/microwave_dw395hcg_manual_en.txt: a plain-text edition, one page, English).
# Read in full. Every part of the product diagram (1-9) and of the control panel list (seven entries,
# with the names as printed), plus the door; facts only, in our own words. Grown from
# examples/hag_v2/microwave_dw395hcg.yaml, whose planning model is kept.
# Approximated (see examples/reference/README.md): the endless MENU/TIME dial is two momentary parts,
# one click clockwise (MENU/TIME) and one anticlockwise, 30 s of cooking time a click; auto menus time
# themselves by weight (2 min per 100 g) with one weight range for all; clock hours 0-23 in both formats;
# the End beeps, multi-stage cooking, combination cycles and the turn-food-over pauses are not modelled.
schema_version: 2
id: microwave_dw395hcg
category: microwave
split: bench
document:
  id: manual_microwave_dw395hcg
  brand: unbranded
  model: DW 395 HCG
  language: en
  source: "DW 395 HCG microwave oven user manual (plain-text edition), reference HAG written by hand"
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
  # POWER/CLOCK steps 100, 90, ... 10, 0 % (eleven presses, then round again)
  - {id: power, name: power, type: number, min: 0, max: 100, step: 10, at_end: wrap, initial: 100, unit: "%"}
  # one dial click is taken as 30 s (the manual gives only the 95 min limit)
  - {id: cook_time, name: cook time, type: duration, min: 0s, max: 95min, step: 30s, initial: 0s, format: mmss}
  # auto menus 1-9; code 10 is auto defrost (one click anticlockwise from standby shows 1, two show 10)
  - {id: menu_code, name: menu code, type: number, min: 1, max: 10, at_end: wrap, initial: 1}
  - {id: weight, name: defrost weight, type: number, min: 100, max: 1800, step: 100, initial: 100, unit: g}
  - {id: clock_format, name: clock format, type: enum, values: [h12, h24], initial: h12}
  # the clock is set hour digits first, then minute digits, each with the dial (no carry between them);
  # plugged in, the display shows 1:00
  - {id: clock_h, name: clock hours, type: number, min: 0, max: 23, at_end: wrap, initial: 1, unit: h}
  - {id: clock_min, name: clock minutes, type: number, min: 0, max: 59, at_end: wrap, initial: 0, unit: min}
  - {id: child_lock, name: child lock, type: enum, values: ["off", "on"], initial: "off"}
parts:
  # ----- product diagram (1-9)
  - id: door_lock
    name: Door Safety Lock System
    aliases: [door lock system]
    kind: other
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: "1; engages as the door shuts; the oven heats only with the door closed (the interlock below; no state of its own)"
    states: {type: momentary, edges: [{action: push}]}
  - id: oven_window
    name: Oven Window
    kind: other
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: 2; in the door (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: shaft
    name: Shaft
    kind: other
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: 3; turns the glass tray; taken out only with the tray off
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {door: open, glass_tray: removed}, message: open the door and take the glass tray out first}
        - {from: removed, to: in_place, action: push, requires: {door: open, glass_tray: removed}, message: open the door and take the glass tray out first}
  - id: roller_ring
    name: Roller Ring
    aliases: [roller support]
    kind: other
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: 4; carries the glass tray; washable, and must go back in its place
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {door: open, glass_tray: removed}, message: open the door and take the glass tray out first}
        - {from: removed, to: in_place, action: push, requires: {door: open, glass_tray: removed}, message: open the door and take the glass tray out first}
  - id: control_panel
    name: Control Panel
    kind: other
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: 5; the panel holding the display, the keys and the dial (no state of its own)
    states: {type: momentary, edges: [{action: press}]}
  - id: wave_guide
    name: Wave Guide
    kind: other
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: 6; covered by a mica plate that stays in place (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: glass_tray
    name: Glass Tray
    kind: tray
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: 7; the turntable; lifted out for washing, put back on the roller ring and the shaft
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {door: open}, message: open the door first}
        - {from: removed, to: in_place, action: push, requires: {door: open, roller_ring: in_place, shaft: in_place}, message: open the door and put the roller ring and the shaft back first}
  - id: grill_heater
    name: Grill Heater
    kind: other
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: 8; the element at the top of the cavity, hot in grill and combination modes (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: metal_rack
    name: Metal Rack
    kind: tray
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: 9; for grilling (no metal in microwave mode)
    states:
      type: binary
      initial: out
      nodes: [{id: out, label: out of the oven}, {id: inside, label: in the oven}]
      edges:
        - {from: out, to: inside, action: push, requires: {door: open}, message: open the door first}
        - {from: inside, to: out, action: pull, requires: {door: open}, message: open the door first}
  # ----- the door (named in the precautions and the operation text)
  - id: door
    name: Door
    aliases: [oven door]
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
  # ----- control panel (seven entries, names as printed)
  - id: display
    name: Display
    kind: display
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: cooking time, power, the mode codes, the indicators (child lock) and the clock; End when a program has finished
    shows: [cook_time, power, mode, status, clock_h, clock_min, child_lock]
    states: {type: display}
  - id: power_clock
    name: POWER/CLOCK
    aliases: [POWER/CLOCK button]
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: "the microwave power (100 % down to 0 % in 10 % steps, then round again); held 3 s in standby it sets the clock (12 h, pressed again 24 h); confirms the hours and the minutes"
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: eco}, effects: {set: {mode: none, field: none}}}   # any key leaves ECO
        - {action: press, when: {field: clock_format, clock_format: h12}, effects: {set: {clock_format: h24}}}
        - {action: press, when: {field: clock_format}, effects: {set: {clock_format: h12}}}
        - {action: press, when: {field: clock_hour}, effects: {set: {field: clock_minute}}}
        - {action: press, when: {field: clock_minute}, effects: {set: {field: none, mode: none}}}
        - {action: press, when: {field: power}, effects: {dec: power}}
        - {action: press, requires: {status: [idle, finished], mode: [none, microwave]}, message: cancel the current setting first, effects: {set: {mode: microwave, field: power, power: 100, status: idle}}}
        # held 3 s in standby: clock setting, 12 h first
        - {action: hold, duration: 3s, requires: {status: [idle, finished], mode: none}, effects: {set: {mode: clock, field: clock_format, clock_format: h12}}}
  - id: grill_combi
    name: GRILL/COMBI.
    aliases: [GRILL/COMBI. button]
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: once grill, twice Co-1, three times Co-2 (then round again)
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: eco}, effects: {set: {mode: none, field: none}}}   # any key leaves ECO
        - {action: press, when: {mode: grill}, effects: {set: {mode: combi1}}}
        - {action: press, when: {mode: combi1}, effects: {set: {mode: combi2}}}
        - {action: press, when: {mode: combi2}, effects: {set: {mode: grill}}}
        - {action: press, requires: {status: [idle, finished], mode: none}, message: cancel the current setting first, effects: {set: {mode: grill, field: time, status: idle}}}
  - id: dial_cw
    name: MENU/TIME
    aliases: [MENU/TIME dial, menu/time dial clockwise]
    kind: dial
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: one click of the endless MENU/TIME dial clockwise (press N = N clicks); the time, the menu code, the weight, the clock digits, the dIS1 / dIS2 / dEo / ECO codes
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
    name: MENU/TIME dial anti-clockwise
    aliases: [menu/time dial anticlockwise]
    kind: dial
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: one click of the MENU/TIME dial anticlockwise (the same dial as MENU/TIME; the format has no dial bound to a number)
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
    name: START/QUICK START
    aliases: [START/QUICK START button]
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: pressing the MENU/TIME dial; starts, resumes, confirms; in standby each press adds 30 s at full power and starts at once (up to 10 min)
    states:
      type: momentary
      edges:
        - {action: press, when: {status: paused}, requires: {door: closed}, message: close the door first, effects: {set: {status: running}}}
        - {action: press, when: {field: clock_hour}, effects: {set: {field: clock_minute}}}
        - {action: press, when: {field: clock_minute}, effects: {set: {field: none, mode: none}}}
        - {action: press, when: {mode: dis1}, effects: {set: {status: running, cook_time: 1min, field: none}}}
        - {action: press, when: {mode: dis2}, effects: {set: {status: running, cook_time: 3min, field: none}}}
        - {action: press, when: {mode: deodorize}, effects: {set: {status: running, cook_time: 5min, field: none}}}
        # ECO confirmed: the oven stays in power saving; a further key leaves it
        - {action: press, when: {mode: eco, field: menu}, effects: {set: {field: none}}}
        - {action: press, when: {mode: eco}, effects: {set: {mode: none}}}
        - {action: press, when: {mode: auto_cook, field: menu, menu_code: 10}, effects: {set: {field: weight}}}
        - {action: press, when: {mode: auto_cook}, effects: {set: {status: running, field: none}}}
        - {action: press, when: {mode: [microwave, grill, combi1, combi2], status: [idle, finished]}, requires: {cook_time: {ge: 30s}}, message: turn the dial to set a time first, effects: {set: {status: running, field: none}}}
        # express cooking: in standby each press adds 30 s at full power and starts at once, up to 10 min
        - {action: press, when: {mode: [none, microwave], status: running}, requires: {cook_time: {le: 9min30s}}, message: quick start goes up to 10 minutes, effects: {add: {cook_time: 30s}}}
        - {action: press, requires: {mode: none, status: [idle, finished]}, effects: {set: {mode: microwave, power: 100, cook_time: 30s, status: running}}}
  - id: disinfect
    name: DISINFECT/DEODORIZE/ECO
    aliases: [disinfect/deodorize/eco button]
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: dIS1 (1 min), then with the dial dIS2 (3 min), dEo (5 min) and ECO (power saving)
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: eco}, effects: {set: {mode: none, field: none}}}   # any key leaves ECO
        - {action: press, requires: {status: [idle, finished], mode: none}, message: cancel the current setting first, effects: {set: {mode: dis1, field: menu, status: idle}}}
  - id: stop_cancel
    name: STOP/CANCEL
    aliases: [STOP/CANCEL button]
    kind: button
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    description: once pauses, twice cancels; held 3 s in standby the child lock, held again it is released
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: eco}, requires: {child_lock: "off"}, effects: {set: {mode: none, field: none}}}   # any key leaves ECO
        - {action: press, when: {status: running}, requires: {child_lock: "off"}, effects: {set: {status: paused}}}
        - {action: press, requires: {child_lock: "off"}, message: the child lock is on, effects: {set: {status: idle, mode: none, field: none, cook_time: 0s}}}
        # held 3 s in standby: child lock on, held again: off
        - {action: hold, duration: 3s, when: {child_lock: "on"}, effects: {set: {child_lock: "off"}}}
        - {action: hold, duration: 3s, requires: {status: [idle, finished], mode: none}, message: the child lock is set in standby, effects: {set: {child_lock: "on"}}}
logic:
  interlocks:
    - id: child_lock_blocks_keys
      when: {child_lock: "on"}
      blocks: {parts: [power_clock, grill_combi, dial_cw, dial_ccw, start, disinfect]}
      message: the child lock disables every key; hold STOP/CANCEL for 3 seconds to release it
    # the door safety lock system: no start with the door open
    - id: door_open_no_start
      when: {door: open}
      blocks: {parts: [start]}
      message: close the door first
  rules:
    - {id: door_pauses, when: {door: open, status: running}, set: {status: paused}}
    # opening the door also leaves ECO
    - {id: door_leaves_eco, when: {door: open, mode: eco}, set: {mode: none, field: none}}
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
