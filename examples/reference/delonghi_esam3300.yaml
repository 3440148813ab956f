# De'Longhi ESAM3300 bean-to-cup espresso machine, written by hand as a HAG v2 from a reading of its
# owner's manual (dev set of issue #12). Facts only (button names, ranges, steps, interlocks), in our
# own words. Approximations are listed in examples/hag_v2/README.md.
schema_version: 2
id: delonghi_esam3300
category: coffee_machine
split: bench
document:
  id: manual_delonghi_esam3300
  brand: De'Longhi
  model: ESAM3300
  language: en
  source: "De'Longhi ESAM3300 owner's manual (EN/FR/ES/IT), read for the mage dev set"
  page_count: 22
# pages: 6 control panel, 8-9 first use and coffee, 11 grinder, 12 ground coffee and hot water,
# 13 steam, 15-16 infuser, 16-17 descaling and water hardness, 19 warning lights
pages: [
  {number: 1, type: cover}, {number: 2, type: safety}, {number: 3, type: product_overview},
  {number: 4, type: cover}, {number: 5, type: safety}, {number: 6, type: product_overview},
  {number: 7, type: installation}, {number: 8, type: operating_instructions},
  {number: 9, type: operating_instructions}, {number: 10, type: operating_instructions},
  {number: 11, type: operating_instructions}, {number: 12, type: operating_instructions},
  {number: 13, type: operating_instructions}, {number: 14, type: cleaning_maintenance},
  {number: 15, type: cleaning_maintenance}, {number: 16, type: cleaning_maintenance},
  {number: 17, type: cleaning_maintenance}, {number: 18, type: operating_instructions},
  {number: 19, type: troubleshooting}, {number: 20, type: troubleshooting},
  {number: 21, type: troubleshooting}, {number: 22, type: specifications}]
variables:
  # heating: switched on, preheating and rinsing until the lights stop flashing (then idle: ready)
  - {id: status, name: status, type: enum, values: ["off", heating, idle, running, finished], initial: "off"}
  # what the running program delivers: coffee from a cup key, a rinse, or the descaling program
  - {id: delivery, name: delivery, type: enum, values: [none, coffee, rinse, descale], initial: none}
  - {id: cups, name: cups, type: number, min: 1, max: 2, initial: 1, unit: cup}
  - {id: ground_coffee, name: ground coffee function, type: enum, values: ["off", "on"], initial: "off"}
  - {id: hot_water, name: hot water selection, type: enum, values: ["off", "on"], initial: "off"}
  # which setting the panel edits: none, or the water hardness (entered while the machine is off)
  - {id: setting, name: setting, type: enum, values: [none, water_hardness], initial: none}
  - {id: water_hardness, name: water hardness, type: number, min: 1, max: 4, at_end: wrap, initial: 4, unit: light}
  # spent coffee pucks in the grounds container, counted in single cups (a double counts two);
  # at 14 the container light comes on and no coffee is made until it is emptied
  - {id: grounds, name: grounds count, type: number, min: 0, max: 14, initial: 0, unit: cup}
  - {id: water, name: water in tank, type: enum, values: [full, empty], initial: full}
