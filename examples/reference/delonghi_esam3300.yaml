# Reference HAG: De'Longhi ESAM3300 bean-to-cup espresso machine, written by hand from its owner's manual
# (/work/shared/manuals/coffee_machine_delonghi_esam3300_en_fr_es_it.pdf, 22 pages). English pages read:
# 3 (figure), 4-22 (text; 1-2 are addresses and the multilingual cover). Every part of the appliance
# description (A-W, page 6) and of the control panel legend (1-16, page 6), with the legend's names; facts
# only, in our own words. Grown from examples/hag_v2/delonghi_esam3300.yaml, whose planning model is kept.
# Approximated (see examples/reference/README.md): flavour and quantity dials as three detents (the
# figure has a MIN-MAX scale), the grinder regulator as clicks 1-7 read off the figure, preheat 1 min,
# a coffee 1 min, a rinse 30 s, the 1CUP + 2CUPS hold 3 s; closing a lid or pushing the tank back stands
# for refilling; lights show one reading each (the flashing patterns are in the descriptions only).
schema_version: 2
id: delonghi_esam3300
category: coffee_machine
split: bench
document:
  id: manual_delonghi_esam3300
  brand: De'Longhi
  model: ESAM3300
  language: en
  source: "De'Longhi ESAM3300 owner's manual (EN/FR/ES/IT), reference HAG written by hand"
  page_count: 22
# pages: 3 figure, 6 appliance and control panel legends, 8-9 first use and coffee, 10 notes (tank,
# grounds), 11 grinder, 12 ground coffee and hot water, 13-14 steam and frother, 15-16 infuser, 16-17
# descaling and water hardness, 18 normal lights, 19-21 alarm lights and troubleshooting, 22 warranty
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
  # one to four lamps, matched to the red squares of the hardness test strip (page 17)
  - {id: water_hardness, name: water hardness, type: number, min: 1, max: 4, at_end: wrap, initial: 4, unit: light}
  # spent coffee pucks in the grounds container, counted in single cups (a double counts two);
  # at 14 the container light comes on and no coffee is made until it is emptied
  - {id: grounds, name: grounds count, type: number, min: 0, max: 14, initial: 0, unit: cup}
  - {id: water, name: water in tank, type: enum, values: [full, empty], initial: full}
  - {id: beans, name: coffee beans, type: enum, values: [full, empty], initial: full}
  # lime scale: the decalcification light asks for the descaling program (coffee can still be made)
  - {id: descale_due, name: descaling due, type: enum, values: ["off", "on"], initial: "off"}
  # the machine switched on with the infuser left out and the service door shut: four lights flash and
  # the door stays locked until 1CUP and 2CUPS are held together (page 19, alarm 2)
  - {id: infuser_alarm, name: infuser alarm, type: enum, values: [none, "on", cleared], initial: none}
  # what the three alarm lights read, kept by the rules below (a light reads one condition only)
  - {id: water_alarm, name: water alarm, type: enum, values: ["off", "on"], initial: "off"}
  - {id: grounds_alarm, name: grounds alarm, type: enum, values: ["off", "on"], initial: "off"}
  - {id: general_alarm, name: general alarm, type: enum, values: ["off", "on"], initial: "off"}
