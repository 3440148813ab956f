# Reference HAG: Samsung SW75V9W top-load washing machine, written by hand from its user manual
# (/work/shared/manuals/washing_machine_samsung_sw75v9w_en.pdf, 24 pages, English). Pages read: 1-24.
# Every part of the description of parts (page 7, fourteen labels) and of the control panel legend
# (1-14, pages 11-12), with the printed names; facts only, in our own words. Grown from
# examples/hag_v2/samsung_sw75v9w.yaml, whose planning model is kept.
# Approximated (see examples/reference/README.md): the wash (6-30 min) and spin (1-9 min) step 1 min
# from assumed start values (12, 5 min), a rinse lasts 8 min, switched-off cycles still count in the
# length; the water level lamps without a printed name are "level 2/4/6" and the button is taken to
# step upwards from Extra Low; the CL drain after 30 s, the 4E / 5E / dE codes, the Memory store and
# the automatic load sensing are not modelled.
schema_version: 2
id: samsung_sw75v9w
category: washing_machine
split: bench
document:
  id: manual_samsung_sw75v9w
  brand: Samsung
  model: SW75V9W
  language: en
  source: "Samsung SW75V9W / SW65V9W washing machine user manual, reference HAG written by hand"
  page_count: 24
# pages: 7 description of parts, 10 first wash and lid, 11-12 control panel, 12-13 programmes, 14 delay
# start, Air Turbo and child lock, 15 manual wash/rinse/spin, 16-19 installation, detergent and
# softener, 19-20 filters, 21-23 troubleshooting and specification
pages: [
  {number: 1, type: cover}, {number: 2, type: product_overview}, {number: 3, type: safety}, {number: 4, type: safety},
  {number: 5, type: safety}, {number: 6, type: safety}, {number: 7, type: product_overview},
  {number: 8, type: operating_instructions}, {number: 9, type: operating_instructions},
  {number: 10, type: operating_instructions}, {number: 11, type: product_overview},
  {number: 12, type: programs_settings}, {number: 13, type: programs_settings},
  {number: 14, type: operating_instructions}, {number: 15, type: operating_instructions},
  {number: 16, type: installation}, {number: 17, type: installation}, {number: 18, type: installation},
  {number: 19, type: cleaning_maintenance}, {number: 20, type: cleaning_maintenance},
  {number: 21, type: troubleshooting}, {number: 22, type: troubleshooting}, {number: 23, type: specifications},
  {number: 24, type: specifications}]
variables:
  - {id: status, name: status, type: enum, values: ["off", idle, delayed, running, paused, finished], initial: "off"}
  # a manual course: pressing Wash, Rinse or Spin before the start picks the cycles to run
  - {id: manual, name: manual course, type: enum, values: ["off", "on"], initial: "off"}
  - {id: wash, name: wash cycle, type: enum, values: ["off", "on"], initial: "on"}
  - {id: rinse, name: rinse cycle, type: enum, values: ["off", "on"], initial: "on"}
  - {id: spin, name: spin cycle, type: enum, values: ["off", "on"], initial: "on"}
  # adjusted by pressing the cycle's button while the machine washes (step and start value assumed)
  - {id: wash_time, name: wash time, type: duration, min: 6min, max: 30min, step: 1min, at_end: wrap, initial: 12min, format: minutes}
  - {id: rinses, name: rinses, type: number, min: 1, max: 5, at_end: wrap, initial: 2, unit: rinse}
  - {id: spin_time, name: spin time, type: duration, min: 1min, max: 9min, step: 1min, at_end: wrap, initial: 5min, format: minutes}
  # 0 is no delay; the first press gives 3 h, each further press one hour more, up to 18 h
  - {id: delay, name: delay, type: duration, min: 0s, max: 18h, step: 1h, initial: 0s, format: hmm}
  # what the display counts down: the time left of the wash, or of the delay
  - {id: time_left, name: remaining time, type: duration, min: 0s, max: 18h, step: 1min, initial: 0s, format: hmm}
  - {id: child_lock, name: child lock, type: enum, values: ["off", "on"], initial: "off"}
  - {id: error, name: error display, type: enum, values: [none, CL], initial: none}
  # the filter check lamp: on when a wash ends, off once the lid is opened
  - {id: filter_check, name: filter warning, type: enum, values: ["off", "on"], initial: "off"}
