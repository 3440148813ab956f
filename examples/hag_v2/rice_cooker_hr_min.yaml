# A rice cooker with Menu, Timer, Hr and Min keys, written by hand as a HAG v2 from a general reading of
# how such panels work in public manuals (no one manual copied; brand and model made up). Hr and Min are
# focused fields: Min steps 10 minutes round the hour without carrying into the hours, as on the
# panels, and holding Hr or Min steps on by itself. The preset says when the rice is ready (the
# countdown is the preset less the menu's cooking time); cooking then keeps warm for 12 h. Quick and
# Steam take no preset.
schema_version: 2
id: rice_cooker_hr_min
category: rice_cooker
split: train
document:
  id: manual_rice_cooker_hr_min
  brand: Handwritten
  model: RC-HM10
  language: en
  source: "hand-written HAG v2 example (mage dev set, issue #12)"
  page_count: 3
pages:
  - {number: 1, type: product_overview, title: Control panel}
  - {number: 2, type: operating_instructions, title: Cooking and the preset timer}
  - {number: 3, type: programs_settings, title: Menus}
variables:
  - {id: status, name: status, type: enum, values: [idle, preset, running, finished, keep_warm], initial: idle}
  - {id: menu, name: menu, type: enum, values: [white_rice, brown_rice, quick, porridge, steam, slow_cook], initial: white_rice}
  - {id: preset_h, name: preset hours, type: duration, min: 0h, max: 23h, step: 1h, at_end: wrap, initial: 0h, format: hmm}
  - {id: preset_min, name: preset minutes, type: duration, min: 0min, max: 50min, step: 10min, at_end: wrap, initial: 0min, format: minutes}
  - {id: steam_time, name: steam time, type: duration, min: 5min, max: 60min, step: 5min, at_end: wrap, initial: 15min, format: minutes}
  - {id: slow_hours, name: slow cook hours, type: duration, min: 2h, max: 12h, step: 1h, at_end: wrap, initial: 4h, format: hmm}
  # what Hr and Min edit now: the preset (after Timer) or the cooking time of Slow cook / Steam
  - {id: hr_field, name: hr field, type: focus, fields: [preset_h, slow_hours], initial: none}
  - {id: min_field, name: min field, type: focus, fields: [preset_min, steam_time], initial: none}
parts:
  - id: lid
    name: lid
    kind: lid
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: lift}
        - {from: open, to: closed, action: lower}
  - id: pot
    name: inner pot
    kind: other
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: lift, requires: {lid: open, status: [idle, finished]}, message: open the lid; do not lift the pot while cooking}
        - {from: removed, to: in_place, action: lower, requires: {lid: open}}
  - id: display
    name: display
    kind: display
    pages: [1]
    provenance: {page: 1, status: verified, by: hand}
    shows: [status, menu, preset_h, preset_min]
    states: {type: display}
  - id: menu_key          # a new menu drops the preset typed so far
    name: menu key
    kind: button
    pages: [1, 3]
    provenance: {page: 3, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {menu: white_rice}, requires: {status: idle}, message: cancel first, effects: {set: {menu: brown_rice, hr_field: none, min_field: none}, clear: [preset_h, preset_min]}}
        - {action: press, when: {menu: brown_rice}, requires: {status: idle}, effects: {set: {menu: quick, hr_field: none, min_field: none}, clear: [preset_h, preset_min]}}
        - {action: press, when: {menu: quick}, requires: {status: idle}, effects: {set: {menu: porridge, hr_field: none, min_field: none}, clear: [preset_h, preset_min]}}
        - {action: press, when: {menu: porridge}, requires: {status: idle}, effects: {set: {menu: steam, hr_field: none, min_field: steam_time}, clear: [preset_h, preset_min]}}
        - {action: press, when: {menu: steam}, requires: {status: idle}, effects: {set: {menu: slow_cook, hr_field: slow_hours, min_field: none}, clear: [preset_h, preset_min]}}
        - {action: press, requires: {status: idle}, message: cancel first, effects: {set: {menu: white_rice, hr_field: none, min_field: none}, clear: [preset_h, preset_min]}}
  - id: timer_key
    name: timer key
    kind: button
    pages: [1, 2]
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - action: press
          requires: {status: idle, menu: [white_rice, brown_rice, porridge, slow_cook]}
          message: Quick and Steam cannot be preset
          effects: {set: {hr_field: preset_h, min_field: preset_min}}
  - id: hr_key
    name: hr key
    kind: button
    pages: [1, 2]
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, requires: {status: idle, hr_field: [preset_h, slow_hours]}, message: press Timer first, effects: {inc: "@hr_field"}}
        - {action: hold, duration: 1s, repeat: {every: 0.5s}, requires: {status: idle, hr_field: [preset_h, slow_hours]}, effects: {inc: "@hr_field"}}
  - id: min_key
    name: min key
    kind: button
    pages: [1, 2]
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, requires: {status: idle, min_field: [preset_min, steam_time]}, message: press Timer first, effects: {inc: "@min_field"}}
        - {action: hold, duration: 1s, repeat: {every: 0.5s}, requires: {status: idle, min_field: [preset_min, steam_time]}, effects: {inc: "@min_field"}}
  - id: start
    name: start key
    kind: button
    pages: [1, 2]
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - action: press
          when: {hr_field: preset_h}
          requires: {status: idle, lid: closed, pot: in_place, preset_h: {ge: 1h}}
          message: close the lid with the pot inside; a preset is at least one hour ahead
          effects: {set: {status: running, hr_field: none, min_field: none}}
        - {action: press, requires: {status: idle, lid: closed, pot: in_place}, message: close the lid with the pot inside, effects: {set: {status: running, hr_field: none, min_field: none}}}
  - id: warm_cancel
    name: keep warm/cancel key
    kind: button
    pages: [1, 2]
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: [preset, running, keep_warm]}, effects: {set: {status: idle, hr_field: none, min_field: none}, clear: [preset_h, preset_min]}}
        - {action: press, requires: {pot: in_place}, message: put the pot in first, effects: {set: {status: keep_warm, hr_field: none, min_field: none}}}
logic:
  program:
    status: status
    duration:
      table:
        by: menu
        values: {white_rice: 50min, brown_rice: 1h20min, quick: 30min, porridge: 1h30min,
                 steam: {variable: steam_time}, slow_cook: {variable: slow_hours}}
    # the preset is the time until the rice is ready: the countdown is the preset less the cooking
    delay: {duration: {sum: [{variable: preset_h}, {variable: preset_min}]}, until: end, status: preset}
    on_finish: {clear: [preset_h, preset_min]}
    keep_warm: {for: 12h}     # after cooking, by itself; Keep warm/Cancel ends it
