# Samsung SW75V9W top-load washing machine, written by hand as a HAG v2 from a reading of its user
# manual (dev set of issue #12). Facts only (buttons, the eight programmes, wash/rinse/spin ranges,
# the 3-18 h delay, Air Turbo, water supply, child lock and its CL state), in our own words. The delay
# is the time until the wash ends; the run lasts wash + rinses + spin; Rinse + Spin is a chord.
schema_version: 2
id: samsung_sw75v9w
category: washing_machine
split: bench
document:
  id: manual_samsung_sw75v9w
  brand: Samsung
  model: SW75V9W
  language: en
  source: "Samsung SW75V9W / SW65V9W washing machine user manual, read for the mage dev set"
  page_count: 24
# pages: 10 first wash and lid, 11-12 control panel, 12-13 programmes, 14 delay start, Air Turbo and
# child lock, 15 manual wash/rinse/spin
pages: [
  {number: 1, type: cover}, {number: 2, type: product_overview}, {number: 3, type: safety}, {number: 4, type: safety},
  {number: 5, type: safety}, {number: 6, type: safety}, {number: 7, type: safety},
  {number: 8, type: product_overview}, {number: 9, type: operating_instructions},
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
  - id: air_turbo
    name: air turbo
    type: enum
    values: ["off", min30, min15]
    display: {min30: 30 Min, min15: 15 Min}
    initial: "off"
  - id: water_supply
    name: water supply
    type: enum
    values: [cold, cold_hot, hot]
    display: {cold: Cold, cold_hot: Cold & Hot, hot: Hot}
    initial: cold
  # the text names Maximum, Mid and Mid-low; the full list is on the panel drawing (five levels assumed)
  - {id: water_level, name: water level, type: enum, values: [auto, low, mid_low, mid, high, maximum], initial: auto}
  - {id: mist_shower, name: mist shower, type: enum, values: ["off", "on"], initial: "off"}
  - {id: child_lock, name: child lock, type: enum, values: ["off", "on"], initial: "off"}
  - {id: error, name: error display, type: enum, values: [none, CL], initial: none}
parts:
  - id: lid
    name: lid
    kind: lid
    pages: [10, 14]
    provenance: {page: 10, status: verified, by: hand}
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
  - id: power
    name: power button
    kind: button
    pages: [11, 14]
    provenance: {page: 11, status: verified, by: hand}
    states:
      type: momentary
      edges:
        # switching off also cancels a delayed start; CL clears only when switched back on with the lid shut
        - {action: press, when: {status: "off", error: CL, lid: closed}, effects: {set: {status: idle, error: none}}}
        - {action: press, when: {status: "off"}, effects: {set: {status: idle}}}
        - {action: press, effects: {set: {status: "off", delay: 0s, manual: "off", wash: "on", rinse: "on", spin: "on", air_turbo: "off"}}}
  - id: start_pause
    name: start/pause button
    kind: button
    pages: [11]
    provenance: {page: 11, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: running}, effects: {set: {status: paused}}}
        - {action: press, when: {status: paused}, effects: {set: {status: running}}}
        - {action: press, requires: {status: [idle, finished], error: none}, message: switch the washer on first, effects: {set: {status: running}}}
  - id: programs
    name: program select button
    kind: button
    pages: [11, 12, 13]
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
        - {from: blanket, to: wool, action: press, requires: {status: [idle, paused, finished]}, effects: {set: {water_supply: cold, air_turbo: "off"}}}
        - {from: wool, to: memory, action: press, requires: {status: [idle, paused, finished]}}
        # Easy switches Air Turbo on by itself
        - {from: memory, to: easy, action: press, requires: {status: [idle, paused, finished]}, effects: {set: {air_turbo: min30}}}
        - {from: easy, to: quick, action: press, requires: {status: [idle, paused, finished]}}
        - {from: quick, to: super_clean, action: press, requires: {status: [idle, paused, finished]}}
        - {from: super_clean, to: water_saving, action: press, requires: {status: [idle, paused, finished]}}
        - {from: water_saving, to: fuzzy, action: press, requires: {status: [idle, paused, finished]}}
  - id: wash_key
    name: wash button
    kind: button
    pages: [11, 15]
    provenance: {page: 15, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: [running, paused], wash: "on"}, effects: {inc: wash_time}}
        - {action: press, when: {status: [idle, finished], manual: "off"}, effects: {set: {manual: "on", wash: "on", rinse: "off", spin: "off"}}}
        - {action: press, when: {status: [idle, finished], wash: "off"}, effects: {set: {wash: "on"}}}
        - {action: press, requires: {status: [idle, finished]}, effects: {set: {wash: "off"}}}
  - id: rinse_key
    name: rinse button
    kind: button
    pages: [11, 15]
    provenance: {page: 15, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: [running, paused], rinse: "on"}, effects: {inc: rinses}}
        - {action: press, when: {status: [idle, finished], manual: "off"}, effects: {set: {manual: "on", wash: "off", rinse: "on", spin: "off"}}}
        - {action: press, when: {status: [idle, finished], rinse: "off"}, effects: {set: {rinse: "on"}}}
        - {action: press, requires: {status: [idle, finished]}, effects: {set: {rinse: "off"}}}
  - id: spin_key
    name: spin button
    kind: button
    pages: [11, 15]
    provenance: {page: 15, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: [running, paused], spin: "on"}, effects: {inc: spin_time}}
        - {action: press, when: {status: [idle, finished], manual: "off"}, effects: {set: {manual: "on", wash: "off", rinse: "off", spin: "on"}}}
        - {action: press, when: {status: [idle, finished], spin: "off"}, effects: {set: {spin: "on"}}}
        - {action: press, requires: {status: [idle, finished]}, effects: {set: {spin: "off", air_turbo: "off"}}}
  - id: delay_key
    name: delay start button
    kind: button
    pages: [12, 14]
    provenance: {page: 14, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {delay: 0s}, requires: {status: [idle, finished]}, message: switch on and do not start yet, effects: {set: {delay: 3h}}}
        - {action: press, requires: {status: [idle, finished]}, message: the delay is set before the start, effects: {inc: delay}}
  - id: air_turbo_key
    name: air-turbo button
    kind: button
    pages: [12, 14]
    provenance: {page: 14, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {air_turbo: min30}, effects: {set: {air_turbo: min15}}}
        - {action: press, when: {air_turbo: min15}, effects: {set: {air_turbo: "off"}}}
        - {action: press, requires: {spin: "on", programs: {not: wool}}, message: Air Turbo needs a spin cycle and is not offered with Wool, effects: {set: {air_turbo: min30}}}
  - id: water_supply_key
    name: water supply button
    kind: button
    pages: [12]
    provenance: {page: 12, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {water_supply: cold}, requires: {programs: {not: wool}}, message: Wool washes in cold water only, effects: {set: {water_supply: cold_hot}}}
        - {action: press, when: {water_supply: cold_hot}, effects: {set: {water_supply: hot}}}
        - {action: press, effects: {set: {water_supply: cold}}}
  - id: water_level_key
    name: water level button
    kind: button
    pages: [12]
    provenance: {page: 12, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {water_level: auto}, effects: {set: {water_level: low}}}
        - {action: press, when: {water_level: low}, effects: {set: {water_level: mid_low}}}
        - {action: press, when: {water_level: mid_low}, effects: {set: {water_level: mid}}}
        - {action: press, when: {water_level: mid}, effects: {set: {water_level: high}}}
        - {action: press, when: {water_level: high}, effects: {set: {water_level: maximum}}}
        - {action: press, effects: {set: {water_level: low}}}
  - id: mist_key
    name: mist shower button
    kind: button
    pages: [12]
    provenance: {page: 12, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {mist_shower: "on"}, effects: {set: {mist_shower: "off"}}}
        - {action: press, effects: {set: {mist_shower: "on"}}}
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
      blocks: {all_except: [power, lid]}
      message: press Power first
    - id: cl_blocks_keys
      when: {error: CL}
      blocks: {all_except: [power, lid]}
      message: CL is shown; close the lid and switch the washer off and on
  program:
    status: status
    # wash + rinses + spin as set now (a rinse taken as 8 min; the cycles switched off still count)
    duration: {sum: [{variable: wash_time}, {per: {variable: rinses, each: 1, takes: 8min}}, {variable: spin_time}]}
    delay: {duration: {variable: delay}, until: end}      # Delay Start: the hours until the wash ends
    on_finish: {set: {manual: "off", wash: "on", rinse: "on", spin: "on", delay: 0s}}
