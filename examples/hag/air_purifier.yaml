schema_version: 1
id: air_purifier_00012
category: air_purifier
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: button_panel
  display_name: air purifier
  specs: {Clean air delivery rate: 250 m³/h, Recommended room size: 31 m², Rated power: 35 W, Rated voltage: 220-240
      V ~ 50/60 Hz, Noise level: 22-48 dB(A), Filter: NanoProtect HEPA, Filter life: 6-8 months}
document: {id: manual_air_purifier_00012, brand: Lumea, model: LU-860B, language: en, source: 'mage-library 0.1.0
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
  title: Safety warnings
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
  type: installation
  title: Installation guide
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: product_overview
  title: Parts and features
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
  title: Operating instructions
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
  type: cleaning_maintenance
  title: Cleaning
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
  type: troubleshooting
  title: Fault finding
  file: pages/page-14.png
  text_file: pages/page-14.txt
  provenance: {page: 14, status: verified, by: mage-library}
- number: 15
  type: troubleshooting
  title: Before calling for service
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
- id: power
  name: on/off button
  kind: button
  pages: [7, 8]
  layout: {face: top, x: 0.43, y: 0.5, w: 0.14, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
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
      requires: {cover: closed, filter: housing}
      message: fit the filter and close the cover first
    - from: 'on'
      to: 'off'
      action: press
      effects:
        set: {timer: 'off', status: idle}
- id: speed
  name: speed button
  kind: button
  pages: [7, 8, 11]
  layout: {face: top, x: 0.24, y: 0.5, w: 0.14, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: discrete
    initial: sleep
    nodes:
    - {id: sleep, label: sleep}
    - {id: s1, label: '1'}
    - {id: s2, label: '2'}
    - {id: s3, label: '3'}
    - {id: turbo, label: turbo}
    edges:
    - from: sleep
      to: s1
      action: press
      effects:
        set: {auto_mode: 'off'}
    - from: s1
      to: s2
      action: press
      effects:
        set: {auto_mode: 'off'}
    - from: s2
      to: s3
      action: press
      effects:
        set: {auto_mode: 'off'}
    - from: s3
      to: turbo
      action: press
      effects:
        set: {auto_mode: 'off'}
    - from: turbo
      to: sleep
      action: press
      effects:
        set: {auto_mode: 'off'}
- id: auto_mode
  name: auto key
  kind: button
  pages: [7, 8]
  layout: {face: top, x: 0.62, y: 0.5, w: 0.14, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 8}
  states:
    type: binary
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off'}
    - {id: 'on', label: 'on'}
    edges:
    - {from: 'off', to: 'on', action: press}
    - {from: 'on', to: 'off', action: press}
- id: timer
  name: sleep timer button
  kind: button
  pages: [7, 9, 11]
  layout: {face: top, x: 0.62, y: 0.68, w: 0.14, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: discrete
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off', value: 0}
    - {id: t2, label: 2h, value: 2}
    - {id: t4, label: 4h, value: 4}
    - {id: t8, label: 8h, value: 8}
    edges:
    - {from: 'off', to: t2, action: press}
    - {from: t2, to: t4, action: press}
    - {from: t4, to: t8, action: press}
    - {from: t8, to: 'off', action: press}
    unit: h
- id: lock_key
  name: child lock key
  kind: button
  pages: [7, 9]
  layout: {face: top, x: 0.24, y: 0.68, w: 0.14, h: 0.12}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: hold
      duration: 3s
      when: {child_lock: 'off'}
      effects:
        set: {child_lock: 'on'}
    - action: hold
      duration: 3s
      when: {child_lock: 'on'}
      effects:
        set: {child_lock: 'off'}
- id: filter_reset
  name: filter reset button
  kind: button
  pages: [7, 9]
  layout: {face: top, x: 0.43, y: 0.84, w: 0.14, h: 0.1}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 9}
  states:
    type: momentary
    edges:
    - action: hold
      duration: 3s
      when: {filter_light: 'on'}
      effects:
        set: {filter_light: 'off'}
      requires: {filter: housing, cover: closed}
      message: fit the filter and close the cover first
- id: cover
  name: bottom cover
  kind: lid
  pages: [7, 10]
  layout: {face: front, x: 0.1, y: 0.35, w: 0.8, h: 0.6}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 10}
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
        filter: {not: 'held:housing'}
      message: let go of the filter before closing the cover
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
- id: child_lock
  name: child lock
  type: enum
  values: ['off', 'on']
  initial: 'off'
  provenance: {status: verified, by: mage-library}
- id: filter_light
  name: filter indicator
  type: enum
  values: ['off', 'on']
  initial: 'off'
  provenance: {status: verified, by: mage-library}
logic:
  rules:
  - id: filter_missing_light
    when:
      filter: {not: housing}
      filter_light: 'off'
    set: {filter_light: 'on'}
    provenance: {status: verified, by: mage-library}
  - id: timer_starts_countdown
    when:
      timer: {not: 'off'}
      power: 'on'
      status: [idle, finished]
    set: {status: running}
    provenance: {status: verified, by: mage-library}
  - id: timer_cancelled
    when: {timer: 'off', status: running}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: switched_on_after_timer
    when: {power: 'on', status: finished}
    set: {status: idle}
    provenance: {status: verified, by: mage-library}
  - id: cover_open_stops
    when: {cover: open, power: 'on'}
    set: {power: 'off', timer: 'off', status: idle}
    provenance: {status: verified, by: mage-library}
  program:
    status: status
    duration: {part: timer}
    on_finish:
      set: {status: finished, power: 'off', timer: 'off'}
  interlocks:
  - id: power_off_blocks_keys
    when: {power: 'off'}
    blocks:
      parts: [speed, auto_mode, timer, filter_reset]
    message: the purifier is off; press the power button first
    provenance: {status: verified, by: mage-library}
  - id: child_lock_blocks_keys
    when: {child_lock: 'on'}
    blocks:
      all_except: [lock_key, cover]
    message: the child lock is on; hold the lock key for 3 seconds to release it
    provenance: {status: verified, by: mage-library}
objects:
- id: filter
  name: HEPA filter
  initial: housing
  locations: [housing, table]
locations:
- id: housing
  name: filter housing
  access: {cover: open}
  inside: true
- {id: table, name: floor}
appearance:
  shape: cylinder
  size: [0.348, 0.265, 0.37]
  color: '#d8dde2'
  panel: top