parts:
  # ----- description of parts, page 7
  - id: lid
    name: Lid
    aliases: [door]
    kind: lid
    pages: [2, 5, 7, 10, 11, 12, 13, 14, 16, 19, 21, 22]
    provenance: {page: 7, status: verified, by: hand}
    description: kept shut while washing and spinning; opening it stops a run (with the child lock on it raises CL)
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        # with the child lock on, opening the lid raises CL (and the drum drains); otherwise a run stops
        - {from: closed, to: open, action: lift, when: {child_lock: "on", status: running}, effects: {set: {error: CL, status: paused}}}
        - {from: closed, to: open, action: lift, when: {child_lock: "on"}, effects: {set: {error: CL}}}
        - {from: closed, to: open, action: lift, when: {status: running}, effects: {set: {status: paused}}}
        - {from: closed, to: open, action: lift}
        - {from: open, to: closed, action: lower}
  - id: filter
    name: Filter
    aliases: [Magic filter, filter net]
    kind: other
    pages: [2, 6, 7, 11, 20]
    provenance: {page: 7, status: verified, by: hand}
    description: the lint filter on the side of the spin basket; pulled out, opened and cleaned after every wash, pushed back until it clicks
    states:
      type: binary
      initial: fitted
      nodes: [{id: fitted, label: fitted}, {id: removed, label: removed}]
      edges:
        - {from: fitted, to: removed, action: pull, requires: {lid: open}, message: open the lid first}
        - {from: removed, to: fitted, action: push, requires: {lid: open}, message: open the lid first}
  - id: hose_hot
    name: Water supply hose (Hot)
    kind: other
    pages: [7]
    provenance: {page: 7, status: verified, by: hand}
    description: connected to the hot tap and the inlet valve at installation
    states:
      type: binary
      initial: connected
      nodes: [{id: connected, label: connected}, {id: disconnected, label: disconnected}]
      edges:
        - {from: connected, to: disconnected, action: pull}
        - {from: disconnected, to: connected, action: push}
  - id: hose_cold
    name: Water supply hose (Cold)
    kind: other
    pages: [7]
    provenance: {page: 7, status: verified, by: hand}
    description: connected to the cold tap and the inlet valve at installation
    states:
      type: binary
      initial: connected
      nodes: [{id: connected, label: connected}, {id: disconnected, label: disconnected}]
      edges:
        - {from: connected, to: disconnected, action: pull}
        - {from: disconnected, to: connected, action: push}
  - id: drain_hose_pump
    name: Drain hose (Pump)
    kind: other
    pages: [7]
    provenance: {page: 7, status: verified, by: hand}
    description: the pump-drained model's hose at the rear, clamped at installation (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: detergent_box
    name: Detergent box
    aliases: [detergent drawer]
    kind: drawer
    pages: [7, 8, 10, 14, 19]
    provenance: {page: 7, status: verified, by: hand}
    description: under the lid; pulled open for powder detergent (a delayed start needs the detergent here)
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: pull, requires: {lid: open}, message: open the lid first}
        - {from: open, to: closed, action: push}
  - id: spin_basket
    name: Spin basket
    aliases: [washing tub]
    kind: other
    pages: [7, 8, 9, 10, 12, 16, 22]
    provenance: {page: 7, status: verified, by: hand}
    description: the diamond drum the laundry goes in (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: power_cord
    name: Power cord
    aliases: [power plug]
    kind: other
    pages: [3, 4, 7, 10]
    provenance: {page: 7, status: verified, by: hand}
    description: plugged into the outlet (push) or unplugged (pull)
    states:
      type: binary
      initial: plugged
      nodes: [{id: plugged, label: plugged in}, {id: unplugged, label: unplugged}]
      edges:
        - {from: plugged, to: unplugged, action: pull}
        - {from: unplugged, to: plugged, action: push}
  - id: softener_dispenser
    name: Fabric softener dispenser
    aliases: [softener dispenser, softener inlet]
    kind: other
    pages: [7, 10, 19]
    provenance: {page: 7, status: verified, by: hand}
    description: its cover slides open for the softener, added by itself at the last rinse
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open, requires: {lid: open}, message: open the lid first}
        - {from: open, to: closed, action: close}
  - id: pulsator
    name: Pulsator
    kind: other
    pages: [2, 7, 16]
    provenance: {page: 7, status: verified, by: hand}
    description: the Double Storm pulsator at the bottom of the drum (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: front_panel
    name: Front control panel
    kind: other
    pages: [7]
    provenance: {page: 7, status: verified, by: hand}
    description: the panel holding the keys, lamps and display below (no state of its own)
    states: {type: momentary, edges: [{action: press}]}
  - id: legs
    name: Adjustable legs
    aliases: [legs]
    kind: other
    pages: [7, 16, 23]
    provenance: {page: 7, status: verified, by: hand}
    description: set at installation to level the washer (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: drain_hose
    name: Water drain hose
    aliases: [drain hose]
    kind: other
    pages: [6, 7, 10, 18, 21, 22]
    provenance: {page: 7, status: verified, by: hand}
    description: laid down for draining (hung up it does not drain)
    states:
      type: binary
      initial: down
      nodes: [{id: down, label: laid down}, {id: up, label: hung up}]
      edges:
        - {from: down, to: up, action: lift}
        - {from: up, to: down, action: lower}
  - id: vermin_panel
    name: Vermin protection panel
    aliases: [shutter]
    kind: other
    pages: [6, 7, 19]
    provenance: {page: 7, status: verified, by: hand}
    description: fitted under the base at installation (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  # ----- control panel, pages 11-12 (1-14)
  - id: power
    name: Power button
    kind: button
    pages: [10, 11, 12, 13, 14, 15]
    provenance: {page: 11, status: verified, by: hand}
    description: "1; on, and off again; switching off cancels a delayed start"
    states:
      type: momentary
      edges:
        # switching off also cancels a delayed start; CL clears only when switched back on with the lid shut
        - {action: press, when: {status: "off", error: CL, lid: closed}, requires: {power_cord: plugged}, message: plug the washer in first, effects: {set: {status: idle, error: none}}}
        - {action: press, when: {status: "off"}, requires: {power_cord: plugged}, message: plug the washer in first, effects: {set: {status: idle}}}
        - {action: press, effects: {set: {status: "off", delay: 0s, manual: "off", wash: "on", rinse: "on", spin: "on", air_turbo_key: "off"}}}
  - id: start_pause
    name: Start/Pause button
    kind: button
    pages: [9, 10, 11, 12, 13, 14, 15, 22]
    provenance: {page: 11, status: verified, by: hand}
    description: 2; starts, pauses and restarts (the programme can be changed while paused)
    states:
      type: momentary
      edges:
        - {action: press, when: {status: running}, effects: {set: {status: paused}}}
        - {action: press, when: {status: paused}, effects: {set: {status: running}}}
        - {action: press, requires: {status: [idle, finished], error: none}, message: switch the washer on first, effects: {set: {status: running}}}
  - id: programs
    name: Programs selection button
    aliases: [Program select button, Programs]
    kind: button
    pages: [11, 12, 13, 14]
    provenance: {page: 11, status: verified, by: hand}
    # the button steps round the eight programmes; they can be changed before the start or while paused
    states:
      type: discrete
      initial: fuzzy
      nodes: [{id: fuzzy, label: Fuzzy}, {id: blanket, label: Blanket}, {id: wool, label: Wool}, {id: memory, label: Memory},
              {id: easy, label: Easy}, {id: quick, label: Quick}, {id: super_clean, label: Super Clean}, {id: water_saving, label: Water Saving}]
      edges:
        - {from: fuzzy, to: blanket, action: press, requires: {status: [idle, paused, finished]}}
        # Wool takes cold water only and no Air Turbo
        - {from: blanket, to: wool, action: press, requires: {status: [idle, paused, finished]}, effects: {set: {water_supply_key: cold, air_turbo_key: "off"}}}
        - {from: wool, to: memory, action: press, requires: {status: [idle, paused, finished]}}
        # Easy switches Air Turbo on by itself
        - {from: memory, to: easy, action: press, requires: {status: [idle, paused, finished]}, effects: {set: {air_turbo_key: min30}}}
        - {from: easy, to: quick, action: press, requires: {status: [idle, paused, finished]}}
        - {from: quick, to: super_clean, action: press, requires: {status: [idle, paused, finished]}}
        - {from: super_clean, to: water_saving, action: press, requires: {status: [idle, paused, finished]}}
        - {from: water_saving, to: fuzzy, action: press, requires: {status: [idle, paused, finished]}}
  - id: wash_key
    name: Wash button
    kind: button
    pages: [11, 15]
    provenance: {page: 11, status: verified, by: hand}
    description: 4; before the start a wash-only course, during the wash the wash time (6-30 min)
    states:
      type: momentary
      edges:
        - {action: press, when: {status: [running, paused], wash: "on"}, effects: {inc: wash_time}}
        - {action: press, when: {status: [idle, finished], manual: "off"}, effects: {set: {manual: "on", wash: "on", rinse: "off", spin: "off"}}}
        - {action: press, when: {status: [idle, finished], wash: "off"}, effects: {set: {wash: "on"}}}
        - {action: press, requires: {status: [idle, finished]}, effects: {set: {wash: "off"}}}
  - id: spin_key
    name: Spin button
    kind: button
    pages: [11, 15]
    provenance: {page: 11, status: verified, by: hand}
    description: 5; before the start a spin-only course, during the spin the spin time (1-9 min)
    states:
      type: momentary
      edges:
        - {action: press, when: {status: [running, paused], spin: "on"}, effects: {inc: spin_time}}
        - {action: press, when: {status: [idle, finished], manual: "off"}, effects: {set: {manual: "on", wash: "off", rinse: "off", spin: "on"}}}
        - {action: press, when: {status: [idle, finished], spin: "off"}, effects: {set: {spin: "on"}}}
        - {action: press, requires: {status: [idle, finished]}, effects: {set: {spin: "off", air_turbo_key: "off"}}}
  - id: rinse_key
    name: Rinse button
    kind: button
    pages: [11, 15]
    provenance: {page: 11, status: verified, by: hand}
    description: 6; before the start a rinse-only course, during the rinse the number of rinses (up to 5)
    states:
      type: momentary
      edges:
        - {action: press, when: {status: [running, paused], rinse: "on"}, effects: {inc: rinses}}
        - {action: press, when: {status: [idle, finished], manual: "off"}, effects: {set: {manual: "on", wash: "off", rinse: "on", spin: "off"}}}
        - {action: press, when: {status: [idle, finished], rinse: "off"}, effects: {set: {rinse: "on"}}}
        - {action: press, requires: {status: [idle, finished]}, effects: {set: {rinse: "off"}}}
  - id: filter_check_lamp
    name: Filter check
    aliases: [filter check lamp]
    kind: display
    pages: [11]
    provenance: {page: 11, status: verified, by: hand}
    description: 7; the warning lamp that lights when a wash ends, until the lid is opened
    shows: [filter_check]
    lit: {filter_check: "on"}
    states: {type: display}
  - id: child_lock_icon
    name: Child-lock function
    aliases: [Child Lock icon]
    kind: display
    pages: [2, 11, 14]
    provenance: {page: 11, status: verified, by: hand}
    description: "8; the child-lock icon, blinking while the lock is on (Rinse and Spin held together 3 s set and release it)"
    shows: [child_lock]
    lit: {child_lock: "on"}
    states: {type: display}
  - id: display
    name: Remaining time, delay start time, error display
    aliases: [display, remaining time indicator]
    kind: display
    pages: [11, 14, 21]
    provenance: {page: 11, status: verified, by: hand}
    description: "9; the time left of the wash, the delayed start time, and error codes such as CL"
    shows: [time_left, delay, error]
    lit: {status: {not: "off"}}
    states: {type: display}
  - id: delay_key
    name: Delay start button
    aliases: [Delay Start]
    kind: button
    pages: [11, 12, 14]
    provenance: {page: 12, status: verified, by: hand}
    description: 10; the hours until the wash ends, 3 to 18
    states:
      type: momentary
      edges:
        - {action: press, when: {delay: 0s}, requires: {status: [idle, finished]}, message: switch on and do not start yet, effects: {set: {delay: 3h}}}
        - {action: press, requires: {status: [idle, finished]}, message: the delay is set before the start, effects: {inc: delay}}
  - id: mist_key
    name: Mist shower button
    aliases: [mist shower]
    kind: button
    pages: [12]
    provenance: {page: 12, status: verified, by: hand}
    description: 11; the mist shower on, pressed again off
    states:
      type: binary
      initial: "off"
      nodes: [{id: "off", label: "off"}, {id: "on", label: "on"}]
      edges:
        - {from: "off", to: "on", action: press}
        - {from: "on", to: "off", action: press}
  - id: air_turbo_key
    name: Air-turbo button
    aliases: [Air Turbo button, air turbo]
    kind: button
    pages: [2, 12, 13, 14]
    provenance: {page: 12, status: verified, by: hand}
    description: "12; 30 Min, 15 Min, Off, round again; only with a spin cycle, never with Wool"
    states:
      type: discrete
      initial: "off"
      nodes: [{id: "off", label: "Off"}, {id: min30, label: 30 Min}, {id: min15, label: 15 Min}]
      edges:
        - {from: "off", to: min30, action: press, requires: {spin: "on", programs: {not: wool}}, message: Air Turbo needs a spin cycle and is not offered with Wool}
        - {from: min30, to: min15, action: press}
        - {from: min15, to: "off", action: press}
  - id: water_level_key
    name: Water level button
    aliases: [water level]
    kind: button
    pages: [12]
    provenance: {page: 12, status: verified, by: hand}
    description: "13; the level is set automatically; each press picks one of the seven lamps by hand (Extra Low up to Maximum, then round again)"
    states:
      type: discrete
      initial: auto
      nodes: [{id: auto, label: Auto}, {id: extra_low, label: Extra Low}, {id: level_2, label: level 2}, {id: mid_low, label: Mid-Low},
              {id: level_4, label: level 4}, {id: mid, label: Mid}, {id: level_6, label: level 6}, {id: maximum, label: Maximum}]
      edges:
        - {from: auto, to: extra_low, action: press}
        - {from: extra_low, to: level_2, action: press}
        - {from: level_2, to: mid_low, action: press}
        - {from: mid_low, to: level_4, action: press}
        - {from: level_4, to: mid, action: press}
        - {from: mid, to: level_6, action: press}
        - {from: level_6, to: maximum, action: press}
        - {from: maximum, to: extra_low, action: press}
  - id: water_supply_key
    name: Water supply button
    aliases: [water supply]
    kind: button
    pages: [12]
    provenance: {page: 12, status: verified, by: hand}
    description: "14; Cold, Cold & Hot, Hot, round again (Wool: cold only)"
    states:
      type: discrete
      initial: cold
      nodes: [{id: cold, label: Cold}, {id: cold_hot, label: Cold & Hot}, {id: hot, label: Hot}]
      edges:
        - {from: cold, to: cold_hot, action: press, requires: {programs: {not: wool}}, message: Wool washes in cold water only}
        - {from: cold_hot, to: hot, action: press}
        - {from: hot, to: cold, action: press}
logic:
  chords:
    - id: chord_lock      # held together 3 s: the child lock on or off
      name: rinse + spin
      keys: [rinse_key, spin_key]
      edges:
        - {action: hold, duration: 3s, when: {child_lock: "on"}, requires: {error: none}, message: the child lock cannot be released while CL is shown, effects: {set: {child_lock: "off"}}}
        - {action: hold, duration: 3s, requires: {status: {not: "off"}}, message: press Power first, effects: {set: {child_lock: "on"}}}
  interlocks:
    - id: off_blocks_keys
      when: {status: "off"}
      blocks: {parts: [start_pause, programs, wash_key, spin_key, rinse_key, delay_key, mist_key, air_turbo_key, water_level_key, water_supply_key]}
      message: press Power first
    - id: cl_blocks_keys
      when: {error: CL}
      blocks: {parts: [start_pause, programs, wash_key, spin_key, rinse_key, delay_key, mist_key, air_turbo_key, water_level_key, water_supply_key]}
      message: CL is shown; close the lid and switch the washer off and on
  rules:
    - {id: unplugged_is_off, when: {power_cord: unplugged, status: {not: "off"}}, set: {status: "off", delay: 0s}}
    - {id: lid_clears_filter_check, when: {lid: open, filter_check: "on"}, set: {filter_check: "off"}}
  program:
    status: status
    # wash + rinses + spin as set now (a rinse taken as 8 min; the cycles switched off still count)
    duration: {sum: [{variable: wash_time}, {per: {variable: rinses, each: 1, takes: 8min}}, {variable: spin_time}]}
    delay: {duration: {variable: delay}, until: end}      # Delay Start: the hours until the wash ends
    remaining: time_left
    on_finish: {set: {manual: "off", wash: "on", rinse: "on", spin: "on", delay: 0s, filter_check: "on"}}
