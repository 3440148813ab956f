# Reference HAG: Zanussi ZDLN5521 built-in dishwasher, written by hand from its user manual
# (/work/shared/manuals/dishwasher_zanussi_zdln5521_en_de.pdf, 48 pages: English 1-22, German 23-48).
# English pages read: 1-22. Every part of the product description (1-11, page 5), of the control panel
# legend (1-6, page 6), the three programme buttons (A-C, page 6; Previous / OK / Next in setting mode,
# page 11), the four indicators (page 6), the lettered parts of the rinse aid and detergent figures
# (page 12) and of the filter figure (page 16), plus the door; facts only, in our own words. Grown from
# examples/hag_v2/zanussi_zdln5521.yaml, whose planning model is kept.
# Approximated (see examples/reference/README.md): AUTO lasts the midpoint of 2 h-2 h 50 min, Extra Power
# adds no time, On/Off is held 1 s to switch on; the dispenser lids are the dispensers' open/closed
# states, and closing a dispenser or the salt cap stands for filling it; the rinse aid selector has the
# four positions of the figure (initial 3 assumed); AirDry, the drying-phase door rule, the lights over
# the programme buttons and the alarm codes are not modelled.
schema_version: 2
id: zanussi_zdln5521
category: dishwasher
split: bench
document:
  id: manual_zanussi_zdln5521
  brand: Zanussi
  model: ZDLN5521
  language: en
  source: "Zanussi ZDLN5521 user manual (EN pages 1-22, DE after), reference HAG written by hand"
  page_count: 48
  languages: {en: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22],
              de: [23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48]}
# pages: 5 product description, 6 control panel, indicators and programmes, 7-8 programmes and basic
# settings, 9-11 water softener, setting mode, salt, 12 rinse aid and detergent, 13 start, delay,
# cancel, door, Auto Off, 15 loading and Machine Care, 16-17 filters and lower spray arm, 17-21
# troubleshooting; the German half (23-48) repeats the English one
pages: [
  {number: 1, type: cover}, {number: 2, type: safety}, {number: 3, type: safety}, {number: 4, type: safety},
  {number: 5, type: product_overview}, {number: 6, type: product_overview},
  {number: 7, type: programs_settings}, {number: 8, type: programs_settings},
  {number: 9, type: programs_settings}, {number: 10, type: programs_settings},
  {number: 11, type: programs_settings}, {number: 12, type: operating_instructions},
  {number: 13, type: operating_instructions}, {number: 14, type: operating_instructions},
  {number: 15, type: cleaning_maintenance}, {number: 16, type: cleaning_maintenance},
  {number: 17, type: troubleshooting}, {number: 18, type: troubleshooting},
  {number: 19, type: troubleshooting}, {number: 20, type: troubleshooting},
  {number: 21, type: troubleshooting}, {number: 22, type: specifications}, {number: 23, type: cover},
  {number: 24, type: safety}, {number: 25, type: safety}, {number: 26, type: safety},
  {number: 27, type: product_overview}, {number: 28, type: product_overview},
  {number: 29, type: programs_settings}, {number: 30, type: programs_settings},
  {number: 31, type: programs_settings}, {number: 32, type: programs_settings},
  {number: 33, type: programs_settings}, {number: 34, type: operating_instructions},
  {number: 35, type: operating_instructions}, {number: 36, type: operating_instructions},
  {number: 37, type: cleaning_maintenance}, {number: 38, type: cleaning_maintenance},
  {number: 39, type: troubleshooting}, {number: 40, type: troubleshooting},
  {number: 41, type: troubleshooting}, {number: 42, type: troubleshooting},
  {number: 43, type: troubleshooting}, {number: 44, type: specifications}, {number: 45, type: specifications},
  {number: 46, type: specifications}, {number: 47, type: specifications}, {number: 48, type: specifications}]
