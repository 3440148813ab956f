schema_version: 2
id: oven_00012
category: oven
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: range_keypad
  display_name: electric oven
  specs: {Rated power: 2500 W bake element, Supply voltage: '240/208 V, 60 Hz', Usable cavity volume: 6.3 cu. ft.,
    Energy efficiency class: n/a, Number of shelf positions: '5'}
document: {id: manual_oven_00012, brand: Brisa, model: BR-512A, language: en, source: 'mage-library 0.1.0 (seed
    0, index 12)', file: manual.pdf, page_count: 16}
pages:
- number: 1
  type: cover
  title: Owner's manual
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
  title: Before first use
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: installation
  title: Installation guide
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: product_overview
  title: Know your appliance
  file: pages/page-05.png
  text_file: pages/page-05.txt
  provenance: {page: 5, status: verified, by: mage-library}
- number: 6
  type: operating_instructions
  title: Operating instructions
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: operating_instructions
  title: Operating instructions
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: operating_instructions
  title: Operating instructions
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
  title: Operation
  file: pages/page-10.png
  text_file: pages/page-10.txt
  provenance: {page: 10, status: verified, by: mage-library}
- number: 11
  type: operating_instructions
  title: Operation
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
  title: Care and cleaning
  file: pages/page-13.png
  text_file: pages/page-13.txt
  provenance: {page: 13, status: verified, by: mage-library}
- number: 14
  type: cleaning_maintenance
  title: Cleaning and care
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
- number: 15
  type: troubleshooting
  title: Fault finding
  file: pages/page-15.png
  text_file: pages/page-15.txt
  provenance: {page: 15, status: verified, by: mage-library}
- number: 16
  type: specifications
  title: Specifications
  file: pages/page-16.png
  text_file: pages/page-16.txt
  provenance: {page: 16, status: verified, by: mage-library}
parts:
- id: door
  name: main oven door
  kind: door
  pages: [5, 6]
  layout: {face: front, x: 0.04, y: 0.22, w: 0.92, h: 0.74}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: binary
    initial: closed
    nodes:
    - {id: closed, label: closed}
    - {id: open, label: open}
    edges:
    - {from: closed, to: open, action: open}
    - {from: open, to: closed, action: close}
- id: bake
  name: bake button
  kind: button
  pages: [5, 6]
  layout: {face: front, x: 0.06, y: 0.04, w: 0.1, h: 0.06}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        set: {mode: bake, status: idle}
        clear: [oven_temp]
- id: broil
  name: broil button
  kind: button
  pages: [5, 6]
  layout: {face: front, x: 0.06, y: 0.12, w: 0.1, h: 0.06}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: momentary
    edges:
    - action: press
      when: {mode: broil_hi}
      effects:
        set: {mode: broil_lo, status: idle}
    - action: press
      effects:
        set: {mode: broil_hi, status: idle}
        clear: [oven_temp]
    max_presses: 2
- id: oven_light
  name: oven light pad
  kind: button
  pages: [5, 7]
  layout: {face: front, x: 0.2, y: 0.04, w: 0.08, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: light off}
    - {id: 'on', label: light on}
    edges:
    - {from: 'off', to: 'on', action: press}
    - {from: 'on', to: 'off', action: press}
- id: display
  name: display
  kind: display
  pages: [5, 7]
  layout: {face: front, x: 0.42, y: 0.015, w: 0.22, h: 0.068}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  shows: [oven_temp, mode, status, control_lock]
  states: {type: display}
