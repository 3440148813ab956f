schema_version: 1
id: hot_pot_00012
category: hot_pot
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: digital
  display_name: electric hot pot
  specs: {Rated power: 2100 W, Rated voltage: 120 V ~ 60 Hz, Capacity: 5.0 L, Pot diameter: 32 cm, Coating: ceramic
      non-stick}
document: {id: manual_hot_pot_00012, brand: Sorensen, model: SO-927R, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 16}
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
  title: Safety warnings
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: safety
  title: Safety information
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
  title: Product overview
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
  title: Operation
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: operating_instructions
  title: Operation
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: operating_instructions
  title: How to use
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: programs_settings
  title: Cooking guide
  file: pages/page-11.png
  text_file: pages/page-11.txt
  provenance: {page: 11, status: verified, by: mage-library}
- number: 12
  type: programs_settings
  title: Programs and settings
  file: pages/page-12.png
  text_file: pages/page-12.txt
  provenance: {page: 12, status: verified, by: mage-library}
- number: 13
  type: cleaning_maintenance
  title: Cleaning and care
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: cleaning_maintenance
  title: Cleaning
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
- number: 15
  type: troubleshooting
  title: Problems and solutions
  file: pages/page-15.png
  text_file: pages/page-15.txt
  provenance: {page: 15, status: verified, by: mage-library}
- number: 16
  type: specifications
  title: Technical data
  file: pages/page-16.png
  text_file: pages/page-16.txt
  provenance: {page: 16, status: verified, by: mage-library}
parts:
- id: lid
  name: lid
  kind: lid
  pages: [6, 7]
  layout: {face: top, x: 0.1, y: 0.1, w: 0.8, h: 0.8}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: down
    nodes:
    - {id: down, label: on the pot}
    - {id: up, label: lifted off}
    edges:
    - {from: down, to: up, action: lift}
    - {from: up, to: down, action: lower}
- id: power
  name: power button
  kind: button
  pages: [6, 7]
  layout: {face: front, x: 0.72, y: 0.6, w: 0.12, h: 0.14}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off'}
    - {id: 'on', label: 'on'}
    edges:
    - {from: 'off', to: 'on', action: press}
    - from: 'on'
      to: 'off'
      action: press
      effects:
        set: {status: idle, timer: 'off'}
- id: display
  name: display
  kind: display
  pages: [6, 8]
  layout: {face: front, x: 0.36, y: 0.32, w: 0.28, h: 0.2}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  shows: [power_level, timer, function, status]
  lit: {power: 'on'}
  states: {type: display}
- id: function
  name: menu key
  kind: button
  pages: [6, 8, 11]
  layout: {face: front, x: 0.16, y: 0.6, w: 0.12, h: 0.14}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: hotpot
    nodes:
    - {id: hotpot, label: hot pot}
    - {id: fry, label: fry}
    - {id: stew, label: stew}
    - {id: warm, label: keep warm}
    edges:
    - {from: hotpot, to: fry, action: press}
    - {from: fry, to: stew, action: press}
    - {from: stew, to: warm, action: press}
    - {from: warm, to: hotpot, action: press}
- id: level_down
  name: power - key
  kind: button
  pages: [6, 9]
  layout: {face: front, x: 0.32, y: 0.6, w: 0.1, h: 0.14}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      when: {power_level: p2}
      effects:
        set: {power_level: p1}
    - action: press
      when: {power_level: p3}
      effects:
        set: {power_level: p2}
    - action: press
      when: {power_level: p4}
      effects:
        set: {power_level: p3}
    - action: press
      when: {power_level: p5}
      effects:
        set: {power_level: p4}
    - action: press
      when: {power_level: p6}
      effects:
        set: {power_level: p5}
    max_presses: 5
- id: level_up
  name: power + key
  kind: button
  pages: [6, 9]
  layout: {face: front, x: 0.44, y: 0.6, w: 0.1, h: 0.14}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      when: {power_level: p1}
      effects:
        set: {power_level: p2}
    - action: press
      when: {power_level: p2}
      effects:
        set: {power_level: p3}
    - action: press
      when: {power_level: p3}
      effects:
        set: {power_level: p4}
    - action: press
      when: {power_level: p4}
      effects:
        set: {power_level: p5}
    - action: press
      when: {power_level: p5}
      effects:
        set: {power_level: p6}
    max_presses: 5
- id: timer
  name: timer button
  kind: button
  pages: [6, 10, 11]
  layout: {face: front, x: 0.58, y: 0.6, w: 0.1, h: 0.14}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: discrete
    initial: 'off'
    nodes:
    - {id: 'off', label: timer off, value: 0, display: ''}
    - {id: m30, label: 30min, value: 30}
    - {id: m60, label: 60min, value: 60}
    - {id: m90, label: 90min, value: 90}
    - {id: m120, label: 120min, value: 120}
    - {id: m150, label: 150min, value: 150}
    - {id: m180, label: 180min, value: 180}
    edges:
    - {from: 'off', to: m30, action: press}
    - {from: m30, to: m60, action: press}
    - {from: m60, to: m90, action: press}
    - {from: m90, to: m120, action: press}
    - {from: m120, to: m150, action: press}
    - {from: m150, to: m180, action: press}
    - {from: m180, to: 'off', action: press}
    unit: min
    quantity: countdown
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: power_level
  name: power level
  type: enum
  values: [p1, p2, p3, p4, p5, p6]
  initial: p4
  provenance: {status: verified, by: mage-library}
  display: {p1: P1, p2: P2, p3: P3, p4: P4, p5: P5, p6: P6}
logic:
  interlocks:
  - id: power_off_blocks_keys
    when: {power: 'off'}
    blocks:
      all_except: [power, lid]
    message: the pot is switched off; press the power key first
    provenance: {status: verified, by: mage-library}
  rules:
  - id: timer_starts_countdown
    when:
      power: 'on'
      timer: {not: 'off'}
      status: [idle, finished]
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  - id: timer_cleared_stops
    when: {timer: 'off', status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: timer}
    on_finish:
      set: {status: finished, power: 'off', timer: 'off'}
objects:
- id: meatballs
  name: fish balls
  initial: counter
  locations: [counter, pot]
locations:
- {id: counter, name: serving plate}
- id: pot
  name: inner pot
  access: {lid: up}
  inside: true
appearance:
  shape: round_pot
  size: [0.32, 0.32, 0.19]
  color: '#b22222'
  panel: front