variables:
  # delayed: the 3 h countdown runs, then the programme starts by itself; paused: door opened mid-run
  - {id: status, name: status, type: enum, values: ["off", idle, delayed, running, paused, finished], initial: "off"}
  - id: programme
    name: programme
    type: enum
    values: [none, min30, pre_rinse, min90, eco, auto, machine_care]
    display: {min30: 30 min, pre_rinse: Pre-rinse, min90: 90 min, eco: ECO, auto: AUTO, machine_care: Machine Care}
    initial: none
  - {id: extra_power, name: extra power, type: enum, values: ["off", "on"], initial: "off"}
  # the delay is fixed: 0 or 3 h; the Delay start button toggles it
  - {id: delay, name: delay, type: duration, min: 0s, max: 3h, step: 3h, at_end: wrap, initial: 0s, format: hmm}
  # setting mode: choosing a setting (Previous/Next), then editing its value (after OK)
  - {id: mode, name: mode, type: enum, values: [programmes, settings, editing], initial: programmes}
  - {id: setting_no, name: setting number, type: number, min: 1, max: 5, at_end: wrap, initial: 1}
  # the five basic settings (page 8), with their defaults
  - {id: water_hardness, name: water hardness, type: number, min: 1, max: 10, initial: 5, unit: level}
  - {id: rinse_aid_notice, name: rinse aid notification, type: enum, values: ["off", "on"], initial: "on"}
  - {id: end_sound, name: end sound, type: enum, values: ["off", "on"], initial: "off"}
  - {id: air_dry, name: auto door open, type: enum, values: ["off", "on"], initial: "on"}
  - {id: key_tones, name: key tones, type: enum, values: ["off", "on"], initial: "on"}
  # what the indicators read: rinse aid and salt levels, and the appliance asking for Machine Care
  - {id: rinse_aid, name: rinse aid level, type: enum, values: [full, empty], initial: full}
  - {id: salt, name: salt level, type: enum, values: [full, empty], initial: full}
  - {id: care_due, name: machine care due, type: enum, values: ["off", "on"], initial: "off"}
