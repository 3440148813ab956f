# Zanussi ZDLN5521 built-in dishwasher, written by hand as a HAG v2 from a reading of its user manual
# (dev set of issue #12). Facts only (buttons, programmes, the 3 h delay, setting mode, interlocks), in
# our own words. A programme starts when the door is closed (after the 3 h countdown when Delay start
# is on); each programme has its own length; the two-button holds are chords; Auto Off after 5 min.
schema_version: 2
id: zanussi_zdln5521
category: dishwasher
split: bench
document:
  id: manual_zanussi_zdln5521
  brand: Zanussi
  model: ZDLN5521
  language: en
  source: "Zanussi ZDLN5521 user manual (EN pages 1-22, DE after), read for the mage dev set"
  page_count: 48
# pages: 6 control panel, 6-8 programmes, 8-11 basic settings and setting mode, 13 start, delay, cancel,
# 15 Machine Care; the German half (23-48) repeats the English one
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
  - {id: water_hardness, name: water hardness, type: number, min: 1, max: 10, initial: 5, unit: level}
  - {id: rinse_aid_notice, name: rinse aid notification, type: enum, values: ["off", "on"], initial: "on"}
  - {id: end_sound, name: end sound, type: enum, values: ["off", "on"], initial: "off"}
  - {id: air_dry, name: auto door open, type: enum, values: ["off", "on"], initial: "on"}
  - {id: key_tones, name: key tones, type: enum, values: ["off", "on"], initial: "on"}
parts:
  - id: door
    name: door
    kind: door
    pages: [13]
    provenance: {page: 13, status: verified, by: hand}
    states:
      type: binary
      initial: open
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open}
        # closing the door starts the selected programme, or its 3 h countdown, or resumes it
        - {from: open, to: closed, action: close, when: {status: idle, mode: programmes, programme: {not: none}}, effects: {set: {status: running}}}
        - {from: open, to: closed, action: close, when: {status: paused}, effects: {set: {status: running}}}
        - {from: open, to: closed, action: close}
  - id: on_off
    name: on/off button
    kind: button
    pages: [6, 12, 13]
    provenance: {page: 13, status: verified, by: hand}
    states:
      type: momentary
      edges:
        # held until the panel lights up (about 1 s assumed) to switch on
        - {action: hold, duration: 1s, when: {status: "off"}, effects: {set: {status: idle}}}
        # held about 3 s: cancels a running programme or the countdown, back to programme selection
        - {action: hold, duration: 3s, when: {status: [delayed, running, paused]}, effects: {set: {status: idle, programme: none, extra_power: "off", delay: 0s}}}
        - {action: press, requires: {status: [idle, finished], mode: programmes}, message: leave setting mode first, effects: {set: {status: "off", programme: none, extra_power: "off", delay: 0s}}}
  - id: key_30min
    name: 30 min button
    kind: button
    pages: [6, 11, 13]
    provenance: {page: 13, status: verified, by: hand}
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
    kind: button
    pages: [6, 11, 13]
    provenance: {page: 13, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {mode: settings}, effects: {set: {mode: editing}}}       # OK
        - {action: press, when: {mode: editing}, effects: {set: {mode: settings}}}       # OK saves
        - {action: press, requires: {status: [idle, finished]}, message: the programme cannot change during a run or the countdown, effects: {set: {programme: min90, status: idle}}}
  - id: key_eco
    name: ECO button
    kind: button
    pages: [6, 11, 13]
    provenance: {page: 13, status: verified, by: hand}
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
  - id: key_auto
    name: AUTO button
    kind: button
    pages: [6, 13]
    provenance: {page: 13, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, requires: {status: [idle, finished], mode: programmes}, message: the programme cannot change during a run or the countdown, effects: {set: {programme: auto, extra_power: "off", status: idle}}}
  - id: extra_power_key
    name: Extra Power button
    kind: button
    pages: [6, 7, 13]
    provenance: {page: 13, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {extra_power: "on"}, requires: {status: idle}, effects: {set: {extra_power: "off"}}}
        - action: press
          requires: {status: idle, mode: programmes, programme: [min30, min90, eco]}
          message: Extra Power works with 30 min, 90 min and ECO only, and not during a run
          effects: {set: {extra_power: "on"}}
  - id: delay_key
    name: delay start button
    kind: button
    pages: [6, 13]
    provenance: {page: 13, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, requires: {status: idle, mode: programmes, programme: {not: none}}, message: select a programme first, effects: {inc: delay}}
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
      blocks: {all_except: [on_off, door]}
      message: switch the dishwasher on first
  rules:
    - {id: door_open_stops, when: {door: open, status: running}, set: {status: paused}}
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