parts:
  # ----- appliance description, page 6 (letters of the page 3 figure)
  - id: cup_warmer_tray
    name: Cup warmer tray
    kind: tray
    pages: [6, 10, 20]
    provenance: {page: 6, status: verified, by: hand}
    description: A; fixed tray on top where cups warm while the machine is on (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: steam_knob
    name: Steam knob
    kind: knob
    pages: [6, 8, 10, 12, 13, 16, 17, 19, 21]
    provenance: {page: 6, status: verified, by: hand}
    description: B; half a turn counter-clockwise opens steam or hot water, clockwise to the stop closes it
    states:
      type: discrete
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: rotate, direction: counterclockwise, angle: 180, requires: {status: [idle, finished, running]}, message: switch the machine on first}
        - {from: open, to: closed, action: rotate, direction: clockwise, angle: 180}
  - id: steam_spout
    name: Steam spout
    kind: other
    pages: [6, 13, 14]
    provenance: {page: 6, status: verified, by: hand}
    description: C; fixed outlet the steam nozzle fits on (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: frother
    name: Patented Cappuccino System Frother
    aliases: [milk frother, cappuccino frother]
    kind: lever
    pages: [6, 8, 10, 12, 13, 14, 16, 17, 21]
    provenance: {page: 6, status: verified, by: hand}
    description: D; swings out over a cup for steam or hot water, and must point to the centre for the tank to come out
    states:
      type: discrete
      initial: center
      nodes: [{id: center, label: center}, {id: outside, label: outside}]
      edges:
        - {from: center, to: outside, action: set}
        - {from: outside, to: center, action: set}
  - id: water_tank
    name: Water tank
    aliases: [tank]
    kind: other
    pages: [4, 6, 8, 9, 10, 14, 16, 17, 19]
    provenance: {page: 6, status: verified, by: hand}
    description: E; removable; pushing it back in stands for refilling it
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {frother: center, status: {not: running}}, message: turn the milk frother to the centre first and never remove the tank during a delivery}
        - {from: removed, to: in_place, action: push, effects: {set: {water: full}}}
  - id: cup_support_tray
    name: Cup support tray
    kind: tray
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: F; grille the cups stand on, over the drip tray (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: drip_tray
    name: Drip tray
    kind: tray
    pages: [6, 8, 9, 10, 14, 15, 16]
    provenance: {page: 6, status: verified, by: hand}
    description: G; removable once the service door is open; a red float shows when it needs emptying
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {service_door: open}, message: open the service door first}
        - {from: removed, to: in_place, action: push}
  - id: service_door
    name: Service door
    aliases: [access door]
    kind: door
    pages: [6, 10, 15, 16, 19, 21]
    provenance: {page: 6, status: verified, by: hand}
    description: H; opened by its handle; the grounds container and the infuser sit behind it
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open, requires: {status: {not: running}, infuser_alarm: {not: "on"}}, message: "wait for the delivery to end; with the infuser alarm on, hold 1CUP and 2CUPS together first"}
        - {from: open, to: closed, action: close, requires: {grounds_container: in_place, drip_tray: in_place}, message: refit the drip tray and the grounds container first}
  - id: coffee_spout
    name: Coffee spout
    aliases: ["Coffee spout, adjustable in height", coffee spouts, coffee delivery spout]
    kind: other
    pages: [6, 8, 9, 14]
    provenance: {page: 6, status: verified, by: hand}
    description: I; slides down towards the cups for a creamier coffee
    states:
      type: binary
      initial: raised
      nodes: [{id: raised, label: raised}, {id: lowered, label: lowered}]
      edges:
        - {from: raised, to: lowered, action: lower}
        - {from: lowered, to: raised, action: lift}
  - id: control_panel
    name: Control panel
    kind: other
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: J; the panel holding the keys, dials and lights below (no state of its own)
    states: {type: momentary, edges: [{action: press}]}
  - id: bean_lid
    name: Bean container lid
    kind: lid
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: K; opening and closing it again stands for filling the bean container
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: open}
        - {from: open, to: closed, action: close, effects: {set: {beans: full}}}
  - id: ground_lid
    name: Central lid for the ground coffee
    aliases: [lid in the center]
    kind: lid
    pages: [6, 12]
    provenance: {page: 6, status: verified, by: hand}
    description: L; lifted to pour one scoop of pre-ground coffee into the funnel
    states:
      type: binary
      initial: closed
      nodes: [{id: closed, label: closed}, {id: open, label: open}]
      edges:
        - {from: closed, to: open, action: lift}
        - {from: open, to: closed, action: lower}
  - id: infuser
    name: Infuser
    kind: other
    pages: [4, 6, 9, 10, 12, 14, 15, 16, 19, 20, 21]
    provenance: {page: 6, status: verified, by: hand}
    description: M; released by its two red buttons, only with the machine off; pushed in until it clicks
    states:
      type: binary
      initial: inserted
      nodes: [{id: inserted, label: inserted}, {id: removed, label: removed}]
      edges:
        - {from: inserted, to: removed, action: pull, requires: {status: "off", service_door: open}, message: switch the machine off and open the service door first}
        - {from: removed, to: inserted, action: push, requires: {service_door: open}}
  - id: power_cable
    name: Power cable
    aliases: [power cord]
    kind: other
    pages: [5, 6, 7, 8, 21]
    provenance: {page: 6, status: verified, by: hand}
    description: N; plugged into the outlet (push) or unplugged (pull)
    states:
      type: binary
      initial: plugged
      nodes: [{id: plugged, label: plugged in}, {id: unplugged, label: unplugged}]
      edges:
        - {from: plugged, to: unplugged, action: pull}
        - {from: unplugged, to: plugged, action: push}
  - id: frother_body
    name: Removable Milk Frother Body
    aliases: [cappuccino frother cover]
    kind: other
    pages: [6, 13, 14]
    provenance: {page: 6, status: verified, by: hand}
    description: O; unscrewed off the frother for cleaning, with the steam knob shut
    states:
      type: binary
      initial: fitted
      nodes: [{id: fitted, label: fitted}, {id: removed, label: removed}]
      edges:
        - {from: fitted, to: removed, action: pull, requires: {steam_knob: closed}, message: close the steam knob first}
        - {from: removed, to: fitted, action: push, requires: {steam_nozzle: fitted}, message: put the steam nozzle back first}
  - id: steam_nozzle
    name: Removable Steam Nozzle
    aliases: [steam nozzle]
    kind: other
    pages: [6, 13, 14, 21]
    provenance: {page: 6, status: verified, by: hand}
    description: P; pulled down off the steam spout once the frother body is off
    states:
      type: binary
      initial: fitted
      nodes: [{id: fitted, label: fitted}, {id: removed, label: removed}]
      edges:
        - {from: fitted, to: removed, action: pull, requires: {frother_body: removed}, message: take the frother body off first}
        - {from: removed, to: fitted, action: push, requires: {frother_body: removed}}
  - id: measuring_scoop
    name: Measuring scoop for pre-ground coffee
    aliases: [measuring scoop]
    kind: other
    pages: [6, 12]
    provenance: {page: 6, status: verified, by: hand}
    description: Q; kept in its compartment; one level scoop per coffee
    states:
      type: binary
      initial: stored
      nodes: [{id: stored, label: in its compartment}, {id: taken, label: taken out}]
      edges:
        - {from: stored, to: taken, action: pull}
        - {from: taken, to: stored, action: push}
  - id: grounds_container
    name: Coffee grounds container
    aliases: [grounds container]
    kind: drawer
    pages: [6, 9, 10, 14, 15, 16, 19]
    provenance: {page: 6, status: verified, by: hand}
    description: R; taken out behind the service door and emptied (the cup count starts again)
    states:
      type: binary
      initial: in_place
      nodes: [{id: in_place, label: in place}, {id: removed, label: removed}]
      edges:
        - {from: in_place, to: removed, action: pull, requires: {service_door: open}, message: open the service door first, effects: {clear: [grounds]}}
        - {from: removed, to: in_place, action: push}
  - id: grind_regulator
    name: Grinding coarseness regulator
    aliases: [grinding adjustment knob]
    kind: knob
    pages: [6, 9, 11, 19, 20]
    provenance: {page: 6, status: verified, by: hand}
    # one click (one number) at a time, only while the grinder runs: clockwise coarser and faster,
    # counter-clockwise finer and creamier; numbers 1-7 read off the figure on page 11, factory 4
    states:
      type: discrete
      initial: g4
      nodes: [{id: g1, label: "1"}, {id: g2, label: "2"}, {id: g3, label: "3"}, {id: g4, label: "4"},
              {id: g5, label: "5"}, {id: g6, label: "6"}, {id: g7, label: "7"}]
      edges:
        - {from: g1, to: g2, action: rotate, direction: clockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g2, to: g3, action: rotate, direction: clockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g3, to: g4, action: rotate, direction: clockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g4, to: g5, action: rotate, direction: clockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g5, to: g6, action: rotate, direction: clockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g6, to: g7, action: rotate, direction: clockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g7, to: g6, action: rotate, direction: counterclockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g6, to: g5, action: rotate, direction: counterclockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g5, to: g4, action: rotate, direction: counterclockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g4, to: g3, action: rotate, direction: counterclockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g3, to: g2, action: rotate, direction: counterclockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
        - {from: g2, to: g1, action: rotate, direction: counterclockwise, angle: 30, requires: {status: running, delivery: coffee, ground_coffee: "off"}, message: turn it only while the grinder runs}
  - id: bean_container
    name: Coffee bean container
    aliases: [bean container]
    kind: other
    pages: [6, 8, 9]
    provenance: {page: 6, status: verified, by: hand}
    description: T; the hopper; its fill is the coffee beans variable, refilled through its lid (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: scoop_compartment
    name: Compartment for measuring scoop
    kind: other
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: U; holds the measuring scoop (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: funnel
    name: Ground coffee funnel
    aliases: [funnel]
    kind: other
    pages: [6, 12, 19, 20, 21]
    provenance: {page: 6, status: verified, by: hand}
    description: V; takes one scoop of pre-ground coffee under the central lid (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  - id: mobile_drawer
    name: Mobile drawer
    kind: drawer
    pages: [6, 21]
    provenance: {page: 6, status: verified, by: hand}
    description: W; hinged flap inside the service door that must swing freely (no state of its own)
    states: {type: momentary, edges: [{action: push}]}
  # ----- control panel, page 6 (numbers 1-16)
  - id: on_off
    name: On/off button
    kind: button
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: "1; switches on (preheat and rinse) or off (a rinse first); off by itself 3 h after the last use"
    states:
      type: momentary
      edges:
        - action: press
          when: {status: "off"}
          requires: {setting: none, service_door: closed, power_cable: plugged}
          message: save the water hardness with the rinse button, close the service door and plug the machine in first
          effects: {set: {status: heating}}
        - {action: press, requires: {status: [heating, idle, finished]}, message: wait for the delivery to end, effects: {set: {status: "off", delivery: none}}}
  - id: light_one_cup
    name: 1 cup and coffee temperature ready light
    kind: display
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: "2; flashes while heating, steady when ready or while one cup is made; off during descaling"
    shows: [status, cups]
    lit: {status: {not: "off"}, delivery: {not: descale}}
    states: {type: display}
  - id: one_cup
    name: One cup button
    aliases: [1CUP]
    kind: button
    pages: [6, 19]
    provenance: {page: 6, status: verified, by: hand}
    description: 3; makes one coffee; pressed again during the delivery it stops it
    states:
      type: momentary
      edges:
        - {action: press, when: {status: running, delivery: coffee, cups: 1}, effects: {set: {status: finished}}}
        - action: press
          requires: {status: [idle, finished], grounds: {le: 13}, delivery: {not: descale}, hot_water: "off"}
          message: the machine must be ready, the grounds container emptied, no descaling and hot water off
          effects: {set: {status: running, delivery: coffee, cups: 1}, add: {grounds: 1}}
  - id: light_two_cups
    name: 2 cup and coffee temperature ready light
    kind: display
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: "4; flashes while heating, steady when ready or while two cups are made; off during descaling"
    shows: [status, cups]
    lit: {status: {not: "off"}, delivery: {not: descale}}
    states: {type: display}
  - id: two_cups
    name: Two cup button
    aliases: [2CUPS]
    kind: button
    pages: [6, 19]
    provenance: {page: 6, status: verified, by: hand}
    description: 5; makes two coffees (beans only); pressed again during the delivery it stops it
    states:
      type: momentary
      edges:
        - {action: press, when: {status: running, delivery: coffee, cups: 2}, effects: {set: {status: finished}}}
        - action: press
          requires: {status: [idle, finished], grounds: {le: 12}, ground_coffee: "off", delivery: {not: descale}, hot_water: "off"}
          message: two cups need beans (not pre-ground coffee), a ready machine and room in the grounds container
          effects: {set: {status: running, delivery: coffee, cups: 2}, add: {grounds: 2}}
  - id: light_hot_water
    name: Hot water or steam indicator light
    aliases: [steam light]
    kind: display
    pages: [6, 18]
    provenance: {page: 6, status: verified, by: hand}
    description: 6; steady when hot water is selected, flashing while steam comes out (the flashing is not modelled)
    shows: [hot_water, steam_knob]
    lit: {hot_water: "on"}
    states: {type: display}
  - id: hot_water_key
    name: Hot water selection button
    aliases: [hot water button]
    kind: button
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: 7; selects hot water (then the steam knob lets it out of the frother); pressed again it deselects
    states:
      type: momentary
      edges:
        - {action: press, when: {hot_water: "on"}, effects: {set: {hot_water: "off"}}}
        - {action: press, requires: {status: [idle, finished]}, message: switch on and wait for ready, effects: {set: {hot_water: "on"}}}
  - id: quantity_dial
    name: Coffee quantity selector dial
    aliases: [coffee quantity dial]
    kind: dial
    pages: [6, 9]
    provenance: {page: 6, status: verified, by: hand}
    description: 8; clockwise for a longer coffee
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
  - id: flavor_dial
    name: Coffee flavor dial
    aliases: [espresso/coffee flavor knob]
    kind: dial
    pages: [6, 9, 20]
    provenance: {page: 6, status: verified, by: hand}
    description: 9; clockwise grinds more beans for a stronger coffee (MIN to MAX on the panel)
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
  - id: rinse_key
    name: Rinse and decalcification button
    kind: button
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: "10; a rinse (preheats the infuser); held 5 s when ready it arms descaling, held 5 s with the machine off it opens the water hardness setting, pressed then it saves it"
    states:
      type: momentary
      edges:
        - {action: press, when: {setting: water_hardness}, effects: {set: {setting: none}}}
        - {action: press, requires: {status: [idle, finished]}, message: the machine must be on and ready, effects: {set: {status: running, delivery: rinse}}}
        - {action: hold, duration: 5s, when: {status: "off"}, effects: {set: {setting: water_hardness}}}
        - {action: hold, duration: 5s, requires: {status: [idle, finished]}, effects: {set: {delivery: descale}}}
  - id: ground_coffee_key
    name: Ground coffee button
    kind: button
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: 11; disables the grinder for one scoop of pre-ground coffee; while the water hardness is set, each press lights one more lamp
    states:
      type: momentary
      edges:
        - {action: press, when: {setting: water_hardness}, effects: {inc: water_hardness}}
        - {action: press, when: {ground_coffee: "on"}, requires: {status: [idle, finished]}, effects: {set: {ground_coffee: "off"}}}
        - {action: press, requires: {status: [idle, finished]}, message: switch the machine on first, effects: {set: {ground_coffee: "on"}}}
  - id: light_ground_coffee
    name: Ground coffee light
    kind: display
    pages: [6, 12]
    provenance: {page: 6, status: verified, by: hand}
    description: 12; on while the grinder is disabled for pre-ground coffee
    shows: [ground_coffee]
    lit: {ground_coffee: "on", status: {not: "off"}}
    states: {type: display}
  - id: light_descale
    name: Decalcification warning light
    kind: display
    pages: [6, 16]
    provenance: {page: 6, status: verified, by: hand}
    description: 13; flashes when descaling is due, steady while the descaling program runs
    shows: [descale_due, delivery]
    lit: {descale_due: "on", status: {not: "off"}}
    states: {type: display}
  - id: light_general
    name: General warning indicator light
    kind: display
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: 14; service door open, infuser missing, no beans (flashing patterns not modelled)
    shows: [general_alarm, service_door, beans, infuser_alarm]
    lit: {general_alarm: "on", status: {not: "off"}}
    states: {type: display}
  - id: light_grounds
    name: Grounds container indicator light
    aliases: [Grounds container indicator light (full/missing)]
    kind: display
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: 15; the grounds container is full (14 cups) or missing
    shows: [grounds_alarm, grounds]
    lit: {grounds_alarm: "on", status: {not: "off"}}
    states: {type: display}
  - id: light_water
    name: Water indicator light
    aliases: [Water indicator light (empty/missing)]
    kind: display
    pages: [6]
    provenance: {page: 6, status: verified, by: hand}
    description: 16; no water left, or no tank fitted
    shows: [water_alarm, water, water_tank]
    lit: {water_alarm: "on", status: {not: "off"}}
    states: {type: display}
logic:
  chords:
    # infuser alarm (page 19): both keys held until the four lamps are dark (3 s assumed)
    - id: chord_infuser_reset
      name: 1CUP + 2CUPS
      keys: [one_cup, two_cups]
      action: hold
      duration: 3s
      requires: {infuser_alarm: "on"}
      message: only while the infuser alarm flashes
      effects: {set: {infuser_alarm: cleared}}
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
    - id: no_beans_no_coffee
      when: {beans: empty, ground_coffee: "off"}
      blocks: {parts: [one_cup, two_cups]}
      message: fill the bean container
  rules:
    # the armed descaling program starts when the steam knob is opened
    - {id: descale_runs, when: {delivery: descale, steam_knob: open, status: [idle, finished]}, set: {status: running}}
    # a finished delivery is over; a finished descaling also puts the decalcification light out
    - {id: descale_done, when: {delivery: descale, status: finished}, set: {delivery: none, descale_due: "off"}}
    - {id: delivery_done, when: {delivery: [coffee, rinse], status: finished}, set: {delivery: none}}
    - {id: unplugged_is_off, when: {power_cable: unplugged, status: {not: "off"}}, set: {status: "off", delivery: none}}
    - {id: infuser_missing, when: {infuser: removed, service_door: closed, status: {not: "off"}, infuser_alarm: none}, set: {infuser_alarm: "on"}}
    - {id: infuser_alarm_ends, when: {service_door: open, infuser_alarm: cleared}, set: {infuser_alarm: none}}
    - {id: water_light_on, when: {water: empty}, set: {water_alarm: "on"}}
    - {id: water_light_tank, when: {water_tank: removed}, set: {water_alarm: "on"}}
    - {id: water_light_off, when: {water: full, water_tank: in_place, water_alarm: "on"}, set: {water_alarm: "off"}}
    - {id: grounds_light_full, when: {grounds: {ge: 14}}, set: {grounds_alarm: "on"}}
    - {id: grounds_light_missing, when: {grounds_container: removed}, set: {grounds_alarm: "on"}}
    - {id: grounds_light_off, when: {grounds: {le: 13}, grounds_container: in_place, grounds_alarm: "on"}, set: {grounds_alarm: "off"}}
    - {id: general_light_door, when: {service_door: open}, set: {general_alarm: "on"}}
    - {id: general_light_beans, when: {beans: empty}, set: {general_alarm: "on"}}
    - {id: general_light_infuser, when: {infuser_alarm: "on"}, set: {general_alarm: "on"}}
    - {id: general_light_off, when: {service_door: closed, beans: full, infuser_alarm: {not: "on"}, general_alarm: "on"}, set: {general_alarm: "off"}}
  program:
    status: status
    # descaling takes about 30 min (stated); a coffee and a rinse take our own figures
    duration: {table: {by: delivery, values: {coffee: 1min, rinse: 30s, descale: 30min}, default: 1min}}
  timers:
    # preheating: the time is not stated (1 min assumed); with the infuser out the machine never gets ready
    - {id: warm_up, when: {status: heating, infuser: inserted}, after: 1min, restart: none, effects: {set: {status: idle}}}
    # 3 h without use: the machine switches itself off (the rinse it does first is not modelled)
    - {id: auto_off, when: {status: [idle, finished]}, after: 3h, effects: {set: {status: "off", delivery: none}}}
  events:
    # the tank runs dry while coffee is made: its light then blocks coffee until it is refilled
    - {id: tank_runs_dry, name: water tank runs dry, when: {status: running, delivery: coffee, water: full}, effects: {set: {water: empty}}}
    - {id: beans_run_out, name: beans run out, when: {status: running, delivery: coffee, ground_coffee: "off", beans: full}, effects: {set: {beans: empty}}}
    - {id: scale_builds_up, name: lime scale builds up, when: {status: [idle, finished], descale_due: "off"}, effects: {set: {descale_due: "on"}}}
