schema_version: 1
id: waffle_maker_00012
category: waffle_maker
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: classic_dial
  display_name: waffle maker
  specs: {Rated power: 700 W, Rated voltage: 220-240 V ~ 50/60 Hz, Waffle shape: square, Browning settings: 1 to
      6, Plates: 'cast aluminium, non-stick', Indicator lights: 'power (red), ready (green)'}
document: {id: manual_waffle_maker_00012, brand: Hollis, model: HO-673E, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 13}
pages:
- number: 1
  type: cover
  title: Owner's manual
  file: pages/page-01.png
  text_file: pages/page-01.txt
  provenance: {page: 1, status: verified, by: mage-library}
- number: 2
  type: safety
  title: Important safety instructions
  file: pages/page-02.png
  text_file: pages/page-02.txt
  provenance: {page: 2, status: verified, by: mage-library}
- number: 3
  type: safety
  title: Important safety instructions
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: safety
  title: For your safety
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: installation
  title: Installation guide
  file: pages/page-05.png
  text_file: pages/page-05.txt
  provenance: {page: 5, status: verified, by: mage-library}
- number: 6
  type: product_overview
  title: Know your appliance
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: operating_instructions
  title: Operation
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: operating_instructions
  title: How to use
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: programs_settings
  title: Settings table
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: cleaning_maintenance
  title: Cleaning
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: cleaning_maintenance
  title: Cleaning
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
- number: 12
  type: troubleshooting
  title: Fault finding
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
- number: 13
  type: specifications
  title: Product data
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
parts:
- id: lid
  name: upper plate
  kind: lid
  pages: [6, 7]
  layout: {face: top, x: 0.06, y: 0.06, w: 0.88, h: 0.88}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: down
    nodes:
    - {id: down, label: down}
    - {id: up, label: up}
    edges:
    - from: down
      to: up
      action: lift
      requires: {lid_lock: unlocked}
      message: release the lid lock first
    - from: up
      to: down
      action: lower
      requires:
        batter: {not: 'held:plate'}
      message: take the ladle or fork out before closing the lid
- id: power
  name: power plug
  kind: other
  pages: [6, 7]
  layout: {face: side, x: 0.05, y: 0.6, w: 0.12, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: unplugged}
    - {id: 'on', label: plugged in}
    edges:
    - {from: 'off', to: 'on', action: push}
    - {from: 'on', to: 'off', action: pull}
- id: browning
  name: browning control dial
  kind: dial
  pages: [6, 7, 9]
  layout: {face: front, x: 0.7, y: 0.66, w: 0.16, h: 0.2}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: discrete
    initial: shade_4
    nodes:
    - {id: shade_1, label: '1', angle: 0, value: 3.5}
    - {id: shade_2, label: '2', angle: 36, value: 4.0}
    - {id: shade_3, label: '3', angle: 72, value: 4.5}
    - {id: shade_4, label: '4', angle: 108, value: 5.0}
    - {id: shade_5, label: '5', angle: 144, value: 5.5}
    - {id: shade_6, label: '6', angle: 180, value: 6.0}
    edges:
    - {from: shade_1, to: shade_2, action: rotate, direction: clockwise, angle: 36}
    - {from: shade_2, to: shade_1, action: rotate, direction: counterclockwise, angle: 36}
    - {from: shade_2, to: shade_3, action: rotate, direction: clockwise, angle: 36}
    - {from: shade_3, to: shade_2, action: rotate, direction: counterclockwise, angle: 36}
    - {from: shade_3, to: shade_4, action: rotate, direction: clockwise, angle: 36}
    - {from: shade_4, to: shade_3, action: rotate, direction: counterclockwise, angle: 36}
    - {from: shade_4, to: shade_5, action: rotate, direction: clockwise, angle: 36}
    - {from: shade_5, to: shade_4, action: rotate, direction: counterclockwise, angle: 36}
    - {from: shade_5, to: shade_6, action: rotate, direction: clockwise, angle: 36}
    - {from: shade_6, to: shade_5, action: rotate, direction: counterclockwise, angle: 36}
    unit: min
- id: lid_lock
  name: storage lock
  kind: lever
  pages: [6, 8]
  layout: {face: front, x: 0.42, y: 0.72, w: 0.16, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: binary
    initial: unlocked
    nodes:
    - {id: unlocked, label: unlocked}
    - {id: locked, label: locked}
    edges:
    - from: unlocked
      to: locked
      action: push
      requires: {lid: down}
      message: close the lid before using the lock
    - from: locked
      to: unlocked
      action: pull
      requires: {lid: down}
      message: close the lid before using the lock
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: phase
  name: heating phase
  type: enum
  values: [none, preheat, baking]
  initial: none
  provenance: {status: verified, by: mage-library}
- id: waffle
  name: waffle
  type: enum
  values: [raw, baked]
  initial: raw
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: switch_on_preheats
    when: {power: 'on', status: idle}
    set: {status: running, phase: preheat}
    provenance: {status: verified, by: mage-library}
  - id: switch_off_cools
    when:
      power: 'off'
      status: {not: idle}
    set: {status: idle, phase: none}
    provenance: {status: verified, by: mage-library}
  - id: preheated
    when: {phase: preheat, status: finished}
    set: {phase: none}
    provenance: {status: verified, by: mage-library}
  - id: waffle_done
    when: {phase: baking, status: finished}
    set: {waffle: baked, phase: none}
    provenance: {status: verified, by: mage-library}
  - id: closing_on_batter_bakes
    when: {batter: plate, lid: down, waffle: raw, status: finished}
    set: {status: running, phase: baking}
    provenance: {status: verified, by: mage-library}
  - id: opening_early_stops_baking
    when: {lid: up, phase: baking}
    set: {status: finished, phase: none}
    provenance: {status: verified, by: mage-library}
  - id: fresh_batter_from_bowl
    when:
      batter: [bowl, 'held:bowl']
      waffle: baked
    set: {waffle: raw}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: browning}
    on_finish:
      set: {status: finished}
objects:
- id: batter
  name: waffle batter
  aliases: [waffle]
  initial: bowl
  locations: [bowl, plate, serving]
locations:
- {id: bowl, name: mixing bowl}
- id: plate
  name: lower grid
  access: {lid: up, status: finished}
  inside: true
- id: serving
  name: cooling rack
  access: {waffle: baked}
appearance:
  shape: box
  size: [0.26, 0.285, 0.109]
  color: '#c0c0c0'
  panel: front