parts:
  - id: on_off
    name: on/off button
    kind: button
    pages: [6, 9]
    provenance: {page: 9, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - action: press
          when: {status: "off"}
          requires: {setting: none, service_door: closed}
          message: save the water hardness with the rinse button, and close the service door, first
          effects: {set: {status: heating}}
        - {action: press, requires: {status: [heating, idle, finished]}, message: wait for the delivery to end, effects: {set: {status: "off", delivery: none}}}
  - id: one_cup
    name: one cup button
    kind: button
    pages: [6, 9, 10]
    provenance: {page: 9, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: running, delivery: coffee, cups: 1}, effects: {set: {status: finished}}}
        - action: press
          requires: {status: [idle, finished], grounds: {le: 13}, delivery: {not: descale}, hot_water: "off"}
          message: the machine must be ready, the grounds container emptied, no descaling and hot water off
          effects: {set: {status: running, delivery: coffee, cups: 1}, add: {grounds: 1}}
  - id: two_cups
    name: two cup button
    kind: button
    pages: [6, 9, 10]
    provenance: {page: 9, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {status: running, delivery: coffee, cups: 2}, effects: {set: {status: finished}}}
        - action: press
          requires: {status: [idle, finished], grounds: {le: 12}, ground_coffee: "off", delivery: {not: descale}, hot_water: "off"}
          message: two cups need beans (not pre-ground coffee), a ready machine and room in the grounds container
          effects: {set: {status: running, delivery: coffee, cups: 2}, add: {grounds: 2}}
  - id: hot_water_key
    name: hot water button
    kind: button
    pages: [6, 12]
    provenance: {page: 12, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {hot_water: "on"}, effects: {set: {hot_water: "off"}}}
        - {action: press, requires: {status: [idle, finished]}, message: switch on and wait for ready, effects: {set: {hot_water: "on"}}}
  - id: ground_coffee_key
    name: ground coffee button
    kind: button
    pages: [6, 12, 17]
    provenance: {page: 12, status: verified, by: hand}
    states:
      type: momentary
      edges:
        # while the water hardness is being set, each press lights one more lamp
        - {action: press, when: {setting: water_hardness}, effects: {inc: water_hardness}}
        - {action: press, when: {ground_coffee: "on"}, requires: {status: [idle, finished]}, effects: {set: {ground_coffee: "off"}}}
        - {action: press, requires: {status: [idle, finished]}, message: switch the machine on first, effects: {set: {ground_coffee: "on"}}}
  - id: rinse_key
    name: rinse and decalcification button
    kind: button
    pages: [6, 9, 16, 17]
    provenance: {page: 16, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, when: {setting: water_hardness}, effects: {set: {setting: none}}}
        - {action: press, requires: {status: [idle, finished]}, message: the machine must be on and ready, effects: {set: {status: running, delivery: rinse}}}
        # held 5 s: with the machine off it opens the water hardness setting, when ready it arms descaling
        - {action: hold, duration: 5s, when: {status: "off"}, effects: {set: {setting: water_hardness}}}
        - {action: hold, duration: 5s, requires: {status: [idle, finished]}, effects: {set: {delivery: descale}}}
  - id: flavor_dial
    name: coffee flavor dial
    kind: dial
    pages: [6, 9]
    provenance: {page: 9, status: verified, by: hand}
    states:
      type: continuous
      quantity: strength
      initial: normal
      nodes: [{id: weak, label: weak, value: 1, angle: 0}, {id: normal, label: normal, value: 2, angle: 90}, {id: strong, label: strong, value: 3, angle: 180}]
      edges:
        - {from: weak, to: normal, action: rotate, direction: clockwise, angle: 90}
        - {from: normal, to: strong, action: rotate, direction: clockwise, angle: 90}
        - {from: strong, to: normal, action: rotate, direction: counterclockwise, angle: 90}
        - {from: normal, to: weak, action: rotate, direction: counterclockwise, angle: 90}
  - id: quantity_dial
    name: coffee quantity dial
    kind: dial
    pages: [6, 9]
    provenance: {page: 9, status: verified, by: hand}
    states:
      type: continuous
      quantity: volume
      initial: normal
      nodes: [{id: short, label: short, value: 1, angle: 0}, {id: normal, label: normal, value: 2, angle: 90}, {id: long, label: long, value: 3, angle: 180}]
      edges:
        - {from: short, to: normal, action: rotate, direction: clockwise, angle: 90}
        - {from: normal, to: long, action: rotate, direction: clockwise, angle: 90}
        - {from: long, to: normal, action: rotate, direction: counterclockwise, angle: 90}
        - {from: normal, to: short, action: rotate, direction: counterclockwise, angle: 90}
  - id: grind_regulator
    name: grinding coarseness regulator
    kind: knob
    pages: [11]
    provenance: {page: 11, status: verified, by: hand}
    # one click finer or coarser at a time, and only while the grinder runs (a coffee is being made);
    # the manual numbers the clicks without giving the range here: three modelled
    states:
      type: discrete
      initial: middle
      nodes: [{id: finer, label: finer}, {id: middle, label: middle}, {id: coarser, label: coarser}]
      edges:
        - {from: middle, to: coarser, action: rotate, direction: clockwise, angle: 30, requires: {status: running, delivery: coffee}, message: turn it only while the grinder runs}
        - {from: finer, to: middle, action: rotate, direction: clockwise, angle: 30, requires: {status: running, delivery: coffee}, message: turn it only while the grinder runs}
        - {from: coarser, to: middle, action: rotate, direction: counterclockwise, angle: 30, requires: {status: running, delivery: coffee}, message: turn it only while the grinder runs}
        - {from: middle, to: finer, action: rotate, direction: counterclockwise, angle: 30, requires: {status: running, delivery: coffee}, message: turn it only while the grinder runs}
  - id: steam_knob
    name: steam knob
    kind: knob
    pages: [8, 12, 13, 16]
    provenance: {page: 13, status: verified, by: hand}
    states:
      type: discrete
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: rotate, direction: counterclockwise, angle: 180, requires: {status: [idle, finished, running]}, message: switch the machine on first}
        - {from: open, to: closed, action: rotate, direction: clockwise, angle: 180}
  - id: frother
    name: milk frother
    kind: lever
    pages: [8, 12]
    provenance: {page: 8, status: verified, by: hand}
    states:
      type: discrete
      initial: center
      nodes: [{id: center, label: center}, {id: outside, label: outside}]
      edges:
        - {from: center, to: outside, action: set}
        - {from: outside, to: center, action: set}
  - id: water_tank
    name: water tank
    kind: tray
    pages: [8, 10]
    provenance: {page: 8, status: verified, by: hand}
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {frother: center, status: {not: running}}, message: turn the milk frother to the centre first and never remove the tank during a delivery}
        - {from: removed, to: in_place, action: push, effects: {set: {water: full}}}
  - id: service_door
    name: service door
    kind: door
    pages: [10, 15]
    provenance: {page: 10, status: verified, by: hand}
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open, requires: {status: {not: running}}}
        - {from: open, to: closed, action: close, requires: {infuser: inserted, grounds_container: in_place}, message: the door closes only with the infuser clicked in and the grounds container back}
  - id: grounds_container
    name: grounds container
    kind: drawer
    pages: [10]
    provenance: {page: 10, status: verified, by: hand}
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {service_door: open}, message: open the service door first, effects: {clear: [grounds]}}
        - {from: removed, to: in_place, action: push}
  - id: infuser
    name: infuser
    kind: other
    pages: [15, 16]
    provenance: {page: 15, status: verified, by: hand}
    states:
      type: binary
      initial: inserted
      nodes: [{id: inserted, label: inserted}, {id: removed, label: removed}]
      edges:
        - {from: inserted, to: removed, action: pull, requires: {status: "off", service_door: open}, message: switch the machine off and open the service door first}
        - {from: removed, to: inserted, action: push, requires: {service_door: open}}
