schema_version: 1
id: refrigerator_00012
category: refrigerator
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: inside_panel
  display_name: fridge-freezer
  specs: {Total gross volume: 280 L, Fridge net volume: 200 L, Freezer net volume: 60 L, Climate class: N-ST, Energy efficiency class: C,
    Annual energy consumption: 270 kWh/annum, Freezing capacity: 4 kg/24 h, Noise level: 35 dB(A) re 1 pW, Refrigerant: R600a,
    Rated voltage: 220-240 V ~ 50 Hz}
document: {id: manual_refrigerator_00012, brand: Brisa, model: BR-556P, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 12}
pages:
- number: 1
  type: cover
  title: Operating instructions
  file: pages/page-01.png
  text_file: pages/page-01.txt
  provenance: {page: 1, status: verified, by: mage-library}
- number: 2
  type: safety
  title: For your safety
  file: pages/page-02.png
  text_file: pages/page-02.txt
  provenance: {page: 2, status: verified, by: mage-library}
- number: 3
  type: installation
  title: Installation guide
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: product_overview
  title: Parts and features
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: operating_instructions
  title: How to use
  file: pages/page-05.png
  text_file: pages/page-05.txt
  provenance: {page: 5, status: verified, by: mage-library}
- number: 6
  type: operating_instructions
  title: Operation
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: programs_settings
  title: Settings table
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: programs_settings
  title: Cooking guide
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: cleaning_maintenance
  title: Maintenance
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: troubleshooting
  title: Problems and solutions
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: troubleshooting
  title: Fault finding
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
- number: 12
  type: specifications
  title: Specifications
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
parts:
- id: fridge_door
  name: fridge door
  kind: door
  pages: [4, 5]
  layout: {face: front, x: 0.03, y: 0.02, w: 0.94, h: 0.6}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: binary
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - {from: closed, to: open, action: open}
    - from: open
      to: closed
      action: close
      requires:
        crisper: closed
        leftovers: {not: 'held:fridge_shelf'}
      message: push the crisper drawer in and take your hand out before closing the door
- id: freezer_door
  name: freezer compartment door
  kind: door
  pages: [4, 5]
  layout: {face: front, x: 0.03, y: 0.64, w: 0.94, h: 0.34}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: binary
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - {from: closed, to: open, action: open}
    - from: open
      to: closed
      action: close
      requires:
        ice_cream: {not: 'held:freezer_basket'}
      message: take your hand out before closing
- id: crisper
  name: salad crisper
  kind: drawer
  pages: [4, 5]
  layout: {face: inside, x: 0.1, y: 0.8, w: 0.8, h: 0.16, behind: fridge_door}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: binary
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - from: closed
      to: open
      action: open
      requires: {fridge_door: open}
      message: the crisper drawer is inside the fridge compartment; open the fridge door first
    - from: open
      to: closed
      action: close
      requires: {fridge_door: open}
      message: the crisper drawer is inside the fridge compartment; open the fridge door first
- id: fridge_temp
  name: fridge temperature button
  kind: button
  pages: [4, 5, 7]
  layout: {face: inside, x: 0.06, y: 0.04, w: 0.1, h: 0.05, behind: fridge_door}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: discrete
    initial: fridge_temp_p4
    nodes:
    - {id: fridge_temp_p8, label: 8°C}
    - {id: fridge_temp_p7, label: 7°C}
    - {id: fridge_temp_p6, label: 6°C}
    - {id: fridge_temp_p5, label: 5°C}
    - {id: fridge_temp_p4, label: 4°C}
    - {id: fridge_temp_p3, label: 3°C}
    - {id: fridge_temp_p2, label: 2°C}
    edges:
    - {from: fridge_temp_p8, to: fridge_temp_p7, action: press}
    - {from: fridge_temp_p7, to: fridge_temp_p6, action: press}
    - {from: fridge_temp_p6, to: fridge_temp_p5, action: press}
    - {from: fridge_temp_p5, to: fridge_temp_p4, action: press}
    - {from: fridge_temp_p4, to: fridge_temp_p3, action: press}
    - {from: fridge_temp_p3, to: fridge_temp_p2, action: press}
    - {from: fridge_temp_p2, to: fridge_temp_p8, action: press}
