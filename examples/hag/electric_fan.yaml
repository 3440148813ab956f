schema_version: 1
id: electric_fan_00012
category: electric_fan
split: train
instance:
  seed: 0
  index: 12
  generator: mage-library 0.1.0
  style: tower_digital
  display_name: electric fan
  specs: {Rated power: 40 W, Rated voltage: 220-240 V ~ 50 Hz, Number of speeds: '4', Oscillation angle: 90°, Timer: 120min-480min
      auto-off, Noise level: 46 dB(A)}
document: {id: manual_electric_fan_00012, brand: Kelvor, model: KE-406L, language: en, source: 'mage-library 0.1.0
    (seed 0, index 12)', file: manual.pdf, page_count: 12}
pages:
- number: 1
  type: cover
  title: Instruction manual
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
  title: Installation
  file: pages/page-03.png
  text_file: pages/page-03.txt
  provenance: {page: 3, status: verified, by: mage-library}
- number: 4
  type: product_overview
  title: Product overview
  file: pages/page-04.png
  text_file: pages/page-04.txt
  provenance: {page: 4, status: verified, by: mage-library}
- number: 5
  type: operating_instructions
  title: Using your appliance
  file: pages/page-05.png
  text_file: pages/page-05.txt
  provenance: {page: 5, status: verified, by: mage-library}
- number: 6
  type: operating_instructions
  title: Using your appliance
  file: pages/page-06.png
  text_file: pages/page-06.txt
  provenance: {page: 6, status: verified, by: mage-library}
- number: 7
  type: programs_settings
  title: Programs and settings
  file: pages/page-07.png
  text_file: pages/page-07.txt
  provenance: {page: 7, status: verified, by: mage-library}
- number: 8
  type: cleaning_maintenance
  title: Maintenance
  file: pages/page-08.png
  text_file: pages/page-08.txt
  provenance: {page: 8, status: verified, by: mage-library}
- number: 9
  type: cleaning_maintenance
  title: Care and cleaning
  file: pages/page-09.png
  text_file: pages/page-09.txt
  provenance: {page: 9, status: verified, by: mage-library}
- number: 10
  type: troubleshooting
  title: Troubleshooting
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
- id: power
  name: power key
  kind: button
  pages: [4, 5]
  layout: {face: top, x: 0.1, y: 0.3, w: 0.14, h: 0.3}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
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
        set: {timer: 'off', status: idle}
- id: speed
  name: speed button
  kind: button
  pages: [4, 5, 7]
  layout: {face: top, x: 0.28, y: 0.3, w: 0.14, h: 0.3}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: discrete
    initial: s1
    nodes:
    - {id: s1, label: '1'}
    - {id: s2, label: '2'}
    - {id: s3, label: '3'}
    - {id: s4, label: '4'}
    edges:
    - {from: s1, to: s2, action: press}
    - {from: s2, to: s3, action: press}
    - {from: s3, to: s4, action: press}
    - {from: s4, to: s1, action: press}
- id: mode
  name: mode button
  kind: button
  pages: [4, 5, 7]
  layout: {face: top, x: 0.46, y: 0.3, w: 0.14, h: 0.3}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 5}
  states:
    type: discrete
    initial: normal
    nodes:
    - {id: normal, label: normal}
    - {id: natural, label: natural}
    - {id: sleep, label: sleep}
    edges:
    - {from: normal, to: natural, action: press}
    - {from: natural, to: sleep, action: press}
    - {from: sleep, to: normal, action: press}
- id: oscillation
  name: swing button
  kind: button
  pages: [4, 6]
  layout: {face: top, x: 0.64, y: 0.3, w: 0.14, h: 0.3}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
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
  name: off timer button
  kind: button
  pages: [4, 6, 7]
  layout: {face: top, x: 0.82, y: 0.3, w: 0.14, h: 0.3}
  boxes: {}
  provenance: {status: verified, by: mage-library, page: 6}
  states:
    type: discrete
    initial: 'off'
    nodes:
    - {id: 'off', label: 'off', value: 0}
    - {id: t2, label: 120min, value: 2}
    - {id: t4, label: 240min, value: 4}
    - {id: t8, label: 480min, value: 8}
    edges:
    - {from: 'off', to: t2, action: press}
    - {from: t2, to: t4, action: press}
    - {from: t4, to: t8, action: press}
    - {from: t8, to: 'off', action: press}
    unit: h
variables:
- id: status
  name: status
  type: enum
  values: [idle, running, finished]
  initial: idle
  provenance: {status: verified, by: mage-library}
logic:
  interlocks:
  - id: power_off_blocks_keys
    when: {power: 'off'}
    blocks:
      parts: [speed, mode, oscillation, timer]
    message: press the power button first
    provenance: {status: verified, by: mage-library}
  rules:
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
  program:
    status: status
    duration: {part: timer}
    on_finish:
      set: {status: finished, power: 'off', timer: 'off'}
appearance:
  shape: tower
  size: [0.26, 0.26, 1.062]
  color: '#5b6770'
  panel: top