parts:
  # ----- product description, page 5 (1-11)
  - id: upper_spray_arm
    name: Upper spray arm
    kind: other
    pages: [5]
    provenance: {page: 5, status: verified, by: hand}
    description: 1; turns freely under the upper basket (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: lower_spray_arm
    name: Lower spray arm
    kind: other
    pages: [5, 17]
    provenance: {page: 5, status: verified, by: hand}
    description: 2; pulled upwards to take it out for cleaning, pressed down to put it back
    states:
      type: binary
      initial: fitted
      nodes: [{id: fitted, label: fitted}, {id: removed, label: removed}]
      edges:
        - {from: fitted, to: removed, action: pull, requires: {door: open}, message: open the door first}
        - {from: removed, to: fitted, action: push, requires: {door: open}, message: open the door first}
  - id: filters
    name: Filters
    aliases: [filter (B), filter system]
    kind: other
    pages: [4, 5, 14, 15, 16, 18, 19]
    provenance: {page: 5, status: verified, by: hand}
    description: "3; the three-part filter system, held by filter (B): turned counterclockwise and lifted out, put back on the flat filter and turned clockwise until it locks"
    states:
      type: binary
      initial: installed
      nodes: [{id: installed, label: installed}, {id: removed, label: removed}]
      edges:
        - {from: installed, to: removed, action: pull, requires: {door: open}, message: open the door first}
        - {from: removed, to: installed, action: push, requires: {door: open, flat_filter: in_place, filter_c: in_place}, message: put the flat filter (A) in place and filter (C) back into filter (B) first}
  - id: rating_plate
    name: Rating plate
    kind: other
    pages: [3, 5, 8, 22]
    provenance: {page: 5, status: verified, by: hand}
    description: 4; the label with the electrical ratings and the product number (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: salt_container
    name: Salt container
    kind: other
    pages: [5, 6, 11, 12, 14, 21]
    provenance: {page: 5, status: verified, by: hand}
    description: 5; its cap turns counterclockwise to open and clockwise to close; closing it stands for filling it (1 kg of salt)
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open, requires: {door: open}, message: open the door first}
        - {from: open, to: closed, action: close, effects: {set: {salt: full}}}
  - id: air_vent
    name: Air vent
    kind: other
    pages: [5]
    provenance: {page: 5, status: verified, by: hand}
    description: 6; no state of its own
    states: {type: momentary, edges: [{action: push}]}
  - id: rinse_aid_dispenser
    name: Rinse aid dispenser
    aliases: [rinse aid chamber, dispenser (A)]
    kind: other
    pages: [5, 6, 10, 11, 12, 20]
    provenance: {page: 5, status: verified, by: hand}
    description: 7; in the inner door; its lid (C) opens with the release button (D) and is pressed shut; closing it stands for filling it up to max
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open, requires: {door: open}, message: open the door first}
        - {from: open, to: closed, action: close, effects: {set: {rinse_aid: full}}}
  - id: detergent_dispenser
    name: Detergent dispenser
    aliases: [compartment (A)]
    kind: other
    pages: [5, 12, 13, 21]
    provenance: {page: 5, status: verified, by: hand}
    description: 8; in the inner door; its lid (C) opens with the release button (B); powder or a tablet goes in compartment (A)
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open, requires: {door: open}, message: open the door first}
        - {from: open, to: closed, action: close}
  - id: cutlery_basket
    name: Cutlery basket
    kind: tray
    pages: [3, 5, 15]
    provenance: {page: 5, status: verified, by: hand}
    description: 9; stands in the lower basket and lifts out
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: lift, requires: {door: open}, message: open the door first}
        - {from: removed, to: in_place, action: lower, requires: {door: open}, message: open the door first}
  - id: lower_basket
    name: Lower basket
    kind: drawer
    pages: [5, 15]
    provenance: {page: 5, status: verified, by: hand}
    description: 10; rolls out on the open door for loading
    states:
      type: binary
      initial: pushed_in
      nodes: [{id: pushed_in, label: pushed in}, {id: pulled_out, label: pulled out}]
      edges:
        - {from: pushed_in, to: pulled_out, action: pull, requires: {door: open}, message: open the door first}
        - {from: pulled_out, to: pushed_in, action: push}
  - id: upper_basket
    name: Upper basket
    kind: drawer
    pages: [5, 15, 21]
    provenance: {page: 5, status: verified, by: hand}
    description: 11; rolls out for loading light items
    states:
      type: binary
      initial: pushed_in
      nodes: [{id: pushed_in, label: pushed in}, {id: pulled_out, label: pulled out}]
      edges:
        - {from: pushed_in, to: pulled_out, action: pull, requires: {door: open}, message: open the door first}
        - {from: pulled_out, to: pushed_in, action: push}
  # ----- the door (no callout; closing it starts the selected programme, page 13)
  - id: door
    name: Door
    aliases: [appliance door]
    kind: door
    pages: [2, 3, 4, 8, 10, 13, 15, 18, 19, 20, 21]
    provenance: {page: 13, status: verified, by: hand}
    states:
      type: binary
      initial: open
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open}
        # closing the door starts the selected programme, or its 3 h countdown, or resumes it; it shuts
        # only with both baskets pushed in (our reading of the figures)
        - {from: open, to: closed, action: close, when: {status: idle, mode: programmes, programme: {not: none}}, requires: {upper_basket: pushed_in, lower_basket: pushed_in}, message: push the baskets in first, effects: {set: {status: running}}}
        - {from: open, to: closed, action: close, when: {status: paused}, requires: {upper_basket: pushed_in, lower_basket: pushed_in}, message: push the baskets in first, effects: {set: {status: running}}}
        - {from: open, to: closed, action: close, requires: {upper_basket: pushed_in, lower_basket: pushed_in}, message: push the baskets in first}
  # ----- control panel, page 6 (1-6)
  - id: on_off
    name: On/Off button/Reset button
    aliases: [On/Off button, Reset button]
    kind: button
    pages: [6, 14]
    provenance: {page: 6, status: verified, by: hand}
    description: "1; held until the panel lights to switch on; held about 3 s to cancel a programme or the countdown (Reset 3 sec)"
    states:
      type: momentary
      edges:
        # held until the panel lights up (about 1 s assumed) to switch on
        - {action: hold, duration: 1s, when: {status: "off"}, effects: {set: {status: idle}}}
        # held about 3 s: cancels a running programme or the countdown, back to programme selection
        - {action: hold, duration: 3s, when: {status: [delayed, running, paused]}, effects: {set: {status: idle, programme: none, extra_power: "off", delay: 0s}}}
        - {action: press, requires: {status: [idle, finished], mode: programmes}, message: leave setting mode first, effects: {set: {status: "off", programme: none, extra_power: "off", delay: 0s}}}
  - id: delay_key
    name: Delay start button
    kind: button
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: 2; a fixed 3 h delay for the chosen programme (pressed again it is taken off)
    states:
      type: momentary
      edges:
        - {action: press, requires: {status: idle, mode: programmes, programme: {not: none}}, message: select a programme first, effects: {inc: delay}}
  - id: indicators
    name: Indicators
    kind: display
    pages: [6, 9, 11, 15]
    provenance: {page: 6, status: verified, by: hand}
    description: 3; the group of the four indicators below (in setting mode they stand for the five settings)
    shows: [rinse_aid, salt, care_due, programme]
    lit: {status: {not: "off"}}
    states: {type: display}
  - id: programme_buttons
    name: Programme buttons
    kind: button
    pages: [6, 11, 17, 18, 19]
    provenance: {page: 6, status: verified, by: hand}
    description: 4; the group of the three programme buttons 30 min, 90 min and ECO, each its own part below (the group has no state of its own)
    states: {type: momentary, edges: [{action: press}]}
  - id: extra_power_key
    name: Extra Power button
    kind: button
    pages: [6, 7, 13, 15, 19, 20]
    provenance: {page: 6, status: verified, by: hand}
    description: 5; the option for 30 min, 90 min and ECO, chosen anew before each start
    states:
      type: momentary
      edges:
        - {action: press, when: {extra_power: "on"}, requires: {status: idle}, effects: {set: {extra_power: "off"}}}
        - action: press
          requires: {status: idle, mode: programmes, programme: [min30, min90, eco]}
          message: Extra Power works with 30 min, 90 min and ECO only, and not during a run
          effects: {set: {extra_power: "on"}}
  - id: key_auto
    name: AUTO programme button
    aliases: [AUTO button, AUTO]
    kind: button
    pages: [6, 7, 13, 15]
    provenance: {page: 6, status: verified, by: hand}
    description: 6; the AUTO programme (no options)
    states:
      type: momentary
      edges:
        - {action: press, requires: {status: [idle, finished], mode: programmes}, message: the programme cannot change during a run or the countdown, effects: {set: {programme: auto, extra_power: "off", status: idle}}}
  # ----- the three programme buttons (A-C, page 6), Previous / OK / Next in setting mode (page 11)
  - id: key_30min
    name: 30 min button
    aliases: [30 min, Previous button]
    kind: button
    pages: [6, 7, 8, 11, 13, 14]
    provenance: {page: 6, status: verified, by: hand}
    description: "A; the 30 min programme, held 3 s Pre-rinse; Previous in setting mode"
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: settings}, effects: {dec: setting_no}}           # Previous
        - {action: press, when: {mode: editing, setting_no: 1}, effects: {dec: water_hardness}}
        - {action: press, when: {mode: editing, setting_no: 2, rinse_aid_notice: "on"}, effects: {set: {rinse_aid_notice: "off"}}}
        - {action: press, when: {mode: editing, setting_no: 2}, effects: {set: {rinse_aid_notice: "on"}}}
        - {action: press, when: {mode: editing, setting_no: 3, end_sound: "on"}, effects: {set: {end_sound: "off"}}}
        - {action: press, when: {mode: editing, setting_no: 3}, effects: {set: {end_sound: "on"}}}
        - {action: press, when: {mode: editing, setting_no: 4, air_dry: "on"}, effects: {set: {air_dry: "off"}}}
        - {action: press, when: {mode: editing, setting_no: 4}, effects: {set: {air_dry: "on"}}}
        - {action: press, when: {mode: editing, setting_no: 5, key_tones: "on"}, effects: {set: {key_tones: "off"}}}
        - {action: press, when: {mode: editing, setting_no: 5}, effects: {set: {key_tones: "on"}}}
        - {action: press, requires: {status: [idle, finished]}, message: the programme cannot change during a run or the countdown, effects: {set: {programme: min30, status: idle}}}
        # held 3 s: the Pre-rinse programme (no options)
        - {action: hold, duration: 3s, requires: {status: [idle, finished], mode: programmes}, effects: {set: {programme: pre_rinse, extra_power: "off", status: idle}}}
  - id: key_90min
    name: 90 min button
    aliases: [90 min, OK button]
    kind: button
    pages: [6, 7, 8, 11]
    provenance: {page: 6, status: verified, by: hand}
    description: B; the 90 min programme; OK in setting mode (enters a setting, then saves its value)
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: settings}, effects: {set: {mode: editing}}}       # OK
        - {action: press, when: {mode: editing}, effects: {set: {mode: settings}}}       # OK saves
        - {action: press, requires: {status: [idle, finished]}, message: the programme cannot change during a run or the countdown, effects: {set: {programme: min90, status: idle}}}
  - id: key_eco
    name: ECO button
    aliases: [ECO, Next button]
    kind: button
    pages: [6, 7, 8, 11, 14]
    provenance: {page: 6, status: verified, by: hand}
    description: C; the ECO programme (the longest, 227 min); Next in setting mode
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: settings}, effects: {inc: setting_no}}           # Next
        - {action: press, when: {mode: editing, setting_no: 1}, effects: {inc: water_hardness}}
        - {action: press, when: {mode: editing, setting_no: 2, rinse_aid_notice: "on"}, effects: {set: {rinse_aid_notice: "off"}}}
        - {action: press, when: {mode: editing, setting_no: 2}, effects: {set: {rinse_aid_notice: "on"}}}
        - {action: press, when: {mode: editing, setting_no: 3, end_sound: "on"}, effects: {set: {end_sound: "off"}}}
        - {action: press, when: {mode: editing, setting_no: 3}, effects: {set: {end_sound: "on"}}}
        - {action: press, when: {mode: editing, setting_no: 4, air_dry: "on"}, effects: {set: {air_dry: "off"}}}
        - {action: press, when: {mode: editing, setting_no: 4}, effects: {set: {air_dry: "on"}}}
        - {action: press, when: {mode: editing, setting_no: 5, key_tones: "on"}, effects: {set: {key_tones: "off"}}}
        - {action: press, when: {mode: editing, setting_no: 5}, effects: {set: {key_tones: "on"}}}
        - {action: press, requires: {status: [idle, finished]}, message: the programme cannot change during a run or the countdown, effects: {set: {programme: eco, status: idle}}}
  # ----- the indicators (page 6)
  - id: rinse_aid_indicator
    name: Rinse aid indicator
    kind: display
    pages: [6, 8, 10]
    provenance: {page: 6, status: verified, by: hand}
    description: lights once the rinse aid has run out (unless its notification is switched off)
    shows: [rinse_aid]
    lit: {rinse_aid: empty, rinse_aid_notice: "on", status: {not: "off"}}
    states: {type: display}
  - id: salt_indicator
    name: Salt indicator
    aliases: [salt refill indicator]
    kind: display
    pages: [6, 9]
    provenance: {page: 6, status: verified, by: hand}
    description: lights once the salt has run out
    shows: [salt]
    lit: {salt: empty, status: {not: "off"}}
    states: {type: display}
  - id: care_indicator
    name: Machine Care indicator
    kind: display
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: on when the appliance asks for the Machine Care programme; off once it has run
    shows: [care_due]
    lit: {care_due: "on", status: {not: "off"}}
    states: {type: display}
  - id: drying_indicator
    name: Drying phase indicator
    kind: display
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: on when a programme with a drying phase (90 min, ECO, AUTO) is selected; flashing while it dries (not modelled)
    shows: [programme]
    lit: {programme: [min90, eco, auto], status: {not: "off"}}
    states: {type: display}
  # ----- rinse aid dispenser (A-D) and detergent dispenser (A-C) figures, page 12
  - id: rinse_aid_selector
    name: Selector of the released quantity
    aliases: [selector of the released quantity (B)]
    kind: knob
    pages: [12]
    provenance: {page: 12, status: verified, by: hand}
    description: "B; the rinse aid dose, position 1 lowest to 4 highest (some models go to 6); the factory position is not stated"
    states:
      type: continuous
      quantity: released quantity
      initial: q3
      nodes: [{id: q1, label: "1", value: 1, angle: 0}, {id: q2, label: "2", value: 2, angle: 45},
              {id: q3, label: "3", value: 3, angle: 90}, {id: q4, label: "4", value: 4, angle: 135}]
      edges:
        - {from: q1, to: q2, action: rotate, direction: clockwise, angle: 45}
        - {from: q2, to: q3, action: rotate, direction: clockwise, angle: 45}
        - {from: q3, to: q4, action: rotate, direction: clockwise, angle: 45}
        - {from: q4, to: q3, action: rotate, direction: counterclockwise, angle: 45}
        - {from: q3, to: q2, action: rotate, direction: counterclockwise, angle: 45}
        - {from: q2, to: q1, action: rotate, direction: counterclockwise, angle: 45}
  - id: rinse_aid_release
    name: Rinse aid release button
    aliases: [release button (D)]
    kind: button
    pages: [12]
    provenance: {page: 12, status: verified, by: hand}
    description: D; opens the rinse aid lid (C); it locks again when the lid is shut
    states:
      type: momentary
      edges:
        - {action: press, requires: {door: open}, message: open the door first, effects: {set: {rinse_aid_dispenser: open}}}
  - id: detergent_release
    name: Detergent release button
    aliases: [release button (B)]
    kind: button
    pages: [12]
    provenance: {page: 12, status: verified, by: hand}
    description: B; opens the detergent lid (C)
    states:
      type: momentary
      edges:
        - {action: press, requires: {door: open}, message: open the door first, effects: {set: {detergent_dispenser: open}}}
  # ----- the filter system (A-C), page 16
  - id: flat_filter
    name: Flat filter
    aliases: [flat filter (A)]
    kind: other
    pages: [16]
    provenance: {page: 16, status: verified, by: hand}
    description: A; lies under two guides in the sump; comes out only with filter (B) out
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {filters: removed}, message: take filter (B) out first}
        - {from: removed, to: in_place, action: push, requires: {filters: removed}, message: take filter (B) out first}
  - id: filter_c
    name: Filter (C)
    kind: other
    pages: [16]
    provenance: {page: 16, status: verified, by: hand}
    description: C; sits inside filter (B) and comes out of it once filter (B) is out
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {filters: removed}, message: take filter (B) out first}
        - {from: removed, to: in_place, action: push, requires: {filters: removed}, message: take filter (B) out first}
