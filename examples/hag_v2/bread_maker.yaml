# A bread maker with a Menu key, loaf size and crust keys, a +/- delay timer and Start/Stop, written by
# hand as a HAG v2 (schema_version 2) from a reading of how such panels generally work. Not copied from
# any one manual: the model and brand are made up. In v1 the delay timer alone (10-minute steps up to
# 13 h) took a 79-node state graph with 156 edges; here it is one variable and two keys.
schema_version: 2
id: bread_maker_v2
category: bread_machine
split: train
document:
  id: manual_bread_maker_v2
  brand: Handwritten
  model: BM-13
  language: en
  source: "hand-written HAG v2 example (mage docs/hag-format.md)"
  page_count: 3
pages:
  - {number: 1, type: cover, title: Owner's manual}
  - {number: 2, type: product_overview, title: Control panel}
  - {number: 3, type: programs_settings, title: Menus and the delay timer}
variables:
  - {id: status, name: status, type: enum, values: [idle, delayed, running, finished], initial: idle}
  # an enum (not a number) so that the baking time can be a table by menu and loaf size
  - {id: menu, name: menu, type: enum, values: ["1", "2", "3", "4", "5", "6", "7", "8", "9", "10", "11", "12"], initial: "1"}
  - id: delay
    name: delay
    type: duration
    min: 0s
    max: 13h
    step: 10min
    at_end: clamp              # the timer stops at 13:00 and at 0:00
    initial: 0s
    format: hmm                # shown as hours:minutes
parts:
  - id: lid
    name: lid
    kind: lid
    pages: [2]
    provenance: {page: 2, status: verified, by: hand}
    layout: {face: top, x: 0.1, y: 0.1, w: 0.55, h: 0.8}
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: lift}
        - {from: open, to: closed, action: lower}
  - id: display
    name: display
    kind: display
    pages: [2]
    provenance: {page: 2, status: verified, by: hand}
    layout: {face: top, x: 0.7, y: 0.1, w: 0.25, h: 0.12}
    shows: [delay, menu, status]
    states: {type: display}
  - id: menu_key
    name: menu key
    kind: button
    pages: [2, 3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: top, x: 0.7, y: 0.3, w: 0.1, h: 0.06}
    states:
      type: momentary
      edges:
        - {action: press, when: {menu: "1"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "2"}}}
        - {action: press, when: {menu: "2"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "3"}}}
        - {action: press, when: {menu: "3"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "4"}}}
        - {action: press, when: {menu: "4"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "5"}}}
        - {action: press, when: {menu: "5"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "6"}}}
        - {action: press, when: {menu: "6"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "7"}}}
        - {action: press, when: {menu: "7"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "8"}}}
        - {action: press, when: {menu: "8"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "9"}}}
        - {action: press, when: {menu: "9"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "10"}}}
        - {action: press, when: {menu: "10"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "11"}}}
        - {action: press, when: {menu: "11"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "12"}}}
        - {action: press, when: {menu: "12"}, requires: {status: idle}, message: stop the program first, effects: {set: {menu: "1"}}}
  - id: loaf_size
    name: loaf size key
    kind: button
    pages: [2, 3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: top, x: 0.82, y: 0.3, w: 0.1, h: 0.06}
    states:
      type: discrete
      initial: large
      nodes: [{id: large, label: 2 lb, display: 2LB}, {id: small, label: 1.5 lb, display: 1.5LB}]
      edges:
        - {from: large, to: small, action: press, requires: {status: idle}}
        - {from: small, to: large, action: press, requires: {status: idle}}
  - id: crust
    name: crust key
    kind: button
    pages: [2, 3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: top, x: 0.7, y: 0.4, w: 0.1, h: 0.06}
    states:
      type: discrete
      initial: medium
      nodes: [{id: light, label: light}, {id: medium, label: medium}, {id: dark, label: dark}]
      edges:
        - {from: light, to: medium, action: press, requires: {status: idle}}
        - {from: medium, to: dark, action: press, requires: {status: idle}}
        - {from: dark, to: light, action: press, requires: {status: idle}}
  - id: timer_up
    name: timer +
    kind: button
    pages: [2, 3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: top, x: 0.82, y: 0.4, w: 0.05, h: 0.06}
    states:
      type: momentary
      edges:
        - {action: press, requires: {status: idle}, effects: {inc: delay}}
  - id: timer_down
    name: timer -
    kind: button
    pages: [2, 3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: top, x: 0.88, y: 0.4, w: 0.05, h: 0.06}
    states:
      type: momentary
      edges:
        - {action: press, requires: {status: idle}, effects: {dec: delay}}
  - id: start_stop
    name: start/stop
    kind: button
    pages: [2, 3]
    provenance: {page: 3, status: verified, by: hand}
    layout: {face: top, x: 0.76, y: 0.52, w: 0.12, h: 0.07}
    states:
      type: momentary
      edges:
        - action: press
          when: {status: [idle, finished]}
          requires: {lid: closed}
          message: close the lid first
          effects: {set: {status: running}}
        - {action: hold, duration: 3s, when: {status: [delayed, running]}, effects: {set: {status: idle, delay: 0s}}}
logic:
  program:
    status: status
    # baking time by menu and loaf size (own figures for a typical machine; menus not listed: 3 h / 3 h 10 min)
    duration:
      table:
        by: [menu, loaf_size]
        values:
          "1": {large: 3h, small: 2h50min}
          "2": {large: 3h40min, small: 3h30min}
          "3": {large: 2h50min, small: 2h40min}
          "4": {large: 1h58min, small: 1h55min}
          "5": {large: 3h20min, small: 3h10min}
          "8": {large: 1h, small: 1h}
          "12": {large: 1h20min, small: 1h20min}
        default: 3h10min
    # the delay is the time until the bread is ready: the countdown is the delay less the baking
    delay: {duration: {variable: delay}, until: end}
    on_finish: {set: {delay: 0s}}