logic:
  interlocks:
    - id: door_open_stops_machine
      when: {service_door: open}
      blocks: {parts: [one_cup, two_cups, rinse_key, hot_water_key]}
      message: close the service door first
    - id: no_water_no_coffee
      when: {water: empty}
      blocks: {parts: [one_cup, two_cups, rinse_key]}
      message: fill the water tank
    - id: tank_out_no_coffee
      when: {water_tank: removed}
      blocks: {parts: [one_cup, two_cups, rinse_key]}
      message: put the water tank back
    - id: knob_open_no_coffee
      when: {steam_knob: open, status: {not: running}}
      blocks: {parts: [one_cup, two_cups]}
      message: close the steam knob first
  rules:
    # the armed descaling program starts when the steam knob is opened
    - {id: descale_runs, when: {delivery: descale, steam_knob: open, status: [idle, finished]}, set: {status: running}}
  program:
    status: status
    # descaling takes about 30 min (stated); a coffee and a rinse take our own figures
    duration: {table: {by: delivery, values: {coffee: 1min, rinse: 30s, descale: 30min}, default: 1min}}
    on_finish: {set: {delivery: none}}
  timers:
    # preheating: the time is not stated (1 min assumed)
    - {id: warm_up, when: {status: heating}, after: 1min, restart: none, effects: {set: {status: idle}}}
    # 3 h without use: the machine switches itself off (the rinse it does first is not modelled)
    - {id: auto_off, when: {status: [idle, finished]}, after: 3h, effects: {set: {status: "off", delivery: none}}}
  events:
    # the tank runs dry while coffee is made: its light then blocks coffee until it is refilled
    - {id: tank_runs_dry, name: water tank runs dry, when: {status: running, delivery: coffee, water: full}, effects: {set: {water: empty}}}