- id: freezer_temp
  name: freezer temperature button
  kind: button
  pages: [4, 6, 7]
  layout: {face: inside, x: 0.18, y: 0.04, w: 0.1, h: 0.05, behind: fridge_door}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: discrete
    initial: freezer_temp_m18
    nodes:
    - {id: freezer_temp_m16, label: -16°C}
    - {id: freezer_temp_m18, label: -18°C}
    - {id: freezer_temp_m20, label: -20°C}
    - {id: freezer_temp_m22, label: -22°C}
    - {id: freezer_temp_m24, label: -24°C}
    edges:
    - {from: freezer_temp_m16, to: freezer_temp_m18, action: press}
    - {from: freezer_temp_m18, to: freezer_temp_m20, action: press}
    - {from: freezer_temp_m20, to: freezer_temp_m22, action: press}
    - {from: freezer_temp_m22, to: freezer_temp_m24, action: press}
    - {from: freezer_temp_m24, to: freezer_temp_m16, action: press}
- id: super_cool
  name: fast cool button
  kind: button
  pages: [4, 6]
  layout: {face: inside, x: 0.32, y: 0.04, w: 0.1, h: 0.05, behind: fridge_door}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off'}
    - {id: 'on', label: 'on'}
    edges:
    - from: 'off'
      to: 'on'
      action: press
      effects:
        set: {eco_mode: 'off'}
    - {from: 'on', to: 'off', action: press}
- id: eco_mode
  name: eco mode button
  kind: button
  pages: [4, 6]
  layout: {face: inside, x: 0.44, y: 0.04, w: 0.1, h: 0.05, behind: fridge_door}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off'}
    - {id: 'on', label: 'on'}
    edges:
    - from: 'off'
      to: 'on'
      action: press
      effects:
        set: {super_cool: 'off'}
    - {from: 'on', to: 'off', action: press}
- id: alarm_off
  name: alarm off key
  kind: button
  pages: [4, 6]
  layout: {face: inside, x: 0.82, y: 0.04, w: 0.1, h: 0.05, behind: fridge_door}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: momentary
    edges:
    - action: press
      when: {door_alarm: finished}
      effects:
        set: {door_alarm: running}
variables:
- id: door_alarm
  name: door alarm
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  interlocks:
  - id: panel_inside_fridge
    when: {fridge_door: closed}
    blocks:
      parts: [fridge_temp, freezer_temp, super_cool, eco_mode, alarm_off]
    message: the controls are inside the fridge compartment; open the fridge door first
    provenance: {status: verified, by: mage-library}
  rules:
  - id: fridge_door_starts_alarm_delay
    when: {fridge_door: open, door_alarm: idle}
    set: {door_alarm: running}
    provenance: {status: verified, by: mage-library}
  - id: freezer_door_starts_alarm_delay
    when: {freezer_door: open, door_alarm: idle}
    set: {door_alarm: running}
    provenance: {status: verified, by: mage-library}
  - id: closed_doors_reset_alarm
    when:
      fridge_door: closed
      freezer_door: closed
      door_alarm: {not: idle}
    set: {door_alarm: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: door_alarm
    duration: {value: 1min}
    on_finish:
      set: {door_alarm: finished}
objects:
- id: leftovers
  name: container of leftovers
  initial: counter
  locations: [counter, fridge_shelf]
- id: ice_cream
  name: tub of ice cream
  initial: counter
  locations: [counter, freezer_basket]
locations:
- {id: counter, name: worktop}
- id: fridge_shelf
  name: fridge shelf
  access: {fridge_door: open}
  inside: true
- id: freezer_basket
  name: freezer drawer basket
  access: {freezer_door: open}
  inside: true
appearance:
  shape: box
  size: [0.55, 0.646, 1.86]
  color: '#f2f2f2'
  panel: inside
  freezer: bottom