logic:
  chords:
    - id: chord_settings
      name: 30 min + ECO
      keys: [key_30min, key_eco]
      edges:   # held together about 3 s: enter or leave setting mode
        - {action: hold, duration: 3s, when: {mode: settings}, effects: {set: {mode: programmes}}}
        - {action: hold, duration: 3s, when: {mode: editing}, requires: {mode: settings}, message: confirm the value with OK (90 min) first}
        - {action: hold, duration: 3s, requires: {status: [idle, finished]}, message: setting mode is not available during a programme, effects: {set: {mode: settings, setting_no: 1, programme: none, extra_power: "off", delay: 0s}}}
    - id: chord_care     # held together about 3 s: Machine Care
      name: Extra Power + AUTO
      keys: [extra_power_key, key_auto]
      action: hold
      duration: 3s
      requires: {status: [idle, finished], mode: programmes}
      effects: {set: {programme: machine_care, extra_power: "off", status: idle}}
  interlocks:
    - id: off_blocks_keys
      when: {status: "off"}
      blocks: {parts: [delay_key, programme_buttons, extra_power_key, key_auto, key_30min, key_90min, key_eco]}
      message: switch the dishwasher on first
  rules:
    - {id: door_open_stops, when: {door: open, status: running}, set: {status: paused}}
    # a completed Machine Care puts its indicator out
    - {id: care_done, when: {programme: machine_care, status: finished, care_due: "on"}, set: {care_due: "off"}}
  program:
    status: status
    # AUTO senses the load (2 h to 2 h 50 min): its midpoint; Extra Power's extra time is not stated
    duration:
      table:
        by: programme
        values: {min30: 30min, pre_rinse: 15min, min90: 1h30min, eco: 3h47min, auto: 2h25min, machine_care: 1h}
        default: 30min
    delay: {duration: {variable: delay}}
    on_finish: {set: {extra_power: "off", delay: 0s}}
  timers:
    # Auto Off: 5 min after a programme ends, or with no programme started, the appliance switches off
    - id: auto_off
      when: {status: [idle, finished], mode: programmes}
      after: 5min
      effects: {set: {status: "off", programme: none, extra_power: "off", delay: 0s}}
  events:
    - {id: rinse_aid_runs_out, name: rinse aid runs out, when: {status: running, rinse_aid: full}, effects: {set: {rinse_aid: empty}}}
    - {id: salt_runs_out, name: salt runs out, when: {status: running, salt: full}, effects: {set: {salt: empty}}}
    - {id: needs_care, name: limescale and grease build up, when: {status: [idle, finished], care_due: "off"}, effects: {set: {care_due: "on"}}}