- id: key_1
  name: number 1 key
  kind: key
  pages: [5, 7]
  layout: {face: front, x: 0.3, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 7}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '1'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: key_2
  name: number 2 key
  kind: key
  pages: [5, 8]
  layout: {face: front, x: 0.345, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '2'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: key_3
  name: number 3 key
  kind: key
  pages: [5, 8]
  layout: {face: front, x: 0.39, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '3'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: key_4
  name: number 4 key
  kind: key
  pages: [5, 8]
  layout: {face: front, x: 0.435, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '4'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: key_5
  name: number 5 key
  kind: key
  pages: [5, 9]
  layout: {face: front, x: 0.48, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '5'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: key_6
  name: number 6 key
  kind: key
  pages: [5, 9]
  layout: {face: front, x: 0.525, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '6'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: key_7
  name: number 7 key
  kind: key
  pages: [5, 9]
  layout: {face: front, x: 0.57, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '7'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: key_8
  name: number 8 key
  kind: key
  pages: [5, 10]
  layout: {face: front, x: 0.615, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '8'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: key_9
  name: number 9 key
  kind: key
  pages: [5, 10]
  layout: {face: front, x: 0.66, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '9'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: key_0
  name: number 0 key
  kind: key
  pages: [5, 10]
  layout: {face: front, x: 0.705, y: 0.09, w: 0.038, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
  states:
    type: momentary
    edges:
    - action: press
      effects:
        append: {oven_temp: '0'}
      requires: {mode: bake}
      message: press Bake before entering a temperature
    max_presses: 3
- id: start
  name: start pad
  kind: button
  pages: [5, 11]
  layout: {face: front, x: 0.8, y: 0.04, w: 0.12, h: 0.06}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 11}
  states:
    type: momentary
    edges:
    - action: press
      when:
        status: [idle, finished]
      requires:
        mode: {not: 'off'}
      message: select Bake or Broil first
      effects:
        set: {status: running}
- id: cancel
  name: clear/off button
  kind: button
  pages: [5, 11]
  layout: {face: front, x: 0.8, y: 0.12, w: 0.12, h: 0.06}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 11}
  states:
    type: momentary
    edges:
    - action: press
      when:
        mode: {not: 'off'}
      effects:
        set: {mode: 'off', status: idle}
        clear: [oven_temp]
- id: lock_controls
  name: control lock key
  kind: button
  pages: [5, 11]
  layout: {face: front, x: 0.2, y: 0.12, w: 0.08, h: 0.05}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 11}
  states:
    type: momentary
    edges:
    - action: hold
      duration: 3s
      when: {control_lock: 'off'}
      requires: {mode: 'off'}
      message: controls can only be locked while the oven is off
      effects:
        set: {control_lock: 'on'}
    - action: hold
      duration: 3s
      when: {control_lock: 'on'}
      effects:
        set: {control_lock: 'off'}
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
  display: {running: PRE, finished: READY}
- id: mode
  name: oven mode
  type: enum
  values: ['off', bake, broil_hi, broil_lo]
  initial: 'off'
  provenance: {status: verified, by: mage-library}
  display: {'off': '', bake: BAKE, broil_hi: BROIL HI, broil_lo: BROIL LO}
- id: oven_temp
  name: set temperature
  type: number
  min: 170
  max: 550
  step: 5
  unit: °F
  at_end: clamp
  initial: 0
  entry: number
  max_digits: 3
  provenance: {status: verified, by: mage-library}
- id: control_lock
  name: control lock
  type: enum
  values: ['off', 'on']
  initial: 'off'
  provenance: {status: verified, by: mage-library}
logic:
  program:
    status: status
    duration: {value: 15min}
    on_finish:
      set: {status: finished}
  interlocks:
  - id: controls_locked
    when: {control_lock: 'on'}
    blocks:
      all_except: [door, lock_controls]
    message: the controls are locked; hold Lock Controls for 3 seconds
    provenance: {status: verified, by: mage-library}
objects:
- id: casserole
  name: casserole dish
  initial: counter
  locations: [counter, shelf_1, shelf_2, shelf_3]
locations:
- {id: counter, name: worktop}
- id: shelf_1
  name: shelf level 1
  access: {door: open}
  inside: true
- id: shelf_2
  name: shelf level 2
  access: {door: open}
  inside: true
- id: shelf_3
  name: shelf level 3
  access: {door: open}
  inside: true
appearance:
  shape: box
  size: [0.76, 0.649, 0.91]
  color: '#d7d2c8'
  panel: top
  window: true
